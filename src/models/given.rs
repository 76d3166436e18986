//! Parameters for display from a given coefficient set (no fit, so no standard errors).

use super::m0::M0Params;
use super::m1::M1Params;
use super::m2::M2Params;
use super::m3::M3Params;
use super::m4::M4Params;
use super::{psi_from_k, Coefficients, Parameters};
use crate::geometry::{rot_x, rot_y};

/// The report's parameters for coefficients that were given, not fitted.
pub fn parameters_of(c: &Coefficients) -> Parameters {
    let d = f64::to_degrees;
    match *c {
        Coefficients::M0 { b1_rad, b2_rad } => Parameters::M0(M0Params {
            b1_deg: d(b1_rad),
            b2_deg: d(b2_rad),
            se_b1_deg: None,
            se_b2_deg: None,
        }),
        Coefficients::M1 {
            delta_alpha_rad: da,
            delta_beta_rad: db,
        } => {
            let exact = rot_y(db) * rot_x(da);
            Parameters::M1(M1Params {
                delta_alpha_deg: d(da),
                delta_beta_deg: d(db),
                se_delta_alpha_deg: None,
                se_delta_beta_deg: None,
                delta: [[1.0, 0.0, -db], [0.0, 1.0, da], [db, -da, 1.0]],
                delta_exact: [0, 1, 2].map(|i| [0, 1, 2].map(|j| exact[(i, j)])),
            })
        }
        Coefficients::M2 {
            k1,
            b1_rad,
            k2,
            b2_rad,
        } => Parameters::M2(M2Params {
            k1,
            b1_deg: d(b1_rad),
            k2,
            b2_deg: d(b2_rad),
            se_k1: None,
            se_b1_deg: None,
            se_k2: None,
            se_b2_deg: None,
            r2_roll: None,
            r2_pitch: None,
        }),
        Coefficients::M3 { k, b_rad } => Parameters::M3(M3Params {
            K: [[k[(0, 0)], k[(0, 1)]], [k[(1, 0)], k[(1, 1)]]],
            b_deg: [d(b_rad.x), d(b_rad.y)],
            psi_deg: d(psi_from_k(&k)),
            se_K: [[None; 2]; 2],
            se_b_deg: [None; 2],
            r2_roll: None,
            r2_pitch: None,
        }),
        Coefficients::M4 {
            delta_alpha_rad,
            delta_beta_rad,
            psi_rad,
        } => Parameters::M4(M4Params {
            delta_alpha_deg: d(delta_alpha_rad),
            delta_beta_deg: d(delta_beta_rad),
            psi_deg: d(psi_rad),
            se_delta_alpha_deg: None,
            se_delta_beta_deg: None,
            se_psi_deg: None,
        }),
    }
}
