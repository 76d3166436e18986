//! Ambiguous input is said, never silently misread: decimal commas between commas, extra
//! fields, angles out of range (pitch as well as roll), and invisible characters in ids.

use inclinocal::input::{dataset_and_preview, TextInput};
use inclinocal::problem::Problem;
use inclinocal::report::calibrate;

fn read(readings: &str, references: &str) -> (inclinocal::dataset::Dataset, Vec<Problem>) {
    let (ds, problems, _) = dataset_and_preview(&TextInput {
        readings: readings.into(),
        references: references.into(),
        ..TextInput::default()
    });
    (ds, problems)
}

const REFS: &str = "1 -0.7486 -2.1073\n2 -4.0511 -0.8981\n";

#[test]
fn decimal_commas_between_commas_are_not_read() {
    // Was read as roll −1, pitch 4329, without a word.
    let (ds, problems) = read("1,-1,4329,-0,8734\n2,-4.7138,0.3348\n", REFS);
    let p = problems
        .iter()
        .find(|p| p.code == "decimal_commas_ambiguous")
        .expect("said");
    assert_eq!(p.line, Some(1));
    assert!(p.message.contains("(-1,4329, -0,8734)"), "{}", p.message);
    // Pose 1 has no reading (said); pose 2 is read.
    assert!(
        problems
            .iter()
            .any(|p| p.pose.as_deref() == Some("1") && p.code == "reading_missing"),
        "{problems:?}"
    );
    assert_eq!(
        ds.poses.iter().map(|p| &*p.id).collect::<Vec<_>>(),
        vec!["2"]
    );
}

#[test]
fn extra_fields_are_said() {
    let (_, problems) = read("1 -1.4329 -0.8734 7 note\n2 -4.7138 0.3348\n", REFS);
    let p = problems
        .iter()
        .find(|p| p.code == "row_extra_fields")
        .expect("said");
    assert_eq!((p.line, p.pose.as_deref()), (Some(1), Some("1")));
    assert!(
        p.message
            .contains("2 field(s) after 'roll α′ pitch β′' ignored: '7 note'"),
        "{}",
        p.message
    );
}

#[test]
fn pitch_out_of_range_is_refused_like_roll() {
    for (reads, refs, code) in [
        ("1 -1.4 95\n2 -4.7 0.3\n", REFS, "reading_pitch_range"),
        ("1 -1.4 4329\n2 -4.7 0.3\n", REFS, "reading_pitch_range"),
        (
            "1 -1.4 -0.8\n2 -4.7 0.3\n",
            "1 -0.7 -95\n2 -4.0 -0.9\n",
            "reference_pitch_range",
        ),
    ] {
        let (ds, _) = read(reads, refs);
        let r = calibrate(&ds);
        assert!(r.poses[0].reference.is_none() || r.poses[0].reading.is_none());
        assert!(
            r.problems.iter().any(|p| p.code == code),
            "{code}: {:?}",
            r.problems
        );
    }
}

#[test]
fn invisible_characters_in_ids_are_shown_not_obeyed() {
    // A right-to-left override in a pose id reversed the rest of the problem's text.
    let (_, problems) = read("P\u{202E}1 x 0.3\n", "");
    let p = &problems[0];
    assert_eq!(p.pose.as_deref(), Some("P⟨U+202E⟩1"));
    assert!(!p.message.contains('\u{202E}'));
    let (ds, _) = read("P\u{202E}1 1 0.3\n", "P\u{202E}1 1 0.3\n");
    let r = calibrate(&ds);
    for p in &r.problems {
        assert!(!p.message.chars().any(|c| c == '\u{202E}'), "{}", p.message);
        assert!(p.params.iter().all(|(_, v)| !v.contains('\u{202E}')));
    }
}
