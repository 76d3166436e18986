//! `readLog`: a sensor log's samples for the live connection (the whole module only).

use super::convert::to_js;
use crate::problem::{Input, Problem};
use crate::text::units::AngleUnit;
use wasm_bindgen::prelude::*;

/// `readLog(text, frame68Decimals) -> { samples: Float64Array, problems, frame68_decimals }`:
/// the samples of a sensor log (the live connection feeds what it receives through this),
/// flat as `[t_s, first, second, …]` with `t_s` NaN for a sample without a time; degrees.
/// `frame68Decimals` 2 or 3 sets the decimal point of 68 values; anything else (0,
/// `undefined`, …) detects it (`frame68_decimals` says which was used). A `text` that is
/// not a string is a problem and gives no samples.
#[wasm_bindgen(js_name = readLog)]
pub fn read_log(text: JsValue, frame68_decimals: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let text = text.as_string().unwrap_or_else(|| {
        problems.push(super::convert::not_a_string(Input::Text));
        String::new()
    });
    let text = text.as_str();
    let decimals = match frame68_decimals.as_f64() {
        Some(2.0) => Some(2),
        Some(3.0) => Some(3),
        _ => None,
    };
    let (log, used, note) = crate::sensor_log::decimals::parse_log_detecting(
        text,
        decimals,
        AngleUnit::Deg,
        Input::Live,
        &mut problems,
    );
    problems.extend(note.map(|m| Problem::new(m).input(Input::Live)));
    let flat: Vec<f64> = log
        .samples
        .iter()
        .flat_map(|s| [s.t_s.unwrap_or(f64::NAN), s.values[0], s.values[1]])
        .collect();
    let out = js_sys::Object::new();
    js_sys::Reflect::set(
        &out,
        &"samples".into(),
        &js_sys::Float64Array::from(&flat[..]),
    )
    .map_err(|_| JsError::new("readLog: could not build the result"))?;
    js_sys::Reflect::set(&out, &"problems".into(), &to_js(&problems)?)
        .map_err(|_| JsError::new("readLog: could not build the result"))?;
    js_sys::Reflect::set(&out, &"frame68_decimals".into(), &JsValue::from(used))
        .map_err(|_| JsError::new("readLog: could not build the result"))?;
    Ok(out.into())
}
