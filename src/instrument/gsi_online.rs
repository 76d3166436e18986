//! Leica GSI Online, the older instruments' serial protocol: a request `GET/M/WI21/WI22/WI31`
//! (measure, then return the words listed; `GET/I/…` without measuring) answered by one
//! GSI block, or an `@…` warning or error code. The words are read by
//! [`crate::text::gsi_word`], as in a GSI file.

use crate::message;
use crate::message::Message;
use crate::text::gsi_word::{angle_rad, length_m, split_word, GsiPolar};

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
