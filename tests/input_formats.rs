//! The point formats surveyors export, read from `tests/fixtures/formats/` (see its
//! README): every file gives the same reflectors in E, N, H as the plain table, and the
//! same report.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::Dataset;
use inclinocal::input::{dataset_and_preview, TextInput, TextOptions};
use inclinocal::points::{ColumnOrder, PointsFormat, XyAxes};
use inclinocal::problem::Problem;
use std::path::Path;

fn fixture(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/formats")
            .join(name),
    )
    .unwrap()
}

fn read(points: &str, options: TextOptions) -> (Dataset, Vec<Problem>, inclinocal::input::Preview) {
    dataset_and_preview(&TextInput {
        points: points.into(),
        readings: fixture("readings.txt"),
        references: String::new(),
        options,
    })
}

/// The reflectors of every pose, `[E, N, H]` of a, b, c, d.
fn reflectors(ds: &Dataset) -> Vec<[[f64; 3]; 4]> {
    ds.poses
        .iter()
        .map(|p| {
            let r = p.reflectors.expect("reflectors");
            [r.a, r.b, r.c, r.d.expect("d")]
        })
        .collect()
}

#[test]
fn every_format_lands_in_e_n_h_as_the_file_means_it() {
    let (want, problems, _) = read(&fixture("reference_enh.txt"), TextOptions::default());
    assert!(problems.is_empty(), "{problems:?}");
    let want = reflectors(&want);
    assert_eq!(want.len(), 6);
    assert!(
        want[0][0][0] > 5e5 && want[0][0][0] < 6e5,
        "E of a national grid"
    );
    for (file, format, columns) in [
        ("cass.dat", "cass", vec!["id", "code", "E", "N", "H"]),
        ("trimble_en.csv", "table", vec!["id", "E", "N", "H", "code"]),
        ("trimble_ne.csv", "table", vec!["id", "N", "E", "H", "code"]),
        ("header_cn.csv", "table", vec!["id", "code", "E", "N", "H"]),
        ("north_east_header.txt", "table", vec!["id", "N", "E", "H"]),
        ("xy_header.csv", "table", vec!["id", "N", "E", "H"]),
        (
            "south_nez.txt",
            "south",
            vec!["point line: id", "NEZ / ENZ: E, N, H by the tag"],
        ),
        (
            "sokkia_ne.sdr",
            "sdr33",
            vec!["5–20 id", "21–36 N", "37–52 E", "53–68 H"],
        ),
    ] {
        let (ds, problems, preview) = read(&fixture(file), TextOptions::default());
        assert!(problems.is_empty(), "{file}: {problems:?}");
        assert_eq!(preview.points_format, format, "{file}");
        assert_eq!(preview.points_columns, columns, "{file}");
        assert_eq!(reflectors(&ds), want, "{file}");
        // The preview says in words how the points were read, the handedness always.
        assert!(
            preview
                .points_read_as
                .iter()
                .any(|m| m.code == "handedness"),
            "{file}"
        );
    }
}

#[test]
fn the_column_order_setting_does_not_override_a_header() {
    let (want, _, _) = read(&fixture("reference_enh.txt"), TextOptions::default());
    let opts = TextOptions {
        columns: ColumnOrder::NEH,
        ..TextOptions::default()
    };
    let (ds, problems, preview) = read(&fixture("trimble_en.csv"), opts);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(reflectors(&ds), reflectors(&want));
    assert!(preview
        .points_read_as
        .iter()
        .any(|m| m.code == "columns_by_header"));
}

#[test]
fn bare_x_and_y_follow_the_setting_and_the_preview_says_so() {
    let (want, _, _) = read(&fixture("reference_enh.txt"), TextOptions::default());
    let (ds, _, preview) = read(&fixture("xy_header.csv"), TextOptions::default());
    assert_eq!(reflectors(&ds), reflectors(&want));
    assert!(preview
        .points_read_as
        .iter()
        .any(|m| m.code == "header_x_north"));
    // Read the other way, the file's X (here North) becomes E: a swapped grid, said.
    let opts = TextOptions {
        xy: XyAxes::XEast,
        ..TextOptions::default()
    };
    let (_, problems, preview) = read(&fixture("xy_header.csv"), opts);
    assert!(preview
        .points_read_as
        .iter()
        .any(|m| m.code == "header_x_east"));
    assert!(
        problems.iter().any(|p| p.code == "grid_swapped"),
        "{problems:?}"
    );
}

#[test]
fn a_format_can_be_chosen_and_is_then_used() {
    let opts = TextOptions {
        points_format: PointsFormat::Cass,
        ..TextOptions::default()
    };
    let (ds, problems, preview) = read(&fixture("cass.dat"), opts);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(preview.points_format, "cass");
    assert_eq!(ds.poses.len(), 6);
    // SDR33 chosen for a CASS file: it holds no SDR33 records, so no reflectors.
    let opts = TextOptions {
        points_format: PointsFormat::Sdr33,
        ..TextOptions::default()
    };
    let (ds, _, _) = read(&fixture("cass.dat"), opts);
    assert!(
        ds.poses.iter().all(|p| p.reflectors.is_none()),
        "no SDR records in a CASS file"
    );
}

