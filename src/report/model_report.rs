//! Residuals, leave-one-out residuals, summary statistics, goodness of fit and flags of
//! each model, filled in one pass over the poses for all the models.

use super::accuracy::ChiSquared;
use super::types::{Angle, Flag, ModelReport, OutlierTest, PoseReport, RollPitch};
use crate::files::coefficient_set::{CoefficientSet, FitSummary};
use crate::models::{fit_model, parameters_of, Coefficients, Corrector, ModelFit, ModelId, Obs};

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
    fn add(&mut self, p: &RollPitch) {
        self.n += 1;
        for (j, v) in [p.roll_deg, p.pitch_deg].into_iter().enumerate() {
            self.ss[j] += v * v;
            self.max[j] = self.max[j].max(v.abs());
        }
    }

    /// (RMS, max |·|); `None` without values.
    fn finish(&self) -> Option<(RollPitch, RollPitch)> {
        let rms = |j: usize| (self.ss[j] / self.n as f64).sqrt();
        (self.n > 0).then(|| {
            (
                RollPitch {
                    roll_deg: rms(0),
                    pitch_deg: rms(1),
                },
                RollPitch {
                    roll_deg: self.max[0],
                    pitch_deg: self.max[1],
                },
            )
        })
    }
}

fn within(max: &Option<RollPitch>, tol: f64) -> bool {
    max.is_some_and(|m| m.roll_deg <= tol && m.pitch_deg <= tol)
}

