//! Point tables: rows of `point-id E N H` (or the columns a header names, or South CASS
//! `point,code,E,N,H` rows) into points, with how each column was read.

use crate::message;
use crate::message::Message;
use crate::points::columns::Layout;
use crate::points::groups::split_pose_letter;
use crate::points::PointsFormat;
use crate::points::XyAxes;
use crate::points::{Point, PointsOptions};
use crate::problem::Input;
use crate::problem::Problem;
use crate::text::table::{parse_number, split_text, Row, Separator};
use std::borrow::Cow;

fn parse_row<'a>(
    row: &Row<'a>,
    sep: Separator,
    layout: &Layout,
) -> Result<Point<'a>, Box<Problem>> {
    let f = &row.fields;
    let needed = layout
        .enh
        .iter()
        .chain(&layout.id)
        .max()
        .map_or(3, |m| m + 1);
    if f.len() < needed {
        let expected: Vec<&str> = layout.roles.iter().take(needed).map(|r| r.name()).collect();
        return Err(Box::new(Problem::at_line(
            Input::Points,
            row.line,
            message!(
                "point_row_too_few_fields",
                "expected '{expected}', found {count} field(s)",
                expected = expected.join(" "),
                count = f.len()
            ),
        )));
    }
    let id = layout.id.map(|i| f[i]);
    let mut v = [0.0; 3];
    for (k, &col) in layout.enh.iter().enumerate() {
        v[k] = parse_number(f[col], sep).map_err(|m| {
            let p = Problem::at_line(Input::Points, row.line, m).field(["E", "N", "H"][k]);
            Box::new(match id {
                Some(i) => p.pose(split_pose_letter(i).map_or(i, |(pose, _)| pose).to_string()),
                None => p,
            })
        })?;
    }
    Ok(Point {
        line: row.line,
        id: id.map(Cow::Borrowed),
        enh: v,
    })
}

/// A first row whose coordinate-like fields are not numbers (a header the tool could
/// not read, skipped).
fn is_header(row: &Row, sep: Separator) -> bool {
    let n = row.fields.len();
    n >= 3
        && row.fields[n.min(4) - 3..n.min(4)]
            .iter()
            .all(|f| parse_number(f, sep).is_err())
}

/// South CASS `.dat` rows: comma-separated `point,code,E,N,H` with a code that is not a
/// number (often empty), every row.
fn looks_like_cass(rows: &[Row], sep: Separator) -> bool {
    sep == Separator::Comma
        && !rows.is_empty()
        && rows.iter().all(|r| {
            r.fields.len() == 5
                && parse_number(r.fields[1], sep).is_err()
                && r.fields[2..5].iter().all(|f| parse_number(f, sep).is_ok())
        })
}

/// A table's points and how its columns were read.
pub(super) struct TableParse<'a> {
    pub(super) points: Vec<Point<'a>>,
    pub(super) separator: Separator,
    pub(super) header: Option<Vec<String>>,
    pub(super) format: &'static str,
    /// The role of each column (by the header, CASS, or the order of the first row).
    pub(super) columns: Vec<&'static str>,
    pub(super) notes: Vec<Message>,
}

pub(super) fn parse_table<'a>(
    text: &'a str,
    opts: &PointsOptions,
    problems: &mut Vec<Problem>,
) -> TableParse<'a> {
    let table = split_text(text);
    let sep = table.separator;
    let mut rows = table.rows.as_slice();
    let mut header = None;
    let mut layout = None;
    let mut notes = Vec::new();
    if let Some(first) = rows.first() {
        if let Some(l) = Layout::from_header(&first.fields, opts.xy) {
            header = Some(first.fields.iter().map(|f| f.to_string()).collect());
            rows = &rows[1..];
            notes.push(message!(
                "columns_by_header",
                "columns read by the header's names (the column-order setting does not apply)"
            ));
            if l.bare_xy {
                notes.push(match opts.xy {
                    XyAxes::XNorth => message!(
                        "header_x_north",
                        "the header's bare X and Y are read as X = North, Y = East (the survey convention in China); choose \"X = East\" if your file means the other"
                    ),
                    XyAxes::XEast => message!(
                        "header_x_east",
                        "the header's bare X and Y are read as X = East, Y = North; choose \"X = North\" for the survey convention in China"
                    ),
                });
            }
            layout = Some(l);
        } else if is_header(first, sep) {
            header = Some(first.fields.iter().map(|f| f.to_string()).collect());
            rows = &rows[1..];
            notes.push(message!(
                "header_not_recognised",
                "the header's names were not recognised: columns read by the column-order setting"
            ));
        }
    }
    let cass = layout.is_none()
        && header.is_none()
        && (opts.format == PointsFormat::Cass
            || (opts.format == PointsFormat::Auto && looks_like_cass(rows, sep)));
    if cass {
        layout = Some(Layout::cass());
    }
    let first_fields = rows.first().map_or(4, |r| r.fields.len());
    let columns = layout
        .clone()
        .unwrap_or_else(|| Layout::by_order(first_fields, opts.order))
        .roles
        .iter()
        .map(|r| r.name())
        .collect();
    // Without a header or CASS rows, a row of three fields is E N H alone and a longer
    // one has an id first (made once, not per row).
    let (three, more) = (
        Layout::by_order(3, opts.order),
        Layout::by_order(4, opts.order),
    );
    let points = rows
        .iter()
        .filter_map(|r| {
            let l = match &layout {
                Some(l) => l,
                None if r.fields.len() <= 3 => &three,
                None => &more,
            };
            match parse_row(r, sep, l) {
                Ok(p) => Some(p),
                Err(e) => {
                    crate::problem::push_bounded(problems, *e);
                    None
                }
            }
        })
        .collect();
    TableParse {
        points,
        separator: sep,
        header,
        format: if cass { "cass" } else { "table" },
        columns,
        notes,
    }
}
