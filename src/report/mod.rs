//! Report assembly: `calibrate(dataset) → report`.

use crate::message;
mod accuracy;
mod alternatives;
mod as_you_go;
mod better;
mod insufficient;
mod model_report;
mod plausible;
mod poses;
mod recommend;
pub mod settings;
pub mod types;
mod verdict;

pub use model_report::FLAG_THRESHOLD;
pub use settings::{
    DEFAULT_INCLINOMETER_SIGMA_DEG, DEFAULT_RIGID_TOLERANCE_MM, DEFAULT_TOLERANCE_DEG,
};
pub use types::*;

use crate::dataset::Dataset;
use crate::files::coefficient_set::{CoefficientSet, ReadingConvention};
use crate::models::ModelId;
use crate::problem::{Input, Problem};
use crate::quality::rigid::pair_distances;
use crate::readings::ReadingKind;
use crate::text::units::AngleUnit;

/// Poses evaluated once, shared by [`calibrate`] and [`verify`].
struct Evaluated {
    cfg: settings::Resolved,
    poses: Vec<PoseReport>,
    obs: Vec<Option<crate::models::Obs>>,
    used: Vec<bool>,
    /// The observations of the used poses, in order.
    used_obs: Vec<crate::models::Obs>,
    /// Usable whether or not excluded by the user.
    usable: Vec<bool>,
    problems: Vec<Problem>,
}

impl Evaluated {
    /// The columns the models are reported over, with `var` from
    /// [`accuracy::variances`].
    fn columns<'a>(&'a self, var: &'a [[f64; 2]]) -> model_report::PoseColumns<'a> {
        model_report::PoseColumns {
            obs: &self.obs,
            used: &self.used,
            used_obs: &self.used_obs,
            poses: &self.poses,
            var,
            tolerance_deg: self.cfg.tolerance_deg,
            flag_floor_deg: flag_floor(self.cfg.inclinometer_sigma_deg),
        }
    }
}

/// The smallest residual a flag can be about: one reading's own σ, and never below the
/// 0.0001° the report shows (half of it: what rounds to 0.0000 is no outlier).
fn flag_floor(inclinometer_sigma_deg: f64) -> f64 {
    inclinometer_sigma_deg.max(0.00005)
}

fn evaluate(dataset: &Dataset) -> Evaluated {
    let mut problems = Vec::new();
    let cfg = settings::resolve(&dataset.settings, &mut problems);
    let n = dataset.poses.len();
    let ids: Vec<&str> = dataset.poses.iter().map(|p| &*p.id).collect();
    let mut seen = std::collections::HashSet::with_capacity(n);
    let first: Vec<bool> = ids.iter().map(|id| seen.insert(*id)).collect();
    let mut pose_reports = Vec::with_capacity(n);
    let mut obs = Vec::with_capacity(n);
    let mut usable = Vec::with_capacity(n);
    let mut used = Vec::with_capacity(n);
    let mut used_obs = Vec::with_capacity(n);
    // Reflector distances for the rigid-target check, while the pose is at hand.
    let mut dists = Vec::with_capacity(n);
    for (pose, &first) in dataset.poses.iter().zip(&first) {
        let (mut report, o) = poses::evaluate_pose(pose, &cfg);
        usable.push(o.is_some() && first);
        if !first {
            report.problems.push(message!(
                "pose_id_duplicate",
                "duplicate pose id: this pose is left out"
            ));
            report.used = false;
        }
        for msg in &report.problems {
            crate::problem::push_bounded(&mut problems, Problem::at_pose(&pose.id, msg.clone()));
        }
        dists.push(
            match (pose.reflectors_in_use(), report.reference.is_some()) {
                (Some(f), true) => pair_distances(&[Some(f.a), Some(f.b), Some(f.c), f.d]),
                _ => [f64::NAN; 6],
            },
        );
        used.push(report.used);
        if let (true, Some(o)) = (report.used, o) {
            used_obs.push(o);
        }
        pose_reports.push(report);
        obs.push(o);
    }
    rigid(
        &dists,
        &mut pose_reports,
        cfg.rigid_tolerance_mm,
        &mut problems,
    );
    Evaluated {
        cfg,
        poses: pose_reports,
        obs,
        used,
        used_obs,
        usable,
        problems,
    }
}

