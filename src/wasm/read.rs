//! Reading JS values into the core's types, and writing results back, through JSON
//! text: `JSON.stringify` in, the core's own reader (`crate::json`), and one
//! `JSON.parse` out. Malformed input becomes `Problem`s naming the pose or field;
//! nothing here throws on user data.

use crate::coefficient_set::CoefficientSet;
use crate::dataset::Dataset;
use crate::input::TextInput;
use crate::json::{self, FromJson, ToJson, Value};
use crate::problem::Problem;
use wasm_bindgen::prelude::*;

/// Results go out as one JSON text parsed by the engine's `JSON.parse`: one boundary
/// crossing instead of one per property. Every number in a result is finite (the core
/// uses `null` where there is none).
pub(super) fn to_js<T: ToJson + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    js_sys::JSON::parse(&json::to_string(value))
        .map_err(|_| JsError::new("result is not valid JSON"))
}

/// The JS value as a parsed JSON tree: `undefined` and `null` are `Null`; values that
/// `JSON.stringify` refuses (cycles, BigInt) are an `Err` naming the argument.
pub(super) fn to_value(v: &JsValue, what: &str) -> Result<Value, Problem> {
    if v.is_undefined() || v.is_null() {
        return Ok(Value::Null);
    }
    let text = js_sys::JSON::stringify(v)
        .ok()
        .and_then(|s| s.as_string())
        .ok_or_else(|| Problem::new(format!("{what} cannot be read as JSON")).input(what))?;
    json::parse(&text).map_err(|e| Problem::new(format!("{what}: {e}")).input(what))
}

pub(super) fn is_absent(v: &JsValue) -> bool {
    v.is_undefined() || v.is_null()
}

/// Reads a dataset object pose by pose, so one malformed pose names itself and the
/// others still compute.
pub(super) fn dataset_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Dataset {
    match to_value(value, "dataset") {
        Ok(v) => json::dataset_lenient(&v, problems),
        Err(p) => {
            problems.push(p);
            Dataset::default()
        }
    }
}

pub(super) fn text_input_from_js(input: &JsValue, problems: &mut Vec<Problem>) -> TextInput {
    let mut text = TextInput::default();
    let v = match to_value(input, "input") {
        Ok(v @ Value::Obj(_)) => v,
        Ok(_) => {
            problems.push(Problem::new(
                "input must be an object { points, readings, references, options }",
            ));
            return text;
        }
        Err(p) => {
            problems.push(p);
            return text;
        }
    };
    for (key, slot) in [
        ("points", &mut text.points),
        ("readings", &mut text.readings),
        ("references", &mut text.references),
    ] {
        match v.get(key) {
            Some(Value::Str(s)) => *slot = s.clone(),
            None | Some(Value::Null) => {}
            Some(_) => problems.push(Problem::new(format!("{key} must be a string")).input(key)),
        }
    }
    if let Some(opts) = v.get("options").filter(|o| !o.is_null()) {
        match crate::input::TextOptions::from_json(opts) {
            Ok(o) => text.options = o,
            Err(e) => problems.push(Problem::new(format!("options: {e}")).input("options")),
        }
    }
    text
}

pub(super) fn coefficient_set_from_js(value: &JsValue) -> Result<CoefficientSet, Problem> {
    let v = to_value(value, "coefficients")?;
    if !matches!(v, Value::Obj(_)) {
        return Err(
            Problem::new("coefficients must be a coefficient-set object").input("coefficients"),
        );
    }
    let set = CoefficientSet::from_json(&v).map_err(|e| {
        Problem::new(format!("not a valid coefficient set: {e}")).input("coefficients")
    })?;
    set.coefficients()
        .map_err(|e| Problem::new(e).input("coefficients"))?;
    Ok(set)
}
