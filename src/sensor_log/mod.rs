//! Sensor logs: what a serial terminal recorded from the inclinometer (line prefixes,
//! ASCII and "68" protocol frames, numbers), cut into stationary plateaus and paired with
//! the surveyed poses.
//!
//! The settings, the preview's types and the detection are always built; the readers
//! only with the `logs` feature (the page's first module has [`poses`] from
//! `absent.rs`, which says that a log needs the whole module).

pub mod detect;
pub mod line;
pub mod line_prefix;
pub mod preview;
pub mod settings;

#[cfg(feature = "logs")]
pub mod decimals;
#[cfg(feature = "logs")]
pub mod frame68;
#[cfg(feature = "logs")]
pub mod live;
#[cfg(feature = "logs")]
pub mod parse;
#[cfg(feature = "logs")]
pub mod plateaus;
#[cfg(feature = "logs")]
pub mod poses;
#[cfg(not(feature = "logs"))]
#[path = "absent.rs"]
pub mod poses;