/// `recommend_model`: the models were fitted to these poses (calibrate), not given (verify).
fn finish(mut e: Evaluated, mut models: Vec<ModelReport>, recommend_model: bool) -> Report {
    plausible::check(
        &mut models,
        &mut e.problems,
        e.cfg.sensor_reversed_confirmed,
    );
    let used = e.used.iter().filter(|u| **u).count();
    let (_, expected) = accuracy::expected_sigma(&e.poses, e.cfg.inclinometer_sigma_deg);
    let span = insufficient::reference_span(&e.poses);
    for m in models.iter_mut().filter(|m| m.ok) {
        if let Some(why) = insufficient::why(m, used, span, recommend_model) {
            m.pass = false;
            if let Some(fit) = m.coefficient_set.as_mut().and_then(|s| s.fit.as_mut()) {
                fit.pass = Some(false);
            }
            // Said once when it is the data's, not the model's (the span).
            if !e.problems.iter().any(|p| p.message == why.message) {
                e.problems.push(Problem::new(why.clone()));
            }
            m.insufficient = Some(why);
        }
    }
    let readings: Vec<(f64, f64)> = e.used_obs.iter().map(|o| o.reading_rad).collect();
    let weights = verdict::Weights::over_range(&readings);
    verdict::judge(
        &mut models,
        used,
        e.cfg.tolerance_deg,
        expected,
        e.cfg.inclinometer_sigma_deg,
        &weights,
    );
    as_you_go::fill(
        &mut models,
        &e.poses,
        used,
        e.cfg.tolerance_deg,
        expected,
        e.cfg.inclinometer_sigma_deg,
        &weights,
    );
    // One verdict rule for a fit and for a given set (verify: no parameters fitted to
    // these poses, its 95 % from the residuals' scatter beyond what the reference and the
    // inclinometer explain).
    one_verdict(&mut models, e.cfg.tolerance_deg);
    if recommend_model {
        better::advise(&mut models);
    }
    let (recommended, recommendation) =
        match recommend::recommend(&models).filter(|_| recommend_model) {
            Some((id, why)) => (Some(id), Some(why)),
            None => (None, None),
        };
    let mut accuracy = accuracy::accuracy(
        &e.poses,
        &models,
        e.cfg.inclinometer_sigma_deg,
        e.cfg.tolerance_deg,
        &weights,
    );
    accuracy.random_part = e
        .cfg
        .random_part_measured
        .map(|m| crate::quality::random_part_note(&e.cfg.survey, &m));
    Report {
        accuracy,
        used_count: e.used.iter().filter(|u| **u).count(),
        pose_count: e.poses.len(),
        poses: e.poses,
        models,
        problems: e.problems,
        tolerance_deg: e.cfg.tolerance_deg,
        frame: e.cfg.frame,
        flag_threshold: FLAG_THRESHOLD,
        recommended,
        recommendation,
    }
}

/// A model's one verdict: its stated 95 % against the tolerance (a fit the target cannot
/// have, or one the data cannot judge, never passes), written into `pass` and the
/// coefficient file's `fit.pass`, for a fit and for a given set alike; leave-one-out
/// residuals beyond the tolerance of a model that passes are a caution, not a second
/// verdict.
fn one_verdict(models: &mut [ModelReport], tolerance_deg: f64) {
    for m in models.iter_mut().filter(|m| m.ok) {
        let pass = m.insufficient.is_none()
            && m.implausible.is_none()
            && m.verdict
                .as_ref()
                .is_some_and(|v| v.code == "verdict_within");
        m.pass = pass;
        if let Some(fit) = m.coefficient_set.as_mut().and_then(|s| s.fit.as_mut()) {
            fit.pass = Some(pass);
        }
        let loo = m
            .loo_max_abs_deg
            .filter(|l| l.roll_deg > tolerance_deg || l.pitch_deg > tolerance_deg);
        if let (true, Some(l)) = (pass, loo) {
            m.cautions.push(message!(
                "caution_loo",
                "caution: predicted from the other poses alone, a pose is off by up to {roll_deg}° roll, {pitch_deg}° pitch (leave-one-out), beyond the tolerance {tolerance_deg}°. The verdict stands (it is the 95 % of a reading over the calibrated range); a pose that its neighbours do not predict lies at the edge of the tilts or is flagged: check it, or add poses near it",
                roll_deg = crate::format::fixed(l.roll_deg, 4),
                pitch_deg = crate::format::fixed(l.pitch_deg, 4),
                tolerance_deg = crate::format::num(tolerance_deg)
            ));
        }
    }
}

