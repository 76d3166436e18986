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

/// `livePose(samples, options) -> LivePose | null`: the live inclinometer of a calibration
/// run read as the fit reads it (`src/sensor_log/live.rs`): `samples` flat as `readLog`
/// gives them (`[t_s, first, second, …]`, degrees, times non-decreasing; at most the last
/// 100,000 are read), `options = { reading_kind, spread_deg, min_duration_s, planned_deg,
/// pose_index }`. `null` without a sample; malformed options are read as the defaults
/// and said in `problem`.
#[wasm_bindgen(js_name = livePose, unchecked_return_type = "LivePose | null")]
pub fn live_pose(
    samples: &js_sys::Float64Array,
    #[wasm_bindgen(unchecked_param_type = "LiveOptions")] options: JsValue,
) -> Result<JsValue, JsError> {
    use crate::sensor_log::live::{live_pose, LiveOptions};
    use crate::sensor_log::parse::Sample;
    const MAX_SAMPLES: u32 = 100_000;
    let len = samples.length() / 3;
    let from = len.saturating_sub(MAX_SAMPLES);
    let flat = samples.subarray(from * 3, len * 3).to_vec();
    let list: Vec<Sample> = flat
        .chunks_exact(3)
        .map(|c| Sample {
            line: 0,
            t_s: c[0].is_finite().then_some(c[0]),
            values: [c[1], c[2]],
        })
        .collect();
    let mut problem = None;
    let opts = if options.is_undefined() || options.is_null() {
        LiveOptions::default()
    } else {
        match super::convert::argument::<LiveOptions>(&options, Input::Options) {
            Ok(o) => o,
            Err(p) => {
                problem = Some(p);
                LiveOptions::default()
            }
        }
    };
    match live_pose(&list, &opts) {
        None => Ok(JsValue::NULL),
        Some(mut live) => {
            if let (Some(p), None) = (problem, &live.problem) {
                live.problem = Some(crate::message::Message {
                    code: p.code,
                    params: p.params,
                    message: p.message,
                });
            }
            to_js(&live)
        }
    }
}
