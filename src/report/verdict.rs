//! One verdict per model: what its coefficients achieve on a corrected reading (95 %)
//! against the tolerance, and whether the scatter agrees with the instrument σ settings.

use super::types::{ModelReport, PerAngle};
use crate::message;
use crate::text::fixed;

/// The 95 % quantile of a normal error, in σ.
const Z95: f64 = 1.96;
/// Goodness of fit beyond which (or below whose inverse) the σ settings and the scatter
/// disagree.
const FACTOR: f64 = 3.0;

/// `1.96·s·√(1 + p/n)` per angle; `None` unless n > p.
fn predicted(rms: f64, parameters_per_angle: f64, n: usize) -> Option<f64> {
    let n = n as f64;
    (n > parameters_per_angle && rms.is_finite()).then(|| {
        Z95 * rms
            * (n / (n - parameters_per_angle)).sqrt()
            * (1.0 + parameters_per_angle / n).sqrt()
    })
}

/// Fills `predicted_95_deg`, `verdict` and `noise_check` of every fitted model; `n` is the
/// number of poses used.
pub fn judge(models: &mut [ModelReport], n: usize, tolerance_deg: f64) {
    for m in models.iter_mut().filter(|m| m.ok) {
        let Some(rms) = m.rms_deg else { continue };
        let p = m.parameter_count as f64 / 2.0;
        let (Some(roll), Some(pitch)) = (predicted(rms.roll, p, n), predicted(rms.pitch, p, n))
        else {
            continue;
        };
        m.predicted_95_deg = Some(PerAngle { roll, pitch });
        let (r, pi, tol) = (
            fixed(roll, 4),
            fixed(pitch, 4),
            crate::text::num(tolerance_deg),
        );
        m.verdict = Some(if roll <= tolerance_deg && pitch <= tolerance_deg {
            message!(
                "verdict_within",
                "{model} corrects a reading to ±{roll_deg}° roll and ±{pitch_deg}° pitch (95 %): within the tolerance {tolerance_deg}°",
                model = m.id,
                roll_deg = r,
                pitch_deg = pi,
                tolerance_deg = tol
            )
        } else {
            message!(
                "verdict_beyond",
                "{model} corrects a reading to ±{roll_deg}° roll and ±{pitch_deg}° pitch (95 %): beyond the tolerance {tolerance_deg}°",
                model = m.id,
                roll_deg = r,
                pitch_deg = pi,
                tolerance_deg = tol
            )
        });
        let Some(gof) = m.gof.filter(|g| g.is_finite() && *g > 0.0) else {
            continue;
        };
        let sigma = fixed(roll.max(pitch) / Z95, 4);
        m.noise_check = if gof < 1.0 / FACTOR {
            Some(message!(
                "noise_pessimistic",
                "the residuals are {factor}× smaller than the σ settings predict (goodness of fit {gof}): the data support about {sigma_deg}° per corrected reading, so the reference or inclinometer σ settings are too pessimistic; lower them to what the instruments achieve",
                factor = fixed(1.0 / gof, 1),
                gof = fixed(gof, 2),
                sigma_deg = sigma
            ))
        } else if gof > FACTOR {
            Some(message!(
                "noise_optimistic",
                "the residuals are {factor}× larger than the σ settings predict (goodness of fit {gof}): the model misses something systematic, or the instruments are less precise than set (the data show about {sigma_deg}° per corrected reading)",
                factor = fixed(gof, 1),
                gof = fixed(gof, 2),
                sigma_deg = sigma
            ))
        } else {
            None
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_prediction_widens_for_few_poses_and_many_parameters() {
        // n = 10, p = 2: 1.96 · 0.01 · √(10/8) · √(1.2).
        let want = 1.96 * 0.01 * (10.0f64 / 8.0).sqrt() * 1.2f64.sqrt();
        assert!((predicted(0.01, 2.0, 10).unwrap() - want).abs() < 1e-15);
        assert!(predicted(0.01, 2.0, 2).is_none());
        assert!(predicted(0.01, 0.0, 5).unwrap() - 1.96 * 0.01 < 1e-15);
    }
}
