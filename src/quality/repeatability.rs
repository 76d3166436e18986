//! The random part per prism measured by the run: pose 1's prisms shot again without
//! turning away, their slope distances' pooled scatter.
//!
//! Each prism p is measured `nₚ` times in a row; the pooled variance
//! `s² = Σₚ Σᵢ (dₚᵢ − d̄ₚ)² / ν`, `ν = Σₚ (nₚ − 1)` degrees of freedom, estimates the
//! EDM's random part per measurement. Its 95 % interval is `s·√(ν/χ²₀.₉₇₅(ν))` to
//! `s·√(ν/χ²₀.₀₂₅(ν))`, the χ² quantiles by Wilson and Hilferty's cube-root
//! approximation (within 0.5 % of the tables from ν = 3). An EDM gives its distances to
//! 0.1 mm: a scatter below that resolution's own (0.1/√12 ≈ 0.03 mm) is taken as
//! [`FLOOR_MM`], and said. Shots in a row do not see what changes between sightings of
//! different prisms (their constants, their centring): the estimate is the instrument's
//! repeatability, the least the random part per prism can be.

use crate::format::fixed;
use crate::message;
use crate::message::Message;
use crate::stats::Z95;

/// The least random part per prism taken from repeated shots, millimetres: the scatter
/// of a distance rounded to 0.1 mm.
pub const FLOOR_MM: f64 = 0.03;
/// The most shots read per prism, and the most prisms.
const MAX_SHOTS: usize = 100;

pub use crate::dataset::RandomPartEstimate;

/// The χ² quantile of probability `p`'s normal `z` for `nu` degrees of freedom (Wilson and
/// Hilferty): `ν·(1 − 2/(9ν) + z·√(2/(9ν)))³`.
fn chi2(nu: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * nu);
    nu * (1.0 - a + z * a.sqrt()).powi(3)
}

/// The estimate from each prism's slope distances, metres (the prisms of pose 1 shot in a
/// row); `Err` when fewer than 3 degrees of freedom, or a distance is not a positive
/// finite number.
pub fn random_part_from_repeats(distances_m: &[Vec<f64>]) -> Result<RandomPartEstimate, Message> {
    if distances_m.len() > MAX_SHOTS || distances_m.iter().any(|d| d.len() > MAX_SHOTS) {
        return Err(message!(
            "repeats_too_many",
            "at most {max} prisms of {max} shots each are read",
            max = MAX_SHOTS
        ));
    }
    if distances_m
        .iter()
        .flatten()
        .any(|d| !(d.is_finite() && *d > 0.0))
    {
        return Err(message!(
            "repeats_not_distances",
            "a repeated shot's slope distance is not a positive number of metres"
        ));
    }
    let (mut ss, mut nu, mut shots, mut prisms) = (0.0, 0usize, 0usize, 0usize);
    for d in distances_m.iter().filter(|d| !d.is_empty()) {
        let mean = d.iter().sum::<f64>() / d.len() as f64;
        ss += d.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
        nu += d.len() - 1;
        shots += d.len();
        prisms += 1;
    }
    if nu < 3 {
        return Err(message!(
            "repeats_too_few",
            "{shots} shot(s) of {prisms} prism(s) give {nu} degree(s) of freedom: at least 3 are needed to estimate the random part per prism",
            shots,
            prisms,
            nu
        ));
    }
    let s_mm = (ss / nu as f64).sqrt() * 1000.0;
    let n = nu as f64;
    let est = s_mm.max(FLOOR_MM);
    Ok(RandomPartEstimate {
        distance_random_mm: est,
        low_mm: est * (n / chi2(n, Z95)).sqrt(),
        high_mm: est * (n / chi2(n, -Z95)).sqrt(),
        prisms,
        shots,
        degrees_of_freedom: nu,
    })
}

/// What a report or a plan says of the random part per prism it uses when the run
/// measured one: used (`random_part_measured_used`) or not (`random_part_measured_not_used`:
/// the setting differs).
pub fn random_part_note(
    survey: &crate::dataset::SurveyAccuracy,
    e: &RandomPartEstimate,
) -> Message {
    let used_mm = survey
        .point_sigma_mm
        .is_none()
        .then_some(survey.distance_random_mm)
        .flatten();
    let estimate = fixed(e.distance_random_mm, 2);
    let (low, high) = (fixed(e.low_mm, 2), fixed(e.high_mm, 2));
    if used_mm.is_some_and(|u| (u - e.distance_random_mm).abs() < 0.005) {
        message!(
            "random_part_measured_used",
            "the random part per prism, {estimate} mm, is the run's own measurement ({shots} shots of pose 1's {prisms} prisms; 95 %: {low}–{high} mm; their repeatability, the least it can be)",
            estimate,
            shots = e.shots,
            prisms = e.prisms,
            low,
            high
        )
    } else {
        message!(
            "random_part_measured_not_used",
            "the run measured a random part per prism of {estimate} mm (95 %: {low}–{high} mm); the setting {setting} is used instead",
            estimate,
            low,
            high,
            setting = match (survey.point_sigma_mm, survey.distance_random_mm) {
                (Some(p), _) => format!("of {} mm per coordinate", crate::format::num(p)),
                (None, Some(u)) => format!("{} mm", crate::format::num(u)),
                (None, None) => "(all of the distance σ per prism)".to_string(),
            }
        )
    }
}
