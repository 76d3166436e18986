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

/// Noise of one measured point: variance across the line of sight, along it (m²), and
/// the unit line of sight `l`; the covariance is `along²·l·lᵀ + across²·(I − l·lᵀ)`.
#[derive(Clone, Copy)]
struct PointNoise {
    across2: f64,
    along2: f64,
    l: Vector3<f64>,
}

fn point_noise(p: &Vector3<f64>, normal: &Vector3<f64>, acc: &SurveyAccuracy) -> PointNoise {
    if let Some(s) = acc.point_sigma_mm {
        let s_m = s / 1000.0;
        return PointNoise {
            across2: s_m * s_m,
            along2: s_m * s_m,
            l: *normal,
        };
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
    PointNoise {
        across2: across * across,
        along2: along * along,
        l,
    }
}

/// `v`, or 0 when negative or NaN.
fn non_negative(v: f64) -> f64 {
    v.max(0.0)
}

/// Covariance (m²) of one measured point.
pub fn point_covariance(
    p: &Vector3<f64>,
    normal: &Vector3<f64>,
    acc: &SurveyAccuracy,
) -> Matrix3<f64> {
    let n = point_noise(p, normal, acc);
    let llt = n.l * n.l.transpose();
    llt * n.along2 + (Matrix3::identity() - llt) * n.across2
}

/// First-order σ of (α, β, γ) from the three-point frame of a, b, c (metres); `None`
/// if the frame is degenerate or |α| is 90°.
///
/// The Jacobian is analytic: with `x̂ = (b − a)/|b − a|`, `n = (c − a) × (b − a)`,
/// `ŷ = n/|n|`, `ẑ = x̂ × ŷ`, a point perturbation changes `dx̂ = (I − x̂x̂ᵀ)·d(b − a)/|b − a|`,
/// `dŷ = (I − ŷŷᵀ)·dn/|n|`, `dẑ = dx̂ × ŷ + x̂ × dŷ`, and the angles by
/// `dα = dr₂₃/cos α`, `dβ = (r₁₃·dr₃₃ − r₃₃·dr₁₃)/(r₁₃² + r₃₃²)`,
/// `dγ = (r₂₁·dr₂₂ − r₂₂·dr₂₁)/(r₂₁² + r₂₂²)`.
///
/// Each angle's gradient is taken in reverse (one pass per angle, not one per
/// coordinate): an angle changing by `v_x·dx̂ + v_y·dŷ` has, with
/// `w = (I − ŷŷᵀ)·v_y/|n|`, the gradient `(I − x̂x̂ᵀ)·v_x/|b − a| + w × (c − a)` in
/// `b − a` and `(b − a) × w` in `c − a` (`w·(p × q) = q·(w × p)`); `dẑ`'s part is moved
/// onto `dx̂` and `dŷ` by the same identity.
pub fn attitude_sigma(pts: &[Vector3<f64>; 3], acc: &SurveyAccuracy) -> Option<AttitudeSigma> {
    let r = three_point_frame(&pts[0], &pts[1], &pts[2]).ok()?;
    attitude_from_matrix(&r)?;
    attitude_sigma_in_frame(pts, &r, acc)
}

/// As [`attitude_sigma`], given the (valid) three-point frame `r` of the points.
pub fn attitude_sigma_in_frame(
    pts: &[Vector3<f64>; 3],
    r: &Matrix3<f64>,
    acc: &SurveyAccuracy,
) -> Option<AttitudeSigma> {
    let [a, b, c] = pts;
    let (ab, ac) = (b - a, c - a);
    let (l_ab, n_norm) = (ab.norm(), ac.cross(&ab).norm());
    // The frame's rows are x̂, ŷ, ẑ (eq. 7).
    let row = |i: usize| Vector3::new(r[(i, 0)], r[(i, 1)], r[(i, 2)]);
    let (x, y, z) = (row(0), row(1), row(2));
    if !(l_ab.is_finite() && n_norm.is_finite()) || l_ab <= 0.0 || n_norm <= 0.0 {
        return None;
    }
    let (r13, r33, r21, r22) = (x.z, z.z, y.x, y.y);
    let cos_alpha = non_negative(1.0 - y.z * y.z).sqrt();
    let (db_den, dg_den) = (r13 * r13 + r33 * r33, r21 * r21 + r22 * r22);
    if cos_alpha < 1e-12 || db_den < 1e-24 || dg_den < 1e-24 {
        return None;
    }
    // The gradients in (b − a) and (c − a) of an angle that changes by v_x·dx̂ + v_y·dŷ.
    let gradients = |v_x: Vector3<f64>, v_y: Vector3<f64>| -> [Vector3<f64>; 2] {
        let w = (v_y - y * y.dot(&v_y)) / n_norm;
        [(v_x - x * x.dot(&v_x)) / l_ab + w.cross(&ac), ab.cross(&w)]
    };
    let e_z = Vector3::z();
    // dα = dŷ_z/cos α.
    let g_alpha = gradients(Vector3::zeros(), e_z / cos_alpha);
    // dβ = (r₁₃·dẑ_z − r₃₃·dx̂_z)/(r₁₃² + r₃₃²), with dẑ_z = dx̂·(ŷ × e_z) + dŷ·(e_z × x̂).
    let g_beta = gradients(
        (y.cross(&e_z) * r13 - e_z * r33) / db_den,
        e_z.cross(&x) * (r13 / db_den),
    );
    // dγ = (r₂₁·dŷ_y − r₂₂·dŷ_x)/(r₂₁² + r₂₂²).
    let g_gamma = gradients(Vector3::zeros(), Vector3::new(-r22, r21, 0.0) / dg_den);
    // Point a moves both differences (−g_ab − g_ac), b only b − a, c only c − a.
    let jac = [g_alpha, g_beta, g_gamma].map(|[g_ab, g_ac]| [-(g_ab + g_ac), g_ab, g_ac]);
    let mut var = [0.0f64; 3];
    // Without a station every point has the same noise (the line of sight is the normal).
    let shared = acc.station_enh.is_none().then(|| point_noise(a, &y, acc));
    for (k, p) in pts.iter().enumerate() {
        // g·C·gᵀ with C = across²·I + (along² − across²)·l·lᵀ.
        let n = shared.unwrap_or_else(|| point_noise(p, &y, acc));
        for (v, g) in var.iter_mut().zip(&jac) {
            let g = &g[k];
            *v += n.across2 * g.norm_squared() + (n.along2 - n.across2) * g.dot(&n.l).powi(2);
        }
    }
    Some(AttitudeSigma {
        roll_rad: non_negative(var[0]).sqrt(),
        pitch_rad: non_negative(var[1]).sqrt(),
        azimuth_rad: non_negative(var[2]).sqrt(),
    })
}
