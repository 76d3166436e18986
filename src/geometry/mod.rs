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

/// Eigenvalues of a symmetric 3×3 matrix (its upper triangle is read), ascending; see
/// [`symmetric_eigen`].
pub fn symmetric_eigenvalues(s: &Matrix3<f64>) -> Option<[f64; 3]> {
    symmetric_eigen(s).map(|(e, _)| e)
}

/// Eigenvalues (ascending) and unit eigenvectors (the columns, in the same order, a
/// rotation or a reflection) of a symmetric 3×3 matrix (its upper triangle is read), by
/// cyclic Jacobi rotations: eigenvalues to a few units of rounding of the largest
/// |eigenvalue|, also when repeated or clustered (where the closed trigonometric form
/// loses half the digits). `None` when an element is not finite.
// Once per M4 fit (its condition test) and in Wahba's fallback: not per pose.
#[inline(never)]
pub fn symmetric_eigen(s: &Matrix3<f64>) -> Option<([f64; 3], Matrix3<f64>)> {
    let mut a = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in i..3 {
            a[i][j] = s[(i, j)];
            a[j][i] = s[(i, j)];
        }
    }
    if a.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let mut v = Matrix3::identity();
    // Quadratic convergence: a handful of sweeps; the bound is only a guard.
    for _ in 0..50 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        let diag = a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2);
        if off <= (f64::EPSILON * f64::EPSILON / 4.0) * diag || off == 0.0 {
            break;
        }
        for (p, q, r) in [(0, 1, 2), (0, 2, 1), (1, 2, 0)] {
            let apq = a[p][q];
            if apq == 0.0 {
                continue;
            }
            // The rotation zeroing a[p][q]: t = tan of its angle, the smaller root.
            let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
            let t = if theta.abs() > 1e150 {
                0.5 / theta
            } else {
                theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
            };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let sn = t * c;
            a[p][p] -= t * apq;
            a[q][q] += t * apq;
            a[p][q] = 0.0;
            a[q][p] = 0.0;
            let (arp, arq) = (a[r][p], a[r][q]);
            a[r][p] = c * arp - sn * arq;
            a[p][r] = a[r][p];
            a[r][q] = sn * arp + c * arq;
            a[q][r] = a[r][q];
            for k in 0..3 {
                let (vkp, vkq) = (v[(k, p)], v[(k, q)]);
                v[(k, p)] = c * vkp - sn * vkq;
                v[(k, q)] = sn * vkp + c * vkq;
            }
        }
    }
    // Ascending, ties in index order: a bubble sort of three (std's sort would bring its
    // own code into the wasm for this one use).
    let mut order = [0usize, 1, 2];
    for (i, j) in [(0, 1), (1, 2), (0, 1)] {
        if a[order[i]][order[i]]
            .total_cmp(&a[order[j]][order[j]])
            .is_gt()
        {
            order.swap(i, j);
        }
    }
    let vectors = Matrix3::from_columns(&order.map(|k| v.column(k).into_owned()));
    Some((order.map(|k| a[k][k]), vectors))
}

pub use euler::{
    attitude_from_matrix, matrix_from_attitude, roll_pitch_from_up, rot_x, rot_y, rot_z,
    up_from_roll_pitch, Attitude,
};
pub use frame::{
    four_point_frame, four_point_frame_from, rotation_angle_between,
    smallest_eigenvector as smallest_eigenvector_for_tests, three_point_frame, FrameError,
};
