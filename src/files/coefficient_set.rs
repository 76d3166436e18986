//! The coefficient-set file (JSON): a fitted model's coefficients with their context,
//! exported from a fit and loaded by verify and apply. Documented in the README.

use crate::angles::RollPitch;
use crate::format::fixed;
use crate::message;
use crate::message::Message;
use crate::models::{psi_from_k, Coefficients, ModelId};
use crate::readings::ReadingKind;
use crate::text::units::AngleUnit;
use nalgebra::{Matrix2, Vector2};

/// The value of the `format` field.
pub const FORMAT: &str = "inclinocal-coefficients";
/// The version written: 3, which says how its readings are read (`readings`).
pub const VERSION: u32 = 3;
/// The versions read: 1 (the fit statistics as `[roll, pitch]` arrays), 2 (as
/// `{ roll_deg, pitch_deg }`) and 3 (with `readings`). Versions 1 and 2 do not say how
/// their readings are read: they are read with the settings, and that is said.
pub const VERSIONS_READ: [u32; 3] = [1, 2, 3];

/// How the readings a set corrects are read, as they were read for the fit: what the two
/// columns hold, their order, their unit, and whether a reversed sensor axis was
/// confirmed. Apply, verify and `correct` read with it unless told otherwise, and refuse
/// a setting that contradicts it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ReadingConvention {
    /// `"angles"` (α′, β′) or `"tilts"` (raw θx, θy).
    pub reading_kind: ReadingKind,
    /// The unit the readings were given in (`deg`, `gon`, `dms`, `ddd_mmss`, `mrad`,
    /// `arcsec`).
    pub reading_unit: AngleUnit,
    /// The two reading columns in order: `["roll", "pitch"]` for angles, `["tilt_x",
    /// "tilt_y"]` for tilts (the only orders this tool reads).
    pub axis_order: AxisOrder,
    /// A sensor axis mounted reversed was confirmed for the fit.
    #[serde(default)]
    pub sensor_reversed_confirmed: bool,
}

/// The order of the two reading columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum AxisOrder {
    /// Roll α′ then pitch β′.
    RollPitch,
    /// θx then θy.
    TiltXTiltY,
}

impl ReadingConvention {
    /// The convention of readings of `kind` in `unit`, in the order this tool reads them.
    pub fn new(kind: ReadingKind, unit: AngleUnit, sensor_reversed_confirmed: bool) -> Self {
        ReadingConvention {
            reading_kind: kind,
            reading_unit: unit,
            axis_order: match kind {
                ReadingKind::Angles => AxisOrder::RollPitch,
                ReadingKind::Tilts => AxisOrder::TiltXTiltY,
            },
            sensor_reversed_confirmed,
        }
    }

    /// In words: `raw tilts θx, θy in degrees`.
    pub fn describe(&self) -> String {
        describe_reading(self.reading_kind, self.reading_unit)
    }
}

/// `angles α′, β′ in degrees` / `raw tilts θx, θy in gon`.
pub fn describe_reading(kind: ReadingKind, unit: AngleUnit) -> String {
    format!("{} in {}", kind_words(kind), unit.label())
}

/// How readings are to be read for a set: its convention where it has one, the given
/// kind and unit where they agree with it (or it has none). `Err` when a given kind or
/// unit contradicts the set's: nothing may then be computed.
///
/// `given` is `None` for a kind or unit not set by the caller (the set's is used; for a
/// set without a convention, angles in degrees). The `Ok` carries a note for a set that
/// does not say how its readings are read.
pub fn reading_convention(
    set: &CoefficientSet,
    kind: Option<ReadingKind>,
    unit: Option<AngleUnit>,
) -> Result<(ReadingKind, AngleUnit, Option<Message>), Message> {
    let Some(c) = set.readings else {
        let k = kind.unwrap_or_default();
        let u = unit.unwrap_or_default();
        return Ok((
            k,
            u,
            Some(message!(
                "set_convention_unknown",
                "this coefficient set (version {version}) does not say how its readings are read: they are read as {kind} in {unit}, as set; check that the set was fitted on readings like these",
                version = set.version,
                kind = kind_words(k),
                unit = u.label()
            )),
        ));
    };
    if c.axis_order != ReadingConvention::new(c.reading_kind, c.reading_unit, false).axis_order {
        return Err(message!(
            "set_axis_order",
            "the coefficient set's readings are {kind} in an order this tool does not read (it reads roll then pitch, or θx then θy): nothing is computed",
            kind = kind_words(c.reading_kind)
        ));
    }
    let k = kind.unwrap_or(c.reading_kind);
    let u = unit.unwrap_or(c.reading_unit);
    if k != c.reading_kind || u != c.reading_unit {
        return Err(message!(
            "set_convention_conflict",
            "the coefficient set was fitted on {set_kind} in {set_unit}, but the readings are set as {kind} in {unit}: nothing is computed. Set \"Readings are\" and the unit as the set says, or load the set fitted on readings like these",
            set_kind = kind_words(c.reading_kind),
            set_unit = c.reading_unit.label(),
            kind = kind_words(k),
            unit = u.label()
        ));
    }
    Ok((k, u, None))
}

