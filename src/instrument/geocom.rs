//! Leica GeoCOM, ASCII protocol (TPS1100/1200, TS/TM/MS series). A request is
//! `%R1Q,<procedure>:<parameters>` and a line end; the reply `%R1P,<COM code>,<transaction
//! id>:<return code>[,<values>]`. The procedures used: 0 `COM_NullProc` (link check),
//! 2008 `TMC_DoMeasure` (`command, inclination mode`), 2108 `TMC_GetSimpleMea` (`wait
//! ms, inclination mode` → Hz, V in radians, slope distance in metres), 2082
//! `TMC_GetCoordinate` (`wait ms, inclination mode` → E, N, H, …), 9027
//! `AUT_MakePositioning` (`Hz, V, position mode, ATR mode, 0`) and 9037 `AUT_FineAdjust`
//! (`search Hz, search V, 0`); at Connect 18005 `AUS_SetUserAtrState` (`1`: ATR on),
//! 5004 `CSV_GetInstrumentName` (→ `"TS16"`) and 5003 `CSV_GetInstrumentNo` (→ the serial
//! number). Return codes and their meanings as the GeoCOM reference manual lists them
//! (cross-checked with GeoComPy's `src/geocompy/geo/gctypes.py`, class `GeoComCode`, and
//! DMPACK's `dm_geocom_error`): each reply is classified as usable, usable with a
//! warning, worth a retry, or a failure that leaves the measurement incomplete — never
//! filled with older values.
//!
//! Transaction ids are 16-bit signed on the instrument: they are kept within 0…32767, and
//! a reply echoing an id as its negative 16-bit twin (−32768 for 32768) is the same id.

use crate::message;
use crate::message::Message;

/// The GeoCOM procedures the calibration run uses.
pub mod rpc {
    pub const NULL_PROC: u16 = 0;
    pub const DO_MEASURE: u16 = 2008;
    pub const GET_COORDINATE: u16 = 2082;
    pub const GET_SIMPLE_MEA: u16 = 2108;
    pub const MAKE_POSITIONING: u16 = 9027;
    pub const FINE_ADJUST: u16 = 9037;
    pub const GET_INSTRUMENT_NO: u16 = 5003;
    pub const GET_INSTRUMENT_NAME: u16 = 5004;
    pub const SET_USER_ATR_STATE: u16 = 18005;
}

/// The largest transaction id: the instrument keeps ids in a signed 16-bit number.
pub const MAX_TRANSACTION: u32 = 32_767;

/// The id after `last` (1 after 0, 0 after 32767).
pub fn next_transaction(last: u32) -> u32 {
    (last % (MAX_TRANSACTION + 1) + 1) % (MAX_TRANSACTION + 1)
}

/// A request line (with its CR LF): `%R1Q,2108:5000,1`.
pub fn request(procedure: u16, parameters: &[&str]) -> String {
    format!("%R1Q,{procedure}:{}\r\n", parameters.join(","))
}

/// A reply as read: the communication code, the transaction id (when sent), the
/// procedure's return code and its values as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Reply {
    pub com_code: u32,
    pub transaction: Option<u32>,
    pub return_code: u32,
    pub values: Vec<String>,
}

/// Reads one reply line; `Err` says what is wrong with it.
pub fn parse_reply(line: &str) -> Result<Reply, Message> {
    let line = line.trim();
    let bad = || {
        message!(
            "geocom_reply_malformed",
            "'{reply}' is not a GeoCOM reply (%R1P,<code>,<id>:<return code>,…)",
            reply = line.chars().take(60).collect::<String>()
        )
    };
    let body = line.strip_prefix("%R1P,").ok_or_else(bad)?;
    let (head, tail) = body.split_once(':').ok_or_else(bad)?;
    let mut head = head.split(',');
    let com_code = head
        .next()
        .and_then(|v| v.trim().parse().ok())
        .ok_or_else(bad)?;
    // An id as written (−32768 is how a 16-bit instrument echoes 32768), kept as 0…65535.
    let transaction = match head.next() {
        Some(v) => {
            let id: i32 = v.trim().parse().map_err(|_| bad())?;
            if !(-32_768..=65_535).contains(&id) {
                return Err(bad());
            }
            Some(id.rem_euclid(65_536).unsigned_abs())
        }
        None => None,
    };
    let mut fields = tail.split(',');
    let return_code = fields
        .next()
        .and_then(|v| v.trim().parse().ok())
        .ok_or_else(bad)?;
    Ok(Reply {
        com_code,
        transaction,
        return_code,
        values: fields.map(|v| v.trim().to_string()).collect(),
    })
}

/// What a reply means for the measurement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The values are good.
    Ok,
    /// The values are there but with a reservation (said).
    Warning,
    /// Nothing measured now; the same request may succeed when repeated.
    Retry,
    /// Nothing usable: the measurement stays incomplete.
    Failed,
}

