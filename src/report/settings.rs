//! Data-set settings with their defaults, validated.

use crate::dataset::{FrameKind, Settings, SurveyAccuracy};
use crate::problem::Problem;

/// Default pass/fail tolerance, degrees (the paper's claimed accuracy).
pub const DEFAULT_TOLERANCE_DEG: f64 = 0.02;
/// Default inclinometer σ, degrees (half the 0.01° resolution of the paper's SST-460).
pub const DEFAULT_INCLINOMETER_SIGMA_DEG: f64 = 0.005;
/// Default rigid-target tolerance, millimetres.
pub const DEFAULT_RIGID_TOLERANCE_MM: f64 = 2.0;

/// Settings after defaults and validation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolved {
    pub tolerance_deg: f64,
    pub frame: FrameKind,
    pub survey: SurveyAccuracy,
    pub inclinometer_sigma_deg: f64,
    pub reference_sigma_deg: f64,
    pub rigid_tolerance_mm: f64,
}

fn pick(
    value: Option<f64>,
    default: f64,
    allow_zero: bool,
    field: &str,
    what: &str,
    problems: &mut Vec<Problem>,
) -> f64 {
    match value {
        None => default,
        Some(v) if v.is_finite() && (v > 0.0 || (allow_zero && v == 0.0)) => v,
        Some(_) => {
            problems.push(
                Problem::new(format!(
                    "{field} must be {what}; using the default {}",
                    crate::text::num(default)
                ))
                .input("options")
                .field(field),
            );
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
                    Problem::new(format!("{msg}; using the defaults"))
                        .input("options")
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
            false,
            "tolerance_deg",
            "a positive number of degrees",
            problems,
        ),
        frame: s.frame.unwrap_or_default(),
        survey,
        inclinometer_sigma_deg: pick(
            s.inclinometer_sigma_deg,
            DEFAULT_INCLINOMETER_SIGMA_DEG,
            true,
            "inclinometer_sigma_deg",
            "a number of degrees ≥ 0",
            problems,
        ),
        reference_sigma_deg: pick(
            s.reference_sigma_deg,
            0.0,
            true,
            "reference_sigma_deg",
            "a number of degrees ≥ 0",
            problems,
        ),
        rigid_tolerance_mm: pick(
            s.rigid_tolerance_mm,
            DEFAULT_RIGID_TOLERANCE_MM,
            false,
            "rigid_tolerance_mm",
            "a positive number of millimetres",
            problems,
        ),
    }
}
