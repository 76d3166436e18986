//! Reference quality: rigid-target check and reference uncertainty.

pub mod repeatability;
pub mod rigid;
pub mod uncertainty;

pub use repeatability::{random_part_from_repeats, random_part_note, RandomPartEstimate};
pub use rigid::{rigid_check, RigidCheck};
pub use uncertainty::{
    attitude_covariance, attitude_sigma, attitude_sigma_in_frame, point_covariance, AttitudeSigma,
};
