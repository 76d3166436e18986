//! Fits the target cannot have. A mounting error is a small rotation: the fitted map from
//! readings to reference angles keeps both axes' senses (no reflection), turns the
//! heading by a few degrees (not a quarter or half turn) and scales each axis by about ±1
//! (never by about 0, nor by several times). A fit that breaks one of these says the data were misread (N and E
//! swapped, the readings' kind, the inclinometer's axes swapped), and such a model never
//! passes and is never recommended; its verdict and the problems say what to check.
//!
//! A sensor really mounted with an axis reversed (or turned round) can be confirmed
//! (`sensor_reversed_confirmed`): a reflection and a half turn are then accepted; a
//! quarter turn and a scale near 0 never are.

use super::types::ModelReport;
use crate::format::fixed;
use crate::message;
use crate::message::Message;
use crate::models::Parameters;
use crate::problem::Problem;

/// The range of |k| a mounted sensor can give: outside it the reading and the reference
/// do not follow each other on that axis (k near 0: the reference barely moves with the
/// reading; k large: the reading barely moves with the reference).
pub const MIN_SCALE: f64 = 0.5;
pub const MAX_SCALE: f64 = 2.0;
/// |ψ| (degrees) from which a heading misalignment is a turn, not a mounting error: closer
/// to a quarter turn than to none.
pub const MAX_HEADING_DEG: f64 = 45.0;

/// Standard error of a scale (k, an entry of K) below which the data determine it well
/// enough to judge; a fit whose scales the poses cannot determine is judged by the
/// degrees-of-freedom and variation rules instead, not here.
pub const DETERMINED_SE: f64 = 0.25;
/// Standard error of ψ (degrees) below which it is judged.
pub const DETERMINED_PSI_SE_DEG: f64 = 10.0;

/// Whether every standard error is known and below `limit`.
fn determined<'a>(se: impl IntoIterator<Item = &'a Option<f64>>, limit: f64) -> bool {
    se.into_iter().all(|s| s.is_some_and(|s| s < limit))
}

/// What is wrong with a fit, if anything.
fn implausible(m: &ModelReport, confirmed: bool) -> Option<Message> {
    let model = m.id.as_str();
    let (scales, det, psi_deg) = match m.parameters.as_ref()? {
        Parameters::M2(p) if determined(&[p.se_k1, p.se_k2], DETERMINED_SE) => {
            ([p.k1, p.k2], p.k1 * p.k2, None)
        }
        Parameters::M3(p) if determined(p.se_K.iter().flatten(), DETERMINED_SE) => (
            [p.K[0][0], p.K[1][1]],
            p.K[0][0] * p.K[1][1] - p.K[0][1] * p.K[1][0],
            Some(p.psi_deg),
        ),
        Parameters::M4(p) if determined(&[p.se_psi_deg], DETERMINED_PSI_SE_DEG) => {
            ([1.0, 1.0], 1.0, Some(p.psi_deg))
        }
        _ => return None,
    };
    let turn = psi_deg.filter(|p| p.abs() >= MAX_HEADING_DEG);
    if let (Some(psi), true) = (turn, det > 0.0) {
        if psi.abs() < 135.0 {
            return Some(message!(
                "implausible_quarter_turn",
                "{model} turns the sensor by ψ = {psi_deg}° about the vertical, about a quarter turn, which no mounting error is: the readings are probably of the other kind (raw tilts θx, θy or angles α′, β′: check \"Readings are\"), the inclinometer's two axes are swapped, or N and E are swapped in the points",
                model,
                psi_deg = fixed(psi, 2)
            ));
        }
        if !confirmed {
            return Some(message!(
                "implausible_half_turn",
                "{model} turns the sensor by ψ = {psi_deg}° about the vertical, about a half turn: both axes read reversed. Check the sensor's mounting and sign settings; if it really is mounted turned round, confirm \"Sensor axis mounted reversed\"",
                model,
                psi_deg = fixed(psi, 2)
            ));
        }
    }
    if let Some((axis, k)) = ["roll", "pitch"]
        .into_iter()
        .zip(scales)
        .find(|(_, k)| !(MIN_SCALE..=MAX_SCALE).contains(&k.abs()))
    {
        return Some(message!(
            "implausible_scale",
            "{model} scales {axis} by {k}, far from the ±1 of a mounted sensor: the reading and the reference do not follow each other on that axis. The readings are probably of the other kind (check \"Readings are\"), the inclinometer's axes swapped, or N and E swapped in the points",
            model,
            axis,
            k = fixed(k, 4)
        ));
    }
    if det < 0.0 && !confirmed {
        let detail = match m.id {
            crate::models::ModelId::M2 => {
                format!("k₁ = {}, k₂ = {}", fixed(scales[0], 4), fixed(scales[1], 4))
            }
            _ => format!("det K = {}", fixed(det, 4)),
        };
        return Some(message!(
            "implausible_mirrored",
            "{model} reflects an axis ({detail}), which a sensor mounted on the target cannot do: N and E are probably swapped in the points (check \"Coordinate columns\" or the file's header), or one sensor axis is reversed (if it really is mounted so, confirm \"Sensor axis mounted reversed\")",
            model,
            detail
        ));
    }
    None
}

/// Marks each model whose fit the target cannot have: it does not pass, its verdict says
/// why, and the reason is a problem of the report.
pub fn check(models: &mut [ModelReport], problems: &mut Vec<Problem>, confirmed: bool) {
    for m in models.iter_mut().filter(|m| m.ok) {
        let Some(why) = implausible(m, confirmed) else {
            continue;
        };
        m.pass = false;
        if let Some(fit) = m.coefficient_set.as_mut().and_then(|s| s.fit.as_mut()) {
            fit.pass = Some(false);
        }
        problems.push(Problem::new(why.clone()));
        m.implausible = Some(why);
    }
}
