//! Reading JS results in the wasm tests (`tests/wasm_*.rs`).
#![allow(dead_code)]

use js_sys::{Array, Reflect, JSON};
use wasm_bindgen::JsValue;

/// The value at a dotted path (`"models.2.ok"`; numbers index arrays).
pub fn get(v: &JsValue, path: &str) -> JsValue {
    path.split('.')
        .fold(v.clone(), |acc, key| match key.parse::<u32>() {
            Ok(i) if Array::is_array(&acc) => Array::from(&acc).get(i),
            _ => Reflect::get(&acc, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED),
        })
}

pub fn num(v: &JsValue, path: &str) -> f64 {
    get(v, path)
        .as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number"))
}

pub fn len(v: &JsValue, path: &str) -> u32 {
    Array::from(&get(v, path)).length()
}

pub fn js(json: &str) -> JsValue {
    JSON::parse(json).expect("test JSON")
}
