//! Sokkia SDR33: a header `00NM…` whose character 45 (index 44) says the order of the
//! coordinate records (1 = N-E, 2 = E-N) and whose units (index 40 angles, 41 distances:
//! 1 m, 2 ft) apply to every record, and fixed-width coordinate records `08` followed by a
//! two-letter derivation code (`KI` keyed in, `TP` computed by the topography program from
//! an observation, `TV`, `RS`, `SO`, `MC`, … — every one that carries N, E, Z): point id
//! in columns 5–20, two 16-wide coordinates in 21–36 and 37–52, elevation in 53–68, code
//! in 69–84 (1-based). The station record `02` (same columns) is the instrument, not a
//! reflector: skipped and said. Observations `09F1`/`09F2` (slope distance, zenith
//! angle, horizontal angle) give points in the instrument's frame. Every other record
//! type (job `10`, settings `06`, instrument `01`, notes `13`, target height `03`, …) is
//! counted and named in the preview.

use super::records::RecordPoint;
use crate::message;
use crate::message::Message;
use crate::problem::Input;
use crate::problem::Problem;
use crate::text::table::{parse_number, Separator};
use crate::text::units::FOOT_M;

/// An SDR33 record's type and derivation code (`08`, `TP`), when the line starts like one:
/// two digits, a capital letter, then a capital letter or a digit (`KI`, `TP`, `F1`).
fn sdr_record(line: &str) -> Option<(&str, &str)> {
    let b = line.as_bytes();
    (b.len() >= 4
        && b[..2].iter().all(u8::is_ascii_digit)
        && b[2].is_ascii_uppercase()
        && (b[3].is_ascii_uppercase() || b[3].is_ascii_digit()))
    .then(|| (&line[..2], &line[2..4]))
}

/// The text is an SDR33 file: a `00NM` header, or fixed-width `08` coordinate records
/// (at least 52 characters, with any derivation code).
pub fn looks_like_sdr33(text: &str) -> bool {
    text.lines().any(|l| {
        l.starts_with("00NM") || (l.len() >= 52 && sdr_record(l).is_some_and(|(r, _)| r == "08"))
    })
}

/// The substring of `line` in 1-based columns `from..=to` (clipped to the line).
fn columns(line: &str, from: usize, to: usize) -> &str {
    let start = (from - 1).min(line.len());
    let end = to.min(line.len());
    line.get(start..end).unwrap_or("").trim()
}

/// Record keys (`08TP`, `02TP`, …) with their counts, in the order first seen.
#[derive(Default)]
struct Seen(Vec<(String, usize)>);

impl Seen {
    fn add(&mut self, key: &str) {
        match self.0.iter_mut().find(|(k, _)| k == key) {
            Some((_, n)) => *n += 1,
            None => self.0.push((key.to_string(), 1)),
        }
    }

    fn total(&self) -> usize {
        self.0.iter().map(|(_, n)| n).sum()
    }

    /// "08TP ×12, 08KI ×1"
    fn list(&self) -> String {
        let v: Vec<String> = self.0.iter().map(|(k, n)| format!("{k} ×{n}")).collect();
        v.join(", ")
    }
}

