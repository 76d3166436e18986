//! Roll and pitch each fitted by linear least squares with one row per pose, side by
//! side: the building block of M0, M2 and M3.
//!
//! Three passes over the poses, whatever the model: the normal equations and the sums
//! of the responses; then each pose's residual `eᵢ` and `1 − hᵢᵢ` with SSE and SST; then
//! the leave-one-out residuals `eᵢ/(1 − hᵢᵢ)` and the studentized residuals, which need
//! the final SSE.

use super::linear::{self, solve, FitError, LinearFit};
use super::stats::studentized;
use super::{fit_error_message, Corrector, Obs};
use nalgebra::{SMatrix, SVector};

/// The two responses fitted, with per-pose residuals in the order of the observations.
pub struct PairFit<const P: usize> {
    /// Roll's fit and pitch's.
    pub roll: LinearFit<P>,
    pub pitch: LinearFit<P>,
    /// R² of roll and of pitch (`None` when a response is constant).
    pub r2: [Option<f64>; 2],
    /// Leave-one-out residuals (roll, pitch), radians: `y − xᵀθ₋ᵢ` of each response,
    /// `None` where either refit is undetermined.
    pub loo: Vec<Option<(f64, f64)>>,
    /// Externally studentized residuals (roll, pitch).
    pub studentized: Vec<[Option<f64>; 2]>,
}

/// Fits `y = xᵀθ` for roll and for pitch, where `row(obs)` gives the two (x, y) of a
/// pose; `what` names each fit in its error message.
pub fn pair_fit<const P: usize>(
    obs: &[Obs],
    what: [&str; 2],
    row: impl Fn(&Obs) -> [(SVector<f64, P>, f64); 2],
) -> Result<PairFit<P>, crate::message::Message> {
    let rows = obs.len();
    if rows < P || rows == 0 {
        let e = FitError::TooFewPoses {
            needed: P,
            got: rows,
        };
        return Err(fit_error_message(e, what[0]));
    }
    let mut n = [SMatrix::<f64, P, P>::zeros(); 2];
    let mut g = [SVector::<f64, P>::zeros(); 2];
    let mut sum_y = [0.0f64; 2];
    for o in obs {
        for (j, (x, y)) in row(o).into_iter().enumerate() {
            n[j] += x * x.transpose();
            g[j] += x * y;
            sum_y[j] += y;
        }
    }
    let fit = |j: usize| solve(&n[j], &g[j], rows).map_err(|e| fit_error_message(e, what[j]));
    let mut fits = [fit(0)?, fit(1)?];
    let mean = sum_y.map(|s| s / rows as f64);
    let (mut sse, mut sst) = ([0.0f64; 2], [0.0f64; 2]);
    // Per pose and response: (eᵢ, 1 − hᵢᵢ).
    let mut terms = Vec::with_capacity(rows);
    for o in obs {
        let r = row(o);
        let mut t = [(0.0, 0.0); 2];
        for j in 0..2 {
            let (x, y) = &r[j];
            let e = y - x.dot(&fits[j].theta);
            sse[j] += e * e;
            sst[j] += (y - mean[j]) * (y - mean[j]);
            t[j] = (e, 1.0 - fits[j].leverage(x));
        }
        terms.push(t);
    }
    fits[0].sse = sse[0];
    fits[1].sse = sse[1];
    let [roll, pitch] = fits;
    Ok(PairFit {
        loo: terms
            .iter()
            .map(|[(er, hr), (ep, hp)]| {
                Some((
                    linear::loo_residual(*er, *hr)?,
                    linear::loo_residual(*ep, *hp)?,
                ))
            })
            .collect(),
        studentized: terms
            .iter()
            .map(|[(er, hr), (ep, hp)]| {
                [studentized(&roll, *er, *hr), studentized(&pitch, *ep, *hp)]
            })
            .collect(),
        // 1 − SSE/SST, `None` for a constant response.
        r2: [0, 1].map(|j| (sst[j] > 0.0).then(|| 1.0 - sse[j] / sst[j])),
        roll,
        pitch,
    })
}

/// reference − corrected of pose `o` with coefficients refitted without it, radians.
pub fn loo_residual(o: &Obs, c: &Corrector) -> Option<(f64, f64)> {
    let (a, b) = c.correct_obs(o)?;
    Some((o.reference_rad.0 - a, o.reference_rad.1 - b))
}
