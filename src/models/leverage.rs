//! How a model's parameters carry the poses' noise into a corrected reading, averaged
//! over the calibrated range (the verdict and the planner use this): a new reading lies
//! anywhere in the box the calibration's readings span, not only where the poses were,
//! and its leverage there is on average above the poses' own mean (p/n): [`range_weights`].
//!
//! M4's three parameters are shared by roll and pitch.
//!
//! Near `Q = I`, with `Q = Ry(δβ)·Rx(δα)·Rz(ψ) ≈ I + δα·Lx + δβ·Ly + ψ·Lz` (L the
//! generators, antisymmetric), the corrected "up" `u_s = Qᵀ·u_q` moves by
//! `−(δα·Lx + δβ·Ly + ψ·Lz)·u`, and with `α = asin u_y`, `β = atan2(−u_x, u_z)`:
//! `dα = du_y / cos α`, `dβ = (u_x·du_z − u_z·du_x) / cos² α`. So for a reading (α, β):
//! δα moves (α, β) by (−cos β, −sin β·tan α), δβ by (0, −1) and ψ by
//! (−sin β, cos β·tan α): a heading error couples each angle to the other.

use crate::geometry::up_from_roll_pitch;
use crate::models::ModelId;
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

/// Points spread evenly over the calibrated range (the midpoints of a 9 × 9 grid of cells:
/// a uniform reading over it, to within 0.3 % in its leverage). The calibrated range is
/// the box the n readings span, widened on each side by half their mean step (half a
/// (n − 1)-th of the span): a plan's poses reach the ends of the range they are planned
/// for, poses at random fall short of theirs by a whole mean step on average, and half a
/// step is between the two (tests/coverage_simulation.rs: 95.1 % and 94.5 % of new readings
/// at random tilts, 96.3 % and 96.2 % at a plan's, roll and pitch).
pub fn range_grid(readings_rad: &[(f64, f64)]) -> Vec<(f64, f64)> {
    const K: usize = 9;
    let span = |pick: fn(&(f64, f64)) -> f64| {
        readings_rad
            .iter()
            .map(pick)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    };
    let (r, p) = (span(|r| r.0), span(|r| r.1));
    if !(r.0.is_finite() && r.1.is_finite() && p.0.is_finite() && p.1.is_finite()) {
        return Vec::new();
    }
    let n = readings_rad.len();
    let widen = |(lo, hi): (f64, f64)| {
        let pad = if n > 1 {
            (hi - lo) / (2 * (n - 1)) as f64
        } else {
            0.0
        };
        (lo - pad, hi + pad)
    };
    let (r, p) = (widen(r), widen(p));
    let at = |(lo, hi): (f64, f64), k: usize| lo + (hi - lo) * (k as f64 + 0.5) / K as f64;
    (0..K * K).map(|k| (at(r, k % K), at(p, k / K))).collect()
}

/// The regressors of a per-angle linear model on angle `angle` at a reading, padded to 3
/// (M0 and M1: an offset; M2: the angle's own reading and an offset; M3: both readings
/// and an offset), and how many are used.
fn regressors(model: ModelId, (roll, pitch): (f64, f64), angle: usize) -> (Vector3<f64>, usize) {
    let own = if angle == 0 { roll } else { pitch };
    match model {
        ModelId::M2 => (Vector3::new(own, 1.0, 0.0), 2),
        ModelId::M3 => (Vector3::new(roll, pitch, 1.0), 3),
        _ => (Vector3::new(1.0, 0.0, 0.0), 1),
    }
}

/// The leverage weights of `model` fitted at these readings (radians), averaged over the
/// calibrated range ([`range_grid`]): `w[a][b]` such that the parameters' part of a
/// corrected reading's variance on angle a, for a reading anywhere in the range, is on
/// average `Σ_b w[a][b]·σ_b²` when each pose's residual has variance σ_b² on angle b. For
/// the per-angle models `w[a][a] = mean over the range of xᵀ(XᵀX)⁻¹x` and `w[a][b] = 0`;
/// for M4, with `A_b = Σᵢ j_b,i·j_b,iᵀ`, `A = A₀ + A₁` and `G_a` the mean of `j_a·j_aᵀ`
/// over the range: `w[a][b] = tr(A⁻¹·A_b·A⁻¹·G_a)`. `None` when the readings do not
/// determine the parameters.
pub fn range_weights(model: ModelId, readings_rad: &[(f64, f64)]) -> Option<[[f64; 2]; 2]> {
    let at = grid_weights(model, readings_rad)?;
    let g = at.len() as f64;
    let mut mean = [[0.0; 2]; 2];
    for w in &at {
        for (m, v) in mean.iter_mut().flatten().zip(w.iter().flatten()) {
            *m += v / g;
        }
    }
    Some(mean)
}

