//! Mirrored data: N and E swapped (or a left-handed file) reflects the scene, which a
//! linear model absorbs as a scale near −1 on an axis (M2's k, M3's K diagonal) and then
//! may even pass. Said beside the model and in the problems, unless the user has
//! confirmed that the sensor really is mounted with an axis reversed.

use super::types::ModelReport;
use crate::message;
use crate::models::Parameters;
use crate::problem::Problem;

/// |scale + 1| below which a scale counts as −1.
const NEAR: f64 = 0.2;

/// The axes (`"roll"`, `"pitch"`) whose fitted scale is near −1.
fn reversed_axes(p: &Parameters) -> Vec<&'static str> {
    let scales = match p {
        Parameters::M2(m) => [m.k1, m.k2],
        Parameters::M3(m) => [m.K[0][0], m.K[1][1]],
        _ => return Vec::new(),
    };
    ["roll", "pitch"]
        .into_iter()
        .zip(scales)
        .filter(|(_, k)| (k + 1.0).abs() < NEAR)
        .map(|(a, _)| a)
        .collect()
}

/// Adds the warning to each model whose scale is near −1, and once to `problems`.
pub fn warn(models: &mut [ModelReport], problems: &mut Vec<Problem>, confirmed: bool) {
    if confirmed {
        return;
    }
    let mut any = false;
    for m in models.iter_mut() {
        let Some(p) = &m.parameters else { continue };
        let axes = reversed_axes(p);
        if axes.is_empty() {
            continue;
        }
        any = true;
        m.notes.push(match axes.as_slice() {
            ["roll"] => message!(
                "mirrored_roll",
                "mirrored: the fitted scale of roll is near −1 — N and E swapped, or the sensor's roll axis mounted reversed; check before using"
            ),
            ["pitch"] => message!(
                "mirrored_pitch",
                "mirrored: the fitted scale of pitch is near −1 — N and E swapped, or the sensor's pitch axis mounted reversed; check before using"
            ),
            _ => message!(
                "mirrored_both",
                "mirrored: the fitted scales of roll and pitch are near −1 — the sensor mounted turned round, or the coordinates reflected; check before using"
            ),
        });
    }
    if any {
        problems.push(Problem::new(message!(
            "mirrored_data",
            "mirrored: a model fits a scale near −1 — N and E swapped, or the sensor axis mounted reversed; check before using (if the sensor really is mounted reversed, confirm it in the settings)"
        )));
    }
}
