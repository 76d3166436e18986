//! Reflector coordinates as a total station exports them: `point-id  E  N  H` (or
//! `N  E  H`), metres, one point per line, grouped into poses.
//!
//! Grouping: by id when every id ends in a reflector letter a–d after a non-empty pose
//! part (`1a`, `P1-a`, `P1_A`, `3.b`); otherwise by order, in groups of 3 or 4
//! (a, b, c[, d]) numbered 1, 2, 3, …

use super::gsi::{looks_like_gsi, parse_gsi};
use super::table::{parse_number, split_text, Row, Separator};
use super::{ColumnOrder, PointsFormat, INPUT_POINTS};
use crate::dataset::Reflectors;
use crate::message;
use crate::problem::Problem;
use std::borrow::Cow;
use std::collections::HashMap;

/// Reflectors of one pose as parsed (any may be missing).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PosePoints {
    pub pose: String,
    /// a, b, c, d as `[E, N, H]` with the line each came from.
    pub slots: [Option<([f64; 3], usize)>; 4],
}

impl PosePoints {
    /// Complete reflectors (a, b, c present), else `None`.
    pub fn reflectors(&self) -> Option<Reflectors> {
        Some(Reflectors {
            a: self.slots[0]?.0,
            b: self.slots[1]?.0,
            c: self.slots[2]?.0,
            d: self.slots[3].map(|s| s.0),
        })
    }
}

/// How the points were grouped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Grouping {
    ById,
    ByOrder,
}

/// What the points parser did, for the preview.
#[derive(Debug, Clone, PartialEq)]
pub struct PointsParse {
    pub poses: Vec<PosePoints>,
    pub grouping: Grouping,
    /// `"table"`, `"gsi8"` or `"gsi16"`.
    pub format: &'static str,
    pub separator: Option<Separator>,
    /// The header line's fields, when one was skipped.
    pub header: Option<Vec<String>>,
    /// Points read.
    pub count: usize,
}

/// Splits an id into (pose, reflector index 0–3) when it ends in a letter a–d; the pose
/// part is borrowed from `id`.
pub fn split_pose_letter(id: &str) -> Option<(&str, usize)> {
    let id = id.trim();
    let last = id.chars().last()?;
    let slot = match last.to_ascii_lowercase() {
        'a' => 0,
        'b' => 1,
        'c' => 2,
        'd' => 3,
        _ => return None,
    };
    let head = &id[..id.len() - last.len_utf8()];
    let head = head
        .strip_suffix(['-', '_', '.', ' ', '/'])
        .unwrap_or(head)
        .trim();
    if head.is_empty() {
        return None;
    }
    // "PA" style ids are fine; but a head ending in a letter a-d followed by a letter is
    // still read as pose + letter, so "1ab" is pose "1a", reflector b.
    Some((head, slot))
}

struct Point<'a> {
    line: usize,
    /// Borrowed from a table's text; owned when read from GSI words.
    id: Option<Cow<'a, str>>,
    enh: [f64; 3],
}

fn parse_row<'a>(
    row: &Row<'a>,
    sep: Separator,
    order: ColumnOrder,
) -> Result<Point<'a>, Box<Problem>> {
    let f = &row.fields;
    let (id, coords) = match f.len() {
        0..=2 => {
            return Err(Box::new(Problem::at_line(
                INPUT_POINTS,
                row.line,
                message!(
                    "point_row_too_few_fields",
                    "expected 'id E N H', found {count} field(s)",
                    count = f.len()
                ),
            )))
        }
        3 => (None, &f[0..3]),
        _ => (Some(f[0]), &f[1..4]),
    };
    let names = order.names();
    let mut v = [0.0; 3];
    for (k, field) in coords.iter().enumerate() {
        v[k] = parse_number(field, sep).map_err(|m| {
            let p = Problem::at_line(INPUT_POINTS, row.line, m).field(names[k]);
            Box::new(match id {
                Some(i) => p.pose(split_pose_letter(i).map_or(i, |(pose, _)| pose).to_string()),
                None => p,
            })
        })?;
    }
    Ok(Point {
        line: row.line,
        id: id.map(Cow::Borrowed),
        enh: order.to_enh(v),
    })
}

fn is_header(row: &Row, sep: Separator) -> bool {
    let n = row.fields.len();
    n >= 3
        && row.fields[n.min(4) - 3..n.min(4)]
            .iter()
            .all(|f| parse_number(f, sep).is_err())
}

