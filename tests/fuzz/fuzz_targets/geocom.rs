//! GeoCOM replies on arbitrary bytes: a reply's meaning or a message, never a panic.
#![no_main]
use inclinocal::instrument::geocom::{parse_reply, rpc};
use inclinocal::instrument::geocom_report::report_reply;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = parse_reply(&text);
    for procedure in [rpc::GET_SIMPLE_MEA, rpc::GET_COORDINATE, rpc::DO_MEASURE] {
        let _ = report_reply(&text, procedure);
    }
});
