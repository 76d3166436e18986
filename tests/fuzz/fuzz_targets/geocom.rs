//! GeoCOM and GSI Online replies on arbitrary bytes: a reply's meaning or a message, never
//! a panic; a calibration run's prism step fed the bytes' lines as replies (and missing
//! replies) ends measured or failed within its attempts, never with a point it was not
//! given.
#![no_main]
use inclinocal::instrument::geocom::{parse_reply, rpc};
use inclinocal::instrument::geocom_report::report_reply;
use inclinocal::instrument::run::{PrismSettings, PrismStep, Protocol};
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
        if step.finished() {
            break;
        }
    }
});
