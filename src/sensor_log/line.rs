//! What one line of a sensor log holds, once its time prefix and direction marker are
//! off (see [`crate::sensor_log::parse`]): 68-protocol hex bytes, an `X=`/`Y=` value, or
//! a header naming a time column.

/// The bytes of a hex dump (`68 0D 00 84 …` in two-digit tokens, or `680D0084…` in
/// one), at least five (the shortest 68 frame) and one of them 0x68; else `None`.
pub(super) fn hex_bytes(s: &str) -> Option<Vec<u8>> {
    // (Most lines of a long log are not hex: they are turned away before any allocation.)
    if !s
        .bytes()
        .all(|b| b.is_ascii_hexdigit() || b == b' ' || b == b'\t')
    {
        return None;
    }
    let tokens: Vec<&str> = s.split_ascii_whitespace().collect();
    let pairs = tokens.len() > 1 && tokens.iter().all(|t| t.len() == 2);
    let single = tokens.len() == 1 && tokens[0].len() >= 10 && tokens[0].len().is_multiple_of(2);
    if !(pairs || single) {
        return None;
    }
    let digits: Vec<u8> = tokens
        .concat()
        .bytes()
        .map(|b| (b as char).to_digit(16).map(|d| d as u8))
        .collect::<Option<_>>()?;
    let bytes: Vec<u8> = digits.chunks(2).map(|p| p[0] << 4 | p[1]).collect();
    (bytes.len() >= 5 && bytes.contains(&0x68)).then_some(bytes)
}

/// Whether `line` is a header naming a time column first (`t_s,theta_x,theta_y`,
/// `time;X;Y`, `时间 X Y`).
pub(super) fn time_header(line: &str) -> bool {
    let first = line
        .split([',', ';', '\t', ' '])
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    matches!(
        first.as_str(),
        "t" | "t_s" | "t(s)" | "time" | "timestamp" | "seconds" | "sec" | "时间" | "秒"
    )
}

/// The value after `axis` (`X=+00.430`, `X: -1.2`), if any, degrees.
pub(super) fn axis_value(s: &str, axis: char) -> Option<f64> {
    let lower = axis.to_ascii_lowercase();
    let mut from = 0;
    while let Some(k) = s[from..].find([axis, lower]) {
        let at = from + k;
        let rest = s[at + 1..].trim_start();
        if let Some(v) = rest.strip_prefix(['=', ':']) {
            let v = v.trim_start();
            let end = v
                .find(|c: char| !(c.is_ascii_digit() || matches!(c, '+' | '-' | '.')))
                .unwrap_or(v.len());
            if let Ok(x) = v[..end].parse::<f64>() {
                return Some(x);
            }
        }
        from = at + 1;
    }
    None
}
