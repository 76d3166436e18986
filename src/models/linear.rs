//! Linear least squares over poses, with exact leave-one-out refits in O(n).
//!
//! Each pose contributes rows `xᵀ·θ = y` to a problem with `P` unknowns; [`solve`]
//! solves the normal equations `N·θ = g` (`N = ΣXᵢᵀXᵢ`, `g = ΣXᵢᵀyᵢ`). Leaving pose i
//! out is the downdate `θ₋ᵢ = (N − XᵢᵀXᵢ)⁻¹(g − Xᵢᵀyᵢ)`, the closed form of refitting
//! without it: O(P³) per pose, never n refits (M1, with three rows per pose). With one
//! row per pose the refit's residual on the pose left out is `eᵢ/(1 − hᵢᵢ)`
//! ([`loo_residual`]): O(P²) per pose, with no refit at all (M0, M2, M3).

use nalgebra::{SMatrix, SVector};

/// Why a linear fit has no unique answer.
#[derive(Debug, Clone, PartialEq)]
pub enum FitError {
    /// Fewer rows than unknowns.
    TooFewPoses { needed: usize, got: usize },
    /// The normal matrix is singular (e.g. constant readings on one axis).
    Singular,
}

/// Result of a linear least-squares fit.
#[derive(Debug, Clone)]
pub struct LinearFit<const P: usize> {
    /// Fitted parameters θ.
    pub theta: SVector<f64, P>,
    /// `N⁻¹`; the covariance of θ is `s²·N⁻¹`.
    pub n_inv: SMatrix<f64, P, P>,
    /// Sum of squared residuals.
    pub sse: f64,
    /// Degrees of freedom, rows − P.
    pub dof: usize,
}

impl<const P: usize> LinearFit<P> {
    /// Residual variance `s² = SSE/dof`, `None` without spare degrees of freedom.
    pub fn s2(&self) -> Option<f64> {
        (self.dof > 0).then(|| self.sse / self.dof as f64)
    }

    /// Standard error of parameter `j`, `None` without spare degrees of freedom.
    pub fn se(&self, j: usize) -> Option<f64> {
        let v = self.s2()? * self.n_inv.get((j, j)).copied()?;
        (v >= 0.0).then(|| v.sqrt())
    }

    /// Leverage `hᵢᵢ = xᵢᵀN⁻¹xᵢ` of a single design row.
    pub fn leverage(&self, x: &SVector<f64, P>) -> f64 {
        (x.transpose() * self.n_inv * x).x
    }
}

/// Relative size below which a symmetric positive semidefinite matrix counts as singular.
const SINGULAR_RATIO: f64 = 1e-13;

/// 1 − leverage below which leaving a pose out leaves the rest singular (the same
/// relative size as [`SINGULAR_RATIO`] on the pivots' squares).
const LEVERAGE_ONE: f64 = 1e-10;

/// `N⁻¹` of a symmetric positive semidefinite `N`, `None` when it is singular to
/// [`SINGULAR_RATIO`].
pub fn invert_spd<const P: usize>(n: &SMatrix<f64, P, P>) -> Option<SMatrix<f64, P, P>> {
    let scale = n.diagonal().max();
    if !scale.is_finite() || scale <= 0.0 {
        return None;
    }
    if P == 2 {
        // Closed form, with the same singularity test: for 2×2 the Cholesky pivots'
        // squares are n₁₁ and det/n₁₁.
        let (a, b, d) = (n[(0, 0)] / scale, n[(0, 1)] / scale, n[(1, 1)] / scale);
        let det = a * d - b * b;
        let (p1, p2) = (a, if a > 0.0 { det / a } else { f64::NAN });
        let (lo, hi) = (p1.min(p2), p1.max(p2));
        if lo.is_nan() || lo <= 0.0 || lo < SINGULAR_RATIO * hi {
            return None;
        }
        let mut inv = *n;
        inv[(0, 0)] = d / det / scale;
        inv[(1, 1)] = a / det / scale;
        inv[(0, 1)] = -b / det / scale;
        inv[(1, 0)] = -b / det / scale;
        return Some(inv);
    }
    let chol = (n / scale).cholesky()?;
    let l_diag = chol.l_dirty().diagonal();
    let (lo, hi) = (l_diag.min(), l_diag.max());
    if lo.is_nan() || lo <= 0.0 || (lo * lo) < SINGULAR_RATIO * hi * hi {
        return None;
    }
    Some(chol.inverse() / scale)
}

/// Residual `y − xᵀθ₋ᵢ` of a pose with one row `(x, y)` under θ refitted without it,
/// from its residual `eᵢ = y − xᵀθ` and `1 − hᵢᵢ` (`hᵢᵢ` its [`LinearFit::leverage`]):
/// `eᵢ/(1 − hᵢᵢ)` (Sherman–Morrison). `None` when the other poses cannot determine θ
/// (`1 − hᵢᵢ` at rounding level).
pub fn loo_residual(e: f64, one_minus_h: f64) -> Option<f64> {
    (one_minus_h > LEVERAGE_ONE).then(|| e / one_minus_h)
}

/// Solves the normal equations `N·θ = g` of a problem with `rows` rows; the fit's
/// `sse` is left at 0 for the caller, which has the rows, to fill in.
pub fn solve<const P: usize>(
    n: &SMatrix<f64, P, P>,
    g: &SVector<f64, P>,
    rows: usize,
) -> Result<LinearFit<P>, FitError> {
    let n_inv = invert_spd(n).ok_or(FitError::Singular)?;
    Ok(LinearFit {
        theta: n_inv * g,
        n_inv,
        sse: 0.0,
        dof: rows.saturating_sub(P),
    })
}
