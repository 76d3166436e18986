//! Turning each input pose into a reference attitude and a reading, with its problems.

use super::settings::Resolved;
use super::types::{AttitudeDeg, PoseReport, RollPitch, TiltsOut};
use crate::dataset::{FrameKind, PoseInput, Reading};
use crate::geometry::{
    attitude_from_matrix, four_point_frame_from, rotation_angle_between, three_point_frame,
    up_from_roll_pitch,
};
use crate::inclinometer::reading_from_tilts;
use crate::message;
use crate::message::Message;
use crate::models::Obs;
use crate::quality::attitude_sigma_in_frame;
use nalgebra::Vector3;

const HALF_PI: f64 = std::f64::consts::FRAC_PI_2;

fn vec3(p: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

/// Reference attitude of a pose, radians.
#[derive(Clone, Copy)]
struct RefRad {
    roll: f64,
    pitch: f64,
    /// γ; `None` when the reference was given as angles.
    azimuth: Option<f64>,
    /// Angle between the four-point and three-point frames.
    four_vs_three: Option<f64>,
    /// 1σ of (α, β, γ), radians.
    sigma: Option<[f64; 3]>,
    /// "Up" in target coordinates (third column of R), when from reflectors.
    up: Option<Vector3<f64>>,
}

fn reference_of(pose: &PoseInput, cfg: &Resolved, problems: &mut Vec<Message>) -> Option<RefRad> {
    let frame = cfg.frame;
    if let Some(r) = pose.reflectors_in_use() {
        let (a, b, c) = (vec3(&r.a), vec3(&r.b), vec3(&r.c));
        let three = match three_point_frame(&a, &b, &c) {
            Ok(m) => m,
            Err(e) => {
                problems.push(e.message().within("reflectors"));
                return None;
            }
        };
        let four =
            r.d.map(|d| four_point_frame_from(&three, &a, &b, &c, &vec3(&d)));
        let chosen = match (frame, &four) {
            (FrameKind::FourPoint, Some(Ok(m))) => *m,
            (FrameKind::FourPoint, Some(Err(e))) => {
                problems.push(e.message().within("reflectors"));
                return None;
            }
            (FrameKind::FourPoint, None) => {
                problems.push(message!(
                    "four_point_without_d",
                    "four-point frame chosen but reflector d is missing"
                ));
                return None;
            }
            (FrameKind::ThreePoint, _) => three,
        };
        let diff = match four {
            Some(Ok(m)) => Some(rotation_angle_between(&three, &m)),
            _ => None,
        };
        if let Some(d) = r.d {
            let normal = Vector3::new(three[(1, 0)], three[(1, 1)], three[(1, 2)]);
            let off_mm = (vec3(&d) - a).dot(&normal).abs() * 1000.0;
            if off_mm > cfg.rigid_tolerance_mm {
                problems.push(message!(
                    "reflector_d_off_plane",
                    "reflector d lies {off_mm} mm off the plane of a, b, c (tolerance {tolerance_mm} mm): check the reflectors",
                    off_mm = crate::format::fixed(off_mm, 1),
                    tolerance_mm = crate::format::num(cfg.rigid_tolerance_mm)
                ));
            }
        }
        // σ of the frame in use: the four-point frame averages its points' noise.
        let sigma = match (frame, r.d) {
            (FrameKind::FourPoint, Some(d)) => {
                attitude_sigma_in_frame(&[a, b, c, vec3(&d)], &chosen, &cfg.survey)
            }
            _ => attitude_sigma_in_frame(&[a, b, c], &three, &cfg.survey),
        }
        .map(|s| [s.roll_rad, s.pitch_rad, s.azimuth_rad]);
        let Some(att) = attitude_from_matrix(&chosen) else {
            problems.push(message!(
                "reference_horizontal",
                "reference roll α is ±90°: the screen is horizontal"
            ));
            return None;
        };
        return Some(RefRad {
            roll: att.roll_rad,
            pitch: att.pitch_rad,
            azimuth: Some(att.azimuth_rad),
            four_vs_three: diff,
            sigma,
            up: Some(chosen.column(2).into_owned()),
        });
    }
    if pose.reflectors.is_some() {
        // Only without the `points` feature (see `reflectors_in_use`).
        problems.push(message!(
            "reflectors_not_in_build",
            "reflectors are not read by this build (without its `points` feature)"
        ));
        return None;
    }
    let Some(r) = &pose.reference else {
        problems.push(message!(
            "reference_none",
            "no reference: give reflectors or reference angles"
        ));
        return None;
    };
    if !r.roll_deg.is_finite() || !r.pitch_deg.is_finite() {
        problems.push(message!(
            "reference_not_finite",
            "reference angle is not a finite number"
        ));
        return None;
    }
    let roll = r.roll_deg.to_radians();
    if roll.abs() >= HALF_PI {
        problems.push(message!(
            "reference_roll_range",
            "reference roll α must lie strictly between −90° and 90°"
        ));
        return None;
    }
    // A target tilted 90° or more in pitch is on its back: a misread value, not a pose.
    if r.pitch_deg.abs() >= 90.0 {
        problems.push(message!(
            "reference_pitch_range",
            "reference pitch β must lie strictly between −90° and 90°"
        ));
        return None;
    }
    Some(RefRad {
        roll,
        pitch: r.pitch_deg.to_radians(),
        azimuth: None,
        four_vs_three: None,
        sigma: (cfg.reference_sigma_deg > 0.0).then(|| {
            let s = cfg.reference_sigma_deg.to_radians();
            [s, s, f64::NAN]
        }),
        up: None,
    })
}

/// A reading's (α′, β′) in radians, with "up" in sensor coordinates when it came with
/// them (from raw tilts).
type ReadingRad = ((f64, f64), Option<Vector3<f64>>);

/// The reading of a pose, see [`ReadingRad`].
fn reading_of(reading: &Reading, problems: &mut Vec<Message>) -> Option<ReadingRad> {
    match *reading {
        Reading::Angles {
            roll_deg,
            pitch_deg,
        } => {
            if !roll_deg.is_finite() || !pitch_deg.is_finite() {
                problems.push(message!(
                    "reading_not_finite",
                    "inclinometer reading is not a finite number"
                ));
                return None;
            }
            if roll_deg.abs() >= 90.0 {
                problems.push(message!(
                    "reading_roll_range",
                    "inclinometer roll α′ must lie strictly between −90° and 90°"
                ));
                return None;
            }
            if pitch_deg.abs() >= 90.0 {
                problems.push(message!(
                    "reading_pitch_range",
                    "inclinometer pitch β′ must lie strictly between −90° and 90°"
                ));
                return None;
            }
            Some(((roll_deg.to_radians(), pitch_deg.to_radians()), None))
        }
        Reading::Tilts {
            tilt_x_deg,
            tilt_y_deg,
        } => match reading_from_tilts(tilt_x_deg.to_radians(), tilt_y_deg.to_radians()) {
            Ok((angles, up)) => Some((angles, Some(up))),
            Err(e) => {
                problems.push(e.message().within("inclinometer tilts"));
                None
            }
        },
    }
}

/// Evaluates one pose: its report entry and, when usable, its observation.
pub fn evaluate_pose(pose: &PoseInput, cfg: &Resolved) -> (PoseReport, Option<Obs>) {
    let mut problems = Vec::new();
    if let Some(letter) = pose.derived_reflector {
        problems.push(message!(
            "reflector_derived",
            "reflector {letter} missing: computed from the other three and the target's rectangle",
            letter
        ));
    }
    let reference = reference_of(pose, cfg, &mut problems);
    let reading = reading_of(&pose.inclinometer, &mut problems);
    let tilts = match pose.inclinometer {
        Reading::Tilts {
            tilt_x_deg,
            tilt_y_deg,
        } => Some(TiltsOut {
            tilt_x_deg,
            tilt_y_deg,
        }),
        Reading::Angles { .. } => None,
    };
    let obs = match (reference, reading) {
        (Some(r), Some(((ar, br), up))) => Some(Obs {
            reading_rad: (ar, br),
            reference_rad: (r.roll, r.pitch),
            u_q: up.unwrap_or_else(|| up_from_roll_pitch(ar, br)),
            u_s: r.up.unwrap_or_else(|| up_from_roll_pitch(r.roll, r.pitch)),
        }),
        _ => None,
    };
    let report = PoseReport {
        id: pose.id.clone(),
        reference: reference.map(|r| AttitudeDeg {
            roll_deg: r.roll.to_degrees(),
            pitch_deg: r.pitch.to_degrees(),
            azimuth_deg: r.azimuth.map(f64::to_degrees),
        }),
        reading: reading.map(|((a, b), _)| RollPitch {
            roll_deg: a.to_degrees(),
            pitch_deg: b.to_degrees(),
        }),
        tilts,
        used: obs.is_some() && !pose.excluded,
        excluded: pose.excluded,
        four_vs_three_deg: reference.and_then(|r| r.four_vs_three.map(f64::to_degrees)),
        reference_sigma_deg: reference.and_then(|r| r.sigma).map(|s| AttitudeDeg {
            roll_deg: s[0].to_degrees(),
            pitch_deg: s[1].to_degrees(),
            azimuth_deg: s[2].is_finite().then(|| s[2].to_degrees()),
        }),
        rigid: None,
        reading_stats: pose.reading_stats,
        problems,
    };
    (report, obs)
}
