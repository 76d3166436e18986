//! Sensor logs as readings: any text read as a log (times, directions, X/Y frames, 68
//! hex, numbers), with points to pair with, any settings and plateau edits.
#![no_main]
use inclinocal::sensor_log::settings::PlateauEdit;
use inclinocal::input::{dataset_and_preview, TextInput, TextOptions};
use inclinocal::sensor_log::settings::{LogOptions, ReadingsFormat};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    let text = String::from_utf8_lossy(rest);
    let (readings, points) = match text.split_once('|') {
        Some((a, b)) => (a.to_string(), b.to_string()),
        None => (text.to_string(), String::new()),
    };
    let f = f64::from(flags);
    let plateau = usize::from(flags % 7);
    let edits = match flags % 4 {
        0 => vec![],
        1 => vec![PlateauEdit::merge(plateau)],
        2 => vec![PlateauEdit::split(plateau, Some(f / 3.0)), PlateauEdit::drop(plateau + 1)],
        _ => vec![PlateauEdit::split(plateau, None)],
    };
    let options = TextOptions {
        readings_format: if flags & 0x80 == 0 { ReadingsFormat::Log } else { ReadingsFormat::Auto },
        log: LogOptions {
            // Detected, or set to 2 or 3.
            frame68_decimals: [None, Some(2), Some(3), None][usize::from(flags >> 6 & 1) + usize::from(flags & 1) * 2],
            spread_deg: [0.05, 1e-9, 5.0, -1.0][usize::from(flags >> 2 & 3)],
            min_duration_s: [3.0, 0.0, 0.05, f64::NAN][usize::from(flags >> 4 & 3)],
            interval_s: 0.1,
            edits,
        },
        ..TextOptions::default()
    };
    let (ds, _, _) = dataset_and_preview(&TextInput {
        points,
        readings,
        options,
        ..TextInput::default()
    });
    let _ = inclinocal::report::calibrate(&ds);
});
