//! The JSON layer of the boundary and the files: the parser against hand-written
//! expectations, refusals of malformed text, the writer's escapes and numbers, and the
//! typed readers' messages. (Values compared exactly: parsing and shortest printing of
//! f64 are exact by construction.)

use inclinocal::coefficient_set::CoefficientSet;
use inclinocal::dataset::{Dataset, PoseInput, Reading};
use inclinocal::json::{self, from_str, parse, to_string, Value, MAX_DEPTH};
use inclinocal::problem::Problem;
use inclinocal::share::ShareState;

#[test]
fn parses_every_kind_of_value() {
    let v = parse(r#" { "a": [1, -2.5e3, 0.1, true, false, null], "b": {"c": "x\"\\\/\n\u00e9\ud83d\ude00"} } "#)
        .unwrap();
    let a = v.get("a").unwrap();
    assert_eq!(
        a,
        &Value::Arr(vec![
            Value::Num(1.0),
            Value::Num(-2500.0),
            Value::Num(0.1),
            Value::Bool(true),
            Value::Bool(false),
            Value::Null
        ])
    );
    assert_eq!(
        v.get("b").unwrap().get("c"),
        Some(&Value::Str("x\"\\/\né😀".into()))
    );
    // A repeated key: the last value wins, as in JSON.parse.
    assert_eq!(
        parse(r#"{"k":1,"k":2}"#).unwrap().get("k"),
        Some(&Value::Num(2.0))
    );
}

#[test]
fn refuses_malformed_text_with_the_offset() {
    for bad in [
        "",
        "{",
        "[1,]",
        "{\"a\" 1}",
        "{a:1}",
        "01x",
        "1.",
        "-",
        "1e",
        "\"abc",
        "\"a\nb\"",
        "nul",
        "[1] 2",
        "\"\\x\"",
        "\"\\u12\"",
        "{\"a\":1,}",
        "+1",
        ".5",
        "NaN",
        "Infinity",
    ] {
        let e = parse(bad).expect_err(bad);
        assert!(e.starts_with("invalid JSON at byte "), "{bad}: {e}");
    }
    let deep_ok = "[".repeat(MAX_DEPTH) + &"]".repeat(MAX_DEPTH);
    assert!(parse(&deep_ok).is_ok());
    let too_deep = "[".repeat(MAX_DEPTH + 2) + &"]".repeat(MAX_DEPTH + 2);
    assert!(parse(&too_deep).unwrap_err().contains("nested too deeply"));
    // A million brackets neither overflow the stack nor take long.
    assert!(parse(&"[".repeat(1_000_000)).is_err());
}

#[test]
fn writes_escapes_and_shortest_numbers() {
    let v = Value::Obj(vec![
        ("s".into(), Value::Str("a\"b\\c\n\t\u{1}é".into())),
        (
            "n".into(),
            Value::Arr(vec![
                Value::Num(0.1),
                Value::Num(-1.0),
                Value::Num(1e-7),
                Value::Num(f64::NAN),
            ]),
        ),
    ]);
    assert_eq!(
        to_string(&v),
        r#"{"s":"a\"b\\c\n\t\u0001é","n":[0.1,-1.0,1e-7,null]}"#
    );
    // Whatever is written reads back to the same tree (NaN aside, written as null).
    for x in [0.1 + 0.2, 1.0 / 3.0, 123456.789e300, -5e-324, 2f64.powi(60)] {
        let back = parse(&to_string(&Value::Num(x))).unwrap();
        assert_eq!(back, Value::Num(x));
    }
}

#[test]
fn typed_readers_name_the_field_and_what_was_found() {
    let e = from_str::<CoefficientSet>(
        r#"{"format":"inclinocal-coefficients","version":"1","model":"M2","parameters":{}}"#,
    )
    .unwrap_err();
    assert_eq!(
        e,
        "version: expected a whole number 0 … u32::MAX, found a string"
    );
    let e = from_str::<CoefficientSet>(
        r#"{"format":"inclinocal-coefficients","version":1,"parameters":{}}"#,
    )
    .unwrap_err();
    assert_eq!(e, "missing field `model`");
    let e = from_str::<CoefficientSet>(
        r#"{"format":"inclinocal-coefficients","version":1,"model":"M3","parameters":{"K":[[1,0],[0]]}}"#,
    )
    .unwrap_err();
    assert_eq!(e, "parameters: K: item 2: expected 2 items, found 1");
    let e = from_str::<ShareState>(r#"{"options":{"frame":"sideways"}}"#).unwrap_err();
    assert_eq!(
        e,
        "options: frame: unknown value \"sideways\": expected one of three_point, four_point"
    );
}

#[test]
fn a_dataset_reads_pose_by_pose_and_names_the_bad_ones() {
    let v = parse(
        r#"{"poses":[
            {"id":1,"reference":{"roll_deg":1,"pitch_deg":2},"inclinometer":{"roll_deg":1.1,"pitch_deg":2.1}},
            {"id":"X","inclinometer":{"roll_deg":"a","pitch_deg":0}},
            {"inclinometer":{"tilt_x_deg":1,"tilt_y_deg":2}}
        ],"tolerance_deg":"wide","rigid_tolerance_mm":3}"#,
    )
    .unwrap();
    let mut problems: Vec<Problem> = Vec::new();
    let ds = json::dataset_lenient(&v, &mut problems);
    assert_eq!(ds.poses.len(), 1);
    assert_eq!(
        &*ds.poses[0].id, "1",
        "numeric ids become their shortest text"
    );
    assert_eq!(
        ds.poses[0].inclinometer,
        Reading::Angles {
            roll_deg: 1.1,
            pitch_deg: 2.1
        }
    );
    assert_eq!(
        ds.settings.tolerance_deg, None,
        "a malformed setting keeps its default"
    );
    assert_eq!(ds.settings.rigid_tolerance_mm, Some(3.0));
    let msgs: Vec<String> = problems
        .iter()
        .map(|p| format!("{} | {}", p.pose.clone().unwrap_or_default(), p.message))
        .collect();
    assert_eq!(
        msgs,
        [
            "X | pose 2 is malformed: inclinometer: roll_deg: expected a number, found a string",
            "#3 | pose 3 is malformed: missing field `id`",
            " | tolerance_deg is malformed (tolerance_deg: expected a number, found a string); the default is used",
        ]
    );
}

#[test]
fn datasets_and_states_read_back_what_was_written() {
    let ds = Dataset {
        poses: vec![PoseInput {
            id: "p\"1".into(),
            reflectors: None,
            reference: Some(inclinocal::dataset::ReferenceAngles {
                roll_deg: -0.1,
                pitch_deg: 1e-9,
            }),
            inclinometer: Reading::Tilts {
                tilt_x_deg: 0.3,
                tilt_y_deg: -89.0,
            },
            excluded: true,
            reading_stats: None,
        }],
        ..Dataset::default()
    };
    assert_eq!(from_str::<Dataset>(&to_string(&ds)).unwrap(), ds);
    let mut state = ShareState {
        v: 1,
        mode: "fit".into(),
        points: "1a 0 0 0\n".into(),
        ..ShareState::default()
    };
    state.options.excluded = vec!["3".into()];
    state.options.settings.tolerance_deg = Some(0.05);
    assert_eq!(from_str::<ShareState>(&to_string(&state)).unwrap(), state);
}

// proptest is a native-only dev-dependency.
#[cfg(not(target_arch = "wasm32"))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    fn value() -> impl Strategy<Value = Value> {
        let leaf = prop_oneof![
            Just(Value::Null),
            any::<bool>().prop_map(Value::Bool),
            any::<f64>()
                .prop_filter("finite", |x| x.is_finite())
                .prop_map(Value::Num),
            ".{0,12}".prop_map(Value::Str),
        ];
        leaf.prop_recursive(4, 48, 6, |inner| {
            prop_oneof![
                prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Arr),
                prop::collection::vec((".{0,6}", inner), 0..6).prop_map(|m| {
                    // Unique keys: a repeated key reads back as its last value only.
                    let mut seen = std::collections::HashSet::new();
                    Value::Obj(
                        m.into_iter()
                            .filter(|(k, _)| seen.insert(k.clone()))
                            .collect(),
                    )
                }),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// Whatever is written reads back as the same tree (numbers exactly).
        #[test]
        fn written_json_reads_back(v in value()) {
            prop_assert_eq!(parse(&to_string(&v)).unwrap(), v);
        }

        /// Any text, JSON-like or not, is parsed or refused, never a panic; the typed
        /// readers of the files refuse or accept it the same way.
        #[test]
        fn any_text_is_parsed_or_refused(s in "[\\[\\]{}\",:0-9eE.+\\-a-z\\\\ ]{0,64}") {
            let _ = parse(&s);
            let _ = from_str::<CoefficientSet>(&s);
            let _ = from_str::<ShareState>(&s);
            let _ = from_str::<Dataset>(&s);
        }
    }
}
