//! Numbers in messages and generated texts, without std's float formatting (which would
//! add ~25 KB to the wasm): [`num`] is the shortest round-trip text, [`fixed`] rounds to
//! a number of decimals.

/// Shortest text that reads back as `x`; whole numbers without a decimal point (`3`,
/// `0.02`, `-1.5`, `1e-7`). `NaN`, `inf`, `-inf` for non-finite values.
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
    let mut s = String::new();
    crate::json::number_text(x, &mut s);
    s
}

/// `x` rounded to `decimals` (≤ 9) places, e.g. `fixed(0.0201784, 4) == "0.0202"`, with
/// no minus sign on a value that rounds to zero. Falls back to [`num`] for |x| ≥ 1e9 and
/// non-finite values.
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

    #[test]
    fn numbers_read_as_written() {
        assert_eq!(num(3.0), "3");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(0.02), "0.02");
        assert_eq!(num(-1.5), "-1.5");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(0.1 + 0.2).parse::<f64>().unwrap(), 0.1 + 0.2);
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
