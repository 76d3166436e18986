//! Parsing pasted text: separators, decimal commas, headers, grouping, problems.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::Reading;
use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::points::groups::split_pose_letter;
use inclinocal::points::ColumnOrder;
use inclinocal::problem::Problem;
use inclinocal::readings::ReadingKind;
use inclinocal::text::table::{parse_number, split_text, Separator};

fn parse(
    points: &str,
    readings: &str,
    options: TextOptions,
) -> (inclinocal::dataset::Dataset, Vec<Problem>) {
    dataset_from_text(&TextInput {
        points: points.into(),
        readings: readings.into(),
        references: String::new(),
        options,
    })
}

#[test]
fn separators_are_detected() {
    assert_eq!(split_text("1a\t1\t2\t3").separator, Separator::Tab);
    assert_eq!(split_text("1a;1,5;2;3").separator, Separator::Semicolon);
    assert_eq!(split_text("1a,1.5,2,3").separator, Separator::Comma);
    assert_eq!(split_text("1a 1,5 2 3").separator, Separator::Whitespace);
    assert_eq!(
        *split_text("1a   1.5  2 3").rows[0].fields,
        ["1a", "1.5", "2", "3"]
    );
}

#[test]
fn numbers_with_decimal_comma_and_bad_numbers() {
    assert_eq!(parse_number("1,5", Separator::Whitespace), Ok(1.5));
    assert_eq!(parse_number("-0,25", Separator::Tab), Ok(-0.25));
    assert!(parse_number("1.234,5", Separator::Tab)
        .unwrap_err()
        .message
        .contains("mixes"));
    assert!(parse_number("NaN", Separator::Tab)
        .unwrap_err()
        .message
        .contains("not a finite"));
    assert!(parse_number("inf", Separator::Tab)
        .unwrap_err()
        .message
        .contains("not a finite"));
    assert!(parse_number("12a", Separator::Tab)
        .unwrap_err()
        .message
        .contains("not a number"));
    assert_eq!(parse_number("1e-3", Separator::Tab), Ok(0.001));
}

#[test]
fn pose_letters_from_ids() {
    assert_eq!(split_pose_letter("1a"), Some(("1", 0)));
    assert_eq!(split_pose_letter("P1-a"), Some(("P1", 0)));
    assert_eq!(split_pose_letter("P1_A"), Some(("P1", 0)));
    assert_eq!(split_pose_letter("3.b"), Some(("3", 1)));
    assert_eq!(split_pose_letter("12D"), Some(("12", 3)));
    assert_eq!(split_pose_letter("a"), None);
    assert_eq!(split_pose_letter("101"), None);
    assert_eq!(split_pose_letter("1e"), None);
}

const FOUR: &str = "\
Point\tE\tN\tH
1a\t100.000\t200.000\t10.000
1b\t100.400\t200.000\t10.000
1c\t100.000\t200.000\t10.400
1d\t100.400\t200.000\t10.400
2a\t100.000\t200.000\t10.000
2b\t100.400\t200.000\t10.000
2c\t100.000\t200.010\t10.400
2d\t100.400\t200.010\t10.400
";

#[test]
fn excel_paste_with_header_grouped_by_id() {
    let (ds, problems) = parse(FOUR, "1\t0\t0\n2\t1.4\t0\n", TextOptions::default());
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(ds.poses.len(), 2);
    let r = ds.poses[1].reflectors.unwrap();
    assert_eq!(r.c, [100.0, 200.01, 10.4]);
    assert_eq!(r.d, Some([100.4, 200.01, 10.4]));
}

#[test]
fn neh_columns_are_mapped_to_enh() {
    let text = "1a 200 100 10\n1b 200 100.4 10\n1c 200 100 10.4\n";
    let opts = TextOptions {
        columns: ColumnOrder::NEH,
        reflectors: 3,
        ..TextOptions::default()
    };
    let (ds, problems) = parse(text, "1 0 0\n", opts);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(ds.poses[0].reflectors.unwrap().b, [100.4, 200.0, 10.0]);
}

#[test]
fn ids_without_letters_are_grouped_by_order() {
    let text =
        "101,0,0,0\n102,0.4,0,0\n103,0,0,0.4\n104,0,0,0\n105,0.4,0,0\n106,0,0.01,0.4\n107,1,1,1\n";
    let opts = TextOptions {
        reflectors: 3,
        ..TextOptions::default()
    };
    let (ds, problems) = parse(text, "1 0 0\n2 0 0\n", opts);
    assert_eq!(ds.poses.len(), 2);
    assert_eq!(&*ds.poses[1].id, "2");
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert_eq!(problems[0].line, Some(7));
    assert!(problems[0].message.contains("left over"));
}

