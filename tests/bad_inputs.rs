//! The bad-input matrix (docs/bad-input.md): each input gets a clear message naming
//! its line, pose or field, the rest still computes, and the next good call works.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::problem::Problem;
use inclinocal::readings::ReadingKind;
use inclinocal::report::{calibrate, Report};

/// Three good reference-angle poses that any case can be appended to.
const GOOD_REFS: &str = "G1 0 0\nG2 1 2\nG3 -2 1\n";
const GOOD_READS: &str = "G1 0.1 0.1\nG2 1.1 2.2\nG3 -1.9 1.1\n";

struct Case {
    name: &'static str,
    points: &'static str,
    readings: &'static str,
    references: &'static str,
    options: fn() -> TextOptions,
    /// Substring of the expected message.
    message: &'static str,
    /// Expected (line, pose, field) where given.
    line: Option<usize>,
    pose: Option<&'static str>,
    field: Option<&'static str>,
    /// The good poses still give a fit.
    rest_computes: bool,
}

fn three() -> TextOptions {
    TextOptions {
        reflectors: 3,
        ..TextOptions::default()
    }
}
fn four() -> TextOptions {
    TextOptions::default()
}
fn tilts() -> TextOptions {
    TextOptions {
        reading_kind: ReadingKind::Tilts,
        ..TextOptions::default()
    }
}

const REFL_OK: &str = "P1a 0 0 0\nP1b 0.4 0 0\nP1c 0 0 0.4\n";

fn cases() -> Vec<Case> {
    let base = |name, points, readings, references, message| Case {
        name,
        points,
        readings,
        references,
        options: three,
        message,
        line: None,
        pose: None,
        field: None,
        rest_computes: true,
    };
    vec![
        Case {
            rest_computes: false,
            ..base("empty input", "", "", "", "only 0 usable pose(s)")
        },
        Case {
            rest_computes: false,
            ..base(
                "header only",
                "Point\tE\tN\tH\n",
                "pose roll pitch\n",
                "",
                "only 0 usable pose(s)",
            )
        },
        Case {
            line: Some(2),
            pose: Some("P1"),
            field: Some("H"),
            ..base(
                "non-numeric cell",
                "P1a 0 0 0\nP1b 0.4 0 abc\nP1c 0 0 0.4\n",
                "P1 0 0\n",
                "",
                "'abc' is not a number",
            )
        },
        Case {
            line: Some(4),
            field: Some("pitch β′"),
            ..base(
                "NaN",
                "",
                "X 1 NaN\n",
                "X 1 1\n",
                "'NaN' is not a finite number",
            )
        },
        Case {
            line: Some(4),
            field: Some("roll α′"),
            ..base(
                "Infinity",
                "",
                "X inf 1\n",
                "X 1 1\n",
                "'inf' is not a finite number",
            )
        },
        Case {
            line: Some(1),
            field: Some("E"),
            ..base(
                "mixed decimal marks",
                "P1a 1.234,5 0 0\nP1b 0.4 0 0\nP1c 0 0 0.4\n",
                "P1 0 0\n",
                "",
                "mixes decimal point and decimal comma",
            )
        },
        Case {
            line: Some(4),
            pose: Some("G1"),
            ..base("duplicate pose id", "", "", "", "given twice")
        },
        Case {
            line: Some(3),
            pose: Some("P1"),
            ..base(
                "duplicate reflector",
                "P1a 0 0 0\nP1b 0.4 0 0\nP1a 0 0 0.4\n",
                "P1 0 0\n",
                "",
                "reflector a of pose P1 given twice",
            )
        },
        Case {
            pose: Some("P1"),
            ..base(
                "pose missing a reflector",
                "P1a 0 0 0\nP1c 0 0 0.4\n",
                "P1 0 0\n",
                "",
                "reflector(s) b missing",
            )
        },
        Case {
            pose: Some("P1"),
            ..base(
                "pose missing a reading",
                REFL_OK,
                "",
                "",
                "no inclinometer reading",
            )
        },
        Case {
            pose: Some("P1"),
            ..base(
                "collinear reflectors",
                "P1a 0 0 0\nP1b 0.4 0 0\nP1c 0.8 0 0\n",
                "P1 0 0\n",
                "",
                "collinear",
            )
        },
        Case {
            pose: Some("P1"),
            ..base(
                "coincident reflectors",
                "P1a 0 0 0\nP1b 0 0 0\nP1c 0 0 0.4\n",
                "P1 0 0\n",
                "",
                "reflectors a and b coincide",
            )
        },
        Case {
            pose: Some("P1"),
            options: four,
            ..base(
                "d far off the plane",
                "P1a 0 0 0\nP1b 0.4 0 0\nP1c 0 0 0.4\nP1d 0.4 0.05 0.4\n",
                "P1 0 0\n",
                "",
                "reflector d lies 50.0 mm off the plane",
            )
        },
        Case {
            rest_computes: false,
            ..base(
                "fewer than two usable poses",
                "",
                "G1 0 0\n",
                "G1 0 0\n",
                "only 1 usable pose(s)",
            )
        },
        Case {
            rest_computes: false,
            ..base(
                "constant readings",
                "",
                "A 1 1\nB 1 1\nC 1 1\n",
                "A 0 0\nB 1 2\nC 2 1\n",
                "singular fit",
            )
        },
        Case {
            pose: Some("X"),
            ..base(
                "|α| ≥ 90° reference",
                "",
                "X 0 0\n",
                "X 90 0\n",
                "reference roll α must lie strictly between",
            )
        },
        Case {
            pose: Some("X"),
            ..base(
                "|α′| ≥ 90° reading",
                "",
                "X 95 0\n",
                "X 1 0\n",
                "inclinometer roll α′ must lie strictly between",
            )
        },
        Case {
            pose: Some("X"),
            options: tilts,
            ..base(
                "tilt beyond ±90°",
                "",
                "X 91 0\n",
                "X 1 0\n",
                "tilt must lie strictly between",
            )
        },
        Case {
            pose: Some("X"),
            options: tilts,
            ..base(
                "impossible tilt pair",
                "",
                "X 60 60\n",
                "X 1 0\n",
                "exceeds 1",
            )
        },
        Case {
            line: Some(1),
            field: Some("word 2"),
            ..base(
                "GSI bad units code",
                "110001+000000P1 81..03+00000000 82..00+00000000 83..00+00000000\n",
                "P1 0 0\n",
                "",
                "units code '3'",
            )
        },
        Case {
            line: Some(1),
            field: Some("word 3"),
            ..base(
                "GSI truncated word",
                "110001+000000P1 81..00+00000000 82..00+0000\n",
                "P1 0 0\n",
                "",
                "truncated",
            )
        },
    ]
}

