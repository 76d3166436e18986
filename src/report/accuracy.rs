//! Goodness of fit against the expected noise, and whether the tolerance is measurable.

use super::types::{Accuracy, ModelReport, PoseReport, RollPitch};
use crate::format::{fixed, num};
use crate::stats::median;

/// Per-pose expected variance (deg²) of roll and pitch residuals: reference σ² +
/// inclinometer σ², where a pose averaged from repeated readings uses the standard
/// error of its mean (raw-tilt σ taken as the angle σ) instead of the inclinometer σ.
pub fn variances(poses: &[PoseReport], incl_sigma_deg: f64) -> Vec<[f64; 2]> {
    poses
        .iter()
        .map(|p| {
            // Reading columns are (α′, β′), or (θx, θy) for tilts: roll comes from θy.
            let (roll_col, pitch_col) = if p.tilts.is_some() { (1, 0) } else { (0, 1) };
            let incl = match p.reading_stats {
                Some(st) if st.count >= 2 => {
                    [st.se_deg[roll_col].powi(2), st.se_deg[pitch_col].powi(2)]
                }
                _ => [incl_sigma_deg * incl_sigma_deg; 2],
            };
            match p.reference_sigma_deg {
                Some(s) => [s.roll_deg.powi(2) + incl[0], s.pitch_deg.powi(2) + incl[1]],
                None => incl,
            }
        })
        .collect()
}

/// Sums of squared residuals over their expected variances (from [`variances`]) over
/// the poses in use, per angle: χ² of roll and of pitch. `None` when a pose in use has
/// no positive variance (then there is no goodness of fit).
#[derive(Default)]
pub struct ChiSquared {
    chi: [f64; 2],
    n: usize,
    undefined: bool,
}

impl ChiSquared {
    /// Adds a pose in use: its residual (degrees) and expected variances (deg²).
    pub fn add(&mut self, r: &RollPitch, v: &[f64; 2]) {
        if v[0] <= 0.0 || v[1] <= 0.0 {
            self.undefined = true;
        }
        self.chi[0] += r.roll_deg.powi(2) / v[0];
        self.chi[1] += r.pitch_deg.powi(2) / v[1];
        self.n += 1;
    }

    /// Goodness of fit `√(χ²/ν)` over both angles (ν = 2n − parameters) and per angle
    /// (ν = n − parameters/2), for a model with `parameters` fitted parameters; `None`
    /// without degrees of freedom.
    pub fn goodness_of_fit(&self, parameters: usize) -> Option<(f64, RollPitch)> {
        let p = parameters as f64;
        let nu_all = 2.0 * self.n as f64 - p;
        let nu_angle = self.n as f64 - p / 2.0;
        if self.undefined || nu_all <= 0.0 || nu_angle <= 0.0 {
            return None;
        }
        Some((
            ((self.chi[0] + self.chi[1]) / nu_all).sqrt(),
            RollPitch {
                roll_deg: (self.chi[0] / nu_angle).sqrt(),
                pitch_deg: (self.chi[1] / nu_angle).sqrt(),
            },
        ))
    }
}

/// The median reference σ over the used poses (`None` when no pose has one) and the σ
/// per angle the settings predict for a pose's residual: √(reference σ² + inclinometer σ²).
pub fn expected_sigma(poses: &[PoseReport], incl_sigma_deg: f64) -> (Option<RollPitch>, RollPitch) {
    let (mut roll, mut pitch) = (
        Vec::with_capacity(poses.len()),
        Vec::with_capacity(poses.len()),
    );
    for s in poses
        .iter()
        .filter(|p| p.used)
        .filter_map(|p| p.reference_sigma_deg)
    {
        roll.push(s.roll_deg);
        pitch.push(s.pitch_deg);
    }
    let reference = match (median(&mut roll), median(&mut pitch)) {
        (Some(roll), Some(pitch)) => Some(RollPitch {
            roll_deg: roll,
            pitch_deg: pitch,
        }),
        _ => None,
    };
    let (rr, rp) = reference.map_or((0.0, 0.0), |r| (r.roll_deg, r.pitch_deg));
    let expected = RollPitch {
        roll_deg: (rr * rr + incl_sigma_deg * incl_sigma_deg).sqrt(),
        pitch_deg: (rp * rp + incl_sigma_deg * incl_sigma_deg).sqrt(),
    };
    (reference, expected)
}

