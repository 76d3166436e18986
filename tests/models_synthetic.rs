//! Models on simulated data with known mounting errors (the M3/M4 claims of docs/method.md).
#![cfg(not(target_arch = "wasm32"))]

mod independent;
use inclinocal::dataset::{Dataset, PoseInput, Reading};
use inclinocal::models::Parameters;
use inclinocal::report::{calibrate, ModelReport, Report};
use inclinocal::synth::{generate, SynthParams};

fn exact(params: SynthParams) -> Report {
    calibrate(&generate(&params).unwrap().dataset())
}

fn noiseless() -> SynthParams {
    SynthParams {
        poses: 14,
        psi_deg: 2.0,
        delta_alpha_deg: -0.4,
        delta_beta_deg: 0.6,
        point_sigma_mm: 0.0,
        reading_sigma_deg: 0.0,
        centre_m: [0.0, 0.0, 0.0],
        seed: 7,
        ..SynthParams::default()
    }
}

/// A pose from reference angles and reading angles, degrees.
fn angle_pose(id: String, reference: (f64, f64), reading: (f64, f64)) -> PoseInput {
    PoseInput {
        id: id.into(),
        reflectors: None,
        reference: Some(inclinocal::dataset::RollPitch {
            roll_deg: reference.0,
            pitch_deg: reference.1,
        }),
        inclinometer: Reading::Angles {
            roll_deg: reading.0,
            pitch_deg: reading.1,
        },
        excluded: false,
        reading_stats: None,
        derived_reflector: None,
    }
}

fn calibrate_poses(poses: Vec<PoseInput>) -> Report {
    calibrate(&Dataset {
        poses,
        ..Dataset::default()
    })
}

fn model<'a>(r: &'a Report, id: &str) -> &'a ModelReport {
    r.models.iter().find(|m| m.id.as_str() == id).unwrap()
}

fn worst(m: &ModelReport) -> f64 {
    let x = m.max_abs_deg.unwrap();
    x.roll_deg.max(x.pitch_deg)
}

#[test]
fn heading_error_defeats_eq13_but_not_m3_or_m4() {
    let r = exact(noiseless());
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    assert!(
        worst(model(&r, "M2")) > 0.15,
        "M2 {}",
        worst(model(&r, "M2"))
    );
    assert!(
        worst(model(&r, "M3")) < 0.01,
        "M3 {}",
        worst(model(&r, "M3"))
    );
    let m4 = model(&r, "M4");
    assert!(worst(m4) < 1e-9, "M4 {}", worst(m4));
    let Some(Parameters::M4(p)) = &m4.parameters else {
        panic!()
    };
    assert!((p.delta_alpha_deg + 0.4).abs() < 1e-6);
    assert!((p.delta_beta_deg - 0.6).abs() < 1e-6);
    assert!((p.psi_deg - 2.0).abs() < 1e-6);
    // M3's implied heading is close to the true ψ.
    let Some(Parameters::M3(p3)) = &model(&r, "M3").parameters else {
        panic!()
    };
    assert!((p3.psi_deg - 2.0).abs() < 0.05, "psi {}", p3.psi_deg);
    assert_eq!(r.recommended.map(|m| m.as_str()), Some("M4"));
}

#[test]
fn readings_as_angles_give_the_same_m4() {
    let r = exact(SynthParams {
        raw_tilts: false,
        ..noiseless()
    });
    let Some(Parameters::M4(p)) = &model(&r, "M4").parameters else {
        panic!()
    };
    assert!((p.psi_deg - 2.0).abs() < 1e-6);
}

#[test]
fn exact_data_without_mounting_error_leaves_no_residual_in_any_model() {
    let r = exact(SynthParams {
        psi_deg: 0.0,
        delta_alpha_deg: 0.0,
        delta_beta_deg: 0.0,
        ..noiseless()
    });
    for m in &r.models {
        assert!(worst(m) < 1e-9, "{} {}", m.id, worst(m));
        let loo = m.loo_max_abs_deg.unwrap();
        assert!(loo.roll_deg.max(loo.pitch_deg) < 1e-9, "{} loo", m.id);
    }
}

