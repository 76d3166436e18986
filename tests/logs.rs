//! Sensor logs as readings, from `tests/fixtures/logs/` (see its README): a 12-pose
//! calibration recorded in every supported log format gives the same report as the same
//! samples typed per pose; the plateaus, their pairing and the problems a log can have.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_and_preview, Preview, TextInput, TextOptions};
use inclinocal::problem::Problem;
use inclinocal::readings::ReadingKind;
use inclinocal::report::calibrate;
use inclinocal::sensor_log::settings::PlateauEdit;
use inclinocal::sensor_log::settings::{LogOptions, ReadingsFormat};
use std::path::Path;

fn fixture(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/logs")
            .join(name),
    )
    .unwrap()
}

fn options(log: LogOptions) -> TextOptions {
    TextOptions {
        reading_kind: ReadingKind::Tilts,
        log,
        ..TextOptions::default()
    }
}

fn read(
    readings: &str,
    opts: TextOptions,
) -> (inclinocal::dataset::Dataset, Vec<Problem>, Preview) {
    dataset_and_preview(&TextInput {
        points: fixture("points.txt"),
        readings: readings.into(),
        references: String::new(),
        options: opts,
    })
}

fn codes(p: &[Problem]) -> Vec<&str> {
    p.iter().map(|p| p.code).collect()
}

/// The report's numbers as JSON text, without what says where the readings came from.
fn report_json(ds: &inclinocal::dataset::Dataset) -> serde_json::Value {
    serde_json::to_value(calibrate(ds)).unwrap()
}

#[test]
fn every_log_format_gives_the_report_of_its_samples_typed_per_pose() {
    for (log, format, times, expected_problems) in [
        (
            "xy-frames.log",
            "xy_frames",
            "clock",
            vec!["log_lines_skipped"],
        ),
        (
            "frame68-sscom.log",
            "frame68",
            "clock",
            vec!["frame68_checksum"],
        ),
        (
            "frame68-txrx.log",
            "frame68",
            "interval",
            vec!["frame68_garbage"],
        ),
        (
            "numbers.csv",
            "numbers",
            "column",
            vec!["log_lines_skipped"],
        ),
    ] {
        let decimals = if log == "frame68-txrx.log" { 3 } else { 2 };
        let opts = options(LogOptions {
            frame68_decimals: Some(decimals),
            ..LogOptions::default()
        });
        let (from_log, problems, preview) = read(&fixture(log), opts.clone());
        assert_eq!(codes(&problems), expected_problems, "{log}: {problems:?}");
        let lp = preview.log.as_ref().expect("read as a log");
        let v = serde_json::to_value(lp).unwrap();
        assert_eq!(
            (v["format"].as_str(), v["times"].as_str()),
            (Some(format), Some(times)),
            "{log}"
        );
        assert_eq!(lp.plateaus.len(), 12, "{log}");
        assert!(lp.paired, "{log}");
        assert_eq!(
            lp.plateaus
                .iter()
                .map(|p| p.pose.clone().unwrap())
                .collect::<Vec<_>>(),
            (1..=12).map(|k| k.to_string()).collect::<Vec<_>>()
        );
        // Every plateau holds the 40 samples of its hold (pose 5 of the SSCOM log lost
        // the frame whose checksum failed) and none of the moves.
        let counts: Vec<usize> = lp.plateaus.iter().map(|p| p.count + p.rejected).collect();
        let lost = usize::from(log == "frame68-sscom.log");
        let want: Vec<usize> = (0..12)
            .map(|k| if k == 4 { 40 - lost } else { 40 })
            .collect();
        assert_eq!(counts, want, "{log}");

        let by_pose = fixture(
            &log.replace(".log", ".by-pose.txt")
                .replace(".csv", ".by-pose.txt"),
        );
        let (typed, typed_problems, typed_preview) = read(&by_pose, opts);
        assert!(typed_problems.is_empty(), "{typed_problems:?}");
        assert!(typed_preview.log.is_none());
        assert_eq!(from_log.poses.len(), 12);
        assert_eq!(from_log, typed, "{log}: the data sets differ");
        assert_eq!(report_json(&from_log), report_json(&typed), "{log}");
    }
}

