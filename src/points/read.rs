//! Reflector coordinates as a total station exports them: `point-id  E  N  H` (or
//! `N  E  H`), metres, one point per line, grouped into poses.
//!
//! Grouping: by id when every id ends in a reflector letter a–d after a non-empty pose
//! part (`1a`, `P1-a`, `P1_A`, `3.b`); otherwise by order, in groups of 3 or 4
//! (a, b, c[, d]) numbered 1, 2, 3, …

use crate::message;
use crate::message::Message;
use crate::points::groups::split_pose_letter;
use crate::points::groups::{group_by_id, group_by_order};
use crate::points::gsi::{looks_like_gsi, parse_gsi};
use crate::points::records::RecordPoint;
use crate::points::sdr33::{looks_like_sdr33, parse_sdr33};
use crate::points::south::{looks_like_south, parse_south};
use crate::points::table::parse_table;
use crate::points::{Grouping, Point, PointsFormat, PointsOptions, PointsParse};
use crate::problem::Input;
use crate::problem::Problem;
use std::borrow::Cow;

/// The format the text says it is in, for [`PointsFormat::Auto`].
fn detect(text: &str) -> PointsFormat {
    if looks_like_gsi(text) {
        PointsFormat::Gsi
    } else if looks_like_sdr33(text) {
        PointsFormat::Sdr33
    } else if looks_like_south(text) {
        PointsFormat::South
    } else {
        // CASS rows are recognised by the table reader.
        PointsFormat::Auto
    }
}

