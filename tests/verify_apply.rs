//! Verify and apply a coefficient set: residuals and corrections computed
//! independently here from the formulas of docs/method.md.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::apply::{correct, correct_text, ReadingIn};
use inclinocal::dataset::{Dataset, PoseInput, Reading, RollPitch};
use inclinocal::files::coefficient_set::{CoefficientSet, ReadingConvention, FORMAT};
use inclinocal::geometry::{roll_pitch_from_up, rot_x, rot_y, rot_z, up_from_roll_pitch};
use inclinocal::readings::ReadingKind;
use inclinocal::report::{calibrate, verify};
use inclinocal::text::units::AngleUnit;

fn set(
    json_model: &str,
    params: inclinocal::files::coefficient_set::SetParameters,
) -> CoefficientSet {
    CoefficientSet {
        format: FORMAT.into(),
        version: 3,
        model: json_model.into(),
        angle_unit: AngleUnit::Deg,
        parameters: params,
        tolerance_deg: None,
        fit: None,
        created: None,
        instruments: Default::default(),
        readings: Some(ReadingConvention::new(
            ReadingKind::Angles,
            AngleUnit::Deg,
            false,
        )),
    }
}

fn poses() -> Vec<PoseInput> {
    [
        (1.0, 2.0, 1.7, 2.4),
        (-3.0, 0.5, -2.2, 1.1),
        (4.0, -1.0, 4.9, -0.2),
    ]
    .iter()
    .enumerate()
    .map(|(i, &(ra, rb, a, b))| PoseInput {
        id: format!("P{i}").into(),
        reflectors: None,
        reference: Some(RollPitch {
            roll_deg: ra,
            pitch_deg: rb,
        }),
        inclinometer: Reading::Angles {
            roll_deg: a,
            pitch_deg: b,
        },
        excluded: false,
        reading_stats: None,
        derived_reflector: None,
    })
    .collect()
}

#[test]
fn verify_m2_reproduces_hand_computed_residuals() {
    let (k1, b1, k2, b2) = (1.01, 0.2, 0.98, -0.3);
    let s = set(
        "M2",
        inclinocal::files::coefficient_set::SetParameters {
            k1: Some(k1),
            b1: Some(b1),
            k2: Some(k2),
            b2: Some(b2),
            ..Default::default()
        },
    );
    let ds = Dataset {
        poses: poses(),
        ..Dataset::default()
    };
    let r = verify(&ds, &s);
    assert_eq!(r.models.len(), 1);
    let m = &r.models[0];
    assert_eq!(m.id.as_str(), "M2");
    for (i, p) in poses().iter().enumerate() {
        let Reading::Angles {
            roll_deg,
            pitch_deg,
        } = p.inclinometer
        else {
            panic!()
        };
        let refs = p.reference.unwrap();
        // Residual = reference − (k·reading + b), in degrees (b is in degrees too).
        let er = refs.roll_deg - (k1 * roll_deg + b1);
        let ep = refs.pitch_deg - (k2 * pitch_deg + b2);
        let got = m.residuals[i].unwrap();
        assert!((got.roll_deg - er).abs() < 1e-12 && (got.pitch_deg - ep).abs() < 1e-12);
        assert_eq!(m.loo_residuals[i], m.residuals[i]);
    }
    assert!(!m.pass);
}

#[test]
fn a_fitted_set_exported_and_verified_gives_the_same_residuals() {
    let ds = Dataset {
        poses: poses(),
        ..Dataset::default()
    };
    let fitted = calibrate(&ds);
    for m in fitted.models.iter().filter(|m| m.ok) {
        let s = m.coefficient_set.clone().unwrap();
        let v = verify(&ds, &s);
        for (a, b) in m.residuals.iter().zip(&v.models[0].residuals) {
            let (a, b) = (a.unwrap(), b.unwrap());
            assert!((a.roll_deg - b.roll_deg).abs() < 1e-12, "{}", m.id);
            assert!((a.pitch_deg - b.pitch_deg).abs() < 1e-12, "{}", m.id);
        }
    }
}

#[test]
fn apply_m4_matches_the_exact_rotation_and_units_convert() {
    let (da, db, psi) = (-0.4f64, 0.6f64, 2.0f64);
    let q = rot_y(db.to_radians()) * rot_x(da.to_radians()) * rot_z(psi.to_radians());
    let (true_a, true_b) = (5f64.to_radians(), -3f64.to_radians());
    let (ra, rb) = roll_pitch_from_up(&(q * up_from_roll_pitch(true_a, true_b))).unwrap();
    // The same set in gon: 1 gon = 0.9°.
    let s = CoefficientSet {
        angle_unit: AngleUnit::Gon,
        ..set(
            "M4",
            inclinocal::files::coefficient_set::SetParameters {
                delta_alpha: Some(da / 0.9),
                delta_beta: Some(db / 0.9),
                psi: Some(psi / 0.9),
                ..Default::default()
            },
        )
    };
    let out = correct(
        &s,
        &[ReadingIn {
            id: Some("x".into()),
            reading: Reading::Angles {
                roll_deg: ra.to_degrees(),
                pitch_deg: rb.to_degrees(),
            },
        }],
    );
    let c = &out.corrected[0];
    assert!(
        (c.roll_deg.unwrap() - 5.0).abs() < 1e-10 && (c.pitch_deg.unwrap() + 3.0).abs() < 1e-10
    );
    // Pasted list with a bad line: the problem names it, the good line is corrected.
    let text = format!("a {} {}\nb x 1\n", ra.to_degrees(), rb.to_degrees());
    let out = correct_text(&s, &text, Some(ReadingKind::Angles), Some(AngleUnit::Deg));
    assert_eq!(out.corrected.len(), 1);
    assert_eq!(out.problems[0].line, Some(2));
}

