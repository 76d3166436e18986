//! Talking to a total station: the requests the page sends over its serial line and the
//! replies read back, checked here (the page only moves the bytes), like the
//! inclinometer's 68 frames (`crate::sensor_log::frame68`).

pub mod connect;
pub mod geocom;
pub mod geocom_report;
pub mod gsi_online;
pub mod reply_range;
pub mod run;
