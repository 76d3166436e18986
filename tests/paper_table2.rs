//! The paper's Table 2 through the whole pipeline (text → dataset → report).
#![cfg(not(target_arch = "wasm32"))]

mod fixtures;

use inclinocal::examples::{PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES};
use inclinocal::input::{dataset_from_text, TextInput};
use inclinocal::models::Parameters;
use inclinocal::report::{calibrate, Report};

fn table2_report() -> Report {
    let input = TextInput {
        readings: PAPER_TABLE2_READINGS.into(),
        references: PAPER_TABLE2_REFERENCES.into(),
        ..TextInput::default()
    };
    let (ds, problems) = dataset_from_text(&input);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(ds.poses.len(), 10);
    calibrate(&ds)
}

#[test]
fn eq13_fit_gives_the_figures_quoted_and_fails_the_tolerance() {
    // The closed-form least-squares line gives these (tests/table2_oracle.rs).
    let r = table2_report();
    let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
    let Some(Parameters::M2(p)) = &m2.parameters else {
        panic!("M2 parameters")
    };
    assert!((p.k1 - 1.005962).abs() < 1e-6, "k1 {}", p.k1);
    assert!((p.b1_deg - 0.689335).abs() < 1e-6, "b1 {}", p.b1_deg);
    assert!((p.k2 - 0.820130).abs() < 1e-6, "k2 {}", p.k2);
    assert!((p.b2_deg - -1.187798).abs() < 1e-6, "b2 {}", p.b2_deg);
    let max = m2.max_abs_deg.unwrap();
    assert!(
        (max.roll_deg - 0.0202).abs() < 5e-5,
        "roll max {}",
        max.roll_deg
    );
    // Pitch fits no straight line to better than 0.2° (pose 1 stands out).
    assert!(max.pitch_deg > 0.2);
    assert!(!m2.pass, "0.0202° roll exceeds the default 0.02° tolerance");
}

#[test]
fn pitch_pose_one_is_flagged_by_eq13() {
    let r = table2_report();
    let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
    use inclinocal::report::Angle;
    let flagged: Vec<(&str, Angle)> = m2
        .flags
        .iter()
        .map(|f| (f.pose.as_str(), f.angle))
        .collect();
    assert!(flagged.contains(&("1", Angle::Pitch)), "{flagged:?}");
    assert!(!flagged.iter().any(|(_, a)| *a == Angle::Roll));
}

#[test]
fn excluding_pitch_pose_one_changes_k2() {
    let mut input = TextInput {
        readings: PAPER_TABLE2_READINGS.into(),
        references: PAPER_TABLE2_REFERENCES.into(),
        ..TextInput::default()
    };
    input.options.excluded = vec!["1".into()];
    let (ds, _) = dataset_from_text(&input);
    let r = calibrate(&ds);
    assert_eq!(r.used_count, 9);
    assert!(!r.poses[0].used && r.poses[0].excluded);
    let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
    let Some(Parameters::M2(p)) = &m2.parameters else {
        panic!()
    };
    // The closed-form line of poses 2–10 (tests/table2_oracle.rs): k₂ = 0.804770,
    // b₂ = −1.144384°.
    assert!((p.k2 - 0.804770).abs() < 1e-6, "k2 {}", p.k2);
    assert!((p.b2_deg - -1.144384).abs() < 1e-6, "b2 {}", p.b2_deg);
    // The excluded pose still shows its (prediction) residual, but not in the RMS.
    assert!(m2.residuals[0].is_some());
    // The report says what the exclusion changed.
    let Some(Parameters::M2(all)) = &m2.parameters_all_poses else {
        panic!("all-pose parameters")
    };
    assert!((all.k2 - 0.820130).abs() < 1e-6);
    assert!(
        m2.notes.iter().any(|n| n
            .message
            .contains("excluding pose(s) 1 changes the parameters")
            && n.message.contains("k2 0.820130")),
        "{:?}",
        m2.notes
    );
}

#[test]
fn m0_is_the_mean_error() {
    let r = table2_report();
    let m0 = &r.models[0];
    let Some(Parameters::M0(p)) = &m0.parameters else {
        panic!()
    };
    let refs = fixtures::table2_reference();
    let reads = fixtures::table2_readings();
    let mean = |k: usize| (0..10).map(|i| refs[i][k] - reads[i][k]).sum::<f64>() / 10.0;
    assert!((p.b1_deg - mean(0)).abs() < 1e-12);
    assert!((p.b2_deg - mean(1)).abs() < 1e-12);
}
