//! How the JS API's result shapes are written (README, "JS API"); the input shapes and
//! files are in `files_out.rs`. `Option` members are written as `null` unless noted
//! "omitted when absent".

use super::{ToJson, Writer};
use crate::apply::{Corrected, CorrectedOut};
use crate::dataset::{FrameKind, ReadingStats};
use crate::input::assemble::{Preview, PreviewGroup};
use crate::input::points::Grouping;
use crate::input::units::AngleUnit;
use crate::input::{ColumnOrder, PointsFormat, ReadingKind};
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
    #[cfg_attr(ship, optimize(size))]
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
    #[cfg_attr(ship, optimize(size))]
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
    #[cfg_attr(ship, optimize(size))]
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
    #[cfg_attr(ship, optimize(size))]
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
impl ToJson for Report {
    /// For a tape that wants columns, `poses` is a list built on demand
    /// ([`crate::json::Tape::ROWS`]) and `pose_columns` carries what plots of every pose
    /// need as `Float64Array`s: `reading_roll_deg`, `reading_pitch_deg`,
    /// `reference_roll_deg`, `reference_pitch_deg`, `reference_azimuth_deg` (NaN where
    /// none) and `used` (1 or 0).
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        let columns = w.wants_columns();
        w.object(|o| {
            o.field("poses", &PoseRows(&self.poses));
            if columns {
                o.field("pose_columns", &PoseColumns(&self.poses));
            }
            o.field("models", &self.models)
                .field("problems", &self.problems)
                .field("tolerance_deg", &self.tolerance_deg)
                .field("frame", &self.frame)
                .field("used_count", &self.used_count)
                .field("flag_threshold", &self.flag_threshold)
                .field("recommended", &self.recommended)
                .field("recommendation", &self.recommendation)
                .field("accuracy", &self.accuracy);
        });
    }
}

struct PoseRows<'a>(&'a [PoseReport]);

impl ToJson for PoseRows<'_> {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.rows(self.0);
    }
}

struct PoseColumns<'a>(&'a [PoseReport]);

impl ToJson for PoseColumns<'_> {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        let names = [
            "reading_roll_deg",
            "reading_pitch_deg",
            "reference_roll_deg",
            "reference_pitch_deg",
            "reference_azimuth_deg",
            "used",
        ];
        w.float_columns(names, self.0.len(), |c, i| {
            let Some(p) = self.0.get(i) else {
                return f64::NAN;
            };
            let value = match c {
                0 => p.reading.map(|r| r.roll_deg),
                1 => p.reading.map(|r| r.pitch_deg),
                2 => p.reference.map(|r| r.roll_deg),
                3 => p.reference.map(|r| r.pitch_deg),
                4 => p.reference.and_then(|r| r.azimuth_deg),
                _ => Some(if p.used { 1.0 } else { 0.0 }),
            };
            value.unwrap_or(f64::NAN)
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
