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
