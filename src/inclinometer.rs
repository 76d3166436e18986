//! Inclinometer readings: raw axis tilts θx, θy and the angles α′, β′ they imply.
//!
//! A dual-axis inclinometer reports, for each sensitive axis, the angle between that axis
//! and the horizontal plane: `θx = asin(u·x̂_q)`, `θy = asin(u·ŷ_q)`, where `u` is "up" in
//! sensor coordinates. With the paper's decomposition `R = Ry(β)·Rx(α)·Rz(γ)` an ideally
//! mounted sensor reads `θy = α` and `sin θx = −cos α · sin β`, hence
//! `α′ = θy`, `β′ = −asin(sin θx / cos θy)`. (The paper's eq. 6 puts the cosine on α,
//! which belongs to the other rotation order; this crate does not use it.)

use crate::geometry::up_from_roll_pitch;
use nalgebra::Vector3;

/// Why a pair of raw tilts cannot be converted.
#[derive(Debug, Clone, PartialEq)]
pub enum TiltError {
    /// A tilt is NaN or infinite.
    NotFinite,
    /// |θx| or |θy| is 90° or more.
    OutOfRange,
    /// `sin²θx + sin²θy > 1`: no direction of "up" gives these two tilts.
    Inconsistent,
}

impl TiltError {
    /// What is wrong, for a person.
    pub fn message(&self) -> crate::message::Message {
        match self {
            TiltError::NotFinite => {
                crate::message!("tilt_not_finite", "tilt is not a finite number")
            }
            TiltError::OutOfRange => crate::message!(
                "tilt_out_of_range",
                "tilt must lie strictly between −90° and 90°"
            ),
            TiltError::Inconsistent => crate::message!(
                "tilts_inconsistent",
                "sin²θx + sin²θy exceeds 1: no attitude gives these two tilts"
            ),
        }
    }
}

impl std::fmt::Display for TiltError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message().message)
    }
}

/// Angles (α′, β′) in radians from raw tilts (θx, θy) in radians.
pub fn angles_from_tilts(tilt_x_rad: f64, tilt_y_rad: f64) -> Result<(f64, f64), TiltError> {
    reading_from_tilts(tilt_x_rad, tilt_y_rad).map(|(angles, _)| angles)
}

/// As [`angles_from_tilts`], with "up" in sensor coordinates from [`up_from_tilts`]: the
/// same vector as `up_from_roll_pitch(α′, β′)` (`sin α′ = sin θy`,
/// `−cos α′·sin β′ = sin θx`, `cos α′·cos β′ = √(1 − sin²θx − sin²θy)`), without
/// computing it again from the angles.
pub fn reading_from_tilts(
    tilt_x_rad: f64,
    tilt_y_rad: f64,
) -> Result<((f64, f64), Vector3<f64>), TiltError> {
    // Validates range and consistency; the sensor is taken to be upright (|β′| ≤ 90°).
    let up = up_from_tilts(tilt_x_rad, tilt_y_rad)?;
    let s = (up.x / tilt_y_rad.cos()).clamp(-1.0, 1.0);
    Ok(((tilt_y_rad, -s.asin()), up))
}

/// Raw tilts (θx, θy) in radians that an ideally mounted sensor reads at roll α and
/// pitch β (radians).
pub fn tilts_from_angles(roll_rad: f64, pitch_rad: f64) -> (f64, f64) {
    let u = up_from_roll_pitch(roll_rad, pitch_rad);
    ((u.x.clamp(-1.0, 1.0)).asin(), (u.y.clamp(-1.0, 1.0)).asin())
}

/// Unit "up" vector in sensor coordinates from raw tilts (radians), assuming the sensor
/// is upright (u.z ≥ 0).
pub fn up_from_tilts(tilt_x_rad: f64, tilt_y_rad: f64) -> Result<Vector3<f64>, TiltError> {
    if !tilt_x_rad.is_finite() || !tilt_y_rad.is_finite() {
        return Err(TiltError::NotFinite);
    }
    let half_pi = std::f64::consts::FRAC_PI_2;
    if tilt_x_rad.abs() >= half_pi || tilt_y_rad.abs() >= half_pi {
        return Err(TiltError::OutOfRange);
    }
    let (sx, sy) = (tilt_x_rad.sin(), tilt_y_rad.sin());
    let zz = 1.0 - sx * sx - sy * sy;
    if zz < -1e-12 {
        return Err(TiltError::Inconsistent);
    }
    Ok(Vector3::new(sx, sy, zz.max(0.0).sqrt()))
}
