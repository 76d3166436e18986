//! Reference quality: rigid-target check and reference uncertainty.

pub mod rigid;
pub mod uncertainty;

pub use rigid::{rigid_check, RigidCheck};
pub use uncertainty::{
    attitude_covariance, attitude_sigma, attitude_sigma_in_frame, point_covariance, AttitudeSigma,
};
