//! Sensor logs: what a serial terminal recorded from the inclinometer (line prefixes,
//! ASCII and "68" protocol frames, numbers), cut into stationary plateaus and paired with
//! the surveyed poses.

pub mod decimals;
pub mod frame68;
pub mod line;
pub mod line_prefix;
pub mod parse;
pub mod plateaus;
pub mod poses;
