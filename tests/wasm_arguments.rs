//! Every exported function answers any argument, of any type, with a value: wrong types
//! are problems, never an exception or a trap of the module; a getter that throws is a
//! problem too; and the module still works after each call.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::{
    calibrate, calibrate_text, check_state, correct, dataset_from_text_js, example, read_log,
    simulate, verify, verify_text,
};
use js_sys::{Array, Function, Object, Reflect};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, len};

/// Values of every JS type, and objects that are not what they look like.
fn odd_values() -> Vec<JsValue> {
    let throwing = Object::new();
    let getter = Object::new();
    Reflect::set(
        &getter,
        &"get".into(),
        &Function::new_no_args("throw new Error('boom')"),
    )
    .unwrap();
    Object::define_property(&throwing, &"points".into(), &getter);
    vec![
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::TRUE,
        42.into(),
        f64::NAN.into(),
        "x".into(),
        Object::new().into(),
        Array::new().into(),
        js_sys::BigInt::from(7u32).into(),
        js_sys::Symbol::for_("s").into(),
        Function::new_no_args("return 1").into(),
        js(r#"{"points": 42, "readings": {}, "options": "fast"}"#),
        js(r#"{"poses": [null, 1, "x", {"id": {}}]}"#),
        throwing.into(),
    ]
}

#[wasm_bindgen_test]
fn no_argument_traps_any_export() {
    for v in odd_values() {
        for w in odd_values().into_iter().take(6) {
            calibrate_text(v.clone()).unwrap();
            dataset_from_text_js(v.clone()).unwrap();
            calibrate(v.clone()).unwrap();
            verify_text(v.clone(), w.clone()).unwrap();
            verify(v.clone(), w.clone()).unwrap();
            correct(v.clone(), w.clone(), w.clone()).unwrap();
            simulate(v.clone()).unwrap();
            check_state(v.clone()).unwrap();
            example(v.clone()).unwrap();
            read_log(v.clone(), w.clone()).unwrap();
        }
    }
    // The module still answers normally.
    let ex = example("paper-table2".into()).unwrap();
    let input = Object::new();
    Reflect::set(&input, &"readings".into(), &get(&ex, "readings")).unwrap();
    Reflect::set(&input, &"references".into(), &get(&ex, "references")).unwrap();
    let out = calibrate_text(input.into()).unwrap();
    assert_eq!(len(&out, "report.poses"), 10);
}

#[wasm_bindgen_test]
fn wrong_types_are_problems() {
    let codes = |v: &JsValue| -> Vec<String> {
        Array::from(&get(v, "problems"))
            .iter()
            .filter_map(|p| Reflect::get(&p, &"code".into()).ok()?.as_string())
            .collect()
    };
    // readLog(42, 2) and readLog({}, 2) trapped ("memory access out of bounds").
    for text in [JsValue::from(42), Object::new().into()] {
        let out = read_log(text, 2.into()).unwrap();
        assert_eq!(codes(&out), vec!["text_not_string"]);
        assert_eq!(js_sys::Float64Array::from(get(&out, "samples")).length(), 0);
    }
    // example(42) trapped too.
    let out = example(42.into()).unwrap();
    assert_eq!(codes(&out), vec!["text_not_string"]);
    assert!(example("nope".into()).unwrap().is_null());
    // A getter that throws was swallowed and the defaults used without a word.
    let throwing = odd_values().pop().unwrap();
    let out = calibrate_text(throwing).unwrap();
    let problems = Array::from(&get(&out, "problems"));
    let first = problems.get(0);
    assert_eq!(
        Reflect::get(&first, &"code".into())
            .unwrap()
            .as_string()
            .as_deref(),
        Some("argument_getter_threw")
    );
    let text = Reflect::get(&first, &"message".into())
        .unwrap()
        .as_string()
        .unwrap();
    assert!(
        text.contains("points could not be read") && text.contains("boom"),
        "{text}"
    );
}
