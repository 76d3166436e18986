//! One verdict per model: what its coefficients achieve on a corrected reading (95 %)
//! against the tolerance, and one sentence reconciling the noise the residuals show with
//! the noise the survey and inclinometer settings predict (the verdict trusts the
//! residuals: they are what the instruments achieved on this calibration).

use super::types::{ModelReport, RollPitch};
use crate::format::fixed;
use crate::message;

pub use crate::stats::{mixture_95, t95, Z95};

/// Each model's leverage weights at points spread over the calibrated range
/// ([`crate::models::leverage::grid_weights`]), computed once per report.
pub struct Weights(Vec<(crate::models::ModelId, Option<Vec<Weight>>)>);

/// `w[a][b]`: the share of angle b's variance per pose in angle a's parameters' part.
pub type Weight = [[f64; 2]; 2];

impl Weights {
    /// The weights of every model at the used poses' readings (radians).
    pub fn over_range(readings_rad: &[(f64, f64)]) -> Weights {
        Weights(
            crate::models::ModelId::ALL
                .iter()
                .map(|&id| (id, crate::models::leverage::grid_weights(id, readings_rad)))
                .collect(),
        )
    }

    /// The weights of `id` at each point of the range (`None`: not determined).
    pub fn grid_of(&self, id: crate::models::ModelId) -> Option<&[[[f64; 2]; 2]]> {
        self.0
            .iter()
            .find(|(m, _)| *m == id)
            .and_then(|(_, w)| w.as_deref())
    }

    /// Their mean over the range (`None`: not determined; the parameters' part is then
    /// p/n).
    pub fn of(&self, id: crate::models::ModelId) -> Option<[[f64; 2]; 2]> {
        let at = self.grid_of(id)?;
        let g = at.len() as f64;
        let mut mean = [[0.0; 2]; 2];
        for w in at {
            for (m, v) in mean.iter_mut().flatten().zip(w.iter().flatten()) {
                *m += v / g;
            }
        }
        Some(mean)
    }
}

/// Goodness of fit beyond which (or below whose inverse) the σ settings and the scatter
/// disagree.
const FACTOR: f64 = 3.0;

/// The residual scatter `s = RMS·√(n/(n − p))` of one angle; `None` unless n > p.
pub fn scatter(rms: f64, parameters_per_angle: f64, n: usize) -> Option<f64> {
    let n = n as f64;
    (n > parameters_per_angle && rms.is_finite())
        .then(|| rms * (n / (n - parameters_per_angle)).sqrt())
}

/// The 95 % error of one corrected reading on one angle, degrees: `1.96·√(σ_incl² + m² +
/// σ²·p/n)`, σ² the noise per pose (the settings' e² when the scatter is within chance of
/// it, else s²), with s the residual scatter ([`scatter`]) of n poses, p/n the parameters' mean
/// leverage, σ_incl the σ of one reading (its own noise in use) and m² the scatter the
/// σ per pose `expected` (reference and inclinometer, see [`explained`]) does not explain,
/// counted as an error of every corrected reading (a misfit, or instruments less precise
/// than set): what s² exceeds beyond what chance gives 95 % of the time with n − p
/// degrees of freedom (`s² − e²·χ²₀.₉₅(ν)/ν`, the quantile by Wilson and Hilferty's
/// cube-root formula), else 0. The reference's own noise is not an error of a corrected reading: it enters through
/// the parameters only. The planner (`src/plan`) predicts the same quantity. When nothing
/// but the reading's own noise is explained (`e` = σ_incl: the reference's σ unknown, or
/// settings the residuals contradict) all the scatter counts: `1.96·s·√(1 + p/n)`. For
/// M4, whose ψ is shared by the angles, `σ²·p/n` is [`parameters_part`]'s instead.
///
/// This is the form with the parameters' mean leverage p/n at the poses themselves; the
/// verdict averages the leverage over the calibrated range instead ([`Weights`]), and takes
/// Student's quantile ([`t95`]) where the noise comes from the residuals.
#[cfg(test)]
pub fn corrected_95(s: f64, p: f64, n: f64, expected: f64, incl_sigma: f64) -> f64 {
    let (misfit2, per_pose2, _) = noise_terms(s, p, n, expected, incl_sigma);
    Z95 * (incl_sigma * incl_sigma + misfit2 + per_pose2 * p / n).sqrt()
}

