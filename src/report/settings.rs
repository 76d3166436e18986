//! Data-set settings with their defaults, validated.

use crate::dataset::{FrameKind, Settings, SurveyAccuracy};
use crate::message;
use crate::problem::{Input, Problem};

pub use crate::dataset::{
    DEFAULT_INCLINOMETER_SIGMA_DEG, DEFAULT_RIGID_TOLERANCE_MM, DEFAULT_TOLERANCE_DEG,
};

/// Settings after defaults and validation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolved {
    pub tolerance_deg: f64,
    pub frame: FrameKind,
    pub survey: SurveyAccuracy,
    pub inclinometer_sigma_deg: f64,
    pub reference_sigma_deg: f64,
    pub rigid_tolerance_mm: f64,
    /// The user has confirmed a sensor axis mounted reversed (no mirror warning).
    pub sensor_reversed_confirmed: bool,
    /// The random part per prism the run measured (said beside the accuracy).
    pub random_part_measured: Option<crate::quality::RandomPartEstimate>,
}

/// What a number setting must be.
#[derive(Clone, Copy)]
enum Range {
    PositiveDeg,
    NonNegativeDeg,
    PositiveMm,
}

fn pick(
    value: Option<f64>,
    default: f64,
    field: &str,
    range: Range,
    problems: &mut Vec<Problem>,
) -> f64 {
    let allow_zero = matches!(range, Range::NonNegativeDeg);
    match value {
        None => default,
        Some(v) if v.is_finite() && (v > 0.0 || (allow_zero && v == 0.0)) => v,
        Some(_) => {
            let default_text = crate::format::num(default);
            let m = match range {
                Range::PositiveDeg => message!(
                    "setting_positive_deg",
                    "{field} must be a positive number of degrees; using the default {default}",
                    field,
                    default = default_text
                ),
                Range::NonNegativeDeg => message!(
                    "setting_nonnegative_deg",
                    "{field} must be a number of degrees ≥ 0; using the default {default}",
                    field,
                    default = default_text
                ),
                Range::PositiveMm => message!(
                    "setting_positive_mm",
                    "{field} must be a positive number of millimetres; using the default {default}",
                    field,
                    default = default_text
                ),
            };
            problems.push(Problem::new(m).input(Input::Options).field(field));
            default
        }
    }
}

/// Applies defaults; out-of-range values are reported and replaced by the default.
pub fn resolve(s: &Settings, problems: &mut Vec<Problem>) -> Resolved {
    let survey = match s.survey {
        None => SurveyAccuracy::default(),
        Some(acc) => match acc.validate() {
            Ok(()) => acc,
            Err(msg) => {
                problems.push(
                    Problem::new(msg.defaults_used())
                        .input(Input::Options)
                        .field("survey"),
                );
                SurveyAccuracy::default()
            }
        },
    };
    Resolved {
        tolerance_deg: pick(
            s.tolerance_deg,
            DEFAULT_TOLERANCE_DEG,
            "tolerance_deg",
            Range::PositiveDeg,
            problems,
        ),
        frame: s.frame.unwrap_or_default(),
        survey,
        inclinometer_sigma_deg: pick(
            s.inclinometer_sigma_deg,
            DEFAULT_INCLINOMETER_SIGMA_DEG,
            "inclinometer_sigma_deg",
            Range::NonNegativeDeg,
            problems,
        ),
        reference_sigma_deg: pick(
            s.reference_sigma_deg,
            0.0,
            "reference_sigma_deg",
            Range::NonNegativeDeg,
            problems,
        ),
        sensor_reversed_confirmed: s.sensor_reversed_confirmed.unwrap_or(false),
        random_part_measured: s.random_part_measured,
        rigid_tolerance_mm: pick(
            s.rigid_tolerance_mm,
            DEFAULT_RIGID_TOLERANCE_MM,
            "rigid_tolerance_mm",
            Range::PositiveMm,
            problems,
        ),
    }
}
