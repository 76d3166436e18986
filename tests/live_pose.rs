//! The live inclinometer of a calibration run, read as the fit reads it: raw tilts
//! converted by the fit's conversion, Δ against the plan in angles, "still" by the log's
//! plateau rule, a pose far from its planned tilt said.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::angles::RollPitch;
use inclinocal::inclinometer::tilts_from_angles;
use inclinocal::readings::ReadingKind;
use inclinocal::sensor_log::live::{live_pose, LiveOptions};
use inclinocal::sensor_log::parse::Sample;

/// `seconds` of samples every 50 ms ending at t = 100 s, value `f(t)`.
fn samples(seconds: f64, f: impl Fn(f64) -> [f64; 2]) -> Vec<Sample> {
    let n = (seconds / 0.05).round() as usize;
    (0..=n)
        .map(|k| {
            let t = 100.0 - seconds + k as f64 * 0.05;
            Sample {
                line: 0,
                t_s: Some(t),
                values: f(t),
            }
        })
        .collect()
}

fn plan() -> Vec<RollPitch> {
    vec![
        RollPitch::new(-10.0, -10.0),
        RollPitch::new(-10.0, 0.0),
        RollPitch::new(0.0, -10.0),
        RollPitch::new(10.0, 10.0),
    ]
}

fn options(kind: ReadingKind, pose: usize) -> LiveOptions {
    LiveOptions {
        reading_kind: kind,
        planned_deg: plan(),
        pose_index: Some(pose),
        ..Default::default()
    }
}

#[test]
fn raw_tilts_held_at_the_plan_show_no_difference() {
    // An ideal sensor at α = β = −10° reads θx = asin(−cos α sin β) ≈ 9.847°, θy = α
    // (docs/method.md): the page used to show Δ ≈ 19.85° here.
    let (tx, ty) = tilts_from_angles((-10f64).to_radians(), (-10f64).to_radians());
    let (tx, ty) = (tx.to_degrees(), ty.to_degrees());
    let by_hand = (-(10f64.to_radians().cos()) * (-10f64).to_radians().sin())
        .asin()
        .to_degrees();
    assert!(
        (tx - by_hand).abs() < 1e-12 && (ty + 10.0).abs() < 1e-12,
        "{tx} {ty}"
    );
    let live = live_pose(&samples(4.0, |_| [tx, ty]), &options(ReadingKind::Tilts, 0)).unwrap();
    let a = live.angles_deg.unwrap();
    assert!(
        (a.roll_deg + 10.0).abs() < 1e-9 && (a.pitch_deg + 10.0).abs() < 1e-9,
        "{a:?}"
    );
    let d = live.delta_deg.unwrap();
    assert!(d.roll_deg.abs() < 1e-9 && d.pitch_deg.abs() < 1e-9);
    assert!(live.still);
    assert!(live.far.is_none());
    // The same numbers read as angles are 19.85° off in roll, and far from the plan.
    let wrong = live_pose(
        &samples(4.0, |_| [tx, ty]),
        &options(ReadingKind::Angles, 0),
    )
    .unwrap();
    assert!((wrong.delta_deg.unwrap().roll_deg - (by_hand + 10.0)).abs() < 1e-9);
    assert_eq!(wrong.far.as_ref().unwrap().code, "live_far_from_plan");
}

#[test]
fn a_pose_far_from_its_plan_is_said() {
    // At pose 1 (−10, −10) the target stands at (−10, −1.3): 8.7° off, and the nearest
    // other planned pose is 10° away: more than half of it.
    let held = samples(4.0, |_| [-10.0, -1.3]);
    let live = live_pose(&held, &options(ReadingKind::Angles, 0)).unwrap();
    let far = live.far.unwrap();
    assert!(far.message.contains("8.70°"), "{}", far.message);
    assert!(far.message.contains("10.00°"), "{}", far.message);
    // 4.9° off: within half the spacing, nothing said.
    let near = samples(4.0, |_| [-10.0, -5.1]);
    assert!(live_pose(&near, &options(ReadingKind::Angles, 0))
        .unwrap()
        .far
        .is_none());
}

#[test]
fn still_is_the_log_plateau_rule() {
    let o = |spread: f64, min: f64| LiveOptions {
        spread_deg: Some(spread),
        min_duration_s: Some(min),
        ..options(ReadingKind::Angles, 0)
    };
    // A spread of 0.04° over 4 s: still with the default 0.05°; not with 0.03°.
    let wobble = samples(4.0, |t| [0.02 * (t * 7.0).sin(), 0.0]);
    assert!(live_pose(&wobble, &o(0.05, 3.0)).unwrap().still);
    assert!(!live_pose(&wobble, &o(0.03, 3.0)).unwrap().still);
    // Moving until 2.9 s ago (1°/s), then still: not yet for 3 s, still for 2.5 s.
    let settling = samples(10.0, |t| [(t.min(97.1) - 90.0), 0.0]);
    assert!(!live_pose(&settling, &o(0.05, 3.0)).unwrap().still);
    assert!(live_pose(&settling, &o(0.05, 2.5)).unwrap().still);
    // The mean is of the last seconds: the still value.
    let m = live_pose(&settling, &o(0.05, 2.5)).unwrap().mean;
    assert!((m[0] - 7.1).abs() < 1e-9, "{m:?}");
    // Far is said of a pose that is set, not of a target on its way.
    let moving = samples(4.0, |t| [t - 90.0, 0.0]);
    let live = live_pose(&moving, &o(0.05, 3.0)).unwrap();
    assert!(!live.still && live.far.is_none(), "{live:?}");
    // No sample: nothing.
    assert!(live_pose(&[], &o(0.05, 3.0)).is_none());
}

#[test]
fn tilts_no_attitude_gives_are_a_problem_not_a_number() {
    let live = live_pose(
        &samples(4.0, |_| [60.0, 60.0]),
        &options(ReadingKind::Tilts, 0),
    )
    .unwrap();
    assert!(live.angles_deg.is_none() && live.delta_deg.is_none());
    assert_eq!(live.problem.unwrap().code, "tilts_inconsistent");
}
