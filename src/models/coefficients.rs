//! Coefficient sets of the compensation models and how each corrects a reading.
//!
//! A reading is (α′, β′) in radians; a correction returns (α, β) in radians.

use crate::geometry::{roll_pitch_from_up, rot_x, rot_y, rot_z, up_from_roll_pitch};
use nalgebra::{Matrix2, Matrix3, Vector2};

/// Model identifiers, in the order the report lists them.
/// In JSON `"M0"` … `"M4"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum ModelId {
    /// Mean offset, the paper's "existing method".
    M0,
    /// Error matrix δ, eqs. 9–12.
    M1,
    /// Per-axis linear, eq. 13 (the paper's final model).
    M2,
    /// Coupled affine, `[α, β]ᵀ = K·[α′, β′]ᵀ + b`.
    M3,
    /// Mounting rotation `u_q = Q·u_s`.
    M4,
}

impl ModelId {
    /// All models.
    pub const ALL: [ModelId; 5] = [
        ModelId::M0,
        ModelId::M1,
        ModelId::M2,
        ModelId::M3,
        ModelId::M4,
    ];

    /// "M0" … "M4".
    pub fn as_str(self) -> &'static str {
        match self {
            ModelId::M0 => "M0",
            ModelId::M1 => "M1",
            ModelId::M2 => "M2",
            ModelId::M3 => "M3",
            ModelId::M4 => "M4",
        }
    }

    /// Parses "M0" … "M4" (case-insensitive).
    pub fn parse(s: &str) -> Option<ModelId> {
        ModelId::ALL
            .into_iter()
            .find(|m| m.as_str().eq_ignore_ascii_case(s.trim()))
    }

    /// Number of fitted parameters, both angles together.
    pub fn parameter_count(self) -> usize {
        match self {
            ModelId::M0 | ModelId::M1 => 2,
            ModelId::M2 => 4,
            ModelId::M3 => 6,
            ModelId::M4 => 3,
        }
    }

    /// Human-readable name.
    pub fn name(self) -> &'static str {
        match self {
            ModelId::M0 => "Mean offset (the paper's existing method)",
            ModelId::M1 => "Error matrix δ (eqs. 9–12)",
            ModelId::M2 => "Per-axis linear (eq. 13, the paper's model)",
            ModelId::M3 => "Coupled affine K·[α′, β′] + b",
            ModelId::M4 => "Mounting rotation Q (Wahba, exact)",
        }
    }
}

impl std::fmt::Display for ModelId {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The parameters of one model, angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Coefficients {
    /// `α = α′ + b₁`, `β = β′ + b₂`.
    M0 { b1_rad: f64, b2_rad: f64 },
    /// First two rows of eq. 12 with δ of eq. 11: `α = α′ − δβ`, `β = β′ + δα`.
    M1 {
        delta_alpha_rad: f64,
        delta_beta_rad: f64,
    },
    /// `α = k₁α′ + b₁`, `β = k₂β′ + b₂`.
    M2 {
        k1: f64,
        b1_rad: f64,
        k2: f64,
        b2_rad: f64,
    },
    /// `[α, β]ᵀ = K·[α′, β′]ᵀ + b`.
    M3 {
        k: Matrix2<f64>,
        b_rad: Vector2<f64>,
    },
    /// `Q = Ry(δβ)·Rx(δα)·Rz(ψ)`, `u_q = Q·u_s`.
    M4 {
        delta_alpha_rad: f64,
        delta_beta_rad: f64,
        psi_rad: f64,
    },
}

impl Coefficients {
    /// Which model these coefficients belong to.
    pub fn model(&self) -> ModelId {
        match self {
            Coefficients::M0 { .. } => ModelId::M0,
            Coefficients::M1 { .. } => ModelId::M1,
            Coefficients::M2 { .. } => ModelId::M2,
            Coefficients::M3 { .. } => ModelId::M3,
            Coefficients::M4 { .. } => ModelId::M4,
        }
    }

