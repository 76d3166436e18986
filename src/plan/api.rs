//! The planner's parameters and result as the JS API and the page's state carry them
//! (`plan(params)`), and the plan of a set of parameters.

use super::{
    curve, layout_from_reflectors, minimum_poses, poses_needed, predict, rectangle,
    suggested_tilts, ParameterSe, PlanInput, POSES_LIMIT,
};
use crate::angles::RollPitch;
use crate::dataset::{FrameKind, SurveyAccuracy};
use crate::message::Message;
use crate::models::ModelId;
use crate::problem::{Input, Problem};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Measured reflectors (any frame, metres: `[E, N, H]`); d optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PlanReflectors {
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub c: [f64; 3],
    #[serde(default)]
    pub d: Option<[f64; 3]>,
}

/// The reflectors' layout: the rectangle a, b, c, d (width along a–b, height along a–c,
/// metres), or the reflectors as measured in one pose (their shape is used).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct PlanTarget {
    pub width_m: f64,
    pub height_m: f64,
    pub reflectors: Option<PlanReflectors>,
}

impl Default for PlanTarget {
    fn default() -> Self {
        PlanTarget {
            width_m: 0.4,
            height_m: 0.3,
            reflectors: None,
        }
    }
}

/// `plan`'s parameters; every member is optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct PlanParams {
    /// The model the calibration will fit: `"M0"`, `"M2"` (default), `"M3"` or `"M4"`.
    pub model: ModelId,
    /// The frame of the reference; default `"three_point"`.
    pub frame: FrameKind,
    /// Tolerance on a corrected reading, degrees, > 0; default 0.02.
    pub tolerance_deg: f64,
    /// Poses planned, 3 to 10,000; `null` (the default): as many as the tolerance needs
    /// (12 when no number can show it).
    pub poses: Option<usize>,
    /// Half-range of the tilts, degrees per angle; default ±5°.
    pub tilt_range_deg: RollPitch,
    /// The planned tilts themselves (instead of the suggested spread over the range).
    pub tilts_deg: Option<Vec<RollPitch>>,
    /// Readings averaged per pose, ≥ 1; default 1.
    pub readings_per_pose: usize,
    pub target: PlanTarget,
    /// The survey's precision, as the data set's `survey` setting. Its station position is
    /// used with measured `target.reflectors` (the same frame): the station then stands
    /// where it stood for them, at its own distance, and `view_deg`, `elevation_deg` and
    /// `distance_m` are not used. Otherwise the station stands at `distance_m` from the
    /// target's centre in the direction `view_deg`, `elevation_deg`.
    pub survey: SurveyAccuracy,
    /// The station's horizontal angle off the screen's normal, degrees, within ±80
    /// (positive towards b's side); default 0: head-on.
    pub view_deg: f64,
    /// The station's elevation seen from the target's centre, degrees, within ±80;
    /// default 0.
    pub elevation_deg: f64,
    /// σ of one inclinometer reading, degrees; default 0.005 (the report's default).
    pub inclinometer_sigma_deg: f64,
    /// The random part per prism the run measured (`null`: none): the plan says whether
    /// its survey's `distance_random_mm` is it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub random_part_measured: Option<crate::quality::RandomPartEstimate>,
    /// Numbers of poses to predict for as well (a plot), each spread over the range; at
    /// most 200 numbers and 200,000 poses in all.
    pub curve_poses: Vec<usize>,
}

impl Default for PlanParams {
    fn default() -> Self {
        PlanParams {
            model: ModelId::M2,
            frame: FrameKind::ThreePoint,
            tolerance_deg: crate::dataset::DEFAULT_TOLERANCE_DEG,
            poses: None,
            tilt_range_deg: RollPitch::new(5.0, 5.0),
            tilts_deg: None,
            readings_per_pose: 1,
            target: PlanTarget::default(),
            survey: SurveyAccuracy::default(),
            view_deg: 0.0,
            elevation_deg: 0.0,
            inclinometer_sigma_deg: crate::dataset::DEFAULT_INCLINOMETER_SIGMA_DEG,
            random_part_measured: None,
            curve_poses: Vec::new(),
        }
    }
}

/// One point of the curve: the prediction for this many poses (`null` when none).
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct CurvePoint {
    pub poses: usize,
    pub predicted_95_deg: Option<RollPitch>,
}

