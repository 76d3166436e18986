//! The paper's Table 2 against an outside oracle: the closed-form least-squares line
//! (slope = Sxy / Sxx, intercept = ȳ − slope·x̄), written here and fed with the table's
//! numbers as printed in the paper (typed below, not taken from the crate's example).
//! The crate's M2 (eq. 13: α = k₁α′ + b₁, β = k₂β′ + b₂) must agree with it to 1e-9, and
//! its leave-one-out fit of poses 2–10 likewise; docs/method.md's claim about the paper's
//! "corrected" pitch column is checked the same way.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_from_text, TextInput};
use inclinocal::models::Parameters;
use inclinocal::report::calibrate;

/// One row of Table 2, degrees: pose, reading α′ β′, reference α β, corrected α β.
type Row = (u32, [f64; 2], [f64; 2], [f64; 2]);

/// Table 2 of the paper.
const TABLE2: [Row; 10] = [
    (
        1,
        [-1.4329, -0.8734],
        [-0.7486, -2.1073],
        [-0.7303, -2.0928],
    ),
    (2, [-4.7138, 0.3348], [-4.0511, -0.8981], [-4.0386, -0.9098]),
    (3, [-4.7157, 0.2736], [-4.0531, -0.9594], [-4.0362, -0.9421]),
    (4, [-1.2227, 0.4250], [-0.5489, -0.8045], [-0.5364, -0.7860]),
    (5, [-4.7155, 0.3836], [-4.0341, -0.8377], [-4.0523, -0.8190]),
    (6, [-9.0909, 0.1675], [-8.4700, -1.0079], [-8.4566, -0.9912]),
    (7, [2.5410, 0.6120], [3.2404, -0.6196], [3.2520, -0.6370]),
    (8, [7.0265, 0.9471], [7.7563, -0.3545], [7.7671, -0.3700]),
    (9, [-1.2102, 3.2760], [-0.5116, 1.5049], [-0.5238, 1.4856]),
    (10, [-1.2104, 5.7893], [-0.5423, 3.5027], [-0.5240, 3.4882]),
];

/// The least-squares line y = k·x + b through the points, in closed form.
fn line(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    let k = sxy / sxx;
    (k, my - k * mx)
}

fn column(rows: &[Row], which: usize, axis: usize) -> Vec<f64> {
    rows.iter().map(|r| [r.1, r.2, r.3][which][axis]).collect()
}

fn text(rows: &[Row], which: usize) -> String {
    rows.iter()
        .map(|r| {
            let v = [r.1, r.2][which];
            format!("{} {} {}\n", r.0, v[0], v[1])
        })
        .collect()
}

fn m2(excluded: &[&str]) -> inclinocal::models::m2::M2Params {
    let mut input = TextInput {
        readings: text(&TABLE2, 0),
        references: text(&TABLE2, 1),
        ..TextInput::default()
    };
    input.options.excluded = excluded.iter().map(|s| s.to_string()).collect();
    let (ds, problems) = dataset_from_text(&input);
    assert!(problems.is_empty(), "{problems:?}");
    let report = calibrate(&ds);
    let m2 = report
        .models
        .iter()
        .find(|m| m.id.as_str() == "M2")
        .expect("M2 is fitted");
    match &m2.parameters {
        Some(Parameters::M2(p)) => p.clone(),
        other => panic!("M2 parameters: {other:?}"),
    }
}

#[test]
fn m2_is_the_least_squares_line_of_each_axis() {
    let p = m2(&[]);
    let (k1, b1) = line(&column(&TABLE2, 0, 0), &column(&TABLE2, 1, 0));
    let (k2, b2) = line(&column(&TABLE2, 0, 1), &column(&TABLE2, 1, 1));
    for (name, got, want) in [
        ("k1", p.k1, k1),
        ("b1", p.b1_deg, b1),
        ("k2", p.k2, k2),
        ("b2", p.b2_deg, b2),
    ] {
        assert!(
            (got - want).abs() < 1e-9,
            "{name}: crate {got}, closed form {want}"
        );
    }
    // And the figures docs/method.md and the README quote (6 decimals).
    assert!((k1 - 1.005962).abs() < 5e-7 && (b1 - 0.689335).abs() < 5e-7);
    assert!((k2 - 0.820130).abs() < 5e-7 && (b2 - -1.187798).abs() < 5e-7);
}

#[test]
fn m2_without_pose_one_is_the_line_of_poses_two_to_ten() {
    let p = m2(&["1"]);
    let rest = &TABLE2[1..];
    let (k2, b2) = line(&column(rest, 0, 1), &column(rest, 1, 1));
    assert!(
        (p.k2 - k2).abs() < 1e-9,
        "k2: crate {}, closed form {k2}",
        p.k2
    );
    assert!(
        (p.b2_deg - b2).abs() < 1e-9,
        "b2: crate {}, closed form {b2}",
        p.b2_deg
    );
    assert!((k2 - 0.804770).abs() < 5e-7 && (b2 - -1.144384).abs() < 5e-7);
}

#[test]
fn the_papers_corrected_pitch_is_no_straight_line_of_its_readings() {
    // docs/method.md: the best line through the paper's corrected pitch values misses by
    // 0.20°, so eq. 13 cannot have produced them; its corrected roll values do lie on one.
    let max_miss = |axis: usize| {
        let (x, y) = (column(&TABLE2, 0, axis), column(&TABLE2, 2, axis));
        let (k, b) = line(&x, &y);
        x.iter()
            .zip(&y)
            .map(|(a, c)| (c - (k * a + b)).abs())
            .fold(0.0, f64::max)
    };
    let pitch = max_miss(1);
    assert!((pitch - 0.20).abs() < 0.005, "pitch misses by {pitch}");
    let roll = max_miss(0);
    assert!(roll < 0.03, "roll misses by {roll}");
}
