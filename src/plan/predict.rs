//! The prediction of one plan (the error model: `src/plan/mod.rs`).

use super::{ParameterSe, PlanInput, PlanPrediction, Z80, Z95};
use crate::angles::RollPitch;
use crate::dataset::FrameKind;
use crate::geometry::euler::{matrix_from_attitude, Attitude};
use crate::geometry::{four_point_frame, three_point_frame};
use crate::message;
use crate::message::Message;
use crate::models::leverage::m4_jacobian;
use crate::models::ModelId;
use crate::quality::attitude_covariance;
use nalgebra::{DMatrix, Matrix2, Vector3};

/// The parameters of a model, as the report names them, with their units.
fn parameters(model: ModelId) -> &'static [(&'static str, &'static str)] {
    match model {
        ModelId::M0 => &[("b1", "deg"), ("b2", "deg")],
        ModelId::M2 => &[("b1", "deg"), ("k1", "1"), ("b2", "deg"), ("k2", "1")],
        ModelId::M3 => &[
            ("b1", "deg"),
            ("K11", "1"),
            ("K12", "1"),
            ("b2", "deg"),
            ("K21", "1"),
            ("K22", "1"),
        ],
        _ => &[
            ("delta_alpha", "deg"),
            ("delta_beta", "deg"),
            ("psi", "deg"),
        ],
    }
}

/// The model's Jacobian (2 × p) at a reading `t` (degrees): how the corrected roll and
/// pitch move with each parameter near the truth (k = 1, K = I, Q = I).
fn jacobian(model: ModelId, t: RollPitch) -> DMatrix<f64> {
    let (a, b) = (t.roll_deg, t.pitch_deg);
    match model {
        ModelId::M0 => DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]),
        ModelId::M2 => DMatrix::from_row_slice(2, 4, &[1.0, a, 0.0, 0.0, 0.0, 0.0, 1.0, b]),
        ModelId::M3 => {
            DMatrix::from_row_slice(2, 6, &[1.0, a, b, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, a, b])
        }
        _ => {
            // M4 at Q = I (`crate::models::leverage`); degrees per degree as radians per radian.
            let mut j = DMatrix::from_element(2, 3, f64::NAN);
            if let Some(rows) = m4_jacobian(a.to_radians(), b.to_radians()) {
                for (r, row) in rows.iter().enumerate() {
                    for k in 0..3 {
                        j[(r, k)] = row[k];
                    }
                }
            }
            j
        }
    }
}

/// Checks a plan's settings; `Err` names the first out of range.
fn validate(p: &PlanInput) -> Result<(), Message> {
    if p.model == ModelId::M1 {
        return Err(message!(
            "plan_model",
            "M1 cannot be planned (its error matrix is not fitted by least squares on the angles); plan M0, M2, M3 or M4"
        ));
    }
    if p.tilts_deg.len() < 3 {
        return Err(message!("plan_poses", "a plan needs at least 3 poses"));
    }
    let finite = |v: f64| v.is_finite();
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !p.tilts_deg.iter().all(|t| {
        finite(t.roll_deg)
            && finite(t.pitch_deg)
            && t.roll_deg.abs() < 60.0
            && t.pitch_deg.abs() < 60.0
    }) {
        return Err(message!(
            "plan_tilts",
            "every planned tilt must be a number within ±60°"
        ));
    }
    if !positive(p.use_range_deg.roll_deg) || !positive(p.use_range_deg.pitch_deg) {
        return Err(message!("plan_range", "the range of use must be positive"));
    }
    if !p
        .layout_m
        .iter()
        .all(|v| v.iter().all(|c| c.is_finite() && c.abs() < 1e3))
    {
        return Err(message!(
            "plan_target",
            "the reflector layout must be finite and within a kilometre"
        ));
    }
    if !(finite(p.inclinometer_sigma_deg) && p.inclinometer_sigma_deg >= 0.0) {
        return Err(message!(
            "plan_inclinometer",
            "the inclinometer σ must not be negative"
        ));
    }
    if p.readings_per_pose == 0 {
        return Err(message!("plan_readings", "at least one reading per pose"));
    }
    p.survey.validate()
}

/// The covariance (deg²) of the reference roll and pitch at a planned tilt.
fn reference_covariance(p: &PlanInput, tilt: RollPitch) -> Result<Matrix2<f64>, Message> {
    let r = matrix_from_attitude(&Attitude {
        roll_rad: tilt.roll_deg.to_radians(),
        pitch_rad: tilt.pitch_deg.to_radians(),
        azimuth_rad: 0.0,
    });
    let pts: [Vector3<f64>; 4] = p.layout_m.map(|q| r.transpose() * q);
    let frame = match p.frame {
        FrameKind::ThreePoint => three_point_frame(&pts[0], &pts[1], &pts[2]),
        FrameKind::FourPoint => four_point_frame(&pts[0], &pts[1], &pts[2], &pts[3]),
    };
    let used = match p.frame {
        FrameKind::ThreePoint => &pts[..3],
        FrameKind::FourPoint => &pts[..],
    };
    let survey = crate::dataset::SurveyAccuracy {
        station_enh: None,
        ..p.survey
    };
    let degenerate = || {
        message!(
            "plan_frame",
            "a planned pose gives no frame (the reflector layout is degenerate)"
        )
    };
    let frame = frame.map_err(|_| degenerate())?;
    let c = attitude_covariance(used, &frame, &survey).ok_or_else(degenerate)?;
    let deg2 = 1f64.to_degrees().powi(2);
    Ok(Matrix2::new(c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]) * deg2)
}