    /// Corrected (α, β) in radians from a reading (α′, β′) in radians; `None` if the
    /// result is not finite.
    pub fn correct(&self, roll_rad: f64, pitch_rad: f64) -> Option<(f64, f64)> {
        self.corrector().correct(roll_rad, pitch_rad)
    }

    /// A corrector for many readings (M4's rotation built once).
    pub fn corrector(&self) -> Corrector {
        match self.mounting_rotation() {
            Some(q) => Corrector::rotation(&q),
            None => Corrector::Formula(*self),
        }
    }
}

/// Corrects readings with fixed coefficients; see [`Coefficients::corrector`].
#[derive(Debug, Clone, Copy)]
pub enum Corrector {
    /// M0–M3: the formula of the coefficients.
    Formula(Coefficients),
    /// M4: `Qᵀ`, applied to the reading's "up" vector.
    Rotation(Matrix3<f64>),
}

impl Corrector {
    /// Corrects with M4's rotation `q` given as a matrix (for leave-one-out refits,
    /// whose angles are never shown).
    pub fn rotation(q: &Matrix3<f64>) -> Corrector {
        Corrector::Rotation(q.transpose())
    }

    /// As [`Corrector::correct`] for an observation, reusing its "up" vector `u_q`.
    pub fn correct_obs(&self, o: &crate::models::Obs) -> Option<(f64, f64)> {
        match self {
            Corrector::Rotation(q_t) => finite(roll_pitch_from_up(&(q_t * o.u_q))?),
            Corrector::Formula(_) => self.correct(o.reading_rad.0, o.reading_rad.1),
        }
    }

    /// As [`Coefficients::correct`].
    pub fn correct(&self, roll_rad: f64, pitch_rad: f64) -> Option<(f64, f64)> {
        let c = match self {
            Corrector::Rotation(q_t) => {
                let u_q = up_from_roll_pitch(roll_rad, pitch_rad);
                return finite(roll_pitch_from_up(&(q_t * u_q))?);
            }
            Corrector::Formula(c) => *c,
        };
        finite(match c {
            Coefficients::M0 { b1_rad, b2_rad } => (roll_rad + b1_rad, pitch_rad + b2_rad),
            Coefficients::M1 {
                delta_alpha_rad,
                delta_beta_rad,
            } => (roll_rad - delta_beta_rad, pitch_rad + delta_alpha_rad),
            Coefficients::M2 {
                k1,
                b1_rad,
                k2,
                b2_rad,
            } => (k1 * roll_rad + b1_rad, k2 * pitch_rad + b2_rad),
            Coefficients::M3 { k, b_rad } => {
                let v = k * Vector2::new(roll_rad, pitch_rad) + b_rad;
                (v.x, v.y)
            }
            // `corrector()` never makes a formula of M4; its rotation is built there.
            Coefficients::M4 { .. } => return c.corrector().correct(roll_rad, pitch_rad),
        })
    }
}

fn finite(v: (f64, f64)) -> Option<(f64, f64)> {
    (v.0.is_finite() && v.1.is_finite()).then_some(v)
}

impl Coefficients {
    /// M4's `Q = Ry(δβ)·Rx(δα)·Rz(ψ)`; `None` for the other models.
    pub fn mounting_rotation(&self) -> Option<Matrix3<f64>> {
        match *self {
            Coefficients::M4 {
                delta_alpha_rad,
                delta_beta_rad,
                psi_rad,
            } => Some(rot_y(delta_beta_rad) * rot_x(delta_alpha_rad) * rot_z(psi_rad)),
            _ => None,
        }
    }
}

/// Heading misalignment ψ (radians) implied by a 2×2 K: the angle of its rotational
/// part, `atan2(K₂₁ − K₁₂, K₁₁ + K₂₂)`. A sensor turned by ψ about the vertical reads
/// `[α′, β′] ≈ [[cos ψ, sin ψ], [−sin ψ, cos ψ]]·[α, β]`, so `K ≈ [[cos ψ, −sin ψ], [sin ψ, cos ψ]]`.
pub fn psi_from_k(k: &Matrix2<f64>) -> f64 {
    (k[(1, 0)] - k[(0, 1)]).atan2(k[(0, 0)] + k[(1, 1)])
}
