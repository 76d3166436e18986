//! M4, mounting rotation: `u_q = Q·u_s`, Q the rotation minimising Σ‖u_q − Q·u_s‖²
//! (Wahba's problem: the polar factor, or by SVD, of `B = Σ u_q·u_sᵀ`), decomposed as
//! `Q = Ry(δβ)·Rx(δα)·Rz(ψ)`. A reading is corrected exactly: `u_s = Qᵀ·u_q`.
//!
//! Leave-one-out refits downdate B (`B − u_q,i·u_s,iᵀ`) and solve again: one 3×3 SVD per
//! pose. Parameter standard errors are first order: `s²·(JᵀJ)⁻¹` with J the Jacobian of
//! `Q(δα, δβ, ψ)·u_s` and `s² = Σ‖u_q − Q·u_s‖² / (2n − 3)` (each unit vector carries two
//! degrees of freedom).

use super::{Coefficients, Corrector, ModelFit, Obs, Parameters};
use crate::geometry::{attitude_from_matrix, rot_x, rot_y, rot_z};
use nalgebra::{Matrix3, Vector3};

/// Standard error (degrees) above which ψ is called poorly determined.
const POORLY_DETERMINED_DEG: f64 = 0.1;

/// M4 parameters in degrees with first-order standard errors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct M4Params {
    pub delta_alpha_deg: f64,
    pub delta_beta_deg: f64,
    pub psi_deg: f64,
    pub se_delta_alpha_deg: Option<f64>,
    pub se_delta_beta_deg: Option<f64>,
    pub se_psi_deg: Option<f64>,
}

/// Best rotation for `B = Σ u_q·u_sᵀ`, `None` when B has rank below 2: the orthogonal
/// polar factor of B by scaled Newton iteration when B is safely non-singular with
/// det > 0 (then it is the rotation maximising tr(QᵀB)), else the SVD solution.
fn wahba(b: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    if b.iter().any(|v| !v.is_finite()) {
        return None;
    }
    polar_rotation(b).or_else(|| wahba_svd(b))
}

/// Scaled Newton iteration `X ← ½(γX + γ⁻¹X⁻ᵀ)`, `γ = √(‖X⁻¹‖/‖X‖)` (Higham), for
/// matrices with `det(B/‖B‖) > 1e-9`; `None` otherwise or without convergence.
fn polar_rotation(b: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let scale = b.norm();
    if scale.is_nan() || scale <= 0.0 {
        return None;
    }
    let mut x = b / scale;
    if x.determinant().is_nan() || x.determinant() <= 1e-9 {
        return None;
    }
    // Quadratic convergence: once a step is below 1e-9 the next is at rounding level.
    for _ in 0..60 {
        let inv_t = x.try_inverse()?.transpose();
        let g = (inv_t.norm() / x.norm()).sqrt();
        let next = (x * g + inv_t / g) * 0.5;
        let step = (next - x).norm();
        x = next;
        if step < 1e-9 {
            let inv_t = x.try_inverse()?.transpose();
            x = (x + inv_t) * 0.5;
            break;
        }
    }
    let err = (x.transpose() * x - Matrix3::identity()).norm();
    (err < 1e-12 && x.determinant() > 0.0).then_some(x)
}

/// The rotation maximising `tr(QᵀB)` for a `B` close to one whose solution `q0` is
/// known (a leave-one-out downdate), given `s0 = q0ᵀ·B/c` for any scale `c > 0`: Newton
/// steps `Q ← Q·exp([w]×)` with `w = (tr S·I − S_sym)⁻¹·vee(S − Sᵀ)`, `S = QᵀB/c` (the
/// second-order expansion of `tr(QᵀB)` about Q; w does not depend on c), and
/// `S ← exp([w]×)ᵀ·S` after each. Quadratic convergence; `None` when the expansion is
/// not concave or it does not converge, and the caller falls back to [`wahba`].
fn refine_rotation(q0: &Matrix3<f64>, s0: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let (mut q, mut s) = (*q0, *s0);
    for _ in 0..8 {
        let a = Vector3::new(s.m32 - s.m23, s.m13 - s.m31, s.m21 - s.m12);
        let sym = (s + s.transpose()) * 0.5;
        let h = Matrix3::identity() * s.trace() - sym;
        let w = solve_spd3(&h, &a)?;
        let angle = w.norm();
        if !angle.is_finite() || angle > 0.5 {
            return None;
        }
        let r = rodrigues(&w);
        q *= r;
        // Quadratic convergence: after a step of 1e-9 rad what is left is ~1e-18.
        if angle < 1e-9 {
            return Some(q);
        }
        s = r.transpose() * s;
    }
    None
}

/// `h⁻¹·a` for a symmetric positive definite 3×3 `h` (Sylvester's criterion on the
/// leading minors), by the adjugate; `None` if `h` is not safely positive definite.
fn solve_spd3(h: &Matrix3<f64>, a: &Vector3<f64>) -> Option<Vector3<f64>> {
    let (m1, m2) = (h.m11, h.m11 * h.m22 - h.m12 * h.m21);
    let det = h.determinant();
    let scale = h.m11.abs() + h.m22.abs() + h.m33.abs();
    if !(m1 > 0.0 && m2 > 0.0 && det > 1e-12 * scale * scale * scale) {
        return None;
    }
    let adj = crate::geometry::adjugate(h);
    Some(adj * a / det)
}

