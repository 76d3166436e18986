//! What a plan is made of: the suggested tilts and the reflectors' layout.

use crate::angles::RollPitch;
use crate::geometry::three_point_frame;
use crate::message::Message;
use nalgebra::Vector3;

/// `count` tilts spread over ±`range_deg`: roll on an even grid, pitch on the same grid in
/// the order of a stride coprime with `count`, so that both angles cover their range and
/// do not move together (the corners and the centre both appear for 9 or more).
pub fn suggested_tilts(count: usize, range_deg: RollPitch) -> Vec<RollPitch> {
    let grid = |i: usize, r: f64| {
        if count == 1 {
            0.0
        } else {
            r * (2.0 * i as f64 / (count - 1) as f64 - 1.0)
        }
    };
    // The stride nearest the golden section that is coprime with `count`.
    let mut stride = ((count as f64) * 0.618).round().max(1.0) as usize;
    while count > 1 && gcd(stride, count) != 1 {
        stride += 1;
    }
    (0..count)
        .map(|i| {
            RollPitch::new(
                grid(i, range_deg.roll_deg),
                grid((i * stride) % count.max(1), range_deg.pitch_deg),
            )
        })
        .collect()
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// The usual rectangle: a, b along the bottom edge (`width_m` apart), c above a and d above
/// b (`height_m`), centred, in the target's frame; metres.
pub fn rectangle(width_m: f64, height_m: f64) -> [Vector3<f64>; 4] {
    let (w, h) = (width_m / 2.0, height_m / 2.0);
    [
        Vector3::new(-w, 0.0, -h),
        Vector3::new(w, 0.0, -h),
        Vector3::new(-w, 0.0, h),
        Vector3::new(w, 0.0, h),
    ]
}

/// The layout of measured reflectors (any frame, metres) in the target's own frame: their
/// three-point frame's rotation applied to each point less their centroid. Without d, d
/// completes the parallelogram (`b + c − a`).
pub fn layout_from_reflectors(
    a: [f64; 3],
    b: [f64; 3],
    c: [f64; 3],
    d: Option<[f64; 3]>,
) -> Result<[Vector3<f64>; 4], Message> {
    let v = |p: [f64; 3]| Vector3::new(p[0], p[1], p[2]);
    let (a, b, c) = (v(a), v(b), v(c));
    let d = d.map(v).unwrap_or(b + c - a);
    let r = three_point_frame(&a, &b, &c).map_err(|e| e.message())?;
    let centroid = (a + b + c + d) / 4.0;
    Ok([a, b, c, d].map(|p| r * (p - centroid)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_measured_rectangle_comes_back_as_its_layout() {
        // A 0.4 × 0.3 rectangle, rolled, pitched and turned, far from the origin.
        let r = crate::geometry::euler::matrix_from_attitude(&crate::geometry::euler::Attitude {
            roll_rad: 0.05,
            pitch_rad: -0.08,
            azimuth_rad: 2.0,
        });
        let t = Vector3::new(500_000.0, 3_000_000.0, 12.0);
        let want = rectangle(0.4, 0.3);
        let p = want.map(|q| {
            let g = r.transpose() * q + t;
            [g.x, g.y, g.z]
        });
        let got = layout_from_reflectors(p[0], p[1], p[2], None).unwrap();
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).norm() < 1e-9, "{g} vs {w}");
        }
    }
}
