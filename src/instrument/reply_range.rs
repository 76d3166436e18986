//! What an instrument can give: a reply's values outside it are not a measurement (a
//! corrupted line, a wrong unit setting, a simulator gone wrong), so the prism fails with
//! the value named rather than becoming a point.

use crate::message;
use crate::message::Message;

/// The longest slope distance a total station's EDM measures to a prism, metres: Leica's
/// long-range prism mode (TS/TM series) reaches 10 km; nothing beyond is a measurement.
pub const EDM_RANGE_M: f64 = 10_000.0;

/// The largest coordinate a station setup gives, metres (a grid easting with its zone
/// prefix is 8 digits).
pub const COORDINATE_LIMIT_M: f64 = 1e8;

fn out_of_range(what: &'static str, value: f64, range: &'static str) -> Message {
    message!(
        "run_value_impossible",
        "the instrument gave {what} = {value}, outside what it can measure ({range}): the prism is not measured",
        what,
        value = crate::format::num(value),
        range
    )
}

/// Hz, V (radians) and the slope distance (metres) checked: finite, 0 < distance ≤
/// [`EDM_RANGE_M`], 0 ≤ V < 2π, |Hz| < 2π.
pub fn check_polar(hz_rad: f64, v_rad: f64, slope_m: f64) -> Result<(), Message> {
    use std::f64::consts::TAU;
    if !(slope_m > 0.0 && slope_m <= EDM_RANGE_M) {
        return Err(out_of_range(
            "the slope distance (m)",
            slope_m,
            "more than 0 and at most 10000 m",
        ));
    }
    if !(0.0..TAU).contains(&v_rad) {
        return Err(out_of_range("V (rad)", v_rad, "0 to 2π"));
    }
    if !(-TAU < hz_rad && hz_rad < TAU) {
        return Err(out_of_range("Hz (rad)", hz_rad, "−2π to 2π"));
    }
    Ok(())
}

/// A point `[E, N, H]` (metres) from the instrument's own computation, checked: finite
/// and within [`COORDINATE_LIMIT_M`].
pub fn check_point(point: [f64; 3]) -> Result<(), Message> {
    for (what, v) in ["E (m)", "N (m)", "H (m)"].into_iter().zip(point) {
        if !(-COORDINATE_LIMIT_M..=COORDINATE_LIMIT_M).contains(&v) {
            return Err(out_of_range(what, v, "finite, within 10⁸ m"));
        }
    }
    Ok(())
}
