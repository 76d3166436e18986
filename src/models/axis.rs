//! One scalar response fitted by linear least squares with one row per pose: the
//! building block of M0, M2 and M3.

use super::linear::{fit as ls_fit, Block, LinearFit};
use super::stats::{r_squared, studentized};
use super::{fit_error_message, Coefficients, Corrector, Obs};
use nalgebra::SVector;

/// A fitted response with its studentized residuals and R².
pub struct AxisFit<const P: usize> {
    pub fit: LinearFit<P>,
    pub studentized: Vec<Option<f64>>,
    pub r2: Option<f64>,
}

/// Fits `y = xᵀθ` where `row(obs)` gives (x, y) for each pose.
pub fn axis_fit<const P: usize>(
    obs: &[Obs],
    what: &str,
    row: impl Fn(&Obs) -> (SVector<f64, P>, f64),
) -> Result<AxisFit<P>, String> {
    let blocks: Vec<Block<P, 1>> = obs.iter().map(|o| [row(o)]).collect();
    let fit = ls_fit(&blocks).map_err(|e| fit_error_message(e, what))?;
    let studentized = studentized(&fit, blocks.iter().map(|b| b[0]));
    let r2 = r_squared(fit.sse, blocks.iter().map(|b| b[0].1));
    Ok(AxisFit {
        fit,
        studentized,
        r2,
    })
}

/// Pairs roll and pitch studentized residuals per pose.
pub fn pair_studentized<const P: usize>(
    roll: &AxisFit<P>,
    pitch: &AxisFit<P>,
) -> Vec<[Option<f64>; 2]> {
    roll.studentized
        .iter()
        .zip(&pitch.studentized)
        .map(|(a, b)| [*a, *b])
        .collect()
}

/// Pairs roll and pitch leave-one-out parameters per pose into coefficients.
pub fn pair_loo<const P: usize>(
    obs: &[Obs],
    roll: &AxisFit<P>,
    pitch: &AxisFit<P>,
    make: impl Fn(&SVector<f64, P>, &SVector<f64, P>) -> Coefficients,
) -> Vec<Option<(f64, f64)>> {
    obs.iter()
        .zip(roll.fit.loo_theta.iter().zip(&pitch.fit.loo_theta))
        .map(|(o, (r, p))| loo_residual(o, &make(r.as_ref()?, p.as_ref()?).corrector()))
        .collect()
}

/// reference − corrected of pose `o` with coefficients refitted without it, radians.
pub fn loo_residual(o: &Obs, c: &Corrector) -> Option<(f64, f64)> {
    let (a, b) = c.correct_obs(o)?;
    Some((o.reference_rad.0 - a, o.reference_rad.1 - b))
}
