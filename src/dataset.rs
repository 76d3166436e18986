//! The data set: poses with reflector coordinates or reference angles, and readings.
//!
//! This is the JS API's `dataset` object. Coordinates are `[E, N, H]` in metres
//! (engineering frame X, Y, Z: right-handed, Z up); angles in degrees.

/// A full data set.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Dataset {
    /// The poses, in the order the report lists them.
    pub poses: Vec<PoseInput>,
    /// Tolerances, frame and accuracies (flat beside `poses` in the JS object).
    pub settings: Settings,
}

/// Data-set-wide settings. Every field is optional; defaults as documented.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Settings {
    /// Pass/fail tolerance on max |residual|, degrees, > 0; default 0.02°.
    pub tolerance_deg: Option<f64>,
    /// Which frame turns reflectors into the reference: `"three_point"` (default) or
    /// `"four_point"` (least-squares plane of a, b, c, d).
    pub frame: Option<FrameKind>,
    /// Total-station accuracy, for the reference uncertainty; defaults as documented
    /// on [`SurveyAccuracy`].
    pub survey: Option<SurveyAccuracy>,
    /// 1σ of each inclinometer reading, degrees, ≥ 0; default 0.005°.
    pub inclinometer_sigma_deg: Option<f64>,
    /// 1σ of reference angles given directly (not from reflectors), degrees, ≥ 0;
    /// default 0 (unknown).
    pub reference_sigma_deg: Option<f64>,
    /// Rigid-target tolerance on pairwise reflector distances, millimetres, > 0;
    /// default 2.
    pub rigid_tolerance_mm: Option<f64>,
}

/// Names of the [`Settings`] fields, as in the JS object.
pub const SETTINGS_FIELDS: [&str; 6] = [
    "tolerance_deg",
    "frame",
    "survey",
    "inclinometer_sigma_deg",
    "reference_sigma_deg",
    "rigid_tolerance_mm",
];

/// Accuracy of the total station that measured the reflectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurveyAccuracy {
    /// Angle σ, arc seconds, ≥ 0 (the paper's Leica TS12: 2″).
    pub angle_sigma_arcsec: f64,
    /// Distance σ, constant part, millimetres, ≥ 0.
    pub distance_sigma_mm: f64,
    /// Distance σ, proportional part, ppm, ≥ 0.
    pub distance_ppm: f64,
    /// Station-to-target distance, metres, > 0, used when `station_enh` is absent (the
    /// line of sight is then the screen normal).
    pub distance_m: f64,
    /// Station position `[E, N, H]`, metres.
    pub station_enh: Option<[f64; 3]>,
    /// Isotropic σ per coordinate, millimetres: replaces the angle/distance model.
    pub point_sigma_mm: Option<f64>,
}

impl Default for SurveyAccuracy {
    #[cfg_attr(ship, optimize(size))]
    fn default() -> Self {
        SurveyAccuracy {
            angle_sigma_arcsec: 2.0,
            distance_sigma_mm: 1.0,
            distance_ppm: 1.5,
            distance_m: 12.0,
            station_enh: None,
            point_sigma_mm: None,
        }
    }
}

impl SurveyAccuracy {
    /// `Err` names the first setting out of range.
    #[cfg_attr(ship, optimize(size))]
    pub fn validate(&self) -> Result<(), &'static str> {
        let non_neg = [
            self.angle_sigma_arcsec,
            self.distance_sigma_mm,
            self.distance_ppm,
            self.point_sigma_mm.unwrap_or(0.0),
        ];
        if non_neg.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err("survey accuracy values must be finite and not negative");
        }
        if !self.distance_m.is_finite() || self.distance_m <= 0.0 {
            return Err("survey distance must be a positive number of metres");
        }
        if self
            .station_enh
            .is_some_and(|s| s.iter().any(|v| !v.is_finite()))
        {
            return Err("station coordinates must be finite numbers");
        }
        Ok(())
    }
}

/// Reference frame construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FrameKind {
    /// `x̂ = unit(b − a)`, `ŷ = unit((c − a) × (b − a))`, `ẑ = x̂ × ŷ`.
    #[default]
    ThreePoint,
    /// Plane of a, b, c, d by SVD, x̂ from a→b projected into it.
    FourPoint,
}

/// A pose identifier: shared text, so that the report's copy of each pose's id is a
/// count, not an allocation (`"P1".into()` makes one from a `&str` or a `String`).
pub type PoseId = std::sync::Arc<str>;

/// One pose of the test frame.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseInput {
    /// Pose identifier (a string; numbers are accepted and turned into strings). Shared,
    /// not copied, by the report's pose entries ([`PoseId`]).
    pub id: PoseId,
    /// Reflector coordinates `[E, N, H]` in metres (read through
    /// [`PoseInput::reflectors_in_use`]).
    pub reflectors: Option<Reflectors>,
    /// Reference angles given directly (instead of reflectors), degrees.
    pub reference: Option<ReferenceAngles>,
    /// The inclinometer reading.
    pub inclinometer: Reading,
    /// Left out of every fit when true.
    pub excluded: bool,
    /// Spread of repeated readings when `inclinometer` is their mean.
    pub reading_stats: Option<ReadingStats>,
}

impl PoseInput {
    /// The reflectors, as the report reads them. Without the `points` feature (the
    /// page's first wasm module, whose texts never give reflectors) this is always
    /// `None`, so the frames, the rigid-target check and the survey uncertainty are left
    /// out of that build (a pose with reflectors is then reported as not usable).
    #[cfg_attr(ship, optimize(size))]
    pub fn reflectors_in_use(&self) -> Option<&Reflectors> {
        self.reflectors
            .as_ref()
            .filter(|_| cfg!(feature = "points"))
    }
}

/// Statistics of the samples averaged into one reading (both columns, degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReadingStats {
    /// Samples kept.
    pub count: usize,
    /// Sample standard deviation per column, degrees.
    pub std_deg: [f64; 2],
    /// Standard error of the mean per column, degrees.
    pub se_deg: [f64; 2],
    /// Samples rejected by the outlier rule.
    pub rejected: usize,
}

/// Reflectors a, b, c (and optionally d) on the front screen, `[E, N, H]` in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reflectors {
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub c: [f64; 3],
    pub d: Option<[f64; 3]>,
}

/// Reference roll α and pitch β in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceAngles {
    /// α, roll about the target X axis, degrees, |α| < 90.
    pub roll_deg: f64,
    /// β, pitch about the target Y axis, degrees.
    pub pitch_deg: f64,
}

/// An inclinometer reading, either as angles α′, β′ or as raw axis tilts θx, θy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reading {
    /// α′ (roll) and β′ (pitch) in degrees, already in the paper's decomposition.
    Angles { roll_deg: f64, pitch_deg: f64 },
    /// Raw tilts of the sensitive axes against the horizontal, degrees, |θ| < 90:
    /// `α′ = θy`, `β′ = −asin(sin θx / cos θy)`.
    Tilts { tilt_x_deg: f64, tilt_y_deg: f64 },
}
