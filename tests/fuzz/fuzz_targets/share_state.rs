//! Share-link / autosave state JSON (after decompression): parsed with serde_json, validated, then run through the text pipeline when accepted.
#![no_main]
use inclinocal::input::{dataset_from_text, TextInput};
use inclinocal::files::share::{validate_state, ShareState};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(state) = serde_json::from_str::<ShareState>(text) else {
        return;
    };
    if validate_state(&state).is_ok() {
        let (ds, _) = dataset_from_text(&TextInput {
            points: state.points,
            readings: state.readings,
            references: state.references,
            options: state.options,
        });
        let _ = inclinocal::report::calibrate(&ds);
    }
});
