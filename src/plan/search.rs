//! The searches over a plan's number of poses: the fewest that show a tolerance, and the
//! prediction against the number of poses (the page's plot).

use super::predict::predicted_95;
use super::{suggested_tilts, PlanInput, Z95};
use crate::angles::RollPitch;
use crate::message;
use crate::message::Message;

/// The most poses a plan considers (the cost of a prediction grows with them).
pub const POSES_LIMIT: usize = 10_000;

/// The fewest poses whose report can give a verdict for `plan.model`: 3 residual degrees
/// of freedom per angle beyond its parameters (`src/report/verdict.rs`).
pub fn minimum_poses(plan: &PlanInput) -> usize {
    let per_angle = match plan.model {
        crate::models::ModelId::M0 => 1.0,
        crate::models::ModelId::M2 => 2.0,
        crate::models::ModelId::M3 => 3.0,
        _ => 1.5,
    };
    (per_angle + 3.0f64).ceil() as usize
}

/// `base` with `n` poses spread by [`suggested_tilts`] over its range of use.
fn with_poses(base: &PlanInput, n: usize) -> PlanInput {
    PlanInput {
        tilts_deg: suggested_tilts(n, base.use_range_deg),
        ..base.clone()
    }
}

/// The smallest number of poses, spread by [`suggested_tilts`] over `base`'s range of use,
/// whose predicted 95 % error is within `tolerance_deg` on both angles, searched up to
/// `limit` (at most [`POSES_LIMIT`]) and never fewer than a verdict needs
/// ([`minimum_poses`]); `Err` with the reason when none is: the sensor's own noise
/// (1.96 σ_incl) already reaches the tolerance, or `limit` poses do not suffice.
///
/// The prediction falls as `σ_incl² + C/n` (the parameters' part): one prediction at 24
/// poses estimates the answer, a few around it bracket it, bisection finds it; each costs
/// one prediction, so the search is bounded by about 30 predictions of at most `limit`
/// poses.
pub fn poses_needed(base: &PlanInput, tolerance_deg: f64, limit: usize) -> Result<usize, Message> {
    if !(tolerance_deg.is_finite() && tolerance_deg > 0.0) {
        return Err(message!("plan_tolerance", "the tolerance must be positive"));
    }
    if Z95 * base.inclinometer_sigma_deg >= tolerance_deg {
        return Err(message!(
            "plan_sensor_noise",
            "no number of poses can show {tolerance_deg}°: one reading of the inclinometer alone errs by ±{floor_deg}° (95 %); a more precise inclinometer, or averaging readings in use, is needed",
            tolerance_deg = crate::format::num(tolerance_deg),
            floor_deg = crate::format::fixed(Z95 * base.inclinometer_sigma_deg, 4)
        ));
    }
    let limit = limit.min(POSES_LIMIT);
    let least = minimum_poses(base);
    let beyond = || {
        message!(
            "plan_poses_beyond",
            "{limit} poses would not show {tolerance_deg}°: the reference is too coarse for it (a closer station, a more precise total station or a larger reflector rectangle)",
            limit,
            tolerance_deg = crate::format::num(tolerance_deg)
        )
    };
    if limit < least {
        return Err(beyond());
    }
    let within = |n: usize| -> Result<bool, Message> {
        let p = predicted_95(&with_poses(base, n))?;
        Ok(p.roll_deg <= tolerance_deg && p.pitch_deg <= tolerance_deg)
    };
    // The estimate from the p/n law.
    let n0 = 24.clamp(least, limit);
    let p0 = predicted_95(&with_poses(base, n0))?;
    let incl2 = base.inclinometer_sigma_deg.powi(2);
    let room = (tolerance_deg / Z95).powi(2) - incl2;
    let law = [p0.roll_deg, p0.pitch_deg]
        .iter()
        .map(|p| ((p / Z95).powi(2) - incl2).max(0.0) * n0 as f64 / room)
        .fold(0.0f64, f64::max);
    let estimate = if law.is_finite() {
        (law.ceil() as usize).clamp(least, limit)
    } else {
        limit
    };
    // Bracket: `lo` does not show it (or is below the least), `hi` does.
    let (mut lo, mut hi);
    let mut step = (estimate / 16).max(1);
    if within(estimate)? {
        hi = estimate;
        loop {
            if hi <= least {
                lo = least - 1;
                break;
            }
            let cand = hi.saturating_sub(step).max(least);
            if within(cand)? {
                hi = cand;
                step *= 2;
            } else {
                lo = cand;
                break;
            }
        }
    } else {
        lo = estimate;
        loop {
            if lo >= limit {
                return Err(beyond());
            }
            let cand = (lo + step).min(limit);
            if within(cand)? {
                hi = cand;
                break;
            }
            lo = cand;
            step *= 2;
        }
    }
    while lo + 1 < hi {
        let mid = lo + (hi - lo) / 2;
        if within(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}

/// The predicted 95 % error for each number of poses in `poses` (each spread over the
/// range of use), `None` where the plan cannot be predicted (fewer than 3 poses, or more
/// than [`POSES_LIMIT`]).
pub fn curve(base: &PlanInput, poses: &[usize]) -> Vec<Option<RollPitch>> {
    poses
        .iter()
        .map(|&n| {
            (3..=POSES_LIMIT)
                .contains(&n)
                .then(|| predicted_95(&with_poses(base, n)).ok())
                .flatten()
        })
        .collect()
}
