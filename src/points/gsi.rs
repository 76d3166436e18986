//! Leica GSI-8 and GSI-16 coordinate exports (the words themselves:
//! [`crate::text::gsi_word`]).
//!
//! Read here: WI 11 point id (starts a new point, so several blocks may share a line),
//! WI 81/82/83 target easting/northing/height, and the polar observation: WI 21 Hz
//! (horizontal direction, clockwise), 22 V (zenith angle), 31 slope distance, 87 reflector
//! height, 88 instrument height, each by its word's units code. Other words are skipped;
//! malformed words are reported with line and word number. GSI-8 cannot hold coordinates
//! over 99999.999 (they are cut by the instrument): use GSI-16 for grid coordinates. A
//! point with only polar words has coordinates in the instrument's frame
//! ([`GsiPolar::local_enh`]).

use crate::message;
use crate::problem::Input;
use crate::problem::Problem;
use crate::text::gsi_word::{angle_rad, length_m, split_word, GsiPolar};

/// One point read from GSI.
#[derive(Debug, Clone, PartialEq)]
pub struct GsiPoint {
    pub line: usize,
    pub id: String,
    /// `[E, N, H]` metres; `None` where the word was missing.
    pub enh: [Option<f64>; 3],
    /// The polar words the point carries (21 Hz, 22 V, 31 slope distance, 87, 88).
    pub polar: GsiPolar,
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
                        polar: GsiPolar::default(),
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
                21 | 22 | 31 | 87 | 88 => {
                    let value = if w.index <= 22 {
                        angle_rad(&w)
                    } else {
                        length_m(&w)
                    };
                    match (value, points.last_mut()) {
                        (Ok(v), Some(p)) => {
                            let slot = match w.index {
                                21 => &mut p.polar.hz_rad,
                                22 => &mut p.polar.v_rad,
                                31 => &mut p.polar.slope_m,
                                87 => &mut p.polar.reflector_m,
                                _ => &mut p.polar.instrument_m,
                            };
                            *slot = Some(v);
                        }
                        // Words before any point id belong to no point (a station block).
                        (Ok(_), None) => {}
                        (Err(m), _) => crate::problem::push_bounded(
                            problems,
                            Problem::at_line(Input::Points, line, m).field(field),
                        ),
                    }
                }
                _ => {}
            }
        }
    }
    points
}