/// What `plan` returns.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PlanResult {
    pub model: ModelId,
    pub frame: FrameKind,
    /// Poses the prediction is for.
    pub poses: usize,
    /// Their tilts, degrees.
    pub tilts_deg: Vec<RollPitch>,
    /// 95 % error of one corrected new reading, degrees (`null` with a problem).
    pub predicted_95_deg: Option<RollPitch>,
    /// Median σ of the reference per pose, degrees.
    pub reference_sigma_deg: Option<RollPitch>,
    /// The model's parameters' standard errors.
    pub standard_errors: Vec<ParameterSe>,
    /// M2's standard errors of k₁, k₂ and of b₁, b₂ (degrees); `null` for other models.
    pub se_k: Option<RollPitch>,
    pub se_b_deg: Option<RollPitch>,
    /// The smallest heading misalignment ψ these poses detect (5 % level, 80 % of
    /// calibrations), degrees.
    pub detectable_psi_deg: Option<f64>,
    /// The fewest poses, spread over the range, that show the tolerance; `null` with
    /// `poses_needed_reason` when no number up to 10,000 can.
    pub poses_needed: Option<usize>,
    pub poses_needed_reason: Option<Message>,
    /// The fewest poses whose report can give the model a verdict.
    pub minimum_poses: usize,
    /// The predictions for `curve_poses`.
    pub curve: Vec<CurvePoint>,
    /// Where the plan's station stands: its horizontal view off the screen's normal and its
    /// elevation (degrees) and its distance (metres), as given or from the measured
    /// reflectors and station position.
    pub view_deg: f64,
    pub elevation_deg: f64,
    pub station_distance_m: f64,
    /// The poses the tolerance needs from other horizontal views (`plan::view`).
    pub views: Vec<super::view::ViewEffect>,
    /// The view that needs a third fewer poses or more (`plan_view_fewer`), with the
    /// numbers; `null` when none does.
    pub fewer_poses_view: Option<Message>,
    /// Whether the random part per prism planned with is the run's measurement
    /// (`random_part_measured_used`, `…_not_used`); `null` when the run measured none.
    pub random_part: Option<Message>,
    /// The poses the tolerance needs with each instrument term at a third of its value.
    pub sensitivity: Vec<super::sensitivity::TermEffect>,
    /// The term that decides this plan, with the numbers (`plan_decided_by`); `null` when
    /// none changes it by a factor 1.5.
    pub decided_by: Option<Message>,
    pub problems: Vec<Problem>,
}

impl PlanResult {
    pub fn empty(p: &PlanParams) -> PlanResult {
        PlanResult {
            model: p.model,
            frame: p.frame,
            poses: 0,
            tilts_deg: Vec::new(),
            predicted_95_deg: None,
            reference_sigma_deg: None,
            standard_errors: Vec::new(),
            se_k: None,
            se_b_deg: None,
            detectable_psi_deg: None,
            poses_needed: None,
            poses_needed_reason: None,
            minimum_poses: 0,
            curve: Vec::new(),
            view_deg: p.view_deg,
            elevation_deg: p.elevation_deg,
            station_distance_m: p.survey.distance_m,
            views: Vec::new(),
            fewer_poses_view: None,
            random_part: p
                .random_part_measured
                .map(|m| crate::quality::random_part_note(&p.survey, &m)),
            sensitivity: Vec::new(),
            decided_by: None,
            problems: Vec::new(),
        }
    }
}

