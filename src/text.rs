//! Numbers in messages and generated texts, without std's float formatting (which would
//! add ~25 KB to the wasm) or a float-printing library's tables (~19 KB): [`num`] is the
//! shortest round-trip text, found by checking candidates with the float reader the
//! input side needs anyway ([`crate::decimal`]); [`fixed`] rounds to a number of decimals.

use crate::decimal::{read_f64, times_pow10};

/// Shortest text that reads back as `x` (fewest significant digits, like JavaScript's
/// `String(x)`); whole numbers below 10¹⁵ without a decimal point (`3`, `0.02`, `-1.5`),
/// scientific below 10⁻⁵ and from 10¹⁶ (`1e-7`, `1.5e+21`). `NaN`, `inf`, `-inf` for
/// non-finite values.
#[cfg_attr(ship, optimize(size))]
pub fn num(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    if x.fract() == 0.0 && x.abs() < 1e15 {
        return (x as i64).to_string();
    }
    let neg = x < 0.0;
    let reads_back = |m: u64, shift: i32| {
        let text = decimal_text(neg, m, shift);
        (read_f64(&text) == Some(x), text)
    };
    // 1. Seventeen significant digits always read back: find them. The scaling by a
    //    power of ten is off by a few units in the 17th digit for large exponents, so the
    //    integer is walked (the parser is monotonic) until it reads back.
    let a = x.abs();
    let mut shift = crate::math::log10(a).floor() as i32 - 16;
    let mut m = times_pow10(a, -i64::from(shift)).round();
    if m >= 1e17 {
        shift += 1;
        m = times_pow10(a, -i64::from(shift)).round();
    } else if m < 1e16 {
        shift -= 1;
        m = times_pow10(a, -i64::from(shift)).round();
    }
    let mut m17 = m.clamp(1.0, 99_999_999_999_999_999.0) as u64;
    for _ in 0..200 {
        let text = decimal_text(neg, m17, shift);
        match read_f64(&text) {
            Some(v) if v == x => break,
            Some(v) if (v.abs() < a) => m17 += 1,
            _ => m17 = m17.saturating_sub(1).max(1),
        }
    }
    // 2. The fewest digits: m17 rounded to p digits (exact integer arithmetic), and its
    //    neighbours for values near a tie.
    for p in 1..17u32 {
        let q = 10u64.pow(17 - p);
        let r = (m17 + q / 2) / q;
        for cand in [r, r.saturating_sub(1), r + 1] {
            if cand == 0 {
                continue;
            }
            let (ok, text) = reads_back(cand, shift + (17 - p) as i32);
            if ok {
                return text;
            }
        }
    }
    decimal_text(neg, m17, shift)
}

/// The text of `m · 10^shift` (m > 0), plain or scientific as [`num`] describes.
#[cfg_attr(ship, optimize(size))]
fn decimal_text(negative: bool, m: u64, shift: i32) -> String {
    let digits = m.to_string();
    let digits = digits.trim_end_matches('0');
    let shift = shift + (m.to_string().len() - digits.len()) as i32;
    let n = digits.len() as i32;
    let exp = n - 1 + shift;
    let mut out = String::with_capacity(digits.len() + 8);
    if negative {
        out.push('-');
    }
    if (-5..16).contains(&exp) {
        if shift >= 0 {
            out.push_str(digits);
            out.extend(std::iter::repeat_n('0', shift as usize));
        } else if n + shift > 0 {
            let (int, frac) = digits.split_at((n + shift) as usize);
            out.push_str(int);
            out.push('.');
            out.push_str(frac);
        } else {
            out.push_str("0.");
            out.extend(std::iter::repeat_n('0', (-(n + shift)) as usize));
            out.push_str(digits);
        }
    } else {
        let (first, rest) = digits.split_at(1);
        out.push_str(first);
        if !rest.is_empty() {
            out.push('.');
            out.push_str(rest);
        }
        out.push('e');
        out.push(if exp < 0 { '-' } else { '+' });
        out.push_str(&exp.unsigned_abs().to_string());
    }
    out
}

