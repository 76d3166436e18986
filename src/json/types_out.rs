//! How the tool's types are written as JSON: the JS API's result shapes (README, "JS
//! API") and the files. `Option` members are written as `null` unless noted "omitted
//! when absent" (the input shapes, so that they read back unchanged).

use super::{Members, ToJson, Writer};
use crate::apply::{Corrected, CorrectedOut};
use crate::coefficient_set::{CoefficientSet, FitSummary, Instruments, SetParameters};
use crate::dataset::{
    Dataset, FrameKind, PoseInput, Reading, ReadingStats, ReferenceAngles, Reflectors, Settings,
    SurveyAccuracy,
};
use crate::input::assemble::{Preview, PreviewGroup};
use crate::input::points::Grouping;
use crate::input::units::AngleUnit;
use crate::input::{ColumnOrder, PointsFormat, ReadingKind, TextOptions};
use crate::models::m0::M0Params;
use crate::models::m1::M1Params;
use crate::models::m2::M2Params;
use crate::models::m3::M3Params;
use crate::models::m4::M4Params;
use crate::models::Parameters;
use crate::problem::Problem;
use crate::quality::RigidCheck;
use crate::report::{
    Accuracy, AnglePair, Flag, ModelReport, PerAngle, PoseReport, ReferenceOut, Report, SigmaOut,
    TiltsOut,
};
use crate::share::ShareState;
use crate::synth::{SynthData, SynthParams, SynthPose};

/// `impl ToJson` writing the listed fields under their own names, in order.
macro_rules! json_fields {
    ($t:ty { $($f:ident),* $(,)? }) => {
        impl ToJson for $t {
            fn write_json(&self, w: &mut Writer) {
                w.object(|o| {
                    $(o.field(stringify!($f), &self.$f);)*
                });
            }
        }
    };
}

/// `impl ToJson` for a unit-only enum written as fixed strings.
macro_rules! json_names {
    ($t:ty { $($v:path => $s:literal),* $(,)? }) => {
        impl ToJson for $t {
            fn write_json(&self, w: &mut Writer) {
                let s: &str = match self { $($v => $s,)* };
                s.write_json(w);
            }
        }
    };
}

json_names!(FrameKind { FrameKind::ThreePoint => "three_point", FrameKind::FourPoint => "four_point" });
json_names!(AngleUnit {
    AngleUnit::Deg => "deg", AngleUnit::Gon => "gon", AngleUnit::Dms => "dms",
    AngleUnit::DddMmss => "ddd_mmss", AngleUnit::Mrad => "mrad", AngleUnit::Arcsec => "arcsec",
});
json_names!(ColumnOrder { ColumnOrder::ENH => "ENH", ColumnOrder::NEH => "NEH" });
json_names!(PointsFormat { PointsFormat::Auto => "auto", PointsFormat::Table => "table", PointsFormat::Gsi => "gsi" });
json_names!(ReadingKind { ReadingKind::Angles => "angles", ReadingKind::Tilts => "tilts" });
json_names!(Grouping { Grouping::ById => "by_id", Grouping::ByOrder => "by_order" });

impl ToJson for Problem {
    /// `input`, `line`, `pose`, `field` omitted when absent.
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.some("input", &self.input)
                .some("line", &self.line)
                .some("pose", &self.pose)
                .some("field", &self.field)
                .field("message", &self.message);
        });
    }
}

json_fields!(AnglePair {
    roll_deg,
    pitch_deg
});
json_fields!(PerAngle { roll, pitch });
json_fields!(ReferenceOut {
    roll_deg,
    pitch_deg,
    azimuth_deg
});
json_fields!(SigmaOut {
    roll_deg,
    pitch_deg,
    azimuth_deg
});
json_fields!(TiltsOut {
    tilt_x_deg,
    tilt_y_deg
});
json_fields!(RigidCheck {
    max_deviation_mm,
    worst_pair,
    suspect,
    ok
});
json_fields!(ReadingStats {
    count,
    std_deg,
    se_deg,
    rejected
});
json_fields!(PoseReport {
    id,
    reference,
    reading,
    tilts,
    used,
    excluded,
    four_vs_three_deg,
    reference_sigma_deg,
    rigid,
    reading_stats,
    problems,
});
json_fields!(Flag {
    index,
    pose,
    angle,
    statistic,
    test
});
json_fields!(M0Params {
    b1_deg,
    b2_deg,
    se_b1_deg,
    se_b2_deg
});
json_fields!(M1Params {
    delta_alpha_deg,
    delta_beta_deg,
    se_delta_alpha_deg,
    se_delta_beta_deg,
    delta,
    delta_exact
});
json_fields!(M2Params {
    k1,
    b1_deg,
    k2,
    b2_deg,
    se_k1,
    se_b1_deg,
    se_k2,
    se_b2_deg,
    r2_roll,
    r2_pitch
});
json_fields!(M3Params {
    K,
    b_deg,
    psi_deg,
    se_K,
    se_b_deg,
    r2_roll,
    r2_pitch
});
json_fields!(M4Params {
    delta_alpha_deg,
    delta_beta_deg,
    psi_deg,
    se_delta_alpha_deg,
    se_delta_beta_deg,
    se_psi_deg
});

