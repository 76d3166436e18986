//! When a fit is one the target cannot have (see `plausible`), the data set is fitted
//! again as it would read with each setting that commonly misreads it (the readings'
//! kind, N and E, the inclinometer's two axes); a reading that fits far better is said
//! with the numbers, so the user knows which setting to change.

use super::types::{ModelReport, Report, RollPitch};
use crate::dataset::{Dataset, Reading};
use crate::format::fixed;
use crate::message;
use crate::message::Message;
use crate::problem::Problem;

/// Data sets up to this many poses are refitted; larger ones only get the problems of
/// `plausible` (three more fits of a very large set are not worth their time).
pub const MAX_POSES: usize = 20_000;
/// How much smaller the combined RMS of the other reading must be to be said.
const BETTER_BY: f64 = 3.0;

/// One way to misread a data set, and what undoes it.
#[derive(Clone, Copy)]
enum Variant {
    OtherReadingKind,
    NorthEastSwapped,
    AxesSwapped,
}

fn apply(variant: Variant, d: &Dataset) -> Dataset {
    let mut d = d.clone();
    for p in &mut d.poses {
        match variant {
            Variant::OtherReadingKind => {
                p.inclinometer = match p.inclinometer {
                    Reading::Angles {
                        roll_deg,
                        pitch_deg,
                    } => Reading::Tilts {
                        tilt_x_deg: roll_deg,
                        tilt_y_deg: pitch_deg,
                    },
                    Reading::Tilts {
                        tilt_x_deg,
                        tilt_y_deg,
                    } => Reading::Angles {
                        roll_deg: tilt_x_deg,
                        pitch_deg: tilt_y_deg,
                    },
                }
            }
            Variant::NorthEastSwapped => {
                if let Some(r) = &mut p.reflectors {
                    for q in [&mut r.a, &mut r.b, &mut r.c] {
                        q.swap(0, 1);
                    }
                    if let Some(q) = &mut r.d {
                        q.swap(0, 1);
                    }
                }
            }
            Variant::AxesSwapped => {
                p.inclinometer = match p.inclinometer {
                    Reading::Angles {
                        roll_deg,
                        pitch_deg,
                    } => Reading::Angles {
                        roll_deg: pitch_deg,
                        pitch_deg: roll_deg,
                    },
                    Reading::Tilts {
                        tilt_x_deg,
                        tilt_y_deg,
                    } => Reading::Tilts {
                        tilt_x_deg: tilt_y_deg,
                        tilt_y_deg: tilt_x_deg,
                    },
                };
                if let Some(s) = &mut p.reading_stats {
                    s.std_deg.swap(0, 1);
                    s.se_deg.swap(0, 1);
                }
            }
        }
    }
    d
}

fn combined(r: RollPitch) -> f64 {
    r.roll_deg.hypot(r.pitch_deg)
}

/// The plausible model with the smallest combined RMS, and that RMS.
fn best(models: &[ModelReport]) -> Option<(&ModelReport, RollPitch)> {
    models
        .iter()
        .filter(|m| m.ok && m.implausible.is_none())
        .filter_map(|m| Some((m, m.rms_deg?)))
        .min_by(|a, b| combined(a.1).total_cmp(&combined(b.1)))
}

/// What the user is told for a variant that fits better.
/// The best plausible fit as read: its model and RMS per angle, as the messages show them
/// ("–" when there is none).
struct AsRead {
    model: String,
    roll_deg: String,
    pitch_deg: String,
}

