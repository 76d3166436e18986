//! `plan(params)`: the planner (`src/plan`) for scripts and the page's Plan mode, in the
//! whole module.

use super::convert::{argument, is_absent, to_js};
use crate::plan::{plan_of, PlanParams, PlanResult};
use crate::problem::Input;
use wasm_bindgen::prelude::*;

/// `plan(params) -> PlanResult`: what a calibration would show before the target is
/// tilted (docs/method.md).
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
                let mut out = PlanResult::empty(&PlanParams::default());
                out.problems.push(problem);
                return to_js(&out);
            }
        }
    };
    to_js(&plan_of(&p))
}
