//! `geocomRequest`, `geocomReply`, `gsiOnlineRequest`, `gsiOnlineReply`: the total
//! station's lines written and read by the core (`src/instrument/geocom.rs`,
//! `src/instrument/gsi_online.rs`) for the page's serial connection and for scripts.

use super::convert::{list_argument, text_argument, to_js};
use crate::instrument::geocom::request;
use crate::instrument::geocom_report::report_reply;
use wasm_bindgen::prelude::*;

/// `geocomRequest(procedure, parameters) -> string`: the request line with its CR LF
/// (`geocomRequest(2108, ["5000", "1"])` → `"%R1Q,2108:5000,1\r\n"`). A procedure outside
/// 0–65535 is an error.
#[wasm_bindgen(js_name = geocomRequest)]
pub fn geocom_request(
    procedure: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string[]")] parameters: JsValue,
) -> Result<String, JsError> {
    let procedure = procedure
        .as_f64()
        .filter(|p| p.fract() == 0.0 && (0.0..=65_535.0).contains(p))
        .ok_or_else(|| JsError::new("a GeoCOM procedure number is 0 to 65535"))?
        as u16;
    let parameters = list_argument(&parameters, MAX_WORDS, "parameters")?
        .iter()
        .map(|p| text_argument(&p, MAX_LINE, "a parameter"))
        .collect::<Result<Vec<String>, JsError>>()?;
    let parameters: Vec<&str> = parameters.iter().map(String::as_str).collect();
    Ok(request(procedure, &parameters))
}

/// The longest line read from or written to an instrument, characters (a GSI-16 block of
/// 12 words is under 300).
const MAX_LINE: u32 = 4096;
/// The most parameters or words one request carries.
const MAX_WORDS: u32 = 64;

/// A reply line argument: a string of at most [`MAX_LINE`] characters, or `null` /
/// `undefined` (none came) where `optional`.
/// Nested arrays checked level by level against `caps` (items per level) before they
/// are read: a Proxy claiming a billion items is refused, not iterated.
fn bounded(v: &JsValue, caps: &[u32], name: &str) -> Result<(), JsError> {
    let Some((&cap, inner)) = caps.split_first() else {
        return Ok(());
    };
    if !js_sys::Array::is_array(v) {
        return Ok(()); // Not an array: the reading says what it expected.
    }
    for item in list_argument(v, cap, name)?.iter() {
        bounded(&item, inner, name)?;
    }
    Ok(())
}

fn line_argument(v: &JsValue) -> Result<Option<String>, JsError> {
    if v.is_null() || v.is_undefined() {
        return Ok(None);
    }
    text_argument(v, MAX_LINE, "the line").map(Some)
}

/// `geocomReply(line, procedure) -> ReplyReport`: what a reply to `procedure` means
/// (`outcome`: ok, warning, retry, failed; the return code's name and message) and what
/// it holds (`simple`: Hz, V, slope distance and the instrument-frame point, for 2108;
/// `coordinate`, for 2082). A line that is not a reply is a failed one with its message.
#[wasm_bindgen(js_name = geocomReply, unchecked_return_type = "ReplyReport")]
pub fn geocom_reply(line: JsValue, procedure: JsValue) -> Result<JsValue, JsError> {
    let line = text_argument(&line, MAX_LINE, "the line")?;
    let procedure = procedure
        .as_f64()
        .filter(|p| p.fract() == 0.0 && (0.0..=65_535.0).contains(p))
        .map_or(u16::MAX, |p| p as u16);
    to_js(&report_reply(&line, procedure))
}

/// `gsiOnlineRequest(measure, words) -> string`: `GET/M/WI21/WI22/WI31` and CR LF
/// (`measure` false: `GET/I/…`, the last values without measuring). A word index outside
/// 0–99 is an error.
#[wasm_bindgen(js_name = gsiOnlineRequest)]
pub fn gsi_online_request(
    measure: bool,
    #[wasm_bindgen(unchecked_param_type = "number[]")] words: JsValue,
) -> Result<String, JsError> {
    let words: Vec<u8> = list_argument(&words, MAX_WORDS, "words")?
        .iter()
        .map(|w| {
            w.as_f64()
                .filter(|w| w.fract() == 0.0 && (0.0..100.0).contains(w))
                .map(|w| w as u8)
        })
        .collect::<Option<_>>()
        .ok_or_else(|| JsError::new("a GSI word index is 0 to 99"))?;
    Ok(crate::instrument::gsi_online::online_request(
        measure, &words,
    ))
}

