//! A verdict needs data that can show it: references that vary, poses that tilt the
//! target, degrees of freedom to estimate the scatter; and a corrected reading is never
//! better than the inclinometer's own noise.

use inclinocal::examples::{PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES};
use inclinocal::input::{dataset_and_preview, TextInput};
use inclinocal::readings::ReadingKind;
use inclinocal::report::{calibrate, Report};
use inclinocal::synth::{generate, SynthParams};

fn report(input: &TextInput) -> Report {
    calibrate(&dataset_and_preview(input).0)
}

fn angles(readings: &str, references: &str) -> Report {
    report(&TextInput {
        readings: readings.into(),
        references: references.into(),
        ..TextInput::default()
    })
}

/// No model passes, none is recommended, and the report says it cannot be measured.
fn no_verdict(r: &Report, code: &str) {
    for m in &r.models {
        assert!(!m.pass, "{} passes", m.id.as_str());
        let v = m.verdict.as_ref().map(|v| v.code);
        assert!(v != Some("verdict_within"), "{}: {v:?}", m.id.as_str());
    }
    assert_eq!(r.recommended, None);
    assert!(!r.accuracy.measurable);
    assert!(
        r.problems.iter().any(|p| p.code == code),
        "{code} in {:?}",
        r.problems
    );
}

/// The paper's rows, with the pose id and the given text's columns.
fn rows(text: &str) -> Vec<(String, f64, f64)> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            (
                f[0].to_string(),
                f[1].parse().unwrap(),
                f[2].parse().unwrap(),
            )
        })
        .collect()
}

#[test]
fn references_that_do_not_vary_show_nothing() {
    // The paper's readings with every reference 0.5, −0.3: before, M2 fitted k₁ = 0 ± 0
    // and passed ±0.0000°.
    let refs: String = rows(PAPER_TABLE2_REFERENCES)
        .iter()
        .map(|(id, _, _)| format!("{id}\t0.5\t-0.3\n"))
        .collect();
    let r = angles(PAPER_TABLE2_READINGS, &refs);
    no_verdict(&r, "insufficient_span");
}

#[test]
fn identical_poses_show_nothing() {
    // Ten copies of the paper's pose 1: M0 and M1 fitted exactly and passed ±0.0000°.
    let (refs, reads): (String, String) = (1..=10)
        .map(|k| {
            (
                format!("{k}\t-0.7486\t-2.1073\n"),
                format!("{k}\t-1.4329\t-0.8734\n"),
            )
        })
        .unzip();
    let r = angles(&reads, &refs);
    no_verdict(&r, "insufficient_span");
    let span = r
        .problems
        .iter()
        .find(|p| p.code == "insufficient_span")
        .unwrap();
    assert!(
        span.message
            .contains("span only 0.000° of roll and 0.000° of pitch"),
        "{}",
        span.message
    );
    // Said once, not once per model.
    assert_eq!(
        r.problems
            .iter()
            .filter(|p| p.code == "insufficient_span")
            .count(),
        1
    );
}

#[test]
fn too_few_degrees_of_freedom_show_nothing() {
    // The paper's first three poses: M2 passed ±0.0002° with 1 degree of freedom per
    // angle, M3 with none, while all ten poses fail.
    let first = |t: &str| -> String {
        t.lines()
            .filter(|l| !l.starts_with('#'))
            .take(3)
            .map(|l| format!("{l}\n"))
            .collect()
    };
    let r = angles(
        &first(PAPER_TABLE2_READINGS),
        &first(PAPER_TABLE2_REFERENCES),
    );
    for m in &r.models {
        assert!(!m.pass, "{}", m.id.as_str());
        if m.ok {
            assert_eq!(
                m.insufficient.as_ref().map(|w| w.code),
                Some("insufficient_dof"),
                "{}",
                m.id.as_str()
            );
        }
    }
    let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
    let why = m2.insufficient.as_ref().unwrap();
    // 3 poses − 2 parameters per angle = 1; at least 3 are needed: 5 poses.
    assert!(
        why.message
            .contains("leaves 1 degree(s) of freedom per angle with 3 poses"),
        "{}",
        why.message
    );
    assert!(why.message.contains("at least 5 poses"), "{}", why.message);
    assert_eq!(r.accuracy.message.code, "accuracy_no_verdict");
    assert_eq!(r.recommended, None);
}

#[test]
fn degenerate_geometry_shows_nothing() {
    // One coordinate axis (H) multiplied by 1e245: every reference angle comes out 0.
    let d = generate(&SynthParams {
        point_sigma_mm: 0.0,
        ..SynthParams::default()
    })
    .unwrap();
    let points: String = d
        .points_text
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            if f.len() == 4 && !l.starts_with('#') {
                let h: f64 = f[3].parse().unwrap();
                format!("{}\t{}\t{}\t{:e}\n", f[0], f[1], f[2], h * 1e245)
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let mut input = TextInput {
        points,
        readings: d.readings_text,
        ..TextInput::default()
    };
    input.options.reading_kind = ReadingKind::Tilts;
    let r = report(&input);
    for m in &r.models {
        assert!(!m.pass, "{}", m.id.as_str());
        assert!(m
            .verdict
            .as_ref()
            .is_none_or(|v| v.code != "verdict_within"));
    }
}

#[test]
fn a_corrected_reading_is_never_better_than_the_inclinometer() {
    // Exact data (readings = the paper's references − 0.5°, + 0.2°): M2's residuals are 0,
    // its 95 % is 1.96 × the inclinometer σ set.
    let reads: String = rows(PAPER_TABLE2_REFERENCES)
        .iter()
        .map(|(id, a, b)| format!("{id}\t{}\t{}\n", a - 0.5, b + 0.2))
        .collect();
    for sigma in [0.005, 0.002] {
        let mut input = TextInput {
            readings: reads.clone(),
            references: PAPER_TABLE2_REFERENCES.into(),
            ..TextInput::default()
        };
        input.options.settings.inclinometer_sigma_deg = Some(sigma);
        let r = report(&input);
        let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
        assert!(m2.rms_deg.unwrap().roll_deg < 1e-12);
        let p = m2.predicted_95_deg.unwrap();
        assert_eq!((p.roll_deg, p.pitch_deg), (1.96 * sigma, 1.96 * sigma));
    }
}

#[test]
fn enough_good_poses_still_pass() {
    // The rules leave a real calibration alone: 12 tilted poses, precise data, M4 passes.
    let d = generate(&SynthParams {
        point_sigma_mm: 0.01,
        reading_sigma_deg: 0.001,
        ..SynthParams::default()
    })
    .unwrap();
    let mut input = TextInput {
        points: d.points_text,
        readings: d.readings_text,
        ..TextInput::default()
    };
    input.options.reading_kind = ReadingKind::Tilts;
    let r = report(&input);
    let m4 = r.models.iter().find(|m| m.id.as_str() == "M4").unwrap();
    assert!(m4.insufficient.is_none() && m4.implausible.is_none());
    assert_eq!(m4.verdict.as_ref().unwrap().code, "verdict_within");
}
