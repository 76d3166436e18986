//! Where the plan's station stands: seen from the side, part of each prism's depth is
//! measured by the angles; the plan uses the station's position as the fit does and says
//! where a station would need fewer poses.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::angles::RollPitch;
use inclinocal::dataset::{FrameKind, SurveyAccuracy};
use inclinocal::geometry::{attitude_from_matrix, three_point_frame};
use inclinocal::models::ModelId;
use inclinocal::plan::view::direction;
use inclinocal::plan::{
    plan_of, predict, rectangle, PlanInput, PlanParams, PlanReflectors, PlanTarget,
};
use inclinocal::synth::Rng;
use nalgebra::Vector3;

fn params(view_deg: f64) -> PlanParams {
    PlanParams {
        tolerance_deg: 0.02,
        target: PlanTarget {
            width_m: 0.5,
            height_m: 0.35,
            reflectors: None,
        },
        survey: SurveyAccuracy {
            distance_m: 30.0,
            ..Default::default()
        },
        view_deg,
        ..Default::default()
    }
}

#[test]
fn the_reference_sigma_seen_from_the_side_matches_a_monte_carlo_of_the_frame() {
    // 20,000 noisy rectangles seen 45° from the side at 20 m (1″ across, 0.3 mm along
    // the line of sight), their three-point frame's roll and pitch: σ within 3 %.
    let layout = rectangle(0.5, 0.35);
    let sight = Vector3::new(45f64.to_radians().sin(), 45f64.to_radians().cos(), 0.0);
    let across = 20.0 * (1.0f64 / 3600.0).to_radians();
    let mut rng = Rng::new(3);
    let (mut roll2, mut pitch2, n) = (0.0, 0.0, 20_000);
    for _ in 0..n {
        let pts: Vec<Vector3<f64>> = layout
            .iter()
            .map(|q| {
                let e = Vector3::new(rng.normal(), rng.normal(), rng.normal());
                let along = sight * sight.dot(&e);
                q + along * 0.3e-3 + (e - along) * across
            })
            .collect();
        let a =
            attitude_from_matrix(&three_point_frame(&pts[0], &pts[1], &pts[2]).unwrap()).unwrap();
        roll2 += a.roll_rad.to_degrees().powi(2);
        pitch2 += a.pitch_rad.to_degrees().powi(2);
    }
    let mc = RollPitch::new((roll2 / n as f64).sqrt(), (pitch2 / n as f64).sqrt());
    let plan = |view: f64| {
        predict(&PlanInput {
            model: ModelId::M2,
            frame: FrameKind::ThreePoint,
            tilts_deg: vec![
                RollPitch::new(0.0, 0.0),
                RollPitch::new(0.001, 0.0),
                RollPitch::new(0.0, 0.001),
            ],
            use_range_deg: RollPitch::new(3.0, 3.0),
            layout_m: layout,
            survey: SurveyAccuracy {
                distance_m: 20.0,
                ..Default::default()
            },
            inclinometer_sigma_deg: 0.003,
            readings_per_pose: 1,
            station_direction: Some(direction(view, 0.0)),
        })
        .unwrap()
        .reference_sigma_deg
    };
    let side = plan(45.0);
    for (p, m) in [(side.roll_deg, mc.roll_deg), (side.pitch_deg, mc.pitch_deg)] {
        assert!((p / m - 1.0).abs() < 0.03, "plan {p} vs Monte Carlo {m}");
    }
    // Head-on the same roll rests on the EDM alone: larger by about √(0.3² / (0.3²/2 +
    // 0.097²/2)) = 1.35.
    let head_on = plan(0.0);
    let ratio = head_on.roll_deg / side.roll_deg;
    assert!((1.30..1.40).contains(&ratio), "{ratio}");
}

