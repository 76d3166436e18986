//! `plan(params)` under node: the core's prediction as a JS object, the poses a tolerance
//! needs, and malformed parameters or an impossible tolerance said as problems.
#![cfg(target_arch = "wasm32")]

use inclinocal::angles::RollPitch;
use inclinocal::dataset::{FrameKind, SurveyAccuracy};
use inclinocal::models::ModelId;
use inclinocal::plan::{predict, rectangle, suggested_tilts, PlanInput};
use inclinocal::wasm::plan;
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, len, num};

#[wasm_bindgen_test]
fn a_plan_gives_the_cores_prediction_and_the_poses_needed() {
    let out = plan(js(r#"{"poses": 12, "tolerance_deg": 0.05, "tilt_range_deg": {"roll_deg": 5, "pitch_deg": 5},
        "target": {"width_m": 0.4, "height_m": 0.3}, "survey": {"point_sigma_mm": 0.3}, "inclinometer_sigma_deg": 0.003}"#))
    .unwrap();
    let core = predict(&PlanInput {
        model: ModelId::M2,
        frame: FrameKind::ThreePoint,
        tilts_deg: suggested_tilts(12, RollPitch::new(5.0, 5.0)),
        use_range_deg: RollPitch::new(5.0, 5.0),
        layout_m: rectangle(0.4, 0.3),
        survey: SurveyAccuracy {
            point_sigma_mm: Some(0.3),
            ..SurveyAccuracy::default()
        },
        inclinometer_sigma_deg: 0.003,
        readings_per_pose: 1,
        station_direction: None,
    })
    .unwrap();
    assert_eq!(
        num(&out, "predicted_95_deg.roll_deg"),
        core.predicted_95_deg.roll_deg
    );
    assert_eq!(
        num(&out, "predicted_95_deg.pitch_deg"),
        core.predicted_95_deg.pitch_deg
    );
    assert_eq!(num(&out, "se_k.roll_deg"), core.se("k1").unwrap());
    assert_eq!(num(&out, "se_b_deg.pitch_deg"), core.se("b2").unwrap());
    assert_eq!(num(&out, "detectable_psi_deg"), core.detectable_psi_deg);
    assert_eq!(len(&out, "standard_errors"), 4);
    assert_eq!(num(&out, "minimum_poses"), 5.0);
    assert_eq!(len(&out, "tilts_deg"), 12);
    assert_eq!(len(&out, "problems"), 0);
    // 0.0653° at 12 poses: more are needed for 0.05°, and that many predict within it.
    let needed = num(&out, "poses_needed") as usize;
    assert!(needed > 12, "{needed}");
    let at = |n: usize| {
        let p = plan(js(&format!(r#"{{"poses": {n}, "tolerance_deg": 0.05, "survey": {{"point_sigma_mm": 0.3}}, "inclinometer_sigma_deg": 0.003}}"#))).unwrap();
        num(&p, "predicted_95_deg.roll_deg").max(num(&p, "predicted_95_deg.pitch_deg"))
    };
    assert!(
        at(needed) <= 0.05 && at(needed - 1) > 0.05,
        "{needed}: {} {}",
        at(needed),
        at(needed - 1)
    );
    // Without `poses`, the plan is for the poses needed.
    let auto = plan(js(r#"{"tolerance_deg": 0.05, "survey": {"point_sigma_mm": 0.3}, "inclinometer_sigma_deg": 0.003}"#)).unwrap();
    assert_eq!(num(&auto, "poses") as usize, needed);
}

#[wasm_bindgen_test]
fn what_no_plan_can_show_and_malformed_parameters_are_said() {
    // 1.96 × 0.003° = 0.0059° > 0.005°: no number of poses.
    let out = plan(js(
        r#"{"tolerance_deg": 0.005, "inclinometer_sigma_deg": 0.003}"#,
    ))
    .unwrap();
    assert!(get(&out, "poses_needed").is_null());
    assert_eq!(
        get(&out, "poses_needed_reason.code").as_string().as_deref(),
        Some("plan_sensor_noise")
    );
    // Still a prediction, for 12 poses.
    assert_eq!(num(&out, "poses"), 12.0);
    assert!(num(&out, "predicted_95_deg.roll_deg") > 0.005);
    let bad = plan(js(r#"{"poses": "many"}"#)).unwrap();
    assert_eq!(len(&bad, "problems"), 1);
    let text = get(&bad, "problems.0.message").as_string().unwrap();
    assert!(
        text.starts_with("plan: poses: invalid type: string \"many\""),
        "{text}"
    );
    let flat = plan(js(r#"{"tilts_deg": [{"roll_deg": 1, "pitch_deg": 1}, {"roll_deg": 1, "pitch_deg": 1}, {"roll_deg": 1, "pitch_deg": 1}]}"#)).unwrap();
    assert_eq!(
        get(&flat, "problems.0.code").as_string().as_deref(),
        Some("plan_span")
    );
    assert!(get(&flat, "predicted_95_deg").is_null());
    // More than 10,000 poses or tilts: refused (the cost stays bounded).
    let many = plan(js(r#"{"poses": 20000}"#)).unwrap();
    assert_eq!(
        get(&many, "problems.0.code").as_string().as_deref(),
        Some("plan_too_many")
    );
    let tilts = vec![r#"{"roll_deg": 1, "pitch_deg": 2}"#; 10_001].join(",");
    let many = plan(js(&format!(r#"{{"tilts_deg": [{tilts}]}}"#))).unwrap();
    assert_eq!(
        get(&many, "problems.0.code").as_string().as_deref(),
        Some("plan_too_many")
    );
    // Nothing: the defaults.
    let none = plan(wasm_bindgen::JsValue::UNDEFINED).unwrap();
    assert_eq!(len(&none, "problems"), 0);
}

#[wasm_bindgen_test]
fn m4_four_point_plans_measured_layouts_and_the_curve() {
    // M4 in the four-point frame: its own prediction, three standard errors.
    let four = plan(js(r#"{"model": "M4", "frame": "four_point", "poses": 12, "survey": {"point_sigma_mm": 0.3}, "inclinometer_sigma_deg": 0.003}"#)).unwrap();
    let three = plan(js(r#"{"model": "M4", "poses": 12, "survey": {"point_sigma_mm": 0.3}, "inclinometer_sigma_deg": 0.003}"#)).unwrap();
    assert_eq!(len(&four, "problems"), 0);
    assert_eq!(len(&four, "standard_errors"), 3);
    assert_eq!(
        get(&four, "standard_errors.2.parameter")
            .as_string()
            .as_deref(),
        Some("psi")
    );
    assert!(get(&four, "se_k").is_null());
    // Four points average their noise: a better reference per pose.
    assert!(
        num(&four, "reference_sigma_deg.roll_deg") < num(&three, "reference_sigma_deg.roll_deg")
    );
    assert!(num(&four, "predicted_95_deg.roll_deg") < num(&three, "predicted_95_deg.roll_deg"));
    // Reflectors as measured (a 0.4 × 0.3 rectangle, turned and far from the origin) plan
    // like the rectangle itself.
    let measured = plan(js(r#"{"poses": 12, "target": {"reflectors": {
        "a": [500000.0, 3000000.0, 10.0], "b": [500000.4, 3000000.0, 10.0], "c": [500000.0, 3000000.0, 10.3]}}}"#)).unwrap();
    let rect = plan(js(r#"{"poses": 12}"#)).unwrap();
    let (m, r) = (
        num(&measured, "predicted_95_deg.roll_deg"),
        num(&rect, "predicted_95_deg.roll_deg"),
    );
    assert!((m - r).abs() < 1e-9 * r, "{m} vs {r}");
    // The curve: one point per number asked for, falling with the poses; each the plan of
    // that many poses.
    let c = plan(js(
        r#"{"curve_poses": [6, 12, 24, 48], "survey": {"point_sigma_mm": 0.3}}"#,
    ))
    .unwrap();
    assert_eq!(len(&c, "curve"), 4);
    let at = |i: usize| num(&c, &format!("curve.{i}.predicted_95_deg.roll_deg"));
    assert!(at(0) > at(1) && at(1) > at(2) && at(2) > at(3));
    let twelve = plan(js(r#"{"poses": 12, "survey": {"point_sigma_mm": 0.3}}"#)).unwrap();
    assert_eq!(at(1), num(&twelve, "predicted_95_deg.roll_deg"));
    // M1 is not planned; a curve too long is refused.
    let m1 = plan(js(r#"{"model": "M1", "poses": 12}"#)).unwrap();
    assert_eq!(
        get(&m1, "problems.0.code").as_string().as_deref(),
        Some("plan_model")
    );
    let long = plan(js(r#"{"curve_poses": [10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000]}"#)).unwrap();
    assert_eq!(
        get(&long, "problems.0.code").as_string().as_deref(),
        Some("plan_curve_too_long")
    );
}