/// The terms of [`corrected_95`] that do not shrink with the parameters' leverage: `(m²,
/// σ², estimated)`, the unexplained scatter and the noise per pose, degrees², and whether
/// they are the residuals' estimate (true) or the settings' (false).
pub fn noise_terms(s: f64, p: f64, n: f64, expected: f64, incl_sigma: f64) -> (f64, f64, bool) {
    let nu = (n - p).max(1.0);
    let h = 2.0 / (9.0 * nu);
    let chance = (1.0 - h + 1.645 * h.sqrt()).powi(3);
    // Scatter within chance of the settings: their σ is the better estimate of the noise
    // per pose (not itself a noisy estimate from n − p residuals); beyond it, the data's.
    if expected <= incl_sigma {
        // Nothing but the reading's own noise is explained (the reference's σ unknown, or
        // settings the residuals contradict): all the rest of the scatter counts.
        ((s * s - incl_sigma * incl_sigma).max(0.0), s * s, true)
    } else if s * s > expected * expected * chance {
        ((s * s - expected * expected * chance).max(0.0), s * s, true)
    } else {
        (0.0, expected * expected, false)
    }
}

/// The 95 % error of a corrected reading per angle over the calibrated range, degrees:
/// at each point of the range the error is normal with variance `σ_incl² + k²·(m² + Σ_b
/// w[a][b]·σ_b²)` (`terms`: each angle's `(m², σ², estimated)` from [`noise_terms`]), and
/// the 95 % is that mixture's ([`mixture_95`]). `k = t95(n − p)/1.96` where the noise is
/// the residuals' estimate (Student's quantile for what n − p residuals estimate; the
/// reading's own σ is the setting's), else 1. Without weights (parameters not
/// determined): the mean leverage p/n.
pub fn corrected_95_over_range(
    terms: [(f64, f64, bool); 2],
    p: f64,
    n: f64,
    incl2: f64,
    grid: Option<&[[[f64; 2]; 2]]>,
) -> [f64; 2] {
    let per_pose = [terms[0].1, terms[1].1];
    [0, 1].map(|a| {
        let (misfit2, _, estimated) = terms[a];
        let k2 = (quantile(estimated, p, n) / Z95).powi(2);
        let variances: Vec<f64> = match grid {
            Some(g) => g
                .iter()
                .map(|w| incl2 + k2 * (misfit2 + w[a][0] * per_pose[0] + w[a][1] * per_pose[1]))
                .collect(),
            None => vec![incl2 + k2 * (misfit2 + per_pose[a] * p / n)],
        };
        mixture_95(&variances).unwrap_or(f64::NAN)
    })
}

/// The 95 % quantile for noise terms (`estimated`: from n − p residuals).
pub fn quantile(estimated: bool, p: f64, n: f64) -> f64 {
    if estimated {
        t95(n - p)
    } else {
        Z95
    }
}

/// The parameters' part of a corrected reading's variance per angle, degrees², from each
/// angle's noise per pose `per_pose2`: with the model's leverage weights over the
/// calibrated range ([`Weights`], `Σ_b w[a][b]·σ_b²`; M4's ψ is shared by both angles,
/// the others' parameters belong to one angle each), else `σ²·p/n`.
pub fn parameters_part(
    per_pose2: [f64; 2],
    p: f64,
    n: f64,
    weights: Option<[[f64; 2]; 2]>,
) -> [f64; 2] {
    match weights {
        Some(w) => [0, 1].map(|a| w[a][0] * per_pose2[0] + w[a][1] * per_pose2[1]),
        None => per_pose2.map(|v| v * p / n),
    }
}

