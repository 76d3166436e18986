//! The JS API (wasm32 only): a thin shell that converts between JS objects and the core
//! types. Bad data comes back as `problems` inside the returned object; nothing here
//! panics or throws on user input. See the README's "JS API" for the shapes.

use crate::dataset::Dataset;
use crate::examples;
use crate::input::{Preview, TextOptions};
use crate::problem::{Input, Problem};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// `benchCalibrate`, only in the benchmark's build (`--features bench`): not shipped.
#[cfg(feature = "bench")]
mod bench;
mod cache;
mod convert;
/// `readLog`: not in the page's first module.
#[cfg(feature = "tools")]
mod logs;
/// `checkState`: not in the page's first module.
#[cfg(feature = "tools")]
mod state;
/// Verify, apply and the data-set-object entries: not in the page's first module either.
#[cfg(feature = "tools")]
mod tools;

#[cfg(feature = "bench")]
pub use bench::bench_calibrate;
use cache::parsed_text;
use convert::{
    pose_windows, put_columns, put_poses, take_columns, text_input_from_js, to_js, wants_columns,
};
#[cfg(feature = "tools")]
pub use logs::read_log;
#[cfg(feature = "tools")]
pub use state::check_state;
#[cfg(feature = "tools")]
pub use tools::{calibrate, correct, dataset_from_text_js, simulate, verify, verify_text};

#[derive(Serialize)]
struct TextReport<'a> {
    problems: Vec<Problem>,
    preview: Preview,
    report: &'a crate::report::Report,
}

/// `calibrateText({ points, readings, references, options, layout?, rows? }) -> {
/// problems, preview, report }` (with `layout: "columns"` each model's `corrected`,
/// `residuals` and `loo_residuals` come as `{ roll_deg, pitch_deg }` Float64Arrays, NaN
/// for none, and with `rows: [[start, end], …]` too, `report.poses` holds only the poses
/// of those index ranges, the rest of its `length` entries empty):
/// `datasetFromText` and `calibrate` in one call, without handing the data set to JS
/// and back (the page's path; the report's own `problems` are the
/// calibration's, `problems` the parser's).
#[wasm_bindgen(js_name = calibrateText)]
pub fn calibrate_text(input: JsValue) -> Result<JsValue, JsError> {
    text_report(&input, crate::report::calibrate)
}

/// Reads the texts (parser problems first), makes the report with `make`, and returns
/// `{ problems, preview, report }` in the layout the input asks for.
fn text_report(
    input: &JsValue,
    make: impl FnOnce(&Dataset) -> crate::report::Report,
) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let text = text_input_from_js(input, &mut problems);
    let (dataset, mut more, preview) = parsed_text(text);
    problems.append(&mut more);
    let mut report = make(&dataset);
    let columns = wants_columns(input);
    let taken = columns.then(|| take_columns(&mut report.models));
    // With pose windows only the poses in them are converted (see `put_poses`).
    let windows = if columns { pose_windows(input) } else { None };
    let poses = match windows {
        Some(_) => std::mem::take(&mut report.poses),
        None => Vec::new(),
    };
    let js = to_js(&TextReport {
        problems,
        preview,
        report: &report,
    })?;
    if let Some(taken) = taken {
        let report_js = convert::member(&js, "report");
        let all = if windows.is_some() {
            &poses
        } else {
            &report.poses
        };
        put_columns(&report_js, &taken, all)?;
        if let Some(w) = &windows {
            put_poses(&report_js, &poses, w)?;
        }
    }
    Ok(js)
}

/// What `example` gives for a name that is not a string.
#[derive(Serialize)]
struct NotAnExample {
    problems: Vec<Problem>,
}

#[derive(Serialize)]
struct Example {
    name: &'static str,
    label: &'static str,
    points: String,
    readings: String,
    references: String,
    options: TextOptions,
}

/// `example(name)`: the embedded examples as pasteable texts; names `"paper-table2"`
/// and (in the whole module) `"synthetic"`. Unknown names give `null`; a name that is
/// not a string gives `{ problems }` saying so.
#[wasm_bindgen]
pub fn example(name: JsValue) -> Result<JsValue, JsError> {
    let Some(name) = name.as_string() else {
        return to_js(&NotAnExample {
            problems: vec![convert::not_a_string(Input::Name)],
        });
    };
    let ex = match name.as_str() {
        "paper-table2" => Example {
            name: "paper-table2",
            label: "The paper's Table 2 (reference angles and readings as printed)",
            points: String::new(),
            readings: examples::PAPER_TABLE2_READINGS.into(),
            references: examples::PAPER_TABLE2_REFERENCES.into(),
            options: TextOptions::default(),
        },
        // The generator is only in the whole module (see tools.rs).
        #[cfg(feature = "tools")]
        "synthetic" => tools::synthetic_example()?,
        _ => return Ok(JsValue::NULL),
    };
    to_js(&ex)
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
