//! Serial-terminal logs of an inclinometer → samples with times.
//!
//! One line at a time, in three steps:
//! 1. a time prefix is taken off: `[10:21:33.118]`, `[2026-12-16 10:21:33.118]`, an ISO
//!    time `2026-12-16T10:21:33.118Z` or `10:21:33.118` at the start (seconds of the day;
//!    a time that goes back by more than 12 h has passed midnight);
//! 2. a direction marker is taken off: `发→◇`, `TX:`, `>>` mark a frame sent to the
//!    sensor (the line is skipped), `收←◆`, `RX:`, `<<` a reply;
//! 3. what is left is a sample: hex bytes of the "68" protocol ([`crate::sensor_log::frame68`]),
//!    ASCII frames `X=+00.430` / `Y=-00.084` (on one line or two, also `X:…,Y:…`), or
//!    numbers: `v1 v2` (or `t v1 v2` with the time in seconds first, when there is no
//!    time prefix), separated by commas, semicolons, tabs or blanks.
//!
//! Lines that are none of these (a terminal's banner, garbage bytes) are counted and the
//! first is named; a 68 frame whose checksum fails is a problem on its line.

use crate::message;
use crate::problem::{Input, Problem};
use crate::sensor_log::frame68::{decode_frames, Frame68Error};
use crate::sensor_log::line::{axis_value, hex_bytes};
use crate::sensor_log::line_prefix::{strip_direction, strip_time, Direction};
use crate::sensor_log::preview::{LogFormat, TimeSource};
use crate::text::units::{parse_angle, AngleUnit};

/// One reading of the sensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// 1-based line of the text the sample was read from.
    pub line: usize,
    /// Seconds (of the day for clock times, as written for a time column), or `None`.
    pub t_s: Option<f64>,
    /// The two axes, degrees.
    pub values: [f64; 2],
}

/// A parsed log.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedLog {
    pub format: Option<LogFormat>,
    pub samples: Vec<Sample>,
    pub times: TimeSource,
    /// Lines that were frames sent to the sensor.
    pub sent: usize,
    /// Lines that held no sample, and the first of them.
    pub not_samples: usize,
    pub first_not_sample: Option<usize>,
}

