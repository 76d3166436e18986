//! Reading JS values into the core's types, and writing results back. Malformed input
//! becomes `Problem`s naming the pose or field; nothing here throws on user data.

use crate::coefficient_set::CoefficientSet;
use crate::dataset::{Dataset, PoseInput, Settings, SETTINGS_FIELDS};
use crate::input::{TextInput, TextOptions};
use crate::problem::Problem;
use js_sys::{Array, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Results go out as one JSON text parsed by the engine's `JSON.parse`: one boundary
/// crossing instead of one per property (measured: a 1,000-pose report takes ~89 ms
/// through serde-wasm-bindgen's object builder, see the README's benchmark section).
/// Every number in a result is finite (the core uses `null` where there is none).
pub(super) fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    let text = serde_json::to_string(value).map_err(|e| JsError::new(&e.to_string()))?;
    js_sys::JSON::parse(&text).map_err(|_| JsError::new("result is not valid JSON"))
}

pub(super) fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

pub(super) fn is_absent(v: &JsValue) -> bool {
    v.is_undefined() || v.is_null()
}

/// Reads a dataset object pose by pose, so one malformed pose names itself and the
/// others still compute.
pub(super) fn dataset_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Dataset {
    let mut dataset = Dataset::default();
    if !value.is_object() {
        problems
            .push(Problem::new("dataset must be an object with a 'poses' array").input("dataset"));
        return dataset;
    }
    let poses = get(value, "poses");
    if !Array::is_array(&poses) {
        problems.push(
            Problem::new("dataset.poses must be an array")
                .input("dataset")
                .field("poses"),
        );
    } else {
        for (i, item) in Array::from(&poses).iter().enumerate() {
            match serde_wasm_bindgen::from_value::<PoseInput>(item.clone()) {
                Ok(p) => dataset.poses.push(p),
                Err(e) => {
                    let id = get(&item, "id");
                    let name = id
                        .as_string()
                        .or_else(|| id.as_f64().map(|n| n.to_string()))
                        .unwrap_or_else(|| format!("#{}", i + 1));
                    problems.push(
                        Problem::at_pose(&name, format!("pose {} is malformed: {e}", i + 1))
                            .input("dataset"),
                    );
                }
            }
        }
    }
    dataset.settings = settings_from_js(value, problems);
    dataset
}

/// Reads the data-set settings; a malformed field is named and left at its default.
pub(super) fn settings_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Settings {
    if let Ok(s) = serde_wasm_bindgen::from_value::<Settings>(value.clone()) {
        return s;
    }
    let merged = js_sys::Object::new();
    for key in SETTINGS_FIELDS {
        let v = get(value, key);
        if is_absent(&v) {
            continue;
        }
        let single = js_sys::Object::new();
        let _ = Reflect::set(&single, &JsValue::from_str(key), &v);
        match serde_wasm_bindgen::from_value::<Settings>(single.into()) {
            Ok(_) => {
                let _ = Reflect::set(&merged, &JsValue::from_str(key), &v);
            }
            Err(e) => problems.push(
                Problem::new(format!("{key} is malformed ({e}); the default is used"))
                    .input("dataset")
                    .field(key),
            ),
        }
    }
    serde_wasm_bindgen::from_value::<Settings>(merged.into()).unwrap_or_default()
}

pub(super) fn text_input_from_js(input: &JsValue, problems: &mut Vec<Problem>) -> TextInput {
    let mut text = TextInput::default();
    if !input.is_object() {
        problems.push(Problem::new(
            "input must be an object { points, readings, references, options }",
        ));
        return text;
    }
    for (key, slot) in [
        ("points", &mut text.points),
        ("readings", &mut text.readings),
        ("references", &mut text.references),
    ] {
        let v = get(input, key);
        match v.as_string() {
            Some(s) => *slot = s,
            None if is_absent(&v) => {}
            None => problems.push(Problem::new(format!("{key} must be a string")).input(key)),
        }
    }
    let opts = get(input, "options");
    if !is_absent(&opts) {
        match serde_wasm_bindgen::from_value::<TextOptions>(opts) {
            Ok(o) => text.options = o,
            Err(e) => problems.push(Problem::new(format!("options: {e}")).input("options")),
        }
    }
    text
}

pub(super) fn coefficient_set_from_js(value: JsValue) -> Result<CoefficientSet, Problem> {
    if !value.is_object() {
        return Err(
            Problem::new("coefficients must be a coefficient-set object").input("coefficients"),
        );
    }
    let set = serde_wasm_bindgen::from_value::<CoefficientSet>(value).map_err(|e| {
        Problem::new(format!("not a valid coefficient set: {e}")).input("coefficients")
    })?;
    set.coefficients()
        .map_err(|e| Problem::new(e).input("coefficients"))?;
    Ok(set)
}
