//! Text handling shared by every input: rows and fields ([`table`]), numbers and angle
//! units ([`units`]).

#[cfg(feature = "points")]
pub mod gsi_word;
pub mod table;
pub mod units;
