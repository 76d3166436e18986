//! The rest of the JS API, in the whole module (`www/pkg`) but not in the page's first
//! module (`www/pkg-core`, built without the `tools` feature): `calibrate` and
//! `datasetFromText` (the data set as an object), `verify`/`verifyText`, `correct`,
//! `simulate` and the `"synthetic"` example (the generator). The page loads the whole
//! module when one of these is first used.

use super::convert::TextCache;
use super::convert::{
    argument, coefficient_set_from_js, from_js, is_absent, json_value, member, strip_field,
    text_input_from_js, to_js,
};
use super::workbench::Workbench;
use super::Example;
use crate::apply::{correct as core_correct, correct_text, ReadingIn};
use crate::dataset::{Dataset, PoseInput, Settings, SurveyAccuracy};
use crate::input::{dataset_and_preview, Preview, TextOptions};
use crate::message;
use crate::problem::{Input, Problem};
use crate::readings::ReadingKind;
use crate::report::calibrate as core_calibrate;
use crate::report::verify as core_verify;
use crate::synth::{generate, SynthParams};
use crate::text::units::AngleUnit;
use js_sys::Array;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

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

#[derive(Serialize)]
struct ParsedText {
    dataset: Dataset,
    problems: Vec<Problem>,
    preview: Option<Preview>,
}

/// `datasetFromText({ points, readings, references, options }) -> { dataset, problems }`.
#[wasm_bindgen(js_name = datasetFromText)]
pub fn dataset_from_text_js(input: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let text = text_input_from_js(&input, &mut problems, &mut TextCache::default());
    let (dataset, mut more, preview) = dataset_and_preview(&text);
    problems.append(&mut more);
    to_js(&ParsedText {
        dataset,
        problems,
        preview: Some(preview),
    })
}

/// `calibrateText({ points, readings, references, options }) -> { problems, preview,
/// report }`: `datasetFromText` and `calibrate` in one call, without handing the data set
/// to JS and back (the report's own `problems` are the calibration's, `problems` the
/// parser's). The page uses a [`Workbench`], which keeps the texts between calls.
#[wasm_bindgen(js_name = calibrateText)]
pub fn calibrate_text(input: JsValue) -> Result<JsValue, JsError> {
    let mut bench = Workbench::new();
    bench.compute(&input, |dataset, opts| {
        crate::report::calibrate_read_as(dataset, opts.reading_kind, opts.reading_unit)
    });
    bench.report()
}

