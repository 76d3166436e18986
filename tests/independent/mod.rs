//! Written independently of the crate, for the tests that check it by hand: the
//! documented rotation `R = Ry(β)·Rx(α)·Rz(γ)` and "up" vector, and M4's mean leverage
//! weights (the verdict's 95 %): the Jacobian of a hand-written correction
//! (`Q = Ry(δβ)·Rx(δα)·Rz(ψ)`, `u_s = Qᵀ·u_q`, `α = asin u_y`, `β = atan2(−u_x, u_z)`,
//! `u = (−cos α sin β, sin α, cos α cos β)`) by central differences at `Q = I`, then least
//! squares' sandwich averaged over the readings: `w[a][b]` is the share of angle b's
//! variance per pose in angle a's parameters' part.
#![allow(dead_code)]

use nalgebra::{DMatrix, Matrix3, Vector3};

/// `R = Ry(β)·Rx(α)·Rz(γ)` (radians), the documented convention.
pub fn rot(roll: f64, pitch: f64, azimuth: f64) -> Matrix3<f64> {
    let (sa, ca) = roll.sin_cos();
    let (sb, cb) = pitch.sin_cos();
    let (sg, cg) = azimuth.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, sa, 0.0, -sa, ca);
    let ry = Matrix3::new(cb, 0.0, -sb, 0.0, 1.0, 0.0, sb, 0.0, cb);
    let rz = Matrix3::new(cg, sg, 0.0, -sg, cg, 0.0, 0.0, 0.0, 1.0);
    ry * rx * rz
}

/// "Up" in the sensor's frame for roll α and pitch β (radians): `(−cos α sin β, sin α,
/// cos α cos β)`.
pub fn up(roll: f64, pitch: f64) -> Vector3<f64> {
    Vector3::new(
        -roll.cos() * pitch.sin(),
        roll.sin(),
        roll.cos() * pitch.cos(),
    )
}

/// Roll and pitch (radians) of an "up" vector.
pub fn angles_of(u: &Vector3<f64>) -> [f64; 2] {
    let u = u.normalize();
    [u.y.asin(), (-u.x).atan2(u.z)]
}

fn corrected(reading: (f64, f64), p: [f64; 3]) -> [f64; 2] {
    angles_of(&(rot(p[0], p[1], p[2]).transpose() * up(reading.0, reading.1)))
}

/// The readings (radians) of a report's used poses.
pub fn used_readings(r: &inclinocal::report::Report) -> Vec<(f64, f64)> {
    r.poses
        .iter()
        .filter(|p| p.used)
        .filter_map(|p| p.reading.as_ref())
        .map(|q| (q.roll_deg.to_radians(), q.pitch_deg.to_radians()))
        .collect()
}

/// `w[a][b]` for readings in radians.
pub fn weights(readings_rad: &[(f64, f64)]) -> [[f64; 2]; 2] {
    let h = 1e-6;
    let n = readings_rad.len();
    // Rows 2i (roll) and 2i + 1 (pitch).
    let mut j = DMatrix::<f64>::zeros(2 * n, 3);
    for (i, r) in readings_rad.iter().enumerate() {
        for k in 0..3 {
            let (mut lo, mut hi) = ([0.0; 3], [0.0; 3]);
            lo[k] = -h;
            hi[k] = h;
            let (l, u) = (corrected(*r, lo), corrected(*r, hi));
            j[(2 * i, k)] = (u[0] - l[0]) / (2.0 * h);
            j[(2 * i + 1, k)] = (u[1] - l[1]) / (2.0 * h);
        }
    }
    let inv = (j.transpose() * &j).try_inverse().expect("determined");
    let mut w = [[0.0; 2]; 2];
    for (b, row) in [0usize, 1].iter().enumerate() {
        // The sandwich with unit variance on angle b only.
        let mut meat = DMatrix::<f64>::zeros(3, 3);
        for i in 0..n {
            let jb = j.row(2 * i + row);
            meat += jb.transpose() * jb;
        }
        let v = &inv * meat * &inv;
        for (a, wa) in w.iter_mut().enumerate() {
            *wa.get_mut(b).expect("2") = (0..n)
                .map(|i| {
                    let ja = j.row(2 * i + a);
                    (ja * &v * ja.transpose())[(0, 0)]
                })
                .sum::<f64>()
                / n as f64;
        }
    }
    w
}

/// Points spread over the calibrated range as docs/method.md states it: the box the
/// readings span widened on each side by half their mean step (span / (2(n − 1))), at
/// the midpoints of a 9 × 9 grid of its cells.
pub fn range_points(readings_rad: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = readings_rad.len() as f64;
    let ends = |f: fn(&(f64, f64)) -> f64| {
        let lo = readings_rad.iter().map(f).fold(f64::INFINITY, f64::min);
        let hi = readings_rad.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
        let pad = (hi - lo) / (2.0 * (n - 1.0));
        (lo - pad, hi + pad)
    };
    let (r, p) = (ends(|x| x.0), ends(|x| x.1));
    let mut out = Vec::new();
    for j in 0..9 {
        for i in 0..9 {
            let at = |(lo, hi): (f64, f64), k: usize| lo + (hi - lo) * (2 * k + 1) as f64 / 18.0;
            out.push((at(r, i), at(p, j)));
        }
    }
    out
}

/// M4's `w[a][b]` averaged over `points` instead of the readings: `j_a(x)ᵀ·V_b·j_a(x)`
/// with `V_b` the sandwich of the readings' Jacobian with unit variance on angle b.
pub fn weights_over(readings_rad: &[(f64, f64)], points: &[(f64, f64)]) -> [[f64; 2]; 2] {
    let h = 1e-6;
    let jac = |r: (f64, f64)| {
        let mut j = [[0.0; 3]; 2];
        for k in 0..3 {
            let (mut lo, mut hi) = ([0.0; 3], [0.0; 3]);
            lo[k] = -h;
            hi[k] = h;
            let (l, u) = (corrected(r, lo), corrected(r, hi));
            j[0][k] = (u[0] - l[0]) / (2.0 * h);
            j[1][k] = (u[1] - l[1]) / (2.0 * h);
        }
        j.map(|row| nalgebra::RowVector3::new(row[0], row[1], row[2]))
    };
    let rows: Vec<_> = readings_rad.iter().map(|r| jac(*r)).collect();
    let mut a = Matrix3::<f64>::zeros();
    for j in &rows {
        for row in j {
            a += row.transpose() * row;
        }
    }
    let inv = a.try_inverse().expect("determined");
    let mut w = [[0.0; 2]; 2];
    for b in 0..2 {
        let mut meat = Matrix3::<f64>::zeros();
        for j in &rows {
            meat += j[b].transpose() * j[b];
        }
        let v = inv * meat * inv;
        for (aa, wa) in w.iter_mut().enumerate() {
            wa[b] = points
                .iter()
                .map(|p| {
                    let ja = jac(*p)[aa];
                    (ja * v * ja.transpose())[(0, 0)]
                })
                .sum::<f64>()
                / points.len() as f64;
        }
    }
    w
}

/// The mean leverage of a straight line `y = k·x + b` fitted at `xs`, over `points`:
/// `1/n + (x − x̄)²/Sxx` (M2 on one angle).
pub fn line_leverage_over(xs: &[f64], points: &[f64]) -> f64 {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let sxx: f64 = xs.iter().map(|x| (x - mean).powi(2)).sum();
    points
        .iter()
        .map(|x| 1.0 / n + (x - mean).powi(2) / sxx)
        .sum::<f64>()
        / points.len() as f64
}
