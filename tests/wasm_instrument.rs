//! `geocomRequest` and `geocomReply` under node: the lines as the GeoCOM reference writes
//! them, the instrument-frame point of a simple measurement (its formula written here),
//! and the replies that are not plainly good said with their meaning.
#![cfg(target_arch = "wasm32")]

use inclinocal::wasm::{geocom_reply, geocom_request, gsi_online_reply, gsi_online_request};
use wasm_bindgen_test::*;

mod js_helpers;
use js_helpers::{get, js, num};

#[wasm_bindgen_test]
fn requests_and_replies_for_the_page() {
    assert_eq!(
        geocom_request(2108.into(), js(r#"["5000","1"]"#)).unwrap(),
        "%R1Q,2108:5000,1\r\n"
    );
    assert!(geocom_request(70_000.into(), js("[]")).is_err());
    let (hz, v, d): (f64, f64, f64) = (0.6, 1.55, 25.012);
    let r = geocom_reply(format!("%R1P,0,0:0,{hz},{v},{d}").into(), 2108.into()).unwrap();
    assert_eq!(get(&r, "outcome").as_string().as_deref(), Some("ok"));
    let e = d * v.sin() * hz.sin();
    let n = d * v.sin() * hz.cos();
    assert!((num(&r, "simple.local_enh.0") - e).abs() < 1e-12);
    assert!((num(&r, "simple.local_enh.1") - n).abs() < 1e-12);
    assert!((num(&r, "simple.local_enh.2") - d * v.cos()).abs() < 1e-12);
    // A warning keeps the values; no prism found and "angles only" do not.
    let w = geocom_reply("%R1P,0,0:1284,0.6,1.55,25.0".into(), 2108.into()).unwrap();
    assert_eq!(get(&w, "outcome").as_string().as_deref(), Some("warning"));
    assert!(!get(&w, "simple").is_null());
    for (line, name) in [
        ("%R1P,0,0:8710", "GRC_AUT_NO_TARGET"),
        ("%R1P,0,0:1285,0.6,1.55,0", "GRC_TMC_ANGLE_OK"),
    ] {
        let f = geocom_reply(line.into(), 2108.into()).unwrap();
        assert_eq!(get(&f, "outcome").as_string().as_deref(), Some("failed"));
        assert_eq!(get(&f, "name").as_string().as_deref(), Some(name));
        assert!(get(&f, "simple").is_null());
    }
    let busy = geocom_reply("%R1P,0,0:1293".into(), 2108.into()).unwrap();
    assert_eq!(get(&busy, "outcome").as_string().as_deref(), Some("retry"));
    let bad = geocom_reply("garbage".into(), 2108.into()).unwrap();
    assert_eq!(
        get(&bad, "message.code").as_string().as_deref(),
        Some("geocom_reply_malformed")
    );
    let c = geocom_reply("%R1P,0,0:0,500123.4,3000456.7,12.3,0".into(), 2082.into()).unwrap();
    assert_eq!(num(&c, "coordinate.1"), 3000456.7);
}

#[wasm_bindgen_test]
fn gsi_online_requests_and_replies() {
    assert_eq!(
        gsi_online_request(true, js("[21, 22, 31]")).unwrap(),
        "GET/M/WI21/WI22/WI31\r\n"
    );
    assert!(gsi_online_request(true, js("[100]")).is_err());
    // Hz 100 gon, V 95 gon, 25.123 m: the point in the instrument's frame, written here.
    let r = gsi_online_reply("21.322+10000000 22.322+09500000 31..00+00025123".into()).unwrap();
    let v: f64 = (95.0f64 * 0.9).to_radians();
    assert!((num(&r, "local_enh.0") - 25.123 * v.sin()).abs() < 1e-9);
    assert!(num(&r, "local_enh.1").abs() < 1e-9);
    assert!(get(&r, "message").is_null());
    // Angles only: incomplete, said; an @ code: nothing, said.
    let a = gsi_online_reply("21.322+10000000 22.322+09500000".into()).unwrap();
    assert!(get(&a, "local_enh").is_null());
    assert_eq!(
        get(&a, "message.code").as_string().as_deref(),
        Some("gsi_online_incomplete")
    );
    let e = gsi_online_reply("@W427".into()).unwrap();
    assert_eq!(
        get(&e, "message.code").as_string().as_deref(),
        Some("gsi_online_code")
    );
}