/// `angles α′, β′` / `raw tilts θx, θy`.
fn kind_words(kind: ReadingKind) -> &'static str {
    match kind {
        ReadingKind::Angles => "angles α′, β′",
        ReadingKind::Tilts => "raw tilts θx, θy",
    }
}

/// Model parameters in `angle_unit` (k and K dimensionless). Only those of the model
/// are present.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[allow(non_snake_case)]
pub struct SetParameters {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b1: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k1: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub K: Option<[[f64; 2]; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_alpha: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_beta: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub psi: Option<f64>,
}

/// Fit statistics stored with the coefficients (degrees): written as
/// `{ roll_deg, pitch_deg }`, read in that shape or as version 1's `[roll, pitch]`.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FitSummary {
    #[serde(default)]
    pub poses: usize,
    #[serde(default, deserialize_with = "stored_pair")]
    pub rms_deg: Option<RollPitch>,
    #[serde(default, deserialize_with = "stored_pair")]
    pub max_abs_deg: Option<RollPitch>,
    #[serde(default, deserialize_with = "stored_pair")]
    pub loo_rms_deg: Option<RollPitch>,
    #[serde(default, deserialize_with = "stored_pair")]
    pub loo_max_abs_deg: Option<RollPitch>,
    pub pass: Option<bool>,
    pub gof: Option<f64>,
}

/// A fit statistic as either version stores it.
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum StoredPair {
    Named(RollPitch),
    /// Version 1: `[roll, pitch]`.
    Array([f64; 2]),
}

fn stored_pair<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<RollPitch>, D::Error> {
    use serde::Deserialize;
    Ok(Option::<StoredPair>::deserialize(d)?.map(|p| match p {
        StoredPair::Named(p) => p,
        StoredPair::Array([r, p]) => RollPitch::new(r, p),
    }))
}

/// Free-text identifiers of the instruments and the job (each at most 1,000 characters in
/// a link or autosave).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct Instruments {
    /// Site or job name (left out of the file when empty).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub site: String,
    /// Date of the survey as typed (the page's date field writes `YYYY-MM-DD`; left out
    /// of the file when empty).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub survey_date: String,
    pub inclinometer: String,
    pub total_station: String,
    pub target: String,
    pub operator: String,
    pub notes: String,
}

/// The file.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct CoefficientSet {
    /// Always `"inclinocal-coefficients"`.
    pub format: String,
    /// File version: 3 written, 1 to 3 read.
    pub version: u32,
    /// `"M0"` … `"M4"`.
    pub model: String,
    /// Unit of the angular parameters; `deg` when absent.
    #[serde(default)]
    pub angle_unit: AngleUnit,
    pub parameters: SetParameters,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit: Option<FitSummary>,
    /// ISO 8601 date-time of the fit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub created: Option<String>,
    #[serde(default)]
    pub instruments: Instruments,
    /// How the readings it corrects are read, as for the fit (version 3; absent in
    /// versions 1 and 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub readings: Option<ReadingConvention>,
}

fn need(v: Option<f64>, name: &str) -> Result<f64, Message> {
    match v {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(message!(
            "parameter_not_finite",
            "parameter {name} is not a finite number",
            name
        )),
        None => Err(missing(name)),
    }
}

fn missing(name: &str) -> Message {
    message!("parameter_missing", "parameter {name} is missing", name)
}

