//! The calibration run through the JS API under node: `prismStart` / `prismReply` talk
//! to the simulated total station (`fake_station`: GeoCOM with ATR after the first pose,
//! or GSI Online aimed by hand), `directionOf` stores pose 1's directions, `poseCheck`
//! checks each pose at once, `poseLines` writes the texts; `calibrateText` of those texts
//! gives the generator's coefficients typed in (within the texts' rounding, as the native
//! run test states).
#![cfg(target_arch = "wasm32")]

use inclinocal::synth::{generate, SynthParams};
use inclinocal::wasm::{
    calibrate_text, direction_of, pose_check, pose_lines, prism_reply, prism_start,
    random_part_from_repeats,
};
use js_sys::JSON;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

mod fake_station;
mod js_helpers;
use fake_station::{typed_poses, FakeStation, Fault};
use js_helpers::{get, js, num};

fn json(v: &impl serde::Serialize) -> JsValue {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

fn fit(points: &str, readings: &str) -> JsValue {
    let input = js_sys::Object::new();
    let set = |k: &str, v: JsValue| js_sys::Reflect::set(&input, &k.into(), &v).unwrap();
    set("points", points.into());
    set("readings", readings.into());
    set(
        "options",
        js(r#"{ "reflectors": 4, "reading_kind": "tilts" }"#),
    );
    calibrate_text(input.into()).unwrap()
}

/// The 12 poses recorded through the JS API (GeoCOM with ATR after pose 1, or GSI Online
/// aimed by hand): the typed data's fit, the run's, and the codes said.
fn run_through_the_js_api(gsi_online: bool) -> (JsValue, JsValue, Vec<String>) {
    let gen = generate(&SynthParams {
        poses: 12,
        tilt_range_deg: 5.0,
        ..SynthParams::default()
    })
    .unwrap();
    let mut station = FakeStation::new(
        gsi_online,
        [500_000.0 - 12.5, 3_000_000.0 - 21.650_635, 21.5],
        0.3,
    );
    station.faults = if gsi_online {
        [Fault::NoPrism, Fault::Silent].into()
    } else {
        [Fault::Warning, Fault::NoPrism, Fault::Silent].into()
    };
    let (mut points, mut readings) = (String::new(), String::new());
    let mut directions: Vec<JsValue> = Vec::new();
    let mut earlier: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut transaction = 0u32;
    let mut said: Vec<String> = Vec::new();
    for (n, (prisms_typed, reading)) in typed_poses(&gen.points_text, &gen.readings_text)
        .into_iter()
        .enumerate()
    {
        station.prisms = prisms_typed;
        let mut prisms: Vec<(String, [f64; 3])> = Vec::new();
        for (k, letter) in ["a", "b", "c", "d"].iter().enumerate() {
            let settings = if gsi_online {
                station.aim_by_hand(k);
                js(r#"{"protocol":"gsi_online"}"#)
            } else if n == 0 {
                station.aim_by_hand(k);
                js(r#"{"protocol":"geocom"}"#)
            } else {
                let aim = JSON::stringify(&directions[k])
                    .unwrap()
                    .as_string()
                    .unwrap();
                js(&format!(
                    r#"{{"protocol":"geocom","aim_rad":{aim},"atr":true}}"#
                ))
            };
            let mut point = None;
            for _press in 0..2 {
                let mut step = prism_start(settings.clone(), transaction).unwrap();
                while let Some(line) = get(&step, "send").as_string() {
                    let reply = station.answer(&line);
                    step = prism_reply(step, reply.map_or(JsValue::NULL, JsValue::from)).unwrap();
                    for k in 0..js_sys::Array::from(&get(&step, "said")).length() {
                        said.push(get(&step, &format!("said.{k}.code")).as_string().unwrap());
                    }
                }
                transaction = num(&step, "transaction") as u32;
                if get(&step, "stage").as_string().as_deref() == Some("done") {
                    point = Some([0, 1, 2].map(|i| num(&step, &format!("point.{i}"))));
                    break;
                }
                assert!(
                    get(&step, "point").is_null(),
                    "a failed prism holds no point"
                );
            }
            let point = point.expect("measured within two presses");
            if n == 0 {
                let d = direction_of(json(&point)).unwrap();
                assert!(!d.is_null());
                directions.push(d);
            }
            prisms.push((letter.to_string(), point));
        }
        let this: Vec<[f64; 3]> = prisms.iter().map(|p| p.1).collect();
        let check = pose_check(json(&earlier), json(&this), 2.0).unwrap();
        if n == 0 {
            assert!(check.is_null(), "nothing to compare the first pose with");
        } else {
            assert_eq!(get(&check, "ok").as_bool(), Some(true), "pose {}", n + 1);
        }
        earlier.push(this);
        let lines = pose_lines(
            (n + 1).to_string().into(),
            json(&prisms),
            json(&vec![reading; 4]),
        )
        .unwrap();
        points += &get(&lines, "points").as_string().unwrap();
        readings += &get(&lines, "readings").as_string().unwrap();
    }
    let (typed, run) = (
        fit(&gen.points_text, &gen.readings_text),
        fit(&points, &readings),
    );
    assert_eq!(js_sys::Array::from(&get(&run, "report.poses")).length(), 12);
    (typed, run, said)
}

/// M2's and M4's parameters agree within `tol` (ψ, read from how the angles couple over
/// ±5°, amplifies the texts' rounding: 10 × `tol`).
fn same_coefficients(typed: &JsValue, run: &JsValue, tol: f64) {
    for path in [
        "report.models.2.parameters.k1",
        "report.models.2.parameters.b1_deg",
        "report.models.2.parameters.k2",
        "report.models.2.parameters.b2_deg",
        "report.models.4.parameters.delta_alpha_deg",
        "report.models.4.parameters.delta_beta_deg",
        "report.models.4.parameters.psi_deg",
    ] {
        let (a, b) = (num(typed, path), num(run, path));
        let tol = if path.contains("psi") {
            tol * 10.0
        } else {
            tol
        };
        assert!((a - b).abs() < tol, "{path}: {a} vs {b}");
    }
}

#[wasm_bindgen_test]
fn a_geocom_run_through_the_js_api() {
    let (typed, run, said) = run_through_the_js_api(false);
    for code in ["geocom_return", "run_no_reply"] {
        assert!(said.iter().any(|s| s == code), "{said:?}");
    }
    // The run's texts keep 1 µm (as the native run test states).
    same_coefficients(&typed, &run, 2e-4);
    // A malformed step is an error naming the member, not a trap.
    assert!(prism_reply(js(r#"{"stage":"measure"}"#), JsValue::NULL).is_err());
}

#[wasm_bindgen_test]
fn a_gsi_online_run_through_the_js_api() {
    let (typed, run, said) = run_through_the_js_api(true);
    for code in ["gsi_online_code_meaning", "run_no_reply"] {
        assert!(said.iter().any(|s| s == code), "{said:?}");
    }
    // GSI-16 words: 1e-5 gon and 0.01 mm.
    same_coefficients(&typed, &run, 1e-3);
}

#[wasm_bindgen_test]
fn repeated_shots_give_the_random_part_per_prism_or_a_problem() {
    // Three prisms, 0, +0.3, −0.3, 0 mm about their means: s = √(0.54/9) mm.
    let out = random_part_from_repeats(js(
        "[[31.2004, 31.2007, 31.2001, 31.2004], [31.5571, 31.5574, 31.5568, 31.5571], [31.0018, 31.0021, 31.0015, 31.0018]]",
    ))
    .unwrap();
    let e = get(&out, "estimate");
    assert!((num(&e, "distance_random_mm") - 0.06f64.sqrt()).abs() < 1e-6);
    assert_eq!(num(&e, "degrees_of_freedom"), 9.0);
    // Not numbers, and too few shots: a problem, never a throw.
    for bad in [r#"[["x"]]"#, "42", "[[20, 20.0001]]"] {
        let out = random_part_from_repeats(js(bad)).unwrap();
        assert!(get(&out, "estimate").is_null(), "{bad}");
        let problems = js_sys::Array::from(&get(&out, "problems"));
        assert_eq!(problems.length(), 1, "{bad}");
    }
}
