//! The report: what `calibrate` returns (the JS API's `report` object).

pub use crate::angles::RollPitch;
use crate::dataset::{FrameKind, ReadingStats};
use crate::files::coefficient_set::CoefficientSet;
use crate::message::Message;
use crate::models::Parameters;
use crate::problem::Problem;
use crate::quality::RigidCheck;

/// An attitude (or its 1σ), degrees: a pose's reference angles and their uncertainty.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct AttitudeDeg {
    /// α, roll about the target X axis.
    pub roll_deg: f64,
    /// β, pitch about the target Y axis.
    pub pitch_deg: f64,
    /// γ, azimuth about the vertical; `null` when the reference was given as angles.
    pub azimuth_deg: Option<f64>,
}

/// One of the two angles a model corrects; in JSON `"roll"` or `"pitch"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Angle {
    Roll,
    Pitch,
}

/// An outlier test; in JSON `"studentized"` or `"loo_ratio"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum OutlierTest {
    /// The externally studentized residual (models fitted per angle).
    Studentized,
    /// The leave-one-out residual over the RMS of the others' (M1, M4).
    LooRatio,
}

/// One pose in the report.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PoseReport {
    pub id: crate::dataset::PoseId,
    /// `null` when the reflectors or reference angles are unusable.
    pub reference: Option<AttitudeDeg>,
    /// Inclinometer angles α′, β′ (after conversion from raw tilts); `null` when unusable.
    pub reading: Option<RollPitch>,
    /// The raw tilts θx, θy when the reading was given as tilts.
    pub tilts: Option<TiltsOut>,
    /// In every fit: valid and not excluded.
    pub used: bool,
    /// Excluded by the user.
    pub excluded: bool,
    /// Angle between the four-point and three-point frames, degrees (when d is given).
    pub four_vs_three_deg: Option<f64>,
    /// First-order 1σ of the reference angles, degrees (from the survey accuracy, or
    /// `reference_sigma_deg` for angle references).
    pub reference_sigma_deg: Option<AttitudeDeg>,
    /// Rigid-target check of the reflector distances.
    pub rigid: Option<RigidCheck>,
    /// Spread of the repeated readings averaged into this pose's reading.
    pub reading_stats: Option<ReadingStats>,
    /// Problems of this pose, for a person to read.
    pub problems: Vec<Message>,
}

/// Raw axis tilts, degrees.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct TiltsOut {
    pub tilt_x_deg: f64,
    pub tilt_y_deg: f64,
}

/// A pose flagged by a model's outlier test.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Flag {
    /// Index into `report.poses`.
    pub index: usize,
    pub pose: String,
    pub angle: Angle,
    /// The test statistic.
    pub statistic: f64,
    pub test: OutlierTest,
}