fn run(c: &Case) -> (Vec<Problem>, Report) {
    let refs = if c.references.is_empty() && !c.points.is_empty() {
        GOOD_REFS.to_string()
    } else {
        format!("{GOOD_REFS}{}", c.references)
    };
    let reads = format!("{GOOD_READS}{}", c.readings);
    let (refs, reads) = match c.name {
        "empty input" | "header only" => (c.references.to_string(), c.readings.to_string()),
        "fewer than two usable poses" | "constant readings" => {
            (c.references.to_string(), c.readings.to_string())
        }
        "duplicate pose id" => (format!("{GOOD_REFS}G1 5 5\n"), reads),
        _ => (refs, reads),
    };
    let input = TextInput {
        points: c.points.into(),
        readings: reads,
        references: refs,
        options: (c.options)(),
    };
    let (ds, mut problems) = dataset_from_text(&input);
    let report = calibrate(&ds);
    problems.extend(report.problems.clone());
    (problems, report)
}

#[test]
fn every_bad_input_gets_a_clear_located_message_and_the_rest_computes() {
    for c in cases() {
        let (problems, report) = run(&c);
        let hit = problems.iter().find(|p| p.message.contains(c.message));
        let note_hit = report
            .models
            .iter()
            .any(|m| m.notes.iter().any(|n| n.message.contains(c.message)));
        assert!(
            hit.is_some() || note_hit,
            "{}: no message containing {:?} in {problems:#?}",
            c.name,
            c.message
        );
        if let Some(p) = hit {
            if let Some(l) = c.line {
                assert_eq!(p.line, Some(l), "{}: line", c.name);
            }
            if let Some(pose) = c.pose {
                assert_eq!(p.pose.as_deref(), Some(pose), "{}: pose", c.name);
            }
            if let Some(f) = c.field {
                assert_eq!(p.field.as_deref(), Some(f), "{}: field", c.name);
            }
        }
        if c.rest_computes {
            let m2 = report
                .models
                .iter()
                .find(|m| m.id.as_str() == "M2")
                .unwrap();
            assert!(
                m2.ok,
                "{}: the good poses should still fit ({:?})",
                c.name, m2.notes
            );
        }
        // The very next good call still works.
        let (ds, p) = dataset_from_text(&TextInput {
            readings: GOOD_READS.into(),
            references: GOOD_REFS.into(),
            ..TextInput::default()
        });
        assert!(
            p.is_empty()
                && calibrate(&ds)
                    .models
                    .iter()
                    .all(|m| m.ok || m.id.as_str() == "M3")
        );
    }
}

#[test]
fn grid_coordinates_of_ten_million_metres_compute_like_small_ones() {
    let small = "P1a 0.1 0.2 0.3\nP1b 0.5 0.21 0.3\nP1c 0.1 0.2 0.7\n";
    let big = "P1a 10000000.1 10000000.2 1000.3\nP1b 10000000.5 10000000.21 1000.3\nP1c 10000000.1 10000000.2 1000.7\n";
    let refs = |pts: &str| {
        let (ds, p) = dataset_from_text(&TextInput {
            points: pts.into(),
            readings: format!("{GOOD_READS}P1 0 0\n"),
            references: GOOD_REFS.into(),
            options: three(),
        });
        assert!(p.is_empty(), "{p:?}");
        calibrate(&ds)
            .poses
            .iter()
            .find(|p| &*p.id == "P1")
            .unwrap()
            .reference
            .unwrap()
    };
    let (a, b) = (refs(small), refs(big));
    // Decimal inputs at 10⁷ m carry 1.9e-9 m of representation error: ≤ 1e-6°.
    assert!((a.roll_deg - b.roll_deg).abs() < 1e-6 && (a.pitch_deg - b.pitch_deg).abs() < 1e-6);
}
