//! The JS API's result layouts under node (wasm-bindgen-test): the page's column layout
//! (Float64Arrays) and pose windows (`rows`) hold exactly the numbers and poses of the
//! plain object layout.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::{calibrate_text, example, simulate};
use js_sys::{Reflect, JSON};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, len};

/// `calibrateText` with `layout: "columns"` (the page's): every model's per-pose pairs
/// are Float64Arrays holding exactly the numbers of the object layout, NaN for null.
#[wasm_bindgen_test]
fn column_layout_holds_the_same_numbers() {
    // Reference angles (no azimuth) and reflectors (azimuth, four-point checks).
    for name in ["paper-table2", "synthetic"] {
        column_layout_case(name);
    }
}

fn column_layout_case(name: &str) {
    let ex = example(name.into()).unwrap();
    let objects = calibrate_text(ex.clone()).unwrap();
    Reflect::set(
        &ex,
        &JsValue::from_str("layout"),
        &JsValue::from_str("columns"),
    )
    .unwrap();
    let columns = calibrate_text(ex).unwrap();
    for m in 0..5 {
        for field in ["corrected", "residuals", "loo_residuals"] {
            let path = format!("report.models.{m}.{field}");
            let n = len(&objects, &path);
            for key in ["roll_deg", "pitch_deg"] {
                let col = js_sys::Float64Array::from(get(&columns, &format!("{path}.{key}")));
                assert_eq!(col.length(), n, "{path}");
                for i in 0..n {
                    let want = get(&objects, &format!("{path}.{i}.{key}"))
                        .as_f64()
                        .unwrap_or(f64::NAN);
                    let got = col.get_index(i);
                    assert!(
                        want.to_bits() == got.to_bits() || (want.is_nan() && got.is_nan()),
                        "{path}.{i}.{key}"
                    );
                }
            }
        }
    }
    // The poses come as a list built on demand: the same records (its toJSON gives the
    // array), with `length` and `at(i)`.
    assert_eq!(
        String::from(JSON::stringify(&get(&objects, "report.poses")).unwrap()),
        String::from(JSON::stringify(&get(&columns, "report.poses")).unwrap())
    );
    let n = len(&objects, "report.poses");
    assert_eq!(
        get(&columns, "report.poses.length").as_f64(),
        Some(n as f64)
    );
    let rows = get(&columns, "report.poses");
    let at = js_sys::Function::from(Reflect::get(&rows, &JsValue::from_str("at")).unwrap());
    let third = at.call1(&rows, &JsValue::from(2)).unwrap();
    assert_eq!(
        String::from(JSON::stringify(&third).unwrap()),
        String::from(JSON::stringify(&get(&objects, "report.poses.2")).unwrap())
    );
    // And `pose_columns` holds each pose's reading, reference and use, NaN for none.
    for (column, path) in [
        ("reading_roll_deg", "reading.roll_deg"),
        ("reading_pitch_deg", "reading.pitch_deg"),
        ("reference_roll_deg", "reference.roll_deg"),
        ("reference_pitch_deg", "reference.pitch_deg"),
        ("reference_azimuth_deg", "reference.azimuth_deg"),
        ("used", "used"),
    ] {
        let col =
            js_sys::Float64Array::from(get(&columns, &format!("report.pose_columns.{column}")));
        assert_eq!(col.length(), n, "{column}");
        for i in 0..n {
            let v = get(&objects, &format!("report.poses.{i}.{path}"));
            let want = v
                .as_f64()
                .or_else(|| v.as_bool().map(|b| if b { 1.0 } else { 0.0 }))
                .unwrap_or(f64::NAN);
            let got = col.get_index(i);
            assert!(
                want.to_bits() == got.to_bits() || (want.is_nan() && got.is_nan()),
                "{column} {i}: {want} vs {got}"
            );
        }
    }
    assert!(get(&objects, "report.pose_columns").is_undefined());
}

/// With `rows`, `report.poses` keeps its length and holds exactly the poses of the
/// ranges asked for (the same objects as without `rows`), nothing elsewhere; a range
/// beyond the end is cut; everything else is unchanged.
#[wasm_bindgen_test]
fn pose_windows_hold_the_same_poses_and_only_them() {
    let sim = simulate(js(r#"{"poses": 30, "seed": 2}"#)).unwrap();
    let data = get(&sim, "data");
    let input = |rows: &str| {
        js(&format!(
            r#"{{"points": {}, "readings": {}, "options": {{"reading_kind": "tilts"}}, "layout": "columns"{rows}}}"#,
            String::from(JSON::stringify(&get(&data, "points_text")).unwrap()),
            String::from(JSON::stringify(&get(&data, "readings_text")).unwrap()),
        ))
    };
    let all = calibrate_text(input("")).unwrap();
    let some = calibrate_text(input(r#", "rows": [[3, 5], [28, 40]]"#)).unwrap();
    assert_eq!(len(&some, "report.poses"), 30);
    let text = |v: JsValue| String::from(JSON::stringify(&v).unwrap());
    for i in 0..30u32 {
        let p = get(&some, &format!("report.poses.{i}"));
        if (3..5).contains(&i) || i >= 28 {
            assert_eq!(
                text(p),
                text(get(&all, &format!("report.poses.{i}"))),
                "pose {i}"
            );
        } else {
            assert!(p.is_undefined(), "pose {i} should not be converted");
        }
    }
    // The plots' columns and the models still cover every pose.
    let used = js_sys::Float64Array::from(get(&some, "report.pose_columns.used"));
    assert_eq!(used.length(), 30);
    assert_eq!(
        text(get(&some, "report.models.2.parameters")),
        text(get(&all, "report.models.2.parameters"))
    );
}