/// One compensation model in the report.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ModelReport {
    pub id: crate::models::ModelId,
    pub name: &'static str,
    /// False when the model could not be fitted (see `notes`); its numbers are then null.
    pub ok: bool,
    pub parameters: Option<Parameters>,
    /// When poses are excluded: the parameters fitted with them included, to show what
    /// the exclusion changed.
    pub parameters_all_poses: Option<Parameters>,
    /// The coefficients as a coefficient-set file (parameters in degrees, with the fit
    /// statistics), ready to export.
    pub coefficient_set: Option<CoefficientSet>,
    /// Corrected angles per pose (`null` without a usable reading).
    pub corrected: Vec<Option<RollPitch>>,
    /// reference − corrected per pose, degrees (`null` where either is missing).
    pub residuals: Vec<Option<RollPitch>>,
    /// Leave-one-out prediction residuals per pose, degrees.
    pub loo_residuals: Vec<Option<RollPitch>>,
    /// Over the poses in use.
    pub rms_deg: Option<RollPitch>,
    pub max_abs_deg: Option<RollPitch>,
    pub loo_rms_deg: Option<RollPitch>,
    pub loo_max_abs_deg: Option<RollPitch>,
    /// Goodness of fit: `√(χ²/ν)` with χ² the residuals over the expected noise (reference
    /// σ and inclinometer σ combined) and ν = 2n − parameters. About 1: nothing
    /// systematic left; well above 1: the model misses something.
    pub gof: Option<f64>,
    /// The same per angle (ν = n − parameters per angle).
    pub gof_per_angle: Option<RollPitch>,
    /// Number of fitted parameters.
    pub parameter_count: usize,
    /// The model's one verdict (docs/method.md, "The verdict"). A fit passes when it is
    /// one the target can have, the data can show a verdict, and the 95 % of a corrected
    /// reading (`predicted_95_deg`) is within the tolerance on both angles; a given set
    /// (verify) by the same rule, with no parameters fitted to the poses (its 95 % from
    /// the residuals' scatter beyond what the reference and the inclinometer explain).
    pub pass: bool,
    /// Statistics that disagree with the verdict, each a caution with its meaning (a fit
    /// that passes while its leave-one-out residuals exceed the tolerance): never a
    /// second pass or fail.
    pub cautions: Vec<crate::message::Message>,
    /// For a model that fails while another valid model passes on the same poses: what
    /// the passing model found that this one cannot model (a turn about the vertical, a
    /// scale), with its 95 % (`better_model`). Said before any "more poses", which are
    /// then not advised for this model: more poses do not cure a misfit.
    pub better: Option<crate::message::Message>,
    /// Poses whose outlier statistic exceeds the threshold (`flag_threshold`).
    pub flags: Vec<Flag>,
    pub notes: Vec<Message>,
    /// Half-width of the 95 % interval of a corrected reading's error, degrees, per
    /// angle: `1.96·s·√(1 + p/n)` with s the residual scatter (`RMS·√(n/(n − p))`), p the
    /// parameters per angle and n the poses used (p/n the mean leverage: the parameters'
    /// own uncertainty). `null` without enough poses.
    pub predicted_95_deg: Option<RollPitch>,
    /// Why the fit is one the target cannot have (a reflection, a quarter or half turn,
    /// a scale near 0; see `report::plausible`): such a model never passes and is never
    /// recommended. `null` for a plausible fit.
    pub implausible: Option<Message>,
    /// Why these data cannot show a verdict for the model (too few degrees of freedom,
    /// poses that do not tilt the target, parameters without standard errors; see
    /// `report::insufficient`): it then never passes and is never recommended. `null`
    /// when they can.
    pub insufficient: Option<Message>,
    /// What the coefficients achieve against the tolerance, in one sentence.
    pub verdict: Option<Message>,
    /// When the scatter disagrees with the σ settings by more than a factor 3 (goodness
    /// of fit below 1/3 or above 3): which one the data support and what to change.
    pub noise_check: Option<Message>,
    /// As you go: whether the tolerance is shown, and if not, how many more poses, at
    /// which tilts, would show it with the scatter so far (the verdict's error model).
    /// `null` for a model without a verdict, or one the target cannot have.
    pub more_poses: Option<MorePoses>,
}

/// What more poses would do for a model's verdict.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct MorePoses {
    /// Poses to add: 0 when the tolerance is shown; `null` when no number can show it.
    pub count: Option<usize>,
    /// Where to put them: spread over the tilts the poses so far cover (at most 200
    /// listed), degrees.
    pub tilts_deg: Vec<RollPitch>,
    pub message: Message,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Report {
    pub poses: Vec<PoseReport>,
    /// Number of poses (`poses.length`; the workbench's `update` leaves `poses` empty and
    /// says how many here).
    pub pose_count: usize,
    pub models: Vec<ModelReport>,
    pub problems: Vec<Problem>,
    /// The tolerance used, degrees.
    pub tolerance_deg: f64,
    pub frame: FrameKind,
    /// Number of poses in use.
    pub used_count: usize,
    /// |statistic| above which a pose is flagged.
    pub flag_threshold: f64,
    /// Model with the best leave-one-out accuracy (see `recommendation`).
    pub recommended: Option<crate::models::ModelId>,
    pub recommendation: Option<Message>,
    /// Whether the reference is good enough to judge the tolerance.
    pub accuracy: Accuracy,
}

/// The noise budget against the tolerance.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Accuracy {
    /// Median reference σ over the used poses, degrees (`null` when unknown).
    pub reference_sigma_deg: Option<RollPitch>,
    /// Inclinometer σ used, degrees.
    pub inclinometer_sigma_deg: f64,
    /// √(reference σ² + inclinometer σ²), degrees.
    pub expected_sigma_deg: RollPitch,
    /// 3 × expected σ ≤ tolerance on both angles.
    pub measurable: bool,
    pub message: Message,
    /// Whether the random part per prism in use is the run's own measurement (repeated
    /// shots of pose 1's prisms), with its interval; `null` when the run measured none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub random_part: Option<Message>,
}

impl ModelReport {
    /// The members holding one entry per pose (in `report.poses` order).
    pub const POSE_COLUMNS: [&'static str; 3] = ["corrected", "residuals", "loo_residuals"];
}
