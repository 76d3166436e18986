//! Leica GSI-8 and GSI-16 coordinate exports.
//!
//! A block is a run of words separated by blanks; GSI-16 blocks start with `*`. A word
//! is a 3-character word index (WI: two digits and a `.` for the 2-digit indices, three
//! digits for the 3-digit ones such as a level's 330; WI 11 and 41 carry a block number
//! in characters 3–6 instead), 3 information characters (the last, the word's 6th
//! character, is the units code), a sign and 8 (GSI-8) or 16 (GSI-16) data characters.
//! Read here: WI 11 point id (starts a new point, so several blocks may share a line),
//! WI 81/82/83 target easting/northing/height, and the polar observation: WI 21 Hz
//! (horizontal direction, clockwise), 22 V (zenith angle), 31 slope distance, 87 reflector
//! height, 88 instrument height. Length units codes: 0 m (3 decimals), 1 ft (3), 6 m (4),
//! 7 ft (4), 8 m (5); angle units codes: 2 gon (5 decimals), 3 decimal degrees (5), 4
//! sexagesimal degrees `DDDMMSSs` (tenths of a second), 5 mil of 6400 (4). Other words are
//! skipped; malformed words are reported with line and word number. GSI-8 cannot hold
//! coordinates over 99999.999 (they are cut by the instrument): use GSI-16 for grid
//! coordinates.
//!
//! A point with Hz, V and a slope distance has coordinates in the instrument's own frame
//! ([`GsiPolar::local_enh`]): `E = D·sin V·sin Hz`, `N = D·sin V·cos Hz`,
//! `H = D·cos V + instrument height − reflector height`. The instrument is levelled, so
//! its vertical is the plumb line: roll and pitch from these coordinates are those from
//! grid coordinates, whatever the station's position and orientation; only azimuths are
//! relative to the instrument's Hz zero.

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
    /// The polar words the point carries (21 Hz, 22 V, 31 slope distance, 87, 88).
    pub polar: GsiPolar,
}

/// A point's polar observation, as far as its words give it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GsiPolar {
    /// Horizontal direction Hz, radians (clockwise).
    pub hz_rad: Option<f64>,
    /// Zenith angle V, radians.
    pub v_rad: Option<f64>,
    /// Slope distance, metres.
    pub slope_m: Option<f64>,
    /// Reflector height (87), metres.
    pub reflector_m: Option<f64>,
    /// Instrument height (88), metres.
    pub instrument_m: Option<f64>,
}

impl GsiPolar {
    /// Whether any polar word was read.
    pub fn any(&self) -> bool {
        self.hz_rad.is_some() || self.v_rad.is_some() || self.slope_m.is_some()
    }

