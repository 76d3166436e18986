//! Rigid-target check: the reflectors sit on one rigid screen, so their pairwise
//! distances are the same in every pose. A pose whose distances stray from the medians
//! over all poses by more than a tolerance has a mis-sighted reflector.

/// Pairs of reflector indices (a = 0 … d = 3), in report order.
pub const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
/// Their names, as in the report.
const PAIR_NAMES: [&str; 6] = ["a–b", "a–c", "a–d", "b–c", "b–d", "c–d"];

/// Result of the check for one pose.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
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

/// Median (reorders `values` in place), O(n) expected and O(n log n) at worst; `None`
/// when empty. Values are ordered by `f64::total_cmp` (NaN above +∞); for an even count
/// the mean of the two middle values.
pub fn median(values: &mut [f64]) -> Option<f64> {
    let n = values.len();
    if n == 0 {
        return None;
    }
    let mut window = Vec::new();
    // Local rank of the upper middle value within what is searched.
    let (v, k) = match window_around_middle(values, &mut window) {
        Some(k) => (&mut window[..], k),
        None => (values, n / 2),
    };
    let upper = select(v, k);
    Some(if n % 2 == 1 {
        upper
    } else {
        // After `select` the part below k holds the k smallest (k ≥ 1 here).
        let below = v[..k]
            .iter()
            .copied()
            .max_by(f64::total_cmp)
            .unwrap_or(upper);
        0.5 * (below + upper)
    })
}

/// Values from which a sample picks the window; below `WINDOW_FROM` values the search
/// is over all of them.
const SAMPLE: usize = 1024;
const WINDOW_FROM: usize = 8 * SAMPLE;

/// For many values: copies into `window` those between two order statistics of an
/// evenly spaced sample of 1,024 (its 448th and 576th smallest: the sample's median
/// ± 4σ of its rank), about an eighth of them, and returns the local rank there of the
/// upper middle value, when the window holds both middle values (else `None`, and the
/// whole is searched). One pass of two comparisons per value instead of quickselect's
/// partitions, whose unpredictable branches were most of the rigid-target check's time.
fn window_around_middle(values: &[f64], window: &mut Vec<f64>) -> Option<usize> {
    let n = values.len();
    if n < WINDOW_FROM {
        return None;
    }
    let stride = n / SAMPLE;
    let mut sample: Vec<f64> = values
        .iter()
        .step_by(stride)
        .take(SAMPLE)
        .copied()
        .collect();
    let half = SAMPLE / 2;
    let lo = key(select(&mut sample, half - 64));
    // `select` left the values above half − 64 at or above it: the 128th of those.
    let hi = key(select(&mut sample[half - 64..], 128));
    let mut below = 0;
    window.reserve(n / 4);
    for &x in values {
        let kx = key(x);
        if kx < lo {
            below += 1;
        } else if kx <= hi {
            window.push(x);
        }
    }
    // Both middle values (ranks (n − 1)/2 and n/2) must lie in the window.
    let (first, upper) = ((n - 1) / 2, n / 2);
    (below <= first && upper < below + window.len()).then(|| upper - below)
}

/// `f64::total_cmp`'s order as integers: `key(x) < key(y)` exactly when `x.total_cmp(y)`
/// is `Less`.
fn key(x: f64) -> i64 {
    let bits = x.to_bits() as i64;
    bits ^ ((((bits >> 63) as u64) >> 1) as i64)
}

/// The k-th smallest of `v` by `f64::total_cmp` (`k < v.len()`), reordering `v` so
/// that none larger comes before index k. What std's `select_nth_unstable_by` does, in
/// a fraction of its code in the wasm: quickselect with a median-of-three pivot and
/// Hoare's partition (values equal to the pivot go to both sides, so many equal values
/// cost no more than distinct ones); a range still large after 2·log₂n + 4 rounds
/// (inputs built against the pivot rule) is sorted instead, and one of fewer than 16
/// values by insertion (std's sort in the size-optimised std of the shipped wasm is a
/// heapsort, which took 5 % of a 10-pose report).
fn select(v: &mut [f64], k: usize) -> f64 {
    let (mut lo, mut hi) = (0, v.len() - 1);
    let mut rounds = 2 * (usize::BITS - v.len().leading_zeros()) + 4;
    while hi - lo >= 16 && rounds > 0 {
        rounds -= 1;
        let (a, b, c) = (key(v[lo]), key(v[lo + (hi - lo) / 2]), key(v[hi]));
        let pivot = a.min(b).max(a.max(b).min(c));
        // Afterwards v[lo..=j] ≤ pivot ≤ v[j + 1..=hi], with lo ≤ j < hi (the pivot is
        // the median of three positions, so each side holds one of them).
        let (mut i, mut j) = (lo, hi);
        loop {
            while key(v[i]) < pivot {
                i += 1;
            }
            while key(v[j]) > pivot {
                j -= 1;
            }
            if i >= j {
                break;
            }
            v.swap(i, j);
            i += 1;
            j -= 1;
        }
        if k <= j {
            hi = j;
        } else {
            lo = j + 1;
        }
    }
    if let Some(rest) = v.get_mut(lo..=hi) {
        if rest.len() < 16 {
            insertion_sort(rest);
        } else {
            rest.sort_unstable_by(f64::total_cmp);
        }
    }
    v[k]
}

/// Sorts `v` by `f64::total_cmp`, by insertion: for the few values `select` leaves.
fn insertion_sort(v: &mut [f64]) {
    for i in 1..v.len() {
        let x = v[i];
        let kx = key(x);
        let mut j = i;
        while j > 0 && key(v[j - 1]) > kx {
            v[j] = v[j - 1];
            j -= 1;
        }
        v[j] = x;
    }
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
    let mut column = Vec::with_capacity(dists.len());
    let medians: [Option<f64>; 6] = std::array::from_fn(|k| {
        column.clear();
        column.extend(dists.iter().map(|d| d[k]).filter(|d| d.is_finite()));
        median(&mut column)
    });
    dists
        .iter()
        .map(|d| {
            if !with_three(d) {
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
        })
        .collect()
}