fn said(
    variant: Variant,
    d: &Dataset,
    model: &ModelReport,
    rms: RollPitch,
    now: &AsRead,
) -> Message {
    let tilts = d
        .poses
        .iter()
        .any(|p| matches!(p.inclinometer, Reading::Tilts { .. }));
    let (roll_deg, pitch_deg) = (fixed(rms.roll_deg, 4), fixed(rms.pitch_deg, 4));
    match variant {
        Variant::OtherReadingKind if tilts => message!(
            "refit_as_angles",
            "read as angles α′, β′ instead of raw tilts (setting \"Readings are\"), the readings fit {model} with RMS {roll_deg}° roll, {pitch_deg}° pitch (as read, the best fit the target can have, {now_model}, leaves {now_roll_deg}°, {now_pitch_deg}°): change that setting",
            model = model.id,
            roll_deg,
            pitch_deg,
            now_model = &now.model,
            now_roll_deg = &now.roll_deg,
            now_pitch_deg = &now.pitch_deg
        ),
        Variant::OtherReadingKind => message!(
            "refit_as_tilts",
            "read as raw tilts θx, θy instead of angles (setting \"Readings are\"), the readings fit {model} with RMS {roll_deg}° roll, {pitch_deg}° pitch (as read, the best fit the target can have, {now_model}, leaves {now_roll_deg}°, {now_pitch_deg}°): change that setting",
            model = model.id,
            roll_deg,
            pitch_deg,
            now_model = &now.model,
            now_roll_deg = &now.roll_deg,
            now_pitch_deg = &now.pitch_deg
        ),
        Variant::NorthEastSwapped => message!(
            "refit_north_east",
            "with N and E swapped in the points (setting \"Coordinate columns\", or the file's header), the data fit {model} with RMS {roll_deg}° roll, {pitch_deg}° pitch (as read, the best fit the target can have, {now_model}, leaves {now_roll_deg}°, {now_pitch_deg}°): the points are mirrored as read",
            model = model.id,
            roll_deg,
            pitch_deg,
            now_model = &now.model,
            now_roll_deg = &now.roll_deg,
            now_pitch_deg = &now.pitch_deg
        ),
        Variant::AxesSwapped => message!(
            "refit_axes_swapped",
            "with the inclinometer's two axes swapped (its two reading columns exchanged), the data fit {model} with RMS {roll_deg}° roll, {pitch_deg}° pitch (as read, the best fit the target can have, {now_model}, leaves {now_roll_deg}°, {now_pitch_deg}°): the sensor is probably mounted turned by 90°, or its columns are in the other order",
            model = model.id,
            roll_deg,
            pitch_deg,
            now_model = &now.model,
            now_roll_deg = &now.roll_deg,
            now_pitch_deg = &now.pitch_deg
        ),
    }
}

/// Adds a problem for each misreading that fits far better than the data as read, when a
/// model of `report` is implausible; then no model is recommended (the report's
/// `recommendation` says why). `fit` computes a report without this diagnosis.
pub fn diagnose(dataset: &Dataset, report: &mut Report, fit: impl Fn(&Dataset) -> Report) {
    if dataset.poses.len() > MAX_POSES || report.models.iter().all(|m| m.implausible.is_none()) {
        return;
    }
    let current = best(&report.models);
    let now = match current {
        Some((m, r)) => AsRead {
            model: m.id.as_str().to_string(),
            roll_deg: fixed(r.roll_deg, 4),
            pitch_deg: fixed(r.pitch_deg, 4),
        },
        None => AsRead {
            model: "–".into(),
            roll_deg: "–".into(),
            pitch_deg: "–".into(),
        },
    };
    let limit = current.map_or(f64::INFINITY, |(_, r)| combined(r) / BETTER_BY);
    let has_reflectors = dataset.poses.iter().any(|p| p.reflectors.is_some());
    let mut misread = false;
    for variant in [
        Variant::OtherReadingKind,
        Variant::NorthEastSwapped,
        Variant::AxesSwapped,
    ] {
        if matches!(variant, Variant::NorthEastSwapped) && !has_reflectors {
            continue;
        }
        let other = fit(&apply(variant, dataset));
        if let Some((m, r)) = best(&other.models).filter(|(_, r)| combined(*r) < limit) {
            let msg = said(variant, dataset, m, r, &now);
            report.problems.push(Problem::new(msg));
            misread = true;
        }
    }
    if misread {
        // Any model "predicts best" only among misread data: none is suggested.
        report.recommended = None;
        report.recommendation = Some(message!(
            "recommend_none_misread",
            "no model is suggested: the data fit far better read with another setting (see the problems)"
        ));
    }
}