/// Parses the points text into poses. (Without the `points` feature, the page's first
/// wasm module, `absent.rs` stands in: no points are read, and a text that is not blank
/// is reported as a problem.)
pub fn parse_points(text: &str, opts: &PointsOptions, problems: &mut Vec<Problem>) -> PointsParse {
    let format = match opts.format {
        PointsFormat::Auto => detect(text),
        f => f,
    };
    let mut notes = Vec::new();
    let records = |pts: Vec<RecordPoint>| -> Vec<Point> {
        pts.into_iter()
            .map(|p| Point {
                line: p.line,
                id: Some(Cow::Owned(p.id)),
                enh: p.enh,
            })
            .collect()
    };
    let (points, fmt, separator, header, columns) = match format {
        PointsFormat::Gsi => {
            let pts = parse_gsi(text, problems);
            let fmt = if text.trim_start().starts_with('*') {
                "gsi16"
            } else {
                "gsi8"
            };
            let complete = pts
                .iter()
                .filter(|p| p.enh.iter().all(Option::is_some))
                .count();
            let polar = pts.iter().filter(|p| p.polar.local_enh().is_some()).count();
            let both = pts
                .iter()
                .filter(|p| p.enh.iter().all(Option::is_some) && p.polar.any())
                .count();
            // Polar observations give instrument-frame coordinates; they are used when no
            // point has grid coordinates (one frame for the whole file, never a mix).
            let use_polar = complete == 0 && polar > 0;
            if use_polar {
                notes.push(message!(
                    "gsi_polar_local",
                    "polar observations (Hz, V, slope distance: words 21, 22, 31), in the instrument's frame: roll and pitch need no orientation or station coordinates; azimuths are relative to the instrument's Hz zero"
                ));
            } else if both > 0 {
                notes.push(message!(
                    "gsi_polar_and_coordinates",
                    "{count} point(s) hold both coordinates (words 81, 82, 83) and polar observations: the coordinates are used",
                    count = both
                ));
            }
            if complete == 0 && polar == 0 && !pts.is_empty() {
                // Nothing usable: one problem for the file, not one per point.
                let partial = pts.iter().filter(|p| p.polar.any()).count();
                crate::problem::push_bounded(problems,
                    Problem::new(if partial > 0 {
                        message!(
                            "gsi_no_points_polar",
                            "no point read from this GSI file: its {count} point(s) hold no coordinates (words 81, 82, 83), and {polar} hold polar words without all of Hz, V and the slope distance (21, 22, 31)",
                            count = pts.len(),
                            polar = partial
                        )
                    } else {
                        message!(
                            "gsi_no_points",
                            "no point read from this GSI file: its {count} point(s) hold no coordinates (words 81, 82, 83)",
                            count = pts.len()
                        )
                    })
                    .input(Input::Points),
                );
            }
            let points = pts
                .into_iter()
                .filter_map(|p| {
                    let enh = if use_polar {
                        p.polar.local_enh().map(|[e, n, h]| [Some(e), Some(n), Some(h)]).unwrap_or([None; 3])
                    } else {
                        p.enh
                    };
                    match enh {
                        [Some(e), Some(n), Some(h)] => Some(Point {
                            line: p.line,
                            id: Some(Cow::Owned(p.id)),
                            enh: [e, n, h],
                        }),
                        _ if complete == 0 && !use_polar => None,
                        _ => {
                            crate::problem::push_bounded(problems,
                                Problem::at_line(
                                    Input::Points,
                                    p.line,
                                    if use_polar {
                                        message!(
                                            "gsi_point_polar_incomplete",
                                            "point {point} lacks Hz, V or the slope distance (words 21, 22, 31)",
                                            point = &p.id
                                        )
                                    } else {
                                        message!(
                                            "gsi_point_incomplete",
                                            "point {point} lacks easting, northing or height (words 81, 82, 83)",
                                            point = &p.id
                                        )
                                    },
                                )
                                .field(if use_polar { "21/22/31" } else { "81/82/83" }),
                            );
                            None
                        }
                    }
                })
                .collect();
            let columns = if use_polar {
                vec![
                    "11 id",
                    "21 Hz",
                    "22 V",
                    "31 slope distance",
                    "87/88 heights",
                ]
            } else {
                vec!["11 id", "81 E", "82 N", "83 H"]
            };
            (points, fmt, None, None, columns)
        }
        PointsFormat::South => {
            let pts = records(parse_south(text, problems, &mut notes));
            (
                pts,
                "south",
                None,
                None,
                vec!["point line: id", "NEZ / ENZ: E, N, H by the tag"],
            )
        }
        PointsFormat::Sdr33 => {
            let pts = records(parse_sdr33(text, problems, &mut notes));
            // The order the header gave (N-E unless it says E-N), as read.
            let columns = if notes.iter().any(|n| n.code == "sdr_east_north") {
                vec!["5–20 id", "21–36 E", "37–52 N", "53–68 H"]
            } else {
                vec!["5–20 id", "21–36 N", "37–52 E", "53–68 H"]
            };
            (pts, "sdr33", None, None, columns)
        }
        _ => {
            let t = parse_table(text, &PointsOptions { format, ..*opts }, problems);
            notes.extend(t.notes);
            (t.points, t.format, Some(t.separator), t.header, t.columns)
        }
    };
    if !points.is_empty() {
        notes.push(message!(
            "handedness",
            "coordinates are taken as East, North, Height: a right-handed frame with Z up; North read as East would mirror the target and flip the sign of roll"
        ));
    }
    if let Some(m) = swapped_grid(&points) {
        crate::problem::push_bounded(problems, Problem::new(m).input(Input::Points));
    }
    let lettered = points
        .iter()
        .filter(|p| p.id.as_deref().and_then(split_pose_letter).is_some())
        .count();
    let count = points.len();
    let (poses, grouping) = if !points.is_empty() && lettered * 2 >= points.len() {
        (group_by_id(&points, problems), Grouping::ById)
    } else {
        (
            group_by_order(&points, opts.per_pose, problems),
            Grouping::ByOrder,
        )
    };
    PointsParse {
        poses,
        grouping,
        format: fmt,
        separator,
        header,
        count,
        columns,
        notes,
    }
}

/// Digits before the point of |x|.
fn integer_digits(x: f64) -> u32 {
    let a = x.abs();
    if a < 1.0 {
        1
    } else {
        a.log10().floor() as u32 + 1
    }
}

/// Grid coordinates the wrong way round: every E with 7 digits before the point and
/// every N with 6 is what a national grid's northings and eastings look like (China's
/// CGCS2000 3° zones, UTM), read into the other columns.
fn swapped_grid(points: &[Point]) -> Option<Message> {
    if points.is_empty() {
        return None;
    }
    let all = |col: usize, digits: u32| points.iter().all(|p| integer_digits(p.enh[col]) == digits);
    (all(0, 7) && all(1, 6)).then(|| {
        message!(
            "grid_swapped",
            "the values read as E look like northings (7 digits) and those read as N like eastings (6 digits): are N and E swapped? Swapping them mirrors the target and flips the sign of roll; check the column order or the header"
        )
    })
}
