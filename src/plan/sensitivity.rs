//! Which instrument term decides a plan: the poses the tolerance needs with each term of
//! the survey and the inclinometer at a third of its value, the others kept. The term
//! whose third changes the number most decides it, and the plan says so with the numbers
//! ("the random part per prism decides this plan: 0.1 mm → 15 poses, 0.3 mm → 123").

use super::search::poses_needed;
use super::PlanInput;
use crate::format::num;
use crate::message;
use crate::message::Message;

/// One term at a third of its value, and the poses the tolerance then needs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct TermEffect {
    /// `angle_sigma_arcsec`, `distance_random_mm`, `distance_sigma_mm`, `point_sigma_mm`,
    /// `inclinometer_sigma_deg` or `distance_m` (the setting's own name).
    pub term: &'static str,
    /// The setting as planned, in its unit.
    pub value: f64,
    /// A third of it.
    pub third: f64,
    /// The poses the tolerance needs with the third (`null`: no number up to the limit).
    pub poses_needed: Option<usize>,
}

/// The words and unit of a term.
fn words(term: &str) -> (&'static str, &'static str) {
    match term {
        "angle_sigma_arcsec" => ("the total station's angle σ", "″"),
        "distance_random_mm" => ("the random part per prism", " mm"),
        "distance_sigma_mm" => ("the distance σ (all of it random per prism)", " mm"),
        "point_sigma_mm" => ("the σ per coordinate", " mm"),
        "inclinometer_sigma_deg" => ("the inclinometer σ", "°"),
        _ => ("the station distance", " m"),
    }
}

/// Each term's effect, and the message naming the one that decides the plan (`None` when
/// no term changes the number by a factor 1.5 or more).
pub fn sensitivity(
    base: &PlanInput,
    tolerance_deg: f64,
    limit: usize,
    needed: Option<usize>,
) -> (Vec<TermEffect>, Option<Message>) {
    let s = base.survey;
    let mut terms: Vec<(&'static str, f64)> = Vec::new();
    match s.point_sigma_mm {
        Some(p) => terms.push(("point_sigma_mm", p)),
        None => {
            terms.push(("angle_sigma_arcsec", s.angle_sigma_arcsec));
            match s.distance_random_mm {
                Some(r) => terms.push(("distance_random_mm", r)),
                None => terms.push(("distance_sigma_mm", s.distance_sigma_mm)),
            }
            terms.push(("distance_m", s.distance_m));
        }
    }
    terms.push(("inclinometer_sigma_deg", base.inclinometer_sigma_deg));
    let effects: Vec<TermEffect> = terms
        .into_iter()
        .filter(|(_, v)| v.is_finite() && *v > 0.0)
        .map(|(term, value)| {
            let mut input = base.clone();
            let third = value / 3.0;
            match term {
                "angle_sigma_arcsec" => input.survey.angle_sigma_arcsec = third,
                "distance_random_mm" => input.survey.distance_random_mm = Some(third),
                "distance_sigma_mm" => input.survey.distance_sigma_mm = third,
                "point_sigma_mm" => input.survey.point_sigma_mm = Some(third),
                "inclinometer_sigma_deg" => input.inclinometer_sigma_deg = third,
                _ => input.survey.distance_m = third,
            }
            TermEffect {
                term,
                value,
                third,
                poses_needed: poses_needed(&input, tolerance_deg, limit).ok(),
            }
        })
        .collect();
    // The factor a third of the term saves (none reachable now, some then: infinite).
    let factor = |e: &TermEffect| match (needed, e.poses_needed) {
        (Some(n), Some(t)) => n as f64 / t.max(1) as f64,
        (None, Some(_)) => f64::INFINITY,
        _ => 1.0,
    };
    let decider = effects
        .iter()
        .filter(|e| factor(e) >= 1.5)
        .max_by(|a, b| factor(a).total_cmp(&factor(b)));
    let message = decider.map(|e| {
        let (name, unit) = words(e.term);
        let count = |n: Option<usize>| match n {
            Some(n) => n.to_string(),
            None => format!("more than {limit}"),
        };
        message!(
            "plan_decided_by",
            "{term} decides this plan: {third}{unit} → {third_poses} poses, {value}{unit} → {poses} (a third of any other term changes it less)",
            term = name,
            third = num(round3(e.third)),
            unit,
            third_poses = count(e.poses_needed),
            value = num(round3(e.value)),
            poses = count(needed)
        )
    });
    (effects, message)
}

/// Three significant digits, for a setting as a person writes it.
fn round3(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let scale = 10f64.powi(2 - v.abs().log10().floor() as i32);
    (v * scale).round() / scale
}