/// Reads a log's samples. `decimals` places the decimal point of 68-protocol values (2:
/// `SXXX.XX`, 3: `SXX.XXX`); `unit` is the unit of plain numbers.
pub fn parse_log(
    text: &str,
    decimals: u8,
    unit: AngleUnit,
    input: Input,
    problems: &mut Vec<Problem>,
) -> ParsedLog {
    let mut log = ParsedLog {
        format: None,
        samples: Vec::new(),
        times: TimeSource::Interval,
        sent: 0,
        not_samples: 0,
        first_not_sample: None,
    };
    let mut columned = 0usize;
    // An X waiting for its Y (frames on two lines), with its time.
    let mut pending_x: Option<(usize, Option<f64>, f64)> = None;
    // Bytes between 68 frames that are none, and the first line with some.
    let mut garbage: (usize, Option<usize>) = (0, None);
    // Seconds added to clock times after midnight.
    let mut day_offset = 0.0;
    let mut last_clock: Option<f64> = None;
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') || trimmed.starts_with("//") {
            continue;
        }
        let (mut t, rest) = strip_time(trimmed);
        if let Some(c) = t {
            if last_clock.is_some_and(|l| c + 43_200.0 < l) {
                day_offset += 86_400.0;
            }
            last_clock = Some(c);
            t = Some(c + day_offset);
        }
        let (direction, rest) = strip_direction(rest);
        let rest = rest.trim();
        if direction == Direction::Sent {
            log.sent += 1;
            continue;
        }
        let push = |log: &mut ParsedLog, format, t_s: Option<f64>, values: [f64; 2]| {
            if log.format.is_none() {
                log.format = Some(format);
            }
            log.samples.push(Sample { line, t_s, values });
        };
        if let Some(bytes) = hex_bytes(rest) {
            let (frames, errors) = decode_frames(&bytes, decimals);
            for e in errors {
                if let Frame68Error::Garbage { bytes } = e {
                    // Noise on the line between frames: said once for the whole log.
                    garbage.0 += bytes;
                    garbage.1.get_or_insert(line);
                } else {
                    crate::problem::push_bounded(
                        problems,
                        Problem::at_line(input, line, frame_message(e, line)),
                    );
                }
            }
            for f in frames {
                match f.values {
                    Some(v) => push(&mut log, LogFormat::Frame68, t, v),
                    // A request (or another command's reply): not a sample.
                    None => log.sent += 1,
                }
            }
            continue;
        }
        let (x, y) = (axis_value(rest, 'X'), axis_value(rest, 'Y'));
        // A value that does not read is said, never cut to a number it is not.
        let refused = [&x, &y]
            .into_iter()
            .flatten()
            .find_map(|v| v.as_ref().err().cloned());
        if let Some(m) = refused {
            crate::problem::push_bounded(problems, Problem::at_line(input, line, m));
            log.not_samples += 1;
            log.first_not_sample.get_or_insert(line);
            continue;
        }
        let (x, y) = (x.and_then(Result::ok), y.and_then(Result::ok));
        match (x, y) {
            (Some(x), Some(y)) => {
                pending_x = None;
                push(&mut log, LogFormat::XyFrames, t, [x, y]);
                continue;
            }
            (Some(x), None) => {
                pending_x = Some((line, t, x));
                continue;
            }
            (None, Some(y)) => {
                if let Some((xline, xt, x)) = pending_x.take() {
                    let t_s = xt.or(t);
                    if log.format.is_none() {
                        log.format = Some(LogFormat::XyFrames);
                    }
                    log.samples.push(Sample {
                        line: xline,
                        t_s,
                        values: [x, y],
                    });
                } else {
                    crate::problem::push_bounded(
                        problems,
                        Problem::at_line(
                            input,
                            line,
                            message!(
                                "log_y_without_x",
                                "a Y value without an X before it; line ignored"
                            ),
                        ),
                    );
                }
                continue;
            }
            (None, None) => {}
        }
        match numbers(rest, unit) {
            Some(v) if v.len() == 2 => {
                push(&mut log, LogFormat::Numbers, t, [v[0], v[1]]);
            }
            Some(v) if t.is_none() => {
                push(&mut log, LogFormat::Numbers, Some(v[0]), [v[1], v[2]]);
                columned += 1;
            }
            _ => {
                log.not_samples += 1;
                log.first_not_sample.get_or_insert(line);
            }
        }
    }
    if let (bytes, Some(first)) = garbage {
        problems
            .push(Problem::new(frame_message(Frame68Error::Garbage { bytes }, first)).input(input));
    }
    let n = log.samples.len();
    // Times are used when every sample has one; else none is (the interval setting).
    log.times = if n > 0 && columned == n {
        TimeSource::Column
    } else if n > 0 && columned == 0 && log.samples.iter().all(|s| s.t_s.is_some()) {
        TimeSource::Clock
    } else {
        TimeSource::Interval
    };
    if log.times == TimeSource::Interval {
        for s in &mut log.samples {
            s.t_s = None;
        }
    }
    log
}

/// What is wrong with a frame on line `line` (garbage: the first line with some).
fn frame_message(e: Frame68Error, line: usize) -> crate::message::Message {
    match e {
        Frame68Error::Checksum { expected, found } => message!(
            "frame68_checksum",
            "68-protocol frame with a wrong checksum (computed {expected}, received {found}): frame rejected",
            expected = format!("{expected:02X}"),
            found = format!("{found:02X}")
        ),
        Frame68Error::Truncated { missing } => message!(
            "frame68_truncated",
            "68-protocol frame cut short ({missing} byte(s) missing): frame rejected",
            missing
        ),
        Frame68Error::NotBcd => message!(
            "frame68_not_bcd",
            "68-protocol frame whose value is not BCD (a digit above 9): frame rejected"
        ),
        // (Counted over the log and said once: see `parse_log`.)
        Frame68Error::Garbage { bytes } => message!(
            "frame68_garbage",
            "{bytes} byte(s) that are not part of a 68-protocol frame skipped (the first on line {first})",
            bytes,
            first = line
        ),
    }
}