/// Flags from studentized residuals when the model has them, else from the ratio of a
/// pose's leave-one-out residual to the RMS of the other poses' leave-one-out residuals.
fn flags(
    fit: &ModelFit,
    loo: &[Option<RollPitch>],
    loo_stats: &Summary,
    used_idx: &[usize],
    poses: &[PoseReport],
    floor_deg: f64,
) -> Vec<Flag> {
    let mut out = Vec::new();
    let mut push = |k: usize, angle: Angle, stat: Option<f64>, test: OutlierTest| {
        let Some(&index) = used_idx.get(k) else {
            return;
        };
        // A pose predicted by the others to within `floor_deg` is no outlier, whatever
        // the ratio (a fit that is exact to rounding has ratios of rounding noise).
        let off = loo.get(index).copied().flatten().map(|p| match angle {
            Angle::Roll => p.roll_deg,
            Angle::Pitch => p.pitch_deg,
        });
        if off.is_some_and(|v| v.abs() <= floor_deg) {
            return;
        }
        if let Some(s) = stat.filter(|s| s.abs() > FLAG_THRESHOLD) {
            out.push(Flag {
                index,
                pose: poses
                    .get(index)
                    .map(|p| p.id.to_string())
                    .unwrap_or_default(),
                angle,
                statistic: s,
                test,
            });
        }
    };
    if let Some(t) = &fit.studentized {
        for (k, [tr, tp]) in t.iter().enumerate() {
            push(k, Angle::Roll, *tr, OutlierTest::Studentized);
            push(k, Angle::Pitch, *tp, OutlierTest::Studentized);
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
            push(
                k,
                Angle::Roll,
                ratio(p.roll_deg, ss_r),
                OutlierTest::LooRatio,
            );
            push(
                k,
                Angle::Pitch,
                ratio(p.pitch_deg, ss_p),
                OutlierTest::LooRatio,
            );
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
    /// Expected variances (deg²) of each pose's residuals, for the goodness of fit.
    pub var: &'a [[f64; 2]],
    pub tolerance_deg: f64,
    /// A pose whose leave-one-out residual is within this is never flagged, degrees.
    pub flag_floor_deg: f64,
}

/// Fits each model to the used observations and reports them all over all poses, in
/// one pass over the poses (each pose's observation is read once for all the models).
pub fn model_reports(ids: &[ModelId], poses: &PoseColumns) -> Vec<ModelReport> {
    let fits: Vec<Result<ModelFit, crate::message::Message>> = ids
        .iter()
        .map(|&id| fit_model(id, poses.used_obs))
        .collect();
    let subjects: Vec<Subject> = ids
        .iter()
        .zip(&fits)
        .filter_map(|(&id, f)| {
            let fit = f.as_ref().ok()?;
            Some(Subject {
                id,
                fit: Some(fit),
                coefficients: &fit.coefficients,
            })
        })
        .collect();
    let mut reports = report_all(&subjects, poses);
    // The models that could not be fitted, in their places, with the reason.
    for (i, (&id, f)) in ids.iter().zip(&fits).enumerate() {
        if let Err(msg) = f {
            let failed = ModelReport {
                notes: vec![msg.clone()],
                ..empty(id, poses.obs.len())
            };
            reports.insert(i.min(reports.len()), failed);
        }
    }
    reports
}

/// Reports given coefficients (no fit): leave-one-out residuals equal the residuals.
pub fn given_report(c: &Coefficients, poses: &PoseColumns) -> ModelReport {
    let subject = Subject {
        id: c.model(),
        fit: None,
        coefficients: c,
    };
    let mut m = report_all(&[subject], poses)
        .pop()
        .unwrap_or_else(|| empty(c.model(), poses.obs.len()));
    m.parameters = Some(parameters_of(c));
    m
}

fn empty(id: ModelId, n: usize) -> ModelReport {
    ModelReport {
        id,
        name: id.name(),
        ok: false,
        parameters: None,
        parameters_all_poses: None,
        coefficient_set: None,
        corrected: nones(n),
        residuals: nones(n),
        loo_residuals: nones(n),
        rms_deg: None,
        max_abs_deg: None,
        loo_rms_deg: None,
        loo_max_abs_deg: None,
        gof: None,
        gof_per_angle: None,
        parameter_count: id.parameter_count(),
        pass: false,
        cautions: Vec::new(),
        better: None,
        flags: Vec::new(),
        notes: Vec::new(),
        predicted_95_deg: None,
        implausible: None,
        insufficient: None,
        verdict: None,
        noise_check: None,
        more_poses: None,
    }
}

/// `n` times `None`, for the columns of a model that could not be fitted.
fn nones(n: usize) -> Vec<Option<RollPitch>> {
    (0..n).map(|_| None).collect()
}

fn degrees((roll_rad, pitch_rad): (f64, f64)) -> RollPitch {
    RollPitch {
        roll_deg: roll_rad.to_degrees(),
        pitch_deg: pitch_rad.to_degrees(),
    }
}

/// A model to report: its coefficients and, when fitted, its fit.
struct Subject<'a> {
    id: ModelId,
    fit: Option<&'a ModelFit>,
    coefficients: &'a Coefficients,
}

/// One model's per-pose columns and running sums, filled pose by pose.
struct Columns<'a> {
    fit: Option<&'a ModelFit>,
    corrector: Corrector,
    /// The fit's leave-one-out residuals: the k-th used pose has the k-th.
    loo_rad: std::slice::Iter<'a, Option<(f64, f64)>>,
    corrected: Vec<Option<RollPitch>>,
    residuals: Vec<Option<RollPitch>>,
    loo_residuals: Vec<Option<RollPitch>>,
    stats: Summary,
    loo_stats: Summary,
    chi2: ChiSquared,
}

impl<'a> Columns<'a> {
    fn new(s: &Subject<'a>, n: usize) -> Self {
        Columns {
            fit: s.fit,
            corrector: s.coefficients.corrector(),
            loo_rad: s.fit.map(|f| &f.loo_residual_rad[..]).unwrap_or(&[]).iter(),
            corrected: Vec::with_capacity(n),
            residuals: Vec::with_capacity(n),
            loo_residuals: Vec::with_capacity(n),
            stats: Summary::default(),
            loo_stats: Summary::default(),
            chi2: ChiSquared::default(),
        }
    }

