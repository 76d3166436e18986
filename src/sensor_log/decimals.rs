//! The decimal point of 68-protocol values, detected from a log's frames: a sensor's
//! values are `SXXX.XX` (2 decimals, RION HCM705B) or `SXX.XXX` (3, Jewell DMH), and only
//! one of the two readings keeps every value within ±90°, which a tilt must.

use crate::format::fixed;
use crate::message;
use crate::problem::{Input, Problem};
use crate::sensor_log::parse::{parse_log, ParsedLog};
use crate::sensor_log::preview::LogFormat;
use crate::text::units::AngleUnit;

/// Largest |value| a tilt can have, degrees: a 68 value at or beyond it is misdecoded.
pub const TILT_LIMIT_DEG: f64 = 90.0;

/// Where the decimal point of 68-protocol values is: `None` detects it from the frames.
pub type Frame68Decimals = Option<u8>;

/// The largest |value| of a log's samples, degrees (0 for none).
fn largest(log: &ParsedLog) -> f64 {
    log.samples
        .iter()
        .flat_map(|s| s.values)
        .fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// Reads a log as [`parse_log`] does, with the decimal point of 68 values detected or set.
/// Detected (`None`): `SXXX.XX` (2) unless it gives a value beyond ±90° and `SXX.XXX` (3)
/// does not; the decimals used are returned, and `note` says a detection that changed
/// them. Set: a value beyond ±90° is a problem naming the setting (and, when the other
/// decimal point reads every value in range, saying so).
pub fn parse_log_detecting(
    text: &str,
    decimals: Frame68Decimals,
    unit: AngleUnit,
    input: Input,
    problems: &mut Vec<Problem>,
) -> (ParsedLog, u8, Option<crate::message::Message>) {
    let first = decimals.unwrap_or(2);
    let mut own = Vec::new();
    let log = parse_log(text, first, unit, input, &mut own);
    let frames = log.format == Some(LogFormat::Frame68);
    let max = largest(&log);
    if !frames || max < TILT_LIMIT_DEG {
        problems.append(&mut own);
        return (log, first, None);
    }
    let other = 5 - first;
    let mut other_problems = Vec::new();
    let other_log = parse_log(text, other, unit, input, &mut other_problems);
    let other_max = largest(&other_log);
    let fits = other_max < TILT_LIMIT_DEG;
    let names = |d: u8| if d == 2 { "SXXX.XX" } else { "SXX.XXX" };
    if decimals.is_none() && fits {
        problems.append(&mut other_problems);
        let note = message!(
            "frame68_decimals_detected",
            "68 values read as {used} ({decimals} decimals): read as {other} they would reach {max_deg}°, which no tilt can (setting \"68 decimal point\" to override)",
            used = names(other),
            decimals = other,
            other = names(first),
            max_deg = fixed(max, 2)
        );
        return (other_log, other, Some(note));
    }
    problems.append(&mut own);
    crate::problem::push_bounded(problems, Problem::new(if fits {
        message!(
            "frame68_out_of_range",
            "68 values read as {used} reach {max_deg}°, which no tilt can; read as {other} every value is within ±90° (largest {other_max_deg}°): set \"68 decimal point\" to {other}",
            used = names(first),
            max_deg = fixed(max, 2),
            other = names(other),
            other_max_deg = fixed(other_max, 3)
        )
    } else {
        message!(
            "frame68_beyond_tilt",
            "68 values reach {max_deg}°, which no tilt can, with either decimal point (SXXX.XX or SXX.XXX): the frames are not tilts of this sensor, or its output is set otherwise",
            max_deg = fixed(max, 2)
        )
    }).input(input));
    (log, first, None)
}
