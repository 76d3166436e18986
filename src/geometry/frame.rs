//! Target frame from reflector coordinates (Fig. 5 of the paper).
//!
//! Points are engineering-frame coordinates in metres, X = E, Y = N, Z = H (right-handed,
//! Z up). Differences are taken before anything else, so grid coordinates of 10⁷ m lose
//! no precision beyond that of the inputs.

use nalgebra::{Matrix3, Vector3};

/// Why the target frame could not be built from the reflectors.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetFrameError {
    /// A coordinate is NaN or infinite.
    NotFinite,
    /// Two reflectors coincide (within 1e-6 m), naming them.
    Coincident(char, char),
    /// a, b and c lie on one line (sine of their angle below 1e-6).
    Collinear,
}

impl TargetFrameError {
    /// What is wrong, for a person.
    pub fn message(&self) -> crate::message::Message {
        match *self {
            TargetFrameError::NotFinite => crate::message!(
                "frame_not_finite",
                "a reflector coordinate is not a finite number (or too large to compute with)"
            ),
            TargetFrameError::Coincident(first, second) => crate::message!(
                "frame_coincident",
                "reflectors {first} and {second} coincide: no frame can be built",
                first,
                second
            ),
            TargetFrameError::Collinear => crate::message!(
                "frame_collinear",
                "reflectors a, b, c are collinear: no frame can be built"
            ),
        }
    }
}

impl std::fmt::Display for TargetFrameError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message().message)
    }
}

const MIN_SEPARATION_M: f64 = 1e-6;

fn check_points(pts: &[(char, Vector3<f64>)]) -> Result<(), TargetFrameError> {
    if pts.iter().any(|(_, p)| p.iter().any(|v| !v.is_finite())) {
        return Err(TargetFrameError::NotFinite);
    }
    for (i, (ni, pi)) in pts.iter().enumerate() {
        for (nj, pj) in pts.iter().skip(i + 1) {
            if (pi - pj).norm() < MIN_SEPARATION_M {
                return Err(TargetFrameError::Coincident(*ni, *nj));
            }
        }
    }
    Ok(())
}

