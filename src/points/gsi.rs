//! Leica GSI-8 and GSI-16 coordinate exports.
//!
//! A block is a run of words separated by blanks; GSI-16 blocks start with `*`. A word
//! is a 2-digit index (WI), 4 information characters (the 4th, i.e. the word's 6th
//! character, is the units code), a sign and 8 (GSI-8) or 16 (GSI-16) data characters.
//! Read here: WI 11 point id (starts a new point, so several blocks may share a line),
//! WI 81/82/83 target easting/northing/height. Length units codes: 0 m (3 decimals),
//! 1 ft (3), 6 m (4), 7 ft (4), 8 m (5). Other words are skipped; malformed words are
//! reported with line and word number. GSI-8 cannot hold coordinates over 99999.999
//! (they are cut by the instrument): use GSI-16 for grid coordinates.

use crate::message;
use crate::message::Message;
use crate::problem::Input;
use crate::problem::Problem;

const FOOT_M: f64 = 0.3048;

/// One point read from GSI.
#[derive(Debug, Clone, PartialEq)]
pub struct GsiPoint {
    pub line: usize,
    pub id: String,
    /// `[E, N, H]` metres; `None` where the word was missing.
    pub enh: [Option<f64>; 3],
    /// The point carries polar words (21 Hz, 22 V, 31 slope distance).
    pub polar: bool,
}

/// True when the first data token looks like a GSI word (`11....+…` or `*11....+…`).
pub fn looks_like_gsi(text: &str) -> bool {
    let Some(first) = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .and_then(|l| l.split_whitespace().next())
    else {
        return false;
    };
    let w = first.strip_prefix('*').unwrap_or(first).as_bytes();
    w.len() >= 15 && w[0].is_ascii_digit() && w[1].is_ascii_digit() && matches!(w[6], b'+' | b'-')
}

struct Word<'a> {
    index: u8,
    units: u8,
    negative: bool,
    data: &'a str,
}

fn split_word(word: &str) -> Result<Word<'_>, Message> {
    let b = word.as_bytes();
    if b.len() < 7 || !word.is_ascii() {
        return Err(message!(
            "gsi_word_short",
            "'{word}' is too short or not ASCII",
            word
        ));
    }
    if !b[0].is_ascii_digit() || !b[1].is_ascii_digit() {
        return Err(message!(
            "gsi_word_index",
            "'{word}' does not start with a 2-digit word index",
            word
        ));
    }
    let negative = match b[6] {
        b'+' => false,
        b'-' => true,
        _ => {
            return Err(message!(
                "gsi_word_sign",
                "'{word}' has no sign at position 7",
                word
            ))
        }
    };
    let data = &word[7..];
    if data.len() != 8 && data.len() != 16 {
        return Err(message!(
            "gsi_word_length",
            "'{word}' has {count} data characters (8 or 16 expected): truncated?",
            word,
            count = data.len()
        ));
    }
    Ok(Word {
        index: (b[0] - b'0') * 10 + (b[1] - b'0'),
        units: b[5],
        negative,
        data,
    })
}

fn length_m(w: &Word) -> Result<f64, Message> {
    if !w.data.bytes().all(|c| c.is_ascii_digit()) {
        return Err(message!(
            "gsi_data_unreadable",
            "data '{data}' is not a number",
            data = w.data
        ));
    }
    let raw: f64 = w.data.parse::<u64>().map_err(|_| {
        message!(
            "gsi_data_unreadable",
            "data '{data}' is not a number",
            data = w.data
        )
    })? as f64;
    let m = match w.units {
        b'0' => raw / 1e3,
        b'1' => raw / 1e3 * FOOT_M,
        b'6' => raw / 1e4,
        b'7' => raw / 1e4 * FOOT_M,
        b'8' => raw / 1e5,
        other => {
            return Err(message!(
                "gsi_units_code",
                "units code '{code}' is not a length unit (0, 1, 6, 7 or 8)",
                code = other as char
            ))
        }
    };
    Ok(if w.negative { -m } else { m })
}

/// Parses GSI text into points; problems name line and word (1-based within the line).
pub fn parse_gsi(text: &str, problems: &mut Vec<Problem>) -> Vec<GsiPoint> {
    let mut points: Vec<GsiPoint> = Vec::new();
    for (i, raw_line) in text.lines().enumerate() {
        let line = i + 1;
        let t = raw_line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        for (k, token) in t.split_whitespace().enumerate() {
            let token = token.strip_prefix('*').unwrap_or(token);
            let field = format!("word {}", k + 1);
            let w = match split_word(token) {
                Ok(w) => w,
                Err(m) => {
                    crate::problem::push_bounded(
                        problems,
                        Problem::at_line(Input::Points, line, m).field(field),
                    );
                    continue;
                }
            };
            match w.index {
                11 => {
                    let id = w.data.trim_start_matches('0');
                    let id = if id.is_empty() { "0" } else { id };
                    points.push(GsiPoint {
                        line,
                        id: id.to_string(),
                        enh: [None; 3],
                        polar: false,
                    });
                }
                81..=83 => {
                    let slot = (w.index - 81) as usize;
                    match (length_m(&w), points.last_mut()) {
                        (Ok(v), Some(p)) => p.enh[slot] = Some(v),
                        (Ok(_), None) => crate::problem::push_bounded(
                            problems,
                            Problem::at_line(
                                Input::Points,
                                line,
                                message!(
                                    "gsi_coordinate_before_id",
                                    "coordinate before any point id (word 11)"
                                ),
                            )
                            .field(field),
                        ),
                        (Err(m), _) => crate::problem::push_bounded(
                            problems,
                            Problem::at_line(Input::Points, line, m).field(field),
                        ),
                    }
                }
                21 | 22 | 31 => {
                    if let Some(p) = points.last_mut() {
                        p.polar = true;
                    }
                }
                _ => {}
            }
        }
    }
    points
}
