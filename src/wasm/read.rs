//! Reading JS values into the core's types (as a JSON tree passed as a tape, then the
//! core's own readers, `crate::json`), and writing results back (a tape too, rebuilt by
//! `tape.js`). Malformed input becomes `Problem`s naming the pose or field;
//! nothing here throws on user data.

use crate::input::TextInput;
use crate::json::{self, FromJson, ToJson, Value};
use crate::problem::Problem;
use wasm_bindgen::prelude::*;

// The two JS built-ins the readers use, declared here (js-sys, for two functions, adds
// its closure support to the module).
#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = Reflect, js_name = get, catch)]
    fn reflect_get(target: &JsValue, key: &JsValue) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(js_namespace = Array, js_name = isArray)]
    fn is_array(value: &JsValue) -> bool;
}

#[wasm_bindgen(module = "/src/wasm/tape.js")]
extern "C" {
    #[wasm_bindgen(js_name = decodeTape, catch)]
    fn decode_tape(
        ops: &[u8],
        nums: &[f64],
        ints: &[u32],
        text: &str,
        key_text: &str,
        key_lens: &[u32],
    ) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(js_name = encodeTape)]
    fn encode_tape(value: &JsValue, max_depth: u32) -> Option<String>;
    #[wasm_bindgen(js_name = tapeError)]
    fn tape_error() -> String;
    #[wasm_bindgen(js_name = tapeInts)]
    fn tape_ints() -> Vec<u32>;
    #[wasm_bindgen(js_name = tapeNums)]
    fn tape_nums() -> Vec<f64>;
}

/// Results go out as a tape (`crate::json::Tape`) that `tape.js` turns into the same
/// value `JSON.parse` would give for the JSON text: one boundary crossing, and no
/// numbers printed or parsed (measured: a 1,000-pose report 2.5× faster than through
/// JSON text, see the README's "Size and speed").
#[cfg_attr(ship, optimize(size))]
pub(super) fn to_js(value: &dyn ToJson) -> Result<JsValue, JsError> {
    to_js_with(value, false)
}

/// As [`to_js`]; with `columns`, the report's per-pose pairs as number columns.
/// (Both take `&dyn ToJson`: one copy of the tape-and-decode code, not one per result
/// type.)
#[cfg_attr(ship, optimize(size))]
pub(super) fn to_js_with(value: &dyn ToJson, columns: bool) -> Result<JsValue, JsError> {
    let t = json::to_tape(value, columns);
    decode_tape(&t.ops, &t.nums, &t.ints, &t.text, &t.keys, &t.key_lens)
        .map_err(|_| JsError::new("result tape could not be decoded"))
}

/// The JS value as the JSON tree `JSON.parse(JSON.stringify(v))` would give, passed as an
/// input tape (`encodeTape` in `tape.js`, read by [`json::from_tape`]): one crossing
/// for an argument of any size, no JSON text, and no JSON parser in the wasm. As with
/// `JSON.stringify`, `undefined` and `null` are `Null`; a BigInt, a function or symbol
/// at the top, or nesting deeper than [`json::MAX_DEPTH`] (a cycle) are an `Err` naming
/// the argument.
#[cfg_attr(ship, optimize(size))]
pub(super) fn to_value(v: &JsValue, what: &str) -> Result<Value, Problem> {
    if is_absent(v) {
        return Ok(Value::Null);
    }
    let read = || -> Result<Value, String> {
        let text = encode_tape(v, json::MAX_DEPTH as u32).ok_or_else(tape_error)?;
        json::from_tape(&tape_ints(), &tape_nums(), &text)
    };
    read().map_err(|e| Problem::new(format!("{what} cannot be read as JSON ({e})")).input(what))
}

/// `input.layout === "columns"`.
#[cfg_attr(ship, optimize(size))]
pub(super) fn wants_columns(input: &JsValue) -> bool {
    reflect_get(input, &JsValue::from_str("layout"))
        .ok()
        .and_then(|v| v.as_string())
        .is_some_and(|s| s == "columns")
}

#[cfg_attr(ship, optimize(size))]
pub(super) fn is_absent(v: &JsValue) -> bool {
    v.is_undefined() || v.is_null()
}

#[cfg_attr(ship, optimize(size))]
pub(super) fn text_input_from_js(input: &JsValue, problems: &mut Vec<Problem>) -> TextInput {
    let mut text = TextInput::default();
    if !input.is_object() || is_array(input) {
        problems.push(Problem::new(
            "input must be an object { points, readings, references, options }",
        ));
        return text;
    }
    // The texts are read as strings directly (they can be megabytes); only the small
    // options object goes through the tape.
    let get = |key: &str| reflect_get(input, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
    for (k, (key, slot)) in [
        ("points", &mut text.points),
        ("readings", &mut text.readings),
        ("references", &mut text.references),
    ]
    .into_iter()
    .enumerate()
    {
        let v = get(key);
        if let Some(s) = last_text(k, &v) {
            *slot = s;
            continue;
        }
        match v.as_string() {
            Some(s) => {
                remember_text(k, &v, &s);
                *slot = s;
            }
            None if is_absent(&v) => {}
            None => problems.push(Problem::new(format!("{key} must be a string")).input(key)),
        }
    }
    let opts = get("options");
    if !is_absent(&opts) {
        match to_value(&opts, "options").and_then(|v| {
            crate::input::TextOptions::from_json(&v)
                .map_err(|e| Problem::new(format!("options: {e}")).input("options"))
        }) {
            Ok(o) => text.options = o,
            Err(p) => problems.push(p),
        }
    }
    text
}

thread_local! {
    /// The last string read per text slot (points, readings, references), as the JS
    /// value and its copy in wasm memory: an edit of the settings passes the same
    /// megabytes again, and comparing two JS strings (`===`) is much cheaper than
    /// copying one into wasm memory.
    static LAST_TEXTS: std::cell::RefCell<[Option<(JsValue, String)>; 3]> =
        const { std::cell::RefCell::new([None, None, None]) };
}

#[cfg_attr(ship, optimize(size))]
fn last_text(slot: usize, v: &JsValue) -> Option<String> {
    LAST_TEXTS.with(|cell| {
        let last = cell.borrow();
        let (js, s) = last.get(slot)?.as_ref()?;
        (js == v).then(|| s.clone())
    })
}

#[cfg_attr(ship, optimize(size))]
fn remember_text(slot: usize, v: &JsValue, s: &str) {
    LAST_TEXTS.with(|cell| {
        if let Some(entry) = cell.borrow_mut().get_mut(slot) {
            *entry = Some((v.clone(), s.to_string()));
        }
    });
}