/// `x` rounded to `decimals` (≤ 9) places, e.g. `fixed(0.0201784, 4) == "0.0202"`, with
/// no minus sign on a value that rounds to zero. Falls back to [`num`] for |x| ≥ 1e9 and
/// non-finite values.
#[cfg_attr(ship, optimize(size))]
pub fn fixed(x: f64, decimals: u32) -> String {
    let decimals = decimals.min(9);
    let scale = 10u64.pow(decimals);
    if !x.is_finite() || x.abs() >= 1e9 {
        return num(x);
    }
    let n = (x.abs() * scale as f64).round() as u64;
    let sign = if x < 0.0 && n > 0 { "-" } else { "" };
    let (int, frac) = (n / scale, n % scale);
    if decimals == 0 {
        return format!("{sign}{int}");
    }
    format!("{sign}{int}.{frac:0width$}", width = decimals as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Significant digits of a number's text (mantissa without sign, point, and leading
    /// or trailing zeros).
    fn significant(s: &str) -> usize {
        let m = s.split(['e', 'E']).next().unwrap_or("");
        let d: String = m.chars().filter(|c| c.is_ascii_digit()).collect();
        d.trim_start_matches('0').trim_end_matches('0').len()
    }

    /// Against an independent shortest-round-trip printer (zmij, used by the JSON text
    /// writer): every value reads back exactly and with as few significant digits.
    #[test]
    fn num_is_shortest_round_trip() {
        let mut specials = vec![
            5e-324,
            2.2250738585072014e-308,
            1.7976931348623157e308,
            1e-7,
            1.5e-7,
            1e-5,
            1e-6,
            1e15,
            1e16,
            1e21,
            123456.789,
            0.1 + 0.2,
            f64::from_bits(0x44b5_2d02_c7e1_4af5), // the float just below 1e23
            0.02,
            1.005962,
            8.712195,
            2.217420895793311,
            4.35,
            1e23,
            299792458.0,
        ];
        specials.extend(specials.clone().iter().map(|x| -x));
        let mut rng = crate::synth::Rng::new(11);
        let mut random = || rng.next_u64();
        let mut values = specials;
        for i in 0..200_000 {
            let bits = random();
            // Half arbitrary bit patterns, half values of survey-like magnitude.
            let x = if i % 2 == 0 {
                f64::from_bits(bits)
            } else {
                ((bits >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
                    * 10f64.powi((bits % 12) as i32 - 4)
            };
            if x.is_finite() {
                values.push(x);
            }
        }
        for x in values {
            let text = num(x);
            assert_eq!(text.parse::<f64>(), Ok(x), "{x:?} printed as {text}");
            let mut b = zmij::Buffer::new();
            let reference = b.format_finite(x).to_string();
            if !(x.fract() == 0.0 && x.abs() < 1e15) {
                assert_eq!(
                    significant(&text),
                    significant(&reference),
                    "{x:?}: {text} vs {reference}"
                );
            }
        }
    }

    #[test]
    fn numbers_read_as_written() {
        assert_eq!(num(3.0), "3");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(0.02), "0.02");
        assert_eq!(num(-1.5), "-1.5");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(num(1e-7), "1e-7");
        assert_eq!(num(-1.5e21), "-1.5e+21");
        assert_eq!(num(0.000015), "0.000015");
        assert_eq!(num(5e-324), "5e-324");
        assert_eq!(num(1e15), "1000000000000000");
        assert_eq!(fixed(0.0201784, 4), "0.0202");
        assert_eq!(fixed(-1.1877981, 6), "-1.187798");
        assert_eq!(fixed(-0.00004, 4), "0.0000");
        assert_eq!(fixed(2.5, 0), "3");
        assert_eq!(fixed(12.0, 1), "12.0");
        assert_eq!(fixed(0.05, 3), "0.050");
        for x in [1.005962f64, -9.73, 123.456789, 0.999999] {
            for d in 0..7 {
                let want = format!("{x:.d$}", d = d as usize);
                // Decimal rounding of the binary value may differ from ours only at exact ties.
                assert_eq!(fixed(x, d), want, "{x} {d}");
            }
        }
    }
}
