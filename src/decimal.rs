//! Decimal text to `f64`, correctly rounded (to nearest, ties to even), with the grammar
//! of std's `f64::from_str`: an optional sign, then `inf`, `infinity` or `nan` in any
//! case, or digits with an optional point and an optional exponent (`1`, `1.`, `.5`,
//! `-2.5e-3`, `1E+9`). Values beyond f64's range read as ±infinity, values below half
//! the smallest subnormal as ±0, like std.
//!
//! Why not std's parser: its table of 128-bit powers of five is 10 KB of nearly
//! incompressible data, ~9 KB of the gzipped wasm. Here most numbers take Clinger's fast
//! path (significant digits forming an integer up to 2⁵³ and a power of ten up to 10²²:
//! one exact f64 operation); the rest start from an f64 estimate a few units in the last place off
//! and move it by one unit while an exact big-integer comparison with the halfway points
//! says it must (the text's value against `(z + next)/2`). Unit tests compare every
//! result with std's bit for bit.

/// The value of `text`, or `None` if it is not a number in std's grammar.
///
/// ```
/// use inclinocal::decimal::read_f64;
/// assert_eq!(read_f64("0.1"), Some(0.1));
/// assert_eq!(read_f64("-2.5e-3"), Some(-0.0025));
/// assert_eq!(read_f64("1e400"), Some(f64::INFINITY));
/// assert_eq!(read_f64("1,5"), None);
/// ```
pub fn read_f64(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    let (negative, rest) = match b.first() {
        Some(b'-') => (true, &b[1..]),
        Some(b'+') => (false, &b[1..]),
        _ => (false, b),
    };
    let v = match special(rest) {
        Some(v) => v,
        None => unsigned(rest)?,
    };
    Some(if negative { -v } else { v })
}

fn special(b: &[u8]) -> Option<f64> {
    if b.eq_ignore_ascii_case(b"inf") || b.eq_ignore_ascii_case(b"infinity") {
        Some(f64::INFINITY)
    } else if b.eq_ignore_ascii_case(b"nan") {
        Some(f64::NAN)
    } else {
        None
    }
}

/// Significant digits kept exactly; beyond them a nonzero rest only marks the value as a
/// little above (769 digits decide any f64 rounding: halfway points have at most 767).
const MAX_DIGITS: usize = 800;
/// Exact powers of ten in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// The text's number as significant digits (no leading zeros) times a power of ten.
struct Decimal<'a> {
    /// The first up to 19 significant digits as an integer.
    w: u64,
    /// Number of significant digits in `w`.
    w_digits: usize,
    /// Number of significant digits kept (at most [`MAX_DIGITS`]).
    n_digits: usize,
    /// The value is `digits · 10^exp10` where `digits` are the kept significant digits.
    exp10: i64,
    /// A nonzero digit was dropped beyond [`MAX_DIGITS`].
    sticky: bool,
    /// The text's digits and point (read again only when the exact comparison needs
    /// all digits: no allocation on the common paths).
    mantissa: &'a [u8],
}

impl Decimal<'_> {
    /// The kept significant digits (each 0–9), most significant first.
    fn digits(&self) -> impl Iterator<Item = u8> + '_ {
        self.mantissa
            .iter()
            .filter(|c| c.is_ascii_digit())
            .map(|c| c - b'0')
            .skip_while(|&d| d == 0)
            .take(self.n_digits)
    }
}

fn unsigned(b: &[u8]) -> Option<f64> {
    let d = scan(b)?;
    if d.n_digits == 0 {
        return Some(0.0);
    }
    let n = d.n_digits as i64;
    // The number of the exponent of the leading digit decides the far ends at once.
    let lead = n - 1 + d.exp10;
    if lead > 309 {
        return Some(f64::INFINITY);
    }
    if lead < -325 {
        return Some(0.0);
    }
    // Clinger's fast path: the digits are an exact f64 and so is the power of ten.
    let exact_w = d.w_digits == d.n_digits && !d.sticky;
    if exact_w && d.w <= 1 << 53 && (-22..=22).contains(&d.exp10) {
        let w = d.w as f64;
        let p = POW10[d.exp10.unsigned_abs() as usize];
        return Some(if d.exp10 >= 0 { w * p } else { w / p });
    }
    Some(correct(&d, estimate(&d)))
}