#[test]
fn the_mismatched_plateaus_of_a_bumped_pose_are_a_problem_until_merged() {
    let bumpy = fixture("bumpy.csv");
    let (ds, problems, preview) = read(&bumpy, options(LogOptions::default()));
    let lp = preview.log.unwrap();
    // The knock splits pose 7's hold in two: 13 plateaus for 12 poses, nothing paired,
    // and one problem, not twelve "no reading" ones.
    assert_eq!(lp.plateaus.len(), 13);
    assert!(!lp.paired);
    assert!(lp.plateaus.iter().all(|p| p.pose.is_none()));
    assert_eq!(
        codes(&problems),
        vec!["log_lines_skipped", "log_count_mismatch"]
    );
    assert!(problems[1]
        .message
        .contains("13 stationary plateau(s) and 12 pose(s)"));
    assert!(ds.poses.is_empty());
    // Merged, the bump's samples are in pose 7 and the outlier rule takes them out.
    let merged = LogOptions {
        edits: vec![PlateauEdit::merge(7)],
        ..LogOptions::default()
    };
    let (ds, problems, preview) = read(&bumpy, options(merged));
    let lp = preview.log.unwrap();
    assert_eq!(codes(&problems), vec!["log_lines_skipped"]);
    assert_eq!(lp.plateaus.len(), 12);
    assert_eq!(ds.poses.len(), 12);
    let p7 = &lp.plateaus[6];
    assert_eq!((p7.count + p7.rejected, p7.rejected), (80, 3), "{p7:?}");
    // Against the generator's true tilts (the drift of 0.01°/min over the 8 s hold adds
    // about 0.0007° to a mean; the noise 0.005°/√80 about 0.0006°): within 0.003°.
    let truth: Vec<Vec<f64>> = fixture("truth.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split('\t').skip(1).map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(truth.len(), 12);
    for (p, t) in lp.plateaus.iter().zip(&truth) {
        for a in 0..2 {
            assert!(
                (p.mean_deg[a] - t[a]).abs() < 0.003,
                "plateau {}: {:?} vs {t:?}",
                p.number,
                p.mean_deg
            );
        }
    }
    // Dropping a plateau instead leaves 12 as well, pairing the wrong ones: the user's
    // choice, shown pose by pose in the preview.
    let dropped = LogOptions {
        edits: vec![PlateauEdit::drop(8)],
        ..LogOptions::default()
    };
    let (_, _, preview) = read(&bumpy, options(dropped));
    assert!(preview.log.unwrap().paired);
}

#[test]
fn auto_tells_a_log_from_readings_per_pose_and_the_setting_overrides() {
    let (_, _, p) = read(
        &fixture("numbers.by-pose.txt"),
        options(LogOptions::default()),
    );
    assert!(p.log.is_none());
    // A CSV with a time header is a log; without it, numbers are not told from readings
    // per pose but by the setting.
    let (_, _, p) = read(&fixture("numbers.csv"), options(LogOptions::default()));
    assert!(p.log.is_some());
    let headless: String = fixture("numbers.csv")
        .lines()
        .skip(1)
        .map(|l| format!("{l}\n"))
        .collect();
    let (_, _, p) = read(&headless, options(LogOptions::default()));
    assert!(p.log.is_none());
    let as_log = TextOptions {
        readings_format: ReadingsFormat::Log,
        ..options(LogOptions::default())
    };
    let (ds, _, p) = read(&headless, as_log);
    assert!(p.log.unwrap().paired);
    assert_eq!(ds.poses.len(), 12);
    let as_poses = TextOptions {
        readings_format: ReadingsFormat::Poses,
        ..options(LogOptions::default())
    };
    let (_, problems, p) = read(&fixture("xy-frames.log"), as_poses);
    assert!(p.log.is_none());
    assert!(!problems.is_empty());
}

#[test]
fn bad_settings_and_edits_are_problems_with_the_defaults_used() {
    let opts = LogOptions {
        spread_deg: -1.0,
        min_duration_s: f64::NAN,
        interval_s: 0.0,
        frame68_decimals: Some(7),
        edits: vec![PlateauEdit::merge(12), PlateauEdit::drop(0)],
    };
    let (ds, problems, p) = read(&fixture("xy-frames.log"), options(opts));
    let c = codes(&problems);
    assert_eq!(
        c.iter().filter(|c| **c == "log_setting_invalid").count(),
        4,
        "{c:?}"
    );
    assert_eq!(
        c.iter().filter(|c| **c == "plateau_edit_invalid").count(),
        2,
        "{c:?}"
    );
    assert_eq!(p.log.unwrap().plateaus.len(), 12);
    assert_eq!(ds.poses.len(), 12);
}

#[test]
fn a_log_without_surveyed_poses_or_samples() {
    let (ds, problems, p) = dataset_and_preview(&TextInput {
        readings: fixture("xy-frames.log"),
        options: options(LogOptions::default()),
        ..TextInput::default()
    });
    assert!(ds.poses.is_empty());
    assert!(codes(&problems).contains(&"log_count_mismatch"));
    assert!(problems
        .iter()
        .any(|p| p.message.contains("12 stationary plateau(s) and 0 pose(s)")));
    assert_eq!(p.log.unwrap().plateaus.len(), 12);
    let (_, problems, p) = read("X=1\n[10:00:00] garbage\n", options(LogOptions::default()));
    let lp = p.log.unwrap();
    assert_eq!((lp.samples, lp.plateaus.len()), (0, 0));
    assert!(!codes(&problems).contains(&"log_count_mismatch"));
}

#[test]
fn the_68_decimal_point_is_detected_and_a_wrong_setting_is_named() {
    // The TX/RX log is of an SXX.XXX sensor; read as SXXX.XX its values reach 91.06°.
    let log = fixture("frame68-txrx.log");
    let (typed, _, _) = read(
        &fixture("frame68-txrx.by-pose.txt"),
        options(LogOptions::default()),
    );
    // Detected (the default): the same data set as the samples typed per pose, said.
    let (ds, problems, preview) = read(&log, options(LogOptions::default()));
    assert_eq!(codes(&problems), vec!["frame68_garbage"], "{problems:?}");
    let lp = preview.log.as_ref().unwrap();
    assert_eq!(lp.frame68_decimals, Some(3));
    assert_eq!(lp.notes[0].code, "frame68_decimals_detected");
    assert!(
        lp.notes[0].message.contains("91.06"),
        "{}",
        lp.notes[0].message
    );
    assert_eq!(lp.plateaus.len(), 12);
    assert_eq!(ds, typed);
    // Set to SXXX.XX: nonsense values are a problem naming the setting and the fix.
    let two = options(LogOptions {
        frame68_decimals: Some(2),
        ..LogOptions::default()
    });
    let (_, problems, preview) = read(&log, two);
    let p = problems
        .iter()
        .find(|p| p.code == "frame68_out_of_range")
        .expect("named");
    assert!(
        p.message.contains("68 decimal point") && p.message.contains("SXX.XXX"),
        "{}",
        p.message
    );
    assert_eq!(preview.log.unwrap().frame68_decimals, Some(2));
    // A SXXX.XX log with small values: both decimal points are in range; 2 stays.
    let (_, problems, preview) = read(
        &fixture("frame68-sscom.log"),
        options(LogOptions::default()),
    );
    assert_eq!(codes(&problems), vec!["frame68_checksum"]);
    let lp = preview.log.unwrap();
    assert_eq!(lp.frame68_decimals, Some(2));
    assert!(lp.notes.is_empty());
}
