//! How the tool's input types are read from JSON (the JS API's argument shapes and the
//! files). Defaults are those of the types' `Default` impls; `null` counts as absent.

use super::{one_of, FromJson, Obj, Value};
use crate::apply::ReadingIn;
use crate::coefficient_set::{CoefficientSet, FitSummary, Instruments, SetParameters};
use crate::dataset::{
    Dataset, FrameKind, PoseInput, Reading, ReadingStats, ReferenceAngles, Reflectors, Settings,
    SurveyAccuracy,
};
use crate::input::units::AngleUnit;
use crate::input::{ColumnOrder, PointsFormat, ReadingKind, TextInput, TextOptions};
use crate::problem::Problem;
use crate::share::ShareState;
use crate::synth::SynthParams;

macro_rules! from_names {
    ($t:ty { $($s:literal => $v:path),* $(,)? }) => {
        impl FromJson for $t {
            #[cfg_attr(ship, optimize(size))]
            fn from_json(v: &Value) -> Result<Self, String> {
                one_of(v, &[$(($s, $v)),*])
            }
        }
    };
}

from_names!(FrameKind { "three_point" => FrameKind::ThreePoint, "four_point" => FrameKind::FourPoint });
from_names!(AngleUnit {
    "deg" => AngleUnit::Deg, "gon" => AngleUnit::Gon, "dms" => AngleUnit::Dms,
    "ddd_mmss" => AngleUnit::DddMmss, "mrad" => AngleUnit::Mrad, "arcsec" => AngleUnit::Arcsec,
});
from_names!(ColumnOrder {
    "ENH" => ColumnOrder::ENH, "enh" => ColumnOrder::ENH, "NEH" => ColumnOrder::NEH, "neh" => ColumnOrder::NEH,
});
from_names!(PointsFormat { "auto" => PointsFormat::Auto, "table" => PointsFormat::Table, "gsi" => PointsFormat::Gsi });
from_names!(ReadingKind { "angles" => ReadingKind::Angles, "tilts" => ReadingKind::Tilts });

impl FromJson for SurveyAccuracy {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        let d = SurveyAccuracy::default();
        Ok(SurveyAccuracy {
            angle_sigma_arcsec: o.or("angle_sigma_arcsec", d.angle_sigma_arcsec)?,
            distance_sigma_mm: o.or("distance_sigma_mm", d.distance_sigma_mm)?,
            distance_ppm: o.or("distance_ppm", d.distance_ppm)?,
            distance_m: o.or("distance_m", d.distance_m)?,
            station_enh: o.opt("station_enh")?,
            point_sigma_mm: o.opt("point_sigma_mm")?,
        })
    }
}

/// Reads the settings members of an object. A malformed member is reported in
/// `problems` (naming the field) and left at its default; `None` there collects nothing
/// and fails on the first malformed member instead.
#[cfg_attr(ship, optimize(size))]
fn settings_members(o: &Obj, mut problems: Option<&mut Vec<Problem>>) -> Result<Settings, String> {
    let mut s = Settings::default();
    macro_rules! member {
        ($f:ident) => {
            match o.opt(stringify!($f)) {
                Ok(v) => s.$f = v,
                Err(e) => match problems.as_deref_mut() {
                    Some(p) => p.push(
                        Problem::new(format!(
                            "{} is malformed ({e}); the default is used",
                            stringify!($f)
                        ))
                        .input("dataset")
                        .field(stringify!($f)),
                    ),
                    None => return Err(e),
                },
            }
        };
    }
    member!(tolerance_deg);
    member!(frame);
    member!(survey);
    member!(inclinometer_sigma_deg);
    member!(reference_sigma_deg);
    member!(rigid_tolerance_mm);
    Ok(s)
}

impl FromJson for Settings {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        settings_members(&Obj::new(v)?, None)
    }
}

impl FromJson for Reflectors {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(Reflectors {
            a: o.req("a")?,
            b: o.req("b")?,
            c: o.req("c")?,
            d: o.opt("d")?,
        })
    }
}

impl FromJson for ReferenceAngles {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(ReferenceAngles {
            roll_deg: o.req("roll_deg")?,
            pitch_deg: o.req("pitch_deg")?,
        })
    }
}

