//! The prefixes of a serial terminal's lines: the time it received the line at
//! (`[10:21:33.118]`, `[2026-12-16 10:21:33.118]`, `2026-12-16T10:21:33.118Z`,
//! `10:21:33.118`), as seconds of the day, and the direction of the frame (SSCOM's
//! `发→◇` sent / `收←◆` received, `TX:` / `RX:`, `>>` / `<<`).

/// Seconds of the day of `hh:mm:ss(.fff)`, or `None`.
fn clock(s: &str) -> Option<f64> {
    let mut parts = s.splitn(3, ':');
    let h: f64 = parts.next()?.trim().parse().ok()?;
    let m: f64 = parts.next()?.parse().ok()?;
    let sec: f64 = parts.next()?.parse().ok()?;
    ((0.0..24.0).contains(&h) && (0.0..60.0).contains(&m) && (0.0..61.0).contains(&sec))
        .then_some(h * 3600.0 + m * 60.0 + sec)
}

/// The time of a date-and-time or time text (`2026-12-16T10:21:33.118Z`,
/// `2026-12-16 10:21:33`, `10:21:33.118`): seconds of the day.
fn time_of(s: &str) -> Option<f64> {
    let s = s.trim().trim_end_matches('Z');
    let time = match s.split_once(['T', ' ']) {
        Some((date, time)) if date.len() == 10 && date.as_bytes().get(4) == Some(&b'-') => time,
        _ => s,
    };
    // A zone offset after the time (`+08:00`) is not part of it.
    let time = time.split(['+']).next().unwrap_or(time);
    clock(time)
}

/// Takes a time prefix off `line`: `(seconds of the day, rest)`.
pub fn strip_time(line: &str) -> (Option<f64>, &str) {
    let t = line.trim_start();
    if let Some(inner) = t.strip_prefix('[') {
        if let Some((stamp, rest)) = inner.split_once(']') {
            if let Some(s) = time_of(stamp) {
                return (Some(s), rest);
            }
        }
    }
    // An unbracketed date-time or time, up to the first blank after it.
    let first_digit = t.bytes().next().is_some_and(|b| b.is_ascii_digit());
    if first_digit {
        let end_of = |from: usize| {
            t[from..]
                .find([' ', '\t', ',', ';'])
                .map_or(t.len(), |e| from + e)
        };
        let mut end = end_of(0);
        // `2026-12-16 10:21:33.118`: the date, a blank, then the time.
        if end == 10 && t.as_bytes().get(4) == Some(&b'-') && t.len() > 11 {
            end = end_of(11);
        }
        let stamp = &t[..end];
        if stamp.contains(':') {
            if let Some(s) = time_of(stamp) {
                return (Some(s), &t[end..]);
            }
        }
    }
    (None, t)
}

/// Direction of a terminal line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    Sent,
    Received,
    Unmarked,
}

/// Takes a direction marker off `rest`.
pub fn strip_direction(rest: &str) -> (Direction, &str) {
    let t = rest.trim_start();
    for (marker, d) in [
        ("发→◇", Direction::Sent),
        ("收←◆", Direction::Received),
        ("发→", Direction::Sent),
        ("收←", Direction::Received),
        (">>", Direction::Sent),
        ("<<", Direction::Received),
    ] {
        if let Some(r) = t.strip_prefix(marker) {
            return (d, r);
        }
    }
    for (marker, d) in [("TX", Direction::Sent), ("RX", Direction::Received)] {
        if t.len() >= 3 && t.is_char_boundary(2) && t[..2].eq_ignore_ascii_case(marker) {
            let r = t[2..].trim_start();
            if let Some(r) = r.strip_prefix([':', '>', '-']) {
                return (d, r);
            }
        }
    }
    (Direction::Unmarked, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_prefixes_are_seconds_of_the_day() {
        assert_eq!(strip_time("[10:21:33.118]x").0, Some(37_293.118));
        assert_eq!(strip_time("[2026-12-16 10:21:33.5] x").0, Some(37_293.5));
        assert_eq!(strip_time("2026-12-16T10:21:33.5Z X=1").0, Some(37_293.5));
        assert_eq!(strip_time("2026-12-16 10:21:33.5 X=1").0, Some(37_293.5));
        assert_eq!(strip_time("10:21:33 1 2").0, Some(37_293.0));
        assert_eq!(strip_time("1.5 2 3").0, None);
        assert_eq!(strip_time("[99:00:00]").0, None);
    }
}
