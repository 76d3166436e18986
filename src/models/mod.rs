//! Compensation models M0–M4 (docs/method.md, "Compensation models").
//!
//! Every model is fitted in radians to the poses in use and returns its coefficients,
//! the coefficients refitted without each pose (leave-one-out), and its parameters in
//! degrees for the report.

mod axis;
pub mod coefficients;
mod given;
pub mod leverage;
pub mod linear;
pub mod m0;
pub mod m1;
pub mod m2;
pub mod m3;
pub mod m4;
pub mod stats;

pub use coefficients::{psi_from_k, Coefficients, Corrector, ModelId};
pub use given::parameters_of;

use nalgebra::Vector3;

/// One pose in use: reading and reference, radians, and both "up" vectors.
#[derive(Debug, Clone, Copy)]
pub struct Obs {
    /// Inclinometer roll α′ and pitch β′, radians.
    pub reading_rad: (f64, f64),
    /// Reference roll α and pitch β, radians.
    pub reference_rad: (f64, f64),
    /// "Up" in sensor coordinates, from the reading.
    pub u_q: Vector3<f64>,
    /// "Up" in target coordinates, from the reference.
    pub u_s: Vector3<f64>,
}

/// Model parameters as shown to users (degrees where angular).
/// Serialized as the model's own parameter object, untagged (`models[i].id` says which).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(untagged)]
pub enum Parameters {
    M0(m0::M0Params),
    M1(m1::M1Params),
    M2(m2::M2Params),
    M3(m3::M3Params),
    M4(m4::M4Params),
}

/// A fitted model.
#[derive(Debug, Clone)]
pub struct ModelFit {
    /// Coefficients fitted to all poses in use.
    pub coefficients: Coefficients,
    /// Leave-one-out prediction residuals (reference − corrected with the coefficients
    /// refitted without that pose), radians, in the order of the observations; `None`
    /// when the other poses cannot determine the model.
    pub loo_residual_rad: Vec<Option<(f64, f64)>>,
    /// Parameters for the report.
    pub parameters: Parameters,
    /// Externally studentized residuals per pose (roll, pitch), where the model has them.
    pub studentized: Option<Vec<[Option<f64>; 2]>>,
    /// Remarks about the fit (e.g. a parameter the poses cannot determine).
    pub notes: Vec<crate::message::Message>,
}

/// Fits one model to the observations; `Err` carries a message for the user.
pub fn fit_model(id: ModelId, obs: &[Obs]) -> Result<ModelFit, crate::message::Message> {
    match id {
        ModelId::M0 => m0::fit(obs),
        ModelId::M1 => m1::fit(obs),
        ModelId::M2 => m2::fit(obs),
        ModelId::M3 => m3::fit(obs),
        ModelId::M4 => m4::fit(obs),
    }
}

/// Message for a failed linear fit.
pub(crate) fn fit_error_message(e: linear::FitError, what: &str) -> crate::message::Message {
    match e {
        linear::FitError::TooFewPoses { needed, got } => crate::message!(
            "fit_too_few_poses",
            "{what}: needs at least {needed} usable poses, has {got}",
            what,
            needed,
            got
        ),
        linear::FitError::Singular => crate::message!(
            "fit_singular",
            "{what}: the readings do not vary enough to determine the parameters (singular fit)",
            what
        ),
    }
}
