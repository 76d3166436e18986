//! `Workbench`: the page's handle on the core. It holds the texts and the data set last
//! read and the last report, so that a settings edit does not copy or parse megabytes
//! again, and hands the report over in parts: `update` gives everything but the per-pose
//! lists, `poses(start, end)` the pose records a table shows, `column(what, model)` one
//! per-pose number as a `Float64Array` (what a plot needs of every pose), `report()` the
//! whole report as `calibrateText` gives it.

use super::convert::{text_input_from_js, to_js, TextCache};
use crate::dataset::{Dataset, Settings};
use crate::input::{dataset_and_preview, Preview, TextInput, TextOptions};
use crate::problem::Problem;
use crate::report::{ModelReport, PoseReport, Report, RollPitch};
use js_sys::Float64Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The texts last parsed and what came of them (the settings are not used by the parser,
/// so an edit of a setting reuses this).
struct Parsed {
    key: TextInput,
    dataset: Dataset,
    problems: Vec<Problem>,
    preview: Preview,
}

/// What `update` and `report()` return: the parser's problems (the report's own are the
/// calibration's), the preview of what was read, and the report.
#[derive(Serialize, tsify::Tsify)]
pub(super) struct TextReport<'a> {
    pub problems: &'a [Problem],
    pub preview: &'a Preview,
    pub report: &'a Report,
}

/// The page's state in the core: `new Workbench()`, then `update(input)` on every edit.
#[wasm_bindgen]
#[derive(Default)]
pub struct Workbench {
    texts: TextCache,
    parsed: Option<Parsed>,
    /// The last update's problems from reading the input and the texts.
    problems: Vec<Problem>,
    report: Option<Report>,
}

#[wasm_bindgen]
impl Workbench {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Workbench {
        Workbench::default()
    }

    /// `update({ points, readings, references, options }) -> { problems, preview, report }`:
    /// reads the texts (not again when only the options' settings changed) and fits every
    /// model. In the result `report.poses` and each model's `corrected`, `residuals` and
    /// `loo_residuals` are empty; `report.pose_count` says how many poses there are, and
    /// `poses` / `column` give them.
    #[wasm_bindgen(unchecked_return_type = "TextReport")]
    pub fn update(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "TextInput")] input: JsValue,
    ) -> Result<JsValue, JsError> {
        self.run(&input, |dataset, opts| {
            crate::report::calibrate_read_as(dataset, opts.reading_kind, opts.reading_unit)
        })
    }

    /// The whole last report as `calibrateText` gives it (every pose; `null` before the
    /// first update).
    #[wasm_bindgen(unchecked_return_type = "TextReport | null")]
    pub fn report(&self) -> Result<JsValue, JsError> {
        match (&self.report, &self.parsed) {
            (Some(report), Some(parsed)) => to_js(&TextReport {
                problems: &self.problems,
                preview: &parsed.preview,
                report,
            }),
            _ => Ok(JsValue::NULL),
        }
    }

    /// The pose records `start` (inclusive) to `end` (exclusive) of the last report, as
    /// in `report.poses`; indices past the end are left out.
    #[wasm_bindgen(unchecked_return_type = "PoseReport[]")]
    pub fn poses(&self, start: usize, end: usize) -> Result<JsValue, JsError> {
        let poses = self.report.as_ref().map_or(&[][..], |r| &r.poses[..]);
        let end = end.min(poses.len());
        to_js(&poses[start.min(end)..end])
    }

    /// One number per pose of the last report, NaN where a pose has none. Without `model`:
    /// `reading_roll_deg`, `reading_pitch_deg`, `reference_roll_deg`, `reference_pitch_deg`,
    /// `reference_azimuth_deg`, `used` (1 or 0). With a model id (`"M2"`): `corrected_*`,
    /// `residual_*`, `loo_residual_*` with `*` = `roll_deg` or `pitch_deg`. `undefined` for
    /// another name or a model not in the report.
    pub fn column(
        &self,
        #[wasm_bindgen(unchecked_param_type = "PoseColumn | ModelColumn")] what: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "ModelId")] model: JsValue,
    ) -> Option<Float64Array> {
        // Names are short: anything else (a number, a long string) has no column.
        let short = |v: &JsValue| {
            v.dyn_ref::<js_sys::JsString>()
                .filter(|s| s.length() <= 64)
                .map(String::from)
        };
        let what = short(&what)?;
        let what = what.as_str();
        let model = if model.is_undefined() || model.is_null() {
            None
        } else {
            Some(short(&model)?)
        };
        let report = self.report.as_ref()?;
        let values: Vec<f64> = match model {
            None => pose_column(&report.poses, what)?,
            Some(id) => {
                let m = report.models.iter().find(|m| m.id.as_str() == id)?;
                model_column(m, what)?
            }
        };
        Some(Float64Array::from(&values[..]))
    }
}

#[cfg(feature = "tools")]
#[wasm_bindgen]
impl Workbench {
    /// `verify(input, coefficients) -> { problems, preview, report }`: as `update` with the
    /// residuals of the given coefficient set instead of a fit. The readings are read as
    /// the set says (version 3) where `options` leaves out `reading_kind` or
    /// `reading_unit`; a kind or unit that contradicts the set's gives no model and a
    /// problem naming both.
    #[wasm_bindgen(unchecked_return_type = "TextReport")]
    pub fn verify(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "TextInput")] input: JsValue,
        coefficients: JsValue,
    ) -> Result<JsValue, JsError> {
        let set = super::convert::coefficient_set_from_js(&coefficients);
        let input = super::convert::read_as_set(&input, &set);
        self.run_as_set(&input, set)
    }
}

