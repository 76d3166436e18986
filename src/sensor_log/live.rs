//! The live inclinometer during a calibration run, read as the fit will read it: the
//! samples of the last seconds are "still" by the plateau rule the log uses
//! ([`crate::sensor_log::plateaus::detect`]), their mean is converted to angles α′, β′
//! exactly as a reading of that kind is converted for the fit
//! ([`crate::inclinometer::angles_from_tilts`] for raw tilts), and compared with the
//! plan's tilt for the pose in the same terms.

use crate::angles::RollPitch;
use crate::message;
use crate::message::Message;
use crate::readings::ReadingKind;
use crate::sensor_log::parse::Sample;
use crate::sensor_log::plateaus::detect;

/// A pose whose reading lies further from its planned tilt than this fraction of the
/// distance to the nearest other planned tilt is said before it is measured: it could as
/// well be that other pose.
pub const FAR_FRACTION: f64 = 0.5;

/// What the live reading is compared with.
#[derive(Debug, Clone, PartialEq, Default, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct LiveOptions {
    /// What the sensor's two values are (the readings setting): angles α′, β′ or raw
    /// tilts θx, θy.
    pub reading_kind: ReadingKind,
    /// The log's plateau rule: largest spread of either axis, degrees, > 0; default 0.05.
    pub spread_deg: Option<f64>,
    /// The log's plateau rule: shortest plateau, seconds, ≥ 0; default 3.
    pub min_duration_s: Option<f64>,
    /// The plan's tilts, degrees (target roll α and pitch β), in pose order.
    pub planned_deg: Vec<RollPitch>,
    /// The pose now, 0-based into `planned_deg`.
    pub pose_index: Option<usize>,
}

/// The live reading as the run shows it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LivePose {
    /// The last sample's two values as the sensor wrote them, degrees.
    pub last: [f64; 2],
    /// Mean of the samples of the last `min_duration_s` (or of the plateau they end),
    /// as written.
    pub mean: [f64; 2],
    /// That mean as angles α′, β′ (as the fit reads a reading of this kind), degrees;
    /// `null` when it cannot be converted (`problem` says why).
    pub angles_deg: Option<RollPitch>,
    /// The last `min_duration_s` form a plateau by the log's rule, ending now.
    pub still: bool,
    /// `angles_deg` − the planned tilt, degrees.
    pub delta_deg: Option<RollPitch>,
    /// The target, still, is far from its planned tilt (see [`FAR_FRACTION`]), with the
    /// numbers.
    pub far: Option<Message>,
    pub problem: Option<Message>,
}

/// The live reading of `samples` (times in seconds, non-decreasing; values in degrees);
/// `None` without a sample.
pub fn live_pose(samples: &[Sample], o: &LiveOptions) -> Option<LivePose> {
    let last = samples.last()?;
    let spread = o
        .spread_deg
        .filter(|v| v.is_finite() && *v > 0.0)
        .unwrap_or(0.05);
    let min_s = o
        .min_duration_s
        .filter(|v| v.is_finite() && *v >= 0.0)
        .unwrap_or(3.0);
    let t_last = last.t_s.unwrap_or(f64::NAN);
    // The samples of the last `min_s` seconds (all of them when times are missing).
    let from = samples
        .iter()
        .rposition(|s| s.t_s.is_some_and(|t| t < t_last - min_s))
        .map_or(0, |k| k + 1);
    let window = &samples[from..];
    // Still: the window (plus the sample just before it, so that a plateau of exactly
    // `min_s` is seen) is one plateau by the log's rule, ending at the last sample.
    let with_before = &samples[from.saturating_sub(1)..];
    let t_before: Vec<f64> = with_before
        .iter()
        .map(|s| s.t_s.unwrap_or(f64::NAN))
        .collect();
    let still = detect(with_before, &t_before, spread, min_s)
        .last()
        .is_some_and(|&(start, end)| end == with_before.len() && start <= 1);
    let n = window.len().max(1) as f64;
    let mean = [0, 1].map(|a| window.iter().map(|s| s.values[a]).sum::<f64>() / n);
    let (angles_deg, problem) = match o.reading_kind {
        ReadingKind::Angles => (Some(RollPitch::new(mean[0], mean[1])), None),
        ReadingKind::Tilts => {
            match crate::inclinometer::angles_from_tilts(mean[0].to_radians(), mean[1].to_radians())
            {
                Ok((a, b)) => (Some(RollPitch::new(a.to_degrees(), b.to_degrees())), None),
                Err(e) => (None, Some(e.message())),
            }
        }
    };
    let planned = o.pose_index.and_then(|k| o.planned_deg.get(k));
    let delta_deg = match (angles_deg, planned) {
        (Some(a), Some(p)) => Some(RollPitch::new(
            a.roll_deg - p.roll_deg,
            a.pitch_deg - p.pitch_deg,
        )),
        _ => None,
    };
    // Said of a pose that is set (still), not of the target on its way.
    let far = match (delta_deg, planned, o.pose_index) {
        (Some(d), Some(p), Some(k)) if still => far_from_plan(d, p, k, &o.planned_deg),
        _ => None,
    };
    Some(LivePose {
        last: last.values,
        mean,
        angles_deg,
        still,
        delta_deg,
        far,
        problem,
    })
}

/// The message for a reading `delta` away from pose `k`'s planned tilt `p` when that is
/// more than [`FAR_FRACTION`] of the distance to the nearest other planned tilt.
fn far_from_plan(
    delta: RollPitch,
    p: &RollPitch,
    k: usize,
    planned: &[RollPitch],
) -> Option<Message> {
    let off = delta.roll_deg.hypot(delta.pitch_deg);
    let spacing = planned
        .iter()
        .enumerate()
        .filter(|(j, _)| *j != k)
        .map(|(_, q)| (q.roll_deg - p.roll_deg).hypot(q.pitch_deg - p.pitch_deg))
        .filter(|d| d.is_finite() && *d > 0.0)
        .fold(f64::INFINITY, f64::min);
    if !off.is_finite() || !spacing.is_finite() || off <= FAR_FRACTION * spacing {
        return None;
    }
    Some(message!(
        "live_far_from_plan",
        "the target is {off_deg}° from pose {pose}'s planned tilt (Δ {roll_deg}° roll, {pitch_deg}° pitch), more than half the {spacing_deg}° to the nearest other planned pose: tilt it to the plan before measuring, or measure it knowing that the plan's spread is not kept",
        off_deg = crate::format::fixed(off, 2),
        pose = k + 1,
        roll_deg = crate::format::fixed(delta.roll_deg, 2),
        pitch_deg = crate::format::fixed(delta.pitch_deg, 2),
        spacing_deg = crate::format::fixed(spacing, 2)
    ))
}
