//! Reference uncertainty: total-station point covariances propagated (first order)
//! through the target frame to σ of α, β, γ.
//!
//! A total station measures across the line of sight by angle and along it by distance:
//! for a point at distance D, `σ_across = D·σ_angle` and `σ_along` the EDM's random part
//! per point (`distance_random_mm`). What is common to the prisms of one pose — the EDM's
//! additive constant and ppm scale, the station's position and orientation — moves the
//! whole target and leaves its roll and pitch alone; without a random part the whole
//! stated `σ_d + ppm·D` is taken per point. The point covariance is
//! `σ_along²·l·lᵀ + σ_across²·(I − l·lᵀ)` with `l` the unit line of sight. When the
//! station position is not given, the line of sight is taken as the screen normal (the
//! station looks at the target head-on) at the given distance. Alternatively an isotropic
//! σ per coordinate can be given.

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
    // The EDM's part that differs between the prisms of one pose; without it, all of its
    // stated σ (constant and ppm), as if none of it were common to the pose.
    let along = match acc.distance_random_mm {
        Some(r) => r / 1000.0,
        None => (acc.distance_sigma_mm + acc.distance_ppm * 1e-6 * dist_m * 1000.0) / 1000.0,
    };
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
pub fn attitude_sigma(pts: &[Vector3<f64>; 3], acc: &SurveyAccuracy) -> Option<AttitudeSigma> {
    let r = three_point_frame(&pts[0], &pts[1], &pts[2]).ok()?;
    attitude_from_matrix(&r)?;
    attitude_sigma_in_frame(pts, &r, acc)
}

/// As [`attitude_sigma`], given the (valid) frame `r` of the points: three points (a, b,
/// c: the three-point frame) or four (a, b, c, d: the four-point least-squares frame).
pub fn attitude_sigma_in_frame(
    pts: &[Vector3<f64>],
    r: &Matrix3<f64>,
    acc: &SurveyAccuracy,
) -> Option<AttitudeSigma> {
    let c = attitude_covariance(pts, r, acc)?;
    Some(AttitudeSigma {
        roll_rad: non_negative(c[(0, 0)]).sqrt(),
        pitch_rad: non_negative(c[(1, 1)]).sqrt(),
        azimuth_rad: non_negative(c[(2, 2)]).sqrt(),
    })
}

