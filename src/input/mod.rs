//! Input parsing: pasted texts → a [`Dataset`](crate::dataset::Dataset) plus the problems found.
//!
//! Three texts: reflector points (`points`), inclinometer readings (`readings`) and,
//! optionally, reference angles (`references`). See the README's "Entering data".

pub mod angle_rows;
pub(crate) mod assemble;
pub mod columns;
pub mod frame68;
pub mod gsi;
pub mod line_prefix;
pub mod log_decimals;
mod log_line;
pub mod log_readings;
pub mod plateaus;
mod point_table;
pub mod points;
mod pose_groups;
pub mod records;
pub mod serial_log;
pub mod table;
pub mod units;

pub use assemble::{dataset_and_preview, dataset_from_text, Preview, PreviewGroup};
pub use log_readings::{LogOptions, LogPreview, ReadingsFormat};

use crate::dataset::Settings;
use units::AngleUnit;

pub(crate) const INPUT_POINTS: &str = "points";
pub const INPUT_READINGS: &str = "readings";
pub(crate) const INPUT_REFERENCES: &str = "references";

/// Column order of the coordinates after the point id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum ColumnOrder {
    /// Easting, northing, height.
    #[default]
    #[serde(alias = "enh")]
    ENH,
    /// Northing, easting, height (as some exporters write); mapped to E, N, H.
    #[serde(alias = "neh")]
    NEH,
}

impl ColumnOrder {
    /// Column names in file order.
    pub fn names(self) -> [&'static str; 3] {
        match self {
            ColumnOrder::ENH => ["E", "N", "H"],
            ColumnOrder::NEH => ["N", "E", "H"],
        }
    }

    /// File-order values to `[E, N, H]`.
    pub fn to_enh(self, v: [f64; 3]) -> [f64; 3] {
        match self {
            ColumnOrder::ENH => v,
            ColumnOrder::NEH => [v[1], v[0], v[2]],
        }
    }
}

pub use columns::XyAxes;

/// Format of the points text (auto-detected: GSI words, SDR33 records, South-family
/// records, CASS rows, else a table).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointsFormat {
    /// GSI when the first word looks like a GSI word, else a table.
    #[default]
    Auto,
    /// `point-id E N H` rows.
    Table,
    /// Leica GSI-8 or GSI-16.
    Gsi,
    /// South CASS `.dat`: `point,code,E,N,H`, no header.
    Cass,
    /// South-family / GeoMax / NWI raw records: a point line, then `NEZ` or `ENZ`.
    South,
    /// Sokkia SDR33 `08KI` coordinate records.
    Sdr33,
}

/// What the two reading columns hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReadingKind {
    /// α′ (roll) and β′ (pitch), degrees.
    #[default]
    Angles,
    /// Raw axis tilts θx then θy, degrees.
    Tilts,
}

impl ReadingKind {
    /// The reading with these two column values (degrees).
    pub fn reading(self, values: [f64; 2]) -> crate::dataset::Reading {
        use crate::dataset::Reading;
        match self {
            ReadingKind::Angles => Reading::Angles {
                roll_deg: values[0],
                pitch_deg: values[1],
            },
            ReadingKind::Tilts => Reading::Tilts {
                tilt_x_deg: values[0],
                tilt_y_deg: values[1],
            },
        }
    }
}

/// Options of [`dataset_from_text`].
/// In JSON the settings sit flat beside the other members; every member is optional.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct TextOptions {
    /// Coordinate column order of a table without a header the tool can read.
    pub columns: ColumnOrder,
    /// How a header's bare `X` and `Y` are read.
    pub xy: XyAxes,
    /// Format of the points text.
    pub points_format: PointsFormat,
    /// Reflectors per pose when points are grouped by order: 3 or 4.
    pub reflectors: u8,
    /// Unit of the readings' angles.
    pub reading_unit: AngleUnit,
    /// Unit of the reference angles.
    pub reference_unit: AngleUnit,
    /// What the readings' two columns hold.
    pub reading_kind: ReadingKind,
    /// Whether the readings are typed per pose or a sensor log.
    pub readings_format: log_readings::ReadingsFormat,
    /// How a sensor log is read and cut into poses.
    pub log: log_readings::LogOptions,
    /// Tolerances, frame and accuracies, passed to the data set.
    #[serde(flatten)]
    pub settings: Settings,
    /// Pose ids to leave out of the fits.
    pub excluded: Vec<String>,
}

impl Default for TextOptions {
    fn default() -> Self {
        TextOptions {
            columns: ColumnOrder::ENH,
            xy: XyAxes::XNorth,
            points_format: PointsFormat::Auto,
            reflectors: 4,
            reading_unit: AngleUnit::Deg,
            reference_unit: AngleUnit::Deg,
            reading_kind: ReadingKind::Angles,
            readings_format: log_readings::ReadingsFormat::Auto,
            log: log_readings::LogOptions::default(),
            settings: Settings::default(),
            excluded: Vec::new(),
        }
    }
}

/// The texts a user pastes, and the options.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct TextInput {
    pub points: String,
    pub readings: String,
    pub references: String,
    pub options: TextOptions,
}
