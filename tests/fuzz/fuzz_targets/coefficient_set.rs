//! Coefficient-set JSON: parsed with serde_json, validated,
//! then applied to readings and verified against a small data set.
#![no_main]
use inclinocal::apply::{correct, correct_text, ReadingIn};
use inclinocal::files::coefficient_set::CoefficientSet;
use inclinocal::dataset::{Dataset, PoseInput, Reading, RollPitch};
use inclinocal::text::units::AngleUnit;
use inclinocal::readings::ReadingKind;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(set) = serde_json::from_str::<CoefficientSet>(text) else {
        return;
    };
    // What is read writes back and reads again to the same set.
    let again: CoefficientSet =
        serde_json::from_str(&serde_json::to_string(&set).expect("written")).expect("round trip");
    assert!(again.model == set.model && again.version == set.version);
    let _ = set.coefficients();
    let readings = [
        ReadingIn {
            id: None,
            reading: Reading::Angles {
                roll_deg: 1.0,
                pitch_deg: -2.0,
            },
        },
        ReadingIn {
            id: None,
            reading: Reading::Tilts {
                tilt_x_deg: 89.9,
                tilt_y_deg: -0.1,
            },
        },
        ReadingIn {
            id: None,
            reading: Reading::Angles {
                roll_deg: f64::NAN,
                pitch_deg: 1e308,
            },
        },
    ];
    let _ = correct(&set, &readings);
    let _ = correct_text(&set, "a 1 2\nb 3 4\n", Some(ReadingKind::Angles), Some(AngleUnit::Gon));
    let poses = (0..3)
        .map(|i| PoseInput {
            id: i.to_string().into(),
            reflectors: None,
            reference: Some(RollPitch {
                roll_deg: i as f64,
                pitch_deg: 1.0 - i as f64,
            }),
            inclinometer: Reading::Angles {
                roll_deg: i as f64 + 0.1,
                pitch_deg: 1.0,
            },
            excluded: false,
            reading_stats: None,
            derived_reflector: None,
        })
        .collect();
    let _ = inclinocal::report::verify(
        &Dataset {
            poses,
            ..Dataset::default()
        },
        &set,
    );
});
