//! Property tests (proptest, bounded so the suite stays quick: 256 cases each).
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::Dataset;
use inclinocal::geometry::{
    attitude_from_matrix, matrix_from_attitude, rot_z, smallest_eigenvector_for_tests,
    symmetric_eigenvalues, three_point_frame, Attitude,
};
use inclinocal::report::calibrate;
use inclinocal::stats::median;
use inclinocal::synth::{generate, SynthParams};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

fn vec3() -> impl Strategy<Value = Vector3<f64>> {
    (-50.0..50.0f64, -50.0..50.0f64, -50.0..50.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn synth_dataset(seed: u64, psi: f64, noise: bool) -> Dataset {
    generate(&SynthParams {
        poses: 8,
        seed,
        psi_deg: psi,
        point_sigma_mm: if noise { 0.1 } else { 0.0 },
        reading_sigma_deg: if noise { 0.01 } else { 0.0 },
        centre_m: [0.0, 0.0, 0.0],
        ..SynthParams::default()
    })
    .unwrap()
    .dataset()
}

fn map_points(ds: &Dataset, f: impl Fn([f64; 3]) -> [f64; 3]) -> Dataset {
    let mut out = ds.clone();
    for p in &mut out.poses {
        if let Some(r) = p.reflectors.as_mut() {
            r.a = f(r.a);
            r.b = f(r.b);
            r.c = f(r.c);
            r.d = r.d.map(&f);
        }
    }
    out
}

/// The median by sorting a copy (the independent reference for `median`).
fn median_by_sorting(values: &[f64]) -> Option<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some(0.5 * (v[n / 2 - 1] + v[n / 2])),
    }
}

/// Values with many repeats, signed zeros, infinities and NaN among them.
fn median_input() -> impl Strategy<Value = Vec<f64>> {
    let value = prop_oneof![
        4 => (-5i32..5).prop_map(f64::from),
        4 => -1e3..1e3f64,
        1 => Just(-0.0),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::NAN),
    ];
    proptest::collection::vec(value, 0..2000)
}

fn same(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(x), Some(y)) => x == y || (x.is_nan() && y.is_nan()),
        (None, None) => true,
        _ => false,
    }
}

#[test]
fn median_of_few_values_matches_sorting_bit_for_bit() {
    // Fewer than 16 values are ordered by insertion: every length up to 20, 500 arrays
    // each from a fixed generator, drawn from a small set with repeats, both zeros, both
    // infinities and NaN. The same bits as sorting (so -0.0 and 0.0 are told apart).
    const POOL: [f64; 9] = [
        -0.0,
        0.0,
        1.0,
        -1.0,
        2.5,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        1e-300,
    ];
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as usize
    };
    for len in 1..=20 {
        for _ in 0..500 {
            let v: Vec<f64> = (0..len).map(|_| POOL[next() % POOL.len()]).collect();
            let got = median(&mut v.clone()).map(f64::to_bits);
            let want = median_by_sorting(&v).map(f64::to_bits);
            let nan = |b: Option<u64>| b.is_some_and(|b| f64::from_bits(b).is_nan());
            assert!(
                got == want || (nan(got) && nan(want)),
                "{v:?}: {got:?} vs {want:?}"
            );
        }
    }
}

#[test]
fn median_of_patterns_built_against_pivot_rules_matches_sorting() {
    // Sorted, reversed, organ pipe, all equal, sawtooth, and the middle value moved to the ends
    // (each large enough to leave the small-range sort), compared exactly.
    let n: i32 = 10_001;
    let patterns: Vec<Vec<f64>> = vec![
        (0..n).map(f64::from).collect(),
        (0..n).rev().map(f64::from).collect(),
        (0..n).map(|i| f64::from(i.min(n - 1 - i))).collect(),
        vec![0.25; n as usize],
        (0..n).map(|i| f64::from(i % 7)).collect(),
        (0..n)
            .map(|i| f64::from(if i % 2 == 0 { i } else { n - i }))
            .collect(),
    ];
    for (k, p) in patterns.iter().enumerate() {
        for len in [p.len(), p.len() - 1] {
            let slice = &p[..len];
            let got = median(&mut slice.to_vec());
            assert!(
                same(got, median_by_sorting(slice)),
                "pattern {k}, {len} values"
            );
        }
    }
}