/// Reads the digits, point and exponent; `None` if the grammar is not met.
fn scan(b: &[u8]) -> Option<Decimal<'_>> {
    let mut d = Decimal {
        w: 0,
        w_digits: 0,
        n_digits: 0,
        exp10: 0,
        sticky: false,
        mantissa: b,
    };
    let mut i = 0;
    let mut mantissa_digits = 0usize;
    let push = |d: &mut Decimal, digit: u8, after_point: bool| {
        if d.n_digits == 0 && digit == 0 {
            if after_point {
                d.exp10 -= 1;
            }
            return;
        }
        if d.n_digits < MAX_DIGITS {
            d.n_digits += 1;
            if d.w_digits < 19 {
                d.w = d.w * 10 + digit as u64;
                d.w_digits += 1;
            }
            if after_point {
                d.exp10 -= 1;
            }
        } else {
            d.sticky |= digit != 0;
            if !after_point {
                d.exp10 += 1;
            }
        }
    };
    while let Some(&c) = b.get(i).filter(|c| c.is_ascii_digit()) {
        push(&mut d, c - b'0', false);
        mantissa_digits += 1;
        i += 1;
    }
    if b.get(i) == Some(&b'.') {
        i += 1;
        while let Some(&c) = b.get(i).filter(|c| c.is_ascii_digit()) {
            push(&mut d, c - b'0', true);
            mantissa_digits += 1;
            i += 1;
        }
    }
    if mantissa_digits == 0 {
        return None;
    }
    d.mantissa = &b[..i];
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        let negative = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let start = i;
        let mut e: i64 = 0;
        while let Some(&c) = b.get(i).filter(|c| c.is_ascii_digit()) {
            // Saturated far beyond any f64 exponent; the digit count is what matters.
            e = (e * 10 + (c - b'0') as i64).min(1 << 40);
            i += 1;
        }
        if i == start {
            return None;
        }
        d.exp10 += if negative { -e } else { e };
    }
    (i == b.len()).then_some(d)
}

/// An f64 near the value (a few units in the last place at most, see the tests), finite.
fn estimate(d: &Decimal) -> f64 {
    let v = times_pow10(d.w as f64, d.exp10 + (d.n_digits - d.w_digits) as i64);
    if v.is_finite() {
        v
    } else {
        f64::MAX
    }
}

/// `v · 10^k` for any k, one rounding per step of 10²² (the powers of ten up to 10²² are
/// exact); tiny results are approached from above rather than flushed through zero on
/// the way, large ones may overflow to infinity.
pub(crate) fn times_pow10(mut v: f64, mut k: i64) -> f64 {
    while k > 22 {
        v *= 1e22;
        k -= 22;
    }
    while k < -22 {
        v /= 1e22;
        k += 22;
    }
    if k >= 0 {
        v * POW10[k as usize]
    } else {
        v / POW10[(-k) as usize]
    }
}

/// Moves `z` by one unit in the last place while the exact value says it must.
fn correct(d: &Decimal, z: f64) -> f64 {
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

fn shl_checked(v: u128, bits: u32) -> Option<u128> {
    (bits < 128 && v.leading_zeros() >= bits).then(|| v << bits)
}

/// From `z`, the nearest f64 to the value that `cmp(lo, hi)` compares with
/// `(lo + hi)/2` (`None` if it cannot tell).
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
fn parts(x: f64) -> (u64, i64) {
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
fn midpoint(lo: f64, hi: f64) -> (u64, i64) {
    let (ml, ql) = parts(lo);
    let (mh, qh) = parts(hi);
    let q = ql.min(qh);
    // The shifts are 0 or 1 (neighbours differ in exponent by one at most).
    ((ml << (ql - q)) + (mh << (qh - q)), q - 1)
}

/// The sign of `num/den − (lo + hi)/2`, exactly.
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

fn next_up(x: f64) -> f64 {
    if x == f64::MAX {
        f64::INFINITY
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

/// For x > 0.
fn next_down(x: f64) -> f64 {
    f64::from_bits(x.to_bits() - 1)
}

fn is_even(x: f64) -> bool {
    x.to_bits() & 1 == 0
}

mod big;
use big::Big;

#[cfg(test)]
mod tests;
