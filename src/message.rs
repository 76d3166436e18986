//! Messages for a person: a stable code, the values it names, and the English text.
//!
//! Every problem, note and verdict the engine writes is a [`Message`], made with the
//! [`message!`](crate::message!) macro from its code, its English text and the values
//! the text names. A translation keys on the code and fills in the same named values
//! (the page's Chinese texts are in `www/messages.zh.js`; `tests/messages.rs` checks
//! that every code has one).

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

/// A message: in JSON `{ code, params, message }`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Message {
    /// Stable identifier of the text (`number_unreadable`), never changed once used.
    pub code: &'static str,
    /// The values the text names, as the English text shows them (a JSON object).
    #[serde(serialize_with = "params_as_object")]
    pub params: Vec<(&'static str, String)>,
    /// The English text.
    pub message: String,
}

impl Message {
    pub fn new(code: &'static str, params: Vec<(&'static str, String)>, message: String) -> Self {
        Message {
            code,
            params,
            message,
        }
    }

    /// What [`message!`](crate::message!) expands to.
    pub fn from_args(
        code: &'static str,
        params: &[(&'static str, &dyn std::fmt::Display)],
        text: std::fmt::Arguments,
    ) -> Self {
        // What the text names comes from the user (pose ids, cells): an invisible
        // character in it is shown, not obeyed (see `text::shown`).
        let message = std::fmt::format(text);
        Message {
            code,
            params: params
                .iter()
                .map(|(k, v)| (*k, crate::format::shown(&v.to_string()).into_owned()))
                .collect(),
            message: crate::format::shown(&message).into_owned(),
        }
    }

    /// The message with `prefix: ` before its text and `prefix` as the parameter
    /// `context` (as `"reflectors: "` before what is wrong with them).
    pub fn within(mut self, prefix: &str) -> Self {
        self.message = format!("{prefix}: {}", self.message);
        self.params.push(("context", prefix.to_string()));
        self
    }
}

impl Message {
    /// The message with "; using the defaults" after its text, and `defaults_used` as
    /// the parameter `then`.
    pub fn defaults_used(mut self) -> Self {
        self.message.push_str("; using the defaults");
        self.params.push(("then", "defaults_used".into()));
        self
    }
}

impl std::fmt::Display for Message {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

pub(crate) fn params_as_object<S: Serializer>(
    params: &[(&'static str, String)],
    s: S,
) -> Result<S::Ok, S::Error> {
    let mut map = s.serialize_map(Some(params.len()))?;
    for (k, v) in params {
        map.serialize_entry(k, v)?;
    }
    map.end()
}

/// `message!("code", "English text naming {value}", value = expr, other)`: a
/// [`Message`] whose text is the `format!` of the English text with the named values
/// (`other` alone stands for `other = other`), and whose parameters are those values
/// as text.
#[macro_export]
macro_rules! message {
    ($code:literal, $text:literal $(, $name:ident $(= $value:expr)?)* $(,)?) => {{
        $( let $name = $crate::message!(@value $name $(= $value)?); )*
        $crate::message::Message::from_args(
            $code,
            &[$((stringify!($name), &$name as &dyn ::std::fmt::Display)),*],
            ::std::format_args!($text),
        )
    }};
    (@value $name:ident) => { $name };
    (@value $name:ident = $value:expr) => { $value };
}
