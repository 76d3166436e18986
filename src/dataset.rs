//! The data set: poses with reflector coordinates or reference angles, and readings.
//!
//! This is the JS API's `dataset` object. Coordinates are `[E, N, H]` in metres
//! (engineering frame X, Y, Z: right-handed, Z up); angles in degrees.

pub use crate::angles::RollPitch;

/// A full data set.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Dataset {
    /// The poses, in the order the report lists them.
    pub poses: Vec<PoseInput>,
    /// Tolerances, frame and accuracies (flat beside `poses` in the JS object).
    #[serde(flatten)]
    pub settings: Settings,
}

/// Default pass/fail tolerance, degrees (the paper's claimed accuracy).
pub const DEFAULT_TOLERANCE_DEG: f64 = 0.02;
/// Default inclinometer σ, degrees (half the 0.01° resolution of the paper's SST-460).
pub const DEFAULT_INCLINOMETER_SIGMA_DEG: f64 = 0.005;
/// Default rigid-target tolerance, millimetres.
pub const DEFAULT_RIGID_TOLERANCE_MM: f64 = 2.0;

/// Data-set-wide settings. Every field is optional; defaults as documented.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct Settings {
    /// Pass/fail tolerance on max |residual|, degrees, > 0; default 0.02°.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance_deg: Option<f64>,
    /// Which frame turns reflectors into the reference: `"three_point"` (default) or
    /// `"four_point"` (least-squares plane of a, b, c, d).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame: Option<FrameKind>,
    /// Total-station accuracy, for the reference uncertainty; defaults as documented
    /// on [`SurveyAccuracy`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub survey: Option<SurveyAccuracy>,
    /// 1σ of each inclinometer reading, degrees, ≥ 0; default 0.005°.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inclinometer_sigma_deg: Option<f64>,
    /// 1σ of reference angles given directly (not from reflectors), degrees, ≥ 0;
    /// default 0 (unknown).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_sigma_deg: Option<f64>,
    /// Rigid-target tolerance on pairwise reflector distances, millimetres, > 0;
    /// default 2.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rigid_tolerance_mm: Option<f64>,
    /// The user confirms that the sensor is mounted with an axis reversed: a fitted scale
    /// near −1 is then expected and not reported as mirrored data; default false.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensor_reversed_confirmed: Option<bool>,
    /// The random part per prism the run measured by repeated shots of pose 1's prisms
    /// (`crate::quality::repeatability`): the report and the plan say whether the survey's
    /// `distance_random_mm` is it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub random_part_measured: Option<RandomPartEstimate>,
}

/// Accuracy of the total station that measured the reflectors. The defaults are a 1″,
/// 1 mm + 1.5 ppm instrument (the class of Leica's TS16 I 1″, as its datasheet states
/// them by ISO 17123-3 and ISO 17123-4) at 50 m, with 0.3 mm of its distance error random
/// between the prisms of one pose (docs/method.md, "Survey precision").
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct SurveyAccuracy {
    /// Angle σ, arc seconds, ≥ 0: the pointing's random error across the line of sight;
    /// default 1.
    pub angle_sigma_arcsec: f64,
    /// Distance σ, constant part, millimetres, ≥ 0 (the datasheet's); default 1.
    pub distance_sigma_mm: f64,
    /// Distance σ, proportional part, ppm, ≥ 0 (the datasheet's); default 1.5.
    pub distance_ppm: f64,
    /// Station-to-target distance, metres, > 0, used when `station_enh` is absent (the
    /// line of sight is then the screen normal); default 50.
    pub distance_m: f64,
    /// Station position `[E, N, H]`, metres.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub station_enh: Option<[f64; 3]>,
    /// Isotropic σ per coordinate, millimetres: replaces the angle/distance model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub point_sigma_mm: Option<f64>,
    /// The part of the distance error that differs between the prisms of one pose,
    /// millimetres, ≥ 0; default 0.3. The rest of `distance_sigma_mm` and all of the ppm
    /// are common to the pose's prisms (additive constant, scale, atmosphere) and move the
    /// whole target, not its roll and pitch. `null`: all of the stated distance σ is taken
    /// as random per point (the most pessimistic reading of a datasheet).
    pub distance_random_mm: Option<f64>,
}

