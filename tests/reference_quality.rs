//! Reference quality: uncertainty propagation vs Monte Carlo, rigid-target check,
//! goodness of fit against known noise.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::{Dataset, Settings, SurveyAccuracy};
use inclinocal::geometry::{
    attitude_from_matrix, four_point_frame, matrix_from_attitude, three_point_frame, Attitude,
};
use inclinocal::quality::{attitude_covariance, attitude_sigma, point_covariance};
use inclinocal::report::{calibrate, Report};
use inclinocal::synth::{generate, Rng, SynthParams};
use nalgebra::{Matrix3, Vector3};

fn dataset(params: &SynthParams, settings: Settings) -> (Dataset, inclinocal::synth::SynthData) {
    let data = generate(params).unwrap();
    let mut ds = data.dataset();
    ds.settings = settings;
    (ds, data)
}

/// Standard geometry: reflectors 0.4 m apart, TS12-like station 12 m in front.
fn standard_points() -> [Vector3<f64>; 3] {
    let r = matrix_from_attitude(&Attitude {
        roll_rad: 3f64.to_radians(),
        pitch_rad: (-2f64).to_radians(),
        azimuth_rad: 35f64.to_radians(),
    });
    let c = Vector3::new(1000.0, 2000.0, 50.0);
    [(-0.2, -0.2), (0.2, -0.2), (-0.2, 0.2)]
        .map(|(x, z)| r.transpose() * Vector3::new(x, 0.0, z) + c)
}

#[test]
fn first_order_sigma_agrees_with_monte_carlo_within_ten_percent() {
    let pts = standard_points();
    let r0 = three_point_frame(&pts[0], &pts[1], &pts[2]).unwrap();
    let station = pts[0] - Vector3::new(r0[(1, 0)], r0[(1, 1)], r0[(1, 2)]) * 12.0;
    // A 2″ instrument whose whole 1 mm + 1.5 ppm counts per point.
    let acc = SurveyAccuracy {
        station_enh: Some([station.x, station.y, station.z]),
        angle_sigma_arcsec: 2.0,
        distance_random_mm: None,
        ..SurveyAccuracy::default()
    };
    let first = attitude_sigma(&pts, &acc).unwrap();
    // Monte Carlo: draw each point from N(p, Σ) with Σ = L·Lᵀ (Cholesky), 20 000 runs.
    let normal = Vector3::new(r0[(1, 0)], r0[(1, 1)], r0[(1, 2)]);
    let chols: Vec<Matrix3<f64>> = pts
        .iter()
        .map(|p| point_covariance(p, &normal, &acc).cholesky().unwrap().l())
        .collect();
    let mut rng = Rng::new(42);
    let base = attitude_from_matrix(&r0).unwrap();
    let n = 20_000;
    let mut ss = [0.0f64; 3];
    for _ in 0..n {
        let q: Vec<Vector3<f64>> = pts
            .iter()
            .zip(&chols)
            .map(|(p, l)| p + l * Vector3::new(rng.normal(), rng.normal(), rng.normal()))
            .collect();
        let a = attitude_from_matrix(&three_point_frame(&q[0], &q[1], &q[2]).unwrap()).unwrap();
        ss[0] += (a.roll_rad - base.roll_rad).powi(2);
        ss[1] += (a.pitch_rad - base.pitch_rad).powi(2);
        ss[2] += (a.azimuth_rad - base.azimuth_rad).powi(2);
    }
    let mc = ss.map(|s| (s / n as f64).sqrt());
    for (k, fo) in [first.roll_rad, first.pitch_rad, first.azimuth_rad]
        .iter()
        .enumerate()
    {
        let ratio = fo / mc[k];
        assert!(
            (0.9..=1.1).contains(&ratio),
            "angle {k}: first order {fo}, MC {}",
            mc[k]
        );
    }
    // 1 mm along the line of sight over 0.4 m is of order 0.1°.
    assert!(first.roll_rad.to_degrees() > 0.05 && first.roll_rad.to_degrees() < 0.3);
}

