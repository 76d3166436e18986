//! Inclinometer readings and reference angles typed per pose: `pose-id  v1  v2` rows in a
//! chosen angle unit, and the averaging of repeated samples of one pose.

pub mod rows;

/// What the two reading columns hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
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
