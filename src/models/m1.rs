//! M1, the paper's error matrix δ (eqs. 9–12).
//!
//! Small-angle `δ = [[1, 0, −δβ], [0, 1, δα], [δβ, −δα, 1]]` (eq. 11) and
//! `[α, β, 1]ᵀ = δ·[α′, β′, 1]ᵀ + E` (eq. 12). The three rows of eq. 12 over all poses,
//! angles in radians, are solved for (δα, δβ) by linear least squares:
//! `α − α′ = −δβ`, `β − β′ = δα`, `0 = δβ·α′ − δα·β′`. A reading is corrected by the
//! first two rows: `α = α′ − δβ`, `β = β′ + δα`.
//!
//! With θ = (δα, δβ) the rows of a pose are `(0, −1)`, `(1, 0)` and `(−β′, α′)`, so its
//! share of the normal equations is `XᵀX = [[1 + β′², −α′β′], [−α′β′, 1 + α′²]]`,
//! `Xᵀy = (β − β′, α′ − α)`; leaving it out subtracts that share (a 2×2 solve per pose).

use super::linear::{invert_spd, solve, FitError};
use super::{fit_error_message, Coefficients, ModelFit, Obs, Parameters};
use crate::geometry::{rot_x, rot_y};
use nalgebra::{Matrix2, SVector, Vector2};

/// M1 parameters: δα, δβ in degrees, δ of eq. 11 and the exact `Ry(δβ)·Rx(δα)` of eq. 10.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct M1Params {
    pub delta_alpha_deg: f64,
    pub delta_beta_deg: f64,
    pub se_delta_alpha_deg: Option<f64>,
    pub se_delta_beta_deg: Option<f64>,
    /// Eq. 11, rows.
    pub delta: [[f64; 3]; 3],
    /// Eq. 10, `Ry(δβ)·Rx(δα)`, rows.
    pub delta_exact: [[f64; 3]; 3],
}

/// A pose's share `(XᵀX, Xᵀy)` of the normal equations.
fn share(o: &Obs) -> (Matrix2<f64>, Vector2<f64>) {
    let (ar, br) = o.reading_rad;
    let (a, b) = o.reference_rad;
    (
        Matrix2::new(1.0 + br * br, -ar * br, -ar * br, 1.0 + ar * ar),
        Vector2::new(b - br, ar - a),
    )
}

/// reference − corrected of pose `o` with θ = (δα, δβ), radians; `None` if not finite.
fn residual(o: &Obs, theta: &SVector<f64, 2>) -> Option<(f64, f64)> {
    let r = (
        o.reference_rad.0 - (o.reading_rad.0 - theta.y),
        o.reference_rad.1 - (o.reading_rad.1 + theta.x),
    );
    (r.0.is_finite() && r.1.is_finite()).then_some(r)
}

/// Squared residuals of a pose's three rows under θ.
fn squared_residuals(o: &Obs, theta: &SVector<f64, 2>) -> f64 {
    let (ar, br) = o.reading_rad;
    let (a, b) = o.reference_rad;
    let third = br * theta.x - ar * theta.y;
    (a - ar + theta.y).powi(2) + (b - br - theta.x).powi(2) + third * third
}

fn make(theta: &SVector<f64, 2>) -> Coefficients {
    Coefficients::M1 {
        delta_alpha_rad: theta.x,
        delta_beta_rad: theta.y,
    }
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, crate::message::Message> {
    if obs.is_empty() {
        let e = FitError::TooFewPoses { needed: 1, got: 0 };
        return Err(fit_error_message(e, "M1"));
    }
    let (mut n, mut g) = (Matrix2::zeros(), Vector2::zeros());
    for o in obs {
        let (nn, gg) = share(o);
        n += nn;
        g += gg;
    }
    let mut fit = solve(&n, &g, 3 * obs.len()).map_err(|e| fit_error_message(e, "M1"))?;
    fit.sse = obs.iter().map(|o| squared_residuals(o, &fit.theta)).sum();
    let (da, db) = (fit.theta.x, fit.theta.y);
    let exact = rot_y(db) * rot_x(da);
    let delta_exact = [0, 1, 2].map(|i| [0, 1, 2].map(|j| exact[(i, j)]));
    Ok(ModelFit {
        coefficients: make(&fit.theta),
        loo_residual_rad: obs
            .iter()
            .map(|o| {
                let (nn, gg) = share(o);
                residual(o, &(invert_spd(&(n - nn))? * (g - gg)))
            })
            .collect(),
        parameters: Parameters::M1(M1Params {
            delta_alpha_deg: da.to_degrees(),
            delta_beta_deg: db.to_degrees(),
            se_delta_alpha_deg: fit.se(0).map(f64::to_degrees),
            se_delta_beta_deg: fit.se(1).map(f64::to_degrees),
            delta: [[1.0, 0.0, -db], [0.0, 1.0, da], [db, -da, 1.0]],
            delta_exact,
        }),
        studentized: None,
        notes: Vec::new(),
    })
}