impl Default for SurveyAccuracy {
    fn default() -> Self {
        SurveyAccuracy {
            angle_sigma_arcsec: 1.0,
            distance_sigma_mm: 1.0,
            distance_ppm: 1.5,
            distance_m: 50.0,
            station_enh: None,
            point_sigma_mm: None,
            distance_random_mm: Some(0.3),
        }
    }
}

impl SurveyAccuracy {
    /// `Err` names the first setting out of range.
    pub fn validate(&self) -> Result<(), crate::message::Message> {
        let non_neg = [
            self.angle_sigma_arcsec,
            self.distance_sigma_mm,
            self.distance_ppm,
            self.point_sigma_mm.unwrap_or(0.0),
            self.distance_random_mm.unwrap_or(0.0),
        ];
        if non_neg.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(crate::message!(
                "survey_values",
                "survey accuracy values must be finite and not negative"
            ));
        }
        if !self.distance_m.is_finite() || self.distance_m <= 0.0 {
            return Err(crate::message!(
                "survey_distance",
                "survey distance must be a positive number of metres"
            ));
        }
        // Beyond any total station (and where squares of the values would overflow).
        let limits = [
            ("angle σ (″)", self.angle_sigma_arcsec, 3600.0),
            ("distance σ (mm)", self.distance_sigma_mm, 1000.0),
            ("ppm", self.distance_ppm, 1000.0),
            ("point σ (mm)", self.point_sigma_mm.unwrap_or(0.0), 1000.0),
            (
                "random part per prism (mm)",
                self.distance_random_mm.unwrap_or(0.0),
                1000.0,
            ),
            ("station distance (m)", self.distance_m, 100_000.0),
        ];
        if let Some((name, value, limit)) = limits.into_iter().find(|(_, v, l)| v > l) {
            return Err(crate::message!(
                "survey_too_large",
                "the survey setting {name} = {value} is beyond what a total station gives (at most {limit})",
                name,
                value = crate::format::num(value),
                limit
            ));
        }
        if self
            .station_enh
            .is_some_and(|s| s.iter().any(|v| !v.is_finite()))
        {
            return Err(crate::message!(
                "survey_station",
                "station coordinates must be finite numbers"
            ));
        }
        Ok(())
    }
}

/// Reference frame construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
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
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PoseInput {
    /// Pose identifier (a string; numbers are accepted and turned into strings). Shared,
    /// not copied, by the report's pose entries ([`PoseId`]).
    #[serde(deserialize_with = "pose_id")]
    pub id: PoseId,
    /// Reflector coordinates `[E, N, H]` in metres (read through
    /// [`PoseInput::reflectors_in_use`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reflectors: Option<Reflectors>,
    /// Reference angles given directly (instead of reflectors), degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference: Option<RollPitch>,
    /// The inclinometer reading.
    pub inclinometer: Reading,
    /// Left out of every fit when true.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub excluded: bool,
    /// Spread of repeated readings when `inclinometer` is their mean.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reading_stats: Option<ReadingStats>,
    /// The reflector (`a`, `b` or `c`) the text did not give and that was computed from
    /// the other three and the target's rectangle (`b − a = d − c`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub derived_reflector: Option<char>,
}

impl PoseInput {
    /// The reflectors, as the report reads them. Without the `points` feature (the
    /// page's first wasm module, whose texts never give reflectors) this is always
    /// `None`, so the frames, the rigid-target check and the survey uncertainty are left
    /// out of that build (a pose with reflectors is then reported as not usable).
    #[cfg(feature = "points")]
    pub fn reflectors_in_use(&self) -> Option<&Reflectors> {
        self.reflectors.as_ref()
    }

    /// See above: never any, without the `points` feature.
    #[cfg(not(feature = "points"))]
    pub fn reflectors_in_use(&self) -> Option<&Reflectors> {
        None
    }
}

/// Statistics of the samples averaged into one reading (both columns, degrees).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ReadingStats {
    /// Samples kept.
    pub count: usize,
    /// Sample standard deviation per column, degrees.
    pub std_deg: [f64; 2],
    /// Standard error of the mean per column, degrees.
    pub se_deg: [f64; 2],
    /// Samples rejected by the outlier rule.
    #[serde(default)]
    pub rejected: usize,
}

/// Reflectors a, b, c (and optionally d) on the front screen, `[E, N, H]` in metres.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Reflectors {
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub c: [f64; 3],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub d: Option<[f64; 3]>,
}

