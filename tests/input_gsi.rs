//! Leica GSI-8 and GSI-16 fixtures written for these tests from the format description.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_and_preview, TextInput, TextOptions};
use inclinocal::points::gsi::{looks_like_gsi, parse_gsi};

#[test]
fn gsi8_metres_negative_heights_and_units_codes() {
    // Units 0 (mm → 3 decimals), 6 (4 decimals), 8 (5 decimals); a negative height.
    let text = "\
110001+0000001a 81..00+00515836 82..00+00525871 83..00-00003079
110002+0000001b 81..06+05159360 82..06+05258710 83..06-00030790
110003+0000001c 81..08+51583600 82..08+52587100 83..08+00307900
";
    let mut problems = Vec::new();
    let pts = parse_gsi(text, &mut problems);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(pts.len(), 3);
    assert_eq!(pts[0].id, "1a");
    assert_eq!(pts[0].enh, [Some(515.836), Some(525.871), Some(-3.079)]);
    assert_eq!(pts[1].enh, [Some(515.936), Some(525.871), Some(-3.079)]);
    assert_eq!(pts[2].enh, [Some(515.836), Some(525.871), Some(3.079)]);
}

#[test]
fn gsi16_blocks_feet_and_several_blocks_on_one_line() {
    // GSI-16 with `*`; units 1 (ft, 3 decimals) and 7 (ft, 4 decimals); two blocks on a line.
    let text = "*110010+000000000000P7-A 81..01+0000000001000000 82..07+0000000020000000 83..01-0000000000010000 *110011+000000000000P7-B 81..00+0000003000123456 82..00+0000001000654321 83..00+0000000000020000\n";
    let mut problems = Vec::new();
    let pts = parse_gsi(text, &mut problems);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(pts.len(), 2);
    assert_eq!(pts[0].id, "P7-A");
    let e = pts[0].enh[0].unwrap();
    assert!((e - 1000.0 * 0.3048).abs() < 1e-9);
    assert!((pts[0].enh[1].unwrap() - 2000.0 * 0.3048).abs() < 1e-9);
    assert!((pts[0].enh[2].unwrap() + 10.0 * 0.3048).abs() < 1e-9);
    // Grid coordinates beyond GSI-8's range survive in GSI-16.
    assert_eq!(pts[1].enh[0], Some(3_000_123.456));
}

#[test]
fn malformed_words_are_named_and_unknown_words_skipped() {
    let text = "110001+0000001a 21.322+03496940 81..00+00515836 82..03+00525871 83..00+0000307\n110002+0000001b 51..1.+0000+000 81..00+0051x836\n";
    let mut problems = Vec::new();
    let pts = parse_gsi(text, &mut problems);
    assert_eq!(pts.len(), 2);
    let msgs: Vec<String> = problems
        .iter()
        .map(|p| {
            format!(
                "{}:{}:{}",
                p.line.unwrap(),
                p.field.clone().unwrap(),
                p.message
            )
        })
        .collect();
    assert!(
        msgs.iter()
            .any(|m| m.starts_with("1:word 4:units code '3'")),
        "{msgs:?}"
    );
    assert!(
        msgs.iter()
            .any(|m| m.starts_with("1:word 5:") && m.contains("truncated")),
        "{msgs:?}"
    );
    assert!(
        msgs.iter()
            .any(|m| m.starts_with("2:word 3:") && m.contains("not a number")),
        "{msgs:?}"
    );
    // Word 51 (prism constant) on line 2 is unknown to us and skipped silently.
    assert!(!msgs.iter().any(|m| m.starts_with("2:word 2")), "{msgs:?}");
    assert_eq!(msgs.len(), 3);
}

#[test]
fn gsi_points_flow_into_poses_and_the_preview() {
    let text = "\
110001+0000001a 81..00+00100000 82..00+00200000 83..00+00010000
110002+0000001b 81..00+00100400 82..00+00200000 83..00+00010000
110003+0000001c 81..00+00100000 82..00+00200000 83..00+00010400
";
    assert!(looks_like_gsi(text));
    assert!(!looks_like_gsi("1a 100 200 10"));
    let input = TextInput {
        points: text.into(),
        readings: "1 0 0\n".into(),
        options: TextOptions {
            reflectors: 3,
            ..TextOptions::default()
        },
        ..TextInput::default()
    };
    let (ds, problems, preview) = dataset_and_preview(&input);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(preview.points_format, "gsi8");
    assert_eq!(preview.groups[0].lines, [Some(1), Some(2), Some(3), None]);
    assert_eq!(ds.poses[0].reflectors.unwrap().b, [100.4, 200.0, 10.0]);
}
