//! The planner's prediction (src/plan) against simulated calibrations written here:
//! reflectors placed by the documented convention (`R = Ry(β)·Rx(α)·Rz(γ)`, a point of the
//! target at `p = Rᵀ·p_s + t`) with normal noise per coordinate, readings with normal
//! noise, the crate's M2 fit, then new readings at true tilts uniform in the range,
//! corrected with the fitted coefficients: the empirical 95 % of |corrected − true|
//! matches `predicted_95_deg` within 10 %, and a plan that cannot show less than the
//! sensor's own noise says so.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::{
    Dataset, PoseInput, Reading, Reflectors, RollPitch, Settings, SurveyAccuracy,
};
use inclinocal::models::Parameters;
use inclinocal::plan::{predict_m2, suggested_tilts, PlanInput};
use inclinocal::report::calibrate;
use inclinocal::synth::Rng;
use nalgebra::{Matrix3, Vector3};

fn rot(roll: f64, pitch: f64, azimuth: f64) -> Matrix3<f64> {
    let (sa, ca) = roll.sin_cos();
    let (sb, cb) = pitch.sin_cos();
    let (sg, cg) = azimuth.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, sa, 0.0, -sa, ca);
    let ry = Matrix3::new(cb, 0.0, -sb, 0.0, 1.0, 0.0, sb, 0.0, cb);
    let rz = Matrix3::new(cg, sg, 0.0, -sg, cg, 0.0, 0.0, 0.0, 1.0);
    ry * rx * rz
}

struct Case {
    poses: usize,
    range_deg: f64,
    half: (f64, f64),
    point_sigma_mm: f64,
    incl_sigma_deg: f64,
}

/// What `runs` simulated calibrations of a plan show.
struct Seen {
    /// The empirical 95 % error of corrected new readings.
    q95: RollPitch,
    /// The planner's prediction.
    predicted: RollPitch,
    /// The share of new readings within the 95 % the report of their own calibration
    /// states (its data and settings, the settings true).
    coverage: RollPitch,
    /// The mean of the reports' stated 95 %.
    stated: RollPitch,
}

