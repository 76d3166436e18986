//! The data set: poses with reflector coordinates or reference angles, and readings.
//!
//! This is the JS API's `dataset` object. Coordinates are `[E, N, H]` in metres
//! (engineering frame X, Y, Z: right-handed, Z up); angles in degrees.

use serde::{Deserialize, Deserializer, Serialize};

/// A full data set.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct Dataset {
    /// The poses, in the order the report lists them.
    pub poses: Vec<PoseInput>,
    /// Pass/fail tolerance on max |residual|, degrees, > 0; default 0.02°.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance_deg: Option<f64>,
    /// Which frame turns reflectors into the reference: `"three_point"` (default) or
    /// `"four_point"` (least-squares plane of a, b, c, d).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<FrameKind>,
}

/// Reference frame construction.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum FrameKind {
    /// `x̂ = unit(b − a)`, `ŷ = unit((c − a) × (b − a))`, `ẑ = x̂ × ŷ`.
    #[default]
    ThreePoint,
    /// Plane of a, b, c, d by SVD, x̂ from a→b projected into it.
    FourPoint,
}

/// One pose of the test frame.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PoseInput {
    /// Pose identifier (a string; numbers are accepted and turned into strings).
    #[serde(deserialize_with = "id_from_string_or_number")]
    pub id: String,
    /// Reflector coordinates `[E, N, H]` in metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reflectors: Option<Reflectors>,
    /// Reference angles given directly (instead of reflectors), degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference: Option<ReferenceAngles>,
    /// The inclinometer reading.
    pub inclinometer: Reading,
    /// Left out of every fit when true.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub excluded: bool,
}

/// Reflectors a, b, c (and optionally d) on the front screen, `[E, N, H]` in metres.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct Reflectors {
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub c: [f64; 3],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub d: Option<[f64; 3]>,
}

/// Reference roll α and pitch β in degrees.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct ReferenceAngles {
    /// α, roll about the target X axis, degrees, |α| < 90.
    pub roll_deg: f64,
    /// β, pitch about the target Y axis, degrees.
    pub pitch_deg: f64,
}

/// An inclinometer reading, either as angles α′, β′ or as raw axis tilts θx, θy.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Reading {
    /// α′ (roll) and β′ (pitch) in degrees, already in the paper's decomposition.
    Angles { roll_deg: f64, pitch_deg: f64 },
    /// Raw tilts of the sensitive axes against the horizontal, degrees, |θ| < 90:
    /// `α′ = θy`, `β′ = −asin(sin θx / cos θy)`.
    Tilts { tilt_x_deg: f64, tilt_y_deg: f64 },
}

fn id_from_string_or_number<'de, D: Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Id {
        S(String),
        N(f64),
    }
    Ok(match Id::deserialize(d)? {
        Id::S(s) => s,
        Id::N(n) => format!("{n}"),
    })
}
