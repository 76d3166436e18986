//! An `X=` / `Y=` frame's value against the core's number reader: the sample the log
//! takes is the number `parse_number` reads (a tilt, |v| < 90°), or there is no sample
//! and a problem quoting the value; never another number.
#![no_main]
use inclinocal::problem::Input;
use inclinocal::sensor_log::parse::parse_log;
use inclinocal::text::table::{parse_number, Separator};
use inclinocal::text::units::AngleUnit;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // A token of the characters a number may hold, from the input.
    let token: String = data
        .iter()
        .take(24)
        .map(|b| b"0123456789+-.,eE"[usize::from(*b) % 16] as char)
        .collect();
    let mut problems = Vec::new();
    let log = parse_log(&format!("X={token} Y=0.5\n"), 3, AngleUnit::Deg, Input::Readings, &mut problems);
    let want = parse_number(token.strip_suffix(',').unwrap_or(&token), Separator::Whitespace)
        .ok()
        .filter(|v| v.abs() < 90.0);
    match (want, log.samples.first()) {
        (Some(v), Some(s)) => assert_eq!(s.values[0], v, "{token}"),
        (None, None) => assert!(!problems.is_empty(), "{token}"),
        (w, s) => panic!("{token}: the number reader says {w:?}, the log took {s:?}"),
    }
});