/// First-order covariance (rad²) of (α, β, γ) of the frame `r` of three points (a, b, c:
/// the three-point frame, eq. 7) or four (a, b, c, d: the four-point least-squares frame);
/// `None` for another count or a degenerate frame.
///
/// An angle changes by `v_x·dx̂ + v_y·dŷ` (the frame's rows), with
/// `dα = dŷ_z/cos α`, `dβ = (r₁₃·dẑ_z − r₃₃·dx̂_z)/(r₁₃² + r₃₃²)`,
/// `dγ = (r₂₁·dŷ_y − r₂₂·dŷ_x)/(r₂₁² + r₂₂²)` and `dẑ = dx̂ × ŷ + x̂ × dŷ` moved onto
/// `dx̂` and `dŷ` by `w·(p × q) = q·(w × p)`. Each angle's gradient in the points is then
/// taken in reverse (one pass per angle, not one per coordinate).
///
/// Three points: `x̂ = (b − a)/|b − a|`, `n = (c − a) × (b − a)`, `ŷ = n/|n|`; with
/// `w = (I − ŷŷᵀ)·v_y/|n|` the gradient is `(I − x̂x̂ᵀ)·v_x/|b − a| + w × (c − a)` in
/// `b − a` and `(b − a) × w` in `c − a`.
///
/// Four points: ŷ is the eigenvector of the smallest eigenvalue λ₃ of the scatter
/// `S = Σ qᵢqᵢᵀ` (`qᵢ` the points less their centroid), so to first order
/// `dŷ = Σⱼ eⱼ·(eⱼᵀ·dS·ŷ)/(λ₃ − λⱼ)` over the other two eigenvectors, with
/// `eⱼᵀ·dS·ŷ = Σᵢ (rᵢ·eⱼ + (eⱼ·qᵢ)·ŷ)·dpᵢ` (`rᵢ = qᵢ·ŷ`; the centroid's share cancels as
/// `Σ qᵢ = 0`); `x̂ = u/|u|` with `u = (b − a) − ŷ·((b − a)·ŷ)`, whose change moves both
/// `b − a` and ŷ. `tests/reference_quality.rs` compares both with finite differences.
pub fn attitude_covariance(
    pts: &[Vector3<f64>],
    r: &Matrix3<f64>,
    acc: &SurveyAccuracy,
) -> Option<Matrix3<f64>> {
    // The frame's rows are x̂, ŷ, ẑ (eq. 7).
    let row = |i: usize| Vector3::new(r[(i, 0)], r[(i, 1)], r[(i, 2)]);
    let (x, y, z) = (row(0), row(1), row(2));
    let (r13, r33, r21, r22) = (x.z, z.z, y.x, y.y);
    let cos_alpha = non_negative(1.0 - y.z * y.z).sqrt();
    let (db_den, dg_den) = (r13 * r13 + r33 * r33, r21 * r21 + r22 * r22);
    if cos_alpha < 1e-12 || db_den < 1e-24 || dg_den < 1e-24 {
        return None;
    }
    let linear = FrameLinear::new(pts, &x, &y)?;
    let e_z = Vector3::z();
    // (v_x, v_y) of α, β, γ.
    let angles = [
        (Vector3::zeros(), e_z / cos_alpha),
        (
            (y.cross(&e_z) * r13 - e_z * r33) / db_den,
            e_z.cross(&x) * (r13 / db_den),
        ),
        (Vector3::zeros(), Vector3::new(-r22, r21, 0.0) / dg_den),
    ];
    let jac: Vec<Vec<Vector3<f64>>> = angles
        .iter()
        .map(|(v_x, v_y)| linear.gradients(v_x, v_y))
        .collect();
    // Without a station every point has the same noise (the line of sight is the normal).
    let shared = acc
        .station_enh
        .is_none()
        .then(|| point_noise(&pts[0], &y, acc));
    let mut cov = Matrix3::<f64>::zeros();
    for (k, p) in pts.iter().enumerate() {
        // gᵤ·C·g_vᵀ with C = across²·I + (along² − across²)·l·lᵀ.
        let n = shared.unwrap_or_else(|| point_noise(p, &y, acc));
        for u in 0..3 {
            for v in u..3 {
                let (gu, gv) = (&jac[u][k], &jac[v][k]);
                let c =
                    n.across2 * gu.dot(gv) + (n.along2 - n.across2) * gu.dot(&n.l) * gv.dot(&n.l);
                cov[(u, v)] += c;
                if u != v {
                    cov[(v, u)] += c;
                }
            }
        }
    }
    cov.iter().all(|v| v.is_finite()).then_some(cov)
}

/// The first-order change of a frame's x̂ and ŷ with its points.
enum FrameLinear<'a> {
    Three {
        pts: &'a [Vector3<f64>],
        x: Vector3<f64>,
        y: Vector3<f64>,
        l_ab: f64,
        n_norm: f64,
    },
    Four {
        pts: &'a [Vector3<f64>],
        x: Vector3<f64>,
        y: Vector3<f64>,
        /// The points less their centroid.
        q: [Vector3<f64>; 4],
        /// The other two eigenvectors of the scatter, with `1/(λ₃ − λⱼ)`.
        others: [(Vector3<f64>, f64); 2],
        u_norm: f64,
    },
}

