//! The JS API (wasm32 only): a thin shell that converts between JS objects and the core
//! types. Bad data comes back as `problems` inside the returned object; nothing here
//! panics or throws on user input. See the README's "JS API" for the shapes.

use crate::apply::{correct as core_correct, correct_text, ReadingIn};
use crate::dataset::{Dataset, Settings, SurveyAccuracy};
use crate::examples;
use crate::input::units::AngleUnit;
use crate::input::{dataset_and_preview, Preview, ReadingKind, TextOptions};
use crate::json::{json_fields, FromJson, Value};
use crate::problem::Problem;
use crate::report::calibrate as core_calibrate;
use crate::report::verify as core_verify;
use crate::share::{validate_state, ShareState};
use crate::synth::{generate, SynthParams};
use wasm_bindgen::prelude::*;

/// `benchCalibrate`, only in the benchmark's build (`--features bench`): not shipped.
#[cfg(feature = "bench")]
mod bench;
mod cache;
mod read;

#[cfg(feature = "bench")]
pub use bench::bench_calibrate;
use cache::parsed_text;
use read::{
    coefficient_set_from_js, dataset_from_js, is_absent, text_input_from_js, to_js, to_js_with,
    to_value,
};

/// The problems met while reading the JS value, then the core's.
fn read_first(mut read: Vec<Problem>, mut core: Vec<Problem>) -> Vec<Problem> {
    read.append(&mut core);
    read
}

/// `calibrate(dataset) -> report`: fits every model and reports residuals per pose.
#[wasm_bindgen]
pub fn calibrate(dataset: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let ds = dataset_from_js(&dataset, &mut problems);
    let mut report = core_calibrate(&ds);
    report.problems = read_first(problems, report.problems);
    to_js(&report)
}

struct ParsedText {
    dataset: Dataset,
    problems: Vec<Problem>,
    preview: Option<Preview>,
}

json_fields!(ParsedText {
    dataset,
    problems,
    preview
});

/// `datasetFromText({ points, readings, references, options }) -> { dataset, problems }`.
#[wasm_bindgen(js_name = datasetFromText)]
pub fn dataset_from_text_js(input: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let text = text_input_from_js(&input, &mut problems);
    let (dataset, mut more, preview) = dataset_and_preview(&text);
    problems.append(&mut more);
    to_js(&ParsedText {
        dataset,
        problems,
        preview: Some(preview),
    })
}

struct TextReport {
    problems: Vec<Problem>,
    preview: Preview,
    report: crate::report::Report,
}

json_fields!(TextReport {
    problems,
    preview,
    report
});

/// `calibrateText({ points, readings, references, options, layout? }) -> { problems,
/// preview, report }` (with `layout: "columns"` each model's `corrected`, `residuals`
/// and `loo_residuals` come as `{ roll_deg, pitch_deg }` Float64Arrays, NaN for none):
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
    let report = make(&dataset);
    to_js_with(
        &TextReport {
            problems,
            preview,
            report,
        },
        read::wants_columns(input),
    )
}

/// `verifyText(input, coefficients) -> { problems, preview, report }`: as
/// `calibrateText` with `verify`.
#[wasm_bindgen(js_name = verifyText)]
pub fn verify_text(input: JsValue, coefficients: JsValue) -> Result<JsValue, JsError> {
    let set = coefficient_set_from_js(&coefficients);
    text_report(&input, |dataset| match set {
        Ok(set) => core_verify(dataset, &set),
        Err(p) => crate::report::without_models(dataset, p),
    })
}

struct Example {
    name: &'static str,
    label: &'static str,
    points: String,
    readings: String,
    references: String,
    options: TextOptions,
}

json_fields!(Example {
    name,
    label,
    points,
    readings,
    references,
    options
});

/// `example(name)`: the embedded examples as pasteable texts; names `"paper-table2"`
/// and `"synthetic"`. Unknown names give `null`.
#[wasm_bindgen]
pub fn example(name: &str) -> Result<JsValue, JsError> {
    let ex = match name {
        "paper-table2" => Example {
            name: "paper-table2",
            label: "The paper's Table 2 (reference angles and readings as printed)",
            points: String::new(),
            readings: examples::PAPER_TABLE2_READINGS.into(),
            references: examples::PAPER_TABLE2_REFERENCES.into(),
            options: TextOptions::default(),
        },
        "synthetic" => {
            let params = SynthParams::default();
            let data = generate(&params).map_err(|e| JsError::new(&e))?;
            Example {
                name: "synthetic",
                label: "Synthetic reflector data made by the built-in generator (not measured)",
                points: data.points_text,
                readings: data.readings_text,
                references: String::new(),
                options: TextOptions {
                    reading_kind: if params.raw_tilts {
                        ReadingKind::Tilts
                    } else {
                        ReadingKind::Angles
                    },
                    settings: Settings {
                        survey: Some(SurveyAccuracy {
                            point_sigma_mm: Some(params.point_sigma_mm),
                            ..SurveyAccuracy::default()
                        }),
                        inclinometer_sigma_deg: Some(params.reading_sigma_deg),
                        ..Settings::default()
                    },
                    ..TextOptions::default()
                },
            }
        }
        _ => return Ok(JsValue::NULL),
    };
    to_js(&ex)
}

