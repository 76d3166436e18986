//! Polar observations in GSI (words 21 Hz, 22 V, 31 slope distance, 87 reflector and 88
//! instrument heights) read as coordinates in the instrument's frame: a point by hand, and
//! a calibration from polar words giving the same roll and pitch as from the grid
//! coordinates of the same points, whatever the station's position and orientation (only
//! the azimuth moves, by the orientation). The GSI words are written here from the
//! format's description (a 2-digit word index, 3 information characters, the units code,
//! the sign, 16 digits).
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::report::calibrate;
use nalgebra::Vector3;

mod independent;
use independent::rot;

#[test]
fn a_polar_point_by_hand() {
    // The first point of a real GSI-16 export (samples/gsi, "gurob"): Hz 35°45'10.0",
    // V 91°17'51.0" (units 4: DDDMMSSs), slope distance 13.825 m, reflector height
    // 1.300 m, instrument height 1.324 m.
    let text = "*110002+00000000GDEM5415 21.024+0000000003545100 22.024+0000000009117510 31...0+0000000000013825 87...0+0000000000001300 88...0+0000000000001324\n";
    let mut problems = Vec::new();
    let pts = inclinocal::points::gsi::parse_gsi(text, &mut problems);
    assert!(problems.is_empty(), "{problems:?}");
    let [e, n, h] = pts[0].polar.local_enh().unwrap();
    let hz = (35.0f64 + 45.0 / 60.0 + 10.0 / 3600.0).to_radians();
    let v = (91.0f64 + 17.0 / 60.0 + 51.0 / 3600.0).to_radians();
    let d = 13.825;
    let want = [
        d * v.sin() * hz.sin(),
        d * v.sin() * hz.cos(),
        d * v.cos() + 1.324 - 1.300,
    ];
    for (got, want) in [e, n, h].iter().zip(want) {
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
    // By hand: 13.825 · sin 91.2975° = 13.8215 m horizontal; · sin / cos 35.7528°.
    assert!(
        (e - 8.0757).abs() < 1e-3 && (n - 11.2167).abs() < 1e-3,
        "{e} {n}"
    );
    assert!((h - -0.2891).abs() < 1e-3, "{h}");
}

/// A GSI-16 word: index, units code, value as an integer of the unit's last digit.
fn word(index: u8, units: char, value: i64) -> String {
    let info = if index <= 22 { ".02" } else { "..0" };
    let sign = if value < 0 { '-' } else { '+' };
    format!("{index:02}{info}{units}{sign}{:016}", value.unsigned_abs())
}

#[test]
fn polar_observations_give_the_grid_coordinates_roll_and_pitch() {
    // Eight poses of a 0.4 m × 0.3 m target 25 m from a station whose Hz zero points
    // 37.5° east of north; the points are 0.10 m (reflector height) below the prisms.
    let station = Vector3::new(500_123.4, 3_000_456.7, 12.3);
    let (orientation_deg, instrument_m, reflector_m) = (37.5f64, 1.55, 0.10);
    let axis = station + Vector3::new(0.0, 0.0, instrument_m);
    let centre = axis + Vector3::new(25.0 * 0.3f64.sin(), 25.0 * 0.3f64.cos(), -0.4);
    let layout = [(-0.2, -0.15), (0.2, -0.15), (-0.2, 0.15), (0.2, 0.15)];
    let (mut grid, mut polar, mut readings) = (String::new(), String::new(), String::new());
    for pose in 0..8 {
        let (roll, pitch) = (-4.0 + pose as f64 * 1.1, 3.0 - pose as f64 * 0.8);
        let r = rot(roll.to_radians(), pitch.to_radians(), 200f64.to_radians());
        readings += &format!("{} {roll} {pitch}\n", pose + 1);
        for (k, (x, z)) in layout.iter().enumerate() {
            let prism = r.transpose() * Vector3::new(*x, 0.0, *z) + centre;
            let id = format!("{}{}", pose + 1, ['a', 'b', 'c', 'd'][k]);
            let point = prism - Vector3::new(0.0, 0.0, reflector_m);
            // Grid coordinates (81–83), metres to 0.01 mm (units 8).
            let mm100 = |v: f64| (v * 1e5).round() as i64;
            grid += &format!(
                "*11....+{:0>16} {} {} {}\n",
                id,
                word(81, '8', mm100(point.x)),
                word(82, '8', mm100(point.y)),
                word(83, '8', mm100(point.z))
            );
            // The polar observation of the prism from the instrument's axis: Hz clockwise
            // from the Hz zero, V from the zenith, in gon to 5 decimals (units 2).
            let d = prism - axis;
            let slope = d.norm();
            let hz_deg = (d.x.atan2(d.y).to_degrees() - orientation_deg).rem_euclid(360.0);
            let v_deg = (d.z / slope).acos().to_degrees();
            let gon = |deg: f64| (deg / 0.9 * 1e5).round() as i64;
            polar += &format!(
                "*11....+{:0>16} {} {} {} {} {}\n",
                id,
                word(21, '2', gon(hz_deg)),
                word(22, '2', gon(v_deg)),
                word(31, '8', mm100(slope)),
                word(87, '8', mm100(reflector_m)),
                word(88, '8', mm100(instrument_m))
            );
        }
    }
    let read = |points: &str| {
        let input = TextInput {
            points: points.to_string(),
            readings: readings.clone(),
            options: TextOptions {
                reflectors: 4,
                ..TextOptions::default()
            },
            ..TextInput::default()
        };
        let (ds, problems) = dataset_from_text(&input);
        assert!(problems.is_empty(), "{problems:?}");
        calibrate(&ds)
    };
    let (from_grid, from_polar) = (read(&grid), read(&polar));
    assert_eq!(from_grid.poses.len(), 8);
    assert_eq!(from_polar.poses.len(), 8);
    for (g, p) in from_grid.poses.iter().zip(&from_polar.poses) {
        let (g, p) = (g.reference.as_ref().unwrap(), p.reference.as_ref().unwrap());
        // Within the words' resolution (0.01 mm, 0.00001 gon at 25 m: 0.004 mm) over
        // 0.3 m: a few thousandths of a degree at most.
        assert!((g.roll_deg - p.roll_deg).abs() < 0.002, "{g:?} {p:?}");
        assert!((g.pitch_deg - p.pitch_deg).abs() < 0.002, "{g:?} {p:?}");
        // Only the azimuth depends on the orientation: it turns by it (γ counterclockwise,
        // Hz clockwise from a zero 37.5° east of north).
        let da = (p.azimuth_deg.unwrap() - g.azimuth_deg.unwrap() - orientation_deg + 540.0)
            .rem_euclid(360.0)
            - 180.0;
        assert!(da.abs() < 0.01, "{g:?} {p:?}");
    }
    // The same coefficients either way.
    let m2 = |r: &inclinocal::report::Report| r.models[2].parameters.clone();
    match (m2(&from_grid), m2(&from_polar)) {
        (
            Some(inclinocal::models::Parameters::M2(a)),
            Some(inclinocal::models::Parameters::M2(b)),
        ) => {
            assert!((a.k1 - b.k1).abs() < 1e-3 && (a.b1_deg - b.b1_deg).abs() < 2e-3);
            assert!((a.k2 - b.k2).abs() < 1e-3 && (a.b2_deg - b.b2_deg).abs() < 2e-3);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn sdr33_observations_by_hand() {
    // The fixture: gon (header character 41 is 2), metres; instrument height 1.505 (02TP),
    // target height 1.600 (03NM); point 1 at slope distance 12.345 m, zenith 91.2345 gon,
    // horizontal angle 10 gon.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/formats/sokkia_observations.sdr"
    ))
    .unwrap();
    let (mut problems, mut notes) = (Vec::new(), Vec::new());
    let pts = inclinocal::points::sdr33::parse_sdr33(&text, &mut problems, &mut notes);
    assert!(problems.is_empty(), "{problems:?}");
    assert!(
        notes.iter().any(|n| n.code == "sdr_observations_local"),
        "{notes:?}"
    );
    assert_eq!(pts.len(), 4);
    let gon = |g: f64| (g * 0.9f64).to_radians();
    let (d, v, hz) = (12.345, gon(91.2345), gon(10.0));
    let want = [
        d * v.sin() * hz.sin(),
        d * v.sin() * hz.cos(),
        d * v.cos() + 1.505 - 1.600,
    ];
    assert_eq!(pts[0].id, "1");
    for (got, want) in pts[0].enh.iter().zip(want) {
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
    // A face-2 observation of the same point (Hz + 200 gon, V = 400 gon − V) is the same
    // point: averaged, not a second one.
    let f2 = format!(
        "{text}09F2        00000031        00000001{:<16}{:<16}{:<16}11\n",
        "12.34500000", "308.76550000", "210.00000000"
    );
    let (mut problems, mut notes) = (Vec::new(), Vec::new());
    let pts2 = inclinocal::points::sdr33::parse_sdr33(&f2, &mut problems, &mut notes);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(pts2.len(), 4);
    for (a, b) in pts2[0].enh.iter().zip(&pts[0].enh) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
}
