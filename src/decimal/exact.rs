//! The exact path of [`super::read_f64`] for the numbers Clinger's fast path cannot
//! take (more significant digits than an f64 holds exactly, or a power of ten beyond
//! 10²²): an f64 estimate moved by one unit in the last place while an exact comparison
//! with the halfway points says it must. Not in the wasm build, which asks the JS
//! engine instead (`Number(text)`, correctly rounded too; see the parent module).

use super::big::Big;
use super::{times_pow10, Decimal};

impl Decimal<'_> {
    /// The kept significant digits (each 0–9), most significant first.
    #[cfg_attr(ship, optimize(size))]
    fn digits(&self) -> impl Iterator<Item = u8> + '_ {
        self.mantissa
            .iter()
            .filter(|c| c.is_ascii_digit())
            .map(|c| c - b'0')
            .skip_while(|&d| d == 0)
            .take(self.n_digits)
    }
}

/// An f64 near the value (a few units in the last place at most, see the tests), finite.
#[cfg_attr(ship, optimize(size))]
pub(super) fn estimate(d: &Decimal) -> f64 {
    let v = times_pow10(d.w as f64, d.exp10 + (d.n_digits - d.w_digits) as i64);
    if v.is_finite() {
        v
    } else {
        f64::MAX
    }
}

/// Moves `z` by one unit in the last place while the exact value says it must.
#[cfg_attr(ship, optimize(size))]
pub(super) fn correct(d: &Decimal, z: f64) -> f64 {
    if let Some(z) = correct_small(d, z) {
        return z;
    }
    // The value as a fraction num/den of big integers.
    let mut num = Big::from_digits(d.digits());
    if d.sticky {
        // A nonzero tail beyond the kept digits: a bit above, below the next digit.
        num.mul_small(10);
        num.add_small(1);
    }
    let exp10 = d.exp10 - i64::from(d.sticky);
    let mut den = Big::from_u64(1);
    if exp10 >= 0 {
        num.mul_pow10(exp10 as u32);
    } else {
        den.mul_pow10((-exp10) as u32);
    }
    walk(z, |lo, hi| Some(compare_to_midpoint(&num, &den, lo, hi))).unwrap_or(z)
}

/// As [`correct`] in 128-bit integers, for at most 19 digits and a power of ten up to
/// 10³⁸ (the usual 16 to 19-digit numbers); `None` where they might overflow.
#[cfg_attr(ship, optimize(size))]
fn correct_small(d: &Decimal, z: f64) -> Option<f64> {
    if d.w_digits != d.n_digits || d.sticky || d.exp10.abs() > 38 {
        return None;
    }
    let p = 10u128.pow(d.exp10.unsigned_abs() as u32);
    let (num, den) = if d.exp10 >= 0 {
        ((d.w as u128).checked_mul(p)?, 1)
    } else {
        (d.w as u128, p)
    };
    walk(z, |lo, hi| {
        let (m, q) = midpoint(lo, hi);
        let (lhs, rhs) = if q >= 0 {
            (num, shl_checked(den.checked_mul(m as u128)?, q as u32)?)
        } else {
            (shl_checked(num, (-q) as u32)?, den.checked_mul(m as u128)?)
        };
        Some(lhs.cmp(&rhs))
    })
}

#[cfg_attr(ship, optimize(size))]
fn shl_checked(v: u128, bits: u32) -> Option<u128> {
    (bits < 128 && v.leading_zeros() >= bits).then(|| v << bits)
}

/// From `z`, the nearest f64 to the value that `cmp(lo, hi)` compares with
/// `(lo + hi)/2` (`None` if it cannot tell).
#[cfg_attr(ship, optimize(size))]
fn walk(mut z: f64, cmp: impl Fn(f64, f64) -> Option<std::cmp::Ordering>) -> Option<f64> {
    // Each step moves one unit; the estimate is within a few (bounded here for safety).
    for _ in 0..64 {
        if z.is_infinite() {
            return Some(z);
        }
        let up = next_up(z);
        match cmp(z, up)? {
            std::cmp::Ordering::Greater => {
                z = up;
                continue;
            }
            std::cmp::Ordering::Equal => return Some(if is_even(z) { z } else { up }),
            std::cmp::Ordering::Less => {}
        }
        if z == 0.0 {
            return Some(z);
        }
        let down = next_down(z);
        match cmp(down, z)? {
            std::cmp::Ordering::Less => z = down,
            std::cmp::Ordering::Equal => return Some(if is_even(z) { z } else { down }),
            std::cmp::Ordering::Greater => return Some(z),
        }
    }
    Some(z)
}

/// `(m, q)` with `x = m · 2^q` for finite x ≥ 0; infinity as 2^1024.
#[cfg_attr(ship, optimize(size))]
pub(super) fn parts(x: f64) -> (u64, i64) {
    if x.is_infinite() {
        return (1 << 52, 1024 - 52);
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1 << 52) - 1);
    if exp == 0 {
        (frac, -1074)
    } else {
        (frac | 1 << 52, exp - 1075)
    }
}

/// `(m, q)` with `(lo + hi)/2 = m · 2^q` for neighbours lo < hi.
#[cfg_attr(ship, optimize(size))]
fn midpoint(lo: f64, hi: f64) -> (u64, i64) {
    let (ml, ql) = parts(lo);
    let (mh, qh) = parts(hi);
    let q = ql.min(qh);
    // The shifts are 0 or 1 (neighbours differ in exponent by one at most).
    ((ml << (ql - q)) + (mh << (qh - q)), q - 1)
}

/// The sign of `num/den − (lo + hi)/2`, exactly.
#[cfg_attr(ship, optimize(size))]
fn compare_to_midpoint(num: &Big, den: &Big, lo: f64, hi: f64) -> std::cmp::Ordering {
    let (m, q) = midpoint(lo, hi);
    let mut lhs = num.clone();
    let mut rhs = den.clone();
    rhs.mul_u64(m);
    if q >= 0 {
        rhs.shl(q as u32);
    } else {
        lhs.shl((-q) as u32);
    }
    lhs.cmp(&rhs)
}

#[cfg_attr(ship, optimize(size))]
pub(super) fn next_up(x: f64) -> f64 {
    if x == f64::MAX {
        f64::INFINITY
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

/// For x > 0.
#[cfg_attr(ship, optimize(size))]
fn next_down(x: f64) -> f64 {
    f64::from_bits(x.to_bits() - 1)
}

#[cfg_attr(ship, optimize(size))]
fn is_even(x: f64) -> bool {
    x.to_bits() & 1 == 0
}
