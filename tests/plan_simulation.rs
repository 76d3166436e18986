//! The planner's prediction (src/plan) against simulated calibrations written here:
//! reflectors placed by the documented convention (`R = Ry(β)·Rx(α)·Rz(γ)`, a point of the
//! target at `p = Rᵀ·p_s + t`) with normal noise per point (isotropic, or a total station's
//! across and along a fixed line of sight), a sensor mounted with a scale and offset (M2)
//! or a rotation (M4: `u_q = Q·u_s`) with normal noise per reading, the crate's fit, then
//! new readings at true tilts uniform in the range, corrected with the fitted
//! coefficients: the empirical 95 % of |corrected − true| matches `predicted_95_deg`
//! within 10 %, and each calibration's own stated 95 % (its report, the settings true)
//! covers 93–97 % of new readings — for M2 and M4, three- and four-point frames, three
//! precisions. A larger table is in docs/method.md (`cargo test --release --test
//! plan_simulation -- --ignored --nocapture` prints it).
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::{
    Dataset, FrameKind, PoseInput, Reading, Reflectors, RollPitch, Settings, SurveyAccuracy,
};
use inclinocal::models::{ModelId, Parameters};
use inclinocal::plan::view::direction;
use inclinocal::plan::{predict, rectangle, suggested_tilts, PlanInput};
use inclinocal::report::calibrate;
use inclinocal::synth::Rng;
use nalgebra::Vector3;

mod independent;
use independent::{angles_of, rot, up};

/// The survey's precision in a simulation.
#[derive(Clone, Copy)]
enum Noise {
    /// σ per coordinate, millimetres.
    Isotropic(f64),
    /// A total station head-on at `distance_m`: `angle″·D` across the line of sight,
    /// `random_mm` along it.
    Station {
        angle_arcsec: f64,
        random_mm: f64,
        distance_m: f64,
    },
}

impl Noise {
    fn settings(self) -> SurveyAccuracy {
        match self {
            Noise::Isotropic(mm) => SurveyAccuracy {
                point_sigma_mm: Some(mm),
                ..SurveyAccuracy::default()
            },
            Noise::Station {
                angle_arcsec,
                random_mm,
                distance_m,
            } => SurveyAccuracy {
                angle_sigma_arcsec: angle_arcsec,
                distance_random_mm: Some(random_mm),
                distance_m,
                ..SurveyAccuracy::default()
            },
        }
    }
}

