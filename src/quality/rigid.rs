//! Rigid-target check: the reflectors sit on one rigid screen, so their pairwise
//! distances are the same in every pose. A pose whose distances stray from the medians
//! over all poses by more than a tolerance has a mis-sighted reflector.

/// Pairs of reflector indices (a = 0 … d = 3), in report order.
pub const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
/// Their names, as in the report.
const PAIR_NAMES: [&str; 6] = ["a–b", "a–c", "a–d", "b–c", "b–d", "c–d"];

/// Result of the check for one pose.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct RigidCheck {
    /// Largest |distance − median| over the pose's pairs, millimetres.
    pub max_deviation_mm: f64,
    /// The pair with that deviation, e.g. "a–c".
    pub worst_pair: &'static str,
    /// Reflector most likely at fault (largest summed deviation over its pairs), when
    /// the pose fails.
    pub suspect: Option<char>,
    /// All deviations within tolerance.
    pub ok: bool,
}

fn letter(i: usize) -> char {
    ['a', 'b', 'c', 'd'].get(i).copied().unwrap_or('?')
}

fn distance(p: &[f64; 3], q: &[f64; 3]) -> f64 {
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

/// The six pairwise distances of a pose's reflectors a, b, c, d in [`PAIRS`] order,
/// metres; NaN where a reflector is missing or a distance is not finite.
pub fn pair_distances(pose: &[Option<[f64; 3]>; 4]) -> [f64; 6] {
    PAIRS.map(|(i, j)| match (pose[i], pose[j]) {
        (Some(p), Some(q)) => distance(&p, &q),
        _ => f64::NAN,
    })
}

/// Checks every pose. `poses[i]` holds the reflectors a, b, c, d (any may be missing);
/// poses with fewer than three reflectors get `None`. Needs three or more poses to form
/// meaningful medians; with fewer every entry is `None`.
pub fn rigid_check(poses: &[[Option<[f64; 3]>; 4]], tolerance_mm: f64) -> Vec<Option<RigidCheck>> {
    let dists: Vec<[f64; 6]> = poses.iter().map(pair_distances).collect();
    rigid_check_distances(&dists, tolerance_mm)
}

/// As [`rigid_check`], from each pose's [`pair_distances`]: a pose counts when at
/// least three of its distances are finite (three reflectors or more).
pub fn rigid_check_distances(dists: &[[f64; 6]], tolerance_mm: f64) -> Vec<Option<RigidCheck>> {
    let with_three = |d: &[f64; 6]| d.iter().filter(|v| v.is_finite()).count() >= 3;
    if dists.iter().filter(|d| with_three(d)).count() < 3 {
        return vec![None; dists.len()];
    }
    let medians = medians_of(dists);
    dists
        .iter()
        .map(|d| judge(d, &medians, tolerance_mm))
        .collect()
}

/// The median of each pair's distance over `dists` (`None` where no pose has it).
fn medians_of(dists: &[[f64; 6]]) -> [Option<f64>; 6] {
    let mut column = Vec::with_capacity(dists.len());
    std::array::from_fn(|k| {
        column.clear();
        column.extend(dists.iter().map(|d| d[k]).filter(|d| d.is_finite()));
        crate::stats::median(&mut column)
    })
}

/// Checks a new pose's distances `pose` against the medians of the poses measured before
/// it (`earlier`), as a calibration run does the moment a pose is measured: `None` when
/// the pose has fewer than three reflectors or no earlier pose has three.
pub fn check_against(
    earlier: &[[f64; 6]],
    pose: &[f64; 6],
    tolerance_mm: f64,
) -> Option<RigidCheck> {
    let with_three = |d: &[f64; 6]| d.iter().filter(|v| v.is_finite()).count() >= 3;
    if !earlier.iter().any(with_three) {
        return None;
    }
    judge(pose, &medians_of(earlier), tolerance_mm)
}

/// One pose's distances against the medians.
fn judge(d: &[f64; 6], medians: &[Option<f64>; 6], tolerance_mm: f64) -> Option<RigidCheck> {
    if d.iter().filter(|v| v.is_finite()).count() < 3 {
        return None;
    }
    let mut per_reflector = [0.0f64; 4];
    let mut worst: Option<(f64, usize)> = None;
    for (k, &pair) in PAIRS.iter().enumerate() {
        let (true, Some(m)) = (d[k].is_finite(), medians[k]) else {
            continue;
        };
        let dev_mm = (d[k] - m).abs() * 1000.0;
        per_reflector[pair.0] += dev_mm;
        per_reflector[pair.1] += dev_mm;
        if worst.is_none_or(|(w, _)| dev_mm > w) {
            worst = Some((dev_mm, k));
        }
    }
    let (max_dev, worst_k) = worst?;
    let ok = max_dev <= tolerance_mm;
    let suspect = (!ok).then(|| {
        let mut best = 0;
        for r in 1..4 {
            if per_reflector[r] > per_reflector[best] {
                best = r;
            }
        }
        letter(best)
    });
    Some(RigidCheck {
        max_deviation_mm: max_dev,
        worst_pair: PAIR_NAMES[worst_k],
        suspect,
        ok,
    })
}