#[test]
fn loo_residuals_equal_explicit_refits() {
    // Leave-one-out by dropping the pose from the data set and refitting, for every model.
    let params = SynthParams {
        point_sigma_mm: 0.3,
        reading_sigma_deg: 0.01,
        poses: 8,
        ..noiseless()
    };
    let full = exact(params.clone());
    let data = generate(&params).unwrap();
    for drop in [0usize, 3, 7] {
        let mut ds = data.dataset();
        ds.poses[drop].excluded = true;
        let refit = calibrate(&ds);
        for (m_full, m_refit) in full.models.iter().zip(&refit.models) {
            let a = m_full.loo_residuals[drop].unwrap();
            let b = m_refit.residuals[drop].unwrap();
            assert!((a.roll_deg - b.roll_deg).abs() < 1e-9, "{} roll", m_full.id);
            assert!(
                (a.pitch_deg - b.pitch_deg).abs() < 1e-9,
                "{} pitch",
                m_full.id
            );
        }
    }
}

#[test]
fn constant_readings_make_linear_fits_fail_gracefully() {
    let r = calibrate_poses(
        (0..5)
            .map(|i| angle_pose(i.to_string(), (1.0, i as f64), (1.2, i as f64 + 0.1)))
            .collect(),
    );
    let m2 = model(&r, "M2");
    assert!(!m2.ok);
    assert!(m2.notes[0].message.contains("singular"), "{:?}", m2.notes);
    // M0 still fits.
    assert!(model(&r, "M0").ok);
}

#[test]
fn poses_tilted_about_one_axis_only() {
    use inclinocal::geometry::{roll_pitch_from_up, rot_x, rot_y, rot_z, up_from_roll_pitch};
    let q = rot_y(0.6f64.to_radians()) * rot_x((-0.4f64).to_radians()) * rot_z(2f64.to_radians());
    let poses = (0..9)
        .map(|i| {
            let roll = (-8.0 + 2.0 * i as f64).to_radians();
            let (ar, br) = roll_pitch_from_up(&(q * up_from_roll_pitch(roll, 0.0))).unwrap();
            angle_pose(
                i.to_string(),
                (roll.to_degrees(), 0.0),
                (ar.to_degrees(), br.to_degrees()),
            )
        })
        .collect();
    let r = calibrate_poses(poses);
    // M3 cannot separate the columns of K: singular or poorly determined, and it says so.
    let m3 = model(&r, "M3");
    assert!(!m3.ok || !m3.notes.is_empty(), "{:?}", m3.notes);
    // M4 still recovers ψ from exact data: the roll range carries it.
    let Some(Parameters::M4(p)) = &model(&r, "M4").parameters else {
        panic!()
    };
    assert!((p.psi_deg - 2.0).abs() < 1e-6, "{}", p.psi_deg);
}

#[test]
fn poses_all_at_one_attitude_cannot_determine_the_rotation() {
    let r = calibrate_poses(
        (0..4)
            .map(|i| angle_pose(i.to_string(), (1.0, 2.0), (1.1, 2.1)))
            .collect(),
    );
    let m4 = model(&r, "M4");
    assert!(!m4.ok, "{:?}", m4.parameters);
    assert!(m4.notes[0].message.contains("cannot determine"));
    assert!(model(&r, "M0").ok);
}

