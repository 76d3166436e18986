//! Conversions at the JS edge: core types to JS values and back with
//! serde-wasm-bindgen, and the pasted texts read as JS strings. Malformed input becomes a `Problem` naming the argument
//! and the member (`options: tolerance_deg: invalid type: string "x", expected f64`);
//! nothing here throws on user data.

#[cfg(feature = "tools")]
use crate::files::coefficient_set::CoefficientSet;
use crate::input::TextInput;
use crate::message;
use crate::problem::{Input, Problem};
use js_sys::{Array, Reflect, JSON};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// A core value as a JS value: structs as plain objects, `None` as `null`.
pub(super) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    // `null` for `None` and plain objects for maps, as `JSON.parse` would give.
    let s = serde_wasm_bindgen::Serializer::json_compatible();
    value
        .serialize(&s)
        .map_err(|e| JsError::new(&format!("result could not be converted: {e}")))
}

/// A JS value as a core value; `Err` says where and what (`reflectors.a[2]: invalid
/// type: string "x", expected f64`).
pub(super) fn from_js<T: DeserializeOwned>(v: &JsValue) -> Result<T, String> {
    let d = serde_wasm_bindgen::Deserializer::from(v.clone());
    serde_path_to_error::deserialize(d).map_err(|e| {
        let path = e.path().to_string();
        // serde-wasm-bindgen's errors are JS `Error`s: their text starts "Error: ".
        let text = e.into_inner().to_string();
        let text = text.strip_prefix("Error: ").unwrap_or(&text).to_string();
        if path == "." {
            text
        } else {
            format!("{path}: {text}")
        }
    })
}

/// The JS value as `JSON.parse(JSON.stringify(v))` gives it: an argument is read with
/// JSON's rules (`toJSON`, boxed primitives, `NaN` and `Infinity` as `null`, `undefined`
/// and functions left out), and what `JSON.stringify` refuses (a BigInt, a cycle, a
/// throwing getter) is an `Err` naming the argument, not an exception or a trap.
pub(super) fn json_value(v: &JsValue, what: Input) -> Result<JsValue, Problem> {
    let refused = |why: String| {
        Problem::new(message!(
            "argument_not_json",
            "{what} cannot be read as JSON ({why})",
            what,
            why
        ))
        .input(what)
    };
    let text = JSON::stringify(v).map_err(|e| refused(js_error_text(&e)))?;
    if text.is_undefined() {
        return Err(refused("not a JSON value".into()));
    }
    JSON::parse(&String::from(text)).map_err(|e| refused(js_error_text(&e)))
}

/// What a thrown JS value says (`TypeError: …`).
fn js_error_text(e: &JsValue) -> String {
    e.dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.to_string()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| "refused".into())
}

/// An argument read with JSON's rules ([`json_value`]) into a core value; a problem of
/// input `what` when it does not fit (`options: tolerance_deg: invalid type: …`).
pub(super) fn argument<T: DeserializeOwned>(v: &JsValue, what: Input) -> Result<T, Problem> {
    let v = json_value(v, what)?;
    from_js(&v).map_err(|detail| {
        Problem::new(message!(
            "argument_malformed",
            "{what}: {detail}",
            what,
            detail
        ))
        .input(what)
    })
}

pub(super) fn is_absent(v: &JsValue) -> bool {
    v.is_undefined() || v.is_null()
}

