//! The page state carried by a share link (and by autosave), validated before use.
//!
//! The page serialises this object to JSON, compresses it (deflate-raw) and writes it
//! base64url-encoded into the URL fragment as `#v1.<payload>`. On opening, the payload
//! is size-capped before and after decompression, parsed, and checked here.

use crate::coefficient_set::CoefficientSet;
use crate::input::TextOptions;
use crate::message;
use crate::message::Message;

/// Current state version.
pub const STATE_VERSION: u32 = 1;
/// Largest accepted text field, characters (about 20 000 poses of reflectors).
pub const MAX_TEXT_CHARS: usize = 2_000_000;
/// Largest accepted pose-id list.
pub const MAX_EXCLUDED: usize = 100_000;

/// The page state.
/// Every member is optional in JSON (defaults: empty texts, default options).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ShareState {
    /// State version, 1.
    pub v: u32,
    /// `"fit"`, `"verify"` or `"apply"`.
    pub mode: String,
    pub points: String,
    pub readings: String,
    pub references: String,
    pub options: TextOptions,
    /// Model shown in the residual table.
    pub model: String,
    /// Whether the user picked it (else the recommended model is shown).
    pub model_chosen: bool,
    /// Coefficient set for verify/apply.
    pub coefficients: Option<CoefficientSet>,
    /// Readings to correct (apply mode).
    pub apply_text: String,
    /// `"en"` or `"zh-CN"`.
    pub lang: String,
    /// Job and instrument identifiers.
    pub instruments: crate::coefficient_set::Instruments,
    /// What the readings to correct hold, and their unit (apply mode).
    pub apply_kind: crate::input::ReadingKind,
    pub apply_unit: crate::input::units::AngleUnit,
}

/// Checks a decoded state; `Err` says why it is refused.
pub fn validate_state(s: &ShareState) -> Result<(), Message> {
    if s.v != STATE_VERSION {
        return Err(message!(
            "state_version",
            "link version {version} is not supported (this page reads version {supported})",
            version = s.v,
            supported = STATE_VERSION
        ));
    }
    if !matches!(s.mode.as_str(), "" | "fit" | "verify" | "apply") {
        return Err(message!(
            "state_mode",
            "unknown mode '{mode}'",
            mode = s.mode.chars().take(20).collect::<String>()
        ));
    }
    if !matches!(s.lang.as_str(), "" | "en" | "zh-CN") {
        return Err(message!("state_language", "unknown language"));
    }
    if !s.model.is_empty() && crate::models::ModelId::parse(&s.model).is_none() {
        return Err(message!("state_model", "unknown model"));
    }
    for (name, t) in [
        ("points", &s.points),
        ("readings", &s.readings),
        ("references", &s.references),
        ("apply_text", &s.apply_text),
    ] {
        if t.chars().count() > MAX_TEXT_CHARS {
            return Err(message!(
                "state_text_too_long",
                "{name} is too long for a link",
                name
            ));
        }
    }
    let i = &s.instruments;
    if [
        &i.site,
        &i.survey_date,
        &i.inclinometer,
        &i.total_station,
        &i.target,
        &i.operator,
        &i.notes,
    ]
    .iter()
    .any(|t| t.chars().count() > 1000)
    {
        return Err(message!(
            "state_instrument_too_long",
            "an instrument identifier is too long"
        ));
    }
    if s.options.excluded.len() > MAX_EXCLUDED {
        return Err(message!(
            "state_too_many_excluded",
            "too many excluded poses"
        ));
    }
    if let Some(c) = &s.coefficients {
        c.coefficients().map_err(|e| e.within("coefficients"))?;
    }
    Ok(())
}