/// `verifyText(input, coefficients) -> { problems, preview, report }`: as
/// `calibrateText` with `verify`.
#[wasm_bindgen(js_name = verifyText)]
pub fn verify_text(input: JsValue, coefficients: JsValue) -> Result<JsValue, JsError> {
    let set = coefficient_set_from_js(&coefficients);
    let input = super::convert::read_as_set(&input, &set);
    let mut bench = Workbench::new();
    bench.compute_verify(&input, set);
    bench.report()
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

#[derive(Default, Deserialize)]
#[serde(default)]
struct CorrectOptions {
    /// Absent: as the coefficient set says.
    reading_kind: Option<ReadingKind>,
    /// Absent: as the coefficient set says.
    reading_unit: Option<AngleUnit>,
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
        // Malformed options are a problem, and the defaults are used (as in calibrateText).
        let mut read = Vec::new();
        let opts = if is_absent(&options) {
            CorrectOptions::default()
        } else {
            match argument::<CorrectOptions>(&options, Input::Options) {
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
    match json_value(&readings, Input::Readings) {
        Ok(items) if Array::is_array(&items) => {
            for (i, item) in Array::from(&items).iter().enumerate() {
                match from_js::<ReadingIn>(&item) {
                    Ok(r) => list.push(r),
                    Err(e) => crate::problem::push_bounded(
                        &mut problems,
                        Problem::new(message!(
                            "reading_malformed",
                            "reading {index} is malformed: {detail}",
                            index = i + 1,
                            detail = e
                        ))
                        .input(Input::Readings),
                    ),
                }
            }
        }
        Ok(_) => problems.push(
            Problem::new(message!(
                "readings_not_array",
                "readings must be an array or a text"
            ))
            .input(Input::Readings),
        ),
        Err(p) => problems.push(p),
    }
    let mut out = core_correct(&set, &list);
    out.problems = read_first(problems, out.problems);
    to_js(&out)
}

/// Reads a dataset object pose by pose, so one malformed pose names itself and the
/// others still compute; a malformed setting is named and left at its default.
fn dataset_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Dataset {
    let mut dataset = Dataset::default();
    let value = match json_value(value, Input::Dataset) {
        Ok(v) => v,
        Err(p) => {
            problems.push(p);
            return dataset;
        }
    };
    let value = &value;
    if !value.is_object() || Array::is_array(value) {
        problems.push(
            Problem::new(message!(
                "dataset_not_object",
                "dataset must be an object with a 'poses' array"
            ))
            .input(Input::Dataset),
        );
        return dataset;
    }
    let poses = member(value, "poses");
    if Array::is_array(&poses) {
        for (i, item) in Array::from(&poses).iter().enumerate() {
            // A pose that is not an object is said without serde's path (cheap for a
            // million of them), and the list of problems stays bounded.
            let parsed = if item.is_object() && !Array::is_array(&item) {
                from_js::<PoseInput>(&item)
            } else {
                Err("expected an object".to_string())
            };
            match parsed {
                Ok(p) => dataset.poses.push(p),
                Err(e) => {
                    let id = member(&item, "id");
                    let name = id
                        .as_string()
                        .or_else(|| id.as_f64().map(crate::format::num))
                        .unwrap_or_else(|| format!("#{}", i + 1));
                    crate::problem::push_bounded(
                        problems,
                        Problem::at_pose(
                            &name,
                            message!(
                                "pose_malformed",
                                "pose {index} is malformed: {detail}",
                                index = i + 1,
                                detail = e
                            ),
                        )
                        .input(Input::Dataset),
                    );
                }
            }
        }
    } else {
        problems.push(
            Problem::new(message!(
                "poses_not_array",
                "dataset.poses must be an array"
            ))
            .input(Input::Dataset)
            .field("poses"),
        );
    }
    dataset.settings = settings_from_js(value, problems);
    dataset
}

/// The settings members of `obj`, each read on its own, driven by the type: every member
/// but the poses is read alone as a [`Settings`] (each field has its default), so one that
/// fits its field is kept and one that does not is named and left at its default. No
/// list of fields is kept by hand: a field added to `Settings` is read as it stands.
fn settings_from_js(obj: &JsValue, problems: &mut Vec<Problem>) -> Settings {
    let good = js_sys::Object::new();
    if !obj.is_object() {
        return Settings::default();
    }
    for key in js_sys::Object::keys(&js_sys::Object::from(obj.clone())).iter() {
        let Some(name) = key.as_string() else {
            continue;
        };
        // The poses are read above, each on its own.
        if name == "poses" {
            continue;
        }
        let v = member(obj, &name);
        if is_absent(&v) {
            continue;
        }
        let alone = js_sys::Object::new();
        let _ = js_sys::Reflect::set(&alone, &key, &v);
        match from_js::<Settings>(&alone) {
            Ok(_) => {
                let _ = js_sys::Reflect::set(&good, &key, &v);
            }
            Err(e) => problems.push(
                Problem::new(message!(
                    "setting_malformed",
                    "{field} is malformed ({detail}); the default is used",
                    field = name.chars().take(40).collect::<String>(),
                    detail = strip_field(&e, &name)
                ))
                .input(Input::Dataset)
                .field(name.chars().take(40).collect::<String>()),
            ),
        }
    }
    // Each member read alone, so together they read (the fields are independent).
    from_js::<Settings>(&good).unwrap_or_default()
}

/// The `"synthetic"` example: the generator's default data set.
pub(super) fn synthetic_example() -> Result<Example, JsError> {
    let params = SynthParams::default();
    let data = generate(&params).map_err(|e| JsError::new(&e.message))?;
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

#[derive(Serialize)]
struct Simulated {
    data: Option<crate::synth::SynthData>,
    problems: Vec<Problem>,
}

/// `simulate(params) -> { data, problems }`: the generator (see `synth`).
#[wasm_bindgen]
pub fn simulate(params: JsValue) -> Result<JsValue, JsError> {
    let parsed = if is_absent(&params) {
        Ok(SynthParams::default())
    } else {
        json_value(&params, Input::Simulator)
            .map_err(|p| p.text())
            .and_then(|v| {
                from_js::<SynthParams>(&v).map_err(|detail| {
                    message!(
                        "argument_malformed",
                        "{what}: {detail}",
                        what = "simulator",
                        detail
                    )
                })
            })
    };
    let out = match parsed.and_then(|p| generate(&p)) {
        Ok(d) => Simulated {
            data: Some(d),
            problems: Vec::new(),
        },
        Err(e) => Simulated {
            data: None,
            problems: vec![Problem::new(e).input(Input::Simulator)],
        },
    };
    to_js(&out)
}
