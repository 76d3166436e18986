//! `geocomRequest`, `geocomReply`, `gsiOnlineRequest`, `gsiOnlineReply`: the total
//! station's lines written and read by the core (`src/instrument/geocom.rs`,
//! `src/points/gsi.rs`) for the page's serial connection and for scripts.

use super::convert::to_js;
use crate::instrument::geocom::request;
use crate::instrument::geocom_report::report_reply;
use wasm_bindgen::prelude::*;

/// `geocomRequest(procedure, parameters) -> string`: the request line with its CR LF
/// (`geocomRequest(2108, ["5000", "1"])` → `"%R1Q,2108:5000,1\r\n"`). A procedure outside
/// 0–65535 is an error.
#[wasm_bindgen(js_name = geocomRequest)]
pub fn geocom_request(procedure: u32, parameters: Vec<String>) -> Result<String, JsError> {
    let procedure = u16::try_from(procedure)
        .map_err(|_| JsError::new("a GeoCOM procedure number is 0 to 65535"))?;
    let parameters: Vec<&str> = parameters.iter().map(String::as_str).collect();
    Ok(request(procedure, &parameters))
}

/// `geocomReply(line, procedure) -> ReplyReport`: what a reply to `procedure` means
/// (`outcome`: ok, warning, retry, failed; the return code's name and message) and what
/// it holds (`simple`: Hz, V, slope distance and the instrument-frame point, for 2108;
/// `coordinate`, for 2082). A line that is not a reply is a failed one with its message.
#[wasm_bindgen(js_name = geocomReply, unchecked_return_type = "ReplyReport")]
pub fn geocom_reply(line: &str, procedure: u32) -> Result<JsValue, JsError> {
    to_js(&report_reply(
        line,
        u16::try_from(procedure).unwrap_or(u16::MAX),
    ))
}

/// `gsiOnlineRequest(measure, words) -> string`: `GET/M/WI21/WI22/WI31` and CR LF
/// (`measure` false: `GET/I/…`, the last values without measuring). A word index outside
/// 0–99 is an error.
#[wasm_bindgen(js_name = gsiOnlineRequest)]
pub fn gsi_online_request(measure: bool, words: Vec<u32>) -> Result<String, JsError> {
    let words: Vec<u8> = words
        .iter()
        .map(|w| u8::try_from(*w).ok().filter(|w| *w < 100))
        .collect::<Option<_>>()
        .ok_or_else(|| JsError::new("a GSI word index is 0 to 99"))?;
    Ok(crate::points::gsi::online_request(measure, &words))
}

/// `gsiOnlineReply(line) -> OnlineReport`: a GSI Online reply's Hz, V, slope distance and
/// heights, the point in the instrument's frame, or why nothing was measured (`@…` codes,
/// unreadable words, no polar word).
#[wasm_bindgen(js_name = gsiOnlineReply, unchecked_return_type = "OnlineReport")]
pub fn gsi_online_reply(line: &str) -> Result<JsValue, JsError> {
    to_js(&crate::points::gsi::report_online(line))
}