/// Member `key` of `obj` (`undefined` when there is none or `obj` is not an object).
#[cfg(feature = "tools")]
pub(super) fn member(obj: &JsValue, key: &str) -> JsValue {
    if !obj.is_object() {
        return JsValue::UNDEFINED;
    }
    Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

/// The problem of an argument `what` that should be a string.
pub(super) fn not_a_string(what: Input) -> Problem {
    Problem::new(message!(
        "text_not_string",
        "{key} must be a string",
        key = what
    ))
    .input(what)
}

/// Member `key` of `obj`, or `undefined`; a getter that throws is a problem of input
/// `key` (`points could not be read: its getter threw (Error: …)`), not a silent default.
pub(super) fn member_checked(obj: &JsValue, key: Input, problems: &mut Vec<Problem>) -> JsValue {
    if !obj.is_object() {
        return JsValue::UNDEFINED;
    }
    match Reflect::get(obj, &JsValue::from_str(key.as_str())) {
        Ok(v) => v,
        Err(e) => {
            problems.push(
                Problem::new(message!(
                    "argument_getter_threw",
                    "{what} could not be read: its getter threw ({why})",
                    what = key,
                    why = js_error_text(&e)
                ))
                .input(key),
            );
            JsValue::UNDEFINED
        }
    }
}

/// The texts `{ points, readings, references, options }` of `input`; what cannot be read
/// is a problem. `cache` holds the strings last read (see [`TextCache`]).
pub(super) fn text_input_from_js(
    input: &JsValue,
    problems: &mut Vec<Problem>,
    cache: &mut TextCache,
) -> TextInput {
    let mut text = TextInput::default();
    if !input.is_object() || Array::is_array(input) {
        problems.push(Problem::new(message!(
            "input_not_object",
            "input must be an object {{ points, readings, references, options }}"
        )));
        return text;
    }
    // The texts are read as JS strings directly (they can be megabytes); only the small
    // options object goes through serde.
    for (k, (key, slot)) in [
        (Input::Points, &mut text.points),
        (Input::Readings, &mut text.readings),
        (Input::References, &mut text.references),
    ]
    .into_iter()
    .enumerate()
    {
        let v = member_checked(input, key, problems);
        if let Some(s) = cache.get(k, &v) {
            *slot = s;
            continue;
        }
        match v.as_string() {
            Some(s) => {
                cache.keep(k, &v, &s);
                *slot = s;
            }
            None if is_absent(&v) => {}
            None => problems.push(
                Problem::new(message!("text_not_string", "{key} must be a string", key)).input(key),
            ),
        }
    }
    let opts = member_checked(input, Input::Options, problems);
    if !is_absent(&opts) {
        match argument(&opts, Input::Options) {
            Ok(o) => text.options = o,
            Err(p) => problems.push(p),
        }
    }
    text
}

/// The last string read per text slot (points, readings, references), as the JS value
/// and its copy in wasm memory: an edit of the settings passes the same megabytes again,
/// and comparing two JS strings (`===`) is much cheaper than copying one into wasm memory.
#[derive(Default)]
pub(super) struct TextCache([Option<(JsValue, String)>; 3]);

impl TextCache {
    fn get(&self, slot: usize, v: &JsValue) -> Option<String> {
        let (js, s) = self.0.get(slot)?.as_ref()?;
        (js == v).then(|| s.clone())
    }

    fn keep(&mut self, slot: usize, v: &JsValue, s: &str) {
        if let Some(entry) = self.0.get_mut(slot) {
            *entry = Some((v.clone(), s.to_string()));
        }
    }
}

/// A coefficient-set argument, checked (format, version, parameters); a problem of input
/// `coefficients` saying what is wrong.
#[cfg(feature = "tools")]
pub(super) fn coefficient_set_from_js(value: &JsValue) -> Result<CoefficientSet, Problem> {
    let value = &json_value(value, Input::Coefficients)?;
    if !value.is_object() || Array::is_array(value) {
        return Err(Problem::new(message!(
            "coefficients_not_object",
            "coefficients must be a coefficient-set object"
        ))
        .input(Input::Coefficients));
    }
    let set: CoefficientSet = from_js(value).map_err(|e| {
        Problem::new(message!(
            "coefficients_malformed",
            "not a valid coefficient set: {detail}",
            detail = e
        ))
        .input(Input::Coefficients)
    })?;
    set.coefficients()
        .map_err(|e| Problem::new(e).input(Input::Coefficients))?;
    Ok(set)
}

/// The text input with the coefficient set's reading kind and unit in its options where
/// it leaves them out (the set's convention is the default; what the input says is kept,
/// and checked against the set by the core). The input itself is not changed.
#[cfg(feature = "tools")]
pub(super) fn read_as_set(
    input: &JsValue,
    set: &Result<crate::files::coefficient_set::CoefficientSet, Problem>,
) -> JsValue {
    let Ok(Some(c)) = set.as_ref().map(|s| s.readings) else {
        return input.clone();
    };
    if !input.is_object() || Array::is_array(input) {
        return input.clone();
    }
    // A fresh object with the input's members (a getter that throws is the core's to
    // report, from the input as given).
    let copy = js_sys::Object::new();
    for key in ["points", "readings", "references"] {
        match Reflect::get(input, &key.into()) {
            Ok(v) => {
                let _ = Reflect::set(&copy, &key.into(), &v);
            }
            Err(_) => return input.clone(),
        }
    }
    let options = match Reflect::get(input, &"options".into()) {
        Ok(o) => o,
        Err(_) => return input.clone(),
    };
    let opts = if options.is_undefined() || options.is_null() {
        js_sys::Object::new().into()
    } else if options.is_object() && !Array::is_array(&options) {
        match json_value(&options, Input::Options) {
            Ok(o) => o,
            Err(_) => return input.clone(),
        }
    } else {
        // Malformed options are the core's to report.
        return input.clone();
    };
    let absent = |key: &str| {
        let v = member(&opts, key);
        v.is_undefined() || v.is_null()
    };
    let kind = match c.reading_kind {
        crate::readings::ReadingKind::Angles => "angles",
        crate::readings::ReadingKind::Tilts => "tilts",
    };
    if absent("reading_kind") {
        let _ = Reflect::set(&opts, &"reading_kind".into(), &kind.into());
    }
    if absent("reading_unit") {
        if let Ok(unit) = to_js(&c.reading_unit) {
            let _ = Reflect::set(&opts, &"reading_unit".into(), &unit);
        }
    }
    let _ = Reflect::set(&copy, &"options".into(), &opts);
    copy.into()
}

/// A string argument of at most `max` UTF-16 units, checked before it is copied into the
/// module: anything else is an error naming the argument (a programming error of the
/// caller, never a trap).
#[cfg(feature = "tools")]
pub(super) fn text_argument(v: &JsValue, max: u32, name: &str) -> Result<String, JsError> {
    let Some(s) = v.dyn_ref::<js_sys::JsString>() else {
        return Err(JsError::new(&format!("{name} must be a string")));
    };
    if s.length() > max {
        return Err(JsError::new(&format!(
            "{name} is {} characters long: at most {max} are read",
            s.length()
        )));
    }
    Ok(String::from(s))
}

/// An array argument of at most `max` items, its length read (once, without iterating a
/// Proxy) before anything is copied; anything else is an error naming the argument.
#[cfg(feature = "tools")]
pub(super) fn list_argument(v: &JsValue, max: u32, name: &str) -> Result<Array, JsError> {
    if !Array::is_array(v) {
        return Err(JsError::new(&format!("{name} must be an array")));
    }
    let length = Reflect::get(v, &"length".into())
        .ok()
        .and_then(|l| l.as_f64())
        .unwrap_or(f64::INFINITY);
    if length > f64::from(max) {
        return Err(JsError::new(&format!(
            "{name} holds {length} items: at most {max} are read"
        )));
    }
    Ok(Array::from(v))
}

/// A member's error without the leading `name: ` of its path (the message names it).
#[cfg(feature = "tools")]
pub(super) fn strip_field(detail: &str, name: &str) -> String {
    detail
        .strip_prefix(name)
        .and_then(|d| d.strip_prefix(": ").or_else(|| d.strip_prefix('.')))
        .unwrap_or(detail)
        .to_string()
}
