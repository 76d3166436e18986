//! A GeoCOM reply as the page gets it (`geocomReply`): its outcome, its message and the
//! values its procedure returns, read by [`super::geocom`].

use super::geocom::{
    coordinate, meaning, parse_reply, reply_message, rpc, simple_measurement, Outcome,
};
use crate::message::Message;

/// A reply as the page gets it (`geocomReply`): what it means and what it holds.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ReplyReport {
    /// `"ok"`, `"warning"` (values with a reservation), `"retry"` or `"failed"`.
    pub outcome: &'static str,
    pub return_code: Option<u32>,
    /// The return code's name (`GRC_TMC_ANGLE_OK`), empty when unknown.
    pub name: &'static str,
    /// Why the reply is not plainly good; `null` when it is.
    pub message: Option<Message>,
    /// The values as written.
    pub values: Vec<String>,
    /// `TMC_GetSimpleMea`: Hz, V (radians), slope distance (m), and the point in the
    /// instrument's frame (`[E, N, H]`, the heights 0).
    pub simple: Option<SimpleReport>,
    /// `TMC_GetCoordinate`: `[E, N, H]`, metres.
    pub coordinate: Option<[f64; 3]>,
}

/// A polar measurement and its instrument-frame point.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct SimpleReport {
    pub hz_rad: f64,
    pub v_rad: f64,
    pub slope_m: f64,
    pub local_enh: [f64; 3],
}

/// Reads a reply to `procedure` for the page: never an exception, a malformed line is a
/// failed reply with its message.
pub fn report_reply(line: &str, procedure: u16) -> ReplyReport {
    let r = match parse_reply(line) {
        Ok(r) => r,
        Err(m) => {
            return ReplyReport {
                outcome: "failed",
                return_code: None,
                name: "",
                message: Some(m),
                values: Vec::new(),
                simple: None,
                coordinate: None,
            }
        }
    };
    let (name, _, outcome) = meaning(r.return_code);
    let mut out = ReplyReport {
        outcome: match (r.com_code, outcome) {
            (0, Outcome::Ok) => "ok",
            (0, Outcome::Warning) => "warning",
            (0, Outcome::Retry) | (3077, _) => "retry",
            _ => "failed",
        },
        return_code: Some(r.return_code),
        name,
        message: reply_message(procedure, &r),
        values: r.values.clone(),
        simple: None,
        coordinate: None,
    };
    let taken = match procedure {
        rpc::GET_SIMPLE_MEA => simple_measurement(&r).map(|s| {
            let polar = crate::text::gsi_word::GsiPolar {
                hz_rad: Some(s.hz_rad),
                v_rad: Some(s.v_rad),
                slope_m: Some(s.slope_m),
                ..Default::default()
            };
            out.simple = polar.local_enh().map(|local_enh| SimpleReport {
                hz_rad: s.hz_rad,
                v_rad: s.v_rad,
                slope_m: s.slope_m,
                local_enh,
            });
        }),
        rpc::GET_COORDINATE => coordinate(&r).map(|c| out.coordinate = Some(c)),
        _ => Ok(()),
    };
    if let Err(m) = taken {
        // Values the procedure needs and the reply does not give: not usable.
        if out.outcome == "ok" || out.outcome == "warning" {
            out.outcome = "failed";
        }
        out.message = Some(m);
    }
    out
}
