//! Problems found in the input, returned as data (never as a panic or an exception).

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
    /// What is wrong, for a person to read.
    pub message: String,
}

impl Problem {
    /// A problem with a message only.
    pub fn new(message: impl Into<String>) -> Self {
        Problem {
            input: None,
            line: None,
            pose: None,
            field: None,
            message: message.into(),
        }
    }

    /// A problem at a line of an input.
    pub fn at_line(input: &str, line: usize, message: impl Into<String>) -> Self {
        Problem {
            input: Some(input.to_string()),
            line: Some(line),
            ..Problem::new(message)
        }
    }

    /// A problem about a pose.
    pub fn at_pose(pose: &str, message: impl Into<String>) -> Self {
        Problem {
            pose: Some(pose.to_string()),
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
        self.pose = Some(pose.into());
        self
    }

    /// Names the input.
    pub fn input(mut self, input: impl Into<String>) -> Self {
        self.input = Some(input.into());
        self
    }
}
