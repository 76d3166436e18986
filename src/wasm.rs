//! The JS API (wasm32 only): a thin shell that converts between JS objects and the core
//! types. Bad data comes back as `problems` inside the returned object; nothing here
//! panics or throws on user input. See the README's "JS API" for the shapes.

use crate::dataset::{Dataset, PoseInput, Settings, SurveyAccuracy, SETTINGS_FIELDS};
use crate::examples;
use crate::input::{dataset_from_text, ReadingKind, TextInput, TextOptions};
use crate::problem::Problem;
use crate::report::calibrate as core_calibrate;
use crate::synth::{generate, SynthParams};
use js_sys::{Array, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

fn is_absent(v: &JsValue) -> bool {
    v.is_undefined() || v.is_null()
}

/// Reads a dataset object pose by pose, so one malformed pose names itself and the
/// others still compute.
fn dataset_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Dataset {
    let mut dataset = Dataset::default();
    if !value.is_object() {
        problems
            .push(Problem::new("dataset must be an object with a 'poses' array").input("dataset"));
        return dataset;
    }
    let poses = get(value, "poses");
    if !Array::is_array(&poses) {
        problems.push(
            Problem::new("dataset.poses must be an array")
                .input("dataset")
                .field("poses"),
        );
    } else {
        for (i, item) in Array::from(&poses).iter().enumerate() {
            match serde_wasm_bindgen::from_value::<PoseInput>(item.clone()) {
                Ok(p) => dataset.poses.push(p),
                Err(e) => {
                    let id = get(&item, "id");
                    let name = id
                        .as_string()
                        .or_else(|| id.as_f64().map(|n| n.to_string()))
                        .unwrap_or_else(|| format!("#{}", i + 1));
                    problems.push(
                        Problem::at_pose(&name, format!("pose {} is malformed: {e}", i + 1))
                            .input("dataset"),
                    );
                }
            }
        }
    }
    dataset.settings = settings_from_js(value, problems);
    dataset
}

/// Reads the data-set settings; a malformed field is named and left at its default.
fn settings_from_js(value: &JsValue, problems: &mut Vec<Problem>) -> Settings {
    if let Ok(s) = serde_wasm_bindgen::from_value::<Settings>(value.clone()) {
        return s;
    }
    let merged = js_sys::Object::new();
    for key in SETTINGS_FIELDS {
        let v = get(value, key);
        if is_absent(&v) {
            continue;
        }
        let single = js_sys::Object::new();
        let _ = Reflect::set(&single, &JsValue::from_str(key), &v);
        match serde_wasm_bindgen::from_value::<Settings>(single.into()) {
            Ok(_) => {
                let _ = Reflect::set(&merged, &JsValue::from_str(key), &v);
            }
            Err(e) => problems.push(
                Problem::new(format!("{key} is malformed ({e}); the default is used"))
                    .input("dataset")
                    .field(key),
            ),
        }
    }
    serde_wasm_bindgen::from_value::<Settings>(merged.into()).unwrap_or_default()
}

/// `calibrate(dataset) -> report`: fits every model and reports residuals per pose.
#[wasm_bindgen]
pub fn calibrate(dataset: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let ds = dataset_from_js(&dataset, &mut problems);
    let mut report = core_calibrate(&ds);
    problems.append(&mut report.problems);
    report.problems = problems;
    to_js(&report)
}

#[derive(Serialize)]
struct ParsedText {
    dataset: Dataset,
    problems: Vec<Problem>,
}

/// `datasetFromText({ points, readings, references, options }) -> { dataset, problems }`.
#[wasm_bindgen(js_name = datasetFromText)]
pub fn dataset_from_text_js(input: JsValue) -> Result<JsValue, JsError> {
    let mut problems = Vec::new();
    let mut text = TextInput::default();
    if !input.is_object() {
        problems.push(Problem::new(
            "input must be an object { points, readings, references, options }",
        ));
    } else {
        for (key, slot) in [
            ("points", &mut text.points),
            ("readings", &mut text.readings),
            ("references", &mut text.references),
        ] {
            let v = get(&input, key);
            match v.as_string() {
                Some(s) => *slot = s,
                None if is_absent(&v) => {}
                None => problems.push(Problem::new(format!("{key} must be a string")).input(key)),
            }
        }
        let opts = get(&input, "options");
        if !is_absent(&opts) {
            match serde_wasm_bindgen::from_value::<TextOptions>(opts) {
                Ok(o) => text.options = o,
                Err(e) => problems.push(Problem::new(format!("options: {e}")).input("options")),
            }
        }
    }
    let (dataset, mut more) = dataset_from_text(&text);
    problems.append(&mut more);
    to_js(&ParsedText { dataset, problems })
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
        serde_wasm_bindgen::from_value::<SynthParams>(params).map_err(|e| e.to_string())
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

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
