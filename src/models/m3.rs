//! M3, coupled affine: `[α, β]ᵀ = K·[α′, β′]ᵀ + b`, K 2×2, fitted per response by least
//! squares on the design row `[α′, β′, 1]`. Unlike eq. 13 it can represent the cross
//! coupling a heading (azimuth) mounting error ψ causes; ψ is read off K.

use super::axis::pair_fit;
use super::{psi_from_k, Coefficients, ModelFit, Obs, Parameters};
use nalgebra::{Matrix2, SVector, Vector2};

/// M3 parameters: K dimensionless, b in degrees, with standard errors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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

/// Standard error of a K entry above which K is called poorly determined.
const POORLY_DETERMINED: f64 = 0.05;

/// |correlation| of α′ and β′ above which K's columns are called inseparable.
const COLLINEAR: f64 = 0.99;

/// Pearson correlation of the readings α′ and β′ over the poses.
fn reading_correlation(obs: &[Obs]) -> Option<f64> {
    let n = obs.len() as f64;
    let (ma, mb) = obs.iter().fold((0.0, 0.0), |(a, b), o| {
        (a + o.reading_rad.0 / n, b + o.reading_rad.1 / n)
    });
    let (mut saa, mut sbb, mut sab) = (0.0, 0.0, 0.0);
    for o in obs {
        let (da, db) = (o.reading_rad.0 - ma, o.reading_rad.1 - mb);
        saa += da * da;
        sbb += db * db;
        sab += da * db;
    }
    let d = (saa * sbb).sqrt();
    (d > 0.0).then(|| sab / d)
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

pub(super) fn fit(obs: &[Obs]) -> Result<ModelFit, crate::message::Message> {
    let fit = pair_fit(obs, ["M3", "M3"], |o| {
        let x = design(o);
        [(x, o.reference_rad.0), (x, o.reference_rad.1)]
    })?;
    let (roll, pitch) = (&fit.roll, &fit.pitch);
    let (r, p) = (&roll.theta, &pitch.theta);
    let k = Matrix2::new(r.x, r.y, p.x, p.y);
    let se_k = [[roll.se(0), roll.se(1)], [pitch.se(0), pitch.se(1)]];
    let mut notes = Vec::new();
    if let Some(r) = reading_correlation(obs).filter(|r| r.abs() > COLLINEAR) {
        notes.push(crate::message!(
            "m3_readings_correlated",
            "M3: the readings α′ and β′ move together across the poses (correlation {correlation}): K's columns cannot be told apart; tilt the frame about both axes independently",
            correlation = crate::format::fixed(r, 3)
        ));
    } else if se_k
        .iter()
        .flatten()
        .flatten()
        .any(|s| *s > POORLY_DETERMINED)
    {
        notes.push(crate::message!(
            "m3_k_poorly_determined",
            "M3: K is poorly determined by these poses (a standard error above 0.05): tilt the frame about both axes"
        ));
    }
    Ok(ModelFit {
        coefficients: coefficients(r, p),
        loo_residual_rad: fit.loo,
        parameters: Parameters::M3(M3Params {
            K: [[r.x, r.y], [p.x, p.y]],
            b_deg: [r.z.to_degrees(), p.z.to_degrees()],
            psi_deg: psi_from_k(&k).to_degrees(),
            se_K: se_k,
            se_b_deg: [
                roll.se(2).map(f64::to_degrees),
                pitch.se(2).map(f64::to_degrees),
            ],
            r2_roll: fit.r2[0],
            r2_pitch: fit.r2[1],
        }),
        studentized: Some(fit.studentized),
        notes,
    })
}