/// An inclinometer reading, either as angles α′, β′ or as raw axis tilts θx, θy.
/// In JSON the two members of one variant (`{roll_deg, pitch_deg}` or
/// `{tilt_x_deg, tilt_y_deg}`), no tag.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(untagged, try_from = "ReadingMembers")]
pub enum Reading {
    /// α′ (roll) and β′ (pitch) in degrees, already in the paper's decomposition.
    Angles { roll_deg: f64, pitch_deg: f64 },
    /// Raw tilts of the sensitive axes against the horizontal, degrees, |θ| < 90:
    /// `α′ = θy`, `β′ = −asin(sin θx / cos θy)`.
    Tilts { tilt_x_deg: f64, tilt_y_deg: f64 },
}

/// A reading's members as found in an object, before [`Reading`] says which pair it is.
#[derive(serde::Deserialize)]
pub struct ReadingMembers {
    #[serde(default)]
    roll_deg: Option<f64>,
    #[serde(default)]
    pitch_deg: Option<f64>,
    #[serde(default)]
    tilt_x_deg: Option<f64>,
    #[serde(default)]
    tilt_y_deg: Option<f64>,
}

impl TryFrom<ReadingMembers> for Reading {
    type Error = String;

    fn try_from(m: ReadingMembers) -> Result<Self, String> {
        let both = |a: Option<f64>, b: Option<f64>, na: &str, nb: &str| match (a, b) {
            (Some(a), Some(b)) => Ok((a, b)),
            (None, _) => Err(format!("missing field `{na}`")),
            (_, None) => Err(format!("missing field `{nb}`")),
        };
        if m.roll_deg.is_some() || m.pitch_deg.is_some() {
            let (roll_deg, pitch_deg) = both(m.roll_deg, m.pitch_deg, "roll_deg", "pitch_deg")?;
            Ok(Reading::Angles {
                roll_deg,
                pitch_deg,
            })
        } else if m.tilt_x_deg.is_some() || m.tilt_y_deg.is_some() {
            let (tilt_x_deg, tilt_y_deg) =
                both(m.tilt_x_deg, m.tilt_y_deg, "tilt_x_deg", "tilt_y_deg")?;
            Ok(Reading::Tilts {
                tilt_x_deg,
                tilt_y_deg,
            })
        } else {
            Err("a reading needs roll_deg and pitch_deg, or tilt_x_deg and tilt_y_deg".into())
        }
    }
}

/// A pose id from a string, or from a number (written as its shortest text: `3`, `2.5`).
pub fn pose_id<'de, D: serde::Deserializer<'de>>(d: D) -> Result<PoseId, D::Error> {
    optional_pose_id(d)?.ok_or_else(|| serde::de::Error::custom("expected a string or a number"))
}

/// As [`pose_id`], `null` allowed.
pub fn optional_pose_id<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Option<PoseId>, D::Error> {
    struct Id;
    impl serde::de::Visitor<'_> for Id {
        type Value = Option<PoseId>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a string or a number")
        }
        fn visit_str<E>(self, v: &str) -> Result<Self::Value, E> {
            Ok(Some(v.into()))
        }
        fn visit_f64<E>(self, v: f64) -> Result<Self::Value, E> {
            Ok(Some(crate::format::num(v).into()))
        }
        fn visit_i64<E>(self, v: i64) -> Result<Self::Value, E> {
            Ok(Some(v.to_string().into()))
        }
        fn visit_u64<E>(self, v: u64) -> Result<Self::Value, E> {
            Ok(Some(v.to_string().into()))
        }
        fn visit_unit<E>(self) -> Result<Self::Value, E> {
            Ok(None)
        }
        fn visit_none<E>(self) -> Result<Self::Value, E> {
            Ok(None)
        }
    }
    d.deserialize_any(Id)
}

/// The random part per prism measured by repeated shots (computed by
/// `crate::quality::random_part_from_repeats`; a setting, so its type lives here).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct RandomPartEstimate {
    /// The estimate, millimetres (never below `crate::quality::repeatability::FLOOR_MM`): the value to use as
    /// `survey.distance_random_mm`.
    pub distance_random_mm: f64,
    /// Its 95 % interval, millimetres.
    pub low_mm: f64,
    pub high_mm: f64,
    /// Prisms and shots in all, and the degrees of freedom `Σ (nₚ − 1)`.
    pub prisms: usize,
    pub shots: usize,
    pub degrees_of_freedom: usize,
}