/// `{roll_deg, pitch_deg}` (angles) or `{tilt_x_deg, tilt_y_deg}` (raw tilts).
#[cfg_attr(ship, optimize(size))]
fn reading_members(o: &Obj) -> Result<Reading, String> {
    if o.get("roll_deg").is_some() || o.get("pitch_deg").is_some() {
        Ok(Reading::Angles {
            roll_deg: o.req("roll_deg")?,
            pitch_deg: o.req("pitch_deg")?,
        })
    } else if o.get("tilt_x_deg").is_some() || o.get("tilt_y_deg").is_some() {
        Ok(Reading::Tilts {
            tilt_x_deg: o.req("tilt_x_deg")?,
            tilt_y_deg: o.req("tilt_y_deg")?,
        })
    } else {
        Err("a reading needs roll_deg and pitch_deg, or tilt_x_deg and tilt_y_deg".into())
    }
}

impl FromJson for Reading {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        reading_members(&Obj::new(v)?)
    }
}

impl FromJson for ReadingStats {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(ReadingStats {
            count: o.req("count")?,
            std_deg: o.req("std_deg")?,
            se_deg: o.req("se_deg")?,
            rejected: o.or("rejected", 0)?,
        })
    }
}

/// A pose id: a string, or a number turned into its shortest text (`3`, `2.5`).
#[cfg_attr(ship, optimize(size))]
fn pose_id(v: &Value) -> Result<String, String> {
    match v {
        Value::Str(s) => Ok(s.clone()),
        Value::Num(n) => Ok(crate::text::num(*n)),
        _ => Err(format!("expected a string or a number, found {}", v.kind())),
    }
}

impl FromJson for PoseInput {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(PoseInput {
            id: match o.get("id") {
                Some(id) => pose_id(id).map_err(|e| format!("id: {e}"))?.into(),
                None => return Err("missing field `id`".into()),
            },
            reflectors: o.opt("reflectors")?,
            reference: o.opt("reference")?,
            inclinometer: o.req("inclinometer")?,
            excluded: o.or("excluded", false)?,
            reading_stats: o.opt("reading_stats")?,
        })
    }
}

impl FromJson for Dataset {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(Dataset {
            poses: o.req("poses")?,
            settings: settings_members(&o, None)?,
        })
    }
}

/// Reads a data set pose by pose: a malformed pose is named in `problems` and left
/// out, a malformed setting is named and left at its default; the rest computes.
#[cfg_attr(ship, optimize(size))]
pub fn dataset_lenient(v: &Value, problems: &mut Vec<Problem>) -> Dataset {
    let mut dataset = Dataset::default();
    let Ok(o) = Obj::new(v) else {
        problems
            .push(Problem::new("dataset must be an object with a 'poses' array").input("dataset"));
        return dataset;
    };
    match o.get("poses") {
        Some(Value::Arr(items)) => {
            for (i, item) in items.iter().enumerate() {
                match PoseInput::from_json(item) {
                    Ok(p) => dataset.poses.push(p),
                    Err(e) => {
                        let name = item
                            .get("id")
                            .and_then(|id| pose_id(id).ok())
                            .unwrap_or_else(|| format!("#{}", i + 1));
                        problems.push(
                            Problem::at_pose(&name, format!("pose {} is malformed: {e}", i + 1))
                                .input("dataset"),
                        );
                    }
                }
            }
        }
        _ => problems.push(
            Problem::new("dataset.poses must be an array")
                .input("dataset")
                .field("poses"),
        ),
    }
    // Never `Err` when collecting problems.
    dataset.settings = settings_members(&o, Some(problems)).unwrap_or_default();
    dataset
}

impl FromJson for TextOptions {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        let d = TextOptions::default();
        Ok(TextOptions {
            columns: o.or("columns", d.columns)?,
            points_format: o.or("points_format", d.points_format)?,
            reflectors: o.or("reflectors", d.reflectors)?,
            reading_unit: o.or("reading_unit", d.reading_unit)?,
            reference_unit: o.or("reference_unit", d.reference_unit)?,
            reading_kind: o.or("reading_kind", d.reading_kind)?,
            settings: settings_members(&o, None)?,
            excluded: o.or("excluded", d.excluded)?,
        })
    }
}

