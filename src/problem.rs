//! Problems found in the input, returned as data (never as a panic or an exception).

use crate::message::Message;

/// Problems listed in full in one list; past this many, each further problem is counted
/// in one summary per code ("… and 199,900 more like this"), so that a text of a million
/// bad lines costs a bounded list, not a million problems.
pub const LISTED: usize = 100;

/// Code of the summary of the problems past [`LISTED`] of one code.
pub const MORE_LIKE_THIS: &str = "more_like_this";

/// Adds `p` to `problems`, or counts it in its code's summary when the list is full (the
/// summaries are at the list's end, one per code).
pub fn push_bounded(problems: &mut Vec<Problem>, p: Problem) {
    if problems.len() < LISTED {
        problems.push(p);
        return;
    }
    for s in problems.iter_mut().rev() {
        if s.code != MORE_LIKE_THIS {
            break;
        }
        if s.params.first().is_some_and(|(_, c)| c == p.code) {
            let count = s
                .params
                .get(1)
                .and_then(|(_, n)| n.parse::<usize>().ok())
                .unwrap_or(0)
                + 1;
            let example = s.params.get(2).map(|(_, e)| e.clone()).unwrap_or_default();
            *s = summary(p.code, count, &example);
            return;
        }
    }
    problems.push(summary(p.code, 1, &p.message));
}

fn summary(code: &str, count: usize, example: &str) -> Problem {
    Problem::new(crate::message!(
        "more_like_this",
        "… and {count} more problem(s) like this, not listed ({code}: {example})",
        code,
        count,
        example
    ))
}

/// Which input a problem is in: one of the texts, the settings, or an argument of the JS
/// API (in JSON its snake_case name: `"points"`, `"options"`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Input {
    /// The reflector points text.
    Points,
    /// The inclinometer readings text (or the readings to correct).
    Readings,
    /// The reference angles text.
    References,
    /// The settings.
    Options,
    /// A data set object (`calibrate`, `verify`).
    Dataset,
    /// A coefficient set.
    Coefficients,
    /// A page state (a link, the autosave).
    State,
    /// The simulator's parameters.
    Simulator,
    /// The live connection's samples (`readLog`).
    Live,
    /// `example`'s name.
    Name,
    /// `readLog`'s text.
    Text,
    /// The planner's parameters (`plan`).
    Plan,
    /// The calibration run's measurements (`randomPartFromRepeats`).
    Run,
}

impl std::fmt::Display for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Input {
    /// Its name in JSON and in messages.
    pub fn as_str(self) -> &'static str {
        match self {
            Input::Points => "points",
            Input::Readings => "readings",
            Input::References => "references",
            Input::Options => "options",
            Input::Dataset => "dataset",
            Input::Coefficients => "coefficients",
            Input::State => "state",
            Input::Simulator => "simulator",
            Input::Live => "live",
            Input::Name => "name",
            Input::Text => "text",
            Input::Plan => "plan",
            Input::Run => "run",
        }
    }
}

/// One problem, naming where it was found as precisely as possible.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Problem {
    /// Which input.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<Input>,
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
    pub fn at_line(input: Input, line: usize, message: Message) -> Self {
        Problem {
            input: Some(input),
            line: Some(line),
            ..Problem::new(message)
        }
    }

    /// A problem about a pose.
    pub fn at_pose(pose: &str, message: Message) -> Self {
        Problem {
            pose: Some(crate::format::shown(pose).into_owned()),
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
        self.pose = Some(crate::format::shown(&pose.into()).into_owned());
        self
    }

    /// Names the input.
    pub fn input(mut self, input: Input) -> Self {
        self.input = Some(input);
        self
    }
}