/// Reads SDR33 coordinate records of every derivation code; `notes` says the order used
/// and which records were read and skipped. A file that yields no point says in
/// `problems` which records it holds and why none gave a point.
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
    let (mut read, mut stations, mut other) = (Seen::default(), Seen::default(), Seen::default());
    let header = text
        .lines()
        .find(|l| l.starts_with("00NM"))
        .map(str::as_bytes);
    let units = SdrUnits {
        angle: header.and_then(|h| h.get(40).copied()).unwrap_or(b'1'),
        distance: header
            .and_then(|h| h.get(41).copied())
            .filter(u8::is_ascii_digit)
            .unwrap_or(b'1'),
        clockwise: header.and_then(|h| h.get(45).copied()) != Some(b'2'),
    };
    // The header's distance unit applies to every length: coordinates (08), slope
    // distances (09) and heights (02, 03). A code this tool does not know reads nothing.
    match (header.and_then(|h| h.get(41).copied()), units.distance) {
        (_, b'2') => notes.push(message!(
            "sdr_feet",
            "lengths and coordinates in feet (the header says so): read as 0.3048 m each"
        )),
        (Some(_), b'1') => notes.push(message!(
            "sdr_metres",
            "lengths and coordinates in metres (the header says so)"
        )),
        (Some(code), _) if !code.is_ascii_digit() => notes.push(message!(
            "sdr_unit_unknown",
            "the header does not say the distance unit: lengths and coordinates read as metres"
        )),
        (None, _) => notes.push(message!(
            "sdr_unit_unknown",
            "the header does not say the distance unit: lengths and coordinates read as metres"
        )),
        (Some(_), code) => {
            problems.push(
                Problem::new(message!(
                    "sdr_unit_unsupported",
                    "the header's distance unit code '{code}' is not one this tool reads (1 metres, 2 feet): no point read, rather than lengths in an unknown unit",
                    code = (code as char).to_string()
                ))
                .input(Input::Points),
            );
            return Vec::new();
        }
    }
    let (mut observations, mut seen_obs) = (Vec::new(), Seen::default());
    let (mut instrument_m, mut target_m) = (0.0, 0.0);
    for (i, l) in text.lines().enumerate() {
        let Some((record, derivation)) = sdr_record(l) else {
            continue;
        };
        let key = &l[..4];
        match record {
            "02" => {
                stations.add(key);
                instrument_m = sdr_length(columns(l, 69, 84), &units).unwrap_or(0.0);
                continue;
            }
            "03" => {
                target_m = sdr_length(columns(l, 5, 20), &units).unwrap_or(0.0);
                other.add(key);
                continue;
            }
            "09" if matches!(derivation, "F1" | "F2") => {
                seen_obs.add(key);
                match sdr_observation(l, i + 1, &units, instrument_m, target_m, derivation == "F2")
                {
                    Ok(p) => observations.push(p),
                    Err(m) => crate::problem::push_bounded(
                        problems,
                        Problem::at_line(Input::Points, i + 1, m).field(format!("09{derivation}")),
                    ),
                }
                continue;
            }
            "08" => {}
            _ => {
                other.add(key);
                continue;
            }
        }
        let line = i + 1;
        let id = columns(l, 5, 20).to_string();
        let mut v = [0.0; 3];
        let mut ok = true;
        for (k, (from, to)) in [(21, 36), (37, 52), (53, 68)].into_iter().enumerate() {
            match parse_number(columns(l, from, to), Separator::Tab) {
                Ok(x) => {
                    v[k] = if units.distance == b'2' {
                        x * FOOT_M
                    } else {
                        x
                    }
                }
                Err(m) => {
                    crate::problem::push_bounded(
                        problems,
                        Problem::at_line(Input::Points, line, m)
                            .field(format!("08{derivation} columns {from}–{to}")),
                    );
                    ok = false;
                    break;
                }
            }
        }
        if ok {
            read.add(key);
            let enh = if north_first { [v[1], v[0], v[2]] } else { v };
            out.push(RecordPoint { line, id, enh });
        }
    }
    if read.total() > 0 {
        notes.push(message!(
            "sdr_records_read",
            "{count} coordinate record(s) read: {records}",
            count = read.total(),
            records = read.list()
        ));
    }
    if stations.total() > 0 {
        notes.push(message!(
            "sdr_stations_skipped",
            "station record(s) skipped (the instrument, not a reflector): {records}",
            records = stations.list()
        ));
    }
    if other.total() > 0 {
        notes.push(message!(
            "sdr_other_records",
            "records that hold no point coordinates, skipped: {records}",
            records = other.list()
        ));
    }
    // Without coordinate records, face-1 and face-2 observations give coordinates in the
    // instrument's frame (never mixed with coordinates).
    if out.is_empty() && !observations.is_empty() {
        notes.push(message!(
            "sdr_observations_local",
            "{count} observation(s) read ({records}: slope distance, zenith angle, horizontal angle), in the instrument's frame: roll and pitch need no orientation or station coordinates; azimuths are relative to the instrument's Hz zero",
            count = observations.len(),
            records = seen_obs.list()
        ));
        return merge_faces(observations);
    }
    for (k, n) in seen_obs.0 {
        other.0.push((k, n));
    }
    if out.is_empty() {
        let mut seen = stations;
        for (k, n) in other.0 {
            seen.0.push((k, n));
        }
        let observations = seen.0.iter().any(|(k, _)| k.starts_with("09"));
        let seen = if seen.total() > 0 {
            seen.list()
        } else {
            "no SDR33 records".to_string()
        };
        crate::problem::push_bounded(problems, Problem::new(if observations {
            message!(
                "sdr_no_points_observations",
                "no point read from this SDR33 file: it holds {records}. Points are read from coordinate records (08, any derivation code) or face-1 and face-2 observations (09F1, 09F2), and none of its observations could be read (see their problems)",
                records = seen
            )
        } else {
            message!(
                "sdr_no_points",
                "no point read from this SDR33 file: it holds {records}. Points are read from coordinate records (08, any derivation code: KI, TP, …); a 02 record is the instrument's station",
                records = seen
            )
        }).input(Input::Points));
    }
    out
}

