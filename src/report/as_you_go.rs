//! As you go: after each pose, whether a model's verdict shows the tolerance, and if not,
//! how many more poses, at which tilts, would show it with the scatter so far — the
//! verdict's own error model ([`super::accuracy::poses_to_show`]) solved for n, so the
//! count and the verdict never disagree. The tilts are the planner's spread
//! ([`crate::plan::suggested_tilts`]) over the range the poses so far cover.

use super::types::{ModelReport, MorePoses, PoseReport, RollPitch};
use crate::format::{fixed, num};
use crate::message;

/// The most tilts listed.
const LISTED: usize = 200;

/// The half-range the used poses' references cover per angle (at least 0.5°), degrees.
fn covered(poses: &[PoseReport]) -> RollPitch {
    let mut r = RollPitch::new(0.5, 0.5);
    for p in poses.iter().filter(|p| p.used) {
        if let Some(a) = &p.reference {
            r.roll_deg = r.roll_deg.max(a.roll_deg.abs());
            r.pitch_deg = r.pitch_deg.max(a.pitch_deg.abs());
        }
    }
    r
}

/// Fills `more_poses` of every model with a verdict that the target can have.
pub fn fill(
    models: &mut [ModelReport],
    poses: &[PoseReport],
    n: usize,
    tolerance_deg: f64,
    expected: RollPitch,
    incl_sigma_deg: f64,
    weights: &super::verdict::Weights,
) {
    let range = covered(poses);
    let tol = num(tolerance_deg);
    for m in models.iter_mut() {
        if !m.ok || m.implausible.is_some() || m.insufficient.is_some() {
            continue;
        }
        let Some(verdict) = &m.verdict else { continue };
        let more = if verdict.code == "verdict_within" {
            MorePoses {
                count: Some(0),
                tilts_deg: Vec::new(),
                message: message!(
                    "more_poses_shown",
                    "{tolerance_deg}° is shown with these {poses} poses: no more are needed",
                    tolerance_deg = tol.clone(),
                    poses = n
                ),
            }
        } else {
            match super::accuracy::poses_to_show(
                Some(&*m),
                n,
                tolerance_deg,
                expected,
                incl_sigma_deg,
                weights,
            ) {
                Some(total) if total.is_finite() && total < 1e9 => {
                    let total = total as usize;
                    let count = total.saturating_sub(n).max(1);
                    MorePoses {
                        count: Some(count),
                        tilts_deg: if count <= LISTED {
                            crate::plan::suggested_tilts(count, range)
                        } else {
                            Vec::new()
                        },
                        message: message!(
                            "more_poses_needed",
                            "Not shown yet: about {count} more poses ({total} in all), spread over ±{roll_deg}° roll and ±{pitch_deg}° pitch, would show {tolerance_deg}° with the scatter so far",
                            count,
                            total = count + n,
                            roll_deg = fixed(range.roll_deg, 1),
                            pitch_deg = fixed(range.pitch_deg, 1),
                            tolerance_deg = tol.clone()
                        ),
                    }
                }
                _ => MorePoses {
                    count: None,
                    tilts_deg: Vec::new(),
                    message: message!(
                        "more_poses_cannot",
                        "More poses cannot show {tolerance_deg}°: the reading's own noise and the scatter the settings do not explain already reach it",
                        tolerance_deg = tol.clone()
                    ),
                },
            }
        };
        m.more_poses = Some(more);
    }
}
