//! Per-pose angle pairs, one pose per line: `pose-id  v1  v2` (degrees). Used for
//! inclinometer readings (α′ β′, or θx θy) and for reference angles (α β).

use super::table::{parse_number, split_text, Row, Separator};
use crate::problem::Problem;
use std::collections::HashMap;

/// One parsed line.
#[derive(Debug, Clone, PartialEq)]
pub struct AngleRow {
    pub line: usize,
    pub pose: String,
    pub values: [f64; 2],
}

fn is_header(row: &Row, sep: Separator) -> bool {
    row.fields.len() >= 3
        && row.fields[1..3]
            .iter()
            .all(|f| parse_number(f, sep).is_err())
}

/// Parses `text`; `input` names the text in problems, `names` the two value columns.
pub fn parse_angle_rows(
    text: &str,
    input: &str,
    names: [&str; 2],
    problems: &mut Vec<Problem>,
) -> Vec<AngleRow> {
    let table = split_text(text);
    let mut rows = table.rows.as_slice();
    if rows.first().is_some_and(|r| is_header(r, table.separator)) {
        rows = &rows[1..];
    }
    let mut out: Vec<AngleRow> = Vec::new();
    let mut first_line: HashMap<String, usize> = HashMap::new();
    for row in rows {
        if row.fields.len() < 3 {
            problems.push(Problem::at_line(
                input,
                row.line,
                format!(
                    "expected 'pose-id {} {}', found {} field(s)",
                    names[0],
                    names[1],
                    row.fields.len()
                ),
            ));
            continue;
        }
        let pose = row.fields[0].clone();
        let mut values = [0.0; 2];
        let mut ok = true;
        for k in 0..2 {
            match parse_number(&row.fields[k + 1], table.separator) {
                Ok(v) => values[k] = v,
                Err(m) => {
                    problems.push(
                        Problem::at_line(input, row.line, m)
                            .field(names[k])
                            .pose(pose.clone()),
                    );
                    ok = false;
                }
            }
        }
        if !ok {
            continue;
        }
        if let Some(first) = first_line.get(&pose) {
            problems.push(
                Problem::at_line(
                    input,
                    row.line,
                    format!(
                        "pose {pose} given twice (first on line {}); this line ignored",
                        first
                    ),
                )
                .pose(pose.clone()),
            );
            continue;
        }
        first_line.insert(pose.clone(), row.line);
        out.push(AngleRow {
            line: row.line,
            pose,
            values,
        });
    }
    out
}
