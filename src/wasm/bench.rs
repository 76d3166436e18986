//! `benchCalibrate`: the whole report timed inside wasm, for `./scripts/bench`.

use super::convert::to_js;
use crate::synth::{generate, SynthParams};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

#[derive(serde::Serialize)]
struct BenchResult {
    poses: usize,
    runs: usize,
    median_ms: f64,
    min_ms: f64,
}

/// Reports timed together per sample: one report of 100 poses or fewer takes ~15 µs,
/// within the jitter of the timer and of the machine, so such samples time 50 in a row
/// (per report: the sample / 50). The native harness does the same.
fn batch_of(poses: usize) -> usize {
    if poses <= 100 {
        50
    } else {
        1
    }
}

/// `benchCalibrate(poses, runs) -> { poses, runs, median_ms, min_ms }`: times the whole
/// report (all models, leave-one-out, flags) inside wasm on the generator's data, for
/// the benchmark command (`--features bench` only): `runs` samples, per report. Not
/// used by the page.
#[wasm_bindgen(js_name = benchCalibrate)]
pub fn bench_calibrate(poses: usize, runs: usize) -> Result<JsValue, JsError> {
    let data = generate(&SynthParams {
        poses: poses.clamp(1, 200_000),
        ..SynthParams::default()
    })
    .map_err(|e| JsError::new(&e.message))?;
    let ds = data.dataset();
    let batch = batch_of(ds.poses.len());
    let mut times = Vec::with_capacity(runs.max(1));
    for _ in 0..runs.max(1) {
        let t0 = performance_now();
        for _ in 0..batch {
            let report = crate::report::calibrate(&ds);
            if report.poses.len() != ds.poses.len() {
                return Err(JsError::new("benchmark report lost poses"));
            }
        }
        times.push((performance_now() - t0) / batch as f64);
    }
    times.sort_by(f64::total_cmp);
    to_js(&BenchResult {
        poses: ds.poses.len(),
        runs: times.len(),
        median_ms: times[times.len() / 2],
        min_ms: times[0],
    })
}