#[test]
fn m1_parameters_and_standard_errors_match_a_dense_least_squares_solution() {
    // Eq. 12's three rows per pose stacked into a 3n × 2 design, solved by nalgebra's SVD;
    // s² = SSE/(3n − 2) and σ(θⱼ) = √(s²·(XᵀX)⁻¹ⱼⱼ). Readings and references in radians,
    // tilted up to ±10° with noise, so that every row carries weight.
    let params = SynthParams {
        poses: 40,
        point_sigma_mm: 0.3,
        reading_sigma_deg: 0.02,
        seed: 5,
        ..SynthParams::default()
    };
    let r = exact(params);
    let n = r.poses.len();
    let mut x = nalgebra::DMatrix::<f64>::zeros(3 * n, 2);
    let mut y = nalgebra::DVector::<f64>::zeros(3 * n);
    for (i, p) in r.poses.iter().enumerate() {
        let (a, b) = {
            let s = p.reference.unwrap();
            (s.roll_deg.to_radians(), s.pitch_deg.to_radians())
        };
        let (ar, br) = {
            let s = p.reading.unwrap();
            (s.roll_deg.to_radians(), s.pitch_deg.to_radians())
        };
        // θ = (δα, δβ): α − α′ = −δβ, β − β′ = δα, 0 = δβ·α′ − δα·β′.
        x[(3 * i, 1)] = -1.0;
        y[3 * i] = a - ar;
        x[(3 * i + 1, 0)] = 1.0;
        y[3 * i + 1] = b - br;
        x[(3 * i + 2, 0)] = -br;
        x[(3 * i + 2, 1)] = ar;
    }
    let theta = x.clone().svd(true, true).solve(&y, 1e-15).unwrap();
    let e = &y - &x * &theta;
    let s2 = e.norm_squared() / (3 * n - 2) as f64;
    let cov = (x.transpose() * &x).try_inverse().unwrap() * s2;
    let Some(Parameters::M1(p)) = &model(&r, "M1").parameters else {
        panic!("M1 not fitted");
    };
    // Tolerances: 1e-9° on the parameters (~0.5°), 1e-7 relative on the standard errors.
    for (got, want) in [
        (p.delta_alpha_deg, theta[0].to_degrees()),
        (p.delta_beta_deg, theta[1].to_degrees()),
    ] {
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
    for (got, want) in [
        (
            p.se_delta_alpha_deg.unwrap(),
            cov[(0, 0)].sqrt().to_degrees(),
        ),
        (
            p.se_delta_beta_deg.unwrap(),
            cov[(1, 1)].sqrt().to_degrees(),
        ),
    ] {
        assert!(((got - want) / want).abs() < 1e-7, "{got} vs {want}");
    }
}

/// One verdict: precise reflectors judged with the default (TS12 at 12 m) σ settings
/// pass, and the page is told that the σ settings, not the data, are what is off; noisy
/// readings judged with tight settings are told the opposite; in between, that they agree.
#[test]
fn the_verdict_and_the_noise_check_say_what_the_data_support() {
    use inclinocal::synth::{generate, SynthParams};
    // A 20-pose set with the given noise, judged with the given inclinometer σ and,
    // when given, an isotropic survey σ per point.
    let run =
        |point_sigma_mm: f64, reading_sigma_deg: f64, set_sigma: f64, survey_mm: Option<f64>| {
            let d = generate(&SynthParams {
                point_sigma_mm,
                reading_sigma_deg,
                poses: 20,
                seed: 9,
                ..SynthParams::default()
            })
            .unwrap();
            let (mut ds, _) = inclinocal::input::dataset_from_text(&inclinocal::input::TextInput {
                points: d.points_text,
                readings: d.readings_text,
                options: inclinocal::input::TextOptions {
                    reading_kind: inclinocal::readings::ReadingKind::Tilts,
                    ..Default::default()
                },
                ..Default::default()
            });
            // Without an isotropic σ: the paper's TS12 (2″, 1 mm + 1.5 ppm at 12 m) with
            // all of its distance σ taken as random per point, ~0.2° of roll per pose.
            ds.settings.survey = Some(inclinocal::dataset::SurveyAccuracy {
                point_sigma_mm: survey_mm,
                angle_sigma_arcsec: 2.0,
                distance_m: 12.0,
                distance_random_mm: None,
                ..Default::default()
            });
            ds.settings.inclinometer_sigma_deg = Some(set_sigma);
            calibrate(&ds)
        };
    let r = run(0.02, 0.001, 0.005, None);
    let m4 = model(&r, "M4");
    assert!(m4.pass, "{:?}", m4.max_abs_deg);
    // The pessimistic survey σ predicts ~0.2° of roll noise, but the residuals show the
    // tolerance: the report says the data decide, not "not measurable" beside a pass.
    assert!(r.accuracy.expected_sigma_deg.roll_deg > 0.1);
    assert!(r.accuracy.measurable);
    assert_eq!(r.accuracy.message.code, "accuracy_shown_by_data");
    let v = m4.verdict.as_ref().unwrap();
    assert_eq!(v.code, "verdict_within", "{}", v.message);
    let p = m4.predicted_95_deg.unwrap();
    // Independent: with s = RMS · √(n/(n − p)) per angle, n = 20, p = 1.5, all of s
    // counted per pose, a corrected reading errs by its own noise (the inclinometer σ set,
    // 0.005°) and the parameters' part: M4's ψ is shared, so roll's part is
    // w₀₀·s_roll² + w₀₁·s_pitch² with the leverage weights of the readings (written
    // independently in tests/independent; about 1.5/20 in all).
    let rms = m4.rms_deg.unwrap();
    let k = (20.0f64 / 18.5).sqrt();
    let (s, s_pitch) = (rms.roll_deg * k, rms.pitch_deg * k);
    let readings = independent::used_readings(&r);
    let w = independent::weights(&readings);
    assert!(((w[0][0] + w[0][1]) * 20.0 - 1.5).abs() < 0.2, "{w:?}");
    // Over the calibrated range (tests/independent: 9 × 9 points over the readings' box
    // widened by half a step), Student's factor on what the residuals estimate (ν = 18.5),
    // and the 95 % of that mixture of normal errors (bisection on libm's erf).
    let points = independent::range_points(&readings);
    let k2 = (inclinocal::stats::t95(18.5) / 1.96).powi(2);
    let variances: Vec<f64> = points
        .iter()
        .map(|pt| {
            let w = independent::weights_over(&readings, &[*pt]);
            0.005f64.powi(2) + k2 * (w[0][0] * s * s + w[0][1] * s_pitch * s_pitch)
        })
        .collect();
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..100 {
        let q = 0.5 * (lo + hi);
        let covered = variances
            .iter()
            .map(|v| libm::erf(q / (2.0 * v).sqrt()))
            .sum::<f64>()
            / variances.len() as f64;
        if covered < 0.95 {
            lo = q;
        } else {
            hi = q;
        }
    }
    let want = hi;
    assert!(
        (p.roll_deg - want).abs() < 1e-6 * want,
        "{} vs {want}",
        p.roll_deg
    );
    assert_eq!(
        m4.noise_check.as_ref().map(|m| m.code),
        Some("noise_pessimistic"),
        "gof {:?}",
        m4.gof
    );
    // Noisy readings (0.05°) against a 0.0001° inclinometer σ and precise reflectors.
    let r = run(0.02, 0.05, 0.0001, None);
    let m4 = model(&r, "M4");
    // Per angle: the pessimistic survey σ predicts ~0.2° of roll noise, four times the 0.05°
    // the residuals show, while pitch agrees: the roll settings are what is off.
    assert_eq!(
        m4.noise_check.as_ref().map(|m| m.code),
        Some("noise_pessimistic"),
        "{:?}",
        m4.gof_per_angle
    );
    // With the survey σ tiny too, the scatter is far above what is set.
    let r = run(0.02, 0.05, 0.0001, Some(0.001));
    let m4 = model(&r, "M4");
    assert_eq!(m4.noise_check.as_ref().unwrap().code, "noise_optimistic");
    assert_eq!(m4.verdict.as_ref().unwrap().code, "verdict_beyond");
}