/// With the verdict's own error model ([`super::verdict::noise_terms`],
/// [`super::verdict::parameters_part`]) and the residual scatter of `best`: the number of
/// poses that would show the tolerance (the parameters' part shrinking as 1/n), or `None`
/// when no number can: the reading's own noise and the scatter the settings do not explain
/// already reach the tolerance (within 1.96 × the inclinometer σ `incl_sigma_deg` no
/// number ever can).
pub fn poses_to_show(
    best: Option<&ModelReport>,
    n: usize,
    tolerance_deg: f64,
    expected: RollPitch,
    incl_sigma_deg: f64,
    weights: &super::verdict::Weights,
) -> Option<f64> {
    let m = best?;
    if tolerance_deg <= super::verdict::Z95 * incl_sigma_deg {
        return None;
    }
    let p = m.parameter_count as f64 / 2.0;
    let rms = m.rms_deg?;
    let e = super::verdict::explained(m, expected, incl_sigma_deg);
    let terms = |rms: f64, e: f64| {
        super::verdict::scatter(rms, p, n)
            .map(|s| super::verdict::noise_terms(s, p, n as f64, e, incl_sigma_deg))
    };
    let (roll, pitch) = (
        terms(rms.roll_deg, e.roll_deg)?,
        terms(rms.pitch_deg, e.pitch_deg)?,
    );
    let part = super::verdict::parameters_part([roll.1, pitch.1], p, n as f64, weights.of(m.id));
    let mut needed: f64 = p + 1.0;
    for ((misfit2, _, estimated), part) in [roll, pitch].into_iter().zip(part) {
        // The verdict's terms (Student's factor at the poses so far: it shrinks with
        // more, so this errs on the side of more poses), the parameters' part shrinking
        // as 1/n, against the normal's 95 % of the mean variance.
        let k2 = (super::verdict::quantile(estimated, p, n as f64) / super::verdict::Z95).powi(2);
        let room =
            ((tolerance_deg / super::verdict::Z95).powi(2) - incl_sigma_deg * incl_sigma_deg) / k2
                - misfit2;
        if room <= 0.0 {
            return None;
        }
        needed = needed.max(part * n as f64 / room);
    }
    Some(needed.ceil())
}

