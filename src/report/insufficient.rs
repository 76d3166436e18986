//! Data that cannot show a verdict. A model's verdict needs poses that tilt the target
//! (its reference angles span at least [`MIN_SPAN_DEG`] on each axis: identical poses, or
//! references that do not vary, test nothing but an offset at one attitude), residual
//! degrees of freedom to estimate the scatter (at least [`MIN_DOF`] per angle: with 0 the
//! residuals are 0 by construction, with 1 or 2 their scatter is a guess), and standard
//! errors for its parameters. A model without them never passes and is never
//! recommended; one sentence says why and what would do.

use super::types::{ModelReport, PoseReport, RollPitch};
use crate::format::fixed;
use crate::message;
use crate::message::Message;
use crate::models::Parameters;

/// Smallest span (max − min) of the used poses' reference roll and pitch, degrees.
pub const MIN_SPAN_DEG: f64 = 1.0;
/// Fewest residual degrees of freedom per angle (poses − parameters per angle).
pub const MIN_DOF: f64 = 3.0;

/// The span (max − min) of the used poses' reference roll and pitch, degrees; 0 for
/// fewer than two.
pub fn reference_span(poses: &[PoseReport]) -> RollPitch {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for r in poses.iter().filter(|p| p.used).filter_map(|p| p.reference) {
        for (k, v) in [r.roll_deg, r.pitch_deg].into_iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    let span = |k: usize| if hi[k] >= lo[k] { hi[k] - lo[k] } else { 0.0 };
    RollPitch {
        roll_deg: span(0),
        pitch_deg: span(1),
    }
}

/// Whether every standard error the model reports is known.
fn standard_errors_known(p: &Parameters) -> bool {
    let se: Vec<Option<f64>> = match p {
        Parameters::M0(m) => vec![m.se_b1_deg, m.se_b2_deg],
        Parameters::M1(m) => vec![m.se_delta_alpha_deg, m.se_delta_beta_deg],
        Parameters::M2(m) => vec![m.se_k1, m.se_b1_deg, m.se_k2, m.se_b2_deg],
        Parameters::M3(m) => {
            let mut v: Vec<Option<f64>> = m.se_K.iter().flatten().copied().collect();
            v.extend(m.se_b_deg);
            v
        }
        Parameters::M4(m) => vec![m.se_delta_alpha_deg, m.se_delta_beta_deg, m.se_psi_deg],
    };
    se.iter().all(|s| s.is_some_and(f64::is_finite))
}

/// Why model `m`, over `n` poses whose references span `span`, cannot show a verdict.
/// `fitted`: its parameters were fitted to these poses (a coefficient set being verified
/// was not: it needs no degrees of freedom and brings no standard errors).
pub fn why(m: &ModelReport, n: usize, span: RollPitch, fitted: bool) -> Option<Message> {
    let model = m.id.as_str();
    let p = m.parameter_count as f64 / 2.0;
    let dof = n as f64 - p;
    if fitted && dof < MIN_DOF {
        let needed = (MIN_DOF + p).ceil();
        return Some(message!(
            "insufficient_dof",
            "{model} leaves {dof} degree(s) of freedom per angle with {poses} poses ({parameters} parameters per angle): too few to estimate the scatter, so no verdict; at least {needed} poses are needed",
            model,
            dof = crate::format::num(dof.max(0.0)),
            poses = n,
            parameters = crate::format::num(p),
            needed = crate::format::num(needed)
        ));
    }
    if span.roll_deg < MIN_SPAN_DEG || span.pitch_deg < MIN_SPAN_DEG {
        return Some(message!(
            "insufficient_span",
            "the poses' reference angles span only {roll_deg}° of roll and {pitch_deg}° of pitch: poses that do not tilt the target test nothing but an offset at one attitude, so no verdict; tilt the target over at least {min_deg}° on each axis",
            roll_deg = fixed(span.roll_deg, 3),
            pitch_deg = fixed(span.pitch_deg, 3),
            min_deg = crate::format::num(MIN_SPAN_DEG)
        ));
    }
    if fitted && !m.parameters.as_ref().is_some_and(standard_errors_known) {
        return Some(message!(
            "insufficient_standard_errors",
            "{model}'s parameters have no standard errors with these poses (they do not determine it), so no verdict",
            model
        ));
    }
    None
}
