//! One prism measured by a total station over its serial line, as a calibration run does
//! it: a small state machine ([`PrismStep`]) that says which request line to send, reads
//! each reply (or the lack of one) and ends with the prism's point in the instrument's
//! frame, or with the reason it was not measured. The page only moves the bytes; what the
//! replies mean is decided here, so the same sequence runs in native tests.
//!
//! GeoCOM: with a stored direction, `AUT_MakePositioning` turns the telescope there; with
//! ATR, `AUT_FineAdjust` centres the prism; then `TMC_DoMeasure` measures the distance
//! and `TMC_GetSimpleMea` returns Hz, V and the slope distance. Each request carries a
//! transaction id, so a late reply to an earlier attempt is recognised and ignored. GSI
//! Online: `GET/M/WI21/WI22/WI31` measures and returns the three words in one block.
//!
//! A reply worth repeating (busy, weak signal, timeout) is retried up to `max_attempts`
//! times; a failure leaves the prism unmeasured with its message. A prism is never given
//! values older than its own measurement.

use super::geocom::{
    coordinate, meaning, next_transaction, parse_reply, reply_message, rpc, simple_measurement,
    Outcome, MAX_TRANSACTION,
};
use super::gsi_online::{online_reply, online_request};
use super::reply_range::{check_point, check_polar};
use crate::message;
use crate::message::Message;
use crate::text::gsi_word::GsiPolar;

/// The total station's protocol.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum Protocol {
    Geocom,
    GsiOnline,
}

/// Where a prism's measurement stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum Stage {
    /// Turning to the stored direction (GeoCOM 9027).
    Position,
    /// Centring the prism with ATR (GeoCOM 9037).
    FineAdjust,
    /// Measuring the distance (GeoCOM 2008; GSI Online `GET/M`).
    Measure,
    /// Reading Hz, V and the slope distance (GeoCOM 2108).
    Get,
    /// Reading the coordinates the instrument computes (GeoCOM 2082), with `coordinates`.
    Coordinates,
    /// Measured: `point` holds it.
    Done,
    /// Not measured: the last message says why.
    Failed,
}

/// How the prism is measured: set once, at [`PrismStep::start`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PrismSettings {
    pub protocol: Protocol,
    /// The direction to turn to first, `[Hz, V]` in radians (a motorised instrument, a
    /// prism measured in an earlier pose); `null` when the user has aimed.
    #[serde(default)]
    pub aim_rad: Option<[f64; 2]>,
    /// Centre the prism with ATR before measuring (motorised instruments with ATR).
    #[serde(default)]
    pub atr: bool,
    /// GeoCOM: after Hz, V and the slope distance (2108), read the point's coordinates as
    /// the instrument computes them from its station setup (2082 `TMC_GetCoordinate`:
    /// grid E, N, H, azimuths in the grid) instead of the instrument's frame.
    #[serde(default)]
    pub coordinates: bool,
    /// Requests sent per stage before the prism is given up (1 to 10; default 3).
    #[serde(default = "default_attempts")]
    pub max_attempts: u32,
    /// The line end the instrument expects (`"\r\n"`, `"\r"` or `"\n"`).
    #[serde(default = "default_terminator")]
    pub terminator: String,
}

fn default_attempts() -> u32 {
    3
}

fn default_terminator() -> String {
    "\r\n".into()
}

/// ATR's search range around the stored direction, radians each way (0.5 gon): the
/// prisms of a tilted target move a few centimetres, a few hundredths of a gon at 20 m.
pub const SEARCH_RAD: f64 = 0.007_853_981_633_974_483;