/// `exp([w]×)`: the rotation by |w| radians about w.
fn rodrigues(w: &Vector3<f64>) -> Matrix3<f64> {
    let t = w.norm();
    let k = Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0);
    // sin t / t and (1 − cos t)/t², by series near 0.
    let (a, b) = if t < 1e-4 {
        (1.0 - t * t / 6.0, 0.5 - t * t / 24.0)
    } else {
        (t.sin() / t, (1.0 - t.cos()) / (t * t))
    };
    Matrix3::identity() + k * a + k * k * b
}

/// Wahba's solution `U·diag(1, 1, det U·det V)·Vᵀ` (the 1s at the two largest singular
/// values) from nalgebra's SVD of B. `None` when B is not finite, the SVD does not
/// converge, or the second singular value is below 1e-7 of the first (B of rank below
/// 2): then no rotation is determined.
fn wahba_svd(b: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    if b.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let svd = nalgebra::SVD::try_new(*b, true, true, f64::EPSILON, 1000)?;
    let s = svd.singular_values;
    let mut sorted = [s[0], s[1], s[2]];
    sorted.sort_by(|x, y| y.total_cmp(x));
    if sorted[0].is_nan() || sorted[0] <= 0.0 || sorted[1] < 1e-7 * sorted[0] {
        return None;
    }
    let (u, v_t) = (svd.u?, svd.v_t?);
    let mut d = Vector3::repeat(1.0);
    d[s.imin()] = (u.determinant() * v_t.determinant()).signum();
    Some(u * Matrix3::from_diagonal(&d) * v_t)
}

fn parameters_of(q: &Matrix3<f64>) -> Option<Coefficients> {
    let att = attitude_from_matrix(q)?;
    Some(Coefficients::M4 {
        delta_alpha_rad: att.roll_rad,
        delta_beta_rad: att.pitch_rad,
        psi_rad: att.azimuth_rad,
    })
}

fn q_of(p: &[f64; 3]) -> Matrix3<f64> {
    rot_y(p[1]) * rot_x(p[0]) * rot_z(p[2])
}

/// `(JᵀJ)` for parameters (δα, δβ, ψ), by central differences (step 1e-6 rad).
fn normal_matrix(p: &[f64; 3], obs: &[Obs]) -> Matrix3<f64> {
    let h = 1e-6;
    let dq: Vec<Matrix3<f64>> = (0..3)
        .map(|j| {
            let (mut lo, mut hi) = (*p, *p);
            lo[j] -= h;
            hi[j] += h;
            (q_of(&hi) - q_of(&lo)) / (2.0 * h)
        })
        .collect();
    let mut jtj = Matrix3::zeros();
    for o in obs {
        let cols = [dq[0] * o.u_s, dq[1] * o.u_s, dq[2] * o.u_s];
        for r in 0..3 {
            for c in 0..3 {
                jtj[(r, c)] += cols[r].dot(&cols[c]);
            }
        }
    }
    jtj
}