#[test]
fn n_and_e_swapped_on_a_national_grid_is_said() {
    let opts = TextOptions {
        columns: ColumnOrder::NEH,
        ..TextOptions::default()
    };
    let (_, problems, _) = read(&fixture("reference_enh.txt"), opts);
    let swapped: Vec<_> = problems
        .iter()
        .filter(|p| p.code == "grid_swapped")
        .collect();
    assert_eq!(swapped.len(), 1, "{problems:?}");
    assert_eq!(swapped[0].input, Some(inclinocal::problem::Input::Points));
    // The right order: nothing said.
    let (_, problems, _) = read(&fixture("reference_enh.txt"), TextOptions::default());
    assert!(!problems.iter().any(|p| p.code == "grid_swapped"));
}

#[test]
fn mirrored_points_are_said_beside_the_model_unless_the_reversal_is_confirmed() {
    use inclinocal::report::calibrate;
    // Local coordinates (no national grid to check against), N and E swapped.
    let local: String = fixture("reference_enh.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<f64> = l.split('\t').skip(1).map(|v| v.parse().unwrap()).collect();
            let id = l.split('\t').next().unwrap();
            format!(
                "{id}\t{:.5}\t{:.5}\t{:.5}\n",
                f[0] - 512000.0,
                f[1] - 3401000.0,
                f[2]
            )
        })
        .collect();
    let (ds, problems, _) = read(&local, TextOptions::default());
    assert!(problems.is_empty(), "{problems:?}");
    let good = calibrate(&ds);
    assert!(!good
        .problems
        .iter()
        .any(|p| p.code.starts_with("implausible")));
    let opts = TextOptions {
        columns: ColumnOrder::NEH,
        ..TextOptions::default()
    };
    let (ds, problems, _) = read(&local, opts.clone());
    assert!(
        !problems.iter().any(|p| p.code == "grid_swapped"),
        "no grid here"
    );
    let r = calibrate(&ds);
    let m2 = r.models.iter().find(|m| m.id.as_str() == "M2").unwrap();
    let inclinocal::models::Parameters::M2(p) = m2.parameters.as_ref().unwrap() else {
        panic!()
    };
    assert!(
        (p.k1 + 1.0).abs() < 0.2,
        "the swap fits roll with k1 ≈ −1: {}",
        p.k1
    );
    assert_eq!(
        m2.implausible.as_ref().map(|m| m.code),
        Some("implausible_mirrored")
    );
    assert!(!m2.pass && r.recommended.is_none_or(|m| m.as_str() != "M2"));
    assert!(r.problems.iter().any(|p| p.code == "implausible_mirrored"));
    // Confirmed as a sensor really mounted reversed: a reflection is accepted.
    let mut opts = opts;
    opts.settings.sensor_reversed_confirmed = Some(true);
    let (ds, _, _) = read(&local, opts);
    let r = calibrate(&ds);
    assert!(!r.problems.iter().any(|p| p.code == "implausible_mirrored"));
    assert!(r.models.iter().all(|m| m.implausible.is_none()));
}

#[test]
fn three_of_four_reflectors_give_the_frame_and_two_do_not() {
    use inclinocal::report::calibrate;
    use inclinocal::synth::{generate, SynthParams};
    let d = generate(&SynthParams {
        point_sigma_mm: 0.0,
        raw_tilts: false,
        ..SynthParams::default()
    })
    .unwrap();
    let input = |points: String| TextInput {
        points,
        readings: d.readings_text.clone(),
        references: String::new(),
        options: TextOptions::default(),
    };
    let without = |ids: &[&str]| -> String {
        d.points_text
            .lines()
            .filter(|l| !ids.contains(&l.split('\t').next().unwrap()))
            .map(|l| format!("{l}\n"))
            .collect()
    };
    let (full, _) = inclinocal::input::dataset_from_text(&input(d.points_text.clone()));
    let want = calibrate(&full);
    for (missing, letter) in [("3a", 'a'), ("3b", 'b'), ("3c", 'c')] {
        let (ds, problems) = inclinocal::input::dataset_from_text(&input(without(&[missing])));
        assert!(problems.is_empty(), "{missing}: {problems:?}");
        let p = ds.poses.iter().find(|p| &*p.id == "3").unwrap();
        assert_eq!(p.derived_reflector, Some(letter));
        // A rectangle measured without noise: the computed reflector is the true one.
        let (r, f) = (p.reflectors.unwrap(), full.poses[2].reflectors.unwrap());
        for (got, truth) in [(r.a, f.a), (r.b, f.b), (r.c, f.c)] {
            assert!(
                (0..3).all(|k| (got[k] - truth[k]).abs() < 1e-6),
                "{missing}: {got:?} vs {truth:?}"
            );
        }
        let report = calibrate(&ds);
        let (a, b) = (
            report.poses[2].reference.unwrap(),
            want.poses[2].reference.unwrap(),
        );
        assert!((a.roll_deg - b.roll_deg).abs() < 1e-6 && (a.pitch_deg - b.pitch_deg).abs() < 1e-6);
        assert!(report.poses[2]
            .problems
            .iter()
            .any(|m| m.code == "reflector_derived"
                && m.message.contains(&format!("reflector {letter} missing"))));
        assert!(report.poses[2].used);
    }
    // Two missing: no frame, the pose is left out with its message.
    let (ds, problems) = inclinocal::input::dataset_from_text(&input(without(&["3a", "3c"])));
    assert!(ds.poses.iter().all(|p| &*p.id != "3"));
    assert!(
        problems.iter().any(|p| p.code == "reflectors_missing"
            && p.message.starts_with("reflector(s) a, c missing")),
        "{problems:?}"
    );
}