/// The header's units: angle (1 degrees, 2 gon, 3 mil), distance (1 m, 2 ft), and
/// whether horizontal angles are clockwise (GeoEasy's `sdr.tcl` reads them so).
struct SdrUnits {
    angle: u8,
    distance: u8,
    clockwise: bool,
}

fn sdr_length(text: &str, u: &SdrUnits) -> Option<f64> {
    let v = text.parse::<f64>().ok().filter(|v| v.is_finite())?;
    Some(if u.distance == b'2' { v * FOOT_M } else { v })
}

fn sdr_angle_rad(text: &str, u: &SdrUnits) -> Option<f64> {
    let v = text.parse::<f64>().ok().filter(|v| v.is_finite())?;
    let deg = match u.angle {
        b'2' => v * 0.9,
        b'3' => v * 360.0 / 6400.0,
        _ => v,
    };
    Some(deg.to_radians())
}

/// A `09F1`/`09F2` record (columns 5–20 station, 21–36 target, 37–52 slope distance,
/// 53–68 zenith angle, 69–84 horizontal angle) as instrument-frame coordinates, the
/// target's height (03) below the prism and the instrument's (02) above the mark; a
/// face-2 observation turned to face 1 (Hz − 180°, V = 360° − V).
fn sdr_observation(
    l: &str,
    line: usize,
    u: &SdrUnits,
    instrument_m: f64,
    target_m: f64,
    face2: bool,
) -> Result<RecordPoint, Message> {
    let id = columns(l, 21, 36).trim_start_matches('0');
    let id = if id.is_empty() { "0" } else { id }.to_string();
    let (Some(d), Some(v), Some(hz)) = (
        sdr_length(columns(l, 37, 52), u),
        sdr_angle_rad(columns(l, 53, 68), u),
        sdr_angle_rad(columns(l, 69, 84), u),
    ) else {
        return Err(message!(
            "sdr_observation_unreadable",
            "observation of point {point}: the slope distance, zenith or horizontal angle (columns 37–84) is not a number",
            point = id
        ));
    };
    let (mut v, mut hz) = (v, if u.clockwise { hz } else { -hz });
    if face2 {
        v = std::f64::consts::TAU - v;
        hz -= std::f64::consts::PI;
    }
    let horizontal = d * v.sin();
    Ok(RecordPoint {
        line,
        id,
        enh: [
            horizontal * hz.sin(),
            horizontal * hz.cos(),
            d * v.cos() + instrument_m - target_m,
        ],
    })
}

/// One point per target: the mean of its face-1 and face-2 observations when both were
/// made (in the order first seen).
fn merge_faces(points: Vec<RecordPoint>) -> Vec<RecordPoint> {
    let mut out: Vec<(RecordPoint, f64)> = Vec::new();
    for p in points {
        match out.iter_mut().find(|(q, _)| q.id == p.id) {
            Some((q, n)) => {
                for k in 0..3 {
                    q.enh[k] = (q.enh[k] * *n + p.enh[k]) / (*n + 1.0);
                }
                *n += 1.0;
            }
            None => out.push((p, 1.0)),
        }
    }
    out.into_iter().map(|(p, _)| p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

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
