//! Splitting pasted text into rows of fields: separator detection, comments, decimal
//! commas, header line.
//!
//! Separator, decided once per text: a tab anywhere → tab; else a semicolon → semicolon;
//! else commas that split every line into fields without inner blanks → comma; else
//! runs of blanks. Lines that are empty or start with `#` or `//` are skipped. When the
//! separator is not a comma, a decimal comma (`12,345`) is read as a decimal point.

/// How fields are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Separator {
    Tab,
    Semicolon,
    Comma,
    Whitespace,
}

/// One non-blank, non-comment line.
#[derive(Debug, Clone, PartialEq)]
pub struct Row<'a> {
    /// 1-based line number in the text.
    pub line: usize,
    /// Trimmed fields, borrowed from the text.
    pub fields: Vec<&'a str>,
}

/// Rows of a text and the separator used.
#[derive(Debug, Clone, PartialEq)]
pub struct Table<'a> {
    pub rows: Vec<Row<'a>>,
    pub separator: Separator,
}

fn is_skipped(line: &str) -> bool {
    let t = line.trim();
    t.is_empty() || t.starts_with('#') || t.starts_with("//")
}

fn detect(lines: &[(usize, &str)]) -> Separator {
    if lines.iter().any(|(_, l)| l.contains('\t')) {
        Separator::Tab
    } else if lines.iter().any(|(_, l)| l.contains(';')) {
        Separator::Semicolon
    } else if lines.iter().any(|(_, l)| l.contains(','))
        && lines.iter().all(|(_, l)| {
            l.split(',')
                .all(|f| !f.trim().contains(char::is_whitespace))
        })
    {
        Separator::Comma
    } else {
        Separator::Whitespace
    }
}

fn split(line: &str, sep: Separator) -> Vec<&str> {
    let mut fields: Vec<&str> = match sep {
        Separator::Tab => line.split('\t').map(str::trim).collect(),
        Separator::Semicolon => line.split(';').map(str::trim).collect(),
        Separator::Comma => line.split(',').map(str::trim).collect(),
        Separator::Whitespace => line.split_whitespace().collect(),
    };
    while fields.last().is_some_and(|f| f.is_empty()) {
        fields.pop();
    }
    fields
}

/// The lines of a text: `\r\n`, `\n` and a lone `\r` each end one line.
fn lines(text: &str) -> impl Iterator<Item = &str> {
    text.split('\n')
        .flat_map(|l| l.strip_suffix('\r').unwrap_or(l).split('\r'))
}

/// Splits a text into rows (fields borrowed from it, nothing copied).
pub fn split_text(text: &str) -> Table<'_> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let data: Vec<(usize, &str)> = lines(text)
        .enumerate()
        .map(|(i, l)| (i + 1, l))
        .filter(|(_, l)| !is_skipped(l))
        .collect();
    let separator = detect(&data);
    Table {
        rows: data
            .into_iter()
            .map(|(line, l)| Row {
                line,
                fields: split(l, separator),
            })
            .collect(),
        separator,
    }
}

/// Parses one numeric field. With a non-comma separator a single decimal comma is
/// accepted. NaN and infinities are refused.
pub fn parse_number(field: &str, sep: Separator) -> Result<f64, String> {
    let f = field.trim();
    if f.is_empty() {
        return Err("empty field".into());
    }
    let normalised;
    let s = if sep != Separator::Comma && f.contains(',') {
        if f.contains('.') {
            return Err(format!("'{f}' mixes decimal point and decimal comma"));
        }
        if f.matches(',').count() > 1 {
            return Err(format!("'{f}' is not a number"));
        }
        normalised = f.replace(',', ".");
        normalised.as_str()
    } else {
        f
    };
    let looks_numeric = s
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'));
    match s.parse::<f64>() {
        Ok(v) if looks_numeric && v.is_finite() => Ok(v),
        Ok(_) => Err(format!("'{f}' is not a finite number")),
        Err(_) => Err(format!("'{f}' is not a number")),
    }
}
