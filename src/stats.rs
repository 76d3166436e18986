//! Statistics shared by the readers, the checks, the report and the plan: the median, and
//! the 95 % quantiles of Student's t and of a mixture of normal errors.

/// 1.96: the two-sided 95 % point of the normal distribution (the verdict's, the
/// plan's and the repeated shots' one factor).
pub const Z95: f64 = 1.96;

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

/// The two-sided 95 % quantile of Student's t with `nu` degrees of freedom (the
/// Cornish–Fisher expansion about the normal's 1.96, to ν⁻³: 2.228 at ν = 10, tables
/// 2.2281; 3.16 at ν = 3, tables 3.18). The verdict's 95 % uses it where the noise per
/// pose is estimated from the residuals (ν = n − p), the normal's where the settings give
/// it.
pub fn t95(nu: f64) -> f64 {
    let z: f64 = Z95;
    if !(nu.is_finite() && nu >= 1.0) {
        return f64::INFINITY;
    }
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * nu)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * nu * nu)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * nu.powi(3))
}

/// The 95 % quantile of an error that is normal with variance `variances[k]` at the k-th
/// of equally likely readings (a reading anywhere in the calibrated range): the `q` at
/// which `mean_k P(|e| ≤ q) = 0.95`, by bisection on `erf` (libm's). Its variances'
/// spread makes it larger than `1.96·√(mean variance)`. `None` for no or non-finite
/// variances.
pub fn mixture_95(variances: &[f64]) -> Option<f64> {
    if variances.is_empty() || variances.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
        return None;
    }
    let top = variances.iter().fold(0.0f64, |m, v| m.max(*v));
    if top == 0.0 {
        return Some(0.0);
    }
    let covered = |q: f64| {
        variances
            .iter()
            .map(|&v| {
                if v == 0.0 {
                    1.0
                } else {
                    libm::erf(q / (2.0 * v).sqrt())
                }
            })
            .sum::<f64>()
            / variances.len() as f64
    };
    let (mut lo, mut hi) = (0.0, 3.0 * top.sqrt());
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if covered(mid) < 0.95 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(hi)
}

#[cfg(test)]
mod quantile_tests {
    use super::*;

    #[test]
    fn student_s_quantile_against_the_tables() {
        // Two-sided 95 % (t₀.₉₇₅), the tables' values.
        for (nu, table, tol) in [
            (3.0, 3.1824, 0.03),
            (5.0, 2.5706, 0.005),
            (10.0, 2.2281, 0.0005),
            (30.0, 2.0423, 0.0001),
        ] {
            assert!((t95(nu) - table).abs() < tol, "{nu}: {}", t95(nu));
        }
        assert!(t95(1e9) - 1.96 < 1e-6);
        assert!(t95(0.5).is_infinite());
    }

    #[test]
    fn a_mixture_s_95_is_the_normal_s_for_one_variance_and_more_for_a_spread() {
        let q = mixture_95(&[4.0]).unwrap();
        assert!((q - 1.959964 * 2.0).abs() < 1e-5, "{q}");
        // Variances 1 and 9, equally likely: at q the two shares of |e| ≤ q average 95 %.
        let q = mixture_95(&[1.0, 9.0]).unwrap();
        let share = (libm::erf(q / 2f64.sqrt()) + libm::erf(q / 18f64.sqrt())) / 2.0;
        assert!((share - 0.95).abs() < 1e-9, "{q} {share}");
        assert!(q > 1.96 * 5f64.sqrt(), "{q}");
        assert_eq!(mixture_95(&[]), None);
        assert_eq!(mixture_95(&[1.0, f64::NAN]), None);
        assert_eq!(mixture_95(&[0.0, 0.0]), Some(0.0));
    }
}
