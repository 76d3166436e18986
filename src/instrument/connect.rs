//! What Connect asks a total station, before any prism: that the link answers, that ATR is
//! switched on where the run uses it, and the instrument's name and serial number for the
//! record. A small state machine like [`super::run::PrismStep`]: it says which line to
//! send, reads each reply (or the lack of one) and ends with what was learnt.
//!
//! GeoCOM: 0 `COM_NullProc`; with ATR, 18005 `AUS_SetUserAtrState` `1` (9027 with ATR
//! mode "target" and 9037 need activated ATR; an instrument without ATR answers
//! `GRC_NOT_IMPL`); 5004 `CSV_GetInstrumentName`; 5003 `CSV_GetInstrumentNo`. GSI Online:
//! `GET/I/WI13` (instrument type) and `GET/I/WI12` (serial number). Each request is sent
//! once: an instrument that does not give its name is still used.

use super::geocom::{meaning, next_transaction, parse_reply, rpc, Outcome, MAX_TRANSACTION};
use super::gsi_online::online_text;
use super::run::Protocol;
use crate::message;
use crate::message::Message;

/// How Connect talks to the instrument.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ConnectSettings {
    pub protocol: Protocol,
    /// Switch ATR on (GeoCOM; "Motorised with ATR" ticked).
    #[serde(default)]
    pub atr: bool,
    /// The line end the instrument expects (`"\r\n"`, `"\r"` or `"\n"`).
    #[serde(default = "crlf")]
    pub terminator: String,
}

fn crlf() -> String {
    "\r\n".into()
}

/// Where Connect stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum ConnectStage {
    /// GeoCOM 0 (the link answers); GSI Online `GET/I/WI13` (the instrument type).
    Link,
    /// GeoCOM 18005: ATR on.
    Atr,
    /// GeoCOM 5004: the instrument's name.
    Name,
    /// GeoCOM 5003, GSI Online `GET/I/WI12`: the serial number.
    Serial,
    /// Finished: `link_ok` says whether the instrument answered.
    Done,
}

/// Connect in progress, then its result.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ConnectStep {
    pub settings: ConnectSettings,
    pub stage: ConnectStage,
    /// The GeoCOM transaction id of the request in flight (0 to 32767).
    pub transaction: u32,
    /// The line to send now; `null` while waiting and once done.
    pub send: Option<String>,
    /// The instrument answered the first request.
    #[serde(default)]
    pub link_ok: bool,
    /// ATR: `true` switched on, `false` the instrument has none (or refused), `null` not
    /// asked.
    #[serde(default)]
    pub atr_on: Option<bool>,
    /// The instrument's name or type (`TS16`, `TCR305`), when it gave it.
    #[serde(default)]
    pub name: Option<String>,
    /// Its serial number, when it gave it.
    #[serde(default)]
    pub serial: Option<String>,
    /// Lines read in the current stage that were not its reply (noise, older replies):
    /// after [`MAX_IGNORED`] the stage counts as unanswered, so a flooding port cannot
    /// hold Connect.
    #[serde(default)]
    pub ignored: u32,
    /// What the last reply (or its absence) made known.
    #[serde(skip_deserializing, default)]
    pub said: Vec<Message>,
}

/// Lines that are not the reply, per stage, before the stage counts as unanswered.
pub const MAX_IGNORED: u32 = 100;

impl ConnectStep {
    /// The first request; `transaction` is the GeoCOM id used last on this line.
    pub fn start(settings: ConnectSettings, transaction: u32) -> ConnectStep {
        let mut settings = settings;
        if !matches!(settings.terminator.as_str(), "\r\n" | "\r" | "\n") {
            settings.terminator = crlf();
        }
        let mut step = ConnectStep {
            settings,
            stage: ConnectStage::Link,
            transaction: transaction % (MAX_TRANSACTION + 1),
            send: None,
            link_ok: false,
            atr_on: None,
            name: None,
            serial: None,
            ignored: 0,
            said: Vec::new(),
        };
        step.send_stage();
        step
    }