fn simulate(c: &Case, runs: usize, seed: u64) -> Seen {
    let range = RollPitch::new(c.range_deg, c.range_deg);
    let tilts = suggested_tilts(c.poses, range);
    let survey = SurveyAccuracy {
        point_sigma_mm: Some(c.point_sigma_mm),
        ..SurveyAccuracy::default()
    };
    let plan = PlanInput {
        tilts_deg: tilts.clone(),
        use_range_deg: range,
        half_width_m: c.half.0,
        half_height_m: c.half.1,
        survey,
        inclinometer_sigma_deg: c.incl_sigma_deg,
        readings_per_pose: 1,
    };
    let predicted = predict_m2(&plan).expect("a valid plan").predicted_95_deg;
    // The sensor as mounted: reading = (true − b) / k per angle, plus its noise.
    let (k, b) = ([1.004, 0.993], [0.35, -0.6]);
    let mut rng = Rng::new(seed);
    let (mut roll_err, mut pitch_err) = (Vec::new(), Vec::new());
    let (mut within, mut stated) = ([0usize; 2], [0.0f64; 2]);
    let (w, h) = c.half;
    let layout = [
        Vector3::new(-w, 0.0, -h),
        Vector3::new(w, 0.0, -h),
        Vector3::new(-w, 0.0, h),
    ];
    let centre = Vector3::new(500_000.0, 3_000_000.0, 20.0);
    for _ in 0..runs {
        let poses = tilts
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let r = rot(t.roll_deg.to_radians(), t.pitch_deg.to_radians(), 0.5);
                let pts: Vec<[f64; 3]> = layout
                    .iter()
                    .map(|ps| {
                        let p = r.transpose() * ps + centre;
                        [0, 1, 2].map(|k| p[k] + rng.normal() * c.point_sigma_mm / 1000.0)
                    })
                    .collect();
                let truth = [t.roll_deg, t.pitch_deg];
                let reading =
                    [0, 1].map(|a| (truth[a] - b[a]) / k[a] + rng.normal() * c.incl_sigma_deg);
                PoseInput {
                    id: (i + 1).to_string().into(),
                    reflectors: Some(Reflectors {
                        a: pts[0],
                        b: pts[1],
                        c: pts[2],
                        d: None,
                    }),
                    reference: None,
                    inclinometer: Reading::Angles {
                        roll_deg: reading[0],
                        pitch_deg: reading[1],
                    },
                    excluded: false,
                    reading_stats: None,
                    derived_reflector: None,
                }
            })
            .collect();
        // The settings as the instruments are: the survey's σ per point, the sensor's σ.
        let settings = Settings {
            survey: Some(survey),
            inclinometer_sigma_deg: Some(c.incl_sigma_deg),
            ..Settings::default()
        };
        let report = calibrate(&Dataset { poses, settings });
        let Some(Parameters::M2(m2)) = report.models[2].parameters.clone() else {
            panic!("M2 not fitted: {:?}", report.problems);
        };
        let bound = report.models[2].predicted_95_deg.expect("a stated 95 %");
        stated[0] += bound.roll_deg / runs as f64;
        stated[1] += bound.pitch_deg / runs as f64;
        for _ in 0..20 {
            let truth = [0, 1].map(|_| (2.0 * rng.uniform() - 1.0) * c.range_deg);
            let reading =
                [0, 1].map(|a| (truth[a] - b[a]) / k[a] + rng.normal() * c.incl_sigma_deg);
            let er = (m2.k1 * reading[0] + m2.b1_deg - truth[0]).abs();
            let ep = (m2.k2 * reading[1] + m2.b2_deg - truth[1]).abs();
            within[0] += usize::from(er <= bound.roll_deg);
            within[1] += usize::from(ep <= bound.pitch_deg);
            roll_err.push(er);
            pitch_err.push(ep);
        }
    }
    let q95 = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[(v.len() as f64 * 0.95) as usize]
    };
    let all = roll_err.len() as f64;
    Seen {
        q95: RollPitch::new(q95(&mut roll_err), q95(&mut pitch_err)),
        predicted,
        coverage: RollPitch::new(within[0] as f64 / all, within[1] as f64 / all),
        stated: RollPitch::new(stated[0], stated[1]),
    }
}

#[test]
fn the_plan_and_each_calibrations_verdict_match_simulated_calibrations() {
    let cases = [
        // The plan: 12 poses ±5°, a 0.4 m × 0.3 m rectangle, 0.3 mm per coordinate.
        Case {
            poses: 12,
            range_deg: 5.0,
            half: (0.2, 0.15),
            point_sigma_mm: 0.3,
            incl_sigma_deg: 0.003,
        },
        // A precise survey, where the inclinometer's own noise dominates.
        Case {
            poses: 10,
            range_deg: 8.0,
            half: (0.2, 0.2),
            point_sigma_mm: 0.02,
            incl_sigma_deg: 0.005,
        },
        // A coarse survey over many poses.
        Case {
            poses: 40,
            range_deg: 3.0,
            half: (0.25, 0.15),
            point_sigma_mm: 1.0,
            incl_sigma_deg: 0.003,
        },
    ];
    for (i, c) in cases.iter().enumerate() {
        let seen = simulate(c, 300, 7 + i as u64);
        for (angle, pick) in [
            (
                "roll",
                (|v: &RollPitch| v.roll_deg) as fn(&RollPitch) -> f64,
            ),
            ("pitch", |v| v.pitch_deg),
        ] {
            let (s, p) = (pick(&seen.q95), pick(&seen.predicted));
            let ratio = s / p;
            let (cover, stated) = (pick(&seen.coverage), pick(&seen.stated));
            println!("case {i} {angle}: simulated {s:.5}°, predicted {p:.5}° (ratio {ratio:.3}); the reports state {stated:.5}° on average and cover {:.1} % of new readings", 100.0 * cover);
            assert!(
                (0.9..=1.1).contains(&ratio),
                "case {i} {angle}: simulated {s:.5}°, predicted {p:.5}° (ratio {ratio:.3})"
            );
            // The verdict of each calibration, from its own data and settings, covers the
            // truth as a 95 % bound should, and agrees with the plan on average.
            assert!(
                (0.93..=0.97).contains(&cover),
                "case {i} {angle}: coverage {cover}"
            );
            assert!(
                (stated / p - 1.0).abs() <= 0.1,
                "case {i} {angle}: stated {stated} vs planned {p}"
            );
        }
    }
}

