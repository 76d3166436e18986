//! Residuals, leave-one-out residuals, summary statistics and flags of one model.

use super::types::{AnglePair, Flag, ModelReport, PerAngle, PoseReport};
use crate::coefficient_set::{CoefficientSet, FitSummary};
use crate::models::{fit_model, parameters_of, Coefficients, ModelFit, ModelId, Obs};

/// |statistic| above which a pose is flagged.
pub const FLAG_THRESHOLD: f64 = 3.0;

/// Running RMS and max |·| of roll and pitch values.
#[derive(Default)]
struct Summary {
    n: usize,
    ss: [f64; 2],
    max: [f64; 2],
}

impl Summary {
    fn add(&mut self, p: &AnglePair) {
        self.n += 1;
        for (j, v) in [p.roll_deg, p.pitch_deg].into_iter().enumerate() {
            self.ss[j] += v * v;
            // A comparison, not f64::max (a call in wasm); values are finite.
            if v.abs() > self.max[j] {
                self.max[j] = v.abs();
            }
        }
    }

    /// (RMS, max |·|); `None` without values.
    fn finish(&self) -> Option<(PerAngle, PerAngle)> {
        let rms = |j: usize| (self.ss[j] / self.n as f64).sqrt();
        (self.n > 0).then(|| {
            (
                PerAngle {
                    roll: rms(0),
                    pitch: rms(1),
                },
                PerAngle {
                    roll: self.max[0],
                    pitch: self.max[1],
                },
            )
        })
    }
}

fn within(max: &Option<PerAngle>, tol: f64) -> bool {
    max.is_some_and(|m| m.roll <= tol && m.pitch <= tol)
}

/// Flags from studentized residuals when the model has them, else from the ratio of a
/// pose's leave-one-out residual to the RMS of the other poses' leave-one-out residuals.
fn flags(
    fit: &ModelFit,
    loo: &[Option<AnglePair>],
    loo_stats: &Summary,
    used_idx: &[usize],
    poses: &[PoseReport],
) -> Vec<Flag> {
    let mut out = Vec::new();
    let mut push = |k: usize, angle: &'static str, stat: Option<f64>, test: &'static str| {
        if let Some(s) = stat.filter(|s| s.abs() > FLAG_THRESHOLD) {
            let index = used_idx[k];
            out.push(Flag {
                index,
                pose: poses.get(index).map(|p| p.id.clone()).unwrap_or_default(),
                angle,
                statistic: s,
                test,
            });
        }
    };
    if let Some(t) = &fit.studentized {
        for (k, [tr, tp]) in t.iter().enumerate() {
            push(k, "roll", *tr, "studentized");
            push(k, "pitch", *tp, "studentized");
        }
        return out;
    }
    // Sums of squares over the used poses' leave-one-out residuals (from the pass
    // that built them).
    let (n, [ss_r, ss_p]) = (loo_stats.n, loo_stats.ss);
    if n < 3 {
        return out;
    }
    let ratio = |e: f64, total: f64| {
        let rest = (total - e * e) / (n - 1) as f64;
        (rest > 0.0).then(|| e / rest.sqrt())
    };
    for (k, &i) in used_idx.iter().enumerate() {
        if let Some(p) = &loo[i] {
            push(k, "roll", ratio(p.roll_deg, ss_r), "loo_ratio");
            push(k, "pitch", ratio(p.pitch_deg, ss_p), "loo_ratio");
        }
    }
    out
}

/// The evaluated poses every model is reported over (one entry per pose).
pub struct PoseColumns<'a> {
    pub obs: &'a [Option<Obs>],
    pub used: &'a [bool],
    /// The observations of the used poses, in order.
    pub used_obs: &'a [Obs],
    /// The pose reports (for the ids of flagged poses).
    pub poses: &'a [PoseReport],
    pub tolerance_deg: f64,
}

/// Fits `id` to the used observations and reports it over all poses.
pub fn model_report(id: ModelId, poses: &PoseColumns) -> ModelReport {
    match fit_model(id, poses.used_obs) {
        Ok(fit) => report_coefficients(id, Some(&fit), &fit.coefficients, poses),
        Err(msg) => ModelReport {
            notes: vec![msg],
            ..empty(id, poses.obs.len())
        },
    }
}

/// Reports given coefficients (no fit): leave-one-out residuals equal the residuals.
pub fn given_report(c: &Coefficients, poses: &PoseColumns) -> ModelReport {
    let mut m = report_coefficients(c.model(), None, c, poses);
    m.parameters = Some(parameters_of(c));
    m.parameter_count = 0;
    m
}

