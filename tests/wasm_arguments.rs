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

#[wasm_bindgen_test]
fn the_instrument_exports_answer_any_argument_without_a_trap() {
    use inclinocal::wasm::{
        connect_reply, connect_start, direction_of, geocom_reply, geocom_request, gsi_online_reply,
        gsi_online_request, plan, pose_check, pose_lines, prism_reply, prism_start,
        random_part_from_repeats, Workbench,
    };
    let bench = Workbench::new();
    let step = prism_start(js(r#"{"protocol":"geocom"}"#), 0).unwrap();
    let connect = connect_start(js(r#"{"protocol":"geocom"}"#), 0).unwrap();
    // The issue's calls: each trapped ("unreachable", "memory access out of bounds") and
    // left the module unusable. Now an error (a programming error) or a value.
    assert!(geocom_request(0.into(), "x".repeat(10_000_000).into()).is_err());
    assert!(pose_lines(42.into(), js("[]"), js("[]")).is_err());
    assert!(geocom_reply(42.into(), 2108.into()).is_err());
    assert!(gsi_online_reply(js("{}")).is_err());
    assert!(prism_reply(step.clone(), 42.into()).is_err());
    assert!(gsi_online_request(true, "x".repeat(1_000_000).into()).is_err());
    // A Proxy claiming a billion items is refused by its length, not iterated.
    let huge =
        js_sys::eval("new Proxy([], { get: (t, k) => (k === 'length' ? 1e9 : t[k]) })").unwrap();
    assert!(pose_check(huge.clone(), js("[]"), 2.0).is_err());
    assert!(random_part_from_repeats(huge).is_err());
    for v in odd_values() {
        let _ = geocom_request(v.clone(), v.clone());
        let _ = geocom_reply(v.clone(), v.clone());
        let _ = gsi_online_request(true, v.clone());
        let _ = gsi_online_reply(v.clone());
        let _ = prism_reply(step.clone(), v.clone());
        let _ = prism_reply(v.clone(), JsValue::NULL);
        let _ = connect_reply(connect.clone(), v.clone());
        let _ = direction_of(v.clone());
        let _ = pose_check(v.clone(), v.clone(), 2.0);
        let _ = pose_lines(v.clone(), v.clone(), v.clone());
        let _ = random_part_from_repeats(v.clone());
        let _ = plan(v.clone());
        let _ = bench.column(v.clone(), v.clone());
    }
    // The module still answers normally.
    assert_eq!(
        geocom_request(2108.into(), js(r#"["5000","1"]"#)).unwrap(),
        "%R1Q,2108:5000,1\r\n"
    );
    let r = geocom_reply("%R1P,0,0:0,0.6,1.55,25.0".into(), 2108.into()).unwrap();
    assert_eq!(get(&r, "outcome").as_string().as_deref(), Some("ok"));
}
