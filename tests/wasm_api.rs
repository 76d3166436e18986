//! The JS API under node (wasm-bindgen-test): shapes of the dataset and report objects,
//! and bad data answered with problems while the next good call still works.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::{calibrate, calibrate_text, dataset_from_text_js, example, simulate};
use js_sys::{Array, Reflect, JSON};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, len, num};

/// A three-pose data set: pose A from reflectors at α = β = 0 (a, b, c in the E–H plane,
/// facing north), poses B and C from reference angles; readings = reference + (0.1°, −0.2°).
const GOOD: &str = r#"{
  "poses": [
    { "id": "A", "reflectors": { "a": [-0.2, 0, -0.2], "b": [0.2, 0, -0.2], "c": [-0.2, 0, 0.2] },
      "inclinometer": { "roll_deg": -0.1, "pitch_deg": 0.2 } },
    { "id": "B", "reference": { "roll_deg": 2, "pitch_deg": -1 },
      "inclinometer": { "roll_deg": 1.9, "pitch_deg": -0.8 } },
    { "id": 3, "reference": { "roll_deg": -4, "pitch_deg": 3 },
      "inclinometer": { "tilt_x_deg": -2.6, "tilt_y_deg": -4.1 } }
  ],
  "tolerance_deg": 0.05
}"#;

#[wasm_bindgen_test]
fn report_has_the_documented_shape() {
    let report = calibrate(js(GOOD)).unwrap();
    assert_eq!(len(&report, "poses"), 3);
    assert_eq!(get(&report, "poses.0.id").as_string().unwrap(), "A");
    assert_eq!(get(&report, "poses.2.id").as_string().unwrap(), "3");
    // Pose A: reflectors a→b along E, c above a: x̂ = E, ŷ = (c−a)×(b−a) ∝ +N, ẑ = up.
    assert!(num(&report, "poses.0.reference.roll_deg").abs() < 1e-12);
    assert!(num(&report, "poses.0.reference.pitch_deg").abs() < 1e-12);
    assert!(num(&report, "poses.0.reference.azimuth_deg").abs() < 1e-12);
    assert!(get(&report, "poses.1.reference.azimuth_deg").is_null());
    assert_eq!(get(&report, "poses.1.used").as_bool(), Some(true));
    assert!(get(&report, "poses.0.problems").is_array());
    // Pose 3 was given as tilts: α′ = θy.
    assert!((num(&report, "poses.2.reading.roll_deg") + 4.1).abs() < 1e-12);
    let ids: Vec<String> = (0..5)
        .map(|i| get(&report, &format!("models.{i}.id")).as_string().unwrap())
        .collect();
    assert_eq!(ids, ["M0", "M1", "M2", "M3", "M4"]);
    for key in ["b1_deg", "b2_deg"] {
        assert!(get(&report, &format!("models.0.parameters.{key}"))
            .as_f64()
            .is_some());
    }
    for key in ["delta_alpha_deg", "delta_beta_deg"] {
        assert!(get(&report, &format!("models.1.parameters.{key}"))
            .as_f64()
            .is_some());
    }
    assert_eq!(len(&report, "models.1.parameters.delta"), 3);
    for key in [
        "k1",
        "b1_deg",
        "k2",
        "b2_deg",
        "se_k1",
        "se_b1_deg",
        "se_k2",
        "se_b2_deg",
        "r2_roll",
        "r2_pitch",
    ] {
        let v = get(&report, &format!("models.2.parameters.{key}"));
        assert!(v.as_f64().is_some() || v.is_null(), "{key}");
    }
    assert_eq!(len(&report, "models.2.residuals"), 3);
    // The statistics as `{ roll_deg, pitch_deg }`, equal to the residuals' own RMS and
    // largest |value| (computed here from the per-pose list).
    for (angle, stat) in [("roll_deg", "rms_deg"), ("pitch_deg", "max_abs_deg")] {
        let r: Vec<f64> = (0..3)
            .map(|i| num(&report, &format!("models.2.residuals.{i}.{angle}")))
            .collect();
        let want = if stat == "rms_deg" {
            (r.iter().map(|v| v * v).sum::<f64>() / 3.0).sqrt()
        } else {
            r.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
        };
        let got = num(&report, &format!("models.2.{stat}.{angle}"));
        assert!(
            (got - want).abs() <= 1e-12 * want.max(1e-9),
            "{stat}.{angle}: {got} vs {want}"
        );
    }
    assert!(get(&report, "models.2.pass").as_bool().is_some());
    assert!(get(&report, "problems").is_array());
    assert_eq!(num(&report, "tolerance_deg"), 0.05);
    // M0 offsets of poses A and B are exactly (0.1, −0.2); pose 3 from tilts differs a bit.
    assert!((num(&report, "models.0.parameters.b1_deg") - 0.1).abs() < 0.01);
}