/// What least squares of `model` on the planned poses gives: the parameters' covariance
/// and the mean leverage per angle (degrees²).
fn fit_covariance(
    model: ModelId,
    tilts: &[RollPitch],
    residual: &[Matrix2<f64>],
) -> Result<(DMatrix<f64>, [f64; 2]), Message> {
    let np = parameters(model).len();
    let mut a = DMatrix::<f64>::zeros(np, np);
    let mut meat = DMatrix::<f64>::zeros(np, np);
    let jacobians: Vec<DMatrix<f64>> = tilts.iter().map(|t| jacobian(model, *t)).collect();
    for (j, s) in jacobians.iter().zip(residual) {
        let s = DMatrix::from_row_slice(2, 2, &[s[(0, 0)], s[(0, 1)], s[(1, 0)], s[(1, 1)]]);
        a += j.transpose() * j;
        meat += j.transpose() * s * j;
    }
    let undetermined = || {
        message!(
            "plan_span",
            "the planned tilts do not vary enough to determine the model's parameters"
        )
    };
    // Refuse a near-singular design (condition beyond 10¹²) rather than invert rounding.
    let eig = a.clone().symmetric_eigen();
    let (lo, hi) = eig
        .eigenvalues
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
    if !(lo.is_finite() && hi.is_finite()) || lo <= 1e-12 * hi {
        return Err(undetermined());
    }
    let inv = a.try_inverse().ok_or_else(undetermined)?;
    let v = &inv * meat * &inv;
    let mut lev = [0.0; 2];
    for j in &jacobians {
        let jvj = j * &v * j.transpose();
        lev[0] += jvj[(0, 0)];
        lev[1] += jvj[(1, 1)];
    }
    let n = tilts.len() as f64;
    Ok((v, lev.map(|l| l / n)))
}

/// The planned poses' reference covariances and residual covariances (deg²).
type Covariances = (Vec<Matrix2<f64>>, Vec<Matrix2<f64>>);

fn covariances(p: &PlanInput) -> Result<Covariances, Message> {
    validate(p)?;
    let reading_var = p.inclinometer_sigma_deg.powi(2) / p.readings_per_pose as f64;
    let mut reference = Vec::with_capacity(p.tilts_deg.len());
    for t in &p.tilts_deg {
        reference.push(reference_covariance(p, *t)?);
    }
    let residual = reference
        .iter()
        .map(|c| c + Matrix2::identity() * reading_var)
        .collect();
    Ok((reference, residual))
}

fn predicted_of(p: &PlanInput, lev: [f64; 2]) -> RollPitch {
    let incl2 = p.inclinometer_sigma_deg.powi(2);
    let [roll, pitch] = lev.map(|l| Z95 * (l + incl2).sqrt());
    RollPitch::new(roll, pitch)
}

/// Only the 95 % error of a corrected reading (for the searches).
pub(super) fn predicted_95(p: &PlanInput) -> Result<RollPitch, Message> {
    let (_, residual) = covariances(p)?;
    let (_, lev) = fit_covariance(p.model, &p.tilts_deg, &residual)?;
    Ok(predicted_of(p, lev))
}

/// The prediction of a plan; `Err` names the first setting out of range, or why the poses
/// cannot determine the model.
pub fn predict(p: &PlanInput) -> Result<PlanPrediction, Message> {
    let (reference, residual) = covariances(p)?;
    let (v, lev) = fit_covariance(p.model, &p.tilts_deg, &residual)?;
    let standard_errors = parameters(p.model)
        .iter()
        .enumerate()
        .map(|(i, (parameter, unit))| ParameterSe {
            parameter,
            se: v[(i, i)].max(0.0).sqrt(),
            unit,
        })
        .collect();
    // ψ as M4 estimates it, whatever the model planned (the report fits M4 too).
    let se_psi = if p.model == ModelId::M4 {
        v[(2, 2)].max(0.0).sqrt()
    } else {
        let (v4, _) = fit_covariance(ModelId::M4, &p.tilts_deg, &residual)?;
        v4[(2, 2)].max(0.0).sqrt()
    };
    let median = |f: fn(&Matrix2<f64>) -> f64| {
        let mut v: Vec<f64> = reference.iter().map(|c| f(c).max(0.0).sqrt()).collect();
        crate::stats::median(&mut v).unwrap_or(f64::NAN)
    };
    Ok(PlanPrediction {
        predicted_95_deg: predicted_of(p, lev),
        reference_sigma_deg: RollPitch::new(median(|c| c[(0, 0)]), median(|c| c[(1, 1)])),
        standard_errors,
        detectable_psi_deg: (Z95 + Z80) * se_psi,
    })
}