/// The σ per pose, per angle, that the verdict takes as explained by the instruments: the
/// settings' (reference and inclinometer) where the model's residuals agree with them
/// (goodness of fit within a factor 3 on that angle), else the inclinometer σ alone, so
/// that all the scatter counts as an error of a corrected reading. Settings the residuals
/// contradict cannot say which part of the scatter is the reference's: the reading's own
/// noise may be in it (a pessimistic survey σ would otherwise hide a noisy inclinometer).
pub fn explained(m: &ModelReport, expected: RollPitch, incl_sigma_deg: f64) -> RollPitch {
    let agrees = |g: f64| g.is_finite() && (1.0 / FACTOR..=FACTOR).contains(&g);
    let pick = |g: Option<f64>, e: f64| {
        if g.is_some_and(agrees) {
            e
        } else {
            incl_sigma_deg
        }
    };
    RollPitch::new(
        pick(m.gof_per_angle.map(|g| g.roll_deg), expected.roll_deg),
        pick(m.gof_per_angle.map(|g| g.pitch_deg), expected.pitch_deg),
    )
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
    weights: &Weights,
) {
    let floor = Z95 * incl_sigma_deg;
    for m in models.iter_mut().filter(|m| m.ok) {
        let Some(rms) = m.rms_deg else { continue };
        let p = m.parameter_count as f64 / 2.0;
        let explained = explained(m, expected, incl_sigma_deg);
        let (Some(s_roll), Some(s_pitch)) =
            (scatter(rms.roll_deg, p, n), scatter(rms.pitch_deg, p, n))
        else {
            if let Some(why) = &m.insufficient {
                m.verdict = Some(insufficient_verdict(m.id.as_str(), why));
            }
            continue;
        };
        let nf = n as f64;
        // The parameters' part over the calibrated range (M4's ψ mixes both angles'
        // noise), and Student's quantile where the noise is the residuals'.
        let r = noise_terms(s_roll, p, nf, explained.roll_deg, incl_sigma_deg);
        let q = noise_terms(s_pitch, p, nf, explained.pitch_deg, incl_sigma_deg);
        let incl2 = incl_sigma_deg * incl_sigma_deg;
        let [roll, pitch] = corrected_95_over_range(
            [(r.0, r.1, r.2), (q.0, q.1, q.2)],
            p,
            nf,
            incl2,
            // A given set (verify) has no parameters fitted to these poses: no part.
            weights.grid_of(m.id).filter(|_| m.parameter_count > 0),
        );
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
    fn the_prediction_is_the_reading_noise_the_unexplained_scatter_and_the_parameters() {
        // n = 10, p = 2, RMS 0.01: s = 0.01·√(10/8).
        let s = scatter(0.01, 2.0, 10).unwrap();
        assert!((s - 0.01 * 1.25f64.sqrt()).abs() < 1e-15);
        assert!(scatter(0.01, 2.0, 2).is_none());
        // The reference's σ unknown (the settings explain σ_incl only): the scatter beyond
        // it counts whole, which is 1.96·s·√(1 + p/n).
        let incl = 0.005;
        let old = 1.96 * s * 1.2f64.sqrt();
        assert!((corrected_95(s, 2.0, 10.0, incl, incl) - old).abs() < 1e-15);
        // The settings explain all of it (reference σ 0.02° per pose, the scatter within
        // chance): the reading's own noise and the parameters' part, with the settings' σ.
        let e = (0.02f64.powi(2) + incl * incl).sqrt();
        let want = 1.96 * (incl * incl + e * e * 0.2).sqrt();
        assert!((corrected_95(s, 2.0, 10.0, e, incl) - want).abs() < 1e-15);
        // A scatter far beyond them (0.1°, ν = 8: χ²₀.₉₅/ν ≈ 1.94 by the cube-root formula,
        // tables 1.938): the excess beyond chance counts, with the data's σ.
        let big = 0.1;
        let h = 2.0f64 / 72.0;
        let chance = (1.0 - h + 1.645 * h.sqrt()).powi(3);
        assert!((chance - 1.938).abs() < 0.01, "{chance}");
        let want = 1.96 * (incl * incl + big * big - e * e * chance + big * big * 0.2).sqrt();
        assert!((corrected_95(big, 2.0, 10.0, e, incl) - want).abs() < 1e-15);
        // Never below 1.96 × the reading's own σ.
        assert!(corrected_95(0.0, 2.0, 10.0, e, incl) >= 1.96 * incl - 1e-15);
    }
}
