//! How a log was read, for the preview (always built: part of every preview's type).

/// What the log's samples were written as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum LogFormat {
    /// `X=… Y=…` ASCII frames.
    XyFrames,
    /// Binary "68" protocol frames as hex bytes.
    Frame68,
    /// Two numbers per line (three with a time column).
    Numbers,
}

/// Where the samples' times came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum TimeSource {
    /// A clock time before each line.
    Clock,
    /// A first column of seconds.
    Column,
    /// None in the log: sample k is at k × the sample interval setting.
    Interval,
}

/// One plateau as shown before anything is fitted.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PlateauOut {
    /// 1-based, as the edits name it.
    pub number: usize,
    /// On the log's time axis (seconds from its first sample).
    pub start_s: f64,
    pub end_s: f64,
    pub first_line: usize,
    pub last_line: usize,
    /// Samples kept and rejected by the outlier rule of repeated readings.
    pub count: usize,
    pub rejected: usize,
    pub mean_deg: [f64; 2],
    pub std_deg: [f64; 2],
    pub se_deg: [f64; 2],
    /// The surveyed pose paired with it (`null` while the counts differ).
    pub pose: Option<String>,
}

/// The log, thinned for a time plot: at most about [`SERIES_POINTS`] points, each
/// stretch of samples by its smallest and largest value per axis.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Series {
    pub t_s: Vec<f64>,
    pub first: Vec<f64>,
    pub second: Vec<f64>,
}

/// Points of [`Series`] at most (two per stretch).
pub const SERIES_POINTS: usize = 2000;

/// How a log was read: the preview's `log`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LogPreview {
    pub format: Option<LogFormat>,
    pub samples: usize,
    /// Frames sent to the sensor (requests), skipped.
    pub sent_skipped: usize,
    /// Lines that held no sample; the first of them.
    pub not_samples: usize,
    pub first_not_sample: Option<usize>,
    pub times: TimeSource,
    pub duration_s: f64,
    /// The settings used (after the defaults for invalid ones).
    pub spread_deg: f64,
    pub min_duration_s: f64,
    pub plateaus: Vec<PlateauOut>,
    /// Poses surveyed (points or reference angles), in order, that plateaus pair with.
    pub surveyed: Vec<String>,
    /// Whether the plateaus were paired (their count equals the surveyed poses').
    pub paired: bool,
    pub series: Series,
    /// The decimal point used for 68-protocol values (2 or 3); `null` for other logs.
    pub frame68_decimals: Option<u8>,
    /// How the log was read where the page should say it (a detected decimal point).
    pub notes: Vec<crate::message::Message>,
}
