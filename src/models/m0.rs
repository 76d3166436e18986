//! M0, mean offset (the paper's "existing method"): `α = α′ + b₁`, `β = β′ + b₂`.

use super::axis::{axis_fit, pair_loo, pair_studentized};
use super::stats::{deg, opt_deg};
use super::{Coefficients, ModelFit, Obs, Parameters};
use nalgebra::SVector;

/// M0 parameters, degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct M0Params {
    pub b1_deg: f64,
    pub b2_deg: f64,
    pub se_b1_deg: Option<f64>,
    pub se_b2_deg: Option<f64>,
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, String> {
    let one = SVector::<f64, 1>::new(1.0);
    let roll = axis_fit(obs, "M0 roll", |o| {
        (one, o.reference_rad.0 - o.reading_rad.0)
    })?;
    let pitch = axis_fit(obs, "M0 pitch", |o| {
        (one, o.reference_rad.1 - o.reading_rad.1)
    })?;
    let make = |r: &SVector<f64, 1>, p: &SVector<f64, 1>| Coefficients::M0 {
        b1_rad: r.x,
        b2_rad: p.x,
    };
    Ok(ModelFit {
        coefficients: make(&roll.fit.theta, &pitch.fit.theta),
        loo_residual_rad: pair_loo(&roll, &pitch),
        parameters: Parameters::M0(M0Params {
            b1_deg: deg(roll.fit.theta.x),
            b2_deg: deg(pitch.fit.theta.x),
            se_b1_deg: opt_deg(roll.fit.se(0)),
            se_b2_deg: opt_deg(pitch.fit.se(0)),
        }),
        studentized: Some(pair_studentized(&roll, &pitch)),
        notes: Vec::new(),
    })
}
