//! Where the station stands: the direction from the target to the station in the target's
//! own frame (x along a → b, y the screen's normal towards the station, z up), and which
//! view would need fewer poses.
//!
//! Seen head-on, a prism's depth along the normal — the quantity one of the two angles
//! rests on (the prisms a and c, or b and d, differ only in height) — is measured by the
//! EDM alone (its random part per prism, 0.3 mm by default). Seen obliquely, part of that
//! depth is measured by the angles instead (`D·σ_angle`, 0.15 mm at 30 m with 1″): when the
//! angles are the finer measurement, a station to the side of the target's axis needs
//! fewer poses. [`views`] predicts the poses needed at a few horizontal views and names
//! the best when it saves a third or more.

use super::search::poses_needed;
use super::PlanInput;
use crate::format::num;
use crate::message;
use crate::message::Message;
use nalgebra::Vector3;

/// The views [`views`] compares: degrees off the target's axis, horizontally.
pub const VIEWS_DEG: [f64; 5] = [0.0, 15.0, 30.0, 45.0, 60.0];

/// The poses a view needs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ViewEffect {
    /// The station's horizontal angle off the screen's normal, degrees.
    pub view_deg: f64,
    /// The poses the tolerance needs from there (`null`: no number up to the limit).
    pub poses_needed: Option<usize>,
}

/// The unit direction to a station `view_deg` to the side of the screen's normal (positive
/// towards b's side) and `elevation_deg` above the target's centre, in the target's frame.
pub fn direction(view_deg: f64, elevation_deg: f64) -> Vector3<f64> {
    let (v, e) = (view_deg.to_radians(), elevation_deg.to_radians());
    Vector3::new(e.cos() * v.sin(), e.cos() * v.cos(), e.sin())
}

/// The horizontal view and the elevation (degrees) of a direction in the target's frame.
pub fn angles_of(d: &Vector3<f64>) -> (f64, f64) {
    let h = d.x.hypot(d.y);
    (d.x.atan2(d.y).to_degrees(), d.z.atan2(h).to_degrees())
}

/// `Err` unless the view and elevation are numbers within ±80°.
pub fn check(view_deg: f64, elevation_deg: f64) -> Result<(), Message> {
    let ok = |v: f64| v.is_finite() && v.abs() <= 80.0;
    if ok(view_deg) && ok(elevation_deg) {
        Ok(())
    } else {
        Err(message!(
            "plan_view",
            "the station's view off the target's axis and its elevation must be numbers within ±80°"
        ))
    }
}

/// The poses needed at each of [`VIEWS_DEG`] (the plan's elevation kept), and the message
/// naming the view that needs a third fewer poses or more than the plan's own (`None`
/// when no view does).
pub fn views(
    base: &PlanInput,
    tolerance_deg: f64,
    limit: usize,
    needed: Option<usize>,
) -> (Vec<ViewEffect>, Option<Message>) {
    let own = base.station_direction.unwrap_or_else(Vector3::y);
    let (own_view, elevation) = angles_of(&own);
    let effects: Vec<ViewEffect> = VIEWS_DEG
        .iter()
        .map(|&view_deg| {
            // Head-on as the plan itself is (every prism seen along the normal).
            let head_on = view_deg == 0.0 && base.station_direction.is_none();
            let input = PlanInput {
                station_direction: (!head_on).then(|| direction(view_deg, elevation)),
                ..base.clone()
            };
            ViewEffect {
                view_deg,
                poses_needed: poses_needed(&input, tolerance_deg, limit).ok(),
            }
        })
        .collect();
    let better = |e: &&ViewEffect| match (needed, e.poses_needed) {
        (Some(n), Some(v)) => (v as f64) <= n as f64 * 2.0 / 3.0,
        (None, Some(_)) => true,
        _ => false,
    };
    let best = effects
        .iter()
        .filter(better)
        .min_by_key(|e| (e.poses_needed, (e.view_deg * 10.0) as i64));
    let message = best.map(|e| {
        let count = |n: Option<usize>| match n {
            Some(n) => n.to_string(),
            None => format!("more than {limit}"),
        };
        message!(
            "plan_view_fewer",
            "a station {view}° to the side of the target's axis would need {poses} poses ({own_poses} from {own_view}°): seen obliquely, part of each prism's depth is measured by the angles ({across} mm across the line of sight) rather than by the distance ({along} mm) — if the prisms can still be measured from there",
            view = num(e.view_deg),
            poses = count(e.poses_needed),
            own_poses = count(needed),
            own_view = num(own_view.abs().round()),
            across = crate::format::fixed(
                base.survey.distance_m * (base.survey.angle_sigma_arcsec / 3600.0).to_radians() * 1000.0,
                2
            ),
            along = crate::format::fixed(along_mm(base), 2)
        )
    });
    (effects, message)
}

/// The EDM's σ per prism along the line of sight, mm (as the reference's error model).
fn along_mm(base: &PlanInput) -> f64 {
    let s = base.survey;
    s.point_sigma_mm.unwrap_or(match s.distance_random_mm {
        Some(r) => r,
        None => s.distance_sigma_mm + s.distance_ppm * 1e-3 * s.distance_m,
    })
}
