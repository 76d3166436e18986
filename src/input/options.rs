//! The texts and the settings a user gives ([`TextInput`]), as the page and the JS API pass them.

use crate::dataset::Settings;
use crate::points::{ColumnOrder, PointsFormat, XyAxes};
use crate::readings::ReadingKind;
use crate::sensor_log::settings::{LogOptions, ReadingsFormat};
use crate::text::units::AngleUnit;

/// Options of [`dataset_from_text`].
/// In JSON the settings sit flat beside the other members; every member is optional.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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
    pub readings_format: ReadingsFormat,
    /// How a sensor log is read and cut into poses.
    pub log: LogOptions,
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
            readings_format: ReadingsFormat::Auto,
            log: LogOptions::default(),
            settings: Settings::default(),
            excluded: Vec::new(),
        }
    }
}

/// The texts a user pastes, and the options.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct TextInput {
    pub points: String,
    pub readings: String,
    pub references: String,
    pub options: TextOptions,
}