/// Parses the points text into poses. Without the `points` feature (the page's first
/// wasm module) no points are read: a text that is not blank is reported as a problem
/// and the rest is as for an empty text.
pub fn parse_points(
    text: &str,
    order: ColumnOrder,
    format: PointsFormat,
    per_pose: usize,
    problems: &mut Vec<Problem>,
) -> PointsParse {
    if !cfg!(feature = "points") {
        return no_points(text, problems);
    }
    let gsi = match format {
        PointsFormat::Gsi => true,
        PointsFormat::Table => false,
        PointsFormat::Auto => looks_like_gsi(text),
    };
    let (points, fmt, separator, header) = if gsi {
        let pts = parse_gsi(text, problems);
        let fmt = if text.trim_start().starts_with('*') {
            "gsi16"
        } else {
            "gsi8"
        };
        let points = pts
            .into_iter()
            .filter_map(|p| match p.enh {
                [Some(e), Some(n), Some(h)] => Some(Point {
                    line: p.line,
                    id: Some(Cow::Owned(p.id)),
                    enh: [e, n, h],
                }),
                _ => {
                    problems.push(
                        Problem::at_line(
                            INPUT_POINTS,
                            p.line,
                            message!(
                                "gsi_point_incomplete",
                                "point {point} lacks easting, northing or height (words 81, 82, 83)",
                                point = &p.id
                            ),
                        )
                        .field("81/82/83"),
                    );
                    None
                }
            })
            .collect();
        (points, fmt, None, None)
    } else {
        let (points, sep, header) = parse_table(text, order, problems);
        (points, "table", Some(sep), header)
    };
    let lettered = points
        .iter()
        .filter(|p| p.id.as_deref().and_then(split_pose_letter).is_some())
        .count();
    let count = points.len();
    let (poses, grouping) = if !points.is_empty() && lettered * 2 >= points.len() {
        (group_by_id(&points, problems), Grouping::ById)
    } else {
        (
            group_by_order(&points, per_pose, problems),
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
    }
}

/// What [`parse_points`] gives for an empty text; a text that is not blank is refused.
fn no_points(text: &str, problems: &mut Vec<Problem>) -> PointsParse {
    if !text.trim().is_empty() {
        problems.push(
            Problem::new(message!(
                "points_need_whole_module",
                "reflector points are read by the whole module (this one reads angle tables only); the points are ignored"
            ))
            .input(INPUT_POINTS),
        );
    }
    PointsParse {
        poses: Vec::new(),
        grouping: Grouping::ByOrder,
        format: "table",
        separator: Some(split_text("").separator),
        header: None,
        count: 0,
    }
}

type TableParse<'a> = (Vec<Point<'a>>, Separator, Option<Vec<String>>);

fn parse_table<'a>(
    text: &'a str,
    order: ColumnOrder,
    problems: &mut Vec<Problem>,
) -> TableParse<'a> {
    let table = split_text(text);
    let mut rows = table.rows.as_slice();
    let mut header = None;
    if let Some(first) = rows.first().filter(|r| is_header(r, table.separator)) {
        header = Some(first.fields.iter().map(|f| f.to_string()).collect());
        rows = &rows[1..];
    }
    let points = rows
        .iter()
        .filter_map(|r| match parse_row(r, table.separator, order) {
            Ok(p) => Some(p),
            Err(e) => {
                problems.push(*e);
                None
            }
        })
        .collect();
    (points, table.separator, header)
}

fn group_by_id(points: &[Point], problems: &mut Vec<Problem>) -> Vec<PosePoints> {
    let mut poses: Vec<PosePoints> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::default();
    for p in points {
        let Some((pose, slot)) = p.id.as_deref().and_then(split_pose_letter) else {
            problems.push(
                Problem::at_line(
                    INPUT_POINTS,
                    p.line,
                    message!(
                        "point_letter_missing",
                        "point id has no reflector letter a–d while the others do; line ignored"
                    ),
                )
                .field("id"),
            );
            continue;
        };
        let idx = match index.get(pose) {
            Some(&idx) => idx,
            None => {
                index.insert(pose.to_string(), poses.len());
                poses.len()
            }
        };
        if idx == poses.len() {
            poses.push(PosePoints {
                pose: pose.to_string(),
                ..PosePoints::default()
            });
        }
        let Some(entry) = poses.get_mut(idx).and_then(|pp| pp.slots.get_mut(slot)) else {
            continue;
        };
        if let Some((_, first)) = entry {
            problems.push(
                Problem::at_line(
                    INPUT_POINTS,
                    p.line,
                    message!(
                        "reflector_repeated",
                        "reflector {reflector} of pose {pose} given twice (first on line {first}); this line ignored",
                        reflector = ['a', 'b', 'c', 'd'][slot],
                        pose,
                        first = *first
                    ),
                )
                .pose(pose.to_string()),
            );
        } else {
            *entry = Some((p.enh, p.line));
        }
    }
    poses
}

fn group_by_order(
    points: &[Point],
    per_pose: usize,
    problems: &mut Vec<Problem>,
) -> Vec<PosePoints> {
    let chunks = points.chunks(per_pose);
    let mut poses = Vec::new();
    for (k, chunk) in chunks.enumerate() {
        let pose = (k + 1).to_string();
        if chunk.len() < per_pose {
            for p in chunk {
                problems.push(
                    Problem::at_line(
                        INPUT_POINTS,
                        p.line,
                        message!(
                            "points_left_over",
                            "{count} point(s) left over after groups of {per_pose}: ids carry no reflector letter, so points are grouped by order",
                            count = chunk.len(),
                            per_pose
                        ),
                    )
                    .pose(pose.clone()),
                );
            }
            continue;
        }
        let mut pp = PosePoints {
            pose,
            ..PosePoints::default()
        };
        for (slot, p) in chunk.iter().enumerate() {
            pp.slots[slot] = Some((p.enh, p.line));
        }
        poses.push(pp);
    }
    poses
}
