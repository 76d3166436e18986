//! Text handling shared by every input: rows and fields ([`table`]), numbers and angle
//! units ([`units`]).

pub mod table;
pub mod units;
