//! The words of Leica's GSI (Geo Serial Interface), shared by the GSI-8/16 file reader
//! (`crate::points::gsi`) and the live GSI Online protocol (`crate::instrument::gsi_online`).
//!
//! A block is a run of words separated by blanks; GSI-16 blocks start with `*`. A word
//! is a 3-character word index (WI: two digits and a `.` for the 2-digit indices, three
//! digits for the 3-digit ones such as a level's 330; WI 11 and 41 carry a block number
//! in characters 3–6 instead), 3 information characters (the last, the word's 6th
//! character, is the units code), a sign and 8 (GSI-8) or 16 (GSI-16) data characters.
//! Length units codes: 0 m (3 decimals), 1 ft (3), 6 m (4), 7 ft (4), 8 m (5); angle units
//! codes: 2 gon (5 decimals), 3 decimal degrees (5), 4 sexagesimal degrees `DDDMMSSs`
//! (tenths of a second), 5 mil of 6400 (4).
//!
//! A point with Hz, V and a slope distance has coordinates in the instrument's own frame
//! ([`GsiPolar::local_enh`]): `E = D·sin V·sin Hz`, `N = D·sin V·cos Hz`,
//! `H = D·cos V + instrument height − reflector height`. The instrument is levelled, so
//! its vertical is the plumb line: roll and pitch from these coordinates are those from
//! grid coordinates, whatever the station's position and orientation; only azimuths are
//! relative to the instrument's Hz zero.

use crate::message;
use crate::message::Message;
use crate::text::units::FOOT_M;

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

pub struct Word<'a> {
    /// The word index: 2-digit ones (11, 21, 81, …) as they are, 3-digit ones (330, …)
    /// as 3 digits, so a `811…` word is never read as 81.
    pub index: u16,
    pub units: u8,
    pub negative: bool,
    pub data: &'a str,
}

pub fn split_word(word: &str) -> Result<Word<'_>, Message> {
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

pub fn length_m(w: &Word) -> Result<f64, Message> {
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
pub fn angle_rad(w: &Word) -> Result<f64, Message> {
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