#[test]
fn problems_name_line_pose_and_field() {
    let text = "1a 0 0 0\n1b 0.4 0 x\n1c 0 0 0.4\n1a 5 5 5\n";
    let opts = TextOptions {
        reflectors: 3,
        ..TextOptions::default()
    };
    let (ds, problems) = parse(text, "1 0 0\n1 0 0\n9 1 1\n", opts);
    let find = |s: &str| problems.iter().find(|p| p.message.contains(s)).cloned();
    let bad_h = find("'x' is not a number").expect("bad H");
    assert_eq!((bad_h.line, bad_h.field.as_deref()), (Some(2), Some("H")));
    let dup = find("given twice").expect("duplicate reflector");
    assert_eq!(dup.line, Some(4));
    let missing = find("reflector(s) b missing").expect("missing b");
    assert_eq!(missing.pose.as_deref(), Some("1"));
    // Repeated readings of a pose are samples to average, not an error.
    assert!(!problems
        .iter()
        .any(|p| p.input == Some(inclinocal::problem::Input::Readings)
            && p.message.contains("twice")));
    let orphan = find("reading has no reference").expect("orphan reading");
    assert_eq!(orphan.pose.as_deref(), Some("9"));
    assert!(ds.poses.is_empty());
}

#[test]
fn tilts_and_leading_zero_ids_match() {
    let opts = TextOptions {
        reading_kind: ReadingKind::Tilts,
        ..TextOptions::default()
    };
    let (ds, problems) = dataset_from_text(&TextInput {
        readings: "01 0.5 -0.25\n".into(),
        references: "1 0 0\n".into(),
        options: opts,
        ..TextInput::default()
    });
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(
        ds.poses[0].inclinometer,
        Reading::Tilts {
            tilt_x_deg: 0.5,
            tilt_y_deg: -0.25
        }
    );
}

#[test]
fn comments_blank_lines_and_crlf() {
    let t = split_text("# header comment\r\n\r\n1 2 3\r\n// another\r\n4 5 6");
    assert_eq!(t.rows.len(), 2);
    assert_eq!(t.rows[0].line, 3);
    assert_eq!(t.rows[1].line, 5);
}

#[test]
fn empty_input_gives_no_poses_and_a_report_still_computes() {
    let (ds, problems) = parse("", "", TextOptions::default());
    assert!(ds.poses.is_empty() && problems.is_empty());
    let r = inclinocal::report::calibrate(&ds);
    assert!(r.problems[0].message.contains("at least 2"));
    assert!(r.models.iter().all(|m| !m.ok));
}

#[test]
fn angle_units_are_converted_to_degrees() {
    use inclinocal::text::units::{parse_angle, AngleUnit};
    let t = Separator::Tab;
    assert_eq!(parse_angle("100", AngleUnit::Gon, t), Ok(90.0));
    assert!(
        (parse_angle("-1°25′58.4″", AngleUnit::Dms, t).unwrap()
            + (1.0 + 25.0 / 60.0 + 58.4 / 3600.0))
            .abs()
            < 1e-12
    );
    assert!((parse_angle("2d30m0s", AngleUnit::Dms, t).unwrap() - 2.5).abs() < 1e-12);
    assert!(
        (parse_angle("-1.25584", AngleUnit::DddMmss, t).unwrap()
            + (1.0 + 25.0 / 60.0 + 58.4 / 3600.0))
            .abs()
            < 1e-9
    );
    assert!((parse_angle("1000", AngleUnit::Mrad, t).unwrap() - 57.29577951308232).abs() < 1e-12);
    assert_eq!(parse_angle("3600", AngleUnit::Arcsec, t), Ok(1.0));
    assert!(parse_angle("1.75", AngleUnit::DddMmss, t)
        .unwrap_err()
        .message
        .contains("below 60"));
    assert!(parse_angle("1°75′", AngleUnit::Dms, t).is_err());
    let (ds, problems) = dataset_from_text(&TextInput {
        readings: "1 100 -50\n".into(),
        references: "1 0°30′ 0\n".into(),
        options: TextOptions {
            reading_unit: AngleUnit::Gon,
            reference_unit: AngleUnit::Dms,
            ..TextOptions::default()
        },
        ..TextInput::default()
    });
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(
        ds.poses[0].inclinometer,
        Reading::Angles {
            roll_deg: 90.0,
            pitch_deg: -45.0
        }
    );
    assert_eq!(ds.poses[0].reference.unwrap().roll_deg, 0.5);
}