#[test]
fn the_plan_says_where_a_station_needs_fewer_poses() {
    let plan = plan_of(&params(0.0));
    let needed = plan.poses_needed.unwrap();
    assert_eq!(plan.view_deg, 0.0);
    let views: Vec<(f64, Option<usize>)> = plan
        .views
        .iter()
        .map(|v| (v.view_deg, v.poses_needed))
        .collect();
    assert_eq!(views.len(), 5);
    assert_eq!(views[0], (0.0, Some(needed)));
    // Farther to the side, fewer poses (angles 0.15 mm across at 30 m, EDM 0.3 mm).
    for w in views.windows(2) {
        assert!(w[1].1.unwrap() <= w[0].1.unwrap(), "{views:?}");
    }
    let m = plan.fewer_poses_view.expect("a view needs fewer poses");
    assert_eq!(m.code, "plan_view_fewer");
    // The view named is the one with fewest poses, and planning from there gives them.
    let (best_view, best) = views
        .iter()
        .min_by_key(|v| (v.1, (v.0 * 10.0) as i64))
        .unwrap();
    assert!(best.unwrap() * 3 <= needed * 2, "{best:?} vs {needed}");
    let there = plan_of(&params(*best_view));
    assert_eq!(there.poses_needed, *best);
    assert!(m.message.starts_with(&format!(
        "a station {best_view}° to the side of the target's axis would need {} poses ({needed} from 0°)",
        best.unwrap()
    )), "{}", m.message);
    assert!(
        m.message.contains("0.15 mm across") && m.message.contains("0.30 mm)"),
        "{}",
        m.message
    );
    // Planned from 60° to the side, no view saves a third.
    assert!(plan_of(&params(60.0)).fewer_poses_view.is_none());
}

#[test]
fn with_an_isotropic_point_sigma_the_view_changes_nothing() {
    let mut p = params(0.0);
    p.survey.point_sigma_mm = Some(0.3);
    let plan = plan_of(&p);
    assert!(plan.fewer_poses_view.is_none());
    assert!(
        plan.views
            .iter()
            .all(|v| v.poses_needed == plan.poses_needed),
        "{:?}",
        plan.views
    );
}

#[test]
fn measured_reflectors_and_the_station_position_are_used_as_the_fit_uses_them() {
    // Reflectors of a 0.5 × 0.35 target facing north-east, far from the origin; the station
    // 25 m away, 30° to b's side of the normal and 5° above.
    let heading = 0.7f64;
    let to_world = |q: Vector3<f64>| {
        let (s, c) = heading.sin_cos();
        Vector3::new(c * q.x + s * q.y, -s * q.x + c * q.y, q.z)
            + Vector3::new(500_000.0, 3_000_000.0, 12.0)
    };
    let l = rectangle(0.5, 0.35);
    let w: Vec<[f64; 3]> = l.iter().map(|q| to_world(*q).into()).collect();
    let st = to_world(direction(30.0, 5.0) * 25.0);
    let mut p = params(0.0);
    p.target.reflectors = Some(PlanReflectors {
        a: w[0],
        b: w[1],
        c: w[2],
        d: Some(w[3]),
    });
    p.survey.station_enh = Some(st.into());
    let from_data = plan_of(&p);
    assert!(from_data.problems.is_empty(), "{:?}", from_data.problems);
    assert!(
        (from_data.view_deg - 30.0).abs() < 1e-6,
        "{}",
        from_data.view_deg
    );
    assert!(
        (from_data.elevation_deg - 5.0).abs() < 1e-6,
        "{}",
        from_data.elevation_deg
    );
    assert!((from_data.station_distance_m - 25.0).abs() < 1e-6);
    // The same plan given as a view, an elevation and a distance.
    let mut given = params(30.0);
    given.elevation_deg = 5.0;
    given.survey.distance_m = 25.0;
    let given = plan_of(&given);
    assert_eq!(from_data.poses_needed, given.poses_needed);
    let (a, b) = (
        from_data.predicted_95_deg.unwrap(),
        given.predicted_95_deg.unwrap(),
    );
    assert!((a.roll_deg - b.roll_deg).abs() < 1e-9 && (a.pitch_deg - b.pitch_deg).abs() < 1e-9);
    // A station behind the reflectors is refused, with what was seen.
    p.survey.station_enh = Some(to_world(direction(0.0, 0.0) * -25.0).into());
    let behind = plan_of(&p);
    assert_eq!(
        behind.problems[0].code, "plan_station_behind",
        "{:?}",
        behind.problems
    );
}

#[test]
fn a_view_beyond_80_degrees_is_refused() {
    for (v, e) in [(85.0, 0.0), (0.0, -81.0), (f64::NAN, 0.0)] {
        let mut p = params(v);
        p.elevation_deg = e;
        let plan = plan_of(&p);
        assert_eq!(plan.problems.len(), 1);
        assert_eq!(plan.problems[0].code, "plan_view");
    }
}