/// One prism's measurement in progress: what to send and what was learnt.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PrismStep {
    pub settings: PrismSettings,
    pub stage: Stage,
    /// Requests sent for the current stage.
    pub attempts: u32,
    /// The transaction id of the GeoCOM request in flight (0 to 32767, then again 0).
    pub transaction: u32,
    /// The line to send now; `null` while waiting for the reply and once finished.
    pub send: Option<String>,
    /// The point `[E, N, H]`, metres, once measured: in the instrument's frame, or the
    /// instrument's coordinates with `coordinates`.
    pub point: Option<[f64; 3]>,
    /// Hz, V (radians) and the slope distance (metres), once measured: `[Hz, V]` is the
    /// direction to turn to for this prism in a later pose.
    pub polar: Option<[f64; 3]>,
    /// What the last reply (or its absence) made known: a warning kept with the values, a
    /// retry, the failure. Not read back: the caller keeps what it wants of it.
    #[serde(skip_deserializing, default)]
    pub said: Vec<Message>,
    /// True when the last reply was not for the request in flight (ignored).
    #[serde(default)]
    pub ignored: bool,
    /// GSI Online (whose replies carry no id): requests sent whose replies have not come
    /// (a timeout then a retry leaves one). Once the prism is finished, the caller reads
    /// and drops that many late lines before the next request, so a late reply never
    /// becomes the next prism.
    #[serde(default)]
    pub unanswered: u32,
    /// Once failed: what to do next (aim by hand or untick ATR, check the prism, level
    /// the instrument, check the link), as the failure implies.
    #[serde(skip_deserializing, default)]
    pub next_step: Option<Message>,
}

impl PrismStep {
    /// The first request for one prism; `transaction` is the id last used (its first
    /// request gets the next one).
    pub fn start(settings: PrismSettings, transaction: u32) -> PrismStep {
        let mut settings = settings;
        settings.max_attempts = settings.max_attempts.clamp(1, 10);
        if !matches!(settings.terminator.as_str(), "\r\n" | "\r" | "\n") {
            settings.terminator = default_terminator();
        }
        let stage = match settings.protocol {
            Protocol::GsiOnline => Stage::Measure,
            Protocol::Geocom if settings.aim_rad.is_some() => Stage::Position,
            Protocol::Geocom if settings.atr => Stage::FineAdjust,
            Protocol::Geocom => Stage::Measure,
        };
        let mut step = PrismStep {
            settings,
            stage,
            attempts: 0,
            transaction: transaction % (MAX_TRANSACTION + 1),
            send: None,
            point: None,
            polar: None,
            said: Vec::new(),
            ignored: false,
            unanswered: 0,
            next_step: None,
        };
        step.send_stage();
        step
    }

    /// Whether the prism is finished (measured or given up).
    pub fn finished(&self) -> bool {
        matches!(self.stage, Stage::Done | Stage::Failed)
    }

    /// Reads the reply to the request in flight; `None` when none came in time.
    pub fn reply(mut self, line: Option<&str>) -> PrismStep {
        self.send = None;
        self.ignored = false;
        self.said.clear();
        if self.finished() {
            self.ignored = true;
            return self;
        }
        match line {
            None => self.retry(message!(
                "run_no_reply",
                "the total station did not answer in time (attempt {attempt} of {attempts})",
                attempt = self.attempts,
                attempts = self.settings.max_attempts
            )),
            Some(line) => match self.settings.protocol {
                Protocol::Geocom => self.geocom(line),
                Protocol::GsiOnline => self.gsi_online(line),
            },
        }
        self
    }

    fn procedure(&self) -> u16 {
        match self.stage {
            Stage::Position => rpc::MAKE_POSITIONING,
            Stage::FineAdjust => rpc::FINE_ADJUST,
            Stage::Measure => rpc::DO_MEASURE,
            Stage::Coordinates => rpc::GET_COORDINATE,
            _ => rpc::GET_SIMPLE_MEA,
        }
    }