    fn geocom(&self) -> bool {
        self.settings.protocol == Protocol::Geocom
    }

    fn send_stage(&mut self) {
        let end = self.settings.terminator.clone();
        self.send = Some(if self.geocom() {
            self.transaction = next_transaction(self.transaction);
            let (procedure, parameters) = match self.stage {
                ConnectStage::Atr => (rpc::SET_USER_ATR_STATE, "1"),
                ConnectStage::Name => (rpc::GET_INSTRUMENT_NAME, ""),
                ConnectStage::Serial => (rpc::GET_INSTRUMENT_NO, ""),
                _ => (rpc::NULL_PROC, ""),
            };
            format!("%R1Q,{procedure},{}:{parameters}{end}", self.transaction)
        } else {
            let word = if self.stage == ConnectStage::Serial {
                12
            } else {
                13
            };
            format!("GET/I/WI{word}{end}")
        });
    }

    fn advance(&mut self) {
        self.ignored = 0;
        self.stage = match (self.stage, self.geocom()) {
            (ConnectStage::Link, true) if self.settings.atr => ConnectStage::Atr,
            (ConnectStage::Link, true) | (ConnectStage::Atr, _) => ConnectStage::Name,
            (ConnectStage::Link, false) | (ConnectStage::Name, _) => ConnectStage::Serial,
            _ => ConnectStage::Done,
        };
        if self.stage == ConnectStage::Done {
            self.send = None;
        } else {
            self.send_stage();
        }
    }

    /// Reads the reply to the request in flight; `None` when none came in time.
    pub fn reply(mut self, line: Option<&str>) -> ConnectStep {
        self.send = None;
        self.said.clear();
        if self.stage == ConnectStage::Done {
            return self;
        }
        if self.ignored >= MAX_IGNORED {
            return self.reply(None);
        }
        let Some(line) = line else {
            if self.stage == ConnectStage::Link {
                self.said.push(message!(
                    "connect_no_answer",
                    "the total station did not answer: check the cable, that it is on and in {protocol} mode, and the baud rate, parity and line end against its interface settings",
                    protocol = if self.geocom() { "GeoCOM" } else { "GSI Online" }
                ));
                self.stage = ConnectStage::Done;
            } else {
                self.advance();
            }
            return self;
        };
        if self.geocom() {
            self.geocom_reply(line);
        } else {
            self.link_ok = true;
            let word = if self.stage == ConnectStage::Serial {
                12
            } else {
                13
            };
            let text = online_text(line, word);
            if self.stage == ConnectStage::Serial {
                self.serial = text;
            } else {
                self.name = text;
            }
            self.advance();
        }
        self
    }

    fn geocom_reply(&mut self, line: &str) {
        let r = match parse_reply(line) {
            Ok(r) if r.transaction.is_none_or(|id| id == self.transaction) => r,
            // Noise, or an older reply: the request is still in flight.
            _ => {
                self.ignored += 1;
                return;
            }
        };
        self.link_ok = true;
        let ok = r.com_code == 0 && meaning(r.return_code).2 == Outcome::Ok;
        let first = r
            .values
            .first()
            .map(|v| v.trim().trim_matches('"').to_string());
        match self.stage {
            ConnectStage::Atr => {
                self.atr_on = Some(ok);
                if !ok {
                    let (name, _, _) = meaning(r.return_code);
                    self.said.push(message!(
                        "connect_no_atr",
                        "the instrument did not switch ATR on ({name} {code}): it may have none. Untick \"Motorised with ATR\" and aim at each prism by hand",
                        name,
                        code = r.return_code
                    ));
                }
            }
            ConnectStage::Name if ok => self.name = first.filter(|v| !v.is_empty()),
            ConnectStage::Serial if ok => self.serial = first.filter(|v| !v.is_empty()),
            _ => {}
        }
        self.advance();
    }
}