/// Fits every model to the data set and reports residuals per pose. Never panics; bad
/// poses are reported in `problems` and left out while the rest computes.
/// When a model's fit is one the target cannot have, the data are also fitted as read
/// with the other reading kind, N and E swapped, and the inclinometer's axes swapped, and a
/// reading that fits far better is a problem with its numbers (`alternatives`).
///
/// Each model's coefficient set says how its readings were read: the kind of the data
/// set's readings (when they are all of one kind) in degrees; [`set_reading_convention`]
/// puts the kind and unit of a text's settings in its place.
pub fn calibrate(dataset: &Dataset) -> Report {
    let kinds = |tilts: bool| {
        dataset
            .poses
            .iter()
            .all(|p| matches!(p.inclinometer, crate::dataset::Reading::Tilts { .. }) == tilts)
    };
    let kind = if kinds(true) {
        Some(ReadingKind::Tilts)
    } else if kinds(false) {
        Some(ReadingKind::Angles)
    } else {
        None
    };
    calibrate_with(dataset, kind.map(|k| (k, AngleUnit::Deg)))
}

/// [`calibrate`] with the readings' kind and unit the coefficient sets say (`None`: of
/// both kinds, and the sets cannot say one).
fn calibrate_with(dataset: &Dataset, reading: Option<(ReadingKind, AngleUnit)>) -> Report {
    let mut report = calibrate_as_read(dataset);
    alternatives::diagnose(dataset, &mut report, calibrate_as_read);
    // A misfit the settings explain (the data fit far better read otherwise) is not a
    // reference too coarse to measure: the accuracy is judged once the data read right.
    let misread = report.problems.iter().any(|p| p.code.starts_with("refit_"));
    let red = matches!(
        report.accuracy.message.code,
        "accuracy_not_measurable" | "accuracy_needs_poses"
    );
    if misread && red {
        report.accuracy.message = message!(
            "accuracy_settings_first",
            "The accuracy is judged once the data are read as the problems above say (the data fit far better read otherwise): set that first"
        );
    }
    let confirmed = dataset.settings.sensor_reversed_confirmed.unwrap_or(false);
    set_reading_convention(
        &mut report,
        reading.map(|(k, u)| ReadingConvention::new(k, u, confirmed)),
    );
    report
}

/// Writes how the readings were read into every model's coefficient set (`None`: they
/// were of both kinds, and the set cannot say one).
pub fn set_reading_convention(report: &mut Report, convention: Option<ReadingConvention>) {
    for set in report
        .models
        .iter_mut()
        .filter_map(|m| m.coefficient_set.as_mut())
    {
        set.readings = convention;
    }
}

/// [`calibrate`] without the refits.
fn calibrate_as_read(dataset: &Dataset) -> Report {
    let mut e = evaluate(dataset);
    let used_count = e.used.iter().filter(|u| **u).count();
    if used_count < 2 {
        e.problems.push(Problem::new(message!(
            "too_few_poses",
            "only {count} usable pose(s): at least 2 are needed to fit anything",
            count = used_count
        )));
    }
    let excluded: Vec<&str> = e
        .poses
        .iter()
        .zip(&e.usable)
        .filter(|(p, u)| **u && p.excluded)
        .map(|(p, _)| &*p.id)
        .collect();
    let var = accuracy::variances(&e.poses, e.cfg.inclinometer_sigma_deg);
    let mut models = model_report::model_reports(&ModelId::ALL, &e.columns(&var));
    if !excluded.is_empty() {
        let all: Vec<crate::models::Obs> = e
            .obs
            .iter()
            .zip(&e.usable)
            .filter_map(|(o, u)| if *u { *o } else { None })
            .collect();
        for m in models.iter_mut().filter(|m| m.ok) {
            if let Ok(fit) = crate::models::fit_model(m.id, &all) {
                m.notes.push(message!(
                    "exclusion_changes_parameters",
                    "excluding pose(s) {poses} changes the parameters; with all poses: {parameters}",
                    poses = excluded.join(", "),
                    parameters = crate::files::coefficient_set::describe(&fit.coefficients)
                ));
                m.parameters_all_poses = Some(fit.parameters);
            }
        }
    }
    finish(e, models, true)
}