/// [`range_weights`] at each point of [`range_grid`] (their mean is `range_weights`).
pub fn grid_weights(model: ModelId, readings_rad: &[(f64, f64)]) -> Option<Vec<[[f64; 2]; 2]>> {
    let grid = range_grid(readings_rad);
    if grid.is_empty() {
        return None;
    }
    let out: Vec<[[f64; 2]; 2]> = if model == ModelId::M4 {
        let mut parts = [Matrix3::<f64>::zeros(); 2];
        for &(roll, pitch) in readings_rad {
            let j = m4_jacobian(roll, pitch)?;
            for (part, row) in parts.iter_mut().zip(&j) {
                *part += row * row.transpose();
            }
        }
        let inv = well_conditioned_inverse(&(parts[0] + parts[1]))?;
        let sandwich = [inv * parts[0] * inv, inv * parts[1] * inv];
        let mut out = Vec::with_capacity(grid.len());
        for &(roll, pitch) in &grid {
            let j = m4_jacobian(roll, pitch)?;
            let w = |a_: usize, b: usize| j[a_].dot(&(sandwich[b] * j[a_]));
            out.push([[w(0, 0), w(0, 1)], [w(1, 0), w(1, 1)]]);
        }
        out
    } else {
        let mut out = vec![[[0.0; 2]; 2]; grid.len()];
        for angle in 0..2 {
            let used = regressors(model, (0.0, 0.0), angle).1;
            let mut a =
                Matrix3::from_diagonal(&Vector3::from_fn(|k, _| if k >= used { 1.0 } else { 0.0 }));
            for &r in readings_rad {
                let x = regressors(model, r, angle).0;
                a += x * x.transpose();
            }
            let inv = well_conditioned_inverse(&a)?;
            for (w, &r) in out.iter_mut().zip(&grid) {
                let x = regressors(model, r, angle).0;
                w[angle][angle] = x.dot(&(inv * x));
            }
        }
        out
    };
    out.iter()
        .flatten()
        .flatten()
        .all(|v| v.is_finite())
        .then_some(out)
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
    fn over_the_range_a_line_s_leverage_is_one_over_n_plus_the_spread_s_share() {
        // M2 on one angle with readings at ±1 (n = 4, two at each end, x̄ = 0, Sxx = 4):
        // h(x) = 1/4 + x²/4, and over the range (±1 widened by half the mean step 2/3 on
        // each side: ±4/3) its mean is 1/4 + E[x²]/4, E[x²] over the 9 cells' midpoints.
        let r = [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)];
        let w = range_weights(ModelId::M2, &r).unwrap();
        let half = 4.0 / 3.0;
        let e_x2: f64 = (0..9)
            .map(|k| (half * ((2 * k + 1) as f64 / 9.0 - 1.0)).powi(2))
            .sum::<f64>()
            / 9.0;
        assert!((w[0][0] - (0.25 + e_x2 / 4.0)).abs() < 1e-12, "{w:?}");
        assert!((w[1][1] - w[0][0]).abs() < 1e-12 && w[0][1] == 0.0);
        // An offset only: 1/n everywhere.
        let w0 = range_weights(ModelId::M0, &r).unwrap();
        assert!((w0[0][0] - 0.25).abs() < 1e-12);
        // Poses bunched in the middle of a wider range lever a reading at its edges more.
        let bunched = [
            (-1.0, -1.0),
            (-0.1, 0.0),
            (0.0, 0.1),
            (0.1, 0.0),
            (1.0, 1.0),
        ];
        let wb = range_weights(ModelId::M2, &bunched).unwrap();
        assert!(wb[0][0] > 2.0 / 5.0, "{wb:?}");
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
