//! South-family raw files (South NTS, NWI, GeoMax Zoom): a point line `SC A1,1.800,CODE1`
//! (a tag, the point id, then target height and code) followed by its coordinates
//! `NEZ 104.662,99.567,10.214` or `ENZ e,n,z`, the tag giving the order; a station
//! `STA ST001,…` with `XYZ x,y,z` (X = East) is not a reflector and is skipped.

use super::records::RecordPoint;
use crate::message;
use crate::message::Message;
use crate::problem::Input;
use crate::problem::Problem;
use crate::text::table::{parse_number, Separator};

/// The text has South-family coordinate records (`NEZ`, `ENZ` or `XYZ` lines).
pub fn looks_like_south(text: &str) -> bool {
    text.lines().any(|l| coordinate_tag(l).is_some())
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
        crate::problem::push_bounded(
            problems,
            Problem::at_line(
                Input::Points,
                line,
                message!(
                    "record_coordinates",
                    "expected three coordinates separated by commas, found {count} field(s)",
                    count = fields.len()
                ),
            ),
        );
        return None;
    }
    let mut v = [0.0; 3];
    for (k, f) in fields.iter().take(3).enumerate() {
        match parse_number(f, Separator::Comma) {
            Ok(x) => v[k] = x,
            Err(m) => {
                crate::problem::push_bounded(
                    problems,
                    Problem::at_line(Input::Points, line, m).field(["1", "2", "3"][k]),
                );
                return None;
            }
        }
    }
    Some(v)
}

/// Point-line tags of South-family raw files: a side shot, a stake-out, a point, a
/// foresight or backsight point; the coordinates that follow belong to it.
const SOUTH_POINT_TAGS: [&str; 6] = ["SC", "SS", "SO", "PT", "FS", "BS"];

/// Station tags: the coordinates that follow are the instrument's.
const SOUTH_STATION_TAGS: [&str; 3] = ["STA", "STN", "OCC"];

/// Reads South-family records; `notes` says what was skipped. Only point lines
/// ([`SOUTH_POINT_TAGS`]) name the point of the coordinates that follow; observation
/// lines (`HV`, `HD`, `SD`, …) and job records between them do not, and are counted and
/// named. A file that yields no point says in `problems` what it holds.
pub fn parse_south(
    text: &str,
    problems: &mut Vec<Problem>,
    notes: &mut Vec<Message>,
) -> Vec<RecordPoint> {
    let mut out = Vec::new();
    // The last point line: its id, and whether it was a station.
    let mut last: Option<(String, bool)> = None;
    let mut stations = 0;
    let mut other: Vec<(String, usize)> = Vec::new();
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
                None => crate::problem::push_bounded(
                    problems,
                    Problem::at_line(
                        Input::Points,
                        line,
                        message!(
                            "record_without_point",
                            "coordinates without a point line before them; line ignored"
                        ),
                    ),
                ),
            }
            continue;
        }
        let (tag, rest) = t.split_once([' ', '\t', ',']).unwrap_or((t, ""));
        let tag = tag.to_ascii_uppercase();
        let station = SOUTH_STATION_TAGS.contains(&tag.as_str());
        if !station && !SOUTH_POINT_TAGS.contains(&tag.as_str()) {
            let key: String = tag.chars().take(12).collect();
            match other.iter_mut().find(|(k, _)| *k == key) {
                Some((_, n)) => *n += 1,
                None => other.push((key, 1)),
            }
            continue;
        }
        let id = rest.split(',').next().unwrap_or("").trim();
        if id.is_empty() {
            continue;
        }
        last = Some((id.to_string(), station));
    }
    if stations > 0 {
        notes.push(message!(
            "stations_skipped",
            "{count} station record(s) skipped (a station is not a reflector)",
            count = stations
        ));
    }
    let other_list = other
        .iter()
        .map(|(k, n)| format!("{k} ×{n}"))
        .collect::<Vec<_>>()
        .join(", ");
    if !other.is_empty() {
        notes.push(message!(
            "south_other_records",
            "records that name no point and hold no coordinates, skipped: {records}",
            records = &other_list
        ));
    }
    if out.is_empty() {
        crate::problem::push_bounded(problems,
            Problem::new(message!(
                "south_no_points",
                "no point read from this file of South-family records: it holds {stations} station record(s) and {records}. Points are read from a point line (SC, SS, SO, PT, FS, BS) followed by its coordinates (NEZ or ENZ)",
                stations,
                records = if other_list.is_empty() { "–".to_string() } else { other_list }
            ))
            .input(Input::Points),
        );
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
}
