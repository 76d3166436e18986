//! One verdict per model: `pass` is the stated 95 % against the tolerance, the same in the
//! coefficient file's `fit.pass`; leave-one-out residuals beyond the tolerance of a model
//! that passes are a caution with its meaning, never a second pass or fail.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::Dataset;
use inclinocal::report::{calibrate, Report};
use inclinocal::synth::{generate, SynthParams};

/// The coefficient file's `fit.pass` of a model.
fn file_pass(m: &inclinocal::report::ModelReport) -> Option<bool> {
    m.coefficient_set.as_ref()?.fit.as_ref()?.pass
}

/// M4's report.
fn model_m4(r: &Report) -> &inclinocal::report::ModelReport {
    r.models.iter().find(|m| m.id.as_str() == "M4").unwrap()
}

fn with_tolerance(ds: &Dataset, tol: f64) -> Report {
    let mut ds = ds.clone();
    ds.settings.tolerance_deg = Some(tol);
    calibrate(&ds)
}

#[test]
fn leave_one_out_is_a_caution_not_a_second_verdict() {
    let data = generate(&SynthParams {
        seed: 7,
        point_sigma_mm: 0.3,
        ..Default::default()
    })
    .unwrap();
    let ds = data.dataset();
    let first = calibrate(&ds);
    let m4 = model_m4(&first);
    let p95 = m4.predicted_95_deg.unwrap();
    let loo = m4.loo_max_abs_deg.unwrap();
    let stated = p95.roll_deg.max(p95.pitch_deg);
    let loo_max = loo.roll_deg.max(loo.pitch_deg);
    // Twelve poses: the largest leave-one-out residual lies beyond the 95 % of one reading.
    assert!(loo_max > stated * 1.05, "{loo_max} {stated}");
    // A tolerance between them: the model passes, with the caution.
    let tol = (stated + loo_max) / 2.0;
    let r = with_tolerance(&ds, tol);
    let m4 = model_m4(&r);
    assert!(m4.pass);
    assert_eq!(m4.verdict.as_ref().unwrap().code, "verdict_within");
    assert_eq!(file_pass(m4), Some(true));
    assert_eq!(m4.cautions.len(), 1);
    assert_eq!(m4.cautions[0].code, "caution_loo");
    // Below the stated 95 %: fails, everywhere, with no caution (nothing disagrees).
    let r = with_tolerance(&ds, stated * 0.95);
    let m4 = model_m4(&r);
    assert!(!m4.pass);
    assert_eq!(m4.verdict.as_ref().unwrap().code, "verdict_beyond");
    assert_eq!(file_pass(m4), Some(false));
    assert!(m4.cautions.is_empty());
    // Beyond both: passes, no caution.
    let r = with_tolerance(&ds, loo_max * 1.1);
    let m4 = model_m4(&r);
    assert!(m4.pass && m4.cautions.is_empty());
    // Every model: pass is exactly the verdict's "within".
    for m in r.models.iter().filter(|m| m.ok) {
        let within = m
            .verdict
            .as_ref()
            .is_some_and(|v| v.code == "verdict_within");
        assert_eq!(m.pass, within, "{}", m.id.as_str());
    }
}

