//! A coefficient set says how its readings are read (file version 3): apply, verify and
//! `correct_text` read with it by default and refuse a setting that contradicts it. The
//! data are simulated raw tilts of a sensor turned ψ = 2° (src/synth.rs), so the truth of
//! every pose is known independently of the fit.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::apply::correct_text;
use inclinocal::files::coefficient_set::{AxisOrder, CoefficientSet};
use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::readings::ReadingKind;
use inclinocal::report::{calibrate_read_as, verify_read_as};
use inclinocal::synth::{generate, SynthParams};
use inclinocal::text::units::AngleUnit;

fn tilt_data() -> (inclinocal::synth::SynthData, TextInput) {
    let data = generate(&SynthParams {
        raw_tilts: true,
        ..Default::default()
    })
    .unwrap();
    let input = TextInput {
        points: data.points_text.clone(),
        readings: data.readings_text.clone(),
        references: String::new(),
        options: TextOptions {
            reading_kind: ReadingKind::Tilts,
            ..Default::default()
        },
    };
    (data, input)
}

fn m4_set(input: &TextInput) -> CoefficientSet {
    let (ds, problems) = dataset_from_text(input);
    assert!(problems.is_empty(), "{problems:?}");
    let report = calibrate_read_as(&ds, ReadingKind::Tilts, AngleUnit::Deg);
    let m4 = report
        .models
        .iter()
        .find(|m| m.id.as_str() == "M4")
        .unwrap();
    m4.coefficient_set.clone().unwrap()
}

#[test]
fn the_set_carries_how_its_readings_were_read() {
    let (_, input) = tilt_data();
    let set = m4_set(&input);
    assert_eq!(set.version, 3);
    let c = set.readings.expect("a version-3 set says how it reads");
    assert_eq!(c.reading_kind, ReadingKind::Tilts);
    assert_eq!(c.reading_unit, AngleUnit::Deg);
    assert_eq!(c.axis_order, AxisOrder::TiltXTiltY);
    let json = serde_json::to_value(&set).unwrap();
    assert_eq!(json["readings"]["reading_kind"], "tilts");
    assert_eq!(json["readings"]["axis_order"], "tilt_x_tilt_y");
    // And back.
    let back: CoefficientSet = serde_json::from_value(json).unwrap();
    assert_eq!(back, set);
}

/// Tolerance: 0.02° on each corrected angle (reading noise 0.003°, points 0.05 mm on a
/// 0.4 m screen: the fitted correction is good to a few thousandths of a degree).
#[test]
fn apply_reads_as_the_set_says_and_refuses_a_contradiction() {
    let (data, input) = tilt_data();
    let set = m4_set(&input);
    // Default: as the set says (raw tilts), every pose corrected to its truth.
    let out = correct_text(&set, &data.readings_text, None, None);
    assert!(out.problems.is_empty(), "{:?}", out.problems);
    assert_eq!(out.corrected.len(), data.poses.len());
    for (c, truth) in out.corrected.iter().zip(&data.poses) {
        assert!(
            (c.roll_deg.unwrap() - truth.roll_deg).abs() < 0.02,
            "{c:?} {truth:?}"
        );
        assert!(
            (c.pitch_deg.unwrap() - truth.pitch_deg).abs() < 0.02,
            "{c:?} {truth:?}"
        );
    }
    // The same kind given explicitly: the same result.
    let same = correct_text(&set, &data.readings_text, Some(ReadingKind::Tilts), None);
    assert_eq!(same, out);
    // Read as angles (the old default): refused, naming both, nothing corrected.
    for (kind, unit) in [
        (Some(ReadingKind::Angles), None),
        (None, Some(AngleUnit::Gon)),
    ] {
        let refused = correct_text(&set, &data.readings_text, kind, unit);
        assert!(refused.corrected.is_empty());
        assert_eq!(refused.problems.len(), 1);
        let p = &refused.problems[0];
        assert_eq!(p.code, "set_convention_conflict");
        assert!(
            p.message.contains("raw tilts θx, θy in degrees"),
            "{}",
            p.message
        );
    }
    // A version-2 set (no convention) is read with the settings, and that is said; read
    // as angles it is wrong by far more than the tolerance (what went unsaid before).
    let old = CoefficientSet {
        version: 2,
        readings: None,
        ..set.clone()
    };
    let out = correct_text(&old, &data.readings_text, None, None);
    assert_eq!(out.problems[0].code, "set_convention_unknown");
    assert!(out.problems[0].message.contains("angles α′, β′ in degrees"));
    let worst = out
        .corrected
        .iter()
        .zip(&data.poses)
        .map(|(c, t)| (c.roll_deg.unwrap() - t.roll_deg).abs())
        .fold(0.0, f64::max);
    assert!(worst > 0.5, "{worst}");
}

#[test]
fn verify_refuses_readings_set_otherwise_than_the_set() {
    let (_, input) = tilt_data();
    let set = m4_set(&input);
    let (ds, _) = dataset_from_text(&input);
    let ok = verify_read_as(&ds, &set, Some(ReadingKind::Tilts), Some(AngleUnit::Deg));
    assert!(ok.problems.is_empty(), "{:?}", ok.problems);
    assert_eq!(ok.models.len(), 1);
    let max = ok.models[0].max_abs_deg.unwrap();
    // Residuals against the surveyed reference (its own noise included): 0.05°.
    assert!(max.roll_deg < 0.05 && max.pitch_deg < 0.05, "{max:?}");
    // One verdict rule for a fit and a given set: on the poses it was fitted to, the set's
    // 95 % is its fit's without the parameters' part, never more, so a set whose fit
    // passes passes here too (not judged by its largest residual against a noisy
    // reference).
    let fit = calibrate_read_as(&ds, ReadingKind::Tilts, AngleUnit::Deg);
    let fitted = fit.models.iter().find(|m| m.id.as_str() == "M4").unwrap();
    let (v, f) = (
        ok.models[0].predicted_95_deg.unwrap(),
        fitted.predicted_95_deg.unwrap(),
    );
    assert!(
        v.roll_deg <= f.roll_deg && v.pitch_deg <= f.pitch_deg,
        "{v:?} {f:?}"
    );
    assert_eq!(ok.models[0].pass, v.roll_deg <= 0.02 && v.pitch_deg <= 0.02);
    // The page's default setting (angles) on the same texts: no model, one problem.
    let as_angles = dataset_from_text(&TextInput {
        options: TextOptions::default(),
        ..input.clone()
    })
    .0;
    let refused = verify_read_as(
        &as_angles,
        &set,
        Some(ReadingKind::Angles),
        Some(AngleUnit::Deg),
    );
    assert!(refused.models.is_empty());
    assert_eq!(refused.problems[0].code, "set_convention_conflict");
}

#[test]
fn a_contradicting_axis_order_is_refused() {
    let (data, input) = tilt_data();
    let mut set = m4_set(&input);
    if let Some(c) = set.readings.as_mut() {
        c.axis_order = AxisOrder::RollPitch;
    }
    let out = correct_text(&set, &data.readings_text, None, None);
    assert!(out.corrected.is_empty());
    assert_eq!(out.problems[0].code, "set_axis_order");
}
