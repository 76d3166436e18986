//! `checkState`: the page's share-link and autosave state, checked and repaired field by
//! field before use (in the whole module only: the page loads that one when it opens a
//! link or restores autosaved work).

use super::convert::{from_js, json_value, member, strip_field, to_js};
use crate::files::share::{repair_state, ShareState};
use crate::message;
use crate::problem::{Input, Problem};
use js_sys::{Array, Reflect, JSON};
use wasm_bindgen::prelude::*;

#[derive(serde::Serialize)]
struct StateCheck {
    /// A state could be made (every field that passed, the others set right).
    ok: bool,
    state: Option<ShareState>,
    /// What was set right, field by field; none for a state that needed nothing (the
    /// only kind a link is made from), or why nothing could be used.
    problems: Vec<Problem>,
}

fn refused(m: crate::message::Message) -> Result<JsValue, JsError> {
    to_js(&StateCheck {
        ok: false,
        state: None,
        problems: vec![Problem::new(m).input(Input::State)],
    })
}

/// The state read member by member (when it does not read whole), driven by the type
/// itself: each member of the object is read alone as a `ShareState` (every field has a
/// default), so a member that fits its field is kept and one that does not is named and
/// its field left at its default. No list of fields is kept by hand: a field added to
/// `ShareState` is read here as it stands in the type.
fn field_by_field(v: &JsValue, problems: &mut Vec<Problem>) -> ShareState {
    let good = js_sys::Object::new();
    let mut coefficients_text = None;
    for key in js_sys::Object::keys(&js_sys::Object::from(v.clone())).iter() {
        let Some(name) = key.as_string() else {
            continue;
        };
        let m = member(v, &name);
        if m.is_undefined() || m.is_null() {
            continue;
        }
        let alone = js_sys::Object::new();
        let _ = Reflect::set(&alone, &key, &m);
        match from_js::<ShareState>(&alone) {
            Ok(_) => {
                let _ = Reflect::set(&good, &key, &m);
            }
            Err(detail) if name == "coefficients" => {
                coefficients_text =
                    JSON::stringify_with_replacer_and_space(&m, &JsValue::NULL, &2.into())
                        .ok()
                        .and_then(|t| t.as_string());
                problems.push(Problem::new(message!(
                    "state_coefficients_kept_as_text",
                    "the coefficient box did not hold a usable coefficient set ({why}): kept as text",
                    why = strip_field(&detail, &name)
                )).input(Input::State));
            }
            Err(detail) => problems.push(
                Problem::new(message!(
                    "state_field_unreadable",
                    "the saved {field} could not be read ({detail}): left at its default",
                    field = name.chars().take(40).collect::<String>(),
                    detail = strip_field(&detail, &name)
                ))
                .input(Input::State)
                .field(name.chars().take(40).collect::<String>()),
            ),
        }
    }
    // Each member read alone, so together they read (the fields are independent).
    let mut s = from_js::<ShareState>(&good).unwrap_or_default();
    if let Some(t) = coefficients_text {
        s.coefficients_text = t;
    }
    s
}

/// `checkState(object) -> { ok, state, problems }`: checks a decoded share-link or
/// autosaved state and repairs it field by field: every field that passes is kept, each
/// one that does not is set right and named in `problems` (the coefficient box kept as
/// text, an over-long note cut, an unknown mode replaced). `ok: false` only for what holds
/// no state at all (not an object, another version).
#[wasm_bindgen(js_name = checkState)]
pub fn check_state(value: JsValue) -> Result<JsValue, JsError> {
    let v = match json_value(&value, Input::State) {
        Ok(v) => v,
        Err(p) => return refused(p.text()),
    };
    if !v.is_object() || Array::is_array(&v) {
        return refused(message!(
            "state_malformed",
            "the link does not hold a valid state: {detail}",
            detail = "not an object"
        ));
    }
    let mut problems = Vec::new();
    let mut state = match from_js::<ShareState>(&v) {
        Ok(s) => s,
        Err(_) => field_by_field(&v, &mut problems),
    };
    let coefficients = member(&v, "coefficients");
    let had_set = state.coefficients.is_some();
    match repair_state(&mut state) {
        Err(m) => refused(m),
        Ok(said) => {
            if had_set && state.coefficients.is_none() && state.coefficients_text.is_empty() {
                state.coefficients_text = JSON::stringify_with_replacer_and_space(
                    &coefficients,
                    &JsValue::NULL,
                    &2.into(),
                )
                .ok()
                .and_then(|t| t.as_string())
                .unwrap_or_default();
            }
            problems.extend(
                said.into_iter()
                    .map(|m| Problem::new(m).input(Input::State)),
            );
            to_js(&StateCheck {
                ok: true,
                state: Some(state),
                problems,
            })
        }
    }
}
