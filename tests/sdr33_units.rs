//! SDR33 coordinates in feet (the header's distance unit, index 41: 1 metres, 2 feet) are
//! read as 0.3048 m each, like its observations: the same 12 poses written in metres and
//! in feet give the same reflectors and the same report; the unit is said; an unknown
//! code reads nothing.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_and_preview, TextInput, TextOptions};
use inclinocal::readings::ReadingKind;
use inclinocal::synth::{generate, SynthParams};

/// An SDR33 file of `points` (id, E, N, H in metres) with distance unit `code`, lengths
/// divided by `metres_per_unit`, in N-E order.
fn sdr(points: &[(String, [f64; 3])], code: char, metres_per_unit: f64) -> String {
    let mut header = format!("{:<40}", "00NMSDR33 V04-04.02    01-Jan-26 00:00 ");
    header.push('1'); // angles in degrees
    header.push(code);
    header.push_str("11");
    header.push('1'); // N-E
    let mut out = format!("{header}\n");
    for (id, [e, n, h]) in points {
        let f = |v: f64| format!("{:<16.7}", v / metres_per_unit);
        out.push_str(&format!(
            "08KI{id:<16}{}{}{}{:<16}\n",
            f(*n),
            f(*e),
            f(*h),
            "CODE"
        ));
    }
    out
}

#[test]
fn feet_are_read_as_feet_everywhere() {
    let data = generate(&SynthParams {
        centre_m: [1200.0, 3400.0, 20.0],
        ..Default::default()
    })
    .unwrap();
    let letters = ['a', 'b', 'c', 'd'];
    let points: Vec<(String, [f64; 3])> = data
        .poses
        .iter()
        .flat_map(|p| {
            p.points
                .iter()
                .enumerate()
                .map(move |(k, pt)| (format!("{}{}", p.id, letters[k]), *pt))
        })
        .collect();
    let read = |text: String| {
        let input = TextInput {
            points: text,
            readings: data.readings_text.clone(),
            references: String::new(),
            options: TextOptions {
                reading_kind: ReadingKind::Tilts,
                ..Default::default()
            },
        };
        dataset_and_preview(&input)
    };
    let (metres, pm, preview_m) = read(sdr(&points, '1', 1.0));
    let (feet, pf, preview_f) = read(sdr(&points, '2', 0.3048));
    assert!(pm.is_empty() && pf.is_empty(), "{pm:?} {pf:?}");
    assert_eq!(metres.poses.len(), 12);
    assert_eq!(feet.poses.len(), 12);
    for (m, f) in metres.poses.iter().zip(&feet.poses) {
        let (m, f) = (
            m.reflectors.as_ref().unwrap(),
            f.reflectors.as_ref().unwrap(),
        );
        for (a, b) in [(m.a, f.a), (m.b, f.b), (m.c, f.c)] {
            for k in 0..3 {
                // Seven decimals of a foot or a metre: within 2e-6 m.
                assert!((a[k] - b[k]).abs() < 2e-6, "{a:?} {b:?}");
            }
        }
    }
    // The same report: the verdict's 95 % agrees (to the files' rounding, 0.1 %).
    let (rm, rf) = (
        inclinocal::report::calibrate(&metres),
        inclinocal::report::calibrate(&feet),
    );
    let m2 = |r: &inclinocal::report::Report| {
        r.models
            .iter()
            .find(|m| m.id.as_str() == "M2")
            .unwrap()
            .predicted_95_deg
            .unwrap()
    };
    let (a, b) = (m2(&rm), m2(&rf));
    assert!((a.roll_deg / b.roll_deg - 1.0).abs() < 1e-3, "{a:?} {b:?}");
    assert!(
        (a.pitch_deg / b.pitch_deg - 1.0).abs() < 1e-3,
        "{a:?} {b:?}"
    );
    // The preview says the unit.
    let said = |p: &inclinocal::input::Preview| {
        p.points_read_as.iter().map(|m| m.code).collect::<Vec<_>>()
    };
    assert!(
        said(&preview_f).contains(&"sdr_feet"),
        "{:?}",
        said(&preview_f)
    );
    assert!(
        said(&preview_m).contains(&"sdr_metres"),
        "{:?}",
        said(&preview_m)
    );
    // A code this tool does not know: nothing read, said.
    let (unknown, pu, _) = read(sdr(&points, '7', 1.0));
    assert!(unknown.poses.is_empty());
    assert_eq!(pu[0].code, "sdr_unit_unsupported");
}
