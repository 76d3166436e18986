//! One prism's GeoCOM and GSI Online steps (`inclinocal::instrument::run`), line by
//! line as the GeoCOM reference and the GSI Online description write them: the requests
//! with their transaction ids, a motorised prism's turn and ATR, retries and their end,
//! late replies ignored, warnings kept, failures without values, the station setup's
//! coordinates, and the directions to turn to.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::instrument::run::{direction_of, PrismSettings, PrismStep, Protocol, Stage};

fn geocom(aim: Option<[f64; 2]>, atr: bool) -> PrismStep {
    PrismStep::start(
        PrismSettings {
            protocol: Protocol::Geocom,
            aim_rad: aim,
            atr,
            coordinates: false,
            max_attempts: 2,
            terminator: "\r\n".into(),
        },
        0,
    )
}

#[test]
fn a_motorised_prism_turns_centres_measures_and_reads() {
    let s = geocom(Some([1.0, 1.5]), true);
    assert_eq!(
        s.send.as_deref(),
        Some("%R1Q,9027,1:1.000000000,1.500000000,0,1,0\r\n")
    );
    let s = s.reply(Some("%R1P,0,1:0"));
    assert_eq!(
        s.send.as_deref(),
        Some("%R1Q,9037,2:0.007853982,0.007853982,0\r\n")
    );
    let s = s.reply(Some("%R1P,0,2:0"));
    assert_eq!(s.send.as_deref(), Some("%R1Q,2008,3:1,1\r\n"));
    let s = s.reply(Some("%R1P,0,3:0"));
    assert_eq!(s.send.as_deref(), Some("%R1Q,2108,4:5000,1\r\n"));
    // Hz 90°, V 90°, 10 m: 10 m east, level with the instrument.
    let s = s.reply(Some("%R1P,0,4:0,1.5707963268,1.5707963268,10.000"));
    assert_eq!(s.stage, Stage::Done);
    let p = s.point.unwrap();
    assert!((p[0] - 10.0).abs() < 1e-9 && p[1].abs() < 1e-9 && p[2].abs() < 1e-9);
}

#[test]
fn a_late_reply_is_ignored_and_a_timeout_retried_then_given_up() {
    let s = geocom(None, false).reply(None);
    assert_eq!(s.send.as_deref(), Some("%R1Q,2008,2:1,1\r\n"));
    assert_eq!(s.said[0].code, "run_no_reply");
    // The first attempt's reply, arriving late, is not the second's.
    let s = s.reply(Some("%R1P,0,1:0"));
    assert!(s.ignored && s.send.is_none() && s.stage == Stage::Measure);
    let s = s.reply(None);
    assert_eq!(s.stage, Stage::Failed);
    let codes: Vec<_> = s.said.iter().map(|m| m.code).collect();
    assert_eq!(codes, ["run_no_reply", "run_gave_up"]);
}

#[test]
fn a_warning_keeps_the_values_and_no_prism_fails_without_values() {
    let s = geocom(None, false).reply(Some("%R1P,0,1:0"));
    let s = s.reply(Some("%R1P,0,2:1284,0.5,1.6,20.0"));
    assert_eq!(s.stage, Stage::Done);
    assert_eq!(s.said[0].code, "geocom_return");
    let s = geocom(None, true).reply(Some("%R1P,0,1:8710"));
    assert_eq!(s.stage, Stage::Failed);
    assert!(s.point.is_none() && s.send.is_none());
    // Only the angles: no distance, so no point.
    let s = geocom(None, false).reply(Some("%R1P,0,1:0"));
    let s = s.reply(Some("%R1P,0,2:1285,0.5,1.6,0"));
    assert_eq!(s.stage, Stage::Failed);
    assert!(s.point.is_none());
}

#[test]
fn gsi_online_measures_in_one_request() {
    let s = PrismStep::start(
        PrismSettings {
            protocol: Protocol::GsiOnline,
            aim_rad: None,
            atr: false,
            coordinates: false,
            max_attempts: 3,
            terminator: "\r".into(),
        },
        0,
    );
    assert_eq!(s.send.as_deref(), Some("GET/M/WI21/WI22/WI31\r"));
    let s = s.reply(Some(
        "*21.324+0000000009000000 22.324+0000000009000000 31..00+0000000000010000",
    ));
    assert_eq!(s.stage, Stage::Done, "{:?}", s.said);
    let p = s.point.unwrap();
    assert!((p[0] - 10.0).abs() < 1e-6, "{p:?}");
    let s = PrismStep::start(s.settings.clone(), 0).reply(Some("@W127"));
    assert_eq!(s.stage, Stage::Failed);
}

#[test]
fn coordinates_come_from_the_instruments_setup() {
    let mut s = geocom(None, false);
    s.settings.coordinates = true;
    let s = s.reply(Some("%R1P,0,1:0"));
    assert_eq!(s.send.as_deref(), Some("%R1Q,2108,2:5000,1\r\n"));
    let s = s.reply(Some("%R1P,0,2:0,0.5,1.6,20.0"));
    assert_eq!(s.send.as_deref(), Some("%R1Q,2082,3:5000,1\r\n"));
    let s = s.reply(Some("%R1P,0,3:0,500012.3412,3000021.118,20.1021,0,0,0,0,0"));
    assert_eq!(s.stage, Stage::Done);
    assert_eq!(s.point, Some([500_012.341_2, 3_000_021.118, 20.102_1]));
    // The direction to turn to later is the instrument's own.
    assert_eq!(s.polar, Some([0.5, 1.6, 20.0]));
    // Without a distance the instrument has no coordinates: nothing taken.
    let mut f = geocom(None, false);
    f.settings.coordinates = true;
    let f = f
        .reply(Some("%R1P,0,1:0"))
        .reply(Some("%R1P,0,2:0,0.5,1.6,20.0"))
        .reply(Some("%R1P,0,3:1285,0,0,0"));
    assert_eq!(f.stage, Stage::Failed);
    assert!(f.point.is_none());
}

#[test]
fn directions_point_back_at_the_points() {
    let [hz, v] = direction_of([3.0, -4.0, 1.0]).unwrap();
    // Clockwise from north: east of south.
    assert!((hz - (3.0f64).atan2(-4.0).rem_euclid(std::f64::consts::TAU)).abs() < 1e-12);
    assert!((v - (5.0f64).atan2(1.0)).abs() < 1e-12);
    assert!(direction_of([0.0, 0.0, 0.0]).is_none());
    assert!(direction_of([f64::NAN, 0.0, 1.0]).is_none());
}