#[test]
fn malformed_sets_are_refused_with_a_reason() {
    let mut s = set("M2", Default::default());
    assert!(s
        .coefficients()
        .unwrap_err()
        .message
        .contains("k1 is missing"));
    s.model = "M9".into();
    assert!(s
        .coefficients()
        .unwrap_err()
        .message
        .contains("unknown model"));
    s.format = "something".into();
    assert!(s
        .coefficients()
        .unwrap_err()
        .message
        .contains("not a coefficient set"));
    let mut s = set(
        "M0",
        inclinocal::files::coefficient_set::SetParameters {
            b1: Some(f64::NAN),
            b2: Some(0.0),
            ..Default::default()
        },
    );
    assert!(s.coefficients().unwrap_err().message.contains("finite"));
    s.version = 7;
    assert!(s.coefficients().unwrap_err().message.contains("version 7"));
    let ds = Dataset {
        poses: poses(),
        ..Dataset::default()
    };
    let r = verify(&ds, &s);
    assert!(r.models.is_empty() && r.problems.iter().any(|p| p.message.contains("version 7")));
}

#[test]
fn goodness_of_fit_counts_fitted_parameters_and_none_for_a_given_set() {
    // √(χ²/ν) recomputed from the report's own residuals and σ: each pose's expected
    // variance is its reference σ² + the inclinometer σ² (no repeated readings here).
    // A fit has ν = 2n − p (per angle n − p/2); a given set fitted nothing, ν = 2n.
    use inclinocal::dataset::{Settings, SurveyAccuracy};
    use inclinocal::synth::{generate, SynthParams};
    let mut ds = generate(&SynthParams {
        poses: 9,
        point_sigma_mm: 0.05,
        reading_sigma_deg: 0.01,
        seed: 3,
        ..SynthParams::default()
    })
    .unwrap()
    .dataset();
    ds.settings = Settings {
        survey: Some(SurveyAccuracy {
            point_sigma_mm: Some(0.05),
            ..SurveyAccuracy::default()
        }),
        inclinometer_sigma_deg: Some(0.01),
        ..Settings::default()
    };
    let expect = |r: &inclinocal::report::Report, m: &inclinocal::report::ModelReport, p: f64| {
        let incl = r.accuracy.inclinometer_sigma_deg;
        let (mut chi, mut n) = ([0.0f64; 2], 0.0);
        for (pose, res) in r.poses.iter().zip(&m.residuals) {
            let (s, res) = (pose.reference_sigma_deg.unwrap(), res.unwrap());
            chi[0] += res.roll_deg.powi(2) / (s.roll_deg.powi(2) + incl * incl);
            chi[1] += res.pitch_deg.powi(2) / (s.pitch_deg.powi(2) + incl * incl);
            n += 1.0;
        }
        let gof = ((chi[0] + chi[1]) / (2.0 * n - p)).sqrt();
        let close = |a: f64, b: f64| ((a - b) / b).abs() < 1e-12;
        assert!(
            close(m.gof.unwrap(), gof),
            "{} gof {:?} vs {gof}",
            m.id,
            m.gof
        );
        let per = m.gof_per_angle.unwrap();
        assert!(
            close(per.roll_deg, (chi[0] / (n - p / 2.0)).sqrt()),
            "{}",
            m.id
        );
        assert!(
            close(per.pitch_deg, (chi[1] / (n - p / 2.0)).sqrt()),
            "{}",
            m.id
        );
        let in_set = m
            .coefficient_set
            .as_ref()
            .unwrap()
            .fit
            .as_ref()
            .unwrap()
            .gof;
        assert_eq!(in_set, m.gof, "{}", m.id);
    };
    let fitted = calibrate(&ds);
    for m in &fitted.models {
        expect(&fitted, m, m.parameter_count as f64);
    }
    let m4 = fitted
        .models
        .iter()
        .find(|m| m.id.as_str() == "M4")
        .unwrap();
    assert_eq!(m4.parameter_count, 3);
    let given = verify(&ds, m4.coefficient_set.as_ref().unwrap());
    assert_eq!(given.models[0].parameter_count, 0);
    expect(&given, &given.models[0], 0.0);
}

#[test]
fn apply_reads_lines_without_an_id_numbered_in_order() {
    let s = set(
        "M0",
        inclinocal::files::coefficient_set::SetParameters {
            b1: Some(0.5),
            b2: Some(-0.25),
            ..Default::default()
        },
    );
    let out = correct_text(
        &s,
        "1.0 2.0\nP7 3.0 4.0\n-1.5 0.5\n",
        Some(ReadingKind::Angles),
        Some(AngleUnit::Deg),
    );
    assert!(out.problems.is_empty(), "{:?}", out.problems);
    let ids: Vec<&str> = out
        .corrected
        .iter()
        .map(|c| c.id.as_deref().unwrap())
        .collect();
    assert_eq!(ids, ["1", "P7", "2"]);
    // M0 adds b: −1.5 + 0.5, 0.5 − 0.25 (through radians: to rounding).
    assert!((out.corrected[2].roll_deg.unwrap() + 1.0).abs() < 1e-12);
    assert!((out.corrected[2].pitch_deg.unwrap() - 0.25).abs() < 1e-12);
}