#[wasm_bindgen_test]
fn malformed_dataset_gives_problems_and_the_next_call_works() {
    // Not an object at all.
    let r = calibrate(JsValue::from_str("nonsense")).unwrap();
    assert!(len(&r, "problems") >= 1);
    assert_eq!(len(&r, "poses"), 0);
    // One bad pose among good ones: named, the rest computes.
    let bad = js(r#"{ "poses": [
        { "id": "X", "inclinometer": { "roll_deg": "abc", "pitch_deg": 1 } },
        { "id": "Y", "reference": { "roll_deg": 1, "pitch_deg": 1 }, "inclinometer": { "roll_deg": 1, "pitch_deg": 1 } },
        { "id": "Z", "reference": { "roll_deg": 2, "pitch_deg": 3 }, "inclinometer": { "roll_deg": 2.1, "pitch_deg": 3 } },
        { "id": "W", "reflectors": { "a": [0,0,0], "b": [0,0,0], "c": [1,0,1] }, "inclinometer": { "roll_deg": 0, "pitch_deg": 0 } }
      ], "tolerance_deg": "wide", "survey": { "angle_sigma_arcsec": "x" },
      "random_part_measured": { "distance_random_mm": "y" }, "inclinometer_sigma_deg": 0.004 }"#);
    let r = calibrate(bad).unwrap();
    let messages: Vec<String> = Array::from(&get(&r, "problems"))
        .iter()
        .map(|p| {
            format!(
                "{} | {}",
                get(&p, "pose").as_string().unwrap_or_default(),
                get(&p, "message").as_string().unwrap()
            )
        })
        .collect();
    let joined = messages.join("\n");
    // The malformed member is named by its path, what was expected by serde.
    assert!(
        joined.contains(
            "X | pose 1 is malformed: inclinometer.roll_deg: invalid type: string \"abc\", expected f64"
        ),
        "{joined}"
    );
    assert!(
        joined.contains("W | reflectors: reflectors a and b coincide"),
        "{joined}"
    );
    assert!(
        joined.contains("tolerance_deg is malformed (invalid type: string \"wide\", expected f64); the default is used"),
        "{joined}"
    );
    // Each settings member read alone, by the type (no list of fields): a malformed one
    // named with its path inside, the good ones kept.
    assert!(
        joined.contains(
            "survey is malformed (angle_sigma_arcsec: invalid type: string \"x\", expected f64)"
        ),
        "{joined}"
    );
    assert!(
        joined.contains("random_part_measured is malformed (distance_random_mm: invalid type"),
        "{joined}"
    );
    assert_eq!(num(&r, "accuracy.inclinometer_sigma_deg"), 0.004);
    assert_eq!(len(&r, "poses"), 3);
    assert_eq!(get(&r, "models.0.ok").as_bool(), Some(true));
    // The very next good call still works.
    let good = calibrate(js(GOOD)).unwrap();
    assert_eq!(len(&good, "poses"), 3);
    // Its only problems: three poses are too few for a verdict of any model.
    let n = len(&good, "problems");
    assert!(n > 0);
    for k in 0..n {
        assert_eq!(
            get(&good, &format!("problems.{k}.code"))
                .as_string()
                .as_deref(),
            Some("insufficient_dof")
        );
    }
}

#[wasm_bindgen_test]
fn dataset_from_text_round_trips_into_calibrate() {
    let input = js(r#"{
      "points": "Pt;E;N;H\nP1-a;10,000;20,000;5,000\nP1-b;10,400;20,000;5,000\nP1-c;10,000;20,000;5,400\n",
      "readings": "P1 0.01 -0.02\nP2 1 1\n",
      "references": "P2 1.0 1.0\n",
      "options": { "columns": "ENH", "reflectors": 3, "reading_kind": "angles" }
    }"#);
    let parsed = dataset_from_text_js(input).unwrap();
    assert_eq!(
        len(&parsed, "problems"),
        0,
        "{:?}",
        JSON::stringify(&get(&parsed, "problems"))
    );
    assert_eq!(len(&parsed, "dataset.poses"), 2);
    assert_eq!(
        get(&parsed, "dataset.poses.0.id").as_string().unwrap(),
        "P1"
    );
    assert_eq!(num(&parsed, "dataset.poses.0.reflectors.b.0"), 10.4);
    let report = calibrate(get(&parsed, "dataset")).unwrap();
    assert_eq!(len(&report, "poses"), 2);
    assert!(num(&report, "poses.0.reference.roll_deg").abs() < 1e-9);
}

