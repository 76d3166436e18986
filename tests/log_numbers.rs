//! Every number form a sensor writes in an `X=` / `Y=` frame is read right or refused with
//! a problem that quotes it, by the core's one number reader (the lines of the issue the
//! field found: a decimal comma, an exponent, a leading sign, a value no tilt can have).
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::problem::Input;
use inclinocal::sensor_log::parse::parse_log;
use inclinocal::text::units::AngleUnit;

fn read(text: &str) -> (Vec<[f64; 2]>, Vec<inclinocal::problem::Problem>) {
    let mut problems = Vec::new();
    let log = parse_log(text, 3, AngleUnit::Deg, Input::Readings, &mut problems);
    (log.samples.iter().map(|s| s.values).collect(), problems)
}

#[test]
fn sensor_numbers_are_read_whole() {
    for (line, want) in [
        ("X=+1,500 Y=-2,500", [1.5, -2.5]),
        ("X=+1.500E-01 Y=+2.5e-1", [0.15, 0.25]),
        ("X=+00.430, Y=-00.120", [0.43, -0.12]),
        ("X: -1.2 Y: 3.4", [-1.2, 3.4]),
        ("X=+00.430Y=-00.120", [0.43, -0.12]),
        ("X=0.43° Y=-0.12°", [0.43, -0.12]),
    ] {
        let (samples, problems) = read(&format!("{line}\n"));
        assert!(problems.is_empty(), "{line}: {problems:?}");
        assert_eq!(samples.len(), 1, "{line}");
        for (got, want) in samples[0].iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{line}: {got} vs {want}");
        }
    }
}

#[test]
fn a_number_that_is_not_one_or_no_tilt_is_refused_and_quoted() {
    for (line, code, quoted) in [
        ("X=1e308 Y=0", "log_value_no_tilt", "1e308"),
        ("X=+95.0 Y=0", "log_value_no_tilt", "+95.0"),
        ("X=1,5.0 Y=1", "log_value_mixed_marks", "1,5.0"),
        ("X=1.2.3 Y=1", "log_value_unreadable", "1.2.3"),
        ("X=12a4 Y=1", "log_value_unreadable", "12a4"),
        ("X=0 Y=--1", "log_value_unreadable", "--1"),
    ] {
        let (samples, problems) = read(&format!("{line}\n"));
        assert!(samples.is_empty(), "{line}: {samples:?}");
        assert_eq!(problems.len(), 1, "{line}: {problems:?}");
        assert_eq!(problems[0].code, code, "{line}");
        assert!(
            problems[0].message.contains(quoted),
            "{line}: {}",
            problems[0].message
        );
        assert_eq!(problems[0].line, Some(1));
    }
}

// The frame's value against the core's number reader, for any token of the characters a
// number may hold (tests/fuzz/fuzz_targets/log_numbers.rs runs the same under libFuzzer).
mod against_the_number_reader {
    use super::*;
    use inclinocal::text::table::{parse_number, Separator};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]
        #[test]
        fn the_sample_is_the_number_reader_s_or_none(token in "[0-9+\\-.,eE]{0,12}") {
            let (samples, problems) = read(&format!("X={token} Y=0.5\n"));
            let want = parse_number(token.strip_suffix(',').unwrap_or(&token), Separator::Whitespace)
                .ok()
                .filter(|v| v.abs() < 90.0);
            match (want, samples.first()) {
                (Some(v), Some(s)) => prop_assert_eq!(s[0], v),
                (None, None) => prop_assert!(!problems.is_empty()),
                (w, s) => prop_assert!(false, "{}: the number reader says {:?}, the log took {:?}", token, w, s),
            }
        }
    }
}
