//! Points text (table and GSI) through the whole text pipeline and the report.
#![no_main]
use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::points::{ColumnOrder, PointsFormat};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    let text = String::from_utf8_lossy(rest);
    let options = TextOptions {
        points_format: [PointsFormat::Auto, PointsFormat::Table, PointsFormat::Gsi]
            [(flags % 3) as usize],
        columns: if flags & 4 == 0 {
            ColumnOrder::ENH
        } else {
            ColumnOrder::NEH
        },
        reflectors: if flags & 8 == 0 { 3 } else { 4 },
        ..TextOptions::default()
    };
    let input = TextInput {
        points: text.to_string(),
        readings: "1 0.1 0.2\n2 1 1\nP1 0 0\n1a 0 0\n".into(),
        options,
        ..TextInput::default()
    };
    let (ds, _) = dataset_from_text(&input);
    let _ = inclinocal::report::calibrate(&ds);
});
