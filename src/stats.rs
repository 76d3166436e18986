//! Statistics shared by the readers, the checks and the report.

/// Median (reorders `values` in place, std's `select_nth_unstable_by`), O(n); `None`
/// when empty. Values are ordered by `f64::total_cmp` (NaN above +∞); for an even count
/// the mean of the two middle values.
pub fn median(values: &mut [f64]) -> Option<f64> {
    let n = values.len();
    if n == 0 {
        return None;
    }
    let (below, upper, _) = values.select_nth_unstable_by(n / 2, f64::total_cmp);
    let upper = *upper;
    Some(if n % 2 == 1 {
        upper
    } else {
        // The part below n/2 holds the n/2 smallest (n/2 ≥ 1 here).
        let lower = below
            .iter()
            .copied()
            .max_by(f64::total_cmp)
            .unwrap_or(upper);
        0.5 * (lower + upper)
    })
}
