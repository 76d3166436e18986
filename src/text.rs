//! Numbers in messages and texts, with std's formatting.

/// The shortest text that reads back as `x` (std's `Display`: `3`, `2.5`, `0.0001`);
/// `NaN`, `inf`, `-inf` for the non-finite.
pub fn num(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    format!("{x}")
}

/// `x` with `decimals` digits after the point (std's correctly rounded `{:.N}`), without
/// a minus sign when the text shows zero (`-0.0001` → `0.000`).
pub fn fixed(x: f64, decimals: usize) -> String {
    let text = format!("{x:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn num_reads_back() {
        for x in [
            0.0,
            3.0,
            2.5,
            -0.1,
            1e-7,
            123456.789,
            f64::MIN_POSITIVE,
            1e300,
        ] {
            assert_eq!(num(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(num(3.0), "3");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn fixed_rounds_and_drops_a_lone_minus() {
        assert_eq!(fixed(1.23456, 3), "1.235");
        assert_eq!(fixed(-0.0001, 3), "0.000");
        assert_eq!(fixed(-0.0006, 3), "-0.001");
        assert_eq!(fixed(2.0, 0), "2");
        assert_eq!(fixed(f64::NAN, 2), "NaN");
    }
}
