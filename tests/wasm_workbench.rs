//! The page's `Workbench` under node (wasm-bindgen-test): `update` gives the report
//! without its per-pose lists, and `poses`, `column` and `report()` give exactly the poses
//! and numbers of the free `calibrateText`; a settings edit reuses the texts; `verify`
//! on the handle is `verifyText`.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::{calibrate_text, example, simulate, verify_text, Workbench};
use js_sys::{Float64Array, Reflect, JSON};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, len, num};

fn text(v: &JsValue) -> String {
    String::from(JSON::stringify(v).unwrap())
}

fn same_number(want: f64, got: f64) -> bool {
    want.to_bits() == got.to_bits() || (want.is_nan() && got.is_nan())
}

/// The example's input, or a 30-pose data set of the generator's with four reflectors.
fn input(name: &str) -> JsValue {
    if name == "generated" {
        let data = get(
            &simulate(js(r#"{"poses": 30, "seed": 2}"#)).unwrap(),
            "data",
        );
        return js(&format!(
            r#"{{"points": {}, "readings": {}, "options": {{"reading_kind": "tilts"}}}}"#,
            text(&get(&data, "points_text")),
            text(&get(&data, "readings_text")),
        ));
    }
    example(name.into()).unwrap()
}

#[wasm_bindgen_test]
fn update_poses_and_columns_hold_what_calibrate_text_gives() {
    // Reference angles (no azimuth), reflectors (azimuth, four-point checks).
    for name in ["paper-table2", "synthetic", "generated"] {
        let objects = calibrate_text(input(name)).unwrap();
        let mut bench = Workbench::new();
        let summary = bench.update(input(name)).unwrap();
        let n = len(&objects, "report.poses");
        assert!(n >= 10, "{name}");
        assert_eq!(num(&summary, "report.pose_count"), n as f64, "{name}");
        // The summary: no per-pose lists, everything else as calibrateText gives it.
        assert_eq!(len(&summary, "report.poses"), 0);
        for m in 0..5 {
            for field in ["corrected", "residuals", "loo_residuals"] {
                assert_eq!(len(&summary, &format!("report.models.{m}.{field}")), 0);
            }
        }
        for path in [
            "problems",
            "preview",
            "report.models.2.parameters",
            "report.accuracy",
            "report.recommended",
        ] {
            assert_eq!(
                text(&get(&summary, path)),
                text(&get(&objects, path)),
                "{name} {path}"
            );
        }
        // report(): the whole of it.
        assert_eq!(text(&bench.report().unwrap()), text(&objects), "{name}");
        // poses(start, end): the same records, cut at the end.
        let poses = bench.poses(3, 5).unwrap();
        assert_eq!(js_sys::Array::from(&poses).length(), 2);
        assert_eq!(
            text(&js_sys::Array::from(&poses).get(1)),
            text(&get(&objects, "report.poses.4"))
        );
        assert_eq!(
            js_sys::Array::from(&bench.poses(n as usize - 1, n as usize + 50).unwrap()).length(),
            1
        );
        assert_eq!(
            js_sys::Array::from(&bench.poses(n as usize + 5, n as usize + 9).unwrap()).length(),
            0
        );
        assert_eq!(js_sys::Array::from(&bench.poses(7, 2).unwrap()).length(), 0);
        // column(what): each pose's reading, reference and use, NaN for none.
        for (column, path) in [
            ("reading_roll_deg", "reading.roll_deg"),
            ("reading_pitch_deg", "reading.pitch_deg"),
            ("reference_roll_deg", "reference.roll_deg"),
            ("reference_pitch_deg", "reference.pitch_deg"),
            ("reference_azimuth_deg", "reference.azimuth_deg"),
            ("used", "used"),
        ] {
            let col = bench.column(column.into(), JsValue::UNDEFINED).unwrap();
            assert_eq!(col.length(), n, "{column}");
            for i in 0..n {
                let v = get(&objects, &format!("report.poses.{i}.{path}"));
                let want = v
                    .as_f64()
                    .or_else(|| v.as_bool().map(|b| if b { 1.0 } else { 0.0 }))
                    .unwrap_or(f64::NAN);
                assert!(same_number(want, col.get_index(i)), "{name} {column} {i}");
            }
        }
        // column(what, model): the models' per-pose pairs.
        for m in 0..5 {
            let id = get(&objects, &format!("report.models.{m}.id"))
                .as_string()
                .unwrap();
            for (field, list) in [
                ("corrected", "corrected"),
                ("residual", "residuals"),
                ("loo_residual", "loo_residuals"),
            ] {
                for angle in ["roll_deg", "pitch_deg"] {
                    let col: Float64Array = bench
                        .column(format!("{field}_{angle}").into(), id.clone().into())
                        .unwrap();
                    let path = format!("report.models.{m}.{list}");
                    // A model that was not fitted has no entries: an empty column.
                    assert_eq!(col.length(), len(&objects, &path), "{name} {path}");
                    for i in 0..col.length() {
                        let want = get(&objects, &format!("{path}.{i}.{angle}"))
                            .as_f64()
                            .unwrap_or(f64::NAN);
                        assert!(
                            same_number(want, col.get_index(i)),
                            "{name} {path}.{i}.{angle}"
                        );
                    }
                }
            }
        }
        // Names it does not know: undefined, not a throw.
        assert!(bench
            .column("corrected_roll_deg".into(), JsValue::UNDEFINED)
            .is_none());
        assert!(bench
            .column("reading_roll_deg".into(), "M2".into())
            .is_none());
        assert!(bench
            .column("residual_roll_deg".into(), "M9".into())
            .is_none());
        assert!(bench.column("roll".into(), "M2".into()).is_none());
    }
}

#[wasm_bindgen_test]
fn before_any_update_the_handle_holds_nothing() {
    let bench = Workbench::new();
    assert!(bench.report().unwrap().is_null());
    assert_eq!(
        js_sys::Array::from(&bench.poses(0, 10).unwrap()).length(),
        0
    );
    assert!(bench.column("used".into(), JsValue::UNDEFINED).is_none());
    // A number or a long string is no column name (no trap).
    assert!(bench.column(42.into(), JsValue::UNDEFINED).is_none());
    assert!(bench
        .column("x".repeat(100_000).into(), JsValue::UNDEFINED)
        .is_none());
}

#[wasm_bindgen_test]
fn a_settings_edit_gives_the_report_of_the_new_settings_and_new_texts_are_read() {
    let ex = input("generated");
    let mut bench = Workbench::new();
    bench.update(ex.clone()).unwrap();
    // Tolerance and frame changed, texts the same JS strings: the report of the new
    // settings, as a fresh calibrateText gives it.
    let edited = js(&text(&ex));
    Reflect::set(&edited, &"points".into(), &get(&ex, "points")).unwrap();
    Reflect::set(&edited, &"readings".into(), &get(&ex, "readings")).unwrap();
    Reflect::set(
        &get(&edited, "options"),
        &"tolerance_deg".into(),
        &JsValue::from(0.5),
    )
    .unwrap();
    Reflect::set(
        &get(&edited, "options"),
        &"frame".into(),
        &"four_point".into(),
    )
    .unwrap();
    bench.update(edited.clone()).unwrap();
    let fresh = calibrate_text(edited.clone()).unwrap();
    assert_eq!(text(&bench.report().unwrap()), text(&fresh));
    assert_eq!(num(&fresh, "report.tolerance_deg"), 0.5);
    // Other texts: read again (fewer lines, fewer poses).
    let readings = get(&ex, "readings").as_string().unwrap();
    let cut: Vec<&str> = readings
        .lines()
        .take(readings.lines().count() - 3)
        .collect();
    Reflect::set(&edited, &"readings".into(), &cut.join("\n").into()).unwrap();
    let summary = bench.update(edited.clone()).unwrap();
    assert_eq!(
        text(&bench.report().unwrap()),
        text(&calibrate_text(edited).unwrap())
    );
    assert!(
        num(&summary, "report.pose_count") < 30.0,
        "{}",
        num(&summary, "report.pose_count")
    );
}

#[wasm_bindgen_test]
fn verify_on_the_handle_is_verify_text() {
    let ex = input("generated");
    let fitted = calibrate_text(ex.clone()).unwrap();
    let set = get(&fitted, "report.models.2.coefficient_set");
    let mut bench = Workbench::new();
    let summary = bench.verify(ex.clone(), set.clone()).unwrap();
    assert_eq!(len(&summary, "report.models"), 1);
    assert_eq!(
        text(&bench.report().unwrap()),
        text(&verify_text(ex.clone(), set).unwrap())
    );
    // A set that is not one: the problem, no model, as verifyText says it.
    let summary = bench.verify(ex.clone(), js(r#"{"format": "x"}"#)).unwrap();
    assert_eq!(len(&summary, "report.models"), 0);
    assert_eq!(
        text(&bench.report().unwrap()),
        text(&verify_text(ex, js(r#"{"format": "x"}"#)).unwrap())
    );
}
