//! Planning a calibration before the target is tilted: for a plan of poses (their tilts,
//! the reflectors' layout on the target, the frame, the survey's random precision per
//! point, the inclinometer's σ), the 95 % error of one corrected new reading that the
//! calibration would give, the standard errors of the model's parameters, the reference's
//! σ per pose, the smallest heading misalignment ψ the poses would detect, and the fewest
//! poses that show a tolerance.
//!
//! The error model is the report's verdict's (`src/report/verdict.rs`), written for a
//! plan: pose i's reference (α, β) has the first-order covariance `Σᵢ` of its frame
//! ([`crate::quality::attitude_covariance`]: the three-point or the four-point frame of
//! the reflectors at the planned tilt, the station looking at the screen head-on at the
//! survey's distance) and its reading σ_incl/√m (m readings averaged), so its residual
//! has covariance `Sᵢ = Σᵢ + σ_incl²/m·I` (k ≈ 1). The model, linear in its parameters θ
//! near the truth (M0, M2, M3 exactly; M4 to first order at `Q = I`), predicts the
//! reference from the reading through the 2 × p Jacobian `Jᵢ`; least squares gives
//! `V = A⁻¹ (Σ JᵢᵀSᵢJᵢ) A⁻¹` with `A = Σ JᵢᵀJᵢ`. A new reading, corrected, errs by
//! `J₀(θ̂ − θ) + ε` (ε its own noise, σ_incl): per angle the variance
//! `(J₀VJ₀ᵀ)ₐₐ + σ_incl²`, averaged over the planned tilts (their mean leverage: the
//! verdict's `p/n` for equal σ); the 95 % error is 1.96 × its square root. The
//! reference's own noise enters only through the parameters: it is not an error of the
//! corrected reading. `tests/plan_simulation.rs` checks the prediction against simulated
//! calibrations.

mod api;
mod design;
mod predict;
mod search;
mod sensitivity;
pub mod view;

pub use api::{plan_of, CurvePoint, PlanParams, PlanReflectors, PlanResult, PlanTarget};
pub use design::{layout_from_reflectors, rectangle, suggested_tilts};
pub use predict::predict;
pub use search::{curve, minimum_poses, poses_needed, POSES_LIMIT};
pub use sensitivity::TermEffect;

use crate::angles::RollPitch;
use crate::dataset::{FrameKind, SurveyAccuracy};
use crate::models::ModelId;
use nalgebra::Vector3;

pub(crate) use crate::stats::Z95;

/// z of a one-sided 80 % probability: a ψ of `(1.96 + 0.8416)·σ(ψ̂)` is found different
/// from 0 at the 5 % level in 80 % of calibrations.
const Z80: f64 = 0.8416;

/// A plan of a calibration.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanInput {
    /// The model to fit: M0, M2, M3 or M4 (M1 is not planned).
    pub model: ModelId,
    /// The frame the reference is computed in (the four-point frame uses reflector d).
    pub frame: FrameKind,
    /// The poses' true tilts (roll α, pitch β), degrees, within ±60°; at least 3.
    pub tilts_deg: Vec<RollPitch>,
    /// Half-range of the tilts the target is used at, degrees, > 0 per angle: the range
    /// [`poses_needed`] spreads its poses over.
    pub use_range_deg: RollPitch,
    /// Reflectors a, b, c, d in the target's own frame (x along a → b, y the screen's
    /// normal towards the station, z up the screen), metres: [`rectangle`] or
    /// [`layout_from_reflectors`].
    pub layout_m: [Vector3<f64>; 4],
    /// The survey's precision per point (its random part; its station position is not
    /// used: the station stands at `distance_m` along `station_direction`).
    pub survey: SurveyAccuracy,
    /// The unit direction from the target's centre to the station, in the target's frame
    /// at zero tilt ([`view::direction`]); `None`: head-on, along the screen's normal, every
    /// prism seen along the same line.
    pub station_direction: Option<Vector3<f64>>,
    /// σ of one inclinometer reading, degrees, ≥ 0 (in the calibration and in use).
    pub inclinometer_sigma_deg: f64,
    /// Readings averaged per pose, ≥ 1.
    pub readings_per_pose: usize,
}

/// One parameter's standard error.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ParameterSe {
    /// As the report names it: `b1`, `k1`, `K12`, `delta_alpha`, `psi`, …
    pub parameter: &'static str,
    /// Standard error, in `unit`.
    pub se: f64,
    /// `"deg"` or `"1"` (a scale).
    pub unit: &'static str,
}

/// What a plan predicts.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanPrediction {
    /// 95 % error of one corrected new reading, degrees, per angle.
    pub predicted_95_deg: RollPitch,
    /// Median σ of the reference angles per pose, degrees.
    pub reference_sigma_deg: RollPitch,
    /// The model's parameters' standard errors.
    pub standard_errors: Vec<ParameterSe>,
    /// The smallest heading misalignment ψ (M4's) these poses detect, degrees:
    /// `(1.96 + 0.84)·σ(ψ̂)`, found at the 5 % level in 80 % of calibrations.
    pub detectable_psi_deg: f64,
}

impl PlanPrediction {
    /// The standard error of one parameter, by name.
    pub fn se(&self, parameter: &str) -> Option<f64> {
        self.standard_errors
            .iter()
            .find(|p| p.parameter == parameter)
            .map(|p| p.se)
    }
}