/// The return code's name, meaning and outcome (for a request that needs a distance:
/// "only the angles are valid" is then a failure).
pub fn meaning(code: u32) -> (&'static str, &'static str, Outcome) {
    use Outcome::*;
    match code {
        0 => ("GRC_OK", "completed", Ok),
        2 => ("GRC_IVPARAM", "invalid parameter", Failed),
        5 => (
            "GRC_NOT_IMPL",
            "not implemented on this instrument (no ATR or motorisation, or an older firmware)",
            Failed,
        ),
        6 => ("GRC_TIME_OUT", "the procedure timed out", Retry),
        13 => (
            "GRC_SYSBUSY",
            "the instrument is busy with another task",
            Retry,
        ),
        22 => (
            "GRC_INSTRUMENT_TILT",
            "the instrument is tilted out of its compensator's range: level it",
            Failed,
        ),
        26 => ("GRC_NOTOK", "the procedure did not complete", Failed),
        27 => (
            "GRC_NA",
            "not available on this instrument (its firmware or licence does not offer it)",
            Failed,
        ),
        772 => (
            "GRC_EDM_SIGN_LOW_ERR",
            "the returned signal is too weak (prism too far, or the beam obstructed)",
            Retry,
        ),
        775 => (
            "GRC_EDM_TIMEOUT",
            "the distance measurement timed out (signal too weak, beam interrupted)",
            Retry,
        ),
        1283 => (
            "GRC_TMC_NO_FULL_CORRECTION",
            "measured without full correction (the compensator or the corrections were off)",
            Warning,
        ),
        1284 => (
            "GRC_TMC_ACCURACY_GUARANTEE",
            "measured, but the accuracy cannot be guaranteed",
            Warning,
        ),
        1285 => (
            "GRC_TMC_ANGLE_OK",
            "only the angles are valid: no distance was measured",
            Failed,
        ),
        1288 => (
            "GRC_TMC_ANGLE_NOT_FULL_CORR",
            "only the angles are valid, without full correction: no distance",
            Failed,
        ),
        1289 => (
            "GRC_TMC_ANGLE_NO_ACC_GUARANTY",
            "only the angles are valid, accuracy not guaranteed: no distance",
            Failed,
        ),
        1290 => ("GRC_TMC_ANGLE_ERROR", "no angle measurement", Failed),
        1291 => (
            "GRC_TMC_DIST_PPM",
            "wrong ppm or mm setting on the EDM",
            Failed,
        ),
        1292 => (
            "GRC_TMC_DIST_ERROR",
            "no distance measured (no prism aimed at)",
            Failed,
        ),
        1293 => (
            "GRC_TMC_BUSY",
            "the measurement system is busy: nothing measured",
            Retry,
        ),
        1294 => ("GRC_TMC_SIGNAL_ERROR", "no signal on the EDM", Failed),
        3077 => (
            "GRC_COM_TIMEDOUT",
            "the request timed out on the line",
            Retry,
        ),
        3081 => (
            "GRC_COM_PROC_UNAVAIL",
            "the instrument does not know this procedure",
            Failed,
        ),
        8704 => (
            "GRC_AUT_TIMEOUT",
            "the position was not reached in time",
            Retry,
        ),
        8707 => ("GRC_AUT_MOTOR_ERROR", "motorisation error", Failed),
        8708 => (
            "GRC_AUT_INCACC",
            "the position was not exactly reached",
            Warning,
        ),
        8709 => (
            "GRC_AUT_DEV_ERROR",
            "the ATR's deviation measurement failed: positioning again",
            Retry,
        ),
        8710 => ("GRC_AUT_NO_TARGET", "no prism found (ATR)", Failed),
        8711 => (
            "GRC_AUT_MULTIPLE_TARGETS",
            "several prisms in view (ATR)",
            Failed,
        ),
        8712 => (
            "GRC_AUT_BAD_ENVIRONMENT",
            "bad conditions for the target search",
            Retry,
        ),
        8714 => (
            "GRC_AUT_NOT_ENABLED",
            "target acquisition (ATR) is not enabled",
            Failed,
        ),
        8716 => (
            "GRC_AUT_ACCURACY",
            "the target position was not exactly reached: positioning again",
            Retry,
        ),
        _ => ("", "", Failed),
    }
}

/// A return code this page does not know: nothing is taken from its reply.
fn unknown(procedure: u16, code: u32) -> Message {
    message!(
        "geocom_return_unknown",
        "procedure {procedure}: return code {code}, not one this page knows: nothing is taken from the reply",
        procedure,
        code
    )
}

