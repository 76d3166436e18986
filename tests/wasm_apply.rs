//! The JS API's apply entry under node (wasm-bindgen-test): corrections of pasted
//! readings with their options.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::correct;
use js_sys::JSON;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, len, num};

/// Correcting a pasted text: malformed options are a problem (the defaults are used),
/// not silently replaced; good options are applied (gon: 100 gon = 90°).
#[wasm_bindgen_test]
fn correct_reports_malformed_options() {
    let set = js(
        r#"{ "format": "inclinocal-coefficients", "version": 1, "model": "M0",
        "parameters": { "b1": 0.5, "b2": -0.25 } }"#,
    );
    let ok = correct(
        set.clone(),
        JsValue::from_str("P1 1 2\n"),
        js(r#"{ "reading_unit": "gon" }"#),
    )
    .unwrap();
    // A version-1 set does not say how its readings are read: read as set, and said.
    assert_eq!(len(&ok, "problems"), 1, "{:?}", JSON::stringify(&ok));
    assert_eq!(
        get(&ok, "problems.0.code").as_string().as_deref(),
        Some("set_convention_unknown")
    );
    assert!((num(&ok, "corrected.0.roll_deg") - (0.9 + 0.5)).abs() < 1e-12);
    let bad = correct(
        set,
        JsValue::from_str("P1 1 2\n"),
        js(r#"{ "reading_unit": "gonn" }"#),
    )
    .unwrap();
    assert_eq!(len(&bad, "problems"), 2);
    let m = get(&bad, "problems.0.message").as_string().unwrap();
    assert!(
        m.starts_with("options: reading_unit: unknown variant `gonn`"),
        "{m}"
    );
    assert!((num(&bad, "corrected.0.roll_deg") - (1.0 + 0.5)).abs() < 1e-12);
}

/// `correct(set, "1 θx θy")` with a set fitted on raw tilts (version 3): read as the set
/// says (the generator's truth within 0.02°), and refused, naming both, when the options
/// say angles.
#[wasm_bindgen_test]
fn correct_reads_as_the_set_says() {
    use inclinocal::wasm::{calibrate_text, simulate};
    let data = get(&simulate(js(r#"{ "raw_tilts": true }"#)).unwrap(), "data");
    let input = js_sys::Object::new();
    js_sys::Reflect::set(&input, &"points".into(), &get(&data, "points_text")).unwrap();
    js_sys::Reflect::set(&input, &"readings".into(), &get(&data, "readings_text")).unwrap();
    js_sys::Reflect::set(
        &input,
        &"options".into(),
        &js(r#"{ "reading_kind": "tilts" }"#),
    )
    .unwrap();
    let report = calibrate_text(input.into()).unwrap();
    let set = get(&report, "report.models.4.coefficient_set");
    assert_eq!(
        get(&set, "readings.reading_kind").as_string().as_deref(),
        Some("tilts")
    );
    assert_eq!(num(&set, "version"), 3.0);
    let text = get(&data, "readings_text");
    let out = correct(set.clone(), text.clone(), JsValue::UNDEFINED).unwrap();
    assert_eq!(len(&out, "problems"), 0, "{:?}", JSON::stringify(&out));
    let n = len(&data, "poses");
    assert_eq!(len(&out, "corrected"), n);
    for i in 0..n {
        for angle in ["roll_deg", "pitch_deg"] {
            let (c, t) = (
                num(&out, &format!("corrected.{i}.{angle}")),
                num(&data, &format!("poses.{i}.{angle}")),
            );
            assert!((c - t).abs() < 0.02, "pose {i} {angle}: {c} vs {t}");
        }
    }
    let refused = correct(set, text, js(r#"{ "reading_kind": "angles" }"#)).unwrap();
    assert_eq!(len(&refused, "corrected"), 0);
    assert_eq!(
        get(&refused, "problems.0.code").as_string().as_deref(),
        Some("set_convention_conflict")
    );
}