fn matrix_from_axes(x: Vector3<f64>, y: Vector3<f64>) -> Matrix3<f64> {
    let z = x.cross(&y);
    Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

/// Three-point frame: `x̂ = unit(b − a)`, `ŷ = unit((c − a) × (b − a))`, `ẑ = x̂ × ŷ`;
/// returns `R = Rₛⁿ` with rows x̂ᵀ, ŷᵀ, ẑᵀ (eq. 7). Orthonormal with det +1 whenever it
/// returns `Ok`.
pub fn three_point_frame(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    c: &Vector3<f64>,
) -> Result<Matrix3<f64>, TargetFrameError> {
    check_points(&[('a', *a), ('b', *b), ('c', *c)])?;
    let ab = b - a;
    let ac = c - a;
    let x = ab.normalize();
    let n = ac.cross(&ab);
    if n.norm() < 1e-6 * ab.norm() * ac.norm() {
        return Err(TargetFrameError::Collinear);
    }
    let y = n.normalize();
    let r = matrix_from_axes(x, y);
    // Coordinates near f64's range overflow in the products: refuse rather than NaN.
    if r.iter().any(|v| !v.is_finite()) {
        return Err(TargetFrameError::NotFinite);
    }
    Ok(r)
}

/// Four-point least-squares frame: ŷ is the normal of the best-fit plane of a, b, c, d
/// (smallest singular vector of the centred points), oriented like the three-point ŷ;
/// x̂ is b − a projected into that plane; `ẑ = x̂ × ŷ`.
pub fn four_point_frame(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    c: &Vector3<f64>,
    d: &Vector3<f64>,
) -> Result<Matrix3<f64>, TargetFrameError> {
    check_points(&[('a', *a), ('b', *b), ('c', *c), ('d', *d)])?;
    let three = three_point_frame(a, b, c)?;
    four_point_frame_from(&three, a, b, c, d)
}

/// As [`four_point_frame`], given the three-point frame of a, b, c (not re-checked).
pub fn four_point_frame_from(
    three: &Matrix3<f64>,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    c: &Vector3<f64>,
    d: &Vector3<f64>,
) -> Result<Matrix3<f64>, TargetFrameError> {
    if d.iter().any(|v| !v.is_finite()) {
        return Err(TargetFrameError::NotFinite);
    }
    for (n, p) in [('a', a), ('b', b), ('c', c)] {
        if (d - p).norm_squared() < MIN_SEPARATION_M * MIN_SEPARATION_M {
            return Err(TargetFrameError::Coincident(n, 'd'));
        }
    }
    let centroid = (a + b + c + d) / 4.0;
    let mut scatter = Matrix3::zeros();
    for p in [a, b, c, d] {
        let q = p - centroid;
        scatter += q * q.transpose();
    }
    let y3_guess = Vector3::new(three[(1, 0)], three[(1, 1)], three[(1, 2)]);
    let mut y = plane_normal_near(&scatter, &y3_guess)
        .or_else(|| smallest_eigenvector(&scatter))
        .unwrap_or(y3_guess);
    let y3 = Vector3::new(three[(1, 0)], three[(1, 1)], three[(1, 2)]);
    if y.dot(&y3) < 0.0 {
        y = -y;
    }
    let ab = b - a;
    let x_in_plane = ab - y * ab.dot(&y);
    if x_in_plane.norm() < MIN_SEPARATION_M {
        return Err(TargetFrameError::Collinear);
    }
    let r = matrix_from_axes(x_in_plane.normalize(), y.normalize());
    if r.iter().any(|v| !v.is_finite()) {
        return Err(TargetFrameError::NotFinite);
    }
    Ok(r)
}

/// The smallest-eigenvalue unit eigenvector of a scatter matrix `s` whose points are
/// nearly coplanar, by inverse iteration from a nearby normal `guess` with the adjugate
/// (`adj(S) = det(S)·S⁻¹`, defined even when S is singular): each step shrinks the error
/// by λ_min/λ_mid, ~10⁻⁵ for reflectors within a millimetre of their plane. `None`
/// unless the result is an eigenvector to rounding (then [`smallest_eigenvector`]).
fn plane_normal_near(s: &Matrix3<f64>, guess: &Vector3<f64>) -> Option<Vector3<f64>> {
    let adj = super::adjugate(s);
    let mut y = *guess;
    for _ in 0..3 {
        let v = adj * y;
        let norm = v.norm();
        if !norm.is_finite() || norm <= 0.0 {
            return None;
        }
        y = v * (1.0 / norm);
    }
    // Accept only a converged eigenvector (S·y ∥ y to rounding) with a small eigenvalue
    // (yᵀSy ≤ 10⁻³·trace: nearly coplanar points) that is still close to the guess, so
    // that it is the smallest one (inverse iteration only moves towards it).
    let sy = s * y;
    let lambda = y.dot(&sy);
    let trace = s.trace();
    let off = (sy - y * lambda).norm();
    let ok = trace > 0.0 && off <= 1e-13 * trace && lambda <= 1e-3 * trace;
    (ok && y.dot(guess).abs() >= 0.9).then_some(y)
}

/// Unit eigenvector of the smallest eigenvalue of a symmetric 3×3 matrix (nalgebra's
/// `SymmetricEigen`). `None` when an element is not finite, or when the smallest
/// eigenvalue is not separated from the next (no unique plane).
pub fn smallest_eigenvector(s: &Matrix3<f64>) -> Option<Vector3<f64>> {
    if s.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let eig = nalgebra::SymmetricEigen::try_new(*s, f64::EPSILON, 1000)?;
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let [lo, mid, hi] = order.map(|i| eig.eigenvalues[i]);
    let scale = hi.abs().max(lo.abs());
    if scale.is_nan() || scale <= 0.0 || mid - lo <= 1e-12 * scale {
        return None;
    }
    Some(eig.eigenvectors.column(order[0]).normalize())
}

/// Angle in radians (0 to π) of the rotation taking frame `r1` to frame `r2`, for
/// rotation matrices: `θ = 2·asin(‖R₂ − R₁‖_F / 2√2)`, since `‖R₂ − R₁‖_F² = 6 − 2·tr(R₁ᵀR₂)
/// = 8·sin²(θ/2)`. Unlike `acos((tr − 1)/2)` it keeps full precision for small angles
/// (where acos of a value near 1 keeps only about 8 digits of θ), with no matrix product.
pub fn rotation_angle_between(r1: &Matrix3<f64>, r2: &Matrix3<f64>) -> f64 {
    let half_chord = (r2 - r1).norm() / (2.0 * std::f64::consts::SQRT_2);
    2.0 * (half_chord.min(1.0)).asin()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Inverse iteration lands on the closed-form normal whenever it answers, answers
    /// for reflector rectangles within a millimetre of their plane, and declines (for the
    /// closed form) when points are far from a plane or nearly collinear.
    #[test]
    fn plane_normal_near_matches_the_closed_form() {
        let mut rng = crate::synth::Rng::new(11);
        let scatter = |pts: &[Vector3<f64>]| -> Matrix3<f64> {
            let c = pts.iter().sum::<Vector3<f64>>() / pts.len() as f64;
            pts.iter().map(|p| (p - c) * (p - c).transpose()).sum()
        };
        let guess = Vector3::new(0.01, 1.0, -0.02).normalize();
        let (mut answered, mut declined) = (0, 0);
        for k in 0..300 {
            let off_plane_m = [0.05, 0.001, 0.0001][k % 3];
            let random: Vec<Vector3<f64>> = (0..4)
                .map(|_| {
                    Vector3::new(
                        rng.normal() * 0.2,
                        rng.normal() * off_plane_m,
                        rng.normal() * 0.2,
                    )
                })
                .collect();
            let rectangle: Vec<Vector3<f64>> = [(-0.2, -0.2), (0.2, -0.2), (-0.2, 0.2), (0.2, 0.2)]
                .iter()
                .map(|&(x, z)| Vector3::new(x, rng.normal() * off_plane_m.min(0.001), z))
                .collect();
            for (pts, must) in [(random, false), (rectangle, true)] {
                let s = scatter(&pts);
                let exact = smallest_eigenvector(&s).unwrap();
                match plane_normal_near(&s, &guess) {
                    Some(y) => {
                        answered += 1;
                        // Both are eigenvectors to within their rounding: compare by how
                        // well each satisfies S·y = λ·y (the closed form loses digits when
                        // the two in-plane eigenvalues are equal, as for a square).
                        let residual =
                            |v: &Vector3<f64>| (s * v - v * v.dot(&(s * v))).norm() / s.trace();
                        let err = (y - exact * exact.dot(&y).signum()).norm();
                        assert!(
                            residual(&y) <= residual(&exact).max(1e-13),
                            "{k}: {:e} vs {:e}",
                            residual(&y),
                            residual(&exact)
                        );
                        assert!(err < 1e-9, "{k}: {err:e} off {off_plane_m}");
                    }
                    None => {
                        declined += 1;
                        assert!(!must, "{k}: declined a reflector rectangle");
                    }
                }
            }
        }
        assert!(answered > 400 && declined > 20, "{answered} {declined}");
    }
}
