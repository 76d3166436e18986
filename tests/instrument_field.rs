//! The total-station details a real instrument needs, line by line as the GeoCOM
//! reference manual, GeoComPy (`src/geocompy/geo/gctypes.py`, `aus.py`, `csv.py`) and
//! Leica's GSI format description write them: transaction ids within a signed 16-bit
//! number, ATR switched on at Connect, the instrument's name and serial number, the
//! positioning repeated on 8716 / 8709, the 3-character GSI word index, and replies no
//! instrument can give refused with the value named.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::instrument::connect::{ConnectSettings, ConnectStage, ConnectStep};
use inclinocal::instrument::geocom::{next_transaction, parse_reply};
use inclinocal::instrument::gsi_online::{online_reply, online_text};
use inclinocal::instrument::run::{PrismSettings, PrismStep, Protocol, Stage};

fn settings(protocol: Protocol, aim: Option<[f64; 2]>, atr: bool) -> PrismSettings {
    PrismSettings {
        protocol,
        aim_rad: aim,
        atr,
        coordinates: false,
        max_attempts: 3,
        terminator: "\r\n".into(),
    }
}

/// The id a request line carries (`%R1Q,2008,17:1,1` → 17).
fn id_of(line: &str) -> u32 {
    let head = line.split(':').next().unwrap();
    head.rsplit(',').next().unwrap().parse().unwrap()
}

#[test]
fn transaction_ids_stay_within_0_to_32767_and_a_negative_echo_is_the_same_id() {
    assert_eq!(next_transaction(0), 1);
    assert_eq!(next_transaction(32_766), 32_767);
    assert_eq!(next_transaction(32_767), 0);
    // 1000 prisms' worth of requests from id 32760: never above 32767.
    let mut last = 32_760;
    for _ in 0..1000 {
        let s = PrismStep::start(settings(Protocol::Geocom, None, false), last);
        let id = id_of(s.send.as_deref().unwrap());
        assert!(id <= 32_767, "id {id}");
        let s = s.reply(Some(&format!("%R1P,0,{id}:0")));
        assert_eq!(
            s.stage,
            Stage::Get,
            "the reply to id {id} is the request's own"
        );
        last = s.transaction;
    }
    // An instrument echoing a 16-bit id as negative: −32768 is 32768, −1 is 65535.
    assert_eq!(
        parse_reply("%R1P,0,-32768:0").unwrap().transaction,
        Some(32_768)
    );
    assert_eq!(
        parse_reply("%R1P,0,-1:0").unwrap().transaction,
        Some(65_535)
    );
    assert!(parse_reply("%R1P,0,-40000:0").is_err());
    // The step after 32767 is 0, and its reply read as its own.
    let s = PrismStep::start(settings(Protocol::Geocom, None, false), 32_767);
    assert_eq!(s.send.as_deref(), Some("%R1Q,2008,0:1,1\r\n"));
    assert_eq!(s.reply(Some("%R1P,0,0:0")).stage, Stage::Get);
}

#[test]
fn positioning_is_repeated_on_8716_and_8709_then_given_up() {
    for code in [8716, 8709] {
        let s = PrismStep::start(settings(Protocol::Geocom, Some([1.0, 1.5]), true), 0);
        assert!(s.send.as_deref().unwrap().starts_with("%R1Q,9027,1:"));
        let s = s.reply(Some(&format!("%R1P,0,1:{code}")));
        assert_eq!(s.stage, Stage::Position, "{code}: positioning again");
        assert!(s.send.as_deref().unwrap().starts_with("%R1Q,9027,2:"));
        let name = &s.said[0].params[1].1;
        assert!(name.starts_with("GRC_AUT_"), "{code}: {name}");
        let s = s.reply(Some(&format!("%R1P,0,2:{code}")));
        let s = s.reply(Some(&format!("%R1P,0,3:{code}")));
        assert_eq!(s.stage, Stage::Failed, "{code} three times: given up");
        assert!(s.point.is_none());
    }
}

#[test]
fn replies_no_instrument_can_give_fail_the_prism_with_the_value_named() {
    let get = |values: &str| {
        let s = PrismStep::start(settings(Protocol::Geocom, None, false), 0);
        let s = s.reply(Some("%R1P,0,1:0"));
        s.reply(Some(&format!("%R1P,0,2:0,{values}")))
    };
    for (values, named) in [
        ("0.5,1.5,-3.2", "-3.2"),
        ("0.5,1.5,0", "0"),
        ("0.5,7,25.0", "7"),
        ("100,1.5,25.0", "100"),
        ("0.5,1.5,1e308", "1e308"),
        ("0.5,1.5,20000", "20000"),
    ] {
        let s = get(values);
        assert_eq!(s.stage, Stage::Failed, "{values}");
        assert!(s.point.is_none(), "{values}");
        let m = &s.said[0];
        assert_eq!(m.code, "run_value_impossible", "{values}");
        let value: f64 = m
            .params
            .iter()
            .find(|(k, _)| *k == "value")
            .unwrap()
            .1
            .parse()
            .unwrap();
        assert_eq!(
            value,
            named.parse::<f64>().unwrap(),
            "{values}: {}",
            m.message
        );
    }
    // In range: measured (V just under 2π, Hz negative within a turn, 10 km).
    assert_eq!(get("-6.2,6.28,10000").stage, Stage::Done);
    // NaN values are named as unreadable, not counted as readable.
    let s = get("NaN,NaN,NaN");
    assert_eq!(s.said[0].code, "geocom_values");
    assert!(
        s.said[0].message.contains("0 finite"),
        "{}",
        s.said[0].message
    );
    // GSI Online: a negative distance (31..00-00025123) fails with its value.
    let s = PrismStep::start(settings(Protocol::GsiOnline, None, false), 0);
    let s = s.reply(Some("21.322+10000000 22.322+09500000 31..00-00025123"));
    assert_eq!(s.stage, Stage::Failed);
    assert_eq!(s.said[0].code, "run_value_impossible");
}

