//! M3, coupled affine: `[α, β]ᵀ = K·[α′, β′]ᵀ + b`, K 2×2, fitted per response by least
//! squares on the design row `[α′, β′, 1]`. Unlike eq. 13 it can represent the cross
//! coupling a heading (azimuth) mounting error ψ causes; ψ is read off K.

use super::axis::{axis_fit, pair_loo, pair_studentized};
use super::stats::{deg, opt_deg};
use super::{psi_from_k, Coefficients, ModelFit, Obs, Parameters};
use nalgebra::{Matrix2, SVector, Vector2};
use serde::Serialize;

/// M3 parameters: K dimensionless, b in degrees, with standard errors.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct M3Params {
    /// K as rows `[[K₁₁, K₁₂], [K₂₁, K₂₂]]`.
    pub K: [[f64; 2]; 2],
    /// b = [b_roll, b_pitch], degrees.
    pub b_deg: [f64; 2],
    /// Heading misalignment implied by K, degrees.
    pub psi_deg: f64,
    pub se_K: [[Option<f64>; 2]; 2],
    pub se_b_deg: [Option<f64>; 2],
    pub r2_roll: Option<f64>,
    pub r2_pitch: Option<f64>,
}

fn design(o: &Obs) -> SVector<f64, 3> {
    SVector::<f64, 3>::new(o.reading_rad.0, o.reading_rad.1, 1.0)
}

fn coefficients(r: &SVector<f64, 3>, p: &SVector<f64, 3>) -> Coefficients {
    Coefficients::M3 {
        k: Matrix2::new(r.x, r.y, p.x, p.y),
        b_rad: Vector2::new(r.z, p.z),
    }
}

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, String> {
    let roll = axis_fit(obs, "M3", |o| (design(o), o.reference_rad.0))?;
    let pitch = axis_fit(obs, "M3", |o| (design(o), o.reference_rad.1))?;
    let (r, p) = (&roll.fit.theta, &pitch.fit.theta);
    let k = Matrix2::new(r.x, r.y, p.x, p.y);
    Ok(ModelFit {
        coefficients: coefficients(r, p),
        loo: pair_loo(&roll, &pitch, coefficients),
        parameters: Parameters::M3(M3Params {
            K: [[r.x, r.y], [p.x, p.y]],
            b_deg: [deg(r.z), deg(p.z)],
            psi_deg: deg(psi_from_k(&k)),
            se_K: [
                [roll.fit.se(0), roll.fit.se(1)],
                [pitch.fit.se(0), pitch.fit.se(1)],
            ],
            se_b_deg: [opt_deg(roll.fit.se(2)), opt_deg(pitch.fit.se(2))],
            r2_roll: roll.r2,
            r2_pitch: pitch.r2,
        }),
        studentized: Some(pair_studentized(&roll, &pitch)),
        notes: Vec::new(),
    })
}
