//! Numbers and user text as messages show them: std's formatting, invisible and
//! bidirectional characters shown escaped.

/// The shortest text that reads back as `x` (std's `Display`: `3`, `2.5`, `0.0001`;
/// std's `LowerExp` beyond 10¹⁵ and below 10⁻⁶: `1e154`, not 155 digits); `NaN`, `inf`,
/// `-inf` for the non-finite.
pub fn num(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    if x != 0.0 && !(1e-6..1e15).contains(&x.abs()) {
        return format!("{x:e}");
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

/// Whether `c` changes how the text around it is shown without being seen: a control
/// character, or a bidirectional mark, embedding, override or isolate (U+200E, U+200F,
/// U+061C, U+202A–U+202E, U+2066–U+2069). A right-to-left override in a pose id would
/// otherwise reverse the rest of the problem that names it.
fn invisible(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{200E}' | '\u{200F}' | '\u{061C}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}')
}

/// `text` with each invisible character (see [`invisible`]) written as `⟨U+202E⟩`; the
/// text itself when it has none (no copy).
pub fn shown(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.chars().any(invisible) {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if invisible(c) {
            out.push_str(&format!("⟨U+{:04X}⟩", u32::from(c)));
        } else {
            out.push(c);
        }
    }
    std::borrow::Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invisible_characters_are_shown() {
        assert_eq!(shown("P1"), "P1");
        assert_eq!(shown("P\u{202E}1a"), "P⟨U+202E⟩1a");
        assert_eq!(shown("a\u{0}b\u{2066}"), "a⟨U+0000⟩b⟨U+2066⟩");
        assert_eq!(shown("点号 ✓"), "点号 ✓");
    }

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