#[wasm_bindgen_test]
fn bad_text_names_the_line_and_field() {
    let input = js(r#"{ "readings": "1 0.5 0.5\n2 x 0.5\n", "references": "1 0 0\n2 1 1\n" }"#);
    let parsed = dataset_from_text_js(input).unwrap();
    assert_eq!(num(&parsed, "problems.0.line"), 2.0);
    assert_eq!(
        get(&parsed, "problems.0.input").as_string().unwrap(),
        "readings"
    );
    assert_eq!(
        get(&parsed, "problems.0.field").as_string().unwrap(),
        "roll α′"
    );
    // Not an object: still an answer, not a throw.
    let parsed = dataset_from_text_js(JsValue::from_f64(3.0)).unwrap();
    assert!(len(&parsed, "problems") >= 1);
}

#[wasm_bindgen_test]
fn examples_and_simulator_answer() {
    let ex = example("paper-table2".into()).unwrap();
    assert!(get(&ex, "readings")
        .as_string()
        .unwrap()
        .contains("-1.4329"));
    assert!(example("nope".into()).unwrap().is_null());
    let sim = simulate(js(r#"{ "poses": 5, "seed": 3 }"#)).unwrap();
    assert_eq!(len(&sim, "data.poses"), 5);
    let bad = simulate(js(r#"{ "poses": 0 }"#)).unwrap();
    assert!(get(&bad, "data").is_null());
    assert_eq!(len(&bad, "problems"), 1);
}

/// The bad-input matrix through the JS API: each answer carries a problem, never a
/// trap, and the very next good call still works.
#[wasm_bindgen_test]
fn bad_input_matrix_through_the_js_api() {
    let good = r#"{ "readings": "1 0.1 0.1\n2 1.1 2.2\n3 -1.9 1.1\n", "references": "1 0 0\n2 1 2\n3 -2 1\n" }"#;
    let bad = [
        r#"{ "points": "", "readings": "" }"#,
        r#"{ "points": "Point E N H\n" }"#,
        r#"{ "readings": "1 abc 0\n", "references": "1 0 0\n" }"#,
        r#"{ "readings": "1 NaN Infinity\n", "references": "1 0 0\n" }"#,
        r#"{ "points": "1a 1.234,5 0 0\n1b 0.4 0 0\n1c 0 0 0.4\n", "readings": "1 0 0\n" }"#,
        r#"{ "points": "1a 0 0 0\n1b 0 0 0\n1c 0 0 0.4\n", "readings": "1 0 0\n", "options": { "reflectors": 3 } }"#,
        r#"{ "readings": "1 95 0\n", "references": "1 90 0\n" }"#,
        r#"{ "readings": "1 91 0\n", "references": "1 0 0\n", "options": { "reading_kind": "tilts" } }"#,
        r#"{ "points": "110001+0000001a 81..03+00100000 82..00+0020", "readings": "1 0 0\n" }"#,
        r#"{ "readings": "<script>alert(1)</script> 1 1\n", "references": "<script>alert(1)</script> 1 1\n" }"#,
        r#"{ "options": { "reflectors": 7, "reading_unit": "furlong" } }"#,
    ];
    for b in bad {
        let parsed = dataset_from_text_js(js(b)).unwrap();
        let report = calibrate(get(&parsed, "dataset")).unwrap();
        let n = len(&parsed, "problems") + len(&report, "problems");
        assert!(n >= 1, "no problem reported for {b}");
        let ok = calibrate(get(&dataset_from_text_js(js(good)).unwrap(), "dataset")).unwrap();
        assert_eq!(get(&ok, "models.2.ok").as_bool(), Some(true), "after {b}");
    }
}

#[wasm_bindgen_test]
fn link_states_are_checked() {
    use inclinocal::wasm::check_state;
    let ok = check_state(js(
        r#"{ "v": 1, "mode": "fit", "readings": "1 0 0\n", "lang": "zh-CN" }"#,
    ))
    .unwrap();
    assert_eq!(get(&ok, "ok").as_bool(), Some(true));
    // Nothing usable: refused, with the reason.
    for bad in [r#"{ "v": 2 }"#, r#"[1, 2, 3]"#, r#""text""#] {
        let r = check_state(js(bad)).unwrap();
        assert_eq!(get(&r, "ok").as_bool(), Some(false), "{bad}");
        assert!(len(&r, "problems") == 1);
    }
    // A field that does not pass: repaired and named, the rest kept.
    for (bad, code) in [
        (
            r#"{ "v": 1, "mode": "delete", "readings": "1 0 0\n" }"#,
            "state_mode_repaired",
        ),
        (
            r#"{ "v": 1, "lang": "xx", "readings": "1 0 0\n" }"#,
            "state_language_repaired",
        ),
        (
            r#"{ "v": 1, "model": "M9", "readings": "1 0 0\n" }"#,
            "state_model_repaired",
        ),
        (
            r#"{ "v": 1, "readings": "1 0 0\n", "coefficients": { "format": "inclinocal-coefficients", "version": 1, "model": "M2", "parameters": {} } }"#,
            "state_coefficients_kept_as_text",
        ),
        (
            r#"{ "v": 1, "readings": "1 0 0\n", "coefficients": {} }"#,
            "state_coefficients_kept_as_text",
        ),
    ] {
        let r = check_state(js(bad)).unwrap();
        assert_eq!(get(&r, "ok").as_bool(), Some(true), "{bad}");
        assert_eq!(
            get(&r, "problems.0.code").as_string().as_deref(),
            Some(code),
            "{bad}"
        );
        assert_eq!(
            get(&r, "state.readings").as_string().as_deref(),
            Some("1 0 0\n")
        );
    }
    let kept = check_state(js(r#"{ "v": 1, "coefficients": {} }"#)).unwrap();
    assert_eq!(
        get(&kept, "state.coefficients_text").as_string().as_deref(),
        Some("{}")
    );
    let huge = format!(
        r#"{{ "v": 1, "points": "{}", "readings": "1 0 0\n" }}"#,
        "x".repeat(2_000_001)
    );
    let r = check_state(js(&huge)).unwrap();
    assert_eq!(get(&r, "ok").as_bool(), Some(true));
    assert_eq!(
        get(&r, "problems.0.code").as_string().as_deref(),
        Some("state_text_dropped")
    );
    assert_eq!(get(&r, "state.points").as_string().as_deref(), Some(""));
}

/// The JS results are the core's values as serde writes them: the same value
/// `JSON.parse` gives for the report's JSON text, for a report with every kind of member
/// (nulls, booleans, nested arrays, non-ASCII strings, problems) and for generated data.
#[wasm_bindgen_test]
fn results_are_the_core_values_as_json() {
    let ds: inclinocal::dataset::Dataset = serde_wasm_bindgen::from_value(js(GOOD)).unwrap();
    let mut odd = ds.clone();
    odd.poses[1].id = "Ü\"\\\n😀".into();
    odd.poses.push(odd.poses[0].clone());
    let text = |v: &JsValue| String::from(JSON::stringify(v).unwrap());
    let ser = serde_wasm_bindgen::Serializer::new()
        .serialize_missing_as_null(true)
        .serialize_maps_as_objects(true);
    for (d, odd) in [(ds, false), (odd, true)] {
        let input = serde::Serialize::serialize(&d, &ser).unwrap();
        let via_api = calibrate(input).unwrap();
        let direct = inclinocal::report::calibrate(&d);
        let via_serde = serde::Serialize::serialize(&direct, &ser).unwrap();
        let (a, b) = (text(&via_api), text(&via_serde));
        let at = a
            .bytes()
            .zip(b.bytes())
            .position(|(x, y)| x != y)
            .unwrap_or(0);
        assert_eq!(
            a,
            b,
            "first difference at {at}: {}",
            &a[at.saturating_sub(80)..(at + 80).min(a.len())]
        );
        assert_eq!(a.contains("Ü\\\"\\\\\\n😀"), odd, "{a}");
    }
    let sim = simulate(js(r#"{"poses": 40, "seed": 3}"#)).unwrap();
    let data = get(&sim, "data");
    let params = inclinocal::synth::SynthParams {
        poses: 40,
        seed: 3,
        ..Default::default()
    };
    let direct = inclinocal::synth::generate(&params).unwrap();
    assert_eq!(num(&data, "poses.39.roll_deg"), direct.poses[39].roll_deg);
    assert_eq!(
        get(&data, "points_text").as_string().unwrap(),
        direct.points_text
    );
}

/// Columns by header and the swapped-grid warning through the JS API: the problem
/// carries its code, the preview says how the points were read.
#[wasm_bindgen_test]
fn points_by_header_and_a_swapped_grid_through_the_api() {
    let ne = "Name,Northing,Easting,Elevation,Code\n1a,3401233.8,512344.8,44.78,R\n1b,3401234.1,512345.2,44.82,R\n1c,3401233.9,512344.8,45.18,R\n";
    let input = |points: &str, columns: &str| {
        let v = js(r#"{"readings": "1 0.1 0.2\n", "options": {"reflectors": 3}}"#);
        Reflect::set(&v, &"points".into(), &points.into()).unwrap();
        let o = get(&v, "options");
        Reflect::set(&o, &"columns".into(), &columns.into()).unwrap();
        calibrate_text(v).unwrap()
    };
    let r = input(ne, "NEH");
    let cols: Vec<String> = Array::from(&get(&r, "preview.points_columns"))
        .iter()
        .map(|c| c.as_string().unwrap())
        .collect();
    assert_eq!(cols, ["id", "N", "E", "H", "code"]);
    assert!((num(&r, "report.poses.0.reference.roll_deg")).is_finite());
    let codes = |r: &JsValue| -> Vec<String> {
        Array::from(&get(r, "problems"))
            .iter()
            .map(|p| get(&p, "code").as_string().unwrap())
            .collect()
    };
    assert!(
        !codes(&r).contains(&"grid_swapped".to_string()),
        "{:?}",
        codes(&r)
    );
    // The same rows without the header, read as E N H: the grid is the wrong way round.
    let bare: String = ne.lines().skip(1).map(|l| format!("{l}\n")).collect();
    let r = input(&bare, "ENH");
    assert!(
        codes(&r).contains(&"grid_swapped".to_string()),
        "{:?}",
        codes(&r)
    );
}

/// A state with one unreadable member keeps every other member: the fields are those
/// `ShareState` serializes (each set to a value no default has), and each one's bad value
/// is built from its own JSON type (a string gets a number, anything else a string).
#[wasm_bindgen_test]
fn a_repaired_state_keeps_every_field_that_reads() {
    use inclinocal::files::coefficient_set::CoefficientSet;
    use inclinocal::files::share::ShareState;
    use inclinocal::models::Coefficients;
    use inclinocal::wasm::check_state;
    use js_sys::Object;
    use serde::Serialize;
    let mut full = ShareState {
        v: 1,
        mode: "plan".into(),
        points: "1a 0 0 0\n".into(),
        readings: "1 0.1 0.2\n".into(),
        references: "2 1 1\n".into(),
        model: "M4".into(),
        model_chosen: true,
        coefficients: Some(CoefficientSet::from_coefficients(&Coefficients::M0 {
            b1_rad: 0.001,
            b2_rad: -0.002,
        })),
        coefficients_text: "{ half a file".into(),
        apply_text: "7 0.5 0.5\n".into(),
        lang: "zh-CN".into(),
        plan: Some(inclinocal::plan::PlanParams {
            poses: Some(20),
            tolerance_deg: 0.03,
            ..Default::default()
        }),
        plan_distances_m: vec![10.0, 40.0, 90.0],
        ..Default::default()
    };
    full.options.reflectors = 3;
    full.instruments.operator = "Li Wei".into();
    full.apply_kind = Some(inclinocal::readings::ReadingKind::Tilts);
    full.apply_unit = Some(inclinocal::text::units::AngleUnit::Gon);
    let whole = full
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap();
    let text = |v: &JsValue| JSON::stringify(v).unwrap().as_string().unwrap();
    let keys: Vec<String> = Object::keys(&Object::from(whole.clone()))
        .iter()
        .filter_map(|k| k.as_string())
        .collect();
    assert!(keys.len() >= 17, "{keys:?}");
    // As a whole it needs nothing.
    let r = check_state(whole.clone()).unwrap();
    assert_eq!(len(&r, "problems"), 0, "{}", text(&r));
    for key in keys.iter().filter(|k| k.as_str() != "v") {
        let bad = js(&text(&whole));
        let wrong = if get(&whole, key).is_string() {
            JsValue::from(42)
        } else {
            JsValue::from_str("not this")
        };
        Reflect::set(&bad, &JsValue::from_str(key), &wrong).unwrap();
        let r = check_state(bad).unwrap();
        assert_eq!(get(&r, "ok").as_bool(), Some(true), "{key}");
        assert_eq!(len(&r, "problems"), 1, "{key}: {}", text(&r));
        if key == "coefficients" {
            assert_eq!(
                get(&r, "problems.0.code").as_string().as_deref(),
                Some("state_coefficients_kept_as_text")
            );
        } else {
            assert_eq!(
                get(&r, "problems.0.field").as_string().as_deref(),
                Some(key.as_str())
            );
        }
        for other in keys.iter().filter(|k| *k != key) {
            if key == "coefficients" && other == "coefficients_text" {
                continue;
            }
            assert_eq!(
                text(&get(&r, &format!("state.{other}"))),
                text(&get(&whole, other)),
                "{other} lost when {key} was unreadable"
            );
        }
    }
}
