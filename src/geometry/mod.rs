//! Geometry: the target frame from reflectors, the paper's angle decomposition, and
//! small pieces of 3×3 linear algebra.

pub mod euler;
pub mod frame;

use nalgebra::Matrix3;

/// The adjugate `adj(M) = det(M)·M⁻¹` of a 3×3 matrix (defined when M is singular too).
pub fn adjugate(m: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        m.m22 * m.m33 - m.m23 * m.m32,
        m.m13 * m.m32 - m.m12 * m.m33,
        m.m12 * m.m23 - m.m13 * m.m22,
        m.m23 * m.m31 - m.m21 * m.m33,
        m.m11 * m.m33 - m.m13 * m.m31,
        m.m13 * m.m21 - m.m11 * m.m23,
        m.m21 * m.m32 - m.m22 * m.m31,
        m.m12 * m.m31 - m.m11 * m.m32,
        m.m11 * m.m22 - m.m12 * m.m21,
    )
}

/// Eigenvalues of a symmetric 3×3 matrix (its lower triangle is read), ascending, by
/// nalgebra's `SymmetricEigen`; `None` when an element is not finite or the iteration
/// does not converge.
pub fn symmetric_eigenvalues(s: &Matrix3<f64>) -> Option<[f64; 3]> {
    if s.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let e = nalgebra::SymmetricEigen::try_new(*s, f64::EPSILON, 1000)?.eigenvalues;
    let mut v = [e[0], e[1], e[2]];
    v.sort_by(f64::total_cmp);
    Some(v)
}

pub use euler::{
    attitude_from_matrix, matrix_from_attitude, roll_pitch_from_up, rot_x, rot_y, rot_z,
    up_from_roll_pitch, Attitude,
};
pub use frame::{
    four_point_frame, four_point_frame_from, rotation_angle_between,
    smallest_eigenvector as smallest_eigenvector_for_tests, three_point_frame, TargetFrameError,
};