/// The message for a reply that is not plainly good (`None` for `GRC_OK`).
pub fn reply_message(procedure: u16, r: &Reply) -> Option<Message> {
    if r.com_code != 0 {
        return Some(message!(
            "geocom_com_error",
            "procedure {procedure}: the line reported communication error {code}",
            procedure,
            code = r.com_code
        ));
    }
    let (name, text, outcome) = meaning(r.return_code);
    match outcome {
        Outcome::Ok => None,
        _ if name.is_empty() => Some(unknown(procedure, r.return_code)),
        _ => Some(message!(
            "geocom_return",
            "procedure {procedure}: {name} ({code}): {text}",
            procedure,
            name,
            code = r.return_code,
            text
        )),
    }
}

/// A polar measurement: Hz, V (radians), slope distance (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Simple {
    pub hz_rad: f64,
    pub v_rad: f64,
    pub slope_m: f64,
}

fn numbers<const N: usize>(procedure: u16, r: &Reply) -> Result<[f64; N], Message> {
    let first: Vec<&str> = r.values.iter().take(N).map(String::as_str).collect();
    let v: Vec<f64> = first
        .iter()
        .filter_map(|s| s.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    v.try_into().map_err(|v: Vec<f64>| {
        message!(
            "geocom_values",
            "procedure {procedure}: the reply's first values '{values}' hold {count} finite number(s), {wanted} expected",
            procedure,
            values = first.join(",").chars().take(80).collect::<String>(),
            count = v.len(),
            wanted = N
        )
    })
}

/// The values of a `TMC_GetSimpleMea` reply, when usable (good, or good with a warning).
pub fn simple_measurement(r: &Reply) -> Result<Simple, Message> {
    usable(rpc::GET_SIMPLE_MEA, r)?;
    let [hz_rad, v_rad, slope_m] = numbers::<3>(rpc::GET_SIMPLE_MEA, r)?;
    Ok(Simple {
        hz_rad,
        v_rad,
        slope_m,
    })
}

/// The E, N, H of a `TMC_GetCoordinate` reply, when usable.
pub fn coordinate(r: &Reply) -> Result<[f64; 3], Message> {
    usable(rpc::GET_COORDINATE, r)?;
    numbers::<3>(rpc::GET_COORDINATE, r)
}

fn usable(procedure: u16, r: &Reply) -> Result<(), Message> {
    match (r.com_code, meaning(r.return_code).2) {
        (0, Outcome::Ok | Outcome::Warning) => Ok(()),
        _ => Err(reply_message(procedure, r).unwrap_or_else(|| unknown(procedure, r.return_code))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_and_replies_as_the_reference_writes_them() {
        assert_eq!(
            request(rpc::GET_SIMPLE_MEA, &["5000", "1"]),
            "%R1Q,2108:5000,1\r\n"
        );
        assert_eq!(request(rpc::NULL_PROC, &[]), "%R1Q,0:\r\n");
        let r = parse_reply("%R1P,0,0:0,0.7123456789,1.5432109876,25.01234\r\n").unwrap();
        assert_eq!((r.com_code, r.transaction, r.return_code), (0, Some(0), 0));
        let s = simple_measurement(&r).unwrap();
        assert_eq!(
            (s.hz_rad, s.v_rad, s.slope_m),
            (0.7123456789, 1.5432109876, 25.01234)
        );
        // A warning keeps the values and says why.
        let w = parse_reply("%R1P,0,0:1284,0.1,1.6,12.5").unwrap();
        assert!(simple_measurement(&w).is_ok());
        assert_eq!(reply_message(2108, &w).unwrap().code, "geocom_return");
        // Only the angles: no distance, the measurement is incomplete, named.
        let a = parse_reply("%R1P,0,0:1285,0.1,1.6,0").unwrap();
        let e = simple_measurement(&a).unwrap_err();
        assert!(
            e.message.contains("GRC_TMC_ANGLE_OK (1285)"),
            "{}",
            e.message
        );
        // No prism found, busy (retry), an unknown code, a communication error.
        assert_eq!(meaning(8710).2, Outcome::Failed);
        assert_eq!(meaning(1293).2, Outcome::Retry);
        let u = parse_reply("%R1P,0,0:4242").unwrap();
        assert_eq!(coordinate(&u).unwrap_err().code, "geocom_return_unknown");
        let c = parse_reply("%R1P,3077,0:0,1,2,3").unwrap();
        assert_eq!(coordinate(&c).unwrap_err().code, "geocom_com_error");
        // Missing or unreadable values, and lines that are not replies.
        let short = parse_reply("%R1P,0,0:0,1.0").unwrap();
        assert_eq!(
            simple_measurement(&short).unwrap_err().code,
            "geocom_values"
        );
        for bad in [
            "",
            "%R1Q,2108:5000,1",
            "%R1P,0,0",
            "%R1P,x,0:0",
            "%R1P,0,0:zz",
        ] {
            assert_eq!(
                parse_reply(bad).unwrap_err().code,
                "geocom_reply_malformed",
                "{bad}"
            );
        }
    }
}
