//! Problems found in the input, returned as data (never as a panic or an exception).

use crate::message::Message;

/// One problem, naming where it was found as precisely as possible.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Problem {
    /// Which input: `"points"`, `"readings"`, `"references"`, `"dataset"`, `"options"`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<String>,
    /// 1-based line number in that input.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<usize>,
    /// Pose id.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pose: Option<String>,
    /// Field or column.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// Stable identifier of the message (see [`Message`]).
    pub code: &'static str,
    /// The values the message names (a JSON object).
    #[serde(serialize_with = "crate::message::params_as_object")]
    pub params: Vec<(&'static str, String)>,
    /// What is wrong, for a person to read (English).
    pub message: String,
}

impl Problem {
    /// A problem with a message only.
    pub fn new(message: Message) -> Self {
        Problem {
            input: None,
            line: None,
            pose: None,
            field: None,
            code: message.code,
            params: message.params,
            message: message.message,
        }
    }

    /// The message of this problem.
    pub fn text(&self) -> Message {
        Message::new(self.code, self.params.clone(), self.message.clone())
    }

    /// A problem at a line of an input.
    pub fn at_line(input: &str, line: usize, message: Message) -> Self {
        Problem {
            input: Some(input.to_string()),
            line: Some(line),
            ..Problem::new(message)
        }
    }

    /// A problem about a pose.
    pub fn at_pose(pose: &str, message: Message) -> Self {
        Problem {
            pose: Some(crate::text::shown(pose).into_owned()),
            ..Problem::new(message)
        }
    }

    /// Names the field.
    pub fn field(mut self, field: impl Into<String>) -> Self {
        self.field = Some(field.into());
        self
    }

    /// Names the pose.
    pub fn pose(mut self, pose: impl Into<String>) -> Self {
        self.pose = Some(crate::text::shown(&pose.into()).into_owned());
        self
    }

    /// Names the input.
    pub fn input(mut self, input: impl Into<String>) -> Self {
        self.input = Some(input.into());
        self
    }
}