    /// The next pose: corrected angles, residual and, for a used pose of a fit, its
    /// leave-one-out residual (without a fit, the residual).
    fn add(&mut self, o: &Option<Obs>, used: bool, var: &[f64; 2]) {
        let c_rad = o.as_ref().and_then(|o| self.corrector.correct_obs(o));
        self.corrected.push(c_rad.map(degrees));
        let r = match (o, c_rad) {
            (Some(o), Some((a, b))) => {
                Some(degrees((o.reference_rad.0 - a, o.reference_rad.1 - b)))
            }
            _ => None,
        };
        self.residuals.push(r);
        let loo = match (self.fit, used) {
            (Some(_), true) => self.loo_rad.next().copied().flatten().map(degrees),
            _ => r,
        };
        if used {
            if let Some(r) = &r {
                self.stats.add(r);
                self.chi2.add(r, var);
            }
            loo.inspect(|l| self.loo_stats.add(l));
        }
        self.loo_residuals.push(loo);
    }

    fn finish(self, s: &Subject, used_idx: &[usize], poses: &PoseColumns) -> ModelReport {
        let tolerance_deg = poses.tolerance_deg;
        let (stats, loo_stats) = (self.stats.finish(), self.loo_stats.finish());
        let max_abs_deg = stats.map(|s| s.1);
        let loo_max_abs_deg = loo_stats.map(|s| s.1);
        let pass = within(&max_abs_deg, tolerance_deg);
        // Given coefficients (no fit) have no parameters fitted to these poses.
        let parameter_count = if s.fit.is_some() {
            s.id.parameter_count()
        } else {
            0
        };
        let gof = self.chi2.goodness_of_fit(parameter_count);
        let mut set = CoefficientSet::from_coefficients(s.coefficients);
        set.tolerance_deg = Some(tolerance_deg);
        set.fit = Some(FitSummary {
            poses: used_idx.len(),
            rms_deg: stats.map(|s| s.0),
            max_abs_deg,
            loo_rms_deg: loo_stats.map(|s| s.0),
            loo_max_abs_deg,
            pass: Some(pass),
            gof: gof.map(|g| g.0),
        });
        ModelReport {
            ok: true,
            gof: gof.map(|g| g.0),
            gof_per_angle: gof.map(|g| g.1),
            parameter_count,
            parameters: s.fit.map(|f| f.parameters.clone()),
            coefficient_set: Some(set),
            rms_deg: stats.map(|s| s.0),
            pass,
            max_abs_deg,
            loo_rms_deg: loo_stats.map(|s| s.0),
            cautions: Vec::new(),
            better: None,
            loo_max_abs_deg,
            flags: s
                .fit
                .map(|f| {
                    flags(
                        f,
                        &self.loo_residuals,
                        &self.loo_stats,
                        used_idx,
                        poses.poses,
                        poses.flag_floor_deg,
                    )
                })
                .unwrap_or_default(),
            corrected: self.corrected,
            residuals: self.residuals,
            loo_residuals: self.loo_residuals,
            notes: s.fit.map(|f| f.notes.clone()).unwrap_or_default(),
            // Every per-pose column is set above.
            ..empty(s.id, 0)
        }
    }
}

/// Reports each subject over all poses, in one pass over the poses.
fn report_all(subjects: &[Subject], poses: &PoseColumns) -> Vec<ModelReport> {
    let n = poses.obs.len();
    let mut columns: Vec<Columns> = subjects.iter().map(|s| Columns::new(s, n)).collect();
    // (A pose without a variance, which `variances` always gives, counts as having none.)
    let no_var = [0.0; 2];
    for (i, (o, &u)) in poses.obs.iter().zip(poses.used).enumerate() {
        let var = poses.var.get(i).unwrap_or(&no_var);
        for c in columns.iter_mut() {
            c.add(o, u, var);
        }
    }
    let used_idx: Vec<usize> = (0..n)
        .filter(|&i| poses.used.get(i) == Some(&true))
        .collect();
    columns
        .into_iter()
        .zip(subjects)
        .map(|(c, s)| c.finish(s, &used_idx, poses))
        .collect()
}
