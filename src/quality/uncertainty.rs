//! Reference uncertainty: total-station point covariances propagated (first order)
//! through the target frame to σ of α, β, γ.
//!
//! A total station measures across the line of sight by angle and along it by distance:
//! for a point at distance D, `σ_across = D·σ_angle` and `σ_along = σ_d + ppm·D`. The
//! point covariance is `σ_along²·l·lᵀ + σ_across²·(I − l·lᵀ)` with `l` the unit line of
//! sight. When the station position is not given, the line of sight is taken as the
//! screen normal (the station looks at the target head-on) at the given distance.
//! Alternatively an isotropic σ per coordinate can be given.

use crate::dataset::SurveyAccuracy;
use crate::geometry::{attitude_from_matrix, three_point_frame};
use nalgebra::{Matrix3, Vector3};

/// 1σ of the reference attitude, radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeSigma {
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub azimuth_rad: f64,
}

/// Covariance (m²) of one measured point.
pub fn point_covariance(
    p: &Vector3<f64>,
    normal: &Vector3<f64>,
    acc: &SurveyAccuracy,
) -> Matrix3<f64> {
    if let Some(s) = acc.point_sigma_mm {
        let s_m = s / 1000.0;
        return Matrix3::identity() * (s_m * s_m);
    }
    let (l, dist_m) = match acc.station_enh {
        Some(st) => {
            let v = p - Vector3::new(st[0], st[1], st[2]);
            let d = v.norm();
            if d > 1e-9 {
                (v / d, d)
            } else {
                (*normal, acc.distance_m)
            }
        }
        None => (*normal, acc.distance_m),
    };
    let across = dist_m * (acc.angle_sigma_arcsec / 3600.0).to_radians();
    let along = (acc.distance_sigma_mm + acc.distance_ppm * 1e-6 * dist_m * 1000.0) / 1000.0;
    let llt = l * l.transpose();
    llt * (along * along) + (Matrix3::identity() - llt) * (across * across)
}

/// First-order σ of (α, β, γ) from the three-point frame of a, b, c (metres).
/// Numerical Jacobian by central differences (step 1e-7 m); `None` if the frame is
/// degenerate.
pub fn attitude_sigma(pts: &[Vector3<f64>; 3], acc: &SurveyAccuracy) -> Option<AttitudeSigma> {
    let angles = |q: &[Vector3<f64>; 3]| -> Option<[f64; 3]> {
        let r = three_point_frame(&q[0], &q[1], &q[2]).ok()?;
        let a = attitude_from_matrix(&r)?;
        Some([a.roll_rad, a.pitch_rad, a.azimuth_rad])
    };
    let r0 = three_point_frame(&pts[0], &pts[1], &pts[2]).ok()?;
    let normal = Vector3::new(r0[(1, 0)], r0[(1, 1)], r0[(1, 2)]);
    let h = 1e-7;
    let mut var = [0.0f64; 3];
    for (k, p) in pts.iter().enumerate() {
        // J_k: 3 angles × 3 coordinates of point k.
        let mut jac = Matrix3::zeros();
        for c in 0..3 {
            let (mut lo, mut hi) = (*pts, *pts);
            lo[k][c] -= h;
            hi[k][c] += h;
            let (alo, ahi) = (angles(&lo)?, angles(&hi)?);
            for a in 0..3 {
                let mut d = ahi[a] - alo[a];
                if a > 0 {
                    // β and γ wrap at ±π.
                    d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                }
                jac[(a, c)] = d / (2.0 * h);
            }
        }
        let cov = jac * point_covariance(p, &normal, acc) * jac.transpose();
        for (a, v) in var.iter_mut().enumerate() {
            *v += cov[(a, a)];
        }
    }
    Some(AttitudeSigma {
        roll_rad: var[0].max(0.0).sqrt(),
        pitch_rad: var[1].max(0.0).sqrt(),
        azimuth_rad: var[2].max(0.0).sqrt(),
    })
}
