//! M0, mean offset (the paper's "existing method"): `α = α′ + b₁`, `β = β′ + b₂`.

use super::axis::pair_fit;
use super::{Coefficients, ModelFit, Obs, Parameters};
use nalgebra::SVector;

/// M0 parameters, degrees.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct M0Params {
    pub b1_deg: f64,
    pub b2_deg: f64,
    pub se_b1_deg: Option<f64>,
    pub se_b2_deg: Option<f64>,
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, crate::message::Message> {
    let one = SVector::<f64, 1>::new(1.0);
    let fit = pair_fit(obs, ["M0 roll", "M0 pitch"], |o| {
        [
            (one, o.reference_rad.0 - o.reading_rad.0),
            (one, o.reference_rad.1 - o.reading_rad.1),
        ]
    })?;
    let (roll, pitch) = (&fit.roll, &fit.pitch);
    let make = |r: &SVector<f64, 1>, p: &SVector<f64, 1>| Coefficients::M0 {
        b1_rad: r.x,
        b2_rad: p.x,
    };
    Ok(ModelFit {
        coefficients: make(&roll.theta, &pitch.theta),
        loo_residual_rad: fit.loo,
        parameters: Parameters::M0(M0Params {
            b1_deg: roll.theta.x.to_degrees(),
            b2_deg: pitch.theta.x.to_degrees(),
            se_b1_deg: roll.se(0).map(f64::to_degrees),
            se_b2_deg: pitch.se(0).map(f64::to_degrees),
        }),
        studentized: Some(fit.studentized),
        notes: Vec::new(),
    })
}