/// [`calibrate`] of a data set read from texts whose readings were `kind` in `unit`: the
/// coefficient sets say so.
pub fn calibrate_read_as(dataset: &Dataset, kind: ReadingKind, unit: AngleUnit) -> Report {
    calibrate_with(dataset, Some((kind, unit)))
}

/// [`verify`] of a data set read from texts whose readings were `kind` in `unit` (`None`:
/// not set by the caller, who reads as the set says). A set whose convention contradicts
/// them gives no model and a problem naming both; a set without a convention is verified
/// with a problem saying how its readings were read.
pub fn verify_read_as(
    dataset: &Dataset,
    set: &CoefficientSet,
    kind: Option<ReadingKind>,
    unit: Option<AngleUnit>,
) -> Report {
    match crate::files::coefficient_set::reading_convention(set, kind, unit) {
        Err(m) => without_models(dataset, Problem::new(m).input(Input::Coefficients)),
        Ok((_, _, note)) => {
            let mut report = verify(dataset, set);
            if let Some(n) = note {
                report
                    .problems
                    .insert(0, Problem::new(n).input(Input::Coefficients));
            }
            report
        }
    }
}

/// The data set's poses evaluated with no model at all (for a coefficient set that
/// could not even be read); `problem` is added to the report's problems.
pub fn without_models(dataset: &Dataset, problem: Problem) -> Report {
    let mut e = evaluate(dataset);
    e.problems.push(problem);
    finish(e, Vec::new(), false)
}

/// Checks a given coefficient set against the data set, with no fitting: the report has
/// one model (the set's) whose residuals are reference − corrected with those
/// coefficients. A malformed set is reported in `problems` and gives no model.
pub fn verify(dataset: &Dataset, set: &CoefficientSet) -> Report {
    let mut e = evaluate(dataset);
    let models = match set.coefficients() {
        Ok(c) => {
            let var = accuracy::variances(&e.poses, e.cfg.inclinometer_sigma_deg);
            vec![model_report::given_report(&c, &e.columns(&var))]
        }
        Err(msg) => {
            e.problems
                .push(Problem::new(msg).input(Input::Coefficients));
            Vec::new()
        }
    };
    finish(e, models, false)
}

/// Without the `points` feature there are no reflectors: every pose's check is `None`,
/// its default.
#[cfg(not(feature = "points"))]
fn rigid(_: &[[f64; 6]], _: &mut [PoseReport], _: f64, _: &mut Vec<Problem>) {}

/// Runs the rigid-target check over the poses' reflector distances (NaN where none).
#[cfg(feature = "points")]
fn rigid(dists: &[[f64; 6]], poses: &mut [PoseReport], tol_mm: f64, problems: &mut Vec<Problem>) {
    use crate::quality::rigid::rigid_check_distances;
    for (report, check) in poses.iter_mut().zip(rigid_check_distances(dists, tol_mm)) {
        if let Some(c) = &check {
            if !c.ok {
                problems.push(Problem::at_pose(
                    &report.id,
                    message!(
                        "rigid_check_failed",
                        "rigid-target check: distance {pair} deviates {deviation_mm} mm from its median over all poses (tolerance {tolerance_mm} mm); reflector {suspect} is probably mis-sighted",
                        pair = c.worst_pair,
                        deviation_mm = crate::format::fixed(c.max_deviation_mm, 1),
                        tolerance_mm = crate::format::num(tol_mm),
                        suspect = c.suspect.unwrap_or('?')
                    ),
                ).field("reflectors"));
            }
        }
        report.rigid = check;
    }
}
