//! Coordinate records of two instrument families, each point's order said by the file:
//!
//! - **South-family raw files** (South NTS, NWI, GeoMax Zoom): a point line `SC A1,1.800,
//!   CODE1` (a tag, the point id, then target height and code) followed by its
//!   coordinates `NEZ 104.662,99.567,10.214` or `ENZ e,n,z`, the tag giving the order;
//!   a station `STA ST001,…` with `XYZ x,y,z` (X = East) is not a reflector and is
//!   skipped.
//! - **Sokkia SDR33**: a header `00NM…` whose character 45 (index 44) says the order of
//!   the coordinate records (1 = N-E, 2 = E-N), and fixed-width coordinate records `08KI`:
//!   point id in columns 5–20, two 16-wide coordinates in 21–36 and 37–52, elevation in
//!   53–68, code in 69–84 (1-based).

use super::table::{parse_number, Separator};
use super::INPUT_POINTS;
use crate::message;
use crate::message::Message;
use crate::problem::Problem;

/// A point read from records.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordPoint {
    pub line: usize,
    pub id: String,
    pub enh: [f64; 3],
}

/// The text has South-family coordinate records (`NEZ`, `ENZ` or `XYZ` lines).
pub fn looks_like_south(text: &str) -> bool {
    text.lines().any(|l| coordinate_tag(l).is_some())
}

/// The text is an SDR33 file (a `00NM` header or `08KI` records).
pub fn looks_like_sdr33(text: &str) -> bool {
    text.lines()
        .any(|l| l.starts_with("00NM") || l.starts_with("08KI"))
}

/// `NEZ`, `ENZ` or `XYZ` and the rest of a coordinate line.
fn coordinate_tag(line: &str) -> Option<(&str, &str)> {
    let t = line.trim();
    let (tag, rest) = t.split_once([' ', '\t'])?;
    let tag = tag.to_ascii_uppercase();
    ["NEZ", "ENZ", "XYZ"]
        .into_iter()
        .find(|x| *x == tag)
        .map(|x| (x, rest.trim()))
}

fn three_numbers(text: &str, line: usize, problems: &mut Vec<Problem>) -> Option<[f64; 3]> {
    let fields: Vec<&str> = text.split(',').map(str::trim).collect();
    if fields.len() < 3 {
        problems.push(Problem::at_line(
            INPUT_POINTS,
            line,
            message!(
                "record_coordinates",
                "expected three coordinates separated by commas, found {count} field(s)",
                count = fields.len()
            ),
        ));
        return None;
    }
    let mut v = [0.0; 3];
    for (k, f) in fields.iter().take(3).enumerate() {
        match parse_number(f, Separator::Comma) {
            Ok(x) => v[k] = x,
            Err(m) => {
                problems.push(Problem::at_line(INPUT_POINTS, line, m).field(["1", "2", "3"][k]));
                return None;
            }
        }
    }
    Some(v)
}

/// Reads South-family records; `notes` says what was skipped.
pub fn parse_south(
    text: &str,
    problems: &mut Vec<Problem>,
    notes: &mut Vec<Message>,
) -> Vec<RecordPoint> {
    let mut out = Vec::new();
    // The last point line: its id, and whether it was a station.
    let mut last: Option<(String, bool)> = None;
    let mut stations = 0;
    for (i, l) in text.lines().enumerate() {
        let line = i + 1;
        let t = l.trim();
        if t.is_empty() || t.starts_with('#') || t.starts_with("//") {
            continue;
        }
        if let Some((tag, rest)) = coordinate_tag(t) {
            let Some(v) = three_numbers(rest, line, problems) else {
                continue;
            };
            match last.take() {
                Some((_, true)) => stations += 1,
                Some((id, false)) => {
                    let enh = match tag {
                        "NEZ" => [v[1], v[0], v[2]],
                        // ENZ, and XYZ with X = East.
                        _ => v,
                    };
                    out.push(RecordPoint { line, id, enh });
                }
                None => problems.push(Problem::at_line(
                    INPUT_POINTS,
                    line,
                    message!(
                        "record_without_point",
                        "coordinates without a point line before them; line ignored"
                    ),
                )),
            }
            continue;
        }
        let (tag, rest) = t.split_once([' ', '\t']).unwrap_or((t, ""));
        let id = rest.split(',').next().unwrap_or("").trim();
        if id.is_empty() {
            continue;
        }
        last = Some((id.to_string(), tag.eq_ignore_ascii_case("STA")));
    }
    if stations > 0 {
        notes.push(message!(
            "stations_skipped",
            "{count} station record(s) skipped (a station is not a reflector)",
            count = stations
        ));
    }
    out
}