    /// `[E, N, H]` in the instrument's frame (metres), when Hz, V and the slope distance
    /// are all there; the heights count as 0 when absent.
    pub fn local_enh(&self) -> Option<[f64; 3]> {
        let (hz, v, d) = (self.hz_rad?, self.v_rad?, self.slope_m?);
        let horizontal = d * v.sin();
        Some([
            horizontal * hz.sin(),
            horizontal * hz.cos(),
            d * v.cos() + self.instrument_m.unwrap_or(0.0) - self.reflector_m.unwrap_or(0.0),
        ])
    }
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
    /// The word index: 2-digit ones (11, 21, 81, …) as they are, 3-digit ones (330, …)
    /// as 3 digits, so a `811…` word is never read as 81.
    index: u16,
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
            "'{word}' does not start with a word index (2 or 3 digits)",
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
    let two = u16::from(b[0] - b'0') * 10 + u16::from(b[1] - b'0');
    // The third character: a digit makes a 3-digit index, except for WI 11 (point id)
    // and 41 (code block), whose characters 3–6 are the block number.
    let index = if b[2].is_ascii_digit() && !matches!(two, 11 | 41) {
        two * 10 + u16::from(b[2] - b'0')
    } else {
        two
    };
    Ok(Word {
        index,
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

/// The angle of an angle word, radians.
fn angle_rad(w: &Word) -> Result<f64, Message> {
    let unreadable = || {
        message!(
            "gsi_data_unreadable",
            "data '{data}' is not a number",
            data = w.data
        )
    };
    if !w.data.bytes().all(|c| c.is_ascii_digit()) {
        return Err(unreadable());
    }
    let n = w.data.parse::<u64>().map_err(|_| unreadable())?;
    let deg = match w.units {
        b'2' => n as f64 / 1e5 * 0.9,
        b'3' => n as f64 / 1e5,
        b'4' => {
            let (tenths, ss, mm, ddd) = (n % 10, (n / 10) % 100, (n / 1000) % 100, n / 100_000);
            if ss >= 60 || mm >= 60 {
                return Err(message!(
                    "gsi_sexagesimal",
                    "data '{data}' is not an angle DDDMMSSs (minutes and seconds under 60)",
                    data = w.data
                ));
            }
            ddd as f64 + mm as f64 / 60.0 + (ss as f64 + tenths as f64 / 10.0) / 3600.0
        }
        b'5' => n as f64 / 1e4 * 360.0 / 6400.0,
        other => {
            return Err(message!(
                "gsi_angle_units",
                "units code '{code}' is not an angle unit (2 gon, 3 degrees, 4 sexagesimal, 5 mil)",
                code = other as char
            ))
        }
    };
    Ok(if w.negative { -deg } else { deg }.to_radians())
}

/// What a GSI Online warning or error code means, where Leica's *GSI Online for Leica TPS
/// and DNA* (TPS300/700 section, "Warnings and Errors") gives it; `None` for another.
pub fn online_code_meaning(reply: &str) -> Option<&'static str> {
    Some(match reply.trim() {
        "@W100" => "instrument busy (a measurement is still running)",
        "@W127" => "invalid command (not recognised by the instrument)",
        "@E139" => "EDM error: no prism found, or its signal too weak or too strong",
        "@E158" => "compensator error: the instrument is tilted beyond its compensator's range",
        _ => return None,
    })
}

/// The polar observation of one GSI Online reply: the words of a measurement request
/// (`GET/M/WI21/WI22/WI31`) without a point id. A reply starting with `@` is the
/// instrument's error or warning code, said as it came; a word that does not read, or no
/// polar word at all, is said too.
pub fn online_reply(line: &str) -> Result<GsiPolar, Message> {
    let line = line.trim();
    if line.starts_with('@') {
        let reply = line.chars().take(20).collect::<String>();
        return Err(match online_code_meaning(&reply) {
            Some(meaning) => message!(
                "gsi_online_code_meaning",
                "the instrument answered '{reply}': {meaning} (GSI Online): nothing measured",
                reply,
                meaning
            ),
            None => message!(
                "gsi_online_code",
                "the instrument answered '{reply}' (a GSI Online error or warning code): nothing measured",
                reply
            ),
        });
    }
    let mut polar = GsiPolar::default();
    for token in line.split_whitespace() {
        let token = token.strip_prefix('*').unwrap_or(token);
        let w = split_word(token)?;
        match w.index {
            21 => polar.hz_rad = Some(angle_rad(&w)?),
            22 => polar.v_rad = Some(angle_rad(&w)?),
            31 => polar.slope_m = Some(length_m(&w)?),
            87 => polar.reflector_m = Some(length_m(&w)?),
            88 => polar.instrument_m = Some(length_m(&w)?),
            _ => {}
        }
    }
    if polar.any() {
        Ok(polar)
    } else {
        Err(message!(
            "gsi_online_empty",
            "the reply holds no Hz, V or distance (words 21, 22, 31): '{reply}'",
            reply = line.chars().take(60).collect::<String>()
        ))
    }
}

/// A GSI Online reply as the page gets it (`gsiOnlineReply`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OnlineReport {
    /// Hz, V (radians), slope distance, reflector and instrument heights (metres), each
    /// `null` when the reply does not hold it.
    pub hz_rad: Option<f64>,
    pub v_rad: Option<f64>,
    pub slope_m: Option<f64>,
    pub reflector_m: Option<f64>,
    pub instrument_m: Option<f64>,
    /// The point in the instrument's frame, when Hz, V and the distance are all there.
    pub local_enh: Option<[f64; 3]>,
    /// Why nothing (or not everything) was measured; `null` for a complete observation.
    pub message: Option<Message>,
}

/// [`online_reply`] for the page: never an error, the reason in `message`.
pub fn report_online(line: &str) -> OnlineReport {
    match online_reply(line) {
        Ok(p) => OnlineReport {
            hz_rad: p.hz_rad,
            v_rad: p.v_rad,
            slope_m: p.slope_m,
            reflector_m: p.reflector_m,
            instrument_m: p.instrument_m,
            local_enh: p.local_enh(),
            message: p.local_enh().is_none().then(|| {
                message!(
                    "gsi_online_incomplete",
                    "the reply lacks Hz, V or the slope distance (words 21, 22, 31): the measurement is incomplete"
                )
            }),
        },
        Err(m) => OnlineReport {
            hz_rad: None,
            v_rad: None,
            slope_m: None,
            reflector_m: None,
            instrument_m: None,
            local_enh: None,
            message: Some(m),
        },
    }
}

/// The text of word `index` in a GSI Online reply (`13....+00TCR305` → `TCR305`, the
/// instrument type of `GET/I/WI13`; `12....+00640054` → `640054`, its serial number of
/// `GET/I/WI12`), the leading zeros of the data removed; `None` when the reply does not
/// hold that word.
pub fn online_text(line: &str, index: u16) -> Option<String> {
    line.split_whitespace()
        .map(|t| t.strip_prefix('*').unwrap_or(t))
        .filter_map(|t| split_word(t).ok())
        .find(|w| w.index == index)
        .map(|w| w.data.trim_start_matches('0').to_string())
        .filter(|t| !t.is_empty())
}

/// A GSI Online request that measures and returns `words` (`GET/M/WI21/WI22/WI31`), with
/// its CR LF; `GET/I/…` returns the last values without measuring.
pub fn online_request(measure: bool, words: &[u8]) -> String {
    let list: Vec<String> = words.iter().map(|w| format!("WI{w}")).collect();
    format!(
        "GET/{}/{}\r\n",
        if measure { "M" } else { "I" },
        list.join("/")
    )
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

#[cfg(test)]
mod online_tests {
    use super::*;

    #[test]
    fn a_gsi_online_reply_is_a_polar_observation_or_a_reason() {
        assert_eq!(
            online_request(true, &[21, 22, 31]),
            "GET/M/WI21/WI22/WI31\r\n"
        );
        assert_eq!(online_request(false, &[21]), "GET/I/WI21\r\n");
        // GSI-8 words: Hz 100 gon, V 95 gon (units 2, 5 decimals), 25.123 m (units 0).
        let p = online_reply("21.322+10000000 22.322+09500000 31..00+00025123 ").unwrap();
        assert!((p.hz_rad.unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((p.v_rad.unwrap() - (95.0f64 * 0.9).to_radians()).abs() < 1e-12);
        assert_eq!(p.slope_m, Some(25.123));
        assert_eq!(online_reply("@W427").unwrap_err().code, "gsi_online_code");
        let e = online_reply("@E139").unwrap_err();
        assert_eq!(e.code, "gsi_online_code_meaning");
        assert!(e.message.contains("EDM error"), "{}", e.message);
        assert_eq!(
            online_reply("11....+00000001").unwrap_err().code,
            "gsi_online_empty"
        );
        assert!(online_reply("21.3x2+1").is_err());
    }
}
