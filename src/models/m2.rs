//! M2, per-axis linear (eq. 13, the paper's final model): `α = k₁α′ + b₁`, `β = k₂β′ + b₂`.

use super::axis::{axis_fit, pair_loo, pair_studentized};
use super::stats::{deg, opt_deg};
use super::{Coefficients, ModelFit, Obs, Parameters};
use nalgebra::SVector;

/// M2 parameters; k dimensionless, b in degrees, with standard errors and R².
#[derive(Debug, Clone, PartialEq)]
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

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, String> {
    let roll = axis_fit(obs, "M2 roll", |o| {
        (
            SVector::<f64, 2>::new(o.reading_rad.0, 1.0),
            o.reference_rad.0,
        )
    })?;
    let pitch = axis_fit(obs, "M2 pitch", |o| {
        (
            SVector::<f64, 2>::new(o.reading_rad.1, 1.0),
            o.reference_rad.1,
        )
    })?;
    let make = |r: &SVector<f64, 2>, p: &SVector<f64, 2>| Coefficients::M2 {
        k1: r.x,
        b1_rad: r.y,
        k2: p.x,
        b2_rad: p.y,
    };
    Ok(ModelFit {
        coefficients: make(&roll.fit.theta, &pitch.fit.theta),
        loo_residual_rad: pair_loo(&roll, &pitch),
        parameters: Parameters::M2(M2Params {
            k1: roll.fit.theta.x,
            b1_deg: deg(roll.fit.theta.y),
            k2: pitch.fit.theta.x,
            b2_deg: deg(pitch.fit.theta.y),
            se_k1: roll.fit.se(0),
            se_b1_deg: opt_deg(roll.fit.se(1)),
            se_k2: pitch.fit.se(0),
            se_b2_deg: opt_deg(pitch.fit.se(1)),
            r2_roll: roll.r2,
            r2_pitch: pitch.r2,
        }),
        studentized: Some(pair_studentized(&roll, &pitch)),
        notes: Vec::new(),
    })
}