/// The substring of `line` in 1-based columns `from..=to` (clipped to the line).
fn columns(line: &str, from: usize, to: usize) -> &str {
    let start = (from - 1).min(line.len());
    let end = to.min(line.len());
    line.get(start..end).unwrap_or("").trim()
}

/// Reads SDR33 coordinate records; `notes` says the order used.
pub fn parse_sdr33(
    text: &str,
    problems: &mut Vec<Problem>,
    notes: &mut Vec<Message>,
) -> Vec<RecordPoint> {
    let header_order = text
        .lines()
        .find(|l| l.starts_with("00NM"))
        .and_then(|h| h.as_bytes().get(44).copied());
    let north_first = header_order != Some(b'2');
    notes.push(match (header_order, north_first) {
        (Some(b'1'), _) => message!(
            "sdr_north_east",
            "coordinate records read as N, E (the header says N-E)"
        ),
        (Some(b'2'), _) => message!(
            "sdr_east_north",
            "coordinate records read as E, N (the header says E-N)"
        ),
        _ => message!(
            "sdr_order_unknown",
            "the header does not say the coordinate order: records read as N, E (SDR33's default)"
        ),
    });
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        if !l.starts_with("08KI") {
            continue;
        }
        let line = i + 1;
        let id = columns(l, 5, 20).to_string();
        let mut v = [0.0; 3];
        let mut ok = true;
        for (k, (from, to)) in [(21, 36), (37, 52), (53, 68)].into_iter().enumerate() {
            match parse_number(columns(l, from, to), Separator::Tab) {
                Ok(x) => v[k] = x,
                Err(m) => {
                    problems.push(
                        Problem::at_line(INPUT_POINTS, line, m)
                            .field(format!("columns {from}–{to}")),
                    );
                    ok = false;
                    break;
                }
            }
        }
        if ok {
            let enh = if north_first { [v[1], v[0], v[2]] } else { v };
            out.push(RecordPoint { line, id, enh });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn south_records_take_their_order_from_the_tag_and_skip_stations() {
        let text = "STA ST001,1.205,AD\nXYZ 100.000,200.000,10.000\nSC A1,1.800,CODE1\nNEZ 3401234.567,512345.123,45.678\nSS A2,1.800,\nENZ 512346.000,3401235.000,45.700\n";
        let (mut p, mut n) = (Vec::new(), Vec::new());
        let pts = parse_south(text, &mut p, &mut n);
        assert!(p.is_empty(), "{p:?}");
        assert_eq!(pts.len(), 2);
        assert_eq!(pts[0].id, "A1");
        assert_eq!(pts[0].enh, [512345.123, 3401234.567, 45.678]);
        assert_eq!(pts[1].enh, [512346.0, 3401235.0, 45.7]);
        assert_eq!(n[0].code, "stations_skipped");
    }

    #[test]
    fn sdr33_columns_and_the_header_order() {
        let rec = |id: &str, a: f64, b: f64, h: f64| {
            format!("08KI{id:<16}{a:<16.4}{b:<16.4}{h:<16.4}{:<16}", "CODE")
        };
        let mut header = format!("{:<44}", "00NMSDR33 V04-04.02    01-Jan-26 00:00 ");
        header.push('2');
        let text = format!(
            "{header}\n{}\n",
            rec("P1a", 512345.1234, 3401234.5678, 45.6789)
        );
        let (mut p, mut n) = (Vec::new(), Vec::new());
        let pts = parse_sdr33(&text, &mut p, &mut n);
        assert!(p.is_empty(), "{p:?}");
        assert_eq!(pts[0].id, "P1a");
        assert_eq!(pts[0].enh, [512345.1234, 3401234.5678, 45.6789]);
        assert_eq!(n[0].code, "sdr_east_north");
        let text = text.replacen(&header, &(header[..44].to_string() + "1"), 1);
        let pts = parse_sdr33(&text, &mut p, &mut n);
        assert_eq!(pts[0].enh, [3401234.5678, 512345.1234, 45.6789]);
    }
}