#[test]
fn median_of_many_values_matches_sorting() {
    // From 8,192 values on, the median is searched in a window picked by a sample: odd and
    // even counts of random values with repeats, both zeros, infinities and NaN; a narrow
    // cluster with far outliers (reflector distances); and values whose sampled positions
    // are all above the rest, so the window misses the middle and the whole is searched.
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut cases: Vec<Vec<f64>> = Vec::new();
    for n in [8_191usize, 8_192, 8_193, 50_000, 100_001] {
        cases.push(
            (0..n)
                .map(|i| match i % 97 {
                    0 => f64::NAN,
                    1 => f64::INFINITY,
                    2 => -0.0,
                    3 => f64::NEG_INFINITY,
                    _ => (next() * 200.0).round() - 100.0,
                })
                .collect(),
        );
        cases.push(
            (0..n)
                .map(|i| {
                    if i % 1000 == 7 {
                        1e3 * next()
                    } else {
                        0.4 + 1e-4 * (next() - 0.5)
                    }
                })
                .collect(),
        );
        let stride = n / 1024;
        cases.push(
            (0..n)
                .map(|i| {
                    if i % stride == 0 {
                        1e9 + i as f64
                    } else {
                        i as f64
                    }
                })
                .collect(),
        );
    }
    for (k, v) in cases.iter().enumerate() {
        let got = median(&mut v.clone());
        assert!(
            same(got, median_by_sorting(v)),
            "case {k} ({} values): {got:?}",
            v.len()
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn median_matches_sorting(values in median_input()) {
        let got = median(&mut values.clone());
        prop_assert!(same(got, median_by_sorting(&values)), "{got:?} for {values:?}");
    }

    #[test]
    fn frame_is_orthonormal_with_det_one(a in vec3(), b in vec3(), c in vec3()) {
        if let Ok(r) = three_point_frame(&a, &b, &c) {
            prop_assert!((r * r.transpose() - Matrix3::identity()).abs().max() < 1e-9);
            prop_assert!((r.determinant() - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn angles_matrix_angles_round_trip(
        roll in -89.0..89.0f64, pitch in -179.0..179.0f64, az in -179.0..179.0f64,
    ) {
        let att = Attitude { roll_rad: roll.to_radians(), pitch_rad: pitch.to_radians(), azimuth_rad: az.to_radians() };
        let back = attitude_from_matrix(&matrix_from_attitude(&att)).unwrap();
        prop_assert!((back.roll_rad - att.roll_rad).to_degrees().abs() < 1e-9);
        prop_assert!((back.pitch_rad - att.pitch_rad).to_degrees().abs() < 1e-9);
        prop_assert!((back.azimuth_rad - att.azimuth_rad).to_degrees().abs() < 1e-9);
    }

    /// Four points on a plane of known normal (up to 1e-9 m off it): the smallest
    /// eigenvector of their scatter is that normal.
    #[test]
    fn plane_normal_is_the_known_normal(
        roll in -3.0..3.0f64, pitch in -1.5..1.5f64, az in -3.0..3.0f64,
        xy in proptest::collection::vec((-1.0..1.0f64, -1.0..1.0f64, -1e-9..1e-9f64), 4),
    ) {
        let r = matrix_from_attitude(&Attitude { roll_rad: roll, pitch_rad: pitch, azimuth_rad: az });
        // The plane's points in its own coordinates (x, z in-plane, y along the normal).
        let pts: Vec<Vector3<f64>> = xy.iter().map(|&(x, z, e)| r.transpose() * Vector3::new(x, e, z)).collect();
        let centroid = pts.iter().sum::<Vector3<f64>>() / 4.0;
        let s: Matrix3<f64> = pts.iter().map(|p| (p - centroid) * (p - centroid).transpose()).sum();
        let lambda = s.symmetric_eigen().eigenvalues;
        let mut l = [lambda[0], lambda[1], lambda[2]];
        l.sort_by(f64::total_cmp);
        // Only when the points span the plane is the normal unique.
        prop_assume!(l[1] > 1e-3 * l[2]);
        let normal = r.transpose() * Vector3::y();
        let ours = smallest_eigenvector_for_tests(&s).unwrap();
        prop_assert!(ours.dot(&normal).abs() > 1.0 - 1e-9, "{} vs {}", ours, normal);
    }

    /// On symmetric matrices `Rᵀ·diag(λ)·R` with eigenvalues spread over twelve orders of
    /// magnitude (as M4's `JᵀJ` test needs, which compares the smallest with 1e-12 of the
    /// largest), some repeated or negative: the eigenvalues are the λ put in.
    #[test]
    fn symmetric_eigenvalues_are_those_put_in(
        roll in -3.0..3.0f64, pitch in -1.5..1.5f64, az in -3.0..3.0f64,
        l in proptest::array::uniform3(prop_oneof![-1.0..1.0f64, 1e-14..1e-10f64, Just(0.5)]),
        scale in prop_oneof![Just(1.0), Just(1e-6), Just(1e8)],
    ) {
        let r = matrix_from_attitude(&Attitude { roll_rad: roll, pitch_rad: pitch, azimuth_rad: az });
        let s = r.transpose() * Matrix3::from_diagonal(&Vector3::from(l)) * r * scale;
        let s = (s + s.transpose()) * 0.5;
        let ours = symmetric_eigenvalues(&s).unwrap();
        let mut want: Vec<f64> = l.iter().map(|v| v * scale).collect();
        want.sort_by(f64::total_cmp);
        let spread = want[2].abs().max(want[0].abs());
        for k in 0..3 {
            prop_assert!((ours[k] - want[k]).abs() <= 1e-14 * spread, "{:?} vs {:?}", ours, want);
        }
        prop_assert!(ours[0] <= ours[1] && ours[1] <= ours[2]);
    }

    #[test]
    fn fits_are_invariant_to_pose_order(seed in 0u64..1000, rot in 1usize..7) {
        let ds = synth_dataset(seed, 1.0, true);
        let mut shuffled = ds.clone();
        shuffled.poses.rotate_left(rot);
        shuffled.poses.swap(0, 3);
        let (r1, r2) = (calibrate(&ds), calibrate(&shuffled));
        for (m1, m2) in r1.models.iter().zip(&r2.models) {
            let (a, b) = (m1.rms_deg.unwrap(), m2.rms_deg.unwrap());
            prop_assert!((a.roll_deg - b.roll_deg).abs() < 1e-10 && (a.pitch_deg - b.pitch_deg).abs() < 1e-10, "{}", m1.id);
        }
    }

    #[test]
    fn exact_data_gives_zero_residual_for_the_true_model(seed in 0u64..1000, psi in -3.0..3.0f64) {
        let r = calibrate(&synth_dataset(seed, psi, false));
        let m4 = r.models.iter().find(|m| m.id.as_str() == "M4").unwrap();
        let x = m4.max_abs_deg.unwrap();
        prop_assert!(x.roll_deg < 1e-9 && x.pitch_deg < 1e-9);
    }

    #[test]
    fn translation_by_a_million_metres_and_rotation_about_the_vertical_leave_roll_and_pitch(
        seed in 0u64..1000, sx in prop::bool::ANY, sy in prop::bool::ANY, turn in -180.0..180.0f64,
    ) {
        // Points on a 2⁻³⁰ m grid (finer than any survey) so that adding 10⁶ m is exact in
        // f64: what is tested is that the computation works from differences.
        let grid = |v: f64| (v * 1073741824.0).round() / 1073741824.0;
        let ds = map_points(&synth_dataset(seed, 0.5, true), |p| p.map(grid));
        let base = calibrate(&ds);
        let (dx, dy) = (if sx { 1e6 } else { -1e6 }, if sy { 1e6 } else { -1e6 });
        let moved = calibrate(&map_points(&ds, |p| [p[0] + dx, p[1] + dy, p[2] + 1e3]));
        let q = rot_z(turn.to_radians());
        let turned = calibrate(&map_points(&ds, |p| {
            let v = q * Vector3::new(p[0], p[1], p[2]);
            [v.x, v.y, v.z]
        }));
        for other in [&moved, &turned] {
            for (p0, p1) in base.poses.iter().zip(&other.poses) {
                let (r0, r1) = (p0.reference.unwrap(), p1.reference.unwrap());
                prop_assert!((r0.roll_deg - r1.roll_deg).abs() < 1e-9, "{} {}", r0.roll_deg, r1.roll_deg);
                prop_assert!((r0.pitch_deg - r1.pitch_deg).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn arbitrary_large_translations_cost_only_input_resolution(
        seed in 0u64..1000, dx in -1e7..1e7f64, dy in -1e7..1e7f64,
    ) {
        let ds = synth_dataset(seed, 0.5, true);
        let base = calibrate(&ds);
        let moved = calibrate(&map_points(&ds, |p| [p[0] + dx, p[1] + dy, p[2]]));
        // f64 spacing at 10⁷ m is 1.9e-9 m: over the 0.4 m lever that is ≤ 5e-7°.
        for (p0, p1) in base.poses.iter().zip(&moved.poses) {
            let (r0, r1) = (p0.reference.unwrap(), p1.reference.unwrap());
            prop_assert!((r0.roll_deg - r1.roll_deg).abs() < 5e-7 && (r0.pitch_deg - r1.pitch_deg).abs() < 5e-7);
        }
    }
}
