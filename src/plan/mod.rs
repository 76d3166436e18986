//! Planning a calibration before the target is tilted: for a plan of poses (their tilts,
//! the reflector rectangle, the survey's precision per point, the inclinometer's σ), the
//! 95 % error of one corrected new reading that the calibration would give, the standard
//! errors of the model's parameters and the reference's σ per pose.
//!
//! The error model, for the paper's per-axis model M2 (`α = k₁·α′ + b₁`, `β = k₂·β′ + b₂`,
//! fitted by ordinary least squares of the reference on the reading): pose i's reference
//! angle has the first-order σ of the three-point frame of its reflectors
//! ([`crate::quality::uncertainty::attitude_sigma`]) and its reading σ_incl/√m (m readings
//! averaged), so its residual has variance `s_i² = σ_ref,i² + σ_incl²/m` (k ≈ 1). With the
//! design rows `x_i = [1, t_i]` (t the planned tilt, degrees) the parameters' covariance
//! is `V = (XᵀX)⁻¹ (Σ s_i² x_i x_iᵀ) (XᵀX)⁻¹`. A new reading at a true tilt t₀, corrected,
//! errs by `[1, t₀]·(p̂ − p) + k·ε` with ε its own noise (σ_incl): variance
//! `[1, t₀] V [1, t₀]ᵀ + σ_incl²`, averaged over the planned tilts (their mean leverage,
//! as the report's verdict takes p/n: `src/report/verdict.rs`); the 95 % error is 1.96 ×
//! its square root. The reference's own noise
//! enters only through the parameters: it is not an error of the corrected reading.
//! `tests/plan_simulation.rs` checks the prediction against simulated calibrations.

use crate::angles::RollPitch;
use crate::dataset::SurveyAccuracy;
use crate::geometry::euler::{matrix_from_attitude, Attitude};
use crate::message;
use crate::message::Message;
use crate::quality::uncertainty::attitude_sigma;
use nalgebra::{Matrix2, Vector2, Vector3};

/// 1.96: the two-sided 95 % point of the normal distribution.
const Z95: f64 = 1.96;

/// A plan of a calibration.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanInput {
    /// The poses' true tilts (roll α, pitch β), degrees; at least 3.
    pub tilts_deg: Vec<RollPitch>,
    /// Half-range of the tilts the target is used at, degrees, > 0 per angle (checked; the
    /// planned tilts are meant to span it).
    pub use_range_deg: RollPitch,
    /// Half-width (along target X, a–b) and half-height (a–c) of the reflector
    /// rectangle, metres, > 0.
    pub half_width_m: f64,
    pub half_height_m: f64,
    /// The survey's precision per point (its random part: what differs between the
    /// prisms of one pose).
    pub survey: SurveyAccuracy,
    /// σ of one inclinometer reading, degrees, ≥ 0 (in the calibration and in use).
    pub inclinometer_sigma_deg: f64,
    /// Readings averaged per pose, ≥ 1.
    pub readings_per_pose: usize,
}

/// What a plan predicts (M2).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanPrediction {
    /// 95 % error of one corrected new reading, degrees, per angle.
    pub predicted_95_deg: RollPitch,
    /// Median σ of the reference angles per pose, degrees.
    pub reference_sigma_deg: RollPitch,
    /// Standard errors of k₁ and k₂ (dimensionless).
    pub se_k: RollPitch,
    /// Standard errors of b₁ and b₂, degrees.
    pub se_b_deg: RollPitch,
}

