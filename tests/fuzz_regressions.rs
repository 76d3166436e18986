//! Regression tests for crashes found by the fuzz targets (tests/fuzz); each crashing
//! input is also kept as a seed in tests/fuzz/seeds/<target>/.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::report::calibrate;

/// Found by the `calibrate` fuzz target (crash-fa1ac8c0…, kept in tests/fuzz/seeds):
/// reflector coordinates near f64's range overflowed inside the frame and reached the
/// σ propagation as NaN (a debug assertion fired). Now the frame refuses them.
#[test]
fn fuzz_regression_overflowing_reflector_coordinates() {
    use inclinocal::dataset::{
        Dataset, FrameKind, PoseInput, Reading, Reflectors, Settings, SurveyAccuracy,
    };
    let pose = PoseInput {
        id: "1".into(),
        reflectors: Some(Reflectors {
            a: [8.7e6, 2.9443408311761637e286, 5.8204],
            b: [-2.6012600295648037e154, -3.184, -3.1e6],
            c: [8e5, 5e6, -1.04e7],
            d: Some([-4.1452, -1.17e7, -2.7947]),
        }),
        reference: None,
        inclinometer: Reading::Angles {
            roll_deg: -4.2e6,
            pitch_deg: -4.2e6,
        },
        excluded: false,
        reading_stats: None,
        derived_reflector: None,
    };
    let settings = Settings {
        frame: Some(FrameKind::FourPoint),
        survey: Some(SurveyAccuracy {
            angle_sigma_arcsec: 8.6e6,
            distance_sigma_mm: 1.57014e-319,
            distance_ppm: 0.0,
            distance_m: 0.0,
            station_enh: Some([0.0; 3]),
            point_sigma_mm: None,
            distance_random_mm: None,
        }),
        ..Settings::default()
    };
    let r = calibrate(&Dataset {
        poses: vec![pose],
        settings,
    });
    assert!(r.poses[0].reference.is_none());
    assert!(
        r.poses[0]
            .problems
            .iter()
            .any(|p| p.message.contains("too large to compute with")),
        "{:?}",
        r.poses[0].problems
    );
}

/// Found by the `coefficient_set` fuzz target (crash-02d95d5c…, kept in
/// tests/fuzz/seeds): a coefficient of `…e1222…` was read as infinity, written back as
/// `null` and then refused, so a set read from a file did not survive its own round
/// trip. JSON has no infinity: numbers beyond f64's range are refused (serde_json does).
#[test]
fn fuzz_regression_number_beyond_f64_range() {
    use inclinocal::files::coefficient_set::CoefficientSet;
    let text = r#"{"format":"in","version":1,"model":"M3","angle_unit":"gon","parameters":{"K":[[0,0.0222e1222],[-0.02,4.99]],"b":[0.1,-0.2]}}"#;
    let err = serde_json::from_str::<CoefficientSet>(text)
        .unwrap_err()
        .to_string();
    assert!(err.contains("number out of range"), "{err}");
    // The largest finite numbers are still read, and sets with them round-trip.
    let ok = text.replace("0.0222e1222", "1.7976931348623157e308");
    let set: CoefficientSet = serde_json::from_str(&ok).unwrap();
    let again: CoefficientSet =
        serde_json::from_str(&serde_json::to_string(&set).unwrap()).unwrap();
    assert_eq!(again, set);
}
