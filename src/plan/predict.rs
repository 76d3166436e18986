//! The prediction of one plan (the error model: `src/plan/mod.rs`). Every model's normal
//! equations fit in 3 × 3: the per-angle models (M0, M2, M3) have at most 3 parameters per
//! angle (a smaller design is padded with the identity, which leaves its parameters'
//! covariance exactly as it is), and M4 has 3 in all.

use super::{ParameterSe, PlanInput, PlanPrediction, Z80, Z95};
use crate::angles::RollPitch;
use crate::dataset::FrameKind;
use crate::geometry::euler::{matrix_from_attitude, Attitude};
use crate::geometry::{four_point_frame, three_point_frame};
use crate::message;
use crate::message::Message;
use crate::models::leverage::{m4_jacobian, well_conditioned_inverse};
use crate::models::ModelId;
use crate::quality::attitude_covariance;
use nalgebra::{Matrix2, Matrix3, Vector3};

/// The parameters of a model, as the report names them, with their units: per angle
/// (roll's, then pitch's) for M0, M2, M3; M4's three.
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

/// Parameters per angle of the per-angle models.
fn per_angle(model: ModelId) -> usize {
    match model {
        ModelId::M0 => 1,
        ModelId::M2 => 2,
        _ => 3,
    }
}

/// Angle `a`'s design row at a reading `t` (degrees), padded to 3: how the corrected angle
/// moves with each parameter near the truth (k = 1, K = I, Q = I). M4: its Jacobian's row
/// (`crate::models::leverage`; degrees per degree as radians per radian).
fn row(model: ModelId, t: RollPitch, a: usize) -> Vector3<f64> {
    let own = if a == 0 { t.roll_deg } else { t.pitch_deg };
    match model {
        ModelId::M0 => Vector3::new(1.0, 0.0, 0.0),
        ModelId::M2 => Vector3::new(1.0, own, 0.0),
        ModelId::M3 => Vector3::new(1.0, t.roll_deg, t.pitch_deg),
        _ => m4_jacobian(t.roll_deg.to_radians(), t.pitch_deg.to_radians())
            .map(|j| j[a])
            .unwrap_or_else(|| Vector3::repeat(f64::NAN)),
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
    if let Some(d) = p.station_direction {
        if !(d.iter().all(|c| c.is_finite()) && (d.norm() - 1.0).abs() < 1e-6 && d.y > 0.1) {
            return Err(message!(
                "plan_view",
                "the station's view off the target's axis and its elevation must be numbers within ±80°"
            ));
        }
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
    let (frame, used) = match p.frame {
        FrameKind::ThreePoint => (three_point_frame(&pts[0], &pts[1], &pts[2]), &pts[..3]),
        FrameKind::FourPoint => (
            four_point_frame(&pts[0], &pts[1], &pts[2], &pts[3]),
            &pts[..],
        ),
    };
    // The station stays where it stands while the target tilts under it.
    let survey = crate::dataset::SurveyAccuracy {
        station_enh: p
            .station_direction
            .map(|d| (d * p.survey.distance_m).into()),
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

/// What least squares gives on the planned poses: the parameters' covariance (per angle for
/// the per-angle models, roll's then pitch's; M4's once) and the mean leverage per angle
/// (degrees²).
struct Fit {
    covariance: Vec<Matrix3<f64>>,
    /// The parameters' part of a corrected reading's variance per angle (degrees²) at
    /// points spread over the planned range (`crate::models::leverage::range_grid`).
    leverage: Vec<[f64; 2]>,
}

/// The planned range: points spread over the box the planned tilts span, as the verdict
/// spreads a new reading over the calibrated range.
fn range_points(tilts: &[RollPitch]) -> Vec<RollPitch> {
    let pairs: Vec<(f64, f64)> = tilts.iter().map(|t| (t.roll_deg, t.pitch_deg)).collect();
    crate::models::leverage::range_grid(&pairs)
        .into_iter()
        .map(|(r, p)| RollPitch::new(r, p))
        .collect()
}

fn undetermined() -> Message {
    message!(
        "plan_span",
        "the planned tilts do not vary enough to determine the model's parameters"
    )
}

fn fit(model: ModelId, tilts: &[RollPitch], residual: &[Matrix2<f64>]) -> Result<Fit, Message> {
    let sandwich = |a: Matrix3<f64>, meat: Matrix3<f64>| -> Result<Matrix3<f64>, Message> {
        let inv = well_conditioned_inverse(&a).ok_or_else(undetermined)?;
        Ok(inv * meat * inv)
    };
    if model == ModelId::M4 {
        let (mut a, mut meat) = (Matrix3::zeros(), Matrix3::zeros());
        for (t, s) in tilts.iter().zip(residual) {
            let j = [row(model, *t, 0), row(model, *t, 1)];
            for (u, ju) in j.iter().enumerate() {
                a += ju * ju.transpose();
                for (v, jv) in j.iter().enumerate() {
                    meat += ju * jv.transpose() * s[(u, v)];
                }
            }
        }
        let v = sandwich(a, meat)?;
        let leverage = range_points(tilts)
            .into_iter()
            .map(|t| {
                [0, 1].map(|angle| {
                    let j = row(model, t, angle);
                    j.dot(&(v * j))
                })
            })
            .collect();
        return Ok(Fit {
            covariance: vec![v],
            leverage,
        });
    }
    let p = per_angle(model);
    let mut covariance = Vec::with_capacity(2);
    let points = range_points(tilts);
    let mut leverage = vec![[0.0; 2]; points.len()];
    for angle in 0..2 {
        // The unused parameters' rows and columns: the identity in A, 0 in the meat.
        let mut a =
            Matrix3::from_diagonal(&Vector3::from_fn(|k, _| if k >= p { 1.0 } else { 0.0 }));
        let mut meat = Matrix3::zeros();
        for (t, s) in tilts.iter().zip(residual) {
            let x = row(model, *t, angle);
            a += x * x.transpose();
            meat += x * x.transpose() * s[(angle, angle)];
        }
        let v = sandwich(a, meat)?;
        for (l, t) in leverage.iter_mut().zip(&points) {
            let x = row(model, *t, angle);
            l[angle] = x.dot(&(v * x));
        }
        covariance.push(v);
    }
    Ok(Fit {
        covariance,
        leverage,
    })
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

/// The 95 % of a corrected reading anywhere in the planned range, per angle: the mixture
/// of the normal errors at the range's points (`crate::stats::mixture_95`, the verdict's
/// own), the parameters' part there and the reading's own noise.
fn predicted_of(p: &PlanInput, lev: &[[f64; 2]]) -> RollPitch {
    let incl2 = p.inclinometer_sigma_deg.powi(2);
    let [roll, pitch] = [0, 1].map(|a| {
        let v: Vec<f64> = lev.iter().map(|l| l[a] + incl2).collect();
        crate::stats::mixture_95(&v).unwrap_or(f64::NAN)
    });
    RollPitch::new(roll, pitch)
}

/// Only the 95 % error of a corrected reading (for the searches).
pub(super) fn predicted_95(p: &PlanInput) -> Result<RollPitch, Message> {
    let (_, residual) = covariances(p)?;
    Ok(predicted_of(
        p,
        &fit(p.model, &p.tilts_deg, &residual)?.leverage,
    ))
}

/// The prediction of a plan; `Err` names the first setting out of range, or why the poses
/// cannot determine the model.
pub fn predict(p: &PlanInput) -> Result<PlanPrediction, Message> {
    let (reference, residual) = covariances(p)?;
    let f = fit(p.model, &p.tilts_deg, &residual)?;
    let names = parameters(p.model);
    let per = names.len() / f.covariance.len();
    let standard_errors = names
        .iter()
        .enumerate()
        .map(|(i, (parameter, unit))| ParameterSe {
            parameter,
            se: f.covariance[i / per][(i % per, i % per)].max(0.0).sqrt(),
            unit,
        })
        .collect();
    // ψ as M4 estimates it, whatever the model planned (the report fits M4 too).
    let m4 = if p.model == ModelId::M4 {
        f.covariance[0]
    } else {
        fit(ModelId::M4, &p.tilts_deg, &residual)?.covariance[0]
    };
    let median = |f: fn(&Matrix2<f64>) -> f64| {
        let mut v: Vec<f64> = reference.iter().map(|c| f(c).max(0.0).sqrt()).collect();
        crate::stats::median(&mut v).unwrap_or(f64::NAN)
    };
    Ok(PlanPrediction {
        predicted_95_deg: predicted_of(p, &f.leverage),
        reference_sigma_deg: RollPitch::new(median(|c| c[(0, 0)]), median(|c| c[(1, 1)])),
        standard_errors,
        detectable_psi_deg: (Z95 + Z80) * m4[(2, 2)].max(0.0).sqrt(),
    })
}
