//! The tool's JSON shapes through serde: the coefficient-set file, the share/autosave
//! state and the data set read back what was written, and malformed files are refused
//! with the member's name.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::{Dataset, PoseInput, Reading, RollPitch};
use inclinocal::files::coefficient_set::CoefficientSet;
use inclinocal::files::share::ShareState;

fn err<T: serde::de::DeserializeOwned + std::fmt::Debug>(text: &str) -> String {
    serde_json::from_str::<T>(text).unwrap_err().to_string()
}

#[test]
fn malformed_files_name_the_member() {
    let e = err::<CoefficientSet>(
        r#"{"format":"inclinocal-coefficients","version":"1","model":"M2","parameters":{}}"#,
    );
    assert!(
        e.starts_with("invalid type: string \"1\", expected u32"),
        "{e}"
    );
    let e = err::<CoefficientSet>(
        r#"{"format":"inclinocal-coefficients","version":1,"parameters":{}}"#,
    );
    assert!(e.starts_with("missing field `model`"), "{e}");
    let e = err::<CoefficientSet>(
        r#"{"format":"inclinocal-coefficients","version":1,"model":"M3","parameters":{"K":[[1,0],[0]]}}"#,
    );
    assert!(
        e.starts_with("invalid length 1, expected an array of length 2"),
        "{e}"
    );
    let e = err::<ShareState>(r#"{"options":{"frame":"sideways"}}"#);
    assert!(
        e.starts_with("unknown variant `sideways`, expected `three_point` or `four_point`"),
        "{e}"
    );
}

#[test]
fn a_reading_is_one_pair_or_the_other() {
    let r: Reading = serde_json::from_str(r#"{"tilt_x_deg":1,"tilt_y_deg":-2}"#).unwrap();
    assert_eq!(
        r,
        Reading::Tilts {
            tilt_x_deg: 1.0,
            tilt_y_deg: -2.0
        }
    );
    let e = err::<Reading>(r#"{"roll_deg":1}"#);
    assert!(e.starts_with("missing field `pitch_deg`"), "{e}");
    let e = err::<Reading>(r#"{"roll":1}"#);
    assert!(
        e.starts_with("a reading needs roll_deg and pitch_deg"),
        "{e}"
    );
    let e = err::<Reading>(r#"{"roll_deg":"a","pitch_deg":0}"#);
    assert!(
        e.starts_with("invalid type: string \"a\", expected f64"),
        "{e}"
    );
}

#[test]
fn numeric_pose_ids_become_their_shortest_text() {
    let p: PoseInput =
        serde_json::from_str(r#"{"id":2.5,"inclinometer":{"roll_deg":0,"pitch_deg":0}}"#).unwrap();
    assert_eq!(&*p.id, "2.5");
    let p: PoseInput =
        serde_json::from_str(r#"{"id":7,"inclinometer":{"roll_deg":0,"pitch_deg":0}}"#).unwrap();
    assert_eq!(&*p.id, "7");
    assert!(
        err::<PoseInput>(r#"{"inclinometer":{"roll_deg":0,"pitch_deg":0}}"#)
            .starts_with("missing field `id`")
    );
}

#[test]
fn datasets_and_states_read_back_what_was_written() {
    let ds = Dataset {
        poses: vec![PoseInput {
            id: "p\"1".into(),
            reflectors: None,
            reference: Some(RollPitch {
                roll_deg: -0.1,
                pitch_deg: 1e-9,
            }),
            inclinometer: Reading::Tilts {
                tilt_x_deg: 0.3,
                tilt_y_deg: -89.0,
            },
            excluded: true,
            reading_stats: None,
            derived_reflector: None,
        }],
        ..Dataset::default()
    };
    let text = serde_json::to_string(&ds).unwrap();
    // Absent members are left out, the settings sit beside the poses.
    assert_eq!(
        text,
        r#"{"poses":[{"id":"p\"1","reference":{"roll_deg":-0.1,"pitch_deg":1e-9},"inclinometer":{"tilt_x_deg":0.3,"tilt_y_deg":-89.0},"excluded":true}]}"#
    );
    assert_eq!(serde_json::from_str::<Dataset>(&text).unwrap(), ds);
    let mut state = ShareState {
        v: 1,
        mode: "fit".into(),
        points: "1a 0 0 0\n".into(),
        ..ShareState::default()
    };
    state.options.excluded = vec!["3".into()];
    state.options.settings.tolerance_deg = Some(0.05);
    let text = serde_json::to_string(&state).unwrap();
    assert!(
        text.contains(r#""reading_kind":"angles","readings_format":"auto","log":{"frame68_decimals":null,"spread_deg":0.05,"min_duration_s":3.0,"interval_s":0.1,"edits":[]},"tolerance_deg":0.05,"excluded":["3"]"#),
        "{text}"
    );
    assert_eq!(serde_json::from_str::<ShareState>(&text).unwrap(), state);
}

#[test]
fn a_fitted_coefficient_set_reads_back_and_gives_the_same_coefficients() {
    let input = inclinocal::input::TextInput {
        readings: inclinocal::examples::PAPER_TABLE2_READINGS.into(),
        references: inclinocal::examples::PAPER_TABLE2_REFERENCES.into(),
        ..Default::default()
    };
    let (ds, _) = inclinocal::input::dataset_from_text(&input);
    let report = inclinocal::report::calibrate(&ds);
    for m in &report.models {
        let set = m.coefficient_set.clone().expect("every model fits Table 2");
        let text = serde_json::to_string_pretty(&set).unwrap();
        let back: CoefficientSet = serde_json::from_str(&text).unwrap();
        assert_eq!(back, set, "{}", m.id);
        assert_eq!(back.coefficients().unwrap(), set.coefficients().unwrap());
    }
}

// proptest is a native-only dev-dependency.
mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// Any text, JSON-like or not, is read or refused by the typed readers, never a
        /// panic.
        #[test]
        fn any_text_is_read_or_refused(s in "[\\[\\]{}\",:0-9eE.+\\-a-z\\\\ ]{0,64}") {
            let _ = serde_json::from_str::<CoefficientSet>(&s);
            let _ = serde_json::from_str::<ShareState>(&s);
            let _ = serde_json::from_str::<Dataset>(&s);
        }
    }
}

/// The coefficient file: version 3 written (fit statistics as `{ roll_deg, pitch_deg }`,
/// the shape of every roll–pitch pair, and how its readings are read), versions 2 (no
/// `readings`) and 1 (`[roll, pitch]`) still read to the same values and coefficients,
/// other versions refused by name.
#[test]
fn coefficient_files_of_version_1_to_3_are_read_and_3_is_written() {
    use inclinocal::examples::{PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES};
    use inclinocal::files::coefficient_set::VERSION;
    use inclinocal::input::{dataset_from_text, TextInput};
    let (ds, _) = dataset_from_text(&TextInput {
        readings: PAPER_TABLE2_READINGS.into(),
        references: PAPER_TABLE2_REFERENCES.into(),
        ..TextInput::default()
    });
    let report = inclinocal::report::calibrate(&ds);
    let set = report.models[2].coefficient_set.clone().expect("M2 fitted");
    assert_eq!(VERSION, 3);
    let written: serde_json::Value = serde_json::to_value(&set).unwrap();
    assert_eq!(written["version"], 3);
    assert_eq!(written["readings"]["reading_kind"], "angles");
    assert_eq!(written["readings"]["reading_unit"], "deg");
    assert_eq!(written["readings"]["axis_order"], "roll_pitch");
    // As version 2 wrote it: no `readings`.
    let mut v2 = written.clone();
    v2["version"] = 2.into();
    v2.as_object_mut().unwrap().remove("readings");
    let read: CoefficientSet = serde_json::from_value(v2).unwrap();
    assert_eq!(read.readings, None);
    assert_eq!(read.coefficients().unwrap(), set.coefficients().unwrap());
    let rms = set.fit.as_ref().unwrap().rms_deg.unwrap();
    assert_eq!(written["fit"]["rms_deg"]["roll_deg"], rms.roll_deg);
    assert_eq!(written["fit"]["rms_deg"]["pitch_deg"], rms.pitch_deg);
    // The same file as version 1 wrote it.
    let mut v1 = written.clone();
    v1["version"] = 1.into();
    v1.as_object_mut().unwrap().remove("readings");
    for k in ["rms_deg", "max_abs_deg", "loo_rms_deg", "loo_max_abs_deg"] {
        let p = &written["fit"][k];
        v1["fit"][k] = serde_json::json!([p["roll_deg"], p["pitch_deg"]]);
    }
    let read: CoefficientSet = serde_json::from_value(v1).unwrap();
    assert_eq!(read.fit, set.fit);
    assert_eq!(read.coefficients().unwrap(), set.coefficients().unwrap());
    // Neither shape of a statistic: refused.
    let mut odd = written.clone();
    odd["fit"]["rms_deg"] = serde_json::json!({"roll": 1, "pitch": 2});
    assert!(serde_json::from_value::<CoefficientSet>(odd).is_err());
    // Version 4: read, then refused with the versions this tool reads.
    let mut v4 = written;
    v4["version"] = 4.into();
    let e = serde_json::from_value::<CoefficientSet>(v4)
        .unwrap()
        .coefficients()
        .unwrap_err();
    assert_eq!(e.code, "set_version");
    assert!(
        e.message.contains("reads versions 1, 2 and 3"),
        "{}",
        e.message
    );
}
