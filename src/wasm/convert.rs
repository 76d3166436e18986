//! Conversions at the JS edge: core types to JS values and back with
//! serde-wasm-bindgen, the per-pose columns as `Float64Array`s (js-sys), and the pasted
//! texts read as JS strings. Malformed input becomes a `Problem` naming the argument
//! and the member (`options: tolerance_deg: invalid type: string "x", expected f64`);
//! nothing here throws on user data.

use crate::input::TextInput;
use crate::message;
use crate::problem::{Input, Problem};
use crate::report::{AnglePair, ModelReport, PoseReport};
use js_sys::{Array, Float64Array, Object, Reflect, JSON};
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

/// `input.layout === "columns"`.
pub(super) fn wants_columns(input: &JsValue) -> bool {
    member(input, "layout")
        .as_string()
        .is_some_and(|s| s == "columns")
}

pub(super) fn text_input_from_js(input: &JsValue, problems: &mut Vec<Problem>) -> TextInput {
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

thread_local! {
    /// The last string read per text slot (points, readings, references), as the JS
    /// value and its copy in wasm memory: an edit of the settings passes the same
    /// megabytes again, and comparing two JS strings (`===`) is much cheaper than
    /// copying one into wasm memory.
    static LAST_TEXTS: std::cell::RefCell<[Option<(JsValue, String)>; 3]> =
        const { std::cell::RefCell::new([None, None, None]) };
}

fn last_text(slot: usize, v: &JsValue) -> Option<String> {
    LAST_TEXTS.with(|cell| {
        let last = cell.borrow();
        let (js, s) = last.get(slot)?.as_ref()?;
        (js == v).then(|| s.clone())
    })
}

fn remember_text(slot: usize, v: &JsValue, s: &str) {
    LAST_TEXTS.with(|cell| {
        if let Some(entry) = cell.borrow_mut().get_mut(slot) {
            *entry = Some((v.clone(), s.to_string()));
        }
    });
}

/// The per-pose columns of each model, taken out of the report before it is converted
/// (so that no per-pose objects are built for them): see [`put_columns`].
pub(super) type TakenColumns = Vec<[Vec<Option<AnglePair>>; 3]>;

pub(super) fn take_columns(models: &mut [ModelReport]) -> TakenColumns {
    models
        .iter_mut()
        .map(|m| {
            [
                std::mem::take(&mut m.corrected),
                std::mem::take(&mut m.residuals),
                std::mem::take(&mut m.loo_residuals),
            ]
        })
        .collect()
}

/// `{ roll_deg: Float64Array, pitch_deg: Float64Array }`, NaN where a pose has none.
fn pair_columns(pairs: &[Option<AnglePair>]) -> Result<JsValue, JsValue> {
    let roll: Vec<f64> = pairs
        .iter()
        .map(|p| p.map_or(f64::NAN, |p| p.roll_deg))
        .collect();
    let pitch: Vec<f64> = pairs
        .iter()
        .map(|p| p.map_or(f64::NAN, |p| p.pitch_deg))
        .collect();
    let obj = Object::new();
    Reflect::set(&obj, &"roll_deg".into(), &Float64Array::from(&roll[..]))?;
    Reflect::set(&obj, &"pitch_deg".into(), &Float64Array::from(&pitch[..]))?;
    Ok(obj.into())
}

/// The columns layout: each converted model (`models`, a JS array) gets its columns
/// back as [`pair_columns`], and `report` gets `pose_columns`, what the plots need of
/// every pose as `Float64Array`s (`reading_roll_deg`, `reading_pitch_deg`,
/// `reference_roll_deg`, `reference_pitch_deg`, `reference_azimuth_deg`, NaN where none;
/// `used`, 1 or 0).
pub(super) fn put_columns(
    report: &JsValue,
    taken: &TakenColumns,
    poses: &[PoseReport],
) -> Result<(), JsError> {
    let fail = |_| JsError::new("report columns could not be set");
    let models = Array::from(&member(report, "models"));
    for (i, cols) in taken.iter().enumerate() {
        let m = models.get(i as u32);
        for (name, col) in ModelReport::POSE_COLUMNS.iter().zip(cols) {
            Reflect::set(
                &m,
                &JsValue::from_str(name),
                &pair_columns(col).map_err(fail)?,
            )
            .map_err(fail)?;
        }
    }
    let column = |f: &dyn Fn(&PoseReport) -> Option<f64>| -> JsValue {
        let v: Vec<f64> = poses.iter().map(|p| f(p).unwrap_or(f64::NAN)).collect();
        Float64Array::from(&v[..]).into()
    };
    let cols = Object::new();
    let named: [(&str, JsValue); 6] = [
        (
            "reading_roll_deg",
            column(&|p| p.reading.map(|r| r.roll_deg)),
        ),
        (
            "reading_pitch_deg",
            column(&|p| p.reading.map(|r| r.pitch_deg)),
        ),
        (
            "reference_roll_deg",
            column(&|p| p.reference.map(|r| r.roll_deg)),
        ),
        (
            "reference_pitch_deg",
            column(&|p| p.reference.map(|r| r.pitch_deg)),
        ),
        (
            "reference_azimuth_deg",
            column(&|p| p.reference.and_then(|r| r.azimuth_deg)),
        ),
        ("used", column(&|p| Some(if p.used { 1.0 } else { 0.0 }))),
    ];
    for (name, v) in named {
        Reflect::set(&cols, &JsValue::from_str(name), &v).map_err(fail)?;
    }
    Reflect::set(report, &"pose_columns".into(), &cols).map_err(fail)?;
    Ok(())
}

/// `input.rows`: index ranges `[start, end)` of the poses to convert (the rows a page
/// shows); `None` when absent or not an array of pairs of non-negative integers (then
/// every pose).
pub(super) fn pose_windows(input: &JsValue) -> Option<Vec<(usize, usize)>> {
    serde_wasm_bindgen::from_value(member(input, "rows")).ok()
}

/// `report.poses` as an array of `poses.len()` entries in which only those in
/// `windows` are set: a page showing 100 of 1,000 poses converts 100 (measured: the
/// conversion of every pose was most of a 1,000-pose edit; see docs/performance.md).
pub(super) fn put_poses(
    report: &JsValue,
    poses: &[PoseReport],
    windows: &[(usize, usize)],
) -> Result<(), JsError> {
    let fail = |_| JsError::new("report poses could not be set");
    let list = Array::new_with_length(poses.len() as u32);
    for &(start, end) in windows {
        let end = end.min(poses.len());
        for (i, p) in poses.iter().enumerate().take(end).skip(start) {
            list.set(i as u32, to_js(p)?);
        }
    }
    Reflect::set(report, &"poses".into(), &list).map_err(fail)?;
    Ok(())
}
