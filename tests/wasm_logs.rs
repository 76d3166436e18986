//! Sensor logs through the JS API under node (wasm-bindgen-test): a 12-pose log in each
//! format gives the report of its samples typed per pose, the preview's log section has
//! its documented shape, and `readLog` (the live connection's) gives the samples flat.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::{calibrate_text, read_log};
use js_sys::{Array, Float64Array, Reflect, JSON};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, num};

const POINTS: &str = include_str!("fixtures/logs/points.txt");
const LOGS: [(&str, &str, &str, u8); 4] = [
    (
        "xy-frames",
        include_str!("fixtures/logs/xy-frames.log"),
        include_str!("fixtures/logs/xy-frames.by-pose.txt"),
        2,
    ),
    (
        "frame68-sscom",
        include_str!("fixtures/logs/frame68-sscom.log"),
        include_str!("fixtures/logs/frame68-sscom.by-pose.txt"),
        2,
    ),
    (
        "frame68-txrx",
        include_str!("fixtures/logs/frame68-txrx.log"),
        include_str!("fixtures/logs/frame68-txrx.by-pose.txt"),
        3,
    ),
    (
        "numbers",
        include_str!("fixtures/logs/numbers.csv"),
        include_str!("fixtures/logs/numbers.by-pose.txt"),
        2,
    ),
];

fn run(readings: &str, decimals: u8) -> JsValue {
    let v = js(&format!(
        r#"{{"options": {{"reading_kind": "tilts", "log": {{"frame68_decimals": {decimals}}}}}}}"#
    ));
    Reflect::set(&v, &"points".into(), &POINTS.into()).unwrap();
    Reflect::set(&v, &"readings".into(), &readings.into()).unwrap();
    calibrate_text(v).unwrap()
}

fn json(v: &JsValue) -> String {
    JSON::stringify(v).unwrap().as_string().unwrap()
}

#[wasm_bindgen_test]
fn each_log_gives_the_report_of_its_samples_typed_per_pose() {
    for (name, log, by_pose, decimals) in LOGS {
        let from_log = run(log, decimals);
        let typed = run(by_pose, decimals);
        assert_eq!(
            json(&get(&from_log, "report")),
            json(&get(&typed, "report")),
            "{name}"
        );
        assert!(get(&typed, "preview.log").is_null());
        assert_eq!(
            num(&from_log, "preview.log.plateaus.length"),
            12.0,
            "{name}"
        );
        assert_eq!(get(&from_log, "preview.log.paired").as_bool(), Some(true));
        assert_eq!(
            get(&from_log, "preview.log.plateaus.4.pose")
                .as_string()
                .as_deref(),
            Some("5")
        );
        let series = Array::from(&get(&from_log, "preview.log.series.t_s"));
        assert!(
            series.length() > 100 && series.length() <= 2000,
            "{name}: {}",
            series.length()
        );
        assert!(num(&from_log, "report.models.2.parameters.k1").is_finite());
    }
}

#[wasm_bindgen_test]
fn read_log_gives_the_samples_flat_and_the_problems() {
    let out = read_log("[10:00:00.000]68 0D 00 84 10 00 07 10 00 25 00 31 10 1E\n[10:00:00.100]68 0D 00 84 10 00 07 10 00 25 00 31 10 1F\n".into(), 2.into()).unwrap();
    let samples = Float64Array::from(get(&out, "samples")).to_vec();
    assert_eq!(samples, vec![36_000.0, -0.07, -0.25]);
    assert_eq!(
        get(&out, "problems.0.code").as_string().as_deref(),
        Some("frame68_checksum")
    );
    assert_eq!(num(&out, "problems.0.line"), 2.0);
    // Garbage in, no samples and no trap.
    let out = read_log("\u{0}\u{ff}garbage\nX=\n".into(), 3.into()).unwrap();
    assert_eq!(Float64Array::from(get(&out, "samples")).length(), 0);
}

#[wasm_bindgen_test]
fn the_68_decimal_point_is_detected_through_the_js_api() {
    // The SXX.XXX log with the option left out (null): detected, the same report as set.
    let (_, log, _, _) = LOGS[2];
    let v = js(r#"{"options": {"reading_kind": "tilts"}}"#);
    Reflect::set(&v, &"points".into(), &POINTS.into()).unwrap();
    Reflect::set(&v, &"readings".into(), &log.into()).unwrap();
    let detected = calibrate_text(v).unwrap();
    assert_eq!(num(&detected, "preview.log.frame68_decimals"), 3.0);
    assert_eq!(
        get(&detected, "preview.log.notes.0.code")
            .as_string()
            .as_deref(),
        Some("frame68_decimals_detected")
    );
    assert_eq!(
        json(&get(&detected, "report")),
        json(&get(&run(log, 3), "report"))
    );
    // readLog: 0 detects, 2 is obeyed and named.
    let out = read_log(log.into(), 0.into()).unwrap();
    assert_eq!(num(&out, "frame68_decimals"), 3.0);
    let samples = Float64Array::from(get(&out, "samples")).to_vec();
    assert!(samples
        .chunks(3)
        .all(|s| s[1].abs() < 10.0 && s[2].abs() < 10.0));
    let out = read_log(log.into(), 2.into()).unwrap();
    assert_eq!(num(&out, "frame68_decimals"), 2.0);
    let codes: Vec<String> = Array::from(&get(&out, "problems"))
        .iter()
        .filter_map(|p| Reflect::get(&p, &"code".into()).ok()?.as_string())
        .collect();
    assert!(
        codes.iter().any(|c| c == "frame68_out_of_range"),
        "{codes:?}"
    );
}

/// The live connection's reader takes every number form a sensor writes, or refuses it
/// with a problem quoting it: `X=+1,500` is 1.5 (not 1), `X=+1.500E-01` 0.15 (not 1.5),
/// `X=1e308` no sample (not 1).
#[wasm_bindgen_test]
fn read_log_reads_sensor_numbers_whole() {
    let out = read_log(
        "X=+1,500 Y=-2,500\nX=+1.500E-01 Y=+2.5e-1\nX=1e308 Y=0\n".into(),
        3.into(),
    )
    .unwrap();
    let samples = Float64Array::from(get(&out, "samples")).to_vec();
    assert_eq!(samples.len(), 6, "{samples:?}");
    assert!(samples[0].is_nan());
    assert_eq!(&samples[1..3], &[1.5, -2.5]);
    assert!((samples[4] - 0.15).abs() < 1e-15 && (samples[5] - 0.25).abs() < 1e-15);
    assert_eq!(
        get(&out, "problems.0.code").as_string().as_deref(),
        Some("log_value_no_tilt")
    );
    assert!(get(&out, "problems.0.message")
        .as_string()
        .unwrap()
        .contains("1e308"));
}
