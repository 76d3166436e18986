//! `checkState`: the page's share-link and autosave state, validated before use (in the
//! whole module only: the page loads that one when it opens a link or restores
//! autosaved work).

use super::read::{to_js, to_value};
use crate::json::{json_fields, FromJson};
use crate::problem::Problem;
use crate::share::{validate_state, ShareState};
use wasm_bindgen::prelude::*;

struct StateCheck {
    ok: bool,
    state: Option<ShareState>,
    problems: Vec<Problem>,
}

json_fields!(StateCheck {
    ok,
    state,
    problems
});

/// `checkState(object) -> { ok, state, problems }`: validates a decoded share-link or
/// autosaved state before the page uses it.
#[wasm_bindgen(js_name = checkState)]
#[cfg_attr(ship, optimize(size))]
pub fn check_state(value: JsValue) -> Result<JsValue, JsError> {
    let parsed = to_value(&value, "link")
        .map_err(|p| p.message)
        .and_then(|v| ShareState::from_json(&v))
        .map_err(|e| format!("the link does not hold a valid state: {e}"))
        .and_then(|s| validate_state(&s).map(|_| s));
    to_js(&match parsed {
        Ok(s) => StateCheck {
            ok: true,
            state: Some(s),
            problems: Vec::new(),
        },
        Err(m) => StateCheck {
            ok: false,
            state: None,
            problems: vec![Problem::new(m).input("link")],
        },
    })
}