impl CoefficientSet {
    /// The coefficients in radians; `Err` names what is wrong.
    pub fn coefficients(&self) -> Result<Coefficients, Message> {
        if self.format != FORMAT {
            return Err(message!(
                "set_format",
                "not a coefficient set: format must be \"{format}\"",
                format = FORMAT
            ));
        }
        if !VERSIONS_READ.contains(&self.version) {
            return Err(message!(
                "set_version",
                "coefficient-set version {version} is not supported (this tool reads versions {supported})",
                version = self.version,
                supported = "1, 2 and 3"
            ));
        }
        if matches!(self.angle_unit, AngleUnit::Dms | AngleUnit::DddMmss) {
            return Err(message!(
                "set_angle_unit",
                "angle_unit of a coefficient set must be deg, gon, mrad or arcsec"
            ));
        }
        let p = &self.parameters;
        let rad = |v: f64| self.angle_unit.to_deg(v).to_radians();
        let model = ModelId::parse(&self.model).ok_or_else(|| {
            message!(
                "set_model_unknown",
                "unknown model '{model}': expected M0 … M4",
                model = &self.model
            )
        })?;
        Ok(match model {
            ModelId::M0 => Coefficients::M0 {
                b1_rad: rad(need(p.b1, "b1")?),
                b2_rad: rad(need(p.b2, "b2")?),
            },
            ModelId::M1 => Coefficients::M1 {
                delta_alpha_rad: rad(need(p.delta_alpha, "delta_alpha")?),
                delta_beta_rad: rad(need(p.delta_beta, "delta_beta")?),
            },
            ModelId::M2 => Coefficients::M2 {
                k1: need(p.k1, "k1")?,
                b1_rad: rad(need(p.b1, "b1")?),
                k2: need(p.k2, "k2")?,
                b2_rad: rad(need(p.b2, "b2")?),
            },
            ModelId::M3 => {
                let k = p.K.ok_or_else(|| missing("K"))?;
                let b = p.b.ok_or_else(|| missing("b"))?;
                if k.iter().flatten().chain(b.iter()).any(|v| !v.is_finite()) {
                    return Err(message!(
                        "set_k_b_not_finite",
                        "parameters K and b must be finite numbers"
                    ));
                }
                Coefficients::M3 {
                    k: Matrix2::new(k[0][0], k[0][1], k[1][0], k[1][1]),
                    b_rad: Vector2::new(rad(b[0]), rad(b[1])),
                }
            }
            ModelId::M4 => Coefficients::M4 {
                delta_alpha_rad: rad(need(p.delta_alpha, "delta_alpha")?),
                delta_beta_rad: rad(need(p.delta_beta, "delta_beta")?),
                psi_rad: rad(need(p.psi, "psi")?),
            },
        })
    }

    /// A set (parameters in degrees) from coefficients.
    pub fn from_coefficients(c: &Coefficients) -> CoefficientSet {
        let d = f64::to_degrees;
        let mut p = SetParameters::default();
        match *c {
            Coefficients::M0 { b1_rad, b2_rad } => {
                p.b1 = Some(d(b1_rad));
                p.b2 = Some(d(b2_rad));
            }
            Coefficients::M1 {
                delta_alpha_rad,
                delta_beta_rad,
            } => {
                p.delta_alpha = Some(d(delta_alpha_rad));
                p.delta_beta = Some(d(delta_beta_rad));
            }
            Coefficients::M2 {
                k1,
                b1_rad,
                k2,
                b2_rad,
            } => {
                p.k1 = Some(k1);
                p.b1 = Some(d(b1_rad));
                p.k2 = Some(k2);
                p.b2 = Some(d(b2_rad));
            }
            Coefficients::M3 { k, b_rad } => {
                p.K = Some([[k[(0, 0)], k[(0, 1)]], [k[(1, 0)], k[(1, 1)]]]);
                p.b = Some([d(b_rad.x), d(b_rad.y)]);
                p.psi = Some(d(psi_from_k(&k)));
            }
            Coefficients::M4 {
                delta_alpha_rad,
                delta_beta_rad,
                psi_rad,
            } => {
                p.delta_alpha = Some(d(delta_alpha_rad));
                p.delta_beta = Some(d(delta_beta_rad));
                p.psi = Some(d(psi_rad));
            }
        }
        CoefficientSet {
            format: FORMAT.into(),
            version: VERSION,
            model: c.model().as_str().into(),
            angle_unit: AngleUnit::Deg,
            parameters: p,
            tolerance_deg: None,
            fit: None,
            created: None,
            instruments: Instruments::default(),
            readings: None,
        }
    }
}

/// The coefficients in words, angles in degrees: `k1 1.005962, b1 0.689335°, …`.
pub fn describe(c: &Coefficients) -> String {
    let p = CoefficientSet::from_coefficients(c).parameters;
    let angle = |name: &str, v: Option<f64>| v.map(|v| format!("{name} {}°", fixed(v, 6)));
    let plain = |name: &str, v: Option<f64>| v.map(|v| format!("{name} {}", fixed(v, 6)));
    [
        angle("δα", p.delta_alpha),
        angle("δβ", p.delta_beta),
        angle("ψ", p.psi),
        plain("k1", p.k1),
        angle("b1", p.b1),
        plain("k2", p.k2),
        angle("b2", p.b2),
        p.K.map(|k| {
            format!(
                "K [[{}, {}], [{}, {}]]",
                fixed(k[0][0], 6),
                fixed(k[0][1], 6),
                fixed(k[1][0], 6),
                fixed(k[1][1], 6)
            )
        }),
        p.b.map(|b| format!("b [{}°, {}°]", fixed(b[0], 6), fixed(b[1], 6))),
    ]
    .into_iter()
    .flatten()
    .collect::<Vec<_>>()
    .join(", ")
}