/// `gsiOnlineReply(line) -> OnlineReport`: a GSI Online reply's Hz, V, slope distance and
/// heights, the point in the instrument's frame, or why nothing was measured (`@…` codes,
/// unreadable words, no polar word).
#[wasm_bindgen(js_name = gsiOnlineReply, unchecked_return_type = "OnlineReport")]
pub fn gsi_online_reply(line: JsValue) -> Result<JsValue, JsError> {
    let line = text_argument(&line, MAX_LINE, "the line")?;
    to_js(&crate::instrument::gsi_online::report_online(&line))
}

/// A malformed argument of the run's functions (written by the page, not typed by the
/// user): an error naming the member.
fn run_argument<T: serde::de::DeserializeOwned>(v: &JsValue) -> Result<T, JsError> {
    serde_wasm_bindgen::from_value(v.clone()).map_err(|e| JsError::new(&e.to_string()))
}

/// `prismStart(settings, lastTransaction) -> PrismStep`: one prism's measurement begun
/// (`settings`: `{ protocol: "geocom" | "gsi_online", aim_rad?, atr?, max_attempts?,
/// terminator? }`): its `send` is the first line to write. `lastTransaction`: the GeoCOM
/// transaction id used last on this connection (0 at first).
#[wasm_bindgen(js_name = prismStart, unchecked_return_type = "PrismStep")]
pub fn prism_start(
    #[wasm_bindgen(unchecked_param_type = "PrismSettings")] settings: JsValue,
    last_transaction: u32,
) -> Result<JsValue, JsError> {
    let settings = run_argument(&settings)?;
    to_js(&crate::instrument::run::PrismStep::start(
        settings,
        last_transaction,
    ))
}

/// `prismReply(step, line) -> PrismStep`: the step after the instrument's reply `line`
/// (`null`: none came in time). `send` is the next line to write (`null`: keep waiting,
/// or finished); `said` what this reply made known; `stage` `"done"` with `point`, or
/// `"failed"`.
#[wasm_bindgen(js_name = prismReply, unchecked_return_type = "PrismStep")]
pub fn prism_reply(
    #[wasm_bindgen(unchecked_param_type = "PrismStep")] step: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string | null")] line: JsValue,
) -> Result<JsValue, JsError> {
    let line = line_argument(&line)?;
    let step: crate::instrument::run::PrismStep = run_argument(&step)?;
    to_js(&step.reply(line.as_deref()))
}

/// `connectStart(settings, lastTransaction) -> ConnectStep`: what Connect asks first
/// (`settings`: `{ protocol, atr?, terminator? }`): its `send` is the line to write.
#[wasm_bindgen(js_name = connectStart, unchecked_return_type = "ConnectStep")]
pub fn connect_start(
    #[wasm_bindgen(unchecked_param_type = "ConnectSettings")] settings: JsValue,
    last_transaction: u32,
) -> Result<JsValue, JsError> {
    let settings = run_argument(&settings)?;
    to_js(&crate::instrument::connect::ConnectStep::start(
        settings,
        last_transaction,
    ))
}

/// `connectReply(step, line) -> ConnectStep`: Connect after the instrument's reply `line`
/// (`null`: none came in time). `send` the next line (`null` with `stage` not `"done"`:
/// read the next line, the last one was not the reply); once `"done"`: `link_ok`,
/// `atr_on`, `name`, `serial` and what was `said`.
#[wasm_bindgen(js_name = connectReply, unchecked_return_type = "ConnectStep")]
pub fn connect_reply(
    #[wasm_bindgen(unchecked_param_type = "ConnectStep")] step: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string | null")] line: JsValue,
) -> Result<JsValue, JsError> {
    let line = line_argument(&line)?;
    let step: crate::instrument::connect::ConnectStep = run_argument(&step)?;
    to_js(&step.reply(line.as_deref()))
}

/// `directionOf([E, N, H]) -> [Hz, V] | null`: the direction (radians) a motorised
/// instrument turns to for a point in its own frame.
#[wasm_bindgen(js_name = directionOf, unchecked_return_type = "[number, number] | null")]
pub fn direction_of(
    #[wasm_bindgen(unchecked_param_type = "[number, number, number]")] point: JsValue,
) -> Result<JsValue, JsError> {
    list_argument(&point, 3, "the point")?;
    let p: [f64; 3] = run_argument(&point).map_err(|_| JsError::new("a point is [E, N, H]"))?;
    to_js(&crate::instrument::run::direction_of(p))
}

