//! Readings and reference angles in every unit, including repeated samples.
#![no_main]
use inclinocal::text::units::AngleUnit;
use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::readings::ReadingKind;
use libfuzzer_sys::fuzz_target;

const UNITS: [AngleUnit; 6] = [
    AngleUnit::Deg,
    AngleUnit::Gon,
    AngleUnit::Dms,
    AngleUnit::DddMmss,
    AngleUnit::Mrad,
    AngleUnit::Arcsec,
];

fuzz_target!(|data: &[u8]| {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    let text = String::from_utf8_lossy(rest);
    let (readings, references) = match text.split_once('|') {
        Some((a, b)) => (a.to_string(), b.to_string()),
        None => (text.to_string(), text.to_string()),
    };
    let options = TextOptions {
        reading_unit: UNITS[(flags % 6) as usize],
        reference_unit: UNITS[((flags / 6) % 6) as usize],
        reading_kind: if flags & 0x80 == 0 {
            ReadingKind::Angles
        } else {
            ReadingKind::Tilts
        },
        ..TextOptions::default()
    };
    let (ds, _) = dataset_from_text(&TextInput {
        readings,
        references,
        options,
        ..TextInput::default()
    });
    let _ = inclinocal::report::calibrate(&ds);
});