/// The plan of `p` (the core's functions, in the JS API's shape).
pub fn plan_of(p: &PlanParams) -> PlanResult {
    let mut out = PlanResult::empty(p);
    let problem = |m: Message| Problem::new(m).input(Input::Plan);
    // A tolerance of 0 (or none) has no number of poses: refused before any arithmetic.
    if !(p.tolerance_deg.is_finite() && p.tolerance_deg > 0.0 && p.tolerance_deg <= 10.0) {
        out.problems.push(problem(crate::message!(
            "plan_tolerance_range",
            "the tolerance must be more than 0° and at most 10° (it is {tolerance})",
            tolerance = crate::format::num(p.tolerance_deg)
        )));
        return out;
    }
    if !(p.inclinometer_sigma_deg.is_finite() && p.inclinometer_sigma_deg <= 10.0) {
        out.problems.push(problem(crate::message!(
            "plan_inclinometer_range",
            "the inclinometer σ must be a number of at most 10° (it is {sigma})",
            sigma = crate::format::num(p.inclinometer_sigma_deg)
        )));
        return out;
    }
    let layout = match &p.target.reflectors {
        Some(r) => layout_from_reflectors(r.a, r.b, r.c, r.d),
        None if p.target.width_m.is_finite()
            && p.target.height_m.is_finite()
            && p.target.width_m > 0.0
            && p.target.height_m > 0.0 =>
        {
            Ok(rectangle(p.target.width_m, p.target.height_m))
        }
        None => Err(crate::message!(
            "plan_target_size",
            "the reflector rectangle must have a positive width and height"
        )),
    };
    let layout_m = match layout {
        Ok(l) => l,
        Err(m) => {
            out.problems.push(problem(m));
            return out;
        }
    };
    let (station_direction, survey) =
        match station(p).and_then(|(d, s)| s.validate().map(|()| (d, s))) {
            Ok(s) => s,
            Err(m) => {
                out.problems.push(problem(m));
                return out;
            }
        };
    (out.view_deg, out.elevation_deg) = super::view::angles_of(&station_direction);
    out.station_distance_m = survey.distance_m;
    let base = PlanInput {
        model: p.model,
        frame: p.frame,
        tilts_deg: Vec::new(),
        use_range_deg: p.tilt_range_deg,
        layout_m,
        survey,
        inclinometer_sigma_deg: p.inclinometer_sigma_deg,
        readings_per_pose: p.readings_per_pose,
        // Head-on exactly as before when the station is on the normal.
        station_direction: (p.view_deg != 0.0
            || p.elevation_deg != 0.0
            || (p.target.reflectors.is_some() && p.survey.station_enh.is_some()))
        .then_some(station_direction),
    };
    out.minimum_poses = minimum_poses(&base);
    let too_many = || {
        problem(crate::message!(
            "plan_too_many",
            "at most 10000 poses can be planned"
        ))
    };
    if p.curve_poses.len() > 200 || p.curve_poses.iter().sum::<usize>() > 200_000 {
        out.problems.push(problem(crate::message!(
            "plan_curve_too_long",
            "a curve of at most 200 numbers of poses and 200000 poses in all"
        )));
        return out;
    }
    match poses_needed(&base, p.tolerance_deg, POSES_LIMIT) {
        Ok(n) => out.poses_needed = Some(n),
        Err(why) => out.poses_needed_reason = Some(why),
    }
    (out.views, out.fewer_poses_view) =
        super::view::views(&base, p.tolerance_deg, POSES_LIMIT, out.poses_needed);
    (out.sensitivity, out.decided_by) =
        super::sensitivity::sensitivity(&base, p.tolerance_deg, POSES_LIMIT, out.poses_needed);
    let tilts = match (&p.tilts_deg, p.poses) {
        (Some(t), _) if t.len() <= POSES_LIMIT => t.clone(),
        (None, Some(n)) if n <= POSES_LIMIT => suggested_tilts(n, p.tilt_range_deg),
        _ if p.tilts_deg.is_some() || p.poses.is_some() => {
            out.problems.push(too_many());
            return out;
        }
        _ => suggested_tilts(out.poses_needed.unwrap_or(12), p.tilt_range_deg),
    };
    out.poses = tilts.len();
    out.tilts_deg = tilts.clone();
    match predict(&PlanInput {
        tilts_deg: tilts,
        ..base.clone()
    }) {
        Ok(pred) => {
            out.predicted_95_deg = Some(pred.predicted_95_deg);
            out.reference_sigma_deg = Some(pred.reference_sigma_deg);
            if p.model == ModelId::M2 {
                let se = |name: &str| pred.se(name).unwrap_or(f64::NAN);
                out.se_k = Some(RollPitch::new(se("k1"), se("k2")));
                out.se_b_deg = Some(RollPitch::new(se("b1"), se("b2")));
            }
            out.detectable_psi_deg = Some(pred.detectable_psi_deg);
            out.standard_errors = pred.standard_errors;
        }
        Err(m) => out.problems.push(problem(m)),
    }
    out.curve = p
        .curve_poses
        .iter()
        .zip(curve(&base, &p.curve_poses))
        .map(|(&poses, predicted_95_deg)| CurvePoint {
            poses,
            predicted_95_deg,
        })
        .collect();
    out
}

/// The direction to the plan's station in the target's frame, and the survey it is
/// measured with (its distance the station's own when measured): from the measured
/// reflectors and station position when both are given, else from `view_deg`,
/// `elevation_deg` at `distance_m`.
fn station(p: &PlanParams) -> Result<(Vector3<f64>, SurveyAccuracy), Message> {
    let mut survey = p.survey;
    survey.validate()?;
    let (Some(r), Some(st)) = (&p.target.reflectors, survey.station_enh) else {
        super::view::check(p.view_deg, p.elevation_deg)?;
        survey.station_enh = None;
        return Ok((super::view::direction(p.view_deg, p.elevation_deg), survey));
    };
    let v = |q: [f64; 3]| Vector3::new(q[0], q[1], q[2]);
    let (a, b, c) = (v(r.a), v(r.b), v(r.c));
    let d = r.d.map(v).unwrap_or(b + c - a);
    let frame = crate::geometry::three_point_frame(&a, &b, &c).map_err(|e| e.message())?;
    let to_station = frame * (v(st) - (a + b + c + d) / 4.0);
    let distance_m = to_station.norm();
    let dir = to_station / distance_m;
    let (view, elevation) = super::view::angles_of(&dir);
    if !(distance_m.is_finite()
        && distance_m > 0.5
        && dir.y > 0.0
        && view.abs() <= 80.0
        && elevation.abs() <= 80.0)
    {
        return Err(crate::message!(
            "plan_station_behind",
            "the station position does not face the measured reflectors (seen {view}° off their normal at {distance_m} m): check the station's coordinates or the reflectors a, b, c",
            view = crate::format::num(view.round()),
            distance_m = crate::format::fixed(distance_m, 1)
        ));
    }
    survey.station_enh = None;
    survey.distance_m = distance_m;
    Ok((dir, survey))
}
