//! One scalar response fitted by linear least squares with one row per pose: the
//! building block of M0, M2 and M3.

use super::linear::{fit as ls_fit, Block, LinearFit};
use super::stats::{r_squared, studentized};
use super::{fit_error_message, Corrector, Obs};
use nalgebra::SVector;

/// A fitted response with its leave-one-out and studentized residuals per pose (radians
/// and dimensionless, in the order of the observations) and R².
pub struct AxisFit<const P: usize> {
    pub fit: LinearFit<P>,
    /// `y − xᵀθ₋ᵢ` ([`LinearFit::loo_residual`]).
    pub loo: Vec<Option<f64>>,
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
    // One pass for both: the residual eᵢ and 1 − hᵢᵢ of each pose.
    let (mut loo, mut stud) = (Vec::with_capacity(obs.len()), Vec::with_capacity(obs.len()));
    for [(x, y)] in &blocks {
        let e = y - x.dot(&fit.theta);
        let one_minus_h = 1.0 - fit.leverage(x);
        loo.push(fit.loo_residual(x, *y));
        stud.push(studentized(&fit, e, one_minus_h));
    }
    let r2 = r_squared(fit.sse, blocks.iter().map(|b| b[0].1));
    Ok(AxisFit {
        fit,
        loo,
        studentized: stud,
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

/// Pairs roll and pitch leave-one-out residuals per pose (radians): `None` where either
/// refit is undetermined.
pub fn pair_loo<const P: usize>(roll: &AxisFit<P>, pitch: &AxisFit<P>) -> Vec<Option<(f64, f64)>> {
    roll.loo
        .iter()
        .zip(&pitch.loo)
        .map(|(r, p)| Some(((*r)?, (*p)?)))
        .collect()
}

/// reference − corrected of pose `o` with coefficients refitted without it, radians.
pub fn loo_residual(o: &Obs, c: &Corrector) -> Option<(f64, f64)> {
    let (a, b) = c.correct_obs(o)?;
    Some((o.reference_rad.0 - a, o.reference_rad.1 - b))
}
