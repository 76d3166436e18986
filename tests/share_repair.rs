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

#[test]
#[cfg(not(target_arch = "wasm32"))]
fn a_plan_is_kept_and_its_distances_set_right() {
    // The page's Plan mode: its form and three station distances, as JSON.
    let json = r#"{"v": 1, "mode": "plan", "plan": {"model": "M4", "frame": "four_point", "poses": 16,
        "target": {"width_m": 0.5, "height_m": 0.3, "reflectors": null},
        "survey": {"angle_sigma_arcsec": 2, "distance_random_mm": null, "distance_m": 30}},
        "plan_distances_m": [10, 30, 60]}"#;
    let mut s: ShareState = serde_json::from_str(json).unwrap();
    assert!(repair_state(&mut s).unwrap().is_empty());
    let p = s.plan.as_ref().unwrap();
    assert_eq!((p.model.as_str(), p.poses), ("M4", Some(16)));
    assert_eq!(p.survey.distance_random_mm, None);
    // Omitted members are the defaults: 0.02°, ±5°, 0.005°.
    assert_eq!(p.tolerance_deg, 0.02);
    assert_eq!(p.inclinometer_sigma_deg, 0.005);
    // Four distances, or one not positive: the plot's defaults, said.
    for bad in [vec![1.0, 2.0, 3.0, 4.0], vec![10.0, -1.0, 20.0]] {
        let mut s = base();
        s.plan_distances_m = bad;
        let said = repair_state(&mut s).unwrap();
        assert_eq!(said[0].code, "state_plan_distances_repaired");
        assert!(s.plan_distances_m.is_empty());
    }
}