#[test]
fn a_gsi_online_timeout_leaves_one_late_reply_to_drop() {
    let s = PrismStep::start(settings(Protocol::GsiOnline, None, false), 0);
    assert_eq!(s.unanswered, 1);
    let s = s.reply(None);
    assert_eq!(
        s.unanswered, 2,
        "the retry sent, the first still unanswered"
    );
    // The first attempt's reply arrives late: taken (the same prism, the same aim).
    let s = s.reply(Some("21.322+10000000 22.322+09500000 31..00+00025123"));
    assert_eq!(s.stage, Stage::Done);
    assert_eq!(
        s.unanswered, 1,
        "the retry's reply is still to come: to be dropped"
    );
    // Without a timeout nothing is left.
    let s = PrismStep::start(settings(Protocol::GsiOnline, None, false), 0)
        .reply(Some("21.322+10000000 22.322+09500000 31..00+00025123"));
    assert_eq!(s.unanswered, 0);
}

#[test]
fn the_gsi_word_index_is_three_characters() {
    // A 3-digit index 811 is not word 81; 21.322 is word 21; 11 and 41 carry a block number.
    let p =
        online_reply("21.322+10000000 22.322+09500000 31..00+00025123 811.00+00001000").unwrap();
    assert_eq!(p.slope_m, Some(25.123));
    let mut problems = Vec::new();
    let pts = inclinocal::points::gsi::parse_gsi(
        "110001+0000001a 81..00+00001000 82..00+00002000 83..00+00000300 811.00+00009999\n",
        &mut problems,
    );
    assert_eq!(pts.len(), 1);
    assert_eq!(pts[0].id, "1a");
    assert_eq!(pts[0].enh, [Some(1.0), Some(2.0), Some(0.3)]);
    assert_eq!(
        online_text("13....+00TCR305", 13).as_deref(),
        Some("TCR305")
    );
    assert_eq!(
        online_text("12....+00640054", 12).as_deref(),
        Some("640054")
    );
    assert_eq!(online_text("@W127", 12), None);
}

fn connect(protocol: Protocol, atr: bool) -> ConnectStep {
    ConnectStep::start(
        ConnectSettings {
            protocol,
            atr,
            terminator: "\r\n".into(),
        },
        0,
    )
}

#[test]
fn connect_switches_atr_on_and_reads_the_name_and_serial_number() {
    let s = connect(Protocol::Geocom, true);
    assert_eq!(s.send.as_deref(), Some("%R1Q,0,1:\r\n"));
    let s = s.reply(Some("%R1P,0,1:0"));
    assert!(s.link_ok);
    assert_eq!(s.send.as_deref(), Some("%R1Q,18005,2:1\r\n"));
    let s = s.reply(Some("%R1P,0,2:0"));
    assert_eq!(s.atr_on, Some(true));
    assert_eq!(s.send.as_deref(), Some("%R1Q,5004,3:\r\n"));
    let s = s.reply(Some("%R1P,0,3:0,\"TS16\""));
    assert_eq!(s.send.as_deref(), Some("%R1Q,5003,4:\r\n"));
    let s = s.reply(Some("%R1P,0,4:0,1234567"));
    assert_eq!(s.stage, ConnectStage::Done);
    assert_eq!(
        (s.name.as_deref(), s.serial.as_deref()),
        (Some("TS16"), Some("1234567"))
    );
    assert_eq!(s.transaction, 4);

    // An instrument without ATR: GRC_NOT_IMPL (5), said with what to do.
    let s = connect(Protocol::Geocom, true).reply(Some("%R1P,0,1:0"));
    let s = s.reply(Some("%R1P,0,2:5"));
    assert_eq!(s.atr_on, Some(false));
    assert_eq!(s.said[0].code, "connect_no_atr");
    assert!(
        s.said[0].message.contains("GRC_NOT_IMPL"),
        "{}",
        s.said[0].message
    );
    assert_eq!(s.stage, ConnectStage::Name);

    // Without ATR ticked, 18005 is not sent; no answer at all ends Connect, said.
    let s = connect(Protocol::Geocom, false).reply(Some("%R1P,0,1:0"));
    assert_eq!(s.send.as_deref(), Some("%R1Q,5004,2:\r\n"));
    let s = connect(Protocol::Geocom, false).reply(None);
    assert!(!s.link_ok && s.stage == ConnectStage::Done);
    assert_eq!(s.said[0].code, "connect_no_answer");

    // GSI Online: the type (WI13) then the serial number (WI12).
    let s = connect(Protocol::GsiOnline, true);
    assert_eq!(s.send.as_deref(), Some("GET/I/WI13\r\n"));
    let s = s.reply(Some("13....+00TCR305"));
    assert_eq!(s.send.as_deref(), Some("GET/I/WI12\r\n"));
    let s = s.reply(Some("12....+00640054"));
    assert_eq!(s.stage, ConnectStage::Done);
    assert_eq!(
        (s.name.as_deref(), s.serial.as_deref()),
        (Some("TCR305"), Some("640054"))
    );
}
