//! Frames and angles against matrices built directly from the conventions in docs/method.md.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::geometry::*;
use inclinocal::inclinometer::{
    angles_from_tilts, reading_from_tilts, tilts_from_angles, TiltError,
};
use nalgebra::{Matrix3, Vector3};

/// Round-trip tolerance on angles, degrees.
const TOL_DEG: f64 = 1e-12;

fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// `R` written out by hand from eq. 8 (Ry·Rx·Rz multiplied out), independent of the
/// code's matrix products.
fn eq8(a: f64, b: f64, g: f64) -> Matrix3<f64> {
    let (sa, ca) = a.sin_cos();
    let (sb, cb) = b.sin_cos();
    let (sg, cg) = g.sin_cos();
    Matrix3::new(
        cb * cg - sb * sa * sg,
        cb * sg + sb * sa * cg,
        -sb * ca,
        -ca * sg,
        ca * cg,
        sa,
        sb * cg + cb * sa * sg,
        sb * sg - cb * sa * cg,
        cb * ca,
    )
}

fn check_round_trip(a_deg: f64, b_deg: f64, g_deg: f64) {
    let r = eq8(deg(a_deg), deg(b_deg), deg(g_deg));
    let built = matrix_from_attitude(&Attitude {
        roll_rad: deg(a_deg),
        pitch_rad: deg(b_deg),
        azimuth_rad: deg(g_deg),
    });
    assert!((built - r).abs().max() < 1e-15, "eq. 8 mismatch");
    let att = attitude_from_matrix(&r).expect("decomposable");
    assert!((att.roll_rad.to_degrees() - a_deg).abs() < TOL_DEG);
    assert!((att.pitch_rad.to_degrees() - b_deg).abs() < TOL_DEG);
    assert!((att.azimuth_rad.to_degrees() - g_deg).abs() < TOL_DEG);
}

#[test]
fn pure_roll_pitch_azimuth_and_combined_round_trip() {
    check_round_trip(7.5, 0.0, 0.0);
    check_round_trip(0.0, -12.25, 0.0);
    check_round_trip(0.0, 0.0, 123.0);
    check_round_trip(-3.1, 4.7, -160.0);
    check_round_trip(45.0, 100.0, 10.0);
    check_round_trip(-89.0, -179.0, 179.0);
}

#[test]
fn pure_rotations_match_the_elementary_matrices() {
    // Pure α: R = Rx(α) whose row 2 is (0, cos α, sin α).
    let r = rot_x(deg(30.0));
    assert!((r[(1, 2)] - 0.5).abs() < 1e-15 && (r[(2, 1)] + 0.5).abs() < 1e-15);
    // Pure β: R = Ry(β) with r13 = −sin β.
    let r = rot_y(deg(30.0));
    assert!((r[(0, 2)] + 0.5).abs() < 1e-15);
    // Pure γ: r12 = sin γ.
    let r = rot_z(deg(30.0));
    assert!((r[(0, 1)] - 0.5).abs() < 1e-15);
}

#[test]
fn gimbal_lock_is_refused() {
    assert!(attitude_from_matrix(&rot_x(deg(90.0))).is_none());
    let mut nan = Matrix3::identity();
    nan[(0, 0)] = f64::NAN;
    assert!(attitude_from_matrix(&nan).is_none());
}

#[test]
fn up_vector_is_third_column_of_r() {
    let (a, b, g) = (deg(5.0), deg(-8.0), deg(40.0));
    let u = up_from_roll_pitch(a, b);
    let r = eq8(a, b, g);
    let col = r * Vector3::z();
    assert!((u - col).norm() < 1e-15);
    let (a2, b2) = roll_pitch_from_up(&(u * 3.0)).unwrap();
    assert!((a2 - a).abs() < 1e-15 && (b2 - b).abs() < 1e-15);
}

/// Places reflectors a = (−w, 0, −h), b = (w, 0, −h), c = (−w, 0, h) (d = (w, 0, h))
/// with p = Rᵀ·p_s + t, as the Fig. 5 layout of docs/method.md.
fn place(r: &Matrix3<f64>, t: Vector3<f64>) -> [Vector3<f64>; 4] {
    let (w, h) = (0.2, 0.15);
    [(-w, -h), (w, -h), (-w, h), (w, h)].map(|(x, z)| r.transpose() * Vector3::new(x, 0.0, z) + t)
}

#[test]
fn three_point_frame_recovers_the_placed_attitude() {
    let r = eq8(deg(3.0), deg(-2.0), deg(75.0));
    let [a, b, c, d] = place(&r, Vector3::new(1000.0, 2000.0, 30.0));
    let f = three_point_frame(&a, &b, &c).unwrap();
    assert!((f - r).abs().max() < 1e-12);
    // Orthonormal with determinant +1.
    assert!((f * f.transpose() - Matrix3::identity()).abs().max() < 1e-14);
    assert!((f.determinant() - 1.0).abs() < 1e-14);
    let four = four_point_frame(&a, &b, &c, &d).unwrap();
    assert!(rotation_angle_between(&f, &four) < 1e-10);
}

