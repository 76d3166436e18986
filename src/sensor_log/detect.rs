//! Whether a readings text is a sensor log (always built: the first module says a log
//! needs the whole module).

use crate::sensor_log::line::{axis_value, hex_bytes, time_header};
use crate::sensor_log::line_prefix::{strip_direction, strip_time, Direction};

/// Whether `text` looks like a sensor log rather than readings typed per pose: its first
/// lines carry a time prefix, a direction marker, `X=`/`Y=` frames or 68-protocol hex.
pub fn looks_like_log(text: &str) -> bool {
    let lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#') && !l.starts_with("//"))
        .take(20);
    let mut seen = 0;
    let mut marked = 0;
    for l in lines {
        seen += 1;
        let (t, rest) = strip_time(l);
        let (d, rest) = strip_direction(rest);
        let frame = hex_bytes(rest).is_some();
        if seen == 1 && time_header(rest) {
            return true;
        }
        if t.is_some()
            || d != Direction::Unmarked
            || frame
            || axis_value(rest, 'X').is_some()
            || axis_value(rest, 'Y').is_some()
        {
            marked += 1;
        }
    }
    seen > 0 && marked * 2 > seen
}
