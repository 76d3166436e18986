//! One verdict per model: what its coefficients achieve on a corrected reading (95 %)
//! against the tolerance, and one sentence reconciling the noise the residuals show with
//! the noise the survey and inclinometer settings predict (the verdict trusts the
//! residuals: they are what the instruments achieved on this calibration).

use super::types::{ModelReport, RollPitch};
use crate::format::fixed;
use crate::message;

/// The 95 % quantile of a normal error, in σ.
pub const Z95: f64 = 1.96;
/// Goodness of fit beyond which (or below whose inverse) the σ settings and the scatter
/// disagree.
const FACTOR: f64 = 3.0;

/// The residual scatter `s = RMS·√(n/(n − p))` of one angle; `None` unless n > p.
pub fn scatter(rms: f64, parameters_per_angle: f64, n: usize) -> Option<f64> {
    let n = n as f64;
    (n > parameters_per_angle && rms.is_finite())
        .then(|| rms * (n / (n - parameters_per_angle)).sqrt())
}

/// `1.96·s·√(1 + p/n)` per angle, s from [`scatter`] (p/n the mean leverage of the
/// parameters); `None` unless n > p.
fn predicted(rms: f64, parameters_per_angle: f64, n: usize) -> Option<f64> {
    let n = n as f64;
    (n > parameters_per_angle && rms.is_finite()).then(|| {
        Z95 * rms
            * (n / (n - parameters_per_angle)).sqrt()
            * (1.0 + parameters_per_angle / n).sqrt()
    })
}

/// Fills `predicted_95_deg`, `verdict` and `noise_check` of every fitted model; `n` is the
/// number of poses used, `expected` the σ per angle the settings predict for a pose's
/// residual (reference and inclinometer), `incl_sigma_deg` the σ of one reading: a
/// corrected reading is never better than that, so the 95 % is never below
/// 1.96 × it.
pub fn judge(
    models: &mut [ModelReport],
    n: usize,
    tolerance_deg: f64,
    expected: RollPitch,
    incl_sigma_deg: f64,
) {
    let floor = Z95 * incl_sigma_deg;
    for m in models.iter_mut().filter(|m| m.ok) {
        let Some(rms) = m.rms_deg else { continue };
        let p = m.parameter_count as f64 / 2.0;
        let (Some(roll), Some(pitch)) = (
            predicted(rms.roll_deg, p, n),
            predicted(rms.pitch_deg, p, n),
        ) else {
            if let Some(why) = &m.insufficient {
                m.verdict = Some(insufficient_verdict(m.id.as_str(), why));
            }
            continue;
        };
        let (roll, pitch) = (roll.max(floor), pitch.max(floor));
        m.predicted_95_deg = Some(RollPitch {
            roll_deg: roll,
            pitch_deg: pitch,
        });
        let (r, pi, tol) = (
            fixed(roll, 4),
            fixed(pitch, 4),
            crate::format::num(tolerance_deg),
        );
        m.verdict = Some(if let Some(why) = &m.insufficient {
            insufficient_verdict(m.id.as_str(), why)
        } else if m.implausible.is_some() {
            message!(
                "verdict_implausible",
                "{model} is a fit the target cannot have (see its problem): no pass, whatever its residuals (±{roll_deg}° roll, ±{pitch_deg}° pitch, 95 %)",
                model = m.id,
                roll_deg = r,
                pitch_deg = pi
            )
        } else if roll <= tolerance_deg && pitch <= tolerance_deg {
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
        let (Some(per), Some(s_roll), Some(s_pitch)) = (
            m.gof_per_angle,
            scatter(rms.roll_deg, p, n),
            scatter(rms.pitch_deg, p, n),
        ) else {
            continue;
        };
        // Per angle: the residual scatter against the settings' σ for that angle (their
        // ratio is the angle's goodness of fit); the angle furthest from 1 decides.
        let (high, low) = (
            per.roll_deg.max(per.pitch_deg),
            per.roll_deg.min(per.pitch_deg),
        );
        let (data_roll_deg, data_pitch_deg) = (fixed(s_roll, 4), fixed(s_pitch, 4));
        let (settings_roll_deg, settings_pitch_deg) =
            (fixed(expected.roll_deg, 4), fixed(expected.pitch_deg, 4));
        let gof = fixed(gof, 2);
        m.noise_check = Some(if high > FACTOR {
            message!(
                "noise_optimistic",
                "The residuals scatter σ ≈ {data_roll_deg}° roll, {data_pitch_deg}° pitch; the survey and inclinometer settings predict σ ≈ {settings_roll_deg}°, {settings_pitch_deg}° per pose (goodness of fit {gof}, up to {factor}× on one angle): the verdict trusts the residuals; the model misses something systematic, or the instruments are less precise than set",
                data_roll_deg,
                data_pitch_deg,
                settings_roll_deg,
                settings_pitch_deg,
                gof,
                factor = fixed(high, 1)
            )
        } else if low < 1.0 / FACTOR {
            message!(
                "noise_pessimistic",
                "The residuals scatter σ ≈ {data_roll_deg}° roll, {data_pitch_deg}° pitch; the survey and inclinometer settings predict σ ≈ {settings_roll_deg}°, {settings_pitch_deg}° per pose (goodness of fit {gof}, down to 1/{factor} on one angle): the verdict trusts the residuals, which are what the instruments achieved; the σ settings are too pessimistic (lower them to the instruments' real precision)",
                data_roll_deg,
                data_pitch_deg,
                settings_roll_deg,
                settings_pitch_deg,
                gof,
                factor = fixed(1.0 / low, 1)
            )
        } else {
            message!(
                "noise_agrees",
                "The residuals scatter σ ≈ {data_roll_deg}° roll, {data_pitch_deg}° pitch; the survey and inclinometer settings predict σ ≈ {settings_roll_deg}°, {settings_pitch_deg}° per pose (goodness of fit {gof}): the two agree, and the verdict rests on the residuals",
                data_roll_deg,
                data_pitch_deg,
                settings_roll_deg,
                settings_pitch_deg,
                gof
            )
        });
    }
}

/// The verdict of a model whose data cannot show one.
fn insufficient_verdict(model: &str, _why: &crate::message::Message) -> crate::message::Message {
    message!(
        "verdict_insufficient",
        "{model}: no verdict, these data cannot show one (see its problem)",
        model
    )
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