impl ToJson for Parameters {
    /// The model's own parameter object (no tag: `models[i].id` says which).
    fn write_json(&self, w: &mut Writer) {
        match self {
            Parameters::M0(p) => p.write_json(w),
            Parameters::M1(p) => p.write_json(w),
            Parameters::M2(p) => p.write_json(w),
            Parameters::M3(p) => p.write_json(w),
            Parameters::M4(p) => p.write_json(w),
        }
    }
}

/// A per-pose column of angle pairs: an array of `{roll_deg, pitch_deg}` or null, or, for
/// a tape that wants columns, `{roll_deg: Float64Array, pitch_deg: Float64Array}` with
/// NaN where a pose has none.
struct PairColumn<'a>(&'a [Option<AnglePair>]);

impl ToJson for PairColumn<'_> {
    fn write_json(&self, w: &mut Writer) {
        if !w.wants_columns() {
            return self.0.write_json(w);
        }
        w.float_columns(["roll_deg", "pitch_deg"], self.0.len(), |c, i| {
            match self.0.get(i).copied().flatten() {
                Some(p) if c == 0 => p.roll_deg,
                Some(p) => p.pitch_deg,
                None => f64::NAN,
            }
        });
    }
}

impl ToJson for ModelReport {
    /// The per-pose pairs as columns when the writer asks for them.
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("id", &self.id)
                .field("name", &self.name)
                .field("ok", &self.ok)
                .field("parameters", &self.parameters)
                .field("parameters_all_poses", &self.parameters_all_poses)
                .field("coefficient_set", &self.coefficient_set)
                .field("corrected", &PairColumn(&self.corrected))
                .field("residuals", &PairColumn(&self.residuals))
                .field("loo_residuals", &PairColumn(&self.loo_residuals))
                .field("rms_deg", &self.rms_deg)
                .field("max_abs_deg", &self.max_abs_deg)
                .field("loo_rms_deg", &self.loo_rms_deg)
                .field("loo_max_abs_deg", &self.loo_max_abs_deg)
                .field("gof", &self.gof)
                .field("gof_per_angle", &self.gof_per_angle)
                .field("parameter_count", &self.parameter_count)
                .field("pass", &self.pass)
                .field("loo_pass", &self.loo_pass)
                .field("flags", &self.flags)
                .field("notes", &self.notes);
        });
    }
}
json_fields!(Accuracy {
    reference_sigma_deg,
    inclinometer_sigma_deg,
    expected_sigma_deg,
    measurable,
    message
});
json_fields!(Report {
    poses,
    models,
    problems,
    tolerance_deg,
    frame,
    used_count,
    flag_threshold,
    recommended,
    recommendation,
    accuracy,
});

impl ToJson for SetParameters {
    /// Only the model's parameters (absent ones omitted).
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.some("b1", &self.b1)
                .some("b2", &self.b2)
                .some("k1", &self.k1)
                .some("k2", &self.k2)
                .some("K", &self.K)
                .some("b", &self.b)
                .some("delta_alpha", &self.delta_alpha)
                .some("delta_beta", &self.delta_beta)
                .some("psi", &self.psi);
        });
    }
}

json_fields!(FitSummary {
    poses,
    rms_deg,
    max_abs_deg,
    loo_rms_deg,
    loo_max_abs_deg,
    pass,
    gof
});
json_fields!(Instruments {
    inclinometer,
    total_station,
    target,
    operator,
    notes
});

