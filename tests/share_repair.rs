//! A saved state or link is repaired field by field: what passes is kept, what does not
//! is set right and named; only another version refuses the whole state.

use inclinocal::files::share::{repair_state, ShareState, MAX_FIELD_CHARS, MAX_TEXT_CHARS};

fn base() -> ShareState {
    ShareState {
        v: 1,
        mode: "fit".into(),
        references: "A 1 2\nB 2 3\n".into(),
        ..ShareState::default()
    }
}

#[test]
fn a_good_state_needs_nothing() {
    let mut s = base();
    assert!(repair_state(&mut s).unwrap().is_empty());
    assert_eq!(s, base());
}

#[test]
fn each_bad_field_is_set_right_and_named_and_the_rest_kept() {
    let mut s = base();
    s.instruments.notes = "n".repeat(MAX_FIELD_CHARS + 1);
    s.points = "p".repeat(MAX_TEXT_CHARS + 1);
    s.mode = "bogus".into();
    s.lang = "fr".into();
    s.model = "M9".into();
    let said = repair_state(&mut s).unwrap();
    let codes: Vec<&str> = said.iter().map(|m| m.code).collect();
    assert_eq!(
        codes,
        vec![
            "state_mode_repaired",
            "state_language_repaired",
            "state_model_repaired",
            "state_text_dropped",
            "state_field_cut"
        ]
    );
    assert_eq!(s.instruments.notes.chars().count(), MAX_FIELD_CHARS);
    assert!(said[4]
        .message
        .contains("the notes field was longer than 1000 characters and was cut"));
    assert_eq!(
        (s.mode.as_str(), s.lang.as_str(), s.model.as_str()),
        ("fit", "", "")
    );
    assert!(s.points.is_empty());
    assert_eq!(s.references, base().references);
}

#[test]
fn another_version_is_refused() {
    let mut s = base();
    s.v = 9;
    assert_eq!(repair_state(&mut s).unwrap_err().code, "state_version");
}
