//! Splitting pasted text into rows of fields: separator detection, comments, decimal
//! commas, header line.
//!
//! Separator, decided once per text: a tab anywhere → tab; else a semicolon → semicolon;
//! else commas that split every line into fields without inner blanks → comma; else
//! runs of blanks. Lines that are empty or start with `#` or `//` are skipped. When the
//! separator is not a comma, a decimal comma (`12,345`) is read as a decimal point. A
//! field in double quotes (a CSV export's text quoting, `"1.1"`) is read as its content.

use crate::message;
use crate::message::Message;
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
    pub fields: Fields<'a>,
}

/// Fields inline in the row.
const INLINE_FIELDS: usize = 8;

/// The fields of a row, used as a slice (`&[&str]`): up to eight are kept inline, so
/// that splitting a 1,000-pose text does not allocate once per line (measured: a third
/// of the parse time went to the allocator); longer lines spill to a vector.
#[derive(Clone)]
pub struct Fields<'a> {
    inline: [&'a str; INLINE_FIELDS],
    len: usize,
    /// All the fields once there are more than fit inline (`spilled`).
    spill: Vec<&'a str>,
    spilled: bool,
}

impl<'a> Fields<'a> {
    fn new() -> Self {
        Fields {
            inline: [""; INLINE_FIELDS],
            len: 0,
            spill: Vec::new(),
            spilled: false,
        }
    }

    fn push(&mut self, f: &'a str) {
        if self.spilled {
            self.spill.push(f);
        } else if let Some(slot) = self.inline.get_mut(self.len) {
            *slot = f;
            self.len += 1;
        } else {
            self.spill.extend_from_slice(&self.inline);
            self.spill.push(f);
            self.spilled = true;
        }
    }

    fn pop_empty_tail(&mut self) {
        if self.spilled {
            while self.spill.last().is_some_and(|f| f.is_empty()) {
                self.spill.pop();
            }
        } else {
            while self.len > 0 && self.inline.get(self.len - 1).is_some_and(|f| f.is_empty()) {
                self.len -= 1;
            }
        }
    }
}

impl<'a> std::ops::Deref for Fields<'a> {
    type Target = [&'a str];

    fn deref(&self) -> &[&'a str] {
        if self.spilled {
            &self.spill
        } else {
            self.inline.get(..self.len).unwrap_or(&[])
        }
    }
}

impl std::fmt::Debug for Fields<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl PartialEq for Fields<'_> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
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

/// A field as written, without the double quotes a spreadsheet's CSV export puts around
/// it (`"1.1"` is the number 1.1, not seconds of arc).
fn unquoted(field: &str) -> &str {
    let f = field.trim();
    f.strip_prefix('"')
        .and_then(|inner| inner.strip_suffix('"'))
        .filter(|inner| !inner.contains('"'))
        .map_or(f, str::trim)
}

fn split(line: &str, sep: Separator) -> Fields<'_> {
    let mut fields = Fields::new();
    match sep {
        Separator::Tab => line.split('\t').for_each(|f| fields.push(unquoted(f))),
        Separator::Semicolon => line.split(';').for_each(|f| fields.push(unquoted(f))),
        Separator::Comma => line.split(',').for_each(|f| fields.push(unquoted(f))),
        Separator::Whitespace => line
            .split_whitespace()
            .for_each(|f| fields.push(unquoted(f))),
    }
    fields.pop_empty_tail();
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
pub fn parse_number(field: &str, sep: Separator) -> Result<f64, Message> {
    let f = field.trim();
    if f.is_empty() {
        return Err(message!("field_empty", "empty field"));
    }
    // One pass over the bytes: only digits, signs, points and exponents make a number
    // (std's parser would also take "inf" and "NaN"); note any comma.
    let mut numeric = true;
    let mut commas = 0;
    for b in f.bytes() {
        match b {
            b'0'..=b'9' | b'.' | b'-' | b'+' | b'e' | b'E' => {}
            b',' => commas += 1,
            _ => numeric = false,
        }
    }
    let normalised;
    let s = if sep != Separator::Comma && commas > 0 {
        if f.contains('.') {
            return Err(message!(
                "number_mixed_decimal_marks",
                "'{value}' mixes decimal point and decimal comma",
                value = f
            ));
        }
        if commas > 1 {
            return Err(message!(
                "number_unreadable",
                "'{value}' is not a number",
                value = f
            ));
        }
        normalised = f.replace(',', ".");
        normalised.as_str()
    } else {
        numeric &= commas == 0;
        f
    };
    match s.parse::<f64>().ok() {
        Some(v) if numeric && v.is_finite() => Ok(v),
        Some(_) => Err(message!(
            "number_not_finite",
            "'{value}' is not a finite number",
            value = f
        )),
        None => Err(message!(
            "number_unreadable",
            "'{value}' is not a number",
            value = f
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain way: split into a vector, trim, drop empty trailing fields.
    fn reference(line: &str, sep: Separator) -> Vec<&str> {
        let mut v: Vec<&str> = match sep {
            Separator::Tab => line.split('\t').map(str::trim).collect(),
            Separator::Semicolon => line.split(';').map(str::trim).collect(),
            Separator::Comma => line.split(',').map(str::trim).collect(),
            Separator::Whitespace => line.split_whitespace().collect(),
        };
        while v.last().is_some_and(|f| f.is_empty()) {
            v.pop();
        }
        v
    }

    /// Inline and spilled rows (0 to 30 fields, empty tails) split as the plain way does.
    #[test]
    fn fields_split_like_a_vector() {
        let alphabet = ['a', '1', ',', ';', '\t', ' ', ' ', '.', ','];
        let mut rng = crate::synth::Rng::new(7);
        let mut next = || rng.next_u64();
        let mut lines: Vec<String> = vec![
            String::new(),
            ",,,,,,,,,,".into(),
            "a,b,c,d,e,f,g,h".into(),
            "a,b,c,d,e,f,g,h,i".into(),
            "a,b,c,d,e,f,g,h,,,".into(),
            "1 2 3 4 5 6 7 8 9 10 11 12".into(),
        ];
        for _ in 0..5_000 {
            let len = (next() % 40) as usize;
            lines.push((0..len).map(|_| alphabet[(next() % 9) as usize]).collect());
        }
        for line in &lines {
            for sep in [
                Separator::Tab,
                Separator::Semicolon,
                Separator::Comma,
                Separator::Whitespace,
            ] {
                assert_eq!(
                    &*split(line, sep),
                    reference(line, sep).as_slice(),
                    "{line:?} {sep:?}"
                );
            }
        }
    }
}