struct Simulated {
    data: Option<crate::synth::SynthData>,
    problems: Vec<Problem>,
}

json_fields!(Simulated { data, problems });

/// `simulate(params) -> { data, problems }`: the generator (see `synth`).
#[wasm_bindgen]
pub fn simulate(params: JsValue) -> Result<JsValue, JsError> {
    let parsed = if is_absent(&params) {
        Ok(SynthParams::default())
    } else {
        to_value(&params, "simulator")
            .map_err(|p| p.message)
            .and_then(|v| SynthParams::from_json(&v))
    };
    let out = match parsed.and_then(|p| generate(&p)) {
        Ok(d) => Simulated {
            data: Some(d),
            problems: Vec::new(),
        },
        Err(e) => Simulated {
            data: None,
            problems: vec![Problem::new(e).input("simulator")],
        },
    };
    to_js(&out)
}

/// `verify(dataset, coefficients) -> report`: residuals of a given coefficient set, no
/// fitting. The report has one model (or none, with a problem, for a bad set).
#[wasm_bindgen]
pub fn verify(dataset: JsValue, coefficients: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let ds = dataset_from_js(&dataset, &mut problems);
    let mut report = match coefficient_set_from_js(&coefficients) {
        Ok(set) => core_verify(&ds, &set),
        Err(p) => crate::report::without_models(&ds, p),
    };
    report.problems = read_first(problems, report.problems);
    to_js(&report)
}

#[derive(Default)]
struct CorrectOptions {
    reading_kind: ReadingKind,
    reading_unit: AngleUnit,
}

impl FromJson for CorrectOptions {
    fn from_json(v: &Value) -> Result<Self, String> {
        let o = crate::json::Obj::new(v)?;
        Ok(CorrectOptions {
            reading_kind: o.or("reading_kind", ReadingKind::Angles)?,
            reading_unit: o.or("reading_unit", AngleUnit::Deg)?,
        })
    }
}

/// `correct(coefficients, readings, options?) -> { model, corrected, problems }`:
/// `readings` is an array of `{ id?, roll_deg, pitch_deg }` / `{ id?, tilt_x_deg,
/// tilt_y_deg }`, or a pasted text (`id v1 v2` per line) read with
/// `options = { reading_kind, reading_unit }`.
#[wasm_bindgen]
pub fn correct(
    coefficients: JsValue,
    readings: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let set = match coefficient_set_from_js(&coefficients) {
        Ok(s) => s,
        Err(p) => {
            return to_js(&crate::apply::Corrected {
                model: None,
                corrected: Vec::new(),
                problems: vec![p],
            })
        }
    };
    if let Some(text) = readings.as_string() {
        let opts: CorrectOptions = if is_absent(&options) {
            CorrectOptions::default()
        } else {
            to_value(&options, "options")
                .ok()
                .and_then(|v| CorrectOptions::from_json(&v).ok())
                .unwrap_or_default()
        };
        return to_js(&correct_text(
            &set,
            &text,
            opts.reading_kind,
            opts.reading_unit,
        ));
    }
    let mut problems = Vec::new();
    let mut list = Vec::new();
    match to_value(&readings, "readings") {
        Ok(Value::Arr(items)) => {
            for (i, item) in items.iter().enumerate() {
                match ReadingIn::from_json(item) {
                    Ok(r) => list.push(r),
                    Err(e) => problems.push(
                        Problem::new(format!("reading {} is malformed: {e}", i + 1))
                            .input("readings"),
                    ),
                }
            }
        }
        Ok(_) => {
            problems.push(Problem::new("readings must be an array or a text").input("readings"))
        }
        Err(p) => problems.push(p),
    }
    let mut out = core_correct(&set, &list);
    out.problems = read_first(problems, out.problems);
    to_js(&out)
}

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

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
