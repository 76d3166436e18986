//! Leica GSI-8/16 words.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let mut problems = Vec::new();
    let _ = inclinocal::points::gsi::looks_like_gsi(&text);
    let _ = inclinocal::points::gsi::parse_gsi(&text, &mut problems);
});