/// The numbers of a line split at commas, semicolons, tabs or blanks, or `None` when a
/// field is not a number in `unit`.
fn numbers(s: &str, unit: AngleUnit) -> Option<Vec<f64>> {
    let fields: Vec<&str> = s
        .split([',', ';', '\t', ' '])
        .filter(|f| !f.is_empty())
        .collect();
    if !(2..=3).contains(&fields.len()) {
        return None;
    }
    let sep = crate::text::table::Separator::Comma;
    let n = fields.len();
    let mut out = Vec::with_capacity(n);
    for (k, f) in fields.iter().enumerate() {
        // A time column is plain seconds; the values are angles in `unit`.
        let v = if n == 3 && k == 0 {
            f.parse::<f64>().ok()?
        } else {
            parse_angle(f, unit, sep).ok()?
        };
        out.push(v);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensor_log::detect::looks_like_log;

    fn parse(text: &str) -> (ParsedLog, Vec<Problem>) {
        let mut p = Vec::new();
        let log = parse_log(
            text,
            2,
            AngleUnit::Deg,
            crate::problem::Input::Readings,
            &mut p,
        );
        (log, p)
    }

    #[test]
    fn two_line_ascii_frames_make_one_sample() {
        let (log, p) = parse("X=+00.430\r\nY=-00.084\r\nX=+00.431\r\nY=-00.085\r\n");
        assert!(p.is_empty());
        assert_eq!(log.format, Some(LogFormat::XyFrames));
        assert_eq!(log.samples.len(), 2);
        assert_eq!(log.samples[0].values, [0.43, -0.084]);
        assert_eq!(log.samples[1].line, 3);
        assert_eq!(log.times, TimeSource::Interval);
    }

    #[test]
    fn sent_frames_are_skipped_and_replies_read() {
        let text = "[10:21:33.118]发→◇68 04 00 04 08 □\n[10:21:33.162]收←◆68 0D 00 84 10 00 07 10 00 25 00 31 10 1E\nTX: 68 04 00 04 08\nRX: 68 0D 00 84 00 01 50 00 02 25 00 31 10 4A\n";
        let (log, p) = parse(text);
        assert!(p.is_empty(), "{p:?}");
        assert_eq!(log.sent, 2);
        assert_eq!(log.format, Some(LogFormat::Frame68));
        assert_eq!(log.samples.len(), 2);
        assert_eq!(log.samples[0].values, [-0.07, -0.25]);
        assert_eq!(log.samples[1].values, [1.5, 2.25]);
        // One sample without a clock: none of them is timed.
        assert_eq!(log.times, TimeSource::Interval);
        assert_eq!(log.samples[0].t_s, None);
        let (log, _) = parse(&text.replace("RX: ", "[10:21:33.262]RX: "));
        assert_eq!(log.times, TimeSource::Clock);
        assert_eq!(log.samples[0].t_s, Some(37_293.162));
    }

    #[test]
    fn a_wrong_checksum_is_a_problem_on_its_line() {
        let (log, p) = parse("68 0D 00 84 10 00 07 10 00 25 00 31 10 1E\n68 0D 00 84 10 00 07 10 00 25 00 31 10 1F\n");
        assert_eq!(log.samples.len(), 1);
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].line, Some(2));
        assert_eq!(p[0].code, "frame68_checksum");
        assert!(p[0].message.contains("computed 1E, received 1F"));
    }

    #[test]
    fn numbers_with_and_without_a_time_column() {
        let (log, _) = parse("0.0,1.5,2.5\n0.1,1.6,2.4\n");
        assert_eq!(log.times, TimeSource::Column);
        assert_eq!(log.samples[1].t_s, Some(0.1));
        assert_eq!(log.samples[1].values, [1.6, 2.4]);
        let (log, _) = parse("1.5;2.5\n1.6;2.4\nconnected to COM3\n");
        assert_eq!(log.times, TimeSource::Interval);
        assert_eq!(log.samples.len(), 2);
        assert_eq!((log.not_samples, log.first_not_sample), (1, Some(3)));
    }

    #[test]
    fn clock_times_pass_midnight() {
        let (log, _) = parse("[23:59:59.9] X=1,Y=2\n[00:00:00.1] X=1,Y=2\n");
        assert_eq!(log.times, TimeSource::Clock);
        let t: Vec<f64> = log.samples.iter().map(|s| s.t_s.unwrap_or(0.0)).collect();
        assert!((t[1] - t[0] - 0.2).abs() < 1e-6, "{t:?}");
    }

    #[test]
    fn logs_are_told_from_readings_typed_per_pose() {
        assert!(looks_like_log("X=+00.430\nY=-00.084\n"));
        assert!(looks_like_log("[10:21:33.118] 1.2 3.4\n"));
        assert!(looks_like_log(
            "68 0D 00 84 10 00 07 10 00 25 00 31 10 1E\n"
        ));
        assert!(!looks_like_log("1 -1.4329 -0.8734\n2 -4.7138 0.3348\n"));
        assert!(!looks_like_log("pose roll pitch\n1a 1 2\n"));
        assert!(!looks_like_log(""));
        assert!(looks_like_log("t_s,theta_x,theta_y\n0.0,1,2\n"));
        assert!(!looks_like_log("0.0,1,2\n0.1,1,2\n"));
    }
}
