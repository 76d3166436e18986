//! The rest of the JS API, in the whole module (`www/pkg`) but not in the page's first
//! module (`www/pkg-core`, built without the `tools` feature): `calibrate` and
//! `datasetFromText` (the data set as an object), `verify`/`verifyText`, `correct`,
//! `simulate` and the `"synthetic"` example (the generator). The page loads the whole
//! module when one of these is first used.

use super::read::{is_absent, text_input_from_js, to_js, to_value};
use super::{text_report, Example};
use crate::apply::{correct as core_correct, correct_text, ReadingIn};
use crate::coefficient_set::CoefficientSet;
use crate::dataset::{Dataset, Settings, SurveyAccuracy};
use crate::input::units::AngleUnit;
use crate::input::{dataset_and_preview, Preview, ReadingKind, TextOptions};
use crate::json;
use crate::json::{json_fields, FromJson, Value};
use crate::problem::Problem;
use crate::report::calibrate as core_calibrate;
use crate::report::verify as core_verify;
use crate::synth::{generate, SynthParams};
use wasm_bindgen::prelude::*;

/// The problems met while reading the JS value, then the core's.
#[cfg_attr(ship, optimize(size))]
fn read_first(mut read: Vec<Problem>, mut core: Vec<Problem>) -> Vec<Problem> {
    read.append(&mut core);
    read
}

/// `calibrate(dataset) -> report`: fits every model and reports residuals per pose.
#[wasm_bindgen]
#[cfg_attr(ship, optimize(size))]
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
#[cfg_attr(ship, optimize(size))]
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

/// `verifyText(input, coefficients) -> { problems, preview, report }`: as
/// `calibrateText` with `verify`.
#[wasm_bindgen(js_name = verifyText)]
#[cfg_attr(ship, optimize(size))]
pub fn verify_text(input: JsValue, coefficients: JsValue) -> Result<JsValue, JsError> {
    let set = coefficient_set_from_js(&coefficients);
    text_report(&input, |dataset| match set {
        Ok(set) => core_verify(dataset, &set),
        Err(p) => crate::report::without_models(dataset, p),
    })
}

/// `verify(dataset, coefficients) -> report`: residuals of a given coefficient set, no
/// fitting. The report has one model (or none, with a problem, for a bad set).
#[wasm_bindgen]
#[cfg_attr(ship, optimize(size))]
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
    #[cfg_attr(ship, optimize(size))]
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
#[cfg_attr(ship, optimize(size))]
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
        // Malformed options are a problem, and the defaults are used (as in calibrateText).
        let mut read = Vec::new();
        let opts = if is_absent(&options) {
            CorrectOptions::default()
        } else {
            match to_value(&options, "options").and_then(|v| {
                CorrectOptions::from_json(&v)
                    .map_err(|e| Problem::new(format!("options: {e}")).input("options"))
            }) {
                Ok(o) => o,
                Err(p) => {
                    read.push(p);
                    CorrectOptions::default()
                }
            }
        };
        let mut out = correct_text(&set, &text, opts.reading_kind, opts.reading_unit);
        out.problems = read_first(read, out.problems);
        return to_js(&out);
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

/// Reads a dataset object pose by pose, so one malformed pose names itself and the
/// others still compute.
#[cfg_attr(ship, optimize(size))]
fn dataset_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Dataset {
    match to_value(value, "dataset") {
        Ok(v) => json::dataset_lenient(&v, problems),
        Err(p) => {
            problems.push(p);
            Dataset::default()
        }
    }
}

#[cfg_attr(ship, optimize(size))]
fn coefficient_set_from_js(value: &JsValue) -> Result<CoefficientSet, Problem> {
    let v = to_value(value, "coefficients")?;
    if !matches!(v, Value::Obj(_)) {
        return Err(
            Problem::new("coefficients must be a coefficient-set object").input("coefficients"),
        );
    }
    let set = CoefficientSet::from_json(&v).map_err(|e| {
        Problem::new(format!("not a valid coefficient set: {e}")).input("coefficients")
    })?;
    set.coefficients()
        .map_err(|e| Problem::new(e).input("coefficients"))?;
    Ok(set)
}

/// The `"synthetic"` example: the generator's default data set.
#[cfg_attr(ship, optimize(size))]
pub(super) fn synthetic_example() -> Result<Example, JsError> {
    let params = SynthParams::default();
    let data = generate(&params).map_err(|e| JsError::new(&e))?;
    Ok(Example {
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
    })
}

struct Simulated {
    data: Option<crate::synth::SynthData>,
    problems: Vec<Problem>,
}

json_fields!(Simulated { data, problems });

/// `simulate(params) -> { data, problems }`: the generator (see `synth`).
#[wasm_bindgen]
#[cfg_attr(ship, optimize(size))]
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
