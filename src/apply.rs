//! Apply: a coefficient set turns inclinometer readings into corrected angles.

use crate::dataset::Reading;
use crate::files::coefficient_set::CoefficientSet;
use crate::inclinometer::angles_from_tilts;
use crate::problem::Input;
use crate::problem::Problem;
use crate::readings::ReadingKind;
use crate::text::units::AngleUnit;

/// One reading to correct.
/// In JSON `{ id?, roll_deg, pitch_deg }` or `{ id?, tilt_x_deg, tilt_y_deg }`.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
pub struct ReadingIn {
    /// Optional label, echoed back (a number is turned into its text).
    #[serde(default, deserialize_with = "crate::dataset::optional_pose_id")]
    pub id: Option<crate::dataset::PoseId>,
    #[serde(flatten)]
    pub reading: Reading,
}

/// One corrected reading, degrees; `null` angles with a `problem` when it cannot be
/// corrected.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct CorrectedOut {
    pub id: Option<crate::dataset::PoseId>,
    /// The reading as angles α′, β′.
    pub reading: Option<crate::angles::RollPitch>,
    pub roll_deg: Option<f64>,
    pub pitch_deg: Option<f64>,
    pub problem: Option<crate::message::Message>,
}

/// Everything `correct` returns.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Corrected {
    pub model: Option<String>,
    pub corrected: Vec<CorrectedOut>,
    pub problems: Vec<Problem>,
}

fn one(c: &crate::models::Coefficients, r: &ReadingIn) -> CorrectedOut {
    let angles = match r.reading {
        Reading::Angles {
            roll_deg,
            pitch_deg,
        } => {
            if roll_deg.is_finite() && pitch_deg.is_finite() && roll_deg.abs() < 90.0 {
                Ok((roll_deg.to_radians(), pitch_deg.to_radians()))
            } else {
                Err(crate::message!(
                    "apply_reading_range",
                    "reading must be finite with |roll| < 90°"
                ))
            }
        }
        Reading::Tilts {
            tilt_x_deg,
            tilt_y_deg,
        } => angles_from_tilts(tilt_x_deg.to_radians(), tilt_y_deg.to_radians())
            .map_err(|e| e.message()),
    };
    let mut out = CorrectedOut {
        id: r.id.clone(),
        reading: None,
        roll_deg: None,
        pitch_deg: None,
        problem: None,
    };
    match angles {
        Ok((a, b)) => {
            out.reading = Some(crate::angles::RollPitch::new(
                a.to_degrees(),
                b.to_degrees(),
            ));
            match c.correct(a, b) {
                Some((x, y)) => {
                    out.roll_deg = Some(x.to_degrees());
                    out.pitch_deg = Some(y.to_degrees());
                }
                None => {
                    out.problem = Some(crate::message!(
                        "apply_undefined",
                        "the correction is not defined for this reading"
                    ))
                }
            }
        }
        Err(m) => out.problem = Some(m),
    }
    out
}

/// Corrects readings with a coefficient set.
pub fn correct(set: &CoefficientSet, readings: &[ReadingIn]) -> Corrected {
    match set.coefficients() {
        Ok(c) => Corrected {
            model: Some(set.model.clone()),
            corrected: readings.iter().map(|r| one(&c, r)).collect(),
            problems: Vec::new(),
        },
        Err(m) => Corrected {
            model: None,
            corrected: Vec::new(),
            problems: vec![Problem::new(m).input(Input::Coefficients)],
        },
    }
}

/// Corrects a pasted list (`id  v1  v2` per line, every line kept), read as `kind` in
/// `unit`; `None` for either: as the set says (its `readings`; angles in degrees for a
/// set that does not say, and that is a problem). A kind or unit that contradicts the
/// set's corrects nothing and is a problem naming both.
pub fn correct_text(
    set: &CoefficientSet,
    text: &str,
    kind: Option<ReadingKind>,
    unit: Option<AngleUnit>,
) -> Corrected {
    let mut problems = Vec::new();
    let (kind, unit) = match crate::files::coefficient_set::reading_convention(set, kind, unit) {
        Ok((k, u, note)) => {
            if let Some(n) = note {
                problems.push(Problem::new(n).input(Input::Coefficients));
            }
            (k, u)
        }
        Err(m) => {
            return Corrected {
                model: None,
                corrected: Vec::new(),
                problems: vec![Problem::new(m).input(Input::Coefficients)],
            }
        }
    };
    let names = match kind {
        ReadingKind::Angles => ["roll α′", "pitch β′"],
        ReadingKind::Tilts => ["θx", "θy"],
    };
    let rows = crate::readings::rows::parse_angle_rows(
        text,
        Input::Readings,
        names,
        unit,
        crate::readings::rows::Ids::Optional,
        &mut problems,
    );
    let readings: Vec<ReadingIn> = rows
        .into_iter()
        .map(|r| ReadingIn {
            id: Some(r.pose.into()),
            reading: kind.reading(r.values),
        })
        .collect();
    let mut out = correct(set, &readings);
    problems.append(&mut out.problems);
    out.problems = problems;
    out
}