/// The analytic first-order σ against a Jacobian by central differences of the frame's
/// angles (each of the 9 coordinates moved by ±1 µm), propagated through each point's
/// covariance (`point_covariance`): 900 random screens (any heading, roll and pitch
/// within ±40°, reflectors 0.1–1 m apart), a third each with the station given, without
/// it and with an isotropic σ. Tolerance 1e-5 relative: the differences' truncation error is
/// ~(1 µm / 0.1 m)² = 1e-10, their rounding ~1e-16 m / 1e-6 m = 1e-10.
#[test]
fn first_order_sigma_matches_a_finite_difference_jacobian() {
    let mut rng = Rng::new(77);
    let angles = |p: &[Vector3<f64>; 3]| {
        let a = attitude_from_matrix(&three_point_frame(&p[0], &p[1], &p[2]).unwrap()).unwrap();
        [a.roll_rad, a.pitch_rad, a.azimuth_rad]
    };
    for case in 0..900 {
        let r = matrix_from_attitude(&Attitude {
            roll_rad: (rng.uniform() - 0.5) * 80f64.to_radians(),
            pitch_rad: (rng.uniform() - 0.5) * 80f64.to_radians(),
            azimuth_rad: rng.uniform() * std::f64::consts::TAU,
        });
        let centre = Vector3::new(500.0, -300.0, 40.0)
            + Vector3::new(rng.normal(), rng.normal(), rng.normal());
        let size = 0.1 + 0.9 * rng.uniform();
        let pts = [(-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5)].map(|(x, z): (f64, f64)| {
            let jitter = 0.2 * size;
            r.transpose()
                * Vector3::new(
                    x * size + jitter * rng.normal(),
                    0.0,
                    z * size + jitter * rng.normal(),
                )
                + centre
        });
        let r0 = three_point_frame(&pts[0], &pts[1], &pts[2]).unwrap();
        let normal = Vector3::new(r0[(1, 0)], r0[(1, 1)], r0[(1, 2)]);
        let station = centre - normal * (5.0 + 30.0 * rng.uniform())
            + Vector3::new(rng.normal(), rng.normal(), 0.0) * 3.0;
        let acc = match case % 3 {
            0 => SurveyAccuracy {
                station_enh: Some([station.x, station.y, station.z]),
                ..SurveyAccuracy::default()
            },
            1 => SurveyAccuracy {
                distance_m: 3.0 + 50.0 * rng.uniform(),
                ..SurveyAccuracy::default()
            },
            _ => SurveyAccuracy {
                point_sigma_mm: Some(0.2 + rng.uniform()),
                ..SurveyAccuracy::default()
            },
        };
        let h = 1e-6;
        let mut var = [0.0f64; 3];
        for k in 0..3 {
            // Rows: the angles; columns: point k's coordinates.
            let mut jac = Matrix3::zeros();
            for c in 0..3 {
                let (mut lo, mut hi) = (pts, pts);
                lo[k][c] -= h;
                hi[k][c] += h;
                let (a_lo, a_hi) = (angles(&lo), angles(&hi));
                for i in 0..3 {
                    let mut d = a_hi[i] - a_lo[i];
                    if i == 2 {
                        // γ may wrap at ±180°.
                        d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                            - std::f64::consts::PI;
                    }
                    jac[(i, c)] = d / (2.0 * h);
                }
            }
            let cov = point_covariance(&pts[k], &normal, &acc);
            let jcj = jac * cov * jac.transpose();
            for i in 0..3 {
                var[i] += jcj[(i, i)];
            }
        }
        let s = attitude_sigma(&pts, &acc).unwrap();
        for (i, got) in [s.roll_rad, s.pitch_rad, s.azimuth_rad]
            .into_iter()
            .enumerate()
        {
            let want = var[i].sqrt();
            assert!(
                ((got - want) / want).abs() < 1e-5,
                "case {case}, angle {i}: analytic {got}, finite differences {want}"
            );
        }
    }
}