#[test]
fn sdr33_computed_records_are_read_and_the_rest_is_named() {
    // A real SDR33 export keeps its measured points as 08TP (computed by the topography
    // program), its station as 02TP, and job, instrument, note and height records.
    let (want, _, _) = read(&fixture("reference_enh.txt"), TextOptions::default());
    let (ds, problems, preview) = read(&fixture("sokkia_tp.sdr"), TextOptions::default());
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(preview.points_format, "sdr33");
    assert_eq!(preview.points_read, 24);
    assert_eq!(reflectors(&ds), reflectors(&want));
    let said = |code: &str| {
        preview
            .points_read_as
            .iter()
            .find(|m| m.code == code)
            .map(|m| m.message.clone())
            .unwrap_or_else(|| panic!("{code}: {:?}", preview.points_read_as))
    };
    assert!(said("sdr_records_read").contains("08TP ×24"));
    assert!(said("sdr_stations_skipped").contains("02TP ×1"));
    let other = said("sdr_other_records");
    for r in [
        "00NM ×1", "10NM ×1", "06NM ×1", "01NM ×1", "13PC ×1", "03NM ×1",
    ] {
        assert!(other.contains(r), "{r} in {other}");
    }
    assert!(
        !other.contains("5890"),
        "a checksum line is not a record: {other}"
    );
}

#[test]
fn a_recognised_file_that_yields_no_point_says_what_it_holds() {
    // SDR33 with observations (09) only: read in the instrument's frame (tests/input_polar.rs);
    // an SDR33 file with neither coordinates nor observations says what it holds.
    let (_, problems, preview) = read(&fixture("sokkia_observations.sdr"), TextOptions::default());
    assert_eq!(preview.points_format, "sdr33");
    assert!(
        !problems
            .iter()
            .any(|p| p.code == "sdr_no_points_observations"),
        "{problems:?}"
    );
    let header_only = "00NMSDR33 V04-04.02     00-000-00 00:00 211111\n02TP        000000313401221.970     512337.274      44.053          1.505           11\n";
    let (_, problems, _) = read(header_only, TextOptions::default());
    let p = problems
        .iter()
        .find(|p| p.code == "sdr_no_points")
        .expect("said");
    assert!(p.message.contains("02TP ×1"), "{}", p.message);
    // South-family records with observation lines but no coordinates.
    let south = "JOB calib\nSTN ST1,1.500,\nXYZ 100.000,200.000,10.000\nSS 1a,1.600,\nHV 12.3456,91.2345\nSD 12.3456,91.2345,10.500\n";
    let (_, problems, _) = read(
        south,
        TextOptions {
            points_format: PointsFormat::South,
            ..TextOptions::default()
        },
    );
    let p = problems
        .iter()
        .find(|p| p.code == "south_no_points")
        .expect("said");
    assert!(
        p.message.contains("JOB ×1") && p.message.contains("HV ×1") && p.message.contains("SD ×1"),
        "{}",
        p.message
    );
    // GSI-16 with polar words but no slope distance (31): one problem for the file, not
    // one per point.
    let gsi = "*110001+0000000000000001 21.322+0000000012345678 22.322+0000000009123456\n*110002+0000000000000002 21.322+0000000012345678 22.322+0000000009123456\n";
    let (_, problems, _) = read(gsi, TextOptions::default());
    assert_eq!(
        problems
            .iter()
            .filter(|p| p.code.starts_with("gsi_"))
            .map(|p| p.code)
            .collect::<Vec<_>>(),
        vec!["gsi_no_points_polar"],
        "{problems:?}"
    );
}

#[test]
fn south_observation_lines_do_not_steal_the_point_id() {
    // Between a point line and its coordinates a raw file may hold its observations
    // (HV, SD): the coordinates belong to the point line, not to an observation.
    let text = "SS 1a,1.600,\nHV 12.3456,91.2345\nSD 12.3456,91.2345,10.500\nNEZ 3401234.567,512345.123,45.678\n";
    let mut problems = Vec::new();
    let mut notes = Vec::new();
    let pts = inclinocal::points::south::parse_south(text, &mut problems, &mut notes);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(pts.len(), 1);
    assert_eq!(pts[0].id, "1a");
    assert_eq!(pts[0].enh, [512345.123, 3401234.567, 45.678]);
    assert!(notes
        .iter()
        .any(|n| n.code == "south_other_records" && n.message.contains("HV ×1")));
}
