//! Native timings of the whole report (all models, leave-one-out, flags) on synthetic
//! data from the repo's generator. Run by `./scripts/bench` (`cargo bench --bench
//! calibrate`); prints one JSON object per size on stdout. Not a pass/fail test.

use inclinocal::dataset::Dataset;
use inclinocal::report::calibrate;
use inclinocal::synth::{generate, SynthParams};
use std::time::Instant;

/// A synthetic data set of `n` poses (noisy, four reflectors, raw tilts).
fn dataset(n: usize) -> Dataset {
    generate(&SynthParams {
        poses: n,
        ..SynthParams::default()
    })
    .expect("generator settings are valid")
    .dataset()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    // `INCLINOCAL_BENCH_SIZES=100000` picks sizes (for profiling one size).
    let sizes: Vec<usize> = std::env::var("INCLINOCAL_BENCH_SIZES")
        .ok()
        .map(|s| s.split(',').filter_map(|n| n.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![10, 1_000, 100_000]);
    for n in sizes {
        let ds = dataset(n);
        // Warm up, then repeat until ~1 s or at least 5 samples. As in the wasm harness
        // (src/wasm/bench.rs), a sample of 100 poses or fewer times 50 reports in a row.
        let batch = if n <= 100 { 50 } else { 1 };
        let _ = calibrate(&ds);
        let mut times = Vec::new();
        let start = Instant::now();
        while times.len() < 5 || (start.elapsed().as_secs_f64() < 1.0 && times.len() < 2000) {
            let t = Instant::now();
            for _ in 0..batch {
                let r = calibrate(&ds);
                assert_eq!(r.poses.len(), n);
            }
            times.push(t.elapsed().as_secs_f64() * 1000.0 / batch as f64);
        }
        println!(
            "{{\"layer\":\"native\",\"poses\":{n},\"median_ms\":{:.4},\"runs\":{}}}",
            median(times.clone()),
            times.len()
        );
    }
}