/// `count` tilts spread over ±`range_deg`: roll on an even grid, pitch on the same grid in
/// the order of a stride coprime with `count`, so that both angles cover their range and
/// do not move together (the corners and the centre both appear for 9 or more).
pub fn suggested_tilts(count: usize, range_deg: RollPitch) -> Vec<RollPitch> {
    let grid = |i: usize, r: f64| {
        if count == 1 {
            0.0
        } else {
            r * (2.0 * i as f64 / (count - 1) as f64 - 1.0)
        }
    };
    // The stride nearest the golden section that is coprime with `count`.
    let mut stride = ((count as f64) * 0.618).round().max(1.0) as usize;
    while count > 1 && gcd(stride, count) != 1 {
        stride += 1;
    }
    (0..count)
        .map(|i| {
            RollPitch::new(
                grid(i, range_deg.roll_deg),
                grid((i * stride) % count.max(1), range_deg.pitch_deg),
            )
        })
        .collect()
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// The reflectors a, b, c of the rectangle at a pose's attitude (target frame: a, b along
/// X, a, c along Z), metres, with the target's centre at the origin.
fn reflectors(half_width_m: f64, half_height_m: f64, tilt: RollPitch) -> [Vector3<f64>; 3] {
    let r = matrix_from_attitude(&Attitude {
        roll_rad: tilt.roll_deg.to_radians(),
        pitch_rad: tilt.pitch_deg.to_radians(),
        azimuth_rad: 0.0,
    });
    let (w, h) = (half_width_m, half_height_m);
    [
        r.transpose() * Vector3::new(-w, 0.0, -h),
        r.transpose() * Vector3::new(w, 0.0, -h),
        r.transpose() * Vector3::new(-w, 0.0, h),
    ]
}

/// The prediction of a plan for M2; `Err` names the first setting out of range.
pub fn predict_m2(p: &PlanInput) -> Result<PlanPrediction, Message> {
    if p.tilts_deg.len() < 3 {
        return Err(message!("plan_poses", "a plan needs at least 3 poses"));
    }
    let finite = |v: f64| v.is_finite();
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !p
        .tilts_deg
        .iter()
        .all(|t| finite(t.roll_deg) && finite(t.pitch_deg))
        || !p
            .tilts_deg
            .iter()
            .all(|t| t.roll_deg.abs() < 60.0 && t.pitch_deg.abs() < 60.0)
    {
        return Err(message!(
            "plan_tilts",
            "every planned tilt must be a number within ±60°"
        ));
    }
    if !positive(p.use_range_deg.roll_deg) || !positive(p.use_range_deg.pitch_deg) {
        return Err(message!("plan_range", "the range of use must be positive"));
    }
    if !positive(p.half_width_m) || !positive(p.half_height_m) {
        return Err(message!(
            "plan_target",
            "the reflector rectangle must have a positive size"
        ));
    }
    if !(finite(p.inclinometer_sigma_deg) && p.inclinometer_sigma_deg >= 0.0) {
        return Err(message!(
            "plan_inclinometer",
            "the inclinometer σ must not be negative"
        ));
    }
    if p.readings_per_pose == 0 {
        return Err(message!("plan_readings", "at least one reading per pose"));
    }
    p.survey.validate()?;
    // σ of the reference per pose, degrees.
    let mut sigma = Vec::with_capacity(p.tilts_deg.len());
    for t in &p.tilts_deg {
        let pts = reflectors(p.half_width_m, p.half_height_m, *t);
        let s = attitude_sigma(&pts, &p.survey).ok_or_else(|| {
            message!(
                "plan_frame",
                "a planned pose gives no frame (the rectangle is degenerate)"
            )
        })?;
        sigma.push(RollPitch::new(
            s.roll_rad.to_degrees(),
            s.pitch_rad.to_degrees(),
        ));
    }
    let reading_var = p.inclinometer_sigma_deg.powi(2) / p.readings_per_pose as f64;
    let per_angle = |tilt: fn(&RollPitch) -> f64| -> Result<(f64, f64, f64), Message> {
        let mut xtx = Matrix2::zeros();
        let mut meat = Matrix2::zeros();
        for (t, s) in p.tilts_deg.iter().zip(&sigma) {
            let x = Vector2::new(1.0, tilt(t));
            let var = tilt(s).powi(2) + reading_var;
            xtx += x * x.transpose();
            meat += x * x.transpose() * var;
        }
        let inv = xtx
            .try_inverse()
            .filter(|m| m.iter().all(|v| v.is_finite()))
            .ok_or_else(|| {
                message!(
                    "plan_span",
                    "the planned tilts do not vary: they cannot determine k and b"
                )
            })?;
        let v = inv * meat * inv;
        // The parameters' part at the planned tilts themselves (their mean leverage, as
        // the verdict's p/n), plus the reading's own noise.
        let at_poses = p
            .tilts_deg
            .iter()
            .map(|t| {
                let x = Vector2::new(1.0, tilt(t));
                (x.transpose() * v * x)[(0, 0)]
            })
            .sum::<f64>()
            / p.tilts_deg.len() as f64;
        let mean_var = at_poses + p.inclinometer_sigma_deg.powi(2);
        Ok((Z95 * mean_var.sqrt(), v[(1, 1)].sqrt(), v[(0, 0)].sqrt()))
    };
    let (roll95, se_k1, se_b1) = per_angle(|t| t.roll_deg)?;
    let (pitch95, se_k2, se_b2) = per_angle(|t| t.pitch_deg)?;
    let median = |f: fn(&RollPitch) -> f64| {
        let mut v: Vec<f64> = sigma.iter().map(f).collect();
        crate::stats::median(&mut v).unwrap_or(f64::NAN)
    };
    Ok(PlanPrediction {
        predicted_95_deg: RollPitch::new(roll95, pitch95),
        reference_sigma_deg: RollPitch::new(median(|s| s.roll_deg), median(|s| s.pitch_deg)),
        se_k: RollPitch::new(se_k1, se_k2),
        se_b_deg: RollPitch::new(se_b1, se_b2),
    })
}

/// The smallest number of poses, spread by [`suggested_tilts`] over `range_deg`, whose
/// predicted 95 % error is within `tolerance_deg` on both angles (the rest of `base` as
/// given), searched up to `limit`; `Err` with the reason when none is: the sensor's own
/// noise (1.96 σ_incl) already reaches the tolerance, or `limit` poses do not suffice.
pub fn poses_needed(
    base: &PlanInput,
    range_deg: RollPitch,
    tolerance_deg: f64,
    limit: usize,
) -> Result<usize, Message> {
    if !(tolerance_deg.is_finite() && tolerance_deg > 0.0) {
        return Err(message!("plan_tolerance", "the tolerance must be positive"));
    }
    if Z95 * base.inclinometer_sigma_deg >= tolerance_deg {
        return Err(message!(
            "plan_sensor_noise",
            "no number of poses can show {tolerance_deg}°: one reading of the inclinometer alone errs by ±{floor_deg}° (95 %); a more precise inclinometer, or averaging readings in use, is needed",
            tolerance_deg = crate::format::num(tolerance_deg),
            floor_deg = crate::format::fixed(Z95 * base.inclinometer_sigma_deg, 4)
        ));
    }
    let within = |n: usize| -> Result<bool, Message> {
        let plan = PlanInput {
            tilts_deg: suggested_tilts(n, range_deg),
            ..base.clone()
        };
        let p = predict_m2(&plan)?.predicted_95_deg;
        Ok(p.roll_deg <= tolerance_deg && p.pitch_deg <= tolerance_deg)
    };
    // The prediction falls with n: doubling, then bisecting.
    let mut hi = 3;
    while !within(hi)? {
        if hi >= limit {
            return Err(message!(
                "plan_poses_beyond",
                "{limit} poses would not show {tolerance_deg}°: the reference is too coarse for it (a closer station, a more precise total station or a larger reflector rectangle)",
                limit,
                tolerance_deg = crate::format::num(tolerance_deg)
            ));
        }
        hi = (hi * 2).min(limit);
    }
    let mut lo = hi / 2;
    while lo + 1 < hi {
        let mid = (lo + hi) / 2;
        if mid >= 3 && within(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi.max(3))
}