impl ToJson for CoefficientSet {
    /// `tolerance_deg`, `fit`, `created` omitted when absent.
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("format", &self.format)
                .field("version", &self.version)
                .field("model", &self.model)
                .field("angle_unit", &self.angle_unit)
                .field("parameters", &self.parameters)
                .some("tolerance_deg", &self.tolerance_deg)
                .some("fit", &self.fit)
                .some("created", &self.created)
                .field("instruments", &self.instruments);
        });
    }
}

json_fields!(PreviewGroup { pose, lines });
json_fields!(Preview {
    points_format,
    points_separator,
    points_header,
    points_columns,
    grouping,
    points_read,
    groups,
    reading_lines,
    reading_poses,
    reading_columns,
    reading_unit,
    reference_unit,
});

/// The settings members (absent ones omitted), flat inside the enclosing object.
fn settings_members(s: &Settings, o: &mut Members) {
    o.some("tolerance_deg", &s.tolerance_deg)
        .some("frame", &s.frame)
        .some("survey", &s.survey)
        .some("inclinometer_sigma_deg", &s.inclinometer_sigma_deg)
        .some("reference_sigma_deg", &s.reference_sigma_deg)
        .some("rigid_tolerance_mm", &s.rigid_tolerance_mm);
}

impl ToJson for SurveyAccuracy {
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("angle_sigma_arcsec", &self.angle_sigma_arcsec)
                .field("distance_sigma_mm", &self.distance_sigma_mm)
                .field("distance_ppm", &self.distance_ppm)
                .field("distance_m", &self.distance_m)
                .some("station_enh", &self.station_enh)
                .some("point_sigma_mm", &self.point_sigma_mm);
        });
    }
}

impl ToJson for Settings {
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| settings_members(self, o));
    }
}

impl ToJson for Reflectors {
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("a", &self.a)
                .field("b", &self.b)
                .field("c", &self.c)
                .some("d", &self.d);
        });
    }
}

json_fields!(ReferenceAngles {
    roll_deg,
    pitch_deg
});

/// The reading's two members, flat inside the enclosing object.
fn reading_members(r: &Reading, o: &mut Members) {
    match *r {
        Reading::Angles {
            roll_deg,
            pitch_deg,
        } => o
            .field("roll_deg", &roll_deg)
            .field("pitch_deg", &pitch_deg),
        Reading::Tilts {
            tilt_x_deg,
            tilt_y_deg,
        } => o
            .field("tilt_x_deg", &tilt_x_deg)
            .field("tilt_y_deg", &tilt_y_deg),
    };
}

impl ToJson for Reading {
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| reading_members(self, o));
    }
}

impl ToJson for PoseInput {
    /// `reflectors`, `reference`, `reading_stats` omitted when absent, `excluded` when false.
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("id", &self.id)
                .some("reflectors", &self.reflectors)
                .some("reference", &self.reference)
                .field("inclinometer", &self.inclinometer);
            if self.excluded {
                o.field("excluded", &true);
            }
            o.some("reading_stats", &self.reading_stats);
        });
    }
}

impl ToJson for Dataset {
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("poses", &self.poses);
            settings_members(&self.settings, o);
        });
    }
}

impl ToJson for TextOptions {
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("columns", &self.columns)
                .field("points_format", &self.points_format)
                .field("reflectors", &self.reflectors)
                .field("reading_unit", &self.reading_unit)
                .field("reference_unit", &self.reference_unit)
                .field("reading_kind", &self.reading_kind);
            settings_members(&self.settings, o);
            o.field("excluded", &self.excluded);
        });
    }
}

json_fields!(ShareState {
    v,
    mode,
    points,
    readings,
    references,
    options,
    model,
    model_chosen,
    coefficients,
    apply_text,
    lang,
    instruments,
    apply_kind,
    apply_unit,
});

json_fields!(SynthParams {
    poses,
    tilt_range_deg,
    delta_alpha_deg,
    delta_beta_deg,
    psi_deg,
    scale,
    reflectors,
    half_width_m,
    half_height_m,
    point_sigma_mm,
    reading_sigma_deg,
    azimuth_deg,
    centre_m,
    raw_tilts,
    seed,
});
json_fields!(SynthPose {
    id,
    roll_deg,
    pitch_deg,
    azimuth_deg,
    points,
    reading
});
json_fields!(SynthData {
    poses,
    points_text,
    readings_text,
    params
});

json_fields!(CorrectedOut {
    id,
    reading,
    roll_deg,
    pitch_deg,
    problem
});
json_fields!(Corrected {
    model,
    corrected,
    problems
});
