//! [`parse_points`] of a build without the `points` feature (the page's first module):
//! no points are read; a text that is not blank is reported as a problem, and the rest is
//! as for an empty text.

use crate::message;
use crate::points::columns::Layout;
use crate::points::{Grouping, PointsOptions, PointsParse};
use crate::problem::{Input, Problem};
use crate::text::table::split_text;

/// What the reader gives for an empty text; a text that is not blank is refused.
pub fn parse_points(text: &str, opts: &PointsOptions, problems: &mut Vec<Problem>) -> PointsParse {
    if !text.trim().is_empty() {
        crate::problem::push_bounded(problems,
            Problem::new(message!(
                "points_need_whole_module",
                "reflector points are read by the whole module (this one reads angle tables only); the points are ignored"
            ))
            .input(Input::Points),
        );
    }
    PointsParse {
        poses: Vec::new(),
        grouping: Grouping::ByOrder,
        format: "table",
        separator: Some(split_text("").separator),
        header: None,
        count: 0,
        // As an empty table's.
        columns: Layout::by_order(4, opts.order)
            .roles
            .iter()
            .map(|r| r.name())
            .collect(),
        notes: Vec::new(),
    }
}