impl Workbench {
    /// Reads the input, makes the report with `make`, keeps both, and returns the summary.
    fn run(
        &mut self,
        input: &JsValue,
        make: impl FnOnce(&Dataset, &TextOptions) -> Report,
    ) -> Result<JsValue, JsError> {
        self.compute(input, make);
        self.summary()
    }

    /// [`Workbench::run`] verifying `set`.
    #[cfg(feature = "tools")]
    fn run_as_set(
        &mut self,
        input: &JsValue,
        set: Result<crate::files::coefficient_set::CoefficientSet, Problem>,
    ) -> Result<JsValue, JsError> {
        self.compute_verify(input, set);
        self.summary()
    }

    /// Reads the input and verifies `set` against it (both kept).
    #[cfg(feature = "tools")]
    pub(super) fn compute_verify(
        &mut self,
        input: &JsValue,
        set: Result<crate::files::coefficient_set::CoefficientSet, Problem>,
    ) {
        self.compute(input, |dataset, opts| match set {
            Ok(set) => crate::report::verify_read_as(
                dataset,
                &set,
                Some(opts.reading_kind),
                Some(opts.reading_unit),
            ),
            Err(p) => crate::report::without_models(dataset, p),
        })
    }

    /// Reads the input and makes the report with `make` (both kept).
    pub(super) fn compute(
        &mut self,
        input: &JsValue,
        make: impl FnOnce(&Dataset, &TextOptions) -> Report,
    ) {
        let mut problems = Vec::new();
        let text = text_input_from_js(input, &mut problems, &mut self.texts);
        let dataset = self.parse(text);
        let parsed = self.parsed.as_ref();
        problems.extend(parsed.iter().flat_map(|p| p.problems.iter().cloned()));
        self.problems = problems;
        let opts = self
            .parsed
            .as_ref()
            .map(|p| p.key.options.clone())
            .unwrap_or_default();
        self.report = Some(make(&dataset, &opts));
    }

    /// The last report converted without its per-pose lists (kept for `poses` and
    /// `column`).
    fn summary(&mut self) -> Result<JsValue, JsError> {
        let (Some(report), Some(parsed)) = (self.report.as_mut(), &self.parsed) else {
            return Ok(JsValue::NULL);
        };
        let poses = std::mem::take(&mut report.poses);
        let columns: Vec<_> = report.models.iter_mut().map(take_columns).collect();
        let out = to_js(&TextReport {
            problems: &self.problems,
            preview: &parsed.preview,
            report,
        });
        report.poses = poses;
        for (m, cols) in report.models.iter_mut().zip(columns) {
            [m.corrected, m.residuals, m.loo_residuals] = cols;
        }
        out
    }

    /// The data set of `text` with its settings: parsed again only when anything but the
    /// settings changed.
    fn parse(&mut self, text: TextInput) -> Dataset {
        let settings = text.options.settings.clone();
        let mut key = text;
        key.options.settings = Settings::default();
        let parsed = match self.parsed.take() {
            Some(p) if p.key == key => p,
            _ => {
                let (dataset, problems, preview) = dataset_and_preview(&key);
                Parsed {
                    key,
                    dataset,
                    problems,
                    preview,
                }
            }
        };
        let mut dataset = parsed.dataset.clone();
        dataset.settings = settings;
        self.parsed = Some(parsed);
        dataset
    }
}

fn take_columns(m: &mut ModelReport) -> [Vec<Option<RollPitch>>; 3] {
    [
        std::mem::take(&mut m.corrected),
        std::mem::take(&mut m.residuals),
        std::mem::take(&mut m.loo_residuals),
    ]
}

fn nan_or(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

/// The names `column` knows, as `pose_column` and `model_column` match them
/// (tests/wasm_workbench.rs calls each in the module, tests/types/calls.js type-checks each).
#[wasm_bindgen(typescript_custom_section)]
const COLUMN_NAMES: &str = r#"
/** What `Workbench.column(what)` gives per pose without a model. */
export type PoseColumn = "reading_roll_deg" | "reading_pitch_deg" | "reference_roll_deg" | "reference_pitch_deg" | "reference_azimuth_deg" | "used";
/** What `Workbench.column(what, model)` gives per pose of a model. */
export type ModelColumn = `${"corrected" | "residual" | "loo_residual"}_${"roll_deg" | "pitch_deg"}`;
"#;

fn pose_column(poses: &[PoseReport], what: &str) -> Option<Vec<f64>> {
    let f: fn(&PoseReport) -> f64 = match what {
        "reading_roll_deg" => |p| nan_or(p.reading.map(|r| r.roll_deg)),
        "reading_pitch_deg" => |p| nan_or(p.reading.map(|r| r.pitch_deg)),
        "reference_roll_deg" => |p| nan_or(p.reference.map(|r| r.roll_deg)),
        "reference_pitch_deg" => |p| nan_or(p.reference.map(|r| r.pitch_deg)),
        "reference_azimuth_deg" => |p| nan_or(p.reference.and_then(|r| r.azimuth_deg)),
        "used" => |p| if p.used { 1.0 } else { 0.0 },
        _ => return None,
    };
    Some(poses.iter().map(f).collect())
}

fn model_column(m: &ModelReport, what: &str) -> Option<Vec<f64>> {
    let (list, angle) = what
        .strip_suffix("_roll_deg")
        .map(|k| (k, true))
        .or_else(|| what.strip_suffix("_pitch_deg").map(|k| (k, false)))?;
    let list = match list {
        "corrected" => &m.corrected,
        "residual" => &m.residuals,
        "loo_residual" => &m.loo_residuals,
        _ => return None,
    };
    let pick = |p: &RollPitch| if angle { p.roll_deg } else { p.pitch_deg };
    Some(list.iter().map(|p| nan_or(p.as_ref().map(pick))).collect())
}
