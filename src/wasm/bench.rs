//! `benchCalibrate`: the whole report timed inside wasm, for `./scripts/bench`.

use super::read::to_js;
use crate::json::json_fields;
use crate::synth::{generate, SynthParams};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

struct BenchResult {
    poses: usize,
    runs: usize,
    median_ms: f64,
    min_ms: f64,
}

json_fields!(BenchResult {
    poses,
    runs,
    median_ms,
    min_ms
});

/// `benchCalibrate(poses, runs) -> { poses, runs, median_ms, min_ms }`: times the whole
/// report (all models, leave-one-out, flags) inside wasm on the generator's data, for
/// the benchmark command (`--features bench` only). Not used by the page.
#[wasm_bindgen(js_name = benchCalibrate)]
pub fn bench_calibrate(poses: usize, runs: usize) -> Result<JsValue, JsError> {
    let data = generate(&SynthParams {
        poses: poses.clamp(1, 200_000),
        ..SynthParams::default()
    })
    .map_err(|e| JsError::new(&e))?;
    let ds = data.dataset();
    let mut times = Vec::with_capacity(runs.max(1));
    for _ in 0..runs.max(1) {
        let t0 = performance_now();
        let report = crate::report::calibrate(&ds);
        times.push(performance_now() - t0);
        if report.poses.len() != ds.poses.len() {
            return Err(JsError::new("benchmark report lost poses"));
        }
    }
    times.sort_by(f64::total_cmp);
    to_js(&BenchResult {
        poses: ds.poses.len(),
        runs: times.len(),
        median_ms: times[times.len() / 2],
        min_ms: times[0],
    })
}
