//! The page state carried by a share link (and by autosave), validated before use.
//!
//! The page serialises this object to JSON, compresses it (deflate-raw) and writes it
//! base64url-encoded into the URL fragment as `#v1.<payload>`. On opening, the payload
//! is size-capped before and after decompression, parsed, and checked here.

use crate::files::coefficient_set::CoefficientSet;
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
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct ShareState {
    /// State version, 1.
    pub v: u32,
    /// `"fit"`, `"verify"`, `"apply"` or `"plan"`.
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
    /// The coefficient box as typed when it does not hold a coefficient set (`{}`, a
    /// half-pasted file): kept, so that a restore gives it back.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub coefficients_text: String,
    /// Readings to correct (apply mode).
    pub apply_text: String,
    /// `"en"` or `"zh-CN"`.
    pub lang: String,
    /// Job and instrument identifiers.
    pub instruments: crate::files::coefficient_set::Instruments,
    /// What the readings to correct hold, and their unit (apply mode); `null`: as the
    /// coefficient set says.
    pub apply_kind: Option<crate::readings::ReadingKind>,
    pub apply_unit: Option<crate::text::units::AngleUnit>,
    /// The Plan mode's form (`null` until it is first used).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan: Option<crate::plan::PlanParams>,
    /// The station distances the Plan mode's plot compares, metres (at most 3).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub plan_distances_m: Vec<f64>,
}

/// Longest job or instrument field, characters.
pub const MAX_FIELD_CHARS: usize = 1000;

/// Makes a decoded state usable field by field: what a field cannot hold is set right
/// and said (`the notes were longer than 1,000 characters and were cut`), the rest is
/// kept as it was. `Err` only for a state no field of which can be trusted (a version
/// this page does not read). A state that needs no repair gives no message: that is
/// the rule for links, which are made only from such a state.
pub fn repair_state(s: &mut ShareState) -> Result<Vec<Message>, Message> {
    if s.v != STATE_VERSION {
        return Err(message!(
            "state_version",
            "link version {version} is not supported (this page reads version {supported})",
            version = s.v,
            supported = STATE_VERSION
        ));
    }
    let mut said = Vec::new();
    if !matches!(s.mode.as_str(), "" | "fit" | "verify" | "apply" | "plan") {
        said.push(message!(
            "state_mode_repaired",
            "the mode '{mode}' is unknown: Fit is shown",
            mode = s.mode.chars().take(20).collect::<String>()
        ));
        s.mode = "fit".into();
    }
    if !matches!(s.lang.as_str(), "" | "en" | "zh-CN") {
        said.push(message!(
            "state_language_repaired",
            "the language is unknown: this page's is used"
        ));
        s.lang.clear();
    }
    if !s.model.is_empty() && crate::models::ModelId::parse(&s.model).is_none() {
        said.push(message!(
            "state_model_repaired",
            "the model shown is unknown: M2 is shown"
        ));
        s.model.clear();
    }
    for (name, t) in [
        ("points", &mut s.points),
        ("readings", &mut s.readings),
        ("references", &mut s.references),
        ("apply_text", &mut s.apply_text),
    ] {
        let chars = t.chars().count();
        if chars > MAX_TEXT_CHARS {
            said.push(message!(
                "state_text_dropped",
                "the {name} ({chars} characters) were longer than the {max} a saved state or link holds, and were not kept",
                name,
                chars,
                max = MAX_TEXT_CHARS
            ));
            t.clear();
        }
    }
    let i = &mut s.instruments;
    for (name, t) in [
        ("site", &mut i.site),
        ("survey date", &mut i.survey_date),
        ("inclinometer", &mut i.inclinometer),
        ("total station", &mut i.total_station),
        ("target", &mut i.target),
        ("operator", &mut i.operator),
        ("notes", &mut i.notes),
    ] {
        if t.chars().count() > MAX_FIELD_CHARS {
            said.push(message!(
                "state_field_cut",
                "the {name} field was longer than {max} characters and was cut",
                name,
                max = MAX_FIELD_CHARS
            ));
            *t = t.chars().take(MAX_FIELD_CHARS).collect();
        }
    }
    if s.plan_distances_m.len() > 3
        || s.plan_distances_m
            .iter()
            .any(|d| !(d.is_finite() && *d > 0.0 && *d < 10_000.0))
    {
        said.push(message!(
            "state_plan_distances_repaired",
            "the plan's station distances were not up to three positive distances: 20, 50 and 100 m are used"
        ));
        s.plan_distances_m.clear();
    }
    if s.plan
        .as_ref()
        .and_then(|p| p.tilts_deg.as_ref())
        .is_some_and(|t| t.len() > crate::plan::POSES_LIMIT)
        || s.plan.as_ref().is_some_and(|p| p.curve_poses.len() > 200)
    {
        said.push(message!(
            "state_plan_repaired",
            "the plan held more than 10000 tilts or 200 curve points: its form is reset"
        ));
        s.plan = None;
    }
    if s.options.excluded.len() > MAX_EXCLUDED {
        said.push(message!(
            "state_excluded_cut",
            "more than {max} poses were excluded: the first {max} are kept",
            max = MAX_EXCLUDED
        ));
        s.options.excluded.truncate(MAX_EXCLUDED);
    }
    if let Some(c) = &s.coefficients {
        if let Err(e) = c.coefficients() {
            said.push(message!(
                "state_coefficients_kept_as_text",
                "the coefficient box did not hold a usable coefficient set ({why}): kept as text",
                why = e.message
            ));
            s.coefficients = None;
        }
    }
    Ok(said)
}

/// Checks a decoded state as a link must be: `Err` with the first thing
/// [`repair_state`] would have to set right (a link is made only from a state that needs
/// nothing).
pub fn validate_state(s: &ShareState) -> Result<(), Message> {
    match repair_state(&mut s.clone())?.into_iter().next() {
        Some(m) => Err(m),
        None => Ok(()),
    }
}
