//! `plan(params)`: the planner (`src/plan`) for scripts, in the whole module.

use super::convert::{argument, is_absent, to_js};
use crate::angles::RollPitch;
use crate::dataset::SurveyAccuracy;
use crate::message::Message;
use crate::plan::{poses_needed, predict_m2, suggested_tilts, PlanInput};
use crate::problem::{Input, Problem};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

/// The reflector rectangle a, b, c (d): width along a–b, height along a–c, metres.
#[derive(Debug, Clone, Deserialize, tsify::Tsify)]
#[serde(default)]
pub struct PlanTarget {
    pub width_m: f64,
    pub height_m: f64,
}

impl Default for PlanTarget {
    fn default() -> Self {
        PlanTarget {
            width_m: 0.4,
            height_m: 0.3,
        }
    }
}

/// `plan`'s parameters; every member is optional.
#[derive(Debug, Clone, Deserialize, tsify::Tsify)]
#[serde(default)]
pub struct PlanParams {
    /// Tolerance on a corrected reading, degrees, > 0; default 0.02.
    pub tolerance_deg: f64,
    /// Poses planned, ≥ 3; `null` (the default): as many as the tolerance needs (12 when
    /// no number can show it).
    pub poses: Option<usize>,
    /// Half-range of the tilts, degrees per angle; default ±5°.
    pub tilt_range_deg: RollPitch,
    /// The planned tilts themselves (instead of the suggested spread over the range).
    pub tilts_deg: Option<Vec<RollPitch>>,
    /// Readings averaged per pose, ≥ 1; default 1.
    pub readings_per_pose: usize,
    pub target: PlanTarget,
    /// The survey's precision per point, as the data set's `survey` setting.
    pub survey: SurveyAccuracy,
    /// σ of one inclinometer reading, degrees; default 0.005 (the report's default).
    pub inclinometer_sigma_deg: f64,
}

impl Default for PlanParams {
    fn default() -> Self {
        PlanParams {
            tolerance_deg: 0.02,
            poses: None,
            tilt_range_deg: RollPitch::new(5.0, 5.0),
            tilts_deg: None,
            readings_per_pose: 1,
            target: PlanTarget::default(),
            survey: SurveyAccuracy::default(),
            inclinometer_sigma_deg: 0.005,
        }
    }
}

/// What `plan` returns (the model planned is M2).
#[derive(Debug, Clone, Default, Serialize, tsify::Tsify)]
pub struct PlanResult {
    pub model: &'static str,
    /// Poses the prediction is for.
    pub poses: usize,
    /// Their tilts, degrees.
    pub tilts_deg: Vec<RollPitch>,
    /// 95 % error of one corrected new reading, degrees (`null` with a problem).
    pub predicted_95_deg: Option<RollPitch>,
    /// Median σ of the reference per pose, degrees.
    pub reference_sigma_deg: Option<RollPitch>,
    /// Standard errors of k₁, k₂ and of b₁, b₂ (degrees).
    pub se_k: Option<RollPitch>,
    pub se_b_deg: Option<RollPitch>,
    /// The fewest poses, spread over the range, that show the tolerance; `null` with
    /// `poses_needed_reason` when no number up to 10,000 can.
    pub poses_needed: Option<usize>,
    pub poses_needed_reason: Option<Message>,
    pub problems: Vec<Problem>,
}

/// `plan(params) -> { model, poses, tilts_deg, predicted_95_deg, reference_sigma_deg,
/// se_k, se_b_deg, poses_needed, poses_needed_reason, problems }`: what a calibration
/// of M2 would show before the target is tilted (docs/method.md).
#[wasm_bindgen(unchecked_return_type = "PlanResult")]
pub fn plan(
    #[wasm_bindgen(unchecked_param_type = "PlanParams | undefined")] params: JsValue,
) -> Result<JsValue, JsError> {
    let p = if is_absent(&params) {
        PlanParams::default()
    } else {
        match argument::<PlanParams>(&params, Input::Plan) {
            Ok(p) => p,
            Err(problem) => {
                return to_js(&PlanResult {
                    model: "M2",
                    problems: vec![problem],
                    ..PlanResult::default()
                })
            }
        }
    };
    to_js(&plan_of(&p))
}

fn plan_of(p: &PlanParams) -> PlanResult {
    let base = PlanInput {
        tilts_deg: Vec::new(),
        use_range_deg: p.tilt_range_deg,
        half_width_m: p.target.width_m / 2.0,
        half_height_m: p.target.height_m / 2.0,
        survey: p.survey,
        inclinometer_sigma_deg: p.inclinometer_sigma_deg,
        readings_per_pose: p.readings_per_pose,
    };
    let mut out = PlanResult {
        model: "M2",
        ..PlanResult::default()
    };
    let problem = |m: Message| Problem::new(m).input(Input::Plan);
    match poses_needed(&base, p.tilt_range_deg, p.tolerance_deg, 10_000) {
        Ok(n) => out.poses_needed = Some(n),
        Err(why) => out.poses_needed_reason = Some(why),
    }
    let tilts = match (&p.tilts_deg, p.poses) {
        (Some(t), _) if t.len() <= 10_000 => t.clone(),
        (None, Some(n)) if n <= 10_000 => suggested_tilts(n, p.tilt_range_deg),
        _ if p.tilts_deg.is_some() || p.poses.is_some() => {
            out.problems.push(problem(crate::message!(
                "plan_too_many",
                "at most 10000 poses can be planned"
            )));
            return out;
        }
        _ => suggested_tilts(out.poses_needed.unwrap_or(12), p.tilt_range_deg),
    };
    out.poses = tilts.len();
    out.tilts_deg = tilts.clone();
    match predict_m2(&PlanInput {
        tilts_deg: tilts,
        ..base
    }) {
        Ok(pred) => {
            out.predicted_95_deg = Some(pred.predicted_95_deg);
            out.reference_sigma_deg = Some(pred.reference_sigma_deg);
            out.se_k = Some(pred.se_k);
            out.se_b_deg = Some(pred.se_b_deg);
        }
        Err(m) => out.problems.push(problem(m)),
    }
    out
}