fn undetermined() -> crate::message::Message {
    crate::message!(
        "m4_undetermined",
        "M4: the poses cannot determine the mounting rotation (at least two poses with different attitudes are needed)"
    )
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, crate::message::Message> {
    if obs.len() < 2 {
        return Err(crate::message!(
            "m4_too_few_poses",
            "M4: the poses cannot determine the mounting rotation (at least two poses with different attitudes are needed); has {count}",
            count = obs.len()
        ));
    }
    let b: Matrix3<f64> = obs.iter().map(|o| o.u_q * o.u_s.transpose()).sum();
    let q = wahba(&b).ok_or_else(undetermined)?;
    let coefficients = parameters_of(&q).ok_or_else(undetermined)?;
    let Coefficients::M4 {
        delta_alpha_rad,
        delta_beta_rad,
        psi_rad,
    } = coefficients
    else {
        return Err(undetermined());
    };
    // Each downdate's S = Qᵀ·(B − u_q·u_sᵀ)/‖B‖ = S₀ − (Qᵀu_q)·u_sᵀ/‖B‖, S₀ = QᵀB/‖B‖.
    let inv_scale = 1.0 / b.norm();
    let s0 = q.transpose() * b * inv_scale;
    let loo = obs
        .iter()
        .map(|o| {
            if obs.len() < 3 {
                return None;
            }
            let si = s0 - (q.tr_mul(&o.u_q) * inv_scale) * o.u_s.transpose();
            refine_rotation(&q, &si)
                .or_else(|| wahba(&(b - o.u_q * o.u_s.transpose())))
                .and_then(|qi| super::axis::loo_residual(o, &Corrector::rotation(&qi)))
        })
        .collect();
    let p = [delta_alpha_rad, delta_beta_rad, psi_rad];
    let sse: f64 = obs.iter().map(|o| (o.u_q - q * o.u_s).norm_squared()).sum();
    let dof = 2 * obs.len() as i64 - 3;
    let jtj = normal_matrix(&p, obs);
    let mut notes = Vec::new();
    let cov = jtj.try_inverse().filter(|_| {
        crate::geometry::symmetric_eigenvalues(&jtj).is_some_and(|[lo, _, hi]| lo > 1e-12 * hi)
    });
    if cov.is_none() {
        notes.push(crate::message!(
            "m4_not_separable",
            "M4: the poses cannot separate δα, δβ and ψ (tilts span too little of both axes); the rotation found is one of many that fit equally well"
        ));
    }
    let se = |j: usize| -> Option<f64> {
        let c = cov?;
        (dof > 0).then(|| (sse / dof as f64 * c[(j, j)]).max(0.0).sqrt())
    };
    if let Some(se_psi) = se(2)
        .map(f64::to_degrees)
        .filter(|s| *s > POORLY_DETERMINED_DEG)
    {
        notes.push(crate::message!(
            "m4_psi_poorly_determined",
            "M4: ψ is poorly determined by these poses (σ ≈ {sigma_deg}°): tilt the frame about both axes over a wider range",
            sigma_deg = crate::format::fixed(se_psi, 3)
        ));
    }
    Ok(ModelFit {
        coefficients,
        loo_residual_rad: loo,
        parameters: Parameters::M4(M4Params {
            delta_alpha_deg: delta_alpha_rad.to_degrees(),
            delta_beta_deg: delta_beta_rad.to_degrees(),
            psi_deg: psi_rad.to_degrees(),
            se_delta_alpha_deg: se(0).map(f64::to_degrees),
            se_delta_beta_deg: se(1).map(f64::to_degrees),
            se_psi_deg: se(2).map(f64::to_degrees),
        }),
        studentized: None,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Newton polar factor and the SVD solution agree on noisy near-rotations.
    #[test]
    fn polar_iteration_matches_svd() {
        let mut rng = crate::synth::Rng::new(5);
        for _ in 0..200 {
            let q = rot_y(rng.normal() * 0.05) * rot_x(rng.normal() * 0.05) * rot_z(rng.normal());
            let mut b = Matrix3::zeros();
            for _ in 0..10 {
                let u = crate::geometry::up_from_roll_pitch(rng.normal() * 0.2, rng.normal() * 0.2);
                let noise = Vector3::new(rng.normal(), rng.normal(), rng.normal()) * 1e-3;
                b += (q * u + noise) * u.transpose();
            }
            let (p, s) = (polar_rotation(&b).unwrap(), wahba_svd(&b).unwrap());
            assert!((p - s).norm() < 1e-10, "{}", (p - s).norm());
            // Leaving one pair out: the warm-started Newton steps land on the same rotation.
            let u = crate::geometry::up_from_roll_pitch(0.1, -0.05);
            let bi = b - (q * u) * u.transpose();
            let s0 = p.transpose() * bi / bi.norm();
            let (r, s) = (refine_rotation(&p, &s0).unwrap(), wahba_svd(&bi).unwrap());
            assert!((r - s).norm() < 1e-12, "{}", (r - s).norm());
        }
    }

    /// The SVD solution is the rotation maximising tr(QᵀB), checked against every small
    /// turn of it about each axis: near-rotations, reflections (det B < 0, where the
    /// polar factor is refused), B of rank 2 (two poses); B of rank 1 has no solution.
    #[test]
    fn svd_solution_is_the_best_rotation() {
        let mut rng = crate::synth::Rng::new(9);
        for case in 0..400 {
            let q = rot_y(rng.normal() * 0.05) * rot_x(rng.normal() * 0.05) * rot_z(rng.normal());
            let poses = if case % 4 == 0 { 2 } else { 8 };
            let mut b = Matrix3::zeros();
            for _ in 0..poses {
                let u = crate::geometry::up_from_roll_pitch(rng.normal() * 0.2, rng.normal() * 0.2);
                let noise = Vector3::new(rng.normal(), rng.normal(), rng.normal()) * 1e-3;
                b += (q * u + noise) * u.transpose();
            }
            if case % 4 == 1 {
                b *= Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
            }
            let ours = wahba_svd(&b).unwrap();
            assert!((ours.determinant() - 1.0).abs() < 1e-12);
            assert!((ours.transpose() * ours - Matrix3::identity()).norm() < 1e-12);
            let score = |r: &Matrix3<f64>| (r.transpose() * b).trace();
            for turn in [
                rot_x(1e-4),
                rot_y(1e-4),
                rot_z(1e-4),
                rot_x(-1e-4),
                rot_y(-1e-4),
                rot_z(-1e-4),
            ] {
                assert!(score(&ours) >= score(&(ours * turn)) - 1e-12, "case {case}");
            }
        }
        let u = Vector3::new(0.1, -0.2, 1.0);
        assert!(wahba_svd(&(u * u.transpose())).is_none());
        assert!(wahba_svd(&Matrix3::zeros()).is_none());
        assert!(wahba_svd(&Matrix3::from_element(f64::NAN)).is_none());
    }
}