struct Case {
    model: ModelId,
    frame: FrameKind,
    poses: usize,
    range_deg: f64,
    size_m: (f64, f64),
    noise: Noise,
    incl_sigma_deg: f64,
    /// The station's horizontal view off the screen's normal, degrees (0: head-on).
    view_deg: f64,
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
    let survey = c.noise.settings();
    let layout = rectangle(c.size_m.0, c.size_m.1);
    let plan = PlanInput {
        model: c.model,
        frame: c.frame,
        tilts_deg: tilts.clone(),
        use_range_deg: range,
        layout_m: layout,
        survey,
        inclinometer_sigma_deg: c.incl_sigma_deg,
        readings_per_pose: 1,
        station_direction: (c.view_deg != 0.0).then(|| direction(c.view_deg, 0.0)),
    };
    let predicted = predict(&plan).expect("a valid plan").predicted_95_deg;
    // The sensor as mounted. M2: reading = (true − b) / k per angle; M4: u_q = Q·u_s.
    let (k, b) = ([1.004, 0.993], [0.35, -0.6]);
    let q = rot(
        0.3f64.to_radians(),
        (-0.5f64).to_radians(),
        1.2f64.to_radians(),
    );
    let read = |truth_deg: [f64; 2]| -> [f64; 2] {
        if c.model == ModelId::M4 {
            let u = q * up(truth_deg[0].to_radians(), truth_deg[1].to_radians());
            angles_of(&u).map(f64::to_degrees)
        } else {
            [0, 1].map(|a| (truth_deg[a] - b[a]) / k[a])
        }
    };
    let heading = 0.5f64;
    // The station's fixed line of sight: the screen's normal at zero tilt.
    // Seen from the side: the view turned about the vertical (x̂ along a → b, ŷ the normal).
    let v = c.view_deg.to_radians();
    let sight = rot(0.0, 0.0, heading).transpose() * Vector3::new(v.sin(), v.cos(), 0.0);
    let centre = Vector3::new(500_000.0, 3_000_000.0, 20.0);
    // The report is told where the station stands (seen from the side) as a user would.
    let survey = match c.noise {
        Noise::Station { distance_m, .. } if c.view_deg != 0.0 => {
            let st = centre + sight * distance_m;
            SurveyAccuracy {
                station_enh: Some([st.x, st.y, st.z]),
                ..survey
            }
        }
        _ => survey,
    };
    let mut rng = Rng::new(seed);
    let (mut roll_err, mut pitch_err) = (Vec::new(), Vec::new());
    let (mut within, mut stated) = ([0usize; 2], [0.0f64; 2]);
    for _ in 0..runs {
        let poses = tilts
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let r = rot(t.roll_deg.to_radians(), t.pitch_deg.to_radians(), heading);
                let pts: Vec<[f64; 3]> = layout
                    .iter()
                    .map(|ps| {
                        let p = r.transpose() * ps + centre;
                        let e = Vector3::new(rng.normal(), rng.normal(), rng.normal());
                        let noise = match c.noise {
                            Noise::Isotropic(mm) => e * mm / 1000.0,
                            Noise::Station {
                                angle_arcsec,
                                random_mm,
                                distance_m,
                            } => {
                                let across = distance_m * (angle_arcsec / 3600.0f64).to_radians();
                                let along = sight * sight.dot(&e);
                                along * random_mm / 1000.0 + (e - along) * across
                            }
                        };
                        let p = p + noise;
                        [p.x, p.y, p.z]
                    })
                    .collect();
                let reading =
                    read([t.roll_deg, t.pitch_deg]).map(|v| v + rng.normal() * c.incl_sigma_deg);
                PoseInput {
                    id: (i + 1).to_string().into(),
                    reflectors: Some(Reflectors {
                        a: pts[0],
                        b: pts[1],
                        c: pts[2],
                        d: Some(pts[3]),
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
            frame: Some(c.frame),
            survey: Some(survey),
            inclinometer_sigma_deg: Some(c.incl_sigma_deg),
            ..Settings::default()
        };
        let report = calibrate(&Dataset { poses, settings });
        let m = report
            .models
            .iter()
            .find(|m| m.id == c.model)
            .expect("the model planned");
        let bound = m.predicted_95_deg.expect("a stated 95 %");
        stated[0] += bound.roll_deg / runs as f64;
        stated[1] += bound.pitch_deg / runs as f64;
        let correct: Box<dyn Fn([f64; 2]) -> [f64; 2]> = match m.parameters.clone() {
            Some(Parameters::M2(p)) => {
                Box::new(move |r: [f64; 2]| [p.k1 * r[0] + p.b1_deg, p.k2 * r[1] + p.b2_deg])
            }
            Some(Parameters::M4(p)) => {
                let q = rot(
                    p.delta_alpha_deg.to_radians(),
                    p.delta_beta_deg.to_radians(),
                    p.psi_deg.to_radians(),
                );
                Box::new(move |r: [f64; 2]| {
                    let u = q.transpose() * up(r[0].to_radians(), r[1].to_radians());
                    angles_of(&u).map(f64::to_degrees)
                })
            }
            other => panic!("{:?} not fitted: {other:?} {:?}", c.model, report.problems),
        };
        for _ in 0..20 {
            let truth = [0, 1].map(|_| (2.0 * rng.uniform() - 1.0) * c.range_deg);
            let reading = read(truth).map(|v| v + rng.normal() * c.incl_sigma_deg);
            let corrected = correct(reading);
            let (er, ep) = (
                (corrected[0] - truth[0]).abs(),
                (corrected[1] - truth[1]).abs(),
            );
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

/// The three precisions of the checks: the 0.3 mm per coordinate, a precise
/// survey where the inclinometer's noise dominates, and the default total station (1″ at
/// 50 m across, 0.3 mm random along the line of sight).
/// (survey, poses, tilt range °, rectangle width and height m, inclinometer σ °).
type Precision = (Noise, usize, f64, (f64, f64), f64);

fn precisions() -> [Precision; 3] {
    [
        (Noise::Isotropic(0.3), 12, 5.0, (0.4, 0.3), 0.003),
        (Noise::Isotropic(0.02), 10, 8.0, (0.4, 0.4), 0.005),
        (
            Noise::Station {
                angle_arcsec: 1.0,
                random_mm: 0.3,
                distance_m: 50.0,
            },
            24,
            3.0,
            (0.5, 0.3),
            0.003,
        ),
    ]
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for model in [ModelId::M2, ModelId::M4] {
        for frame in [FrameKind::ThreePoint, FrameKind::FourPoint] {
            for (noise, poses, range_deg, size_m, incl_sigma_deg) in precisions() {
                out.push(Case {
                    model,
                    frame,
                    poses,
                    range_deg,
                    size_m,
                    noise,
                    incl_sigma_deg,
                    view_deg: 0.0,
                });
            }
        }
    }
    // A station 45° to the side at 20 m: the angles (0.1 mm across) measure part of each
    // prism's depth, finer than the EDM's 0.3 mm.
    out.push(Case {
        model: ModelId::M2,
        frame: FrameKind::ThreePoint,
        poses: 24,
        range_deg: 3.0,
        size_m: (0.5, 0.35),
        noise: Noise::Station {
            angle_arcsec: 1.0,
            random_mm: 0.3,
            distance_m: 20.0,
        },
        incl_sigma_deg: 0.003,
        view_deg: 45.0,
    });
    out
}

fn check(c: &Case, seen: &Seen, name: &str) {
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
        println!("{name} {:?} {:?} {} poses {angle}: simulated {s:.5}°, predicted {p:.5}° (ratio {ratio:.3}); the reports state {stated:.5}° on average and cover {:.1} % of new readings", c.model, c.frame, c.poses, 100.0 * cover);
        assert!(
            (0.9..=1.1).contains(&ratio),
            "{name} {angle}: simulated {s:.5}°, predicted {p:.5}° (ratio {ratio:.3})"
        );
        // The verdict of each calibration, from its own data and settings, covers the
        // truth as a 95 % bound should, and agrees with the plan on average.
        assert!(
            (0.93..=0.97).contains(&cover),
            "{name} {angle}: coverage {cover}"
        );
        // (Within 12 %: a calibration whose residuals exceed chance states Student's
        // quantile of its own scatter, which the plan, from the settings, does not.)
        assert!(
            (stated / p - 1.0).abs() <= 0.12,
            "{name} {angle}: stated {stated} vs planned {p}"
        );
    }
}

#[test]
fn the_plan_and_each_calibrations_verdict_match_simulated_calibrations() {
    for (i, c) in cases().iter().enumerate() {
        let seen = simulate(c, 300, 7 + i as u64);
        check(c, &seen, &format!("case {i}"));
    }
}

/// The larger table of docs/method.md: 2,000 calibrations per case (run on purpose).
#[test]
#[ignore]
fn the_larger_simulation_table() {
    for (i, c) in cases().iter().enumerate() {
        let seen = simulate(c, 2000, 1000 + i as u64);
        check(c, &seen, &format!("case {i}"));
    }
}

#[test]
fn more_poses_help_until_the_sensor_noise_and_a_plan_without_spread_is_refused() {
    let plan = |n: usize| PlanInput {
        model: ModelId::M2,
        frame: FrameKind::ThreePoint,
        tilts_deg: suggested_tilts(n, RollPitch::new(5.0, 5.0)),
        use_range_deg: RollPitch::new(5.0, 5.0),
        layout_m: rectangle(0.4, 0.3),
        survey: SurveyAccuracy {
            point_sigma_mm: Some(0.3),
            ..SurveyAccuracy::default()
        },
        inclinometer_sigma_deg: 0.003,
        readings_per_pose: 1,
        station_direction: None,
    };
    let at = |n| predict(&plan(n)).unwrap().predicted_95_deg;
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
    assert_eq!(predict(&flat).unwrap_err().code, "plan_span");
    let mut few = plan(12);
    few.tilts_deg.truncate(2);
    assert_eq!(predict(&few).unwrap_err().code, "plan_poses");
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
