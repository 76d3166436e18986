//! How M4's three parameters, shared by roll and pitch, carry the poses' noise into a
//! corrected reading (the verdict and the planner use this; for the per-angle linear
//! models the parameters' mean leverage is simply p/n).
//!
//! Near `Q = I`, with `Q = Ry(δβ)·Rx(δα)·Rz(ψ) ≈ I + δα·Lx + δβ·Ly + ψ·Lz` (L the
//! generators, antisymmetric), the corrected "up" `u_s = Qᵀ·u_q` moves by
//! `−(δα·Lx + δβ·Ly + ψ·Lz)·u`, and with `α = asin u_y`, `β = atan2(−u_x, u_z)`:
//! `dα = du_y / cos α`, `dβ = (u_x·du_z − u_z·du_x) / cos² α`. So for a reading (α, β):
//! δα moves (α, β) by (−cos β, −sin β·tan α), δβ by (0, −1) and ψ by
//! (−sin β, cos β·tan α): a heading error couples each angle to the other.

use crate::geometry::up_from_roll_pitch;
use nalgebra::{Matrix3, Vector3};

/// The rows (roll, pitch) of M4's Jacobian in (δα, δβ, ψ) at a reading, radians; `None`
/// when |α| is 90°.
pub fn m4_jacobian(roll_rad: f64, pitch_rad: f64) -> Option<[Vector3<f64>; 2]> {
    let u = up_from_roll_pitch(roll_rad, pitch_rad);
    let cos2 = u.x * u.x + u.z * u.z;
    if !(cos2.is_finite() && cos2 > 1e-12) {
        return None;
    }
    let cos_alpha = cos2.sqrt();
    // −L·u for Lx, Ly, Lz.
    let du = [
        Vector3::new(0.0, -u.z, u.y),
        Vector3::new(u.z, 0.0, -u.x),
        Vector3::new(-u.y, u.x, 0.0),
    ];
    let roll = Vector3::from_fn(|k, _| du[k].y / cos_alpha);
    let pitch = Vector3::from_fn(|k, _| (u.x * du[k].z - u.z * du[k].x) / cos2);
    Some([roll, pitch])
}

/// The mean leverage weights of an M4 fit at these readings (radians): `w[a][b]`, such
/// that the parameters' part of a corrected reading's variance on angle a, averaged over
/// the readings, is `Σ_b w[a][b]·σ_b²` when each pose's residual has variance σ_b² on
/// angle b. With `A_b = Σᵢ j_b,i·j_b,iᵀ` and `A = A₀ + A₁`:
/// `w[a][b] = tr(A⁻¹·A_b·A⁻¹·A_a) / n` (least squares' sandwich, averaged). `None` when
/// the readings do not determine the three parameters.
pub fn m4_leverage_weights(readings_rad: &[(f64, f64)]) -> Option<[[f64; 2]; 2]> {
    let mut parts = [Matrix3::<f64>::zeros(); 2];
    for &(roll, pitch) in readings_rad {
        let j = m4_jacobian(roll, pitch)?;
        for (part, row) in parts.iter_mut().zip(&j) {
            *part += row * row.transpose();
        }
    }
    let inv = well_conditioned_inverse(&(parts[0] + parts[1]))?;
    let n = readings_rad.len() as f64;
    let w = |a_: usize, b: usize| (inv * parts[b] * inv * parts[a_]).trace() / n;
    let out = [[w(0, 0), w(0, 1)], [w(1, 0), w(1, 1)]];
    out.iter().flatten().all(|v| v.is_finite()).then_some(out)
}

/// The inverse of a normal matrix `a`, `None` when it is singular or its condition
/// (`‖A‖·‖A⁻¹‖`, Frobenius) exceeds 10¹²: its parameters are not determined.
pub fn well_conditioned_inverse(a: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let inv = a.try_inverse()?;
    let cond = a.norm() * inv.norm();
    (cond.is_finite() && cond <= 1e12).then_some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_jacobian_matches_finite_differences_of_the_correction() {
        use crate::geometry::{roll_pitch_from_up, rot_x, rot_y, rot_z};
        let h = 1e-7;
        for &(a, b) in &[(0.0, 0.0), (0.1, -0.05), (-0.3, 0.4), (0.7, 1.2)] {
            let j = m4_jacobian(a, b).unwrap();
            let u = up_from_roll_pitch(a, b);
            for k in 0..3 {
                let at = |s: f64| {
                    let mut p = [0.0; 3];
                    p[k] = s;
                    let q = rot_y(p[1]) * rot_x(p[0]) * rot_z(p[2]);
                    roll_pitch_from_up(&(q.transpose() * u)).unwrap()
                };
                let (lo, hi) = (at(-h), at(h));
                let d = ((hi.0 - lo.0) / (2.0 * h), (hi.1 - lo.1) / (2.0 * h));
                assert!((d.0 - j[0][k]).abs() < 1e-6, "{a} {b} {k}: {d:?} {j:?}");
                assert!((d.1 - j[1][k]).abs() < 1e-6, "{a} {b} {k}: {d:?} {j:?}");
            }
        }
    }

    #[test]
    fn at_small_tilts_each_angle_carries_about_one_and_a_half_parameters() {
        // A symmetric spread: δα and δβ one each, ψ shared: w[a][a]·n ≈ 1 + ½.
        let r: Vec<(f64, f64)> = (0..25)
            .map(|i| (((i % 5) as f64 - 2.0) * 0.02, ((i / 5) as f64 - 2.0) * 0.02))
            .collect();
        let w = m4_leverage_weights(&r).unwrap();
        let n = r.len() as f64;
        let total = (w[0][0] + w[0][1]) * n;
        assert!((total - 1.5).abs() < 0.01, "{w:?}");
        // Untilted readings cannot determine ψ.
        assert!(m4_leverage_weights(&[(0.0, 0.0); 5]).is_none());
    }
}