impl<'a> FrameLinear<'a> {
    fn new(pts: &'a [Vector3<f64>], x: &Vector3<f64>, y: &Vector3<f64>) -> Option<Self> {
        match pts.len() {
            3 => {
                let (ab, ac) = (pts[1] - pts[0], pts[2] - pts[0]);
                let (l_ab, n_norm) = (ab.norm(), ac.cross(&ab).norm());
                (l_ab.is_finite() && n_norm.is_finite() && l_ab > 0.0 && n_norm > 0.0).then_some(
                    FrameLinear::Three {
                        pts,
                        x: *x,
                        y: *y,
                        l_ab,
                        n_norm,
                    },
                )
            }
            4 => {
                let centroid = (pts[0] + pts[1] + pts[2] + pts[3]) / 4.0;
                let q = [0, 1, 2, 3].map(|i| pts[i] - centroid);
                let scatter = q
                    .iter()
                    .fold(Matrix3::<f64>::zeros(), |s, v| s + v * v.transpose());
                if scatter.iter().any(|v| !v.is_finite()) {
                    return None;
                }
                let eig = nalgebra::SymmetricEigen::try_new(scatter, f64::EPSILON, 1000)?;
                let lambda3 = y.dot(&(scatter * y));
                // The two eigenvectors least parallel to ŷ.
                let mut order = [0usize, 1, 2];
                order.sort_by(|&i, &j| {
                    let (vi, vj) = (eig.eigenvectors.column(i), eig.eigenvectors.column(j));
                    vi.dot(y).abs().total_cmp(&vj.dot(y).abs())
                });
                let mut others = [(Vector3::zeros(), 0.0); 2];
                for (o, &i) in others.iter_mut().zip(&order[..2]) {
                    let gap = lambda3 - eig.eigenvalues[i];
                    if gap.abs() <= 1e-12 * scatter.trace().abs() || !gap.is_finite() {
                        return None;
                    }
                    *o = (eig.eigenvectors.column(i).into_owned(), 1.0 / gap);
                }
                let ab = pts[1] - pts[0];
                let u_norm = (ab - y * ab.dot(y)).norm();
                (u_norm.is_finite() && u_norm > 0.0).then_some(FrameLinear::Four {
                    pts,
                    x: *x,
                    y: *y,
                    q,
                    others,
                    u_norm,
                })
            }
            _ => None,
        }
    }

    /// The gradient in each point of a quantity that changes by `v_x·dx̂ + v_y·dŷ`.
    fn gradients(&self, v_x: &Vector3<f64>, v_y: &Vector3<f64>) -> Vec<Vector3<f64>> {
        match self {
            FrameLinear::Three {
                pts,
                x,
                y,
                l_ab,
                n_norm,
            } => {
                let (ab, ac) = (pts[1] - pts[0], pts[2] - pts[0]);
                let w = (v_y - y * y.dot(v_y)) / *n_norm;
                let g_ab = (v_x - x * x.dot(v_x)) / *l_ab + w.cross(&ac);
                let g_ac = ab.cross(&w);
                // Point a moves both differences, b only b − a, c only c − a.
                vec![-(g_ab + g_ac), g_ab, g_ac]
            }
            FrameLinear::Four {
                pts,
                x,
                y,
                q,
                others,
                u_norm,
            } => {
                let ab = pts[1] - pts[0];
                // dx̂ = (I − x̂x̂ᵀ)·du/|u|, du = d(b − a) − ŷ(d(b − a)·ŷ) − ŷ(ab·dŷ) − dŷ(ab·ŷ).
                let w = (v_x - x * x.dot(v_x)) / *u_norm;
                let g_ab = w - y * w.dot(y);
                // Everything that multiplies dŷ.
                let v_n = v_y - ab * w.dot(y) - w * ab.dot(y);
                let mut g: Vec<Vector3<f64>> = q
                    .iter()
                    .map(|qi| {
                        let ri = qi.dot(y);
                        others.iter().fold(Vector3::zeros(), |acc, (e, inv_gap)| {
                            acc + (e * ri + y * e.dot(qi)) * (v_n.dot(e) * inv_gap)
                        })
                    })
                    .collect();
                g[0] -= g_ab;
                g[1] += g_ab;
                g
            }
        }
    }
}