/// The full first-order covariance of (α, β, γ), for the three-point frame and the
/// four-point least-squares frame, against central differences of the frames themselves
/// (each coordinate moved by ±1 µm) propagated through each point's covariance: 600 random
/// screens (any heading, roll and pitch within ±40°, reflectors 0.1–1 m apart, d up to
/// 1 mm off the plane), with the station given, without it (the random EDM part or all of
/// it) and isotropic. Tolerance 1e-5 of √(σᵢ²σⱼ²) per element.
#[test]
fn first_order_covariance_of_both_frames_matches_finite_differences() {
    let mut rng = Rng::new(91);
    let wrap = |d: f64| {
        (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
    };
    for case in 0..600 {
        let r = matrix_from_attitude(&Attitude {
            roll_rad: (rng.uniform() - 0.5) * 80f64.to_radians(),
            pitch_rad: (rng.uniform() - 0.5) * 80f64.to_radians(),
            azimuth_rad: rng.uniform() * std::f64::consts::TAU,
        });
        let centre = Vector3::new(-20.0, 700.0, 5.0);
        let size = 0.1 + 0.9 * rng.uniform();
        let pts: Vec<Vector3<f64>> = [(-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5), (0.5, 0.5)]
            .iter()
            .map(|&(x, z): &(f64, f64)| {
                let local = Vector3::new(
                    x * size + 0.1 * size * rng.normal(),
                    1e-3 * rng.normal(),
                    z * size + 0.1 * size * rng.normal(),
                );
                r.transpose() * local + centre
            })
            .collect();
        let r3 = three_point_frame(&pts[0], &pts[1], &pts[2]).unwrap();
        let normal = Vector3::new(r3[(1, 0)], r3[(1, 1)], r3[(1, 2)]);
        let station = centre - normal * (5.0 + 60.0 * rng.uniform());
        let acc = match case % 4 {
            0 => SurveyAccuracy {
                station_enh: Some([station.x, station.y, station.z]),
                ..SurveyAccuracy::default()
            },
            1 => SurveyAccuracy {
                distance_m: 3.0 + 80.0 * rng.uniform(),
                ..SurveyAccuracy::default()
            },
            2 => SurveyAccuracy {
                distance_random_mm: None,
                ..SurveyAccuracy::default()
            },
            _ => SurveyAccuracy {
                point_sigma_mm: Some(0.2 + rng.uniform()),
                ..SurveyAccuracy::default()
            },
        };
        let four = case % 2 == 0;
        let used = if four { &pts[..] } else { &pts[..3] };
        let frame = |p: &[Vector3<f64>]| {
            if four {
                four_point_frame(&p[0], &p[1], &p[2], &p[3]).unwrap()
            } else {
                three_point_frame(&p[0], &p[1], &p[2]).unwrap()
            }
        };
        let angles = |p: &[Vector3<f64>]| {
            let a = attitude_from_matrix(&frame(p)).unwrap();
            [a.roll_rad, a.pitch_rad, a.azimuth_rad]
        };
        let h = 1e-6;
        let mut want = Matrix3::<f64>::zeros();
        for k in 0..used.len() {
            let mut jac = Matrix3::zeros();
            for c in 0..3 {
                let (mut lo, mut hi) = (used.to_vec(), used.to_vec());
                lo[k][c] -= h;
                hi[k][c] += h;
                let (a_lo, a_hi) = (angles(&lo), angles(&hi));
                for i in 0..3 {
                    jac[(i, c)] = wrap(a_hi[i] - a_lo[i]) / (2.0 * h);
                }
            }
            // Without a station the line of sight is the normal of the frame in use.
            let r = frame(used);
            let in_use = Vector3::new(r[(1, 0)], r[(1, 1)], r[(1, 2)]);
            want += jac * point_covariance(&used[k], &in_use, &acc) * jac.transpose();
        }
        let got = attitude_covariance(used, &frame(used), &acc).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let scale = (want[(i, i)] * want[(j, j)]).sqrt();
                assert!(
                    (got[(i, j)] - want[(i, j)]).abs() <= 1e-5 * scale,
                    "case {case} (four: {four}), [{i},{j}]: analytic {}, differences {}",
                    got[(i, j)],
                    want[(i, j)]
                );
            }
        }
    }
}

/// The default survey (1″ at 50 m: 0.242 mm across the line of sight; 0.3 mm of random
/// distance error along it) on a 0.4 m × 0.3 m rectangle facing the station: roll comes
/// from the distances to a and c, 0.3 m apart (σ = 0.3·√2/300 rad = 0.0810°), pitch from
/// their positions across the line of sight over the 0.4 m of a–b
/// (σ = 0.2424·√2/400 rad = 0.0491°).
#[test]
fn the_random_edm_part_sets_the_roll_sigma_and_the_angle_the_pitch() {
    let (w, h) = (0.2, 0.15);
    let pts = [(-w, -h), (w, -h), (-w, h)].map(|(x, z)| Vector3::new(x, 0.0, z));
    let s = attitude_sigma(&pts, &SurveyAccuracy::default()).unwrap();
    let roll = (0.3e-3 * 2f64.sqrt() / (2.0 * h)).to_degrees();
    let across_m = 50.0 * (1.0f64 / 3600.0).to_radians();
    let pitch = (across_m * 2f64.sqrt() / (2.0 * w)).to_degrees();
    assert!(
        (s.roll_rad.to_degrees() - roll).abs() < 1e-3 * roll,
        "{s:?} vs {roll}"
    );
    assert!(
        (s.pitch_rad.to_degrees() - pitch).abs() < 1e-3 * pitch,
        "{s:?} vs {pitch}"
    );
    // All of 1 mm + 1.5 ppm at 50 m per point: 1.075 mm, 3.58 times as much roll.
    let all = attitude_sigma(
        &pts,
        &SurveyAccuracy {
            distance_random_mm: None,
            ..SurveyAccuracy::default()
        },
    )
    .unwrap();
    let ratio = all.roll_rad / s.roll_rad;
    assert!((ratio - 1.075 / 0.3).abs() < 1e-3, "{ratio}");
}

