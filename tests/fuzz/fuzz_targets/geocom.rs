//! GeoCOM and GSI Online replies on arbitrary bytes: a reply's meaning or a message, never
//! a panic; a calibration run's prism step fed the bytes' lines as replies (and missing
//! replies) ends measured or failed within its attempts, never with a point it was not
//! given nor with a value no instrument can give (a slope distance outside 0 < d ≤
//! 10 km, V outside 0 ≤ V < 2π, |Hz| ≥ 2π, anything not finite), its transaction ids
//! within 0…32767; Connect fed the same lines ends, within its stages.
#![no_main]
use inclinocal::instrument::geocom::{parse_reply, rpc};
use inclinocal::instrument::geocom_report::report_reply;
use inclinocal::instrument::connect::{ConnectSettings, ConnectStage, ConnectStep};
use inclinocal::instrument::run::{PrismSettings, PrismStep, Protocol, Stage};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = parse_reply(&text);
    for procedure in [rpc::GET_SIMPLE_MEA, rpc::GET_COORDINATE, rpc::DO_MEASURE] {
        let _ = report_reply(&text, procedure);
    }
    let first = data.first().copied().unwrap_or(0);
    let settings = PrismSettings {
        protocol: if first & 1 == 0 { Protocol::Geocom } else { Protocol::GsiOnline },
        aim_rad: (first & 2 != 0).then_some([1.0, 1.5]),
        atr: first & 4 != 0,
        coordinates: first & 8 != 0,
        max_attempts: u32::from(first >> 4),
        terminator: "\r\n".into(),
    };
    let mut step = PrismStep::start(settings, u32::from(first));
    // An empty line stands for a reply that did not come.
    for line in text.lines().take(64) {
        step = step.reply((!line.is_empty()).then_some(line));
        assert!(step.point.is_none() || step.finished());
        assert!(step.transaction <= 32_767);
        if step.finished() {
            break;
        }
    }
    if step.stage == Stage::Done {
        let p = step.point.expect("a measured prism has its point");
        assert!(p.iter().all(|v| v.is_finite() && v.abs() <= 1e8), "{p:?}");
        if let Some([hz, v, d]) = step.polar {
            let tau = std::f64::consts::TAU;
            assert!(d > 0.0 && d <= 10_000.0 && (0.0..tau).contains(&v) && hz.abs() < tau, "{hz} {v} {d}");
        }
    }
    let mut connect = ConnectStep::start(
        ConnectSettings {
            protocol: if first & 1 == 0 { Protocol::Geocom } else { Protocol::GsiOnline },
            atr: first & 4 != 0,
            terminator: "\r\n".into(),
        },
        u32::from(first),
    );
    // Each line a reply, an ignored line or none: Connect ends within its stages and its
    // ignored-line limit.
    for line in text.lines().take(1000) {
        connect = connect.reply((!line.is_empty()).then_some(line));
        if connect.stage == ConnectStage::Done {
            break;
        }
    }
    assert!(connect.transaction <= 32_767);
});