#[test]
fn rotation_angle_between_frames_is_exact_for_small_and_large_angles() {
    // A frame turned by θ about an oblique axis (Rodrigues' formula written out here):
    // the angle comes back within 1e-15 rad + 1e-9·θ (the frames' own rounding is
    // ~1e-16) from 1e-8 rad up to 3 rad. acos((tr − 1)/2) gives 0 at 1e-8 rad: the
    // trace keeps 1 − θ²/2 to only ~1e-16.
    let base = eq8(deg(3.0), deg(-2.0), deg(75.0));
    let axis = Vector3::new(0.3, -0.5, 0.81).normalize();
    let k = Matrix3::new(
        0.0, -axis.z, axis.y, axis.z, 0.0, -axis.x, -axis.y, axis.x, 0.0,
    );
    for theta in [1e-8f64, 1e-6, 1e-3, 0.1, 1.0, 3.0] {
        let turn = Matrix3::identity() + k * theta.sin() + k * k * (1.0 - theta.cos());
        let got = rotation_angle_between(&base, &(turn * base));
        let tol = 1e-15 + 1e-9 * theta;
        assert!((got - theta).abs() < tol, "θ = {theta}: {got}");
        let back = rotation_angle_between(&(turn * base), &base);
        assert!((back - theta).abs() < tol, "θ = {theta} back: {back}");
    }
    assert_eq!(rotation_angle_between(&base, &base), 0.0);
}

#[test]
fn grid_coordinates_of_ten_million_metres_lose_no_precision() {
    let r = eq8(deg(1.234), deg(-0.567), deg(10.0));
    let [a, b, c, _] = place(&r, Vector3::new(0.0, 0.0, 0.0));
    let t = Vector3::new(1.0e7, 1.0e7, 1.0e3);
    let f0 = three_point_frame(&a, &b, &c).unwrap();
    let f1 = three_point_frame(&(a + t), &(b + t), &(c + t)).unwrap();
    let (p0, p1) = (
        attitude_from_matrix(&f0).unwrap(),
        attitude_from_matrix(&f1).unwrap(),
    );
    // f64 spacing at 1e7 m is 1.9e-9 m; over 0.3 m lever that is < 1e-6°.
    assert!((p0.roll_rad - p1.roll_rad).to_degrees().abs() < 1e-6);
    assert!((p0.pitch_rad - p1.pitch_rad).to_degrees().abs() < 1e-6);
}

#[test]
fn degenerate_reflectors_are_errors_not_panics() {
    let a = Vector3::new(0.0, 0.0, 0.0);
    let b = Vector3::new(1.0, 0.0, 0.0);
    assert_eq!(
        three_point_frame(&a, &a, &b),
        Err(TargetFrameError::Coincident('a', 'b'))
    );
    assert_eq!(
        three_point_frame(&a, &b, &Vector3::new(2.0, 0.0, 0.0)),
        Err(TargetFrameError::Collinear)
    );
    assert_eq!(
        three_point_frame(&a, &b, &Vector3::new(f64::NAN, 0.0, 0.0)),
        Err(TargetFrameError::NotFinite)
    );
}

#[test]
fn raw_tilts_to_angles() {
    // Ideal sensor: θy = α, sin θx = −cos α · sin β (docs/method.md).
    let (a, b) = (deg(6.0), deg(-9.0));
    let tx = (-a.cos() * b.sin()).asin();
    let ty = a;
    let (tx2, ty2) = tilts_from_angles(a, b);
    assert!((tx - tx2).abs() < 1e-15 && (ty - ty2).abs() < 1e-15);
    let (a2, b2) = angles_from_tilts(tx, ty).unwrap();
    assert!((a2 - a).to_degrees().abs() < 1e-12 && (b2 - b).to_degrees().abs() < 1e-12);
    // The paper's eq. 6 form (cosine on α) differs by ~0.15° at 10°/10°; ours is exact.
    let (a, b) = (deg(10.0), deg(10.0));
    let (tx, ty) = tilts_from_angles(a, b);
    let eq6_alpha = (ty.sin() / (-tx).cos()).asin();
    assert!((eq6_alpha - a).to_degrees().abs() > 0.1);
    let (a2, _) = angles_from_tilts(tx, ty).unwrap();
    assert!((a2 - a).to_degrees().abs() < 1e-12);
}

#[test]
fn up_from_raw_tilts_is_up_from_the_angles_they_give() {
    // `reading_from_tilts` hands back "up" straight from the tilts; it must be the vector
    // of eq. 8's third column at the angles it returns (to 1e-15 per component), over
    // tilts up to ±60° on each axis, signs and zero included, wherever the sensor's
    // vertical is more than ~18° from horizontal (sin²θx + sin²θy ≤ 0.9). Nearer the
    // horizontal, u_z = √(1 − sin²θx − sin²θy) takes the rounding of a difference near 0
    // into a square root (u_z ≈ 1e-8 from 1e-16) and asin of a value near 1 loses digits
    // of β′ the same way: no inclinometer is read there.
    let mut checked = 0;
    for i in -12..=12 {
        for j in -12..=12 {
            let (tx, ty) = (deg(5.0 * i as f64), deg(5.0 * j as f64));
            if tx.sin().powi(2) + ty.sin().powi(2) > 0.9 {
                continue;
            }
            let ((a, b), up) = reading_from_tilts(tx, ty).unwrap();
            let expect = up_from_roll_pitch(a, b);
            assert!(
                (up - expect).abs().max() < 1e-15,
                "{i} {j}: {up} vs {expect}"
            );
            checked += 1;
        }
    }
    assert!(checked > 350, "{checked}");
}

#[test]
fn impossible_tilts_are_refused() {
    assert_eq!(
        angles_from_tilts(deg(90.0), 0.0),
        Err(TiltError::OutOfRange)
    );
    assert_eq!(
        angles_from_tilts(deg(60.0), deg(60.0)),
        Err(TiltError::Inconsistent)
    );
    assert_eq!(angles_from_tilts(f64::NAN, 0.0), Err(TiltError::NotFinite));
}
