//! M1, the paper's error matrix δ (eqs. 9–12).
//!
//! Small-angle `δ = [[1, 0, −δβ], [0, 1, δα], [δβ, −δα, 1]]` (eq. 11) and
//! `[α, β, 1]ᵀ = δ·[α′, β′, 1]ᵀ + E` (eq. 12). The three rows of eq. 12 over all poses,
//! angles in radians, are solved for (δα, δβ) by linear least squares:
//! `α − α′ = −δβ`, `β − β′ = δα`, `0 = δβ·α′ − δα·β′`. A reading is corrected by the
//! first two rows: `α = α′ − δβ`, `β = β′ + δα`.

use super::linear::{fit as ls_fit, Block};
use super::stats::{deg, opt_deg};
use super::{fit_error_message, Coefficients, ModelFit, Obs, Parameters};
use crate::geometry::{rot_x, rot_y};
use nalgebra::SVector;

/// M1 parameters: δα, δβ in degrees, δ of eq. 11 and the exact `Ry(δβ)·Rx(δα)` of eq. 10.
#[derive(Debug, Clone, PartialEq)]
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

fn blocks(obs: &[Obs]) -> Vec<Block<2, 3>> {
    obs.iter()
        .map(|o| {
            let (ar, br) = o.reading_rad;
            let (a, b) = o.reference_rad;
            [
                (SVector::<f64, 2>::new(0.0, -1.0), a - ar),
                (SVector::<f64, 2>::new(1.0, 0.0), b - br),
                (SVector::<f64, 2>::new(-br, ar), 0.0),
            ]
        })
        .collect()
}

fn make(theta: &SVector<f64, 2>) -> Coefficients {
    Coefficients::M1 {
        delta_alpha_rad: theta.x,
        delta_beta_rad: theta.y,
    }
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, String> {
    let blocks = blocks(obs);
    let fit = ls_fit(&blocks).map_err(|e| fit_error_message(e, "M1"))?;
    let (da, db) = (fit.theta.x, fit.theta.y);
    let exact = rot_y(db) * rot_x(da);
    let delta_exact = [0, 1, 2].map(|i| [0, 1, 2].map(|j| exact[(i, j)]));
    Ok(ModelFit {
        coefficients: make(&fit.theta),
        loo_residual_rad: obs
            .iter()
            .zip(&fit.loo_theta(&blocks))
            .map(|(o, t)| super::axis::loo_residual(o, &make(t.as_ref()?).corrector()))
            .collect(),
        parameters: Parameters::M1(M1Params {
            delta_alpha_deg: deg(da),
            delta_beta_deg: deg(db),
            se_delta_alpha_deg: opt_deg(fit.se(0)),
            se_delta_beta_deg: opt_deg(fit.se(1)),
            delta: [[1.0, 0.0, -db], [0.0, 1.0, da], [db, -da, 1.0]],
            delta_exact,
        }),
        studentized: None,
        notes: Vec::new(),
    })
}
