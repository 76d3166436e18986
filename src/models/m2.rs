//! M2, per-axis linear (eq. 13, the paper's final model): `α = k₁α′ + b₁`, `β = k₂β′ + b₂`.

use super::axis::pair_fit;
use super::{Coefficients, ModelFit, Obs, Parameters};
use nalgebra::SVector;

/// M2 parameters; k dimensionless, b in degrees, with standard errors and R².
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct M2Params {
    pub k1: f64,
    pub b1_deg: f64,
    pub k2: f64,
    pub b2_deg: f64,
    pub se_k1: Option<f64>,
    pub se_b1_deg: Option<f64>,
    pub se_k2: Option<f64>,
    pub se_b2_deg: Option<f64>,
    pub r2_roll: Option<f64>,
    pub r2_pitch: Option<f64>,
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, crate::message::Message> {
    let fit = pair_fit(obs, ["M2 roll", "M2 pitch"], |o| {
        [
            (
                SVector::<f64, 2>::new(o.reading_rad.0, 1.0),
                o.reference_rad.0,
            ),
            (
                SVector::<f64, 2>::new(o.reading_rad.1, 1.0),
                o.reference_rad.1,
            ),
        ]
    })?;
    let (roll, pitch) = (&fit.roll, &fit.pitch);
    let make = |r: &SVector<f64, 2>, p: &SVector<f64, 2>| Coefficients::M2 {
        k1: r.x,
        b1_rad: r.y,
        k2: p.x,
        b2_rad: p.y,
    };
    Ok(ModelFit {
        coefficients: make(&roll.theta, &pitch.theta),
        loo_residual_rad: fit.loo,
        parameters: Parameters::M2(M2Params {
            k1: roll.theta.x,
            b1_deg: roll.theta.y.to_degrees(),
            k2: pitch.theta.x,
            b2_deg: pitch.theta.y.to_degrees(),
            se_k1: roll.se(0),
            se_b1_deg: roll.se(1).map(f64::to_degrees),
            se_k2: pitch.se(0),
            se_b2_deg: pitch.se(1).map(f64::to_degrees),
            r2_roll: fit.r2[0],
            r2_pitch: fit.r2[1],
        }),
        studentized: Some(fit.studentized),
        notes: Vec::new(),
    })
}
