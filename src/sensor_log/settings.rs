//! How a log is to be read: the settings the page and the JS API pass (always built, also
//! without the `logs` feature: they are part of the options).

/// How the readings text is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum ReadingsFormat {
    /// A log when its lines look like one (times, directions, `X=` frames, 68 hex),
    /// else readings per pose.
    #[default]
    Auto,
    /// `pose-id v1 v2` per line.
    Poses,
    /// A sensor log.
    Log,
}

/// Settings of a log's reading.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct LogOptions {
    /// Digits after the decimal point of 68-protocol values: 2 (`SXXX.XX`, RION
    /// HCM705B), 3 (`SXX.XXX`, Jewell DMH), or `null` (the default): detected from the
    /// frames (3 when 2 would give a value beyond ±90°, which no tilt can).
    pub frame68_decimals: Option<u8>,
    /// Largest spread (max − min) of either axis within a plateau, degrees, > 0.
    pub spread_deg: f64,
    /// Shortest plateau, seconds, ≥ 0.
    pub min_duration_s: f64,
    /// Seconds between samples of a log without times, > 0.
    pub interval_s: f64,
    /// Merges, splits and drops of the detected plateaus, in order.
    pub edits: Vec<PlateauEdit>,
}

impl Default for LogOptions {
    fn default() -> Self {
        LogOptions {
            frame68_decimals: None,
            spread_deg: 0.05,
            min_duration_s: 3.0,
            interval_s: 0.1,
            edits: Vec::new(),
        }
    }
}

/// What an edit does to a plateau.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum EditOp {
    /// The plateau and the next become one (the samples between them included).
    Merge,
    /// The plateau is cut in two at `at_s` (seconds on the log's time axis), or at its
    /// middle.
    Split,
    /// The plateau is left out (no pose is paired with it).
    Drop,
}

/// A change to the detected plateaus, applied in order (plateaus numbered from 1 as
/// they stand after the edits before it). In JSON `{ "op": "merge", "plateau": 7 }`.
// (A struct, not an enum tagged by `op`: serde's tagged enums cost 15 KB of wasm.)
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PlateauEdit {
    pub op: EditOp,
    /// 1-based.
    pub plateau: usize,
    /// Where a split cuts, seconds; `null` for the middle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_s: Option<f64>,
}

impl PlateauEdit {
    pub fn merge(plateau: usize) -> Self {
        PlateauEdit {
            op: EditOp::Merge,
            plateau,
            at_s: None,
        }
    }

    pub fn split(plateau: usize, at_s: Option<f64>) -> Self {
        PlateauEdit {
            op: EditOp::Split,
            plateau,
            at_s,
        }
    }

    pub fn drop(plateau: usize) -> Self {
        PlateauEdit {
            op: EditOp::Drop,
            plateau,
            at_s: None,
        }
    }
}