/// A sensor turned ψ = 0.6° about the vertical (the generator's truth): M2 cannot model
/// the turn and fails, M4 passes on the same poses; M2's advice says what M4 found, and
/// it advises no "more poses".
#[test]
fn a_failing_model_is_told_what_a_passing_one_found() {
    let data = generate(&SynthParams {
        psi_deg: 0.6,
        tilt_range_deg: 5.0,
        seed: 3,
        ..Default::default()
    })
    .unwrap();
    // A tolerance of 0.04° (the generator's 0.2 m screen gives M4 about ±0.03° in pitch).
    let mut ds = data.dataset();
    ds.settings.tolerance_deg = Some(0.04);
    let r = calibrate(&ds);
    let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
    let m4 = r.models.iter().find(|m| m.id.as_str() == "M4").unwrap();
    assert!(
        m4.pass && !m2.pass,
        "M4 {:?} {:?} M2 {:?}",
        m4.verdict,
        m4.insufficient,
        m2.verdict
    );
    let better = m2.better.as_ref().expect("M2 is told");
    assert_eq!(better.code, "better_model_turn");
    // ψ as M4 fitted it, to the message's two decimals, and the truth within 0.05°.
    let psi = match m4.parameters.as_ref().unwrap() {
        inclinocal::models::Parameters::M4(p) => p.psi_deg,
        _ => unreachable!(),
    };
    assert!((psi - 0.6).abs() < 0.05, "{psi}");
    assert!(
        better.message.contains(&format!("ψ = {psi:.2}°")),
        "{}",
        better.message
    );
    assert!(better.message.contains("M4 passes"), "{}", better.message);
    assert!(m2.more_poses.is_none());
    // The passing model is told nothing.
    assert!(m4.better.is_none());
    // Nothing passes (a tolerance below every 95 %): no advice, "more poses" as before.
    let mut ds = data.dataset();
    ds.settings.tolerance_deg = Some(0.001);
    let r = calibrate(&ds);
    assert!(r.models.iter().all(|m| m.better.is_none()));
}

/// A pose is not flagged for a residual the report shows as 0.0000 (or one within a
/// reading's own σ), whatever its ratio to the others; a real outlier still is.
#[test]
fn no_flag_on_a_residual_of_nothing() {
    use inclinocal::input::{dataset_from_text, TextInput};
    let refs: Vec<(f64, f64)> = (0..10)
        .map(|k| ((k as f64 - 4.5) * 1.1, ((k * 7 % 10) as f64 - 4.5) * 0.9))
        .collect();
    let text = |off: f64| {
        let mut readings = String::new();
        let mut references = String::new();
        for (k, (a, b)) in refs.iter().enumerate() {
            // M2's truth k = 1.01, b = 0.2°, a wobble of 1e-7° and pose 3 off by `off`.
            let wobble = if k % 2 == 0 { 1e-7 } else { -1e-7 };
            let extra = if k == 3 { off } else { 0.0 };
            readings.push_str(&format!(
                "{k} {} {}\n",
                (a - 0.2) / 1.01 + wobble,
                (b - 0.2) / 1.01 - wobble + extra
            ));
            references.push_str(&format!("{k} {a} {b}\n"));
        }
        TextInput {
            readings,
            references,
            ..Default::default()
        }
    };
    let flags = |off: f64| {
        let (ds, _) = dataset_from_text(&text(off));
        let r = calibrate(&ds);
        let m = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
        m.flags.len()
    };
    assert_eq!(flags(3e-5), 0);
    assert_eq!(flags(0.05), 1);
}

/// A survey's points (ids without reflector letters, no readings) are said to look like a
/// survey, once, and points left over after the groups are said once, not once each.
#[test]
fn a_survey_is_not_taken_for_calibration_poses() {
    use inclinocal::input::{dataset_from_text, TextInput};
    let points: String = (0..15)
        .map(|k| {
            format!(
                "{} {} {} {}\n",
                101 + k,
                500000.0 + k as f64,
                3000000.0 + 2.0 * k as f64,
                20.0
            )
        })
        .collect();
    let (_, problems) = dataset_from_text(&TextInput {
        points,
        readings: "1 0.1 0.2\n".into(),
        ..Default::default()
    });
    assert_eq!(problems[0].code, "points_look_like_survey", "{problems:?}");
    assert!(
        problems[0].message.contains("15 points"),
        "{}",
        problems[0].message
    );
    assert!(
        problems[0].message.contains("3 poses"),
        "{}",
        problems[0].message
    );
    assert!(
        problems[0]
            .message
            .contains("2 of those have no inclinometer reading"),
        "{}",
        problems[0].message
    );
    assert_eq!(
        problems
            .iter()
            .filter(|p| p.code == "points_left_over")
            .count(),
        1
    );
}
