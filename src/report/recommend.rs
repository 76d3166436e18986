//! Picking a model by honest (leave-one-out) accuracy.

use super::types::ModelReport;
use crate::format::fixed;
use crate::models::ModelId;

/// Relative margin within which a simpler model is preferred.
const SIMPLER_MARGIN: f64 = 0.05;

fn score(m: &ModelReport) -> Option<f64> {
    let r = m.loo_rms_deg?;
    Some((r.roll_deg * r.roll_deg + r.pitch_deg * r.pitch_deg).sqrt())
}

/// The model with the smallest combined leave-one-out RMS `√(roll² + pitch²)`; among
/// models within 5 % of the best, the first (simplest) in the list M0, M1, M4, M2, M3
/// (ordered by number of parameters). A fit the target cannot have, or one the data
/// cannot judge, is never recommended.
pub fn recommend(models: &[ModelReport]) -> Option<(ModelId, crate::message::Message)> {
    use ModelId::*;
    let order = [M0, M1, M4, M2, M3];
    let scored: Vec<(&ModelReport, f64)> = order
        .iter()
        .filter_map(|id| models.iter().find(|m| m.id == *id))
        .filter(|m| m.implausible.is_none() && m.insufficient.is_none())
        .filter_map(|m| Some((m, score(m)?)))
        .collect();
    let best = scored.iter().map(|(_, s)| *s).fold(f64::INFINITY, f64::min);
    if !best.is_finite() {
        return None;
    }
    let (pick, s) = scored
        .iter()
        .find(|(_, s)| *s <= best * (1.0 + SIMPLER_MARGIN) + 1e-12)?;
    let best_model = scored.iter().find(|(_, s2)| *s2 == best).map(|(m, _)| m.id);
    let why = if Some(pick.id) == best_model {
        crate::message!(
            "recommend_best",
            "{model} predicts left-out poses best: leave-one-out RMS {rms_deg}° (roll and pitch combined)",
            model = pick.id,
            rms_deg = fixed(*s, 4)
        )
    } else {
        crate::message!(
            "recommend_simpler",
            "{model} has fewer parameters and predicts left-out poses within 5 % of the best ({best_model}): leave-one-out RMS {rms_deg}° vs {best_rms_deg}°",
            model = pick.id,
            best_model = best_model.map_or("?", ModelId::as_str),
            rms_deg = fixed(*s, 4),
            best_rms_deg = fixed(best, 4)
        )
    };
    Some((pick.id, why))
}
