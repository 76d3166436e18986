//! The paper's angle decomposition (eqs. 2 and 8): `R = Ry(β)·Rx(α)·Rz(γ)`.
//!
//! `R = Rₛⁿ` maps engineering-frame vectors into target coordinates (`Lₛ = R·Lₙ`).
//! α (roll, 滚转角) turns about the target X axis, β (pitch, 俯仰角) about the target
//! Y axis, γ (azimuth, 方位角) about the vertical. All angles are in radians.

use nalgebra::{Matrix3, Vector3};

/// Attitude angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attitude {
    /// α, roll about the target X axis, radians, valid for |α| < π/2.
    pub roll_rad: f64,
    /// β, pitch about the target Y axis, radians, in (−π, π].
    pub pitch_rad: f64,
    /// γ, azimuth about the vertical, radians, in (−π, π].
    pub azimuth_rad: f64,
}

/// `Rx(α) = [[1, 0, 0], [0, cos α, sin α], [0, −sin α, cos α]]`.
pub fn rot_x(alpha_rad: f64) -> Matrix3<f64> {
    let (s, c) = alpha_rad.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// `Ry(β) = [[cos β, 0, −sin β], [0, 1, 0], [sin β, 0, cos β]]`.
pub fn rot_y(beta_rad: f64) -> Matrix3<f64> {
    let (s, c) = beta_rad.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// `Rz(γ) = [[cos γ, sin γ, 0], [−sin γ, cos γ, 0], [0, 0, 1]]`.
pub fn rot_z(gamma_rad: f64) -> Matrix3<f64> {
    let (s, c) = gamma_rad.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// `R = Ry(β)·Rx(α)·Rz(γ)` (eq. 8 multiplied out).
pub fn matrix_from_attitude(att: &Attitude) -> Matrix3<f64> {
    rot_y(att.pitch_rad) * rot_x(att.roll_rad) * rot_z(att.azimuth_rad)
}

/// Inverts eq. 8: `α = asin(r₂₃)`, `β = atan2(−r₁₃, r₃₃)`, `γ = atan2(−r₂₁, r₂₂)`.
///
/// Returns `None` when the matrix has a non-finite entry or when |α| is within
/// 1e-9 rad of 90° (gimbal lock: β and γ are then not separable).
pub fn attitude_from_matrix(r: &Matrix3<f64>) -> Option<Attitude> {
    if r.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let r23 = r[(1, 2)].clamp(-1.0, 1.0);
    let roll_rad = r23.asin();
    if (std::f64::consts::FRAC_PI_2 - roll_rad.abs()) < 1e-9 {
        return None;
    }
    Some(Attitude {
        roll_rad,
        pitch_rad: (-r[(0, 2)]).atan2(r[(2, 2)]),
        azimuth_rad: (-r[(1, 0)]).atan2(r[(1, 1)]),
    })
}

/// "Up" in target coordinates: `u = R·(0, 0, 1) = (−cos α sin β, sin α, cos α cos β)`.
pub fn up_from_roll_pitch(roll_rad: f64, pitch_rad: f64) -> Vector3<f64> {
    let (sa, ca) = roll_rad.sin_cos();
    let (sb, cb) = pitch_rad.sin_cos();
    Vector3::new(-ca * sb, sa, ca * cb)
}

/// Roll and pitch (radians) from an "up" vector in target coordinates; the inverse of
/// [`up_from_roll_pitch`]. The vector need not be unit length. `None` if it is zero
/// or not finite.
pub fn roll_pitch_from_up(u: &Vector3<f64>) -> Option<(f64, f64)> {
    let norm = u.norm();
    if !norm.is_finite() || norm < 1e-300 {
        return None;
    }
    let u = u / norm;
    let roll_rad = (u.y.clamp(-1.0, 1.0)).asin();
    let pitch_rad = (-u.x).atan2(u.z);
    Some((roll_rad, pitch_rad))
}