/// The noise budget against the tolerance. The tolerance can be shown when the settings
/// say so (3σ within it) or when the residuals do (a plausible model's 95 % within it);
/// "not measurable" is said only when neither can, with what would.
pub fn accuracy(
    poses: &[PoseReport],
    models: &[ModelReport],
    incl_sigma_deg: f64,
    tolerance_deg: f64,
    weights: &super::verdict::Weights,
) -> Accuracy {
    let (reference, expected) = expected_sigma(poses, incl_sigma_deg);
    let worst = expected.roll_deg.max(expected.pitch_deg);
    let by_settings = 3.0 * worst <= tolerance_deg;
    let plausible = || {
        models
            .iter()
            .filter(|m| m.ok && m.implausible.is_none() && m.insufficient.is_none())
    };
    let best = plausible()
        .filter_map(|m| Some((m, m.predicted_95_deg?)))
        .min_by(|a, b| {
            a.1.roll_deg
                .max(a.1.pitch_deg)
                .total_cmp(&b.1.roll_deg.max(b.1.pitch_deg))
        });
    let by_data =
        best.is_some_and(|(_, p)| p.roll_deg <= tolerance_deg && p.pitch_deg <= tolerance_deg);
    let used = poses.iter().filter(|p| p.used).count();
    // Fitted models, none of which can give a verdict: nothing can show the tolerance.
    let judged = best.is_some() || !models.iter().any(|m| m.ok);
    let message = match (reference, by_settings, by_data) {
        // Nothing to judge yet (a log whose plateaus are not paired with the poses, texts
        // still being typed): not "angles given directly".
        _ if used == 0 => crate::message!(
            "accuracy_no_poses",
            "No usable pose yet (a reference and a reading of one pose, paired; see the problems): the accuracy is judged once there is one."
        ),
        _ if !judged => crate::message!(
            "accuracy_no_verdict",
            "Not measurable with these data: no model can show the tolerance {tolerance_deg}° (see the problems: too few poses, poses that do not tilt the target, or fits the target cannot have); the settings predict σ ≈ {roll_deg}° roll, {pitch_deg}° pitch per pose.",
            tolerance_deg = num(tolerance_deg),
            roll_deg = fixed(expected.roll_deg, 4),
            pitch_deg = fixed(expected.pitch_deg, 4)
        ),
        (None, _, _) => crate::message!(
            "accuracy_reference_unknown",
            "Reference σ unknown (angles given directly); with the inclinometer σ of {inclinometer_sigma_deg}° alone, 3σ = {three_sigma_deg}° against the tolerance {tolerance_deg}°.",
            inclinometer_sigma_deg = num(incl_sigma_deg),
            three_sigma_deg = fixed(3.0 * worst, 4),
            tolerance_deg = num(tolerance_deg)
        ),
        (Some(_), true, _) => crate::message!(
            "accuracy_measurable",
            "Measurable: the expected noise (reference and inclinometer) is σ ≈ {roll_deg}° roll, {pitch_deg}° pitch; 3σ fits within the tolerance {tolerance_deg}°.",
            roll_deg = fixed(expected.roll_deg, 4),
            pitch_deg = fixed(expected.pitch_deg, 4),
            tolerance_deg = num(tolerance_deg)
        ),
        (Some(_), false, true) => crate::message!(
            "accuracy_shown_by_data",
            "The survey settings predict σ ≈ {roll_deg}° roll, {pitch_deg}° pitch per pose, 3σ beyond the tolerance {tolerance_deg}°, but a corrected reading errs by less than one pose's reference (its noise is averaged over the poses): the data show the tolerance, and the verdict rests on them.",
            roll_deg = fixed(expected.roll_deg, 4),
            pitch_deg = fixed(expected.pitch_deg, 4),
            tolerance_deg = num(tolerance_deg)
        ),
        (Some(_), false, false) => {
            let best_deg = best.map_or("–".to_string(), |(_, p)| {
                format!("±{}°", fixed(p.roll_deg.max(p.pitch_deg), 4))
            });
            let sigma_deg = fixed(tolerance_deg / super::verdict::Z95, 4);
            match poses_to_show(
                best.map(|b| b.0),
                used,
                tolerance_deg,
                expected,
                incl_sigma_deg,
                weights,
            ) {
                Some(poses) => crate::message!(
                    "accuracy_needs_poses",
                    "Not measurable yet: neither the settings (σ ≈ {roll_deg}° roll, {pitch_deg}° pitch per pose, 3σ beyond the tolerance {tolerance_deg}°) nor the residuals (the best model's 95 %: {best_deg}) show the tolerance. With this scatter, about {poses} poses in all would.",
                    roll_deg = fixed(expected.roll_deg, 4),
                    pitch_deg = fixed(expected.pitch_deg, 4),
                    tolerance_deg = num(tolerance_deg),
                    best_deg,
                    poses = num(poses)
                ),
                None => crate::message!(
                    "accuracy_not_measurable",
                    "Not measurable: neither the settings (σ ≈ {roll_deg}° roll, {pitch_deg}° pitch per pose, 3σ beyond the tolerance {tolerance_deg}°) nor the residuals (the best model's 95 %: {best_deg}) can show the tolerance, and more poses cannot: the noise of each pose must fall below {sigma_deg}°, by a more precise reference (a closer station, a more precise total station) or a more precise inclinometer.",
                    roll_deg = fixed(expected.roll_deg, 4),
                    pitch_deg = fixed(expected.pitch_deg, 4),
                    tolerance_deg = num(tolerance_deg),
                    best_deg,
                    sigma_deg
                ),
            }
        }
    };
    Accuracy {
        reference_sigma_deg: reference,
        inclinometer_sigma_deg: incl_sigma_deg,
        expected_sigma_deg: expected,
        measurable: judged && (by_settings || by_data),
        message,
        random_part: None,
    }
}
