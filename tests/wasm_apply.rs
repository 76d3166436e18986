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
    assert_eq!(len(&ok, "problems"), 0, "{:?}", JSON::stringify(&ok));
    assert!((num(&ok, "corrected.0.roll_deg") - (0.9 + 0.5)).abs() < 1e-12);
    let bad = correct(
        set,
        JsValue::from_str("P1 1 2\n"),
        js(r#"{ "reading_unit": "gonn" }"#),
    )
    .unwrap();
    assert_eq!(len(&bad, "problems"), 1);
    let m = get(&bad, "problems.0.message").as_string().unwrap();
    assert!(
        m.starts_with("options: reading_unit: unknown variant `gonn`"),
        "{m}"
    );
    assert!((num(&bad, "corrected.0.roll_deg") - (1.0 + 0.5)).abs() < 1e-12);
}