#[test]
fn repeated_readings_are_averaged_with_an_outlier_rule() {
    let mut log = String::new();
    for (i, v) in [0.10, 0.12, 0.11, 0.09, 0.10, 0.11, 5.0].iter().enumerate() {
        log.push_str(&format!("P1 {v} {}\n", 1.0 + i as f64 * 0.001));
    }
    log.push_str("P2 2 2\n");
    let (ds, problems) = dataset_from_text(&TextInput {
        readings: log,
        references: "P1 0 0\nP2 1 1\n".into(),
        ..TextInput::default()
    });
    assert!(problems.is_empty(), "{problems:?}");
    let st = ds.poses[0].reading_stats.unwrap();
    assert_eq!((st.count, st.rejected), (6, 1));
    // Independent: mean and sample std of the six kept roll values.
    let kept = [0.10, 0.12, 0.11, 0.09, 0.10, 0.11];
    let mean = kept.iter().sum::<f64>() / 6.0;
    let std = (kept.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 5.0).sqrt();
    let Reading::Angles { roll_deg, .. } = ds.poses[0].inclinometer else {
        panic!()
    };
    assert!((roll_deg - mean).abs() < 1e-12);
    assert!(
        (st.std_deg[0] - std).abs() < 1e-12 && (st.se_deg[0] - std / 6f64.sqrt()).abs() < 1e-12
    );
    assert!(ds.poses[1].reading_stats.is_none());
}

#[test]
fn a_value_in_another_unit_says_which_unit_to_choose() {
    let (_, problems) = dataset_from_text(&TextInput {
        readings: "1\t-2°37'22.8\"\t0.5\n2\t1.5g\t0.2\n3\tx\t0\n".into(),
        references: "1\t0\t0\n2\t0\t0\n3\t0\t0\n".into(),
        ..TextInput::default()
    });
    // (Each pose is then also without a reading.)
    let codes: Vec<(&str, Option<usize>)> = problems
        .iter()
        .filter(|p| p.line.is_some())
        .map(|p| (p.code, p.line))
        .collect();
    assert_eq!(
        codes,
        [
            ("unit_looks_dms", Some(1)),
            ("unit_looks_gon", Some(2)),
            ("number_unreadable", Some(3))
        ],
        "{problems:?}"
    );
    assert!(
        problems[0].message.ends_with("choose the unit d°m′s″"),
        "{}",
        problems[0].message
    );
    // With the unit chosen, the same text reads.
    let (_, problems) = dataset_from_text(&TextInput {
        readings: "1\t-2°37'22.8\"\t0.5\n".into(),
        references: "1\t0\t0\n".into(),
        options: TextOptions {
            reading_unit: inclinocal::text::units::AngleUnit::Dms,
            ..TextOptions::default()
        },
        ..TextInput::default()
    });
    assert!(problems.is_empty(), "{problems:?}");
}

/// `parse_points` is public: a reflector count other than 3 or 4 (0 made `chunks` panic,
/// 5 or more indexed past the four slots) is read as 4, never a panic.
#[test]
fn points_by_order_with_any_reflector_count_do_not_panic() {
    use inclinocal::points::read::parse_points;
    use inclinocal::points::{Grouping, PointsOptions};
    use inclinocal::points::{PointsFormat, XyAxes};
    let text = "1 0 0 0\n2 1 0 0\n3 0 0 1\n4 1 0 1\n5 0 0 0\n";
    for (per_pose, poses) in [(0, 1), (3, 1), (4, 1), (5, 1), (usize::MAX, 1)] {
        let opts = PointsOptions {
            order: ColumnOrder::ENH,
            format: PointsFormat::Table,
            xy: XyAxes::XNorth,
            per_pose,
        };
        let mut problems = Vec::new();
        let parsed = parse_points(text, &opts, &mut problems);
        assert_eq!(parsed.grouping, Grouping::ByOrder);
        assert_eq!(parsed.poses.len(), poses, "per_pose {per_pose}");
        // Groups of 4 (of 3 when asked): the left-over points are one problem, naming
        // how many.
        let left = if per_pose == 3 { "2" } else { "1" };
        let said: Vec<_> = problems
            .iter()
            .filter(|p| p.code == "points_left_over")
            .collect();
        assert_eq!(said.len(), 1, "per_pose {per_pose}");
        assert_eq!(said[0].params[0].1, left, "per_pose {per_pose}");
        assert!(parsed.poses[0]
            .slots
            .iter()
            .take(if per_pose == 3 { 3 } else { 4 })
            .all(Option::is_some));
    }
}

#[test]
fn quoted_csv_fields_are_read_as_their_content() {
    // A spreadsheet's CSV export quotes its fields: "1.1" is 1.1, not 1.1″ of arc (the
    // reader advised "choose the unit d°m′s″").
    let t = split_text("\"1\",\"-0.7486\",\"-2.1073\"\n\"2\",\"1.1\",\"0.5\"\n");
    assert_eq!(t.separator, Separator::Comma);
    assert_eq!(*t.rows[1].fields, ["2", "1.1", "0.5"]);
    let t = split_text("\"id\";\"x\";\"y\"\n\"1\";\"1,1\";\"0,5\"\n");
    assert_eq!(t.separator, Separator::Semicolon);
    assert_eq!(*t.rows[1].fields, ["1", "1,1", "0,5"]);
    assert_eq!(parse_number(t.rows[1].fields[1], t.separator), Ok(1.1));
    // A lone quote is not a quoting: still refused as before.
    assert_eq!(*split_text("1 \"1.1 2").rows[0].fields, ["1", "\"1.1", "2"]);
}