    /// Writes the current stage's request (a new transaction id for each).
    fn send_stage(&mut self) {
        self.attempts += 1;
        let end = &self.settings.terminator;
        self.send = Some(match self.settings.protocol {
            Protocol::GsiOnline => {
                self.unanswered = self.unanswered.saturating_add(1);
                let line = online_request(true, &[21, 22, 31]);
                format!("{}{end}", line.trim_end())
            }
            Protocol::Geocom => {
                self.transaction = next_transaction(self.transaction);
                let parameters = match self.stage {
                    Stage::Position => {
                        let [hz, v] = self.settings.aim_rad.unwrap_or([0.0, 0.0]);
                        // Normal positioning, ATR on when it is there, the one reserved 0.
                        format!("{hz:.9},{v:.9},0,{},0", u8::from(self.settings.atr))
                    }
                    Stage::FineAdjust => format!("{SEARCH_RAD:.9},{SEARCH_RAD:.9},0"),
                    // The default distance program, the inclination measured automatically.
                    Stage::Measure => "1,1".into(),
                    // Waits up to 5 s for the distance; the automatic inclination.
                    // Wait up to 5 s for the distance; the automatic inclination
                    // (2108 and 2082 alike).
                    _ => "5000,1".into(),
                };
                format!(
                    "%R1Q,{},{}:{parameters}{end}",
                    self.procedure(),
                    self.transaction
                )
            }
        });
    }

    /// The next stage, or done.
    fn advance(&mut self) {
        self.attempts = 0;
        self.stage = match self.stage {
            Stage::Position if self.settings.atr => Stage::FineAdjust,
            Stage::Position | Stage::FineAdjust => Stage::Measure,
            Stage::Measure if self.settings.protocol == Protocol::Geocom => Stage::Get,
            Stage::Get if self.settings.coordinates => Stage::Coordinates,
            _ => Stage::Done,
        };
        if !self.finished() {
            self.send_stage();
        }
    }

    fn fail(&mut self, m: Message) {
        self.next_step = next_step(&m, self.settings.atr);
        self.said.push(m);
        self.stage = Stage::Failed;
        self.send = None;
    }

    /// The same stage again, or given up after `max_attempts`.
    fn retry(&mut self, m: Message) {
        if self.attempts >= self.settings.max_attempts {
            self.fail(m);
            self.said.push(message!(
                "run_gave_up",
                "gave up after {attempts} attempts: the prism is not measured",
                attempts = self.attempts
            ));
        } else {
            self.said.push(m);
            self.send_stage();
        }
    }

    fn geocom(&mut self, line: &str) {
        let r = match parse_reply(line) {
            Ok(r) => r,
            Err(m) => {
                // Noise on the line (a half reply after a reconnection): the request is
                // still in flight, so wait for its own reply.
                self.ignored = true;
                self.said.push(m);
                return;
            }
        };
        if r.transaction.is_some_and(|id| id != self.transaction) {
            self.ignored = true;
            return;
        }
        let procedure = self.procedure();
        let outcome = match (r.com_code, meaning(r.return_code)) {
            (0, (_, _, o)) => o,
            (3077, _) => Outcome::Retry,
            _ => Outcome::Failed,
        };
        let said = reply_message(procedure, &r);
        match outcome {
            Outcome::Retry => {
                let m = said.unwrap_or_else(|| unknown_reply(procedure));
                self.retry(m);
            }
            Outcome::Failed => {
                let m = said.unwrap_or_else(|| unknown_reply(procedure));
                self.fail(m);
            }
            Outcome::Ok | Outcome::Warning => {
                self.said.extend(said);
                if self.stage == Stage::Coordinates {
                    match coordinate(&r).and_then(|p| check_point(p).map(|()| p)) {
                        Ok(point) => {
                            self.point = Some(point);
                            self.stage = Stage::Done;
                        }
                        Err(m) => self.fail(m),
                    }
                } else if self.stage == Stage::Get {
                    let checked = simple_measurement(&r)
                        .and_then(|s| check_polar(s.hz_rad, s.v_rad, s.slope_m).map(|()| s));
                    match checked {
                        Ok(s) if self.settings.coordinates => {
                            self.polar = Some([s.hz_rad, s.v_rad, s.slope_m]);
                            self.advance();
                        }
                        Ok(s) => self.take(GsiPolar {
                            hz_rad: Some(s.hz_rad),
                            v_rad: Some(s.v_rad),
                            slope_m: Some(s.slope_m),
                            ..Default::default()
                        }),
                        Err(m) => self.fail(m),
                    }
                } else {
                    self.advance();
                }
            }
        }
    }