impl FromJson for TextInput {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(TextInput {
            points: o.or("points", String::new())?,
            readings: o.or("readings", String::new())?,
            references: o.or("references", String::new())?,
            options: o.or("options", TextOptions::default())?,
        })
    }
}

impl FromJson for SetParameters {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(SetParameters {
            b1: o.opt("b1")?,
            b2: o.opt("b2")?,
            k1: o.opt("k1")?,
            k2: o.opt("k2")?,
            K: o.opt("K")?,
            b: o.opt("b")?,
            delta_alpha: o.opt("delta_alpha")?,
            delta_beta: o.opt("delta_beta")?,
            psi: o.opt("psi")?,
        })
    }
}

impl FromJson for FitSummary {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(FitSummary {
            poses: o.or("poses", 0)?,
            rms_deg: o.opt("rms_deg")?,
            max_abs_deg: o.opt("max_abs_deg")?,
            loo_rms_deg: o.opt("loo_rms_deg")?,
            loo_max_abs_deg: o.opt("loo_max_abs_deg")?,
            pass: o.opt("pass")?,
            gof: o.opt("gof")?,
        })
    }
}

impl FromJson for Instruments {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        let s = |k: &str| o.or(k, String::new());
        Ok(Instruments {
            inclinometer: s("inclinometer")?,
            total_station: s("total_station")?,
            target: s("target")?,
            operator: s("operator")?,
            notes: s("notes")?,
        })
    }
}

impl FromJson for CoefficientSet {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(CoefficientSet {
            format: o.req("format")?,
            version: o.req("version")?,
            model: o.req("model")?,
            angle_unit: o.or("angle_unit", AngleUnit::Deg)?,
            parameters: o.req("parameters")?,
            tolerance_deg: o.opt("tolerance_deg")?,
            fit: o.opt("fit")?,
            created: o.opt("created")?,
            instruments: o.or("instruments", Instruments::default())?,
        })
    }
}

impl FromJson for ShareState {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        let s = |k: &str| o.or(k, String::new());
        Ok(ShareState {
            v: o.or("v", 0)?,
            mode: s("mode")?,
            points: s("points")?,
            readings: s("readings")?,
            references: s("references")?,
            options: o.or("options", TextOptions::default())?,
            model: s("model")?,
            model_chosen: o.or("model_chosen", false)?,
            coefficients: o.opt("coefficients")?,
            apply_text: s("apply_text")?,
            lang: s("lang")?,
            instruments: o.or("instruments", Instruments::default())?,
            apply_kind: o.or("apply_kind", ReadingKind::Angles)?,
            apply_unit: o.or("apply_unit", AngleUnit::Deg)?,
        })
    }
}

impl FromJson for SynthParams {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        let d = SynthParams::default();
        Ok(SynthParams {
            poses: o.or("poses", d.poses)?,
            tilt_range_deg: o.or("tilt_range_deg", d.tilt_range_deg)?,
            delta_alpha_deg: o.or("delta_alpha_deg", d.delta_alpha_deg)?,
            delta_beta_deg: o.or("delta_beta_deg", d.delta_beta_deg)?,
            psi_deg: o.or("psi_deg", d.psi_deg)?,
            scale: o.or("scale", d.scale)?,
            reflectors: o.or("reflectors", d.reflectors)?,
            half_width_m: o.or("half_width_m", d.half_width_m)?,
            half_height_m: o.or("half_height_m", d.half_height_m)?,
            point_sigma_mm: o.or("point_sigma_mm", d.point_sigma_mm)?,
            reading_sigma_deg: o.or("reading_sigma_deg", d.reading_sigma_deg)?,
            azimuth_deg: o.or("azimuth_deg", d.azimuth_deg)?,
            centre_m: o.or("centre_m", d.centre_m)?,
            raw_tilts: o.or("raw_tilts", d.raw_tilts)?,
            seed: o.or("seed", d.seed)?,
        })
    }
}

impl FromJson for ReadingIn {
    #[cfg_attr(ship, optimize(size))]
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = Obj::new(v)?;
        Ok(ReadingIn {
            id: o
                .get("id")
                .map(pose_id)
                .transpose()
                .map_err(|e| format!("id: {e}"))?,
            reading: reading_members(&o)?,
        })
    }
}
