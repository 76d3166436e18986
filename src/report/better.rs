//! Advice over all models: a model that fails while another valid model passes on the
//! same poses is told what the passing one found that it cannot model, before any "more
//! poses" (which do not cure a misfit, and are then not advised for it).

use super::types::ModelReport;
use crate::format::fixed;
use crate::message;
use crate::message::Message;
use crate::models::{ModelId, Parameters};

/// A turn about the vertical counts as found when |ψ| exceeds twice its standard error
/// and this many degrees.
const PSI_FOUND_DEG: f64 = 0.05;
/// A scale counts as found when |k − 1| exceeds twice its standard error and this.
const SCALE_FOUND: f64 = 0.002;

/// Fills `better` of each failing valid model when another valid model passes, and
/// clears its `more_poses`.
pub fn advise(models: &mut [ModelReport]) {
    let valid = |m: &ModelReport| m.ok && m.implausible.is_none() && m.insufficient.is_none();
    // The passing valid model with the smallest 95 %.
    let Some(best) = models
        .iter()
        .filter(|m| valid(m) && m.pass)
        .filter_map(|m| Some((m, m.predicted_95_deg?)))
        .min_by(|a, b| {
            a.1.roll_deg
                .max(a.1.pitch_deg)
                .total_cmp(&b.1.roll_deg.max(b.1.pitch_deg))
        })
        .map(|(m, p)| (m.id, p, m.parameters.clone()))
    else {
        return;
    };
    let (id, p95, params) = best;
    for m in models.iter_mut().filter(|m| valid(m) && !m.pass) {
        m.better = Some(advice(m.id, id, p95, params.as_ref()));
        m.more_poses = None;
    }
}

/// What `better` found that `model` cannot model, with its 95 %.
fn advice(
    model: ModelId,
    better: ModelId,
    p95: crate::angles::RollPitch,
    params: Option<&Parameters>,
) -> Message {
    let turns = |id: ModelId| matches!(id, ModelId::M3 | ModelId::M4);
    let scales = |id: ModelId| matches!(id, ModelId::M2 | ModelId::M3);
    let (roll, pitch) = (fixed(p95.roll_deg, 4), fixed(p95.pitch_deg, 4));
    let psi = params.and_then(|p| match p {
        Parameters::M4(q) => Some((q.psi_deg, q.se_psi_deg)),
        Parameters::M3(q) => Some((q.psi_deg, None)),
        _ => None,
    });
    if let Some((psi, se)) = psi.filter(|_| turns(better) && !turns(model)) {
        let found = psi.abs() > PSI_FOUND_DEG && se.is_none_or(|s| psi.abs() > 2.0 * s);
        if found {
            return message!(
                "better_model_turn",
                "the sensor is turned ψ = {psi_deg}° about the vertical: {better} passes ±{roll_deg}° roll, ±{pitch_deg}° pitch (95 %) on these poses; {model} cannot model a turn. Show {better}; more poses would not make {model} pass",
                psi_deg = fixed(psi, 2),
                better,
                roll_deg = roll,
                pitch_deg = pitch,
                model
            );
        }
    }
    if let Some(Parameters::M2(q)) = params.filter(|_| scales(better) && !scales(model)) {
        let off = |k: f64, se: Option<f64>| {
            (k - 1.0).abs() > SCALE_FOUND && se.is_none_or(|s| (k - 1.0).abs() > 2.0 * s)
        };
        if off(q.k1, q.se_k1) || off(q.k2, q.se_k2) {
            return message!(
                "better_model_scale",
                "the sensor's scales differ from 1 (k₁ = {k1}, k₂ = {k2}): {better} passes ±{roll_deg}° roll, ±{pitch_deg}° pitch (95 %) on these poses; {model} has no scale. Show {better}; more poses would not make {model} pass",
                k1 = fixed(q.k1, 4),
                k2 = fixed(q.k2, 4),
                better,
                roll_deg = roll,
                pitch_deg = pitch,
                model
            );
        }
    }
    message!(
        "better_model",
        "{better} passes ±{roll_deg}° roll, ±{pitch_deg}° pitch (95 %) on these poses, where {model} does not: {model} misses something {better} models. Show {better}",
        better,
        roll_deg = roll,
        pitch_deg = pitch,
        model
    )
}
