//! The float reader against std's, bit for bit, on any text (and on the text with an
//! exponent appended, to reach the far ends of the range).
#![no_main]
use libfuzzer_sys::fuzz_target;

fn check(text: &str) {
    let ours = inclinocal::decimal::read_f64(text);
    let std = text.parse::<f64>().ok();
    match (ours, std) {
        (Some(a), Some(b)) => assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "{text:?}: {a:e} vs {b:e}"),
        (None, None) => {}
        _ => panic!("{text:?}: ours {ours:?}, std {std:?}"),
    }
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    check(&text);
    if let Some((&e, rest)) = data.split_last() {
        let digits: String = String::from_utf8_lossy(rest).chars().filter(|c| c.is_ascii_digit() || *c == '.').collect();
        check(&format!("{digits}e{}", e as i32 * 3 - 384));
    }
});
