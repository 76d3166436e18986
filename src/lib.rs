//! # inclinocal
//!
//! Calibrates the installation error of a dual-axis inclinometer in a pipe-jacking
//! guidance target against total-station measurements of reflectors on its screen.
//!
//! The data path: [`input`] (text parsing) → [`geometry`] (target frame, angle
//! decomposition) → [`inclinometer`] (raw tilts) → [`models`] (M0–M4) → [`report`].
//! The wasm binding layer (`wasm`, compiled for wasm32 only) is a thin shell over these.
//!
//! Conventions (docs/method.md, "Frames and angles"): engineering frame X = E, Y = N, Z = H
//! (right-handed, Z up); `R = Ry(β)·Rx(α)·Rz(γ)` maps engineering vectors into target
//! coordinates; α roll (滚转角) about target X, β pitch (俯仰角) about target Y, γ azimuth
//! (方位角) about the vertical. Radians inside, degrees at the edges.
//!
//! ```
//! use inclinocal::input::{dataset_from_text, TextInput};
//! use inclinocal::report::calibrate;
//!
//! let input = TextInput {
//!     references: "1 0.0 0.0\n2 1.0 0.5\n3 -1.0 2.0\n".into(),
//!     readings: "1 0.1 0.2\n2 1.1 0.7\n3 -0.9 2.2\n".into(),
//!     ..TextInput::default()
//! };
//! let (dataset, problems) = dataset_from_text(&input);
//! assert!(problems.is_empty());
//! let report = calibrate(&dataset);
//! let m0 = &report.models[0];
//! assert_eq!(m0.id.as_str(), "M0");
//! // Mean offsets: roll −0.1°, pitch −(0.2 + 0.2 + 0.2)/3 = −0.2°.
//! let max = m0.max_abs_deg.unwrap();
//! assert!(max.roll_deg < 1e-12 && max.pitch_deg < 1e-12);
//! ```

pub mod angles;
pub mod apply;
pub mod dataset;
pub mod examples;
pub mod files;
pub mod format;
pub mod geometry;
pub mod inclinometer;
pub mod input;
#[cfg(feature = "points")]
pub mod instrument;
pub mod message;
pub mod models;
pub mod plan;
pub mod points;
pub mod problem;
pub mod quality;
pub mod readings;
pub mod report;
pub mod sensor_log;
pub mod stats;
pub mod synth;
pub mod text;

#[cfg(target_arch = "wasm32")]
pub mod wasm;