    fn gsi_online(&mut self, line: &str) {
        self.unanswered = self.unanswered.saturating_sub(1);
        match online_reply(line) {
            Ok(p) => self.take(p),
            Err(m) => self.fail(m),
        }
    }

    /// A complete polar measurement becomes the prism's point; an incomplete one fails.
    fn take(&mut self, p: GsiPolar) {
        let (Some(point), Some(hz), Some(v), Some(d)) =
            (p.local_enh(), p.hz_rad, p.v_rad, p.slope_m)
        else {
            return self.fail(message!(
                "gsi_online_incomplete",
                "the reply lacks Hz, V or the slope distance (words 21, 22, 31): the measurement is incomplete"
            ));
        };
        if let Err(m) = check_polar(hz, v, d).and_then(|()| check_point(point)) {
            return self.fail(m);
        }
        self.point = Some(point);
        self.polar = Some([hz, v, d]);
        self.stage = Stage::Done;
        self.send = None;
    }
}

fn unknown_reply(procedure: u16) -> Message {
    message!(
        "run_reply_unusable",
        "procedure {procedure}: the reply could not be used",
        procedure
    )
}

/// The direction `[Hz, V]` (radians; Hz clockwise from the instrument's zero, V from the
/// zenith) of a point in the instrument's frame, for a motorised instrument to turn to;
/// `None` for the instrument's own position or a point that is not finite.
pub fn direction_of(point: [f64; 3]) -> Option<[f64; 2]> {
    let [e, n, h] = point;
    let flat = e.hypot(n);
    if !(flat.is_finite() && h.is_finite()) || flat.hypot(h) < 1e-9 {
        return None;
    }
    let hz = e.atan2(n).rem_euclid(std::f64::consts::TAU);
    Some([hz, flat.atan2(h)])
}

/// The lines a measured pose adds to the page's texts: its prisms as
/// `<pose><letter> E N H` (metres, to 1 µm: no rounding beyond the instrument's) and the inclinometer's samples over the same
/// interval as `<pose> x y` (one line each, averaged by the reader as repeated ids are).
pub fn pose_lines(
    pose: &str,
    prisms: &[(char, [f64; 3])],
    samples: &[[f64; 2]],
) -> (String, String) {
    let points = prisms
        .iter()
        .map(|(letter, [e, n, h])| format!("{pose}{letter}\t{e:.6}\t{n:.6}\t{h:.6}\n"))
        .collect();
    let readings = samples
        .iter()
        .map(|[x, y]| format!("{pose}\t{x:.6}\t{y:.6}\n"))
        .collect();
    (points, readings)
}

/// The next step after a prism failed with `failure` (`atr`: ATR was in use).
fn next_step(failure: &Message, atr: bool) -> Option<Message> {
    let name = failure
        .params
        .iter()
        .find(|(k, _)| *k == "name" || *k == "reply")
        .map(|(_, v)| v.as_str())
        .unwrap_or("");
    let target = name.starts_with("GRC_AUT_");
    let edm = name.starts_with("GRC_EDM_")
        || matches!(
            name,
            "GRC_TMC_DIST_ERROR" | "GRC_TMC_SIGNAL_ERROR" | "@E139"
        )
        || name.starts_with("GRC_TMC_ANGLE_");
    Some(if failure.code == "run_no_reply" {
        message!(
            "run_next_link",
            "next: check the cable and that the instrument is on, and the baud rate, parity and line end against its interface settings; then press Measure again"
        )
    } else if target && atr {
        message!(
            "run_next_aim_by_hand",
            "next: aim at the prism by hand and untick \"Motorised with ATR\" (with it ticked each attempt turns back to the stored direction), then press Measure; or clear the line of sight and press Measure again"
        )
    } else if target || edm {
        message!(
            "run_next_check_prism",
            "next: check that the prism faces the instrument and the line of sight is clear, aim at it, then press Measure again"
        )
    } else if matches!(name, "GRC_INSTRUMENT_TILT" | "@E158") {
        message!(
            "run_next_level",
            "next: level the instrument, then press Measure again"
        )
    } else {
        return None;
    })
}
