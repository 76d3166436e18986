//! Small statistics shared by the models.

use super::linear::LinearFit;

/// Externally studentized residual `tᵢ = eᵢ / (s₍ᵢ₎·√(1 − hᵢᵢ))` of one pose of a
/// one-row-per-pose linear fit, given `eᵢ` and `1 − hᵢᵢ`, with
/// `s₍ᵢ₎² = (SSE − eᵢ²/(1 − hᵢᵢ)) / (dof − 1)`. `None` when that is undefined (dof < 2,
/// leverage 1).
pub fn studentized<const P: usize>(fit: &LinearFit<P>, e: f64, one_minus_h: f64) -> Option<f64> {
    if fit.dof < 2 || one_minus_h.is_nan() || one_minus_h <= 1e-12 {
        return None;
    }
    let s2_i = (fit.sse - e * e / one_minus_h) / (fit.dof - 1) as f64;
    if s2_i.is_nan() || s2_i <= 0.0 {
        return None;
    }
    Some(e / (s2_i * one_minus_h).sqrt())
}
