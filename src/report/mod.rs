//! Report assembly: `calibrate(dataset) → report`.

mod model_report;
mod poses;
mod recommend;
pub mod types;

pub use model_report::FLAG_THRESHOLD;
pub use types::*;

use crate::dataset::Dataset;
use crate::models::ModelId;
use crate::problem::Problem;
use std::collections::HashMap;

/// Default pass/fail tolerance, degrees (the paper's claimed accuracy).
pub const DEFAULT_TOLERANCE_DEG: f64 = 0.02;

/// Fits every model to the data set and reports residuals per pose. Never panics; bad
/// poses are reported in `problems` and left out while the rest computes.
pub fn calibrate(dataset: &Dataset) -> Report {
    let mut problems = Vec::new();
    let tolerance_deg = match dataset.tolerance_deg {
        None => DEFAULT_TOLERANCE_DEG,
        Some(t) if t.is_finite() && t > 0.0 => t,
        Some(_) => {
            problems.push(
                Problem::new(format!(
                    "tolerance must be a positive number of degrees; using {DEFAULT_TOLERANCE_DEG}°"
                ))
                .field("tolerance_deg"),
            );
            DEFAULT_TOLERANCE_DEG
        }
    };
    let frame = dataset.frame.unwrap_or_default();
    let mut seen: HashMap<&str, usize> = HashMap::new();
    let mut pose_reports = Vec::with_capacity(dataset.poses.len());
    let mut obs = Vec::with_capacity(dataset.poses.len());
    for pose in &dataset.poses {
        let (mut report, o) = poses::evaluate_pose(pose, frame);
        let count = seen.entry(pose.id.as_str()).or_insert(0);
        *count += 1;
        if *count > 1 {
            report
                .problems
                .push("duplicate pose id: this pose is left out".into());
            report.used = false;
        }
        for msg in &report.problems {
            problems.push(Problem::at_pose(&pose.id, msg.clone()));
        }
        pose_reports.push(report);
        obs.push(o);
    }
    let used: Vec<bool> = pose_reports.iter().map(|p| p.used).collect();
    let ids: Vec<String> = pose_reports.iter().map(|p| p.id.clone()).collect();
    let used_count = used.iter().filter(|u| **u).count();
    if used_count < 2 {
        problems.push(Problem::new(format!(
            "only {used_count} usable pose(s): at least 2 are needed to fit anything"
        )));
    }
    let models: Vec<ModelReport> = ModelId::ALL
        .iter()
        .map(|&id| model_report::model_report(id, &obs, &used, &ids, tolerance_deg))
        .collect();
    let (recommended, recommendation) = match recommend::recommend(&models) {
        Some((id, why)) => (Some(id), Some(why)),
        None => (None, None),
    };
    Report {
        poses: pose_reports,
        models,
        problems,
        tolerance_deg,
        frame,
        used_count,
        flag_threshold: FLAG_THRESHOLD,
        recommended,
        recommendation,
    }
}
