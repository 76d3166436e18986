//! What one line of a sensor log holds, once its time prefix and direction marker are
//! off (see [`crate::sensor_log::parse`]): 68-protocol hex bytes, an `X=`/`Y=` value, or
//! a header naming a time column.

use crate::message;
use crate::message::Message;
use crate::text::table::{parse_number, Separator};

/// The bytes of a hex dump (`68 0D 00 84 …` in two-digit tokens, or `680D0084…` in
/// one), at least five (the shortest 68 frame) and one of them 0x68; else `None`.
pub(super) fn hex_bytes(s: &str) -> Option<Vec<u8>> {
    // (Most lines of a long log are not hex: they are turned away before any allocation.)
    if !s
        .bytes()
        .all(|b| b.is_ascii_hexdigit() || b == b' ' || b == b'\t')
    {
        return None;
    }
    let tokens: Vec<&str> = s.split_ascii_whitespace().collect();
    let pairs = tokens.len() > 1 && tokens.iter().all(|t| t.len() == 2);
    let single = tokens.len() == 1 && tokens[0].len() >= 10 && tokens[0].len().is_multiple_of(2);
    if !(pairs || single) {
        return None;
    }
    let digits: Vec<u8> = tokens
        .concat()
        .bytes()
        .map(|b| (b as char).to_digit(16).map(|d| d as u8))
        .collect::<Option<_>>()?;
    let bytes: Vec<u8> = digits.chunks(2).map(|p| p[0] << 4 | p[1]).collect();
    (bytes.len() >= 5 && bytes.contains(&0x68)).then_some(bytes)
}

/// Whether `line` is a header naming a time column first (`t_s,theta_x,theta_y`,
/// `time;X;Y`, `时间 X Y`).
pub(super) fn time_header(line: &str) -> bool {
    let first = line
        .split([',', ';', '\t', ' '])
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    matches!(
        first.as_str(),
        "t" | "t_s" | "t(s)" | "time" | "timestamp" | "seconds" | "sec" | "时间" | "秒"
    )
}

/// The value after `axis` (`X=+00.430`, `X: -1.2`, `X=+1,500`, `X=+1.500E-01`, `X=0.43°`),
/// degrees: `None` without an `X=` / `X:` marker; `Some(Err)` with one whose value is not
/// a number as the core reads numbers ([`crate::text::table::parse_number`]: a decimal
/// comma, an exponent and a leading sign are read, mixed marks refused), or is no tilt
/// (|value| ≥ 90°). The value runs to the next blank, `;`, `°` or letter of another
/// field, so that nothing of it is cut silently.
pub(super) fn axis_value(s: &str, axis: char) -> Option<Result<f64, Message>> {
    let lower = axis.to_ascii_lowercase();
    let mut from = 0;
    while let Some(k) = s[from..].find([axis, lower]) {
        let at = from + k;
        let rest = s[at + 1..].trim_start();
        if let Some(v) = rest.strip_prefix(['=', ':']) {
            let v = v.trim_start();
            // The number's own characters: digits, signs, marks, and an exponent's e
            // (an `e`/`E` only between a digit or mark and a digit or sign).
            let bytes = v.as_bytes();
            let mut end = 0;
            while end < bytes.len() {
                let c = bytes[end];
                let exponent = matches!(c, b'e' | b'E')
                    && end > 0
                    && (bytes[end - 1].is_ascii_digit() || matches!(bytes[end - 1], b'.' | b','))
                    && bytes
                        .get(end + 1)
                        .is_some_and(|n| n.is_ascii_digit() || matches!(n, b'+' | b'-'));
                if c.is_ascii_digit() || matches!(c, b'+' | b'-' | b'.' | b',') || exponent {
                    end += 1;
                } else {
                    break;
                }
            }
            // A comma ending the value separates it from the next field (`X=+0.43, Y=…`).
            if end > 0 && bytes[end - 1] == b',' {
                end -= 1;
            }
            let token = &v[..end];
            let tail = &v[end..];
            let word: String = tail.chars().take_while(char::is_ascii_alphabetic).collect();
            let past = tail[word.len()..].trim_start();
            // What may follow a value: the end, a blank, `;`, a degree sign, another
            // field (`Y=`, `T:`), the unit written out, or a comma before another field.
            let next_field = |rest: &str| {
                let rest = rest.trim_start();
                let w: String = rest.chars().take_while(char::is_ascii_alphabetic).collect();
                rest.is_empty()
                    || (!w.is_empty() && rest[w.len()..].trim_start().starts_with(['=', ':']))
            };
            let ends_well = match tail.chars().next() {
                None => true,
                Some(',') => next_field(&tail[1..]),
                Some(c) if c.is_whitespace() || matches!(c, ';' | '°' | '\u{00BA}') => true,
                Some(c) if c.is_ascii_alphabetic() => {
                    past.starts_with(['=', ':'])
                        || (matches!(
                            word.to_ascii_lowercase().as_str(),
                            "deg" | "degree" | "degrees"
                        ) && past
                            .chars()
                            .next()
                            .is_none_or(|c| c.is_whitespace() || c == ';' || c == ','))
                }
                Some(_) => false,
            };
            return Some(if token.is_empty() || !ends_well {
                Err(message!(
                    "log_value_unreadable",
                    "{axis} value '{value}' is not a number: line ignored",
                    axis = axis.to_string(),
                    value = v
                        .split_whitespace()
                        .next()
                        .unwrap_or("")
                        .chars()
                        .take(24)
                        .collect::<String>()
                ))
            } else {
                match parse_number(token, Separator::Whitespace) {
                    Ok(x) if x.abs() < 90.0 => Ok(x),
                    Ok(_) => Err(message!(
                        "log_value_no_tilt",
                        "{axis} value '{value}' is no tilt (|value| ≥ 90°): line ignored",
                        axis = axis.to_string(),
                        value = token.chars().take(24).collect::<String>()
                    )),
                    Err(m) if m.code == "number_mixed_decimal_marks" => Err(message!(
                        "log_value_mixed_marks",
                        "{axis} value '{value}' mixes decimal point and decimal comma: line ignored",
                        axis = axis.to_string(),
                        value = token.chars().take(24).collect::<String>()
                    )),
                    Err(_) => Err(message!(
                        "log_value_unreadable",
                        "{axis} value '{value}' is not a number: line ignored",
                        axis = axis.to_string(),
                        value = token.chars().take(24).collect::<String>()
                    )),
                }
            });
        }
        from = at + 1;
    }
    None
}
