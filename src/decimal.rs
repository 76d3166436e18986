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
    let (negative, rest) = match text.as_bytes().first() {
        Some(b'-') => (true, &text[1..]),
        Some(b'+') => (false, &text[1..]),
        _ => (false, text),
    };
    let v = match special(rest.as_bytes()) {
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

fn unsigned(text: &str) -> Option<f64> {
    let d = scan(text.as_bytes())?;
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
    Some(exact_value(text, &d))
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

/// `v · 10^k` for any k, one rounding per step of 10²² (the powers of ten up to 10²² are
/// exact); tiny results are approached from above rather than flushed through zero on
/// the way, large ones may overflow to infinity.
#[cfg_attr(ship, optimize(size))]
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

/// The exact value of a number the fast path cannot take, correctly rounded.
#[cfg(not(target_arch = "wasm32"))]
fn exact_value(_text: &str, d: &Decimal) -> f64 {
    exact::correct(d, exact::estimate(d))
}

/// The exact value of a number the fast path cannot take, correctly rounded: in the
/// wasm build by the JS engine's own reader (`Number(text)`; `text` is the unsigned
/// number, already checked against the grammar, which is a subset of JS's), which
/// leaves the big-integer path out of the module (README, "Size and speed").
#[cfg(target_arch = "wasm32")]
fn exact_value(text: &str, _d: &Decimal) -> f64 {
    js::number(text)
}

#[cfg(target_arch = "wasm32")]
mod js {
    use wasm_bindgen::prelude::*;

    #[wasm_bindgen]
    extern "C" {
        /// JS `Number(text)`.
        #[wasm_bindgen(js_name = Number)]
        pub fn number(text: &str) -> f64;
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod big;
#[cfg(not(target_arch = "wasm32"))]
mod exact;

// (Native only: they compare with std and walk the exact path, which is not in the wasm.)
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests;
