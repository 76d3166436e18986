//! `checkState`: the page's share-link and autosave state, validated before use (in the
//! whole module only: the page loads that one when it opens a link or restores
//! autosaved work).

use super::convert::{from_js, json_value, to_js};
use crate::problem::Problem;
use crate::share::{validate_state, ShareState};
use wasm_bindgen::prelude::*;

#[derive(serde::Serialize)]
struct StateCheck {
    ok: bool,
    state: Option<ShareState>,
    problems: Vec<Problem>,
}

/// `checkState(object) -> { ok, state, problems }`: validates a decoded share-link or
/// autosaved state before the page uses it.
#[wasm_bindgen(js_name = checkState)]
pub fn check_state(value: JsValue) -> Result<JsValue, JsError> {
    let parsed = json_value(&value, "link")
        .map_err(|p| p.text())
        .and_then(|v| {
            from_js::<ShareState>(&v).map_err(|detail| {
                crate::message!(
                    "state_malformed",
                    "the link does not hold a valid state: {detail}",
                    detail
                )
            })
        })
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