/// `poseCheck(earlier, pose, toleranceMm) -> RigidCheck | null`: a pose's reflectors
/// (`[a, b, c, d]`, each `[E, N, H]` or `null`) against the poses measured before it,
/// the moment it is measured (the rigid-target check against their medians); `null`
/// before any earlier pose has three reflectors.
#[wasm_bindgen(js_name = poseCheck, unchecked_return_type = "RigidCheck | null")]
pub fn pose_check(
    #[wasm_bindgen(unchecked_param_type = "([number, number, number] | null)[][]")]
    earlier: JsValue,
    #[wasm_bindgen(unchecked_param_type = "([number, number, number] | null)[]")] pose: JsValue,
    tolerance_mm: f64,
) -> Result<JsValue, JsError> {
    use crate::quality::rigid::{check_against, pair_distances};
    let four = |v: Vec<Option<[f64; 3]>>| -> [Option<[f64; 3]>; 4] {
        std::array::from_fn(|k| v.get(k).copied().flatten())
    };
    bounded(&earlier, &[100_000, 4, 3], "earlier")?;
    bounded(&pose, &[4, 3], "pose")?;
    let earlier: Vec<Vec<Option<[f64; 3]>>> = run_argument(&earlier)?;
    let pose: Vec<Option<[f64; 3]>> = run_argument(&pose)?;
    let earlier: Vec<[f64; 6]> = earlier
        .into_iter()
        .map(|p| pair_distances(&four(p)))
        .collect();
    to_js(&check_against(
        &earlier,
        &pair_distances(&four(pose)),
        tolerance_mm,
    ))
}

/// `poseLines(pose, prisms, samples) -> { points, readings }`: the lines a measured pose
/// adds to the page's texts (`prisms`: `[["a", [E, N, H]], …]`; `samples`: `[[x, y], …]`).
#[wasm_bindgen(js_name = poseLines, unchecked_return_type = "{ points: string, readings: string }")]
pub fn pose_lines(
    #[wasm_bindgen(unchecked_param_type = "string")] pose: JsValue,
    #[wasm_bindgen(unchecked_param_type = "[string, [number, number, number]][]")] prisms: JsValue,
    #[wasm_bindgen(unchecked_param_type = "[number, number][]")] samples: JsValue,
) -> Result<JsValue, JsError> {
    let pose = text_argument(&pose, 64, "the pose")?;
    bounded(&prisms, &[4, 2, 3], "prisms")?;
    bounded(&samples, &[1_000_000, 2], "samples")?;
    let prisms: Vec<(char, [f64; 3])> = run_argument(&prisms)?;
    let samples: Vec<[f64; 2]> = run_argument(&samples)?;
    let (points, readings) = crate::instrument::run::pose_lines(&pose, &prisms, &samples);
    #[derive(serde::Serialize)]
    struct Lines {
        points: String,
        readings: String,
    }
    to_js(&Lines { points, readings })
}

/// What `randomPartFromRepeats` returns: the estimate, or the problem that stops it.
#[derive(serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct RepeatsResult {
    pub estimate: Option<crate::quality::RandomPartEstimate>,
    pub problems: Vec<crate::problem::Problem>,
}

/// `randomPartFromRepeats(distancesM) -> RepeatsResult`: the random part per prism from
/// pose 1's prisms shot in a row (`distancesM`: each prism's slope distances, metres),
/// with its 95 % interval (`src/quality/repeatability.rs`). A list that is not numbers,
/// too few shots or a distance that is not positive come back as a problem.
#[wasm_bindgen(js_name = randomPartFromRepeats, unchecked_return_type = "RepeatsResult")]
pub fn random_part_from_repeats(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] distances_m: JsValue,
) -> Result<JsValue, JsError> {
    use crate::problem::{Input, Problem};
    bounded(&distances_m, &[64, 10_000], "distancesM")?;
    let read: Result<Vec<Vec<f64>>, _> = serde_wasm_bindgen::from_value(distances_m);
    let result = match read
        .map_err(|e| {
            crate::message!(
                "repeats_not_numbers",
                "the repeated shots are not lists of numbers ({detail})",
                detail = e.to_string()
            )
        })
        .and_then(|d| crate::quality::random_part_from_repeats(&d))
    {
        Ok(e) => RepeatsResult {
            estimate: Some(e),
            problems: Vec::new(),
        },
        Err(m) => RepeatsResult {
            estimate: None,
            problems: vec![Problem::new(m).input(Input::Run)],
        },
    };
    to_js(&result)
}
