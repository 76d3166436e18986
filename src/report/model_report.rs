//! Residuals, leave-one-out residuals, summary statistics and flags of one model.

use super::types::{AnglePair, Flag, ModelReport, PerAngle};
use crate::coefficient_set::{CoefficientSet, FitSummary};
use crate::models::{fit_model, parameters_of, Coefficients, ModelFit, ModelId, Obs};

/// |statistic| above which a pose is flagged.
pub const FLAG_THRESHOLD: f64 = 3.0;

fn residual(c: &Coefficients, o: &Obs) -> Option<AnglePair> {
    let (a, b) = c.correct(o.reading_rad.0, o.reading_rad.1)?;
    Some(AnglePair {
        roll_deg: (o.reference_rad.0 - a).to_degrees(),
        pitch_deg: (o.reference_rad.1 - b).to_degrees(),
    })
}

/// RMS and max |·| over the entries of the used poses; `None` if there are none.
pub fn summarize(values: &[Option<AnglePair>], used: &[bool]) -> Option<(PerAngle, PerAngle)> {
    let picked: Vec<&AnglePair> = values
        .iter()
        .zip(used)
        .filter_map(|(v, u)| if *u { v.as_ref() } else { None })
        .collect();
    if picked.is_empty() {
        return None;
    }
    let n = picked.len() as f64;
    let rms =
        |f: fn(&AnglePair) -> f64| (picked.iter().map(|p| f(p).powi(2)).sum::<f64>() / n).sqrt();
    let max = |f: fn(&AnglePair) -> f64| picked.iter().map(|p| f(p).abs()).fold(0.0, f64::max);
    Some((
        PerAngle {
            roll: rms(|p| p.roll_deg),
            pitch: rms(|p| p.pitch_deg),
        },
        PerAngle {
            roll: max(|p| p.roll_deg),
            pitch: max(|p| p.pitch_deg),
        },
    ))
}

fn within(max: &Option<PerAngle>, tol: f64) -> bool {
    max.is_some_and(|m| m.roll <= tol && m.pitch <= tol)
}

/// Flags from studentized residuals when the model has them, else from the ratio of a
/// pose's leave-one-out residual to the RMS of the other poses' leave-one-out residuals.
fn flags(
    fit: &ModelFit,
    loo: &[Option<AnglePair>],
    used_idx: &[usize],
    ids: &[String],
) -> Vec<Flag> {
    let mut out = Vec::new();
    let mut push = |k: usize, angle: &'static str, stat: Option<f64>, test: &'static str| {
        if let Some(s) = stat.filter(|s| s.abs() > FLAG_THRESHOLD) {
            let index = used_idx[k];
            out.push(Flag {
                index,
                pose: ids.get(index).cloned().unwrap_or_default(),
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
    let vals: Vec<Option<AnglePair>> = used_idx.iter().map(|&i| loo[i]).collect();
    let n = vals.iter().flatten().count();
    if n < 3 {
        return out;
    }
    let ss = |f: fn(&AnglePair) -> f64| vals.iter().flatten().map(|p| f(p).powi(2)).sum::<f64>();
    let (ss_r, ss_p) = (ss(|p| p.roll_deg), ss(|p| p.pitch_deg));
    let ratio = |e: f64, total: f64| {
        let rest = (total - e * e) / (n - 1) as f64;
        (rest > 0.0).then(|| e / rest.sqrt())
    };
    for (k, v) in vals.iter().enumerate() {
        if let Some(p) = v {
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
    pub ids: &'a [String],
    pub tolerance_deg: f64,
}

/// Fits `id` to the used observations and reports it over all poses.
pub fn model_report(id: ModelId, poses: &PoseColumns) -> ModelReport {
    let PoseColumns { obs, used, .. } = *poses;
    let used_obs: Vec<Obs> = obs
        .iter()
        .zip(used)
        .filter_map(|(o, u)| if *u { *o } else { None })
        .collect();
    match fit_model(id, &used_obs) {
        Ok(fit) => report_coefficients(id, Some(&fit), &fit.coefficients, poses),
        Err(msg) => ModelReport {
            notes: vec![msg],
            ..empty(id, obs.len())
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
        ids,
        tolerance_deg,
    } = *poses;
    let used_idx: Vec<usize> = (0..obs.len()).filter(|&i| used[i]).collect();
    let corrector = c.corrector();
    let corrected_rad: Vec<Option<(f64, f64)>> = obs
        .iter()
        .map(|o| {
            let o = o.as_ref()?;
            corrector.correct(o.reading_rad.0, o.reading_rad.1)
        })
        .collect();
    let corrected = corrected_rad
        .iter()
        .map(|v| {
            v.map(|(a, b)| AnglePair {
                roll_deg: a.to_degrees(),
                pitch_deg: b.to_degrees(),
            })
        })
        .collect();
    let residuals: Vec<Option<AnglePair>> = obs
        .iter()
        .zip(&corrected_rad)
        .map(|(o, v)| {
            let (o, (a, b)) = (o.as_ref()?, (*v)?);
            Some(AnglePair {
                roll_deg: (o.reference_rad.0 - a).to_degrees(),
                pitch_deg: (o.reference_rad.1 - b).to_degrees(),
            })
        })
        .collect();
    let mut loo_residuals = residuals.clone();
    if let Some(fit) = fit {
        for (k, &i) in used_idx.iter().enumerate() {
            loo_residuals[i] = match (fit.loo.get(k).copied().flatten(), obs[i].as_ref()) {
                (Some(ci), Some(o)) => residual(&ci, o),
                _ => None,
            };
        }
    }
    let stats = summarize(&residuals, used);
    let loo_stats = summarize(&loo_residuals, used);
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
            .map(|f| flags(f, &loo_residuals, &used_idx, ids))
            .unwrap_or_default(),
        residuals,
        loo_residuals,
        notes: fit.map(|f| f.notes.clone()).unwrap_or_default(),
        ..empty(id, obs.len())
    }
}