#[test]
fn isotropic_half_millimetre_noise_gives_about_a_tenth_of_a_degree() {
    let acc = SurveyAccuracy {
        point_sigma_mm: Some(0.5),
        ..SurveyAccuracy::default()
    };
    let s = attitude_sigma(&standard_points(), &acc).unwrap();
    // Roll: a and c differ by 0.4 m along Z; σ of their Y difference is 0.5·√2 mm.
    let expected = (0.5e-3 * 2f64.sqrt() / 0.4).to_degrees();
    assert!(
        (s.roll_rad.to_degrees() - expected).abs() / expected < 0.05,
        "{}",
        s.roll_rad.to_degrees()
    );
}

fn noisy() -> SynthParams {
    SynthParams {
        poses: 300,
        point_sigma_mm: 0.05,
        reading_sigma_deg: 0.01,
        seed: 11,
        ..SynthParams::default()
    }
}

fn known_noise(p: &SynthParams) -> Settings {
    Settings {
        survey: Some(SurveyAccuracy {
            point_sigma_mm: Some(p.point_sigma_mm),
            ..SurveyAccuracy::default()
        }),
        inclinometer_sigma_deg: Some(p.reading_sigma_deg),
        ..Settings::default()
    }
}

fn model<'a>(r: &'a Report, id: &str) -> &'a inclinocal::report::ModelReport {
    r.models.iter().find(|m| m.id.as_str() == id).unwrap()
}

#[test]
fn goodness_of_fit_is_about_one_for_the_true_model_and_large_for_eq13() {
    let p = noisy();
    let (ds, _) = dataset(&p, known_noise(&p));
    let r = calibrate(&ds);
    let gof = model(&r, "M4").gof.unwrap();
    assert!((0.8..=1.2).contains(&gof), "M4 gof {gof}");
    let gof2 = model(&r, "M2").gof.unwrap();
    assert!(gof2 > 3.0, "M2 gof {gof2}");
}

#[test]
fn a_six_millimetre_blunder_is_flagged_on_its_pose_and_reflector() {
    let p = SynthParams {
        poses: 12,
        ..noisy()
    };
    let (mut ds, _) = dataset(&p, known_noise(&p));
    if let Some(f) = ds.poses[4].reflectors.as_mut() {
        f.c[1] += 0.006;
    }
    let r = calibrate(&ds);
    for (i, pose) in r.poses.iter().enumerate() {
        let rigid = pose.rigid.as_ref().unwrap();
        if i == 4 {
            assert!(!rigid.ok && rigid.suspect == Some('c'), "{rigid:?}");
            // Only the in-screen component of the 6 mm shift changes distances.
            assert!(rigid.max_deviation_mm > 2.0, "{rigid:?}");
        } else {
            assert!(rigid.ok, "pose {i} {rigid:?}");
        }
    }
    assert!(r
        .problems
        .iter()
        .any(|pr| pr.pose.as_deref() == Some("5") && pr.message.contains("reflector c")));
    // The fit sees it too: M4's leave-one-out test flags pose 5.
    assert!(
        model(&r, "M4").flags.iter().any(|f| f.pose == "5"),
        "{:?}",
        model(&r, "M4").flags
    );
}

#[test]
fn tolerance_is_not_measurable_with_a_ts12_reference_at_twelve_metres() {
    let p = SynthParams {
        poses: 12,
        ..noisy()
    };
    let (ds, _) = dataset(&p, Settings::default());
    let r = calibrate(&ds);
    assert!(!r.accuracy.measurable, "{}", r.accuracy.message);
    let sigma = r.accuracy.expected_sigma_deg;
    assert!(sigma.roll_deg > 0.05 && sigma.pitch_deg > 0.02, "{sigma:?}");
    let (ds, _) = dataset(
        &p,
        Settings {
            tolerance_deg: Some(3.0 * sigma.roll_deg.max(sigma.pitch_deg) * 1.01),
            ..Settings::default()
        },
    );
    assert!(calibrate(&ds).accuracy.measurable);
}

#[test]
fn four_point_frame_differs_little_from_three_point_on_noisy_data() {
    let p = SynthParams {
        poses: 12,
        ..noisy()
    };
    let (mut ds, _) = dataset(&p, Settings::default());
    ds.settings.frame = Some(inclinocal::dataset::FrameKind::FourPoint);
    let r = calibrate(&ds);
    for pose in &r.poses {
        let d = pose.four_vs_three_deg.unwrap();
        assert!(d > 0.0 && d < 0.05, "{d}");
    }
    assert!(model(&r, "M4").ok);
}