fn empty(id: ModelId, n: usize) -> ModelReport {
    ModelReport {
        id: id.as_str(),
        name: id.name(),
        ok: false,
        parameters: None,
        parameters_all_poses: None,
        coefficient_set: None,
        corrected: vec![None; n],
        residuals: vec![None; n],
        loo_residuals: vec![None; n],
        rms_deg: None,
        max_abs_deg: None,
        loo_rms_deg: None,
        loo_max_abs_deg: None,
        gof: None,
        gof_per_angle: None,
        parameter_count: id.parameter_count(),
        pass: false,
        loo_pass: false,
        flags: Vec::new(),
        notes: Vec::new(),
    }
}

fn pair_of(p: Option<PerAngle>) -> Option<[f64; 2]> {
    p.map(|v| [v.roll, v.pitch])
}

fn report_coefficients(
    id: ModelId,
    fit: Option<&ModelFit>,
    c: &Coefficients,
    poses: &PoseColumns,
) -> ModelReport {
    let PoseColumns {
        obs,
        used,
        poses: pose_reports,
        tolerance_deg,
        ..
    } = *poses;
    let used_idx: Vec<usize> = (0..obs.len()).filter(|&i| used[i]).collect();
    let corrector = c.corrector();
    let n = obs.len();
    let (mut corrected, mut residuals, mut loo_residuals) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    // One pass: corrected angles, residuals and, for used poses of a fit, the
    // leave-one-out residuals (the k-th used pose has the k-th refit).
    let mut k = 0;
    let (mut stats, mut loo_stats) = (Summary::default(), Summary::default());
    for (o, &u) in obs.iter().zip(used) {
        let c_rad = o.as_ref().and_then(|o| corrector.correct_obs(o));
        corrected.push(c_rad.map(|(a, b)| AnglePair {
            roll_deg: a.to_degrees(),
            pitch_deg: b.to_degrees(),
        }));
        let r = match (o, c_rad) {
            (Some(o), Some((a, b))) => Some(AnglePair {
                roll_deg: (o.reference_rad.0 - a).to_degrees(),
                pitch_deg: (o.reference_rad.1 - b).to_degrees(),
            }),
            _ => None,
        };
        residuals.push(r);
        let loo = match (fit, u) {
            (Some(fit), true) => {
                k += 1;
                fit.loo_residual_rad
                    .get(k - 1)
                    .copied()
                    .flatten()
                    .map(|(a, b)| AnglePair {
                        roll_deg: a.to_degrees(),
                        pitch_deg: b.to_degrees(),
                    })
            }
            _ => r,
        };
        if u {
            r.inspect(|r| stats.add(r));
            loo.inspect(|l| loo_stats.add(l));
        }
        loo_residuals.push(loo);
    }
    let loo_sums = loo_stats;
    let (stats, loo_stats) = (stats.finish(), loo_sums.finish());
    let max_abs_deg = stats.map(|s| s.1);
    let loo_max_abs_deg = loo_stats.map(|s| s.1);
    let pass = within(&max_abs_deg, tolerance_deg);
    let mut set = CoefficientSet::from_coefficients(c);
    set.tolerance_deg = Some(tolerance_deg);
    set.fit = Some(FitSummary {
        poses: used_idx.len(),
        rms_deg: pair_of(stats.map(|s| s.0)),
        max_abs_deg: pair_of(max_abs_deg),
        loo_rms_deg: pair_of(loo_stats.map(|s| s.0)),
        loo_max_abs_deg: pair_of(loo_max_abs_deg),
        pass: Some(pass),
        gof: None,
    });
    ModelReport {
        ok: true,
        parameters: fit.map(|f| f.parameters.clone()),
        coefficient_set: Some(set),
        corrected,
        rms_deg: stats.map(|s| s.0),
        pass,
        max_abs_deg,
        loo_rms_deg: loo_stats.map(|s| s.0),
        loo_pass: within(&loo_max_abs_deg, tolerance_deg),
        loo_max_abs_deg,
        flags: fit
            .map(|f| flags(f, &loo_residuals, &loo_sums, &used_idx, pose_reports))
            .unwrap_or_default(),
        residuals,
        loo_residuals,
        notes: fit.map(|f| f.notes.clone()).unwrap_or_default(),
        // Every per-pose column is set above.
        ..empty(id, 0)
    }
}