#[test]
fn more_poses_help_until_the_sensor_noise_and_a_plan_without_spread_is_refused() {
    let plan = |n: usize| PlanInput {
        tilts_deg: suggested_tilts(n, RollPitch::new(5.0, 5.0)),
        use_range_deg: RollPitch::new(5.0, 5.0),
        half_width_m: 0.2,
        half_height_m: 0.15,
        survey: SurveyAccuracy {
            point_sigma_mm: Some(0.3),
            ..SurveyAccuracy::default()
        },
        inclinometer_sigma_deg: 0.003,
        readings_per_pose: 1,
    };
    let at = |n| predict_m2(&plan(n)).unwrap().predicted_95_deg;
    let (a, b, c) = (at(12), at(48), at(4800));
    assert!(b.roll_deg < a.roll_deg && c.roll_deg < b.roll_deg);
    // The part the parameters add is the noise per pose times the mean leverage p/n of
    // the planned tilts (p = 2): a quarter from 12 to 48 poses, 1/400 at 4,800 —
    // approaching, never reaching, 1.96 × the sensor's σ.
    let floor = 1.96 * 0.003;
    let part = |v: f64| (v * v - floor * floor).sqrt();
    for (x, y) in [(a.roll_deg, b.roll_deg), (a.pitch_deg, b.pitch_deg)] {
        assert!((part(x) / part(y) / 2.0 - 1.0).abs() < 0.01, "{a:?} {b:?}");
    }
    let expect = (floor * floor + (part(a.roll_deg) / 20.0).powi(2)).sqrt();
    assert!(
        c.roll_deg > floor && (c.roll_deg / expect - 1.0).abs() < 0.01,
        "{c:?} {expect}"
    );
    // Tilts that do not vary: refused, by name.
    let mut flat = plan(12);
    flat.tilts_deg = vec![RollPitch::new(1.0, 1.0); 12];
    assert_eq!(predict_m2(&flat).unwrap_err().code, "plan_span");
    let mut few = plan(12);
    few.tilts_deg.truncate(2);
    assert_eq!(predict_m2(&few).unwrap_err().code, "plan_poses");
}

#[test]
fn suggested_tilts_cover_both_ranges_without_moving_together() {
    let t = suggested_tilts(12, RollPitch::new(5.0, 3.0));
    assert_eq!(t.len(), 12);
    let (rolls, pitches): (Vec<f64>, Vec<f64>) =
        t.iter().map(|p| (p.roll_deg, p.pitch_deg)).unzip();
    let span = |v: &[f64]| {
        v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
    };
    assert!((span(&rolls) - 10.0).abs() < 1e-12 && (span(&pitches) - 6.0).abs() < 1e-12);
    // Each pitch value used once, and roll and pitch not in lockstep.
    let mut sorted = pitches.clone();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    assert_eq!(sorted.len(), 12);
    let corr = rolls.iter().zip(&pitches).map(|(r, p)| r * p).sum::<f64>()
        / (rolls.iter().map(|r| r * r).sum::<f64>() * pitches.iter().map(|p| p * p).sum::<f64>())
            .sqrt();
    assert!(corr.abs() < 0.5, "{corr}");
}
