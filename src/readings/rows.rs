//! Per-pose angle pairs, one pose per line: `pose-id  v1  v2` in a chosen angle unit.
//! Used for inclinometer readings (α′ β′, or θx θy) and for reference angles (α β).

use crate::message;
use crate::problem::{Input, Problem};
use crate::text::table::{parse_number, split_text, Row, Separator};
use crate::text::units::{parse_angle, AngleUnit};
use std::collections::HashMap;

/// One parsed line, values in degrees.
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
        && !row.fields[1]
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit() || c == '-' || c == '+')
}

/// Whether a row may leave out its pose id.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ids {
    /// Every row starts with its pose id (readings and references of a calibration).
    Required,
    /// A row of two values alone is numbered 1, 2, … in order (readings to correct).
    Optional,
}

/// Parses every line of `text`; `input` names the text in problems, `names` the two
/// value columns. Repeated pose ids are kept (see [`first_per_pose`], [`aggregate`]).
pub fn parse_angle_rows(
    text: &str,
    input: Input,
    names: [&str; 2],
    unit: AngleUnit,
    ids: Ids,
    problems: &mut Vec<Problem>,
) -> Vec<AngleRow> {
    let table = split_text(text);
    let mut rows = table.rows.as_slice();
    if rows.first().is_some_and(|r| is_header(r, table.separator)) {
        rows = &rows[1..];
    }
    let mut out = Vec::with_capacity(rows.len());
    let mut unnamed = 0;
    for row in rows {
        let values_only = ids == Ids::Optional && row.fields.len() == 2;
        if row.fields.len() < 3 && !values_only {
            crate::problem::push_bounded(
                problems,
                Problem::at_line(
                    input,
                    row.line,
                    message!(
                        "row_too_few_fields",
                        "expected 'pose-id {first} {second}', found {count} field(s)",
                        first = names[0],
                        second = names[1],
                        count = row.fields.len()
                    ),
                ),
            );
            continue;
        }
        let (pose, first) = if values_only {
            unnamed += 1;
            (unnamed.to_string(), 0)
        } else {
            (row.fields[0].to_string(), 1)
        };
        let mut values = [0.0; 2];
        let mut ok = true;
        for k in 0..2 {
            match parse_angle(row.fields[k + first], unit, table.separator) {
                Ok(v) => values[k] = v,
                Err(m) => {
                    crate::problem::push_bounded(
                        problems,
                        Problem::at_line(input, row.line, m)
                            .field(names[k])
                            .pose(pose.clone()),
                    );
                    ok = false;
                }
            }
        }
        let extra = &row.fields[(first + 2).min(row.fields.len())..];
        if ok && !extra.is_empty() {
            let numeric = extra
                .iter()
                .all(|f| parse_number(f, table.separator).is_ok());
            if table.separator == Separator::Comma && numeric && extra.len() == 2 {
                // `1,-1,4329,-0,8734`: two numbers written with decimal commas between
                // commas. Neither reading is safe: the row is refused, and said.
                crate::problem::push_bounded(problems,
                    Problem::at_line(
                        input,
                        row.line,
                        message!(
                            "decimal_commas_ambiguous",
                            "'{text}' has {count} fields separated by commas: are these decimal commas ({first}, {second})? Not read; separate the values by semicolons, tabs or blanks, or write decimal points",
                            text = row.fields.join(","),
                            count = row.fields.len(),
                            first = format!("{},{}", row.fields[first], row.fields[first + 1]),
                            second = format!("{},{}", extra[0], extra[1])
                        ),
                    )
                    .pose(pose.clone()),
                );
                continue;
            }
            crate::problem::push_bounded(
                problems,
                Problem::at_line(
                    input,
                    row.line,
                    message!(
                        "row_extra_fields",
                        "{count} field(s) after '{first_name} {second_name}' ignored: '{extra}'",
                        count = extra.len(),
                        first_name = names[0],
                        second_name = names[1],
                        extra = extra.join(" ")
                    ),
                )
                .pose(pose.clone()),
            );
        }
        if ok {
            out.push(AngleRow {
                line: row.line,
                pose,
                values,
            });
        }
    }
    out
}

/// Keeps the first row of each pose; later repeats are reported and ignored.
pub fn first_per_pose(
    rows: Vec<AngleRow>,
    input: Input,
    problems: &mut Vec<Problem>,
) -> Vec<AngleRow> {
    let mut first_line: HashMap<String, usize> = HashMap::default();
    let mut out = Vec::with_capacity(rows.len());
    for row in rows {
        if let Some(first) = first_line.get(&row.pose) {
            crate::problem::push_bounded(
                problems,
                Problem::at_line(
                    input,
                    row.line,
                    message!(
                        "pose_repeated",
                        "pose {pose} given twice (first on line {first}); this line ignored",
                        pose = &row.pose,
                        first
                    ),
                )
                .pose(row.pose.clone()),
            );
            continue;
        }
        first_line.insert(row.pose.clone(), row.line);
        out.push(row);
    }
    out
}

/// Statistics of a pose's repeated readings, degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct Aggregated {
    pub line: usize,
    pub pose: String,
    /// Mean of the kept samples.
    pub mean: [f64; 2],
    /// Sample standard deviation (n − 1), 0 for one sample.
    pub std: [f64; 2],
    /// Standard error of the mean, `std/√n`.
    pub se: [f64; 2],
    /// Samples kept.
    pub count: usize,
    /// Samples rejected by the outlier rule (either angle).
    pub rejected: usize,
}

/// Modified z-score above which a sample is rejected (Iglewicz and Hoaglin).
pub const OUTLIER_Z: f64 = 3.5;
/// Samples a pose needs before the outlier rule applies.
pub const OUTLIER_MIN_SAMPLES: usize = 5;

fn median(v: &mut [f64]) -> f64 {
    crate::stats::median(v).unwrap_or(0.0)
}

/// Groups repeated readings per pose (an inclinometer log): rejects samples whose
/// modified z-score `0.6745·|x − median|/MAD` exceeds 3.5 on either angle (only with 5
/// or more samples and MAD > 0), then gives mean, standard deviation, standard error
/// and count. Poses keep the order of their first line.
pub fn aggregate(rows: Vec<AngleRow>) -> Vec<Aggregated> {
    let mut index: HashMap<String, usize> = HashMap::default();
    let mut groups: Vec<Vec<AngleRow>> = Vec::new();
    for r in rows {
        let slot = match index.get(&r.pose) {
            Some(&slot) => slot,
            None => {
                index.insert(r.pose.clone(), groups.len());
                groups.push(Vec::new());
                groups.len() - 1
            }
        };
        if let Some(g) = groups.get_mut(slot) {
            g.push(r);
        }
    }
    groups.into_iter().filter_map(aggregate_pose).collect()
}

/// One pose's samples (in line order, at least one) averaged as [`aggregate`] says.
fn aggregate_pose(samples: Vec<AngleRow>) -> Option<Aggregated> {
    let first = samples.first()?;
    let values: Vec<[f64; 2]> = samples.iter().map(|s| s.values).collect();
    aggregate_values(first.line, first.pose.clone(), &values)
}

/// The samples `values` of pose `pose` (first on line `line`; at least one) averaged as
/// [`aggregate`] says: a log's plateau is averaged so too.
pub fn aggregate_values(line: usize, pose: String, values: &[[f64; 2]]) -> Option<Aggregated> {
    if values.is_empty() {
        return None;
    }
    let mut keep = vec![true; values.len()];
    if values.len() >= OUTLIER_MIN_SAMPLES {
        for k in 0..2 {
            let mut v: Vec<f64> = values.iter().map(|s| s[k]).collect();
            let med = median(&mut v);
            let mut dev: Vec<f64> = values.iter().map(|s| (s[k] - med).abs()).collect();
            let mad = median(&mut dev);
            if mad > 0.0 {
                for (i, s) in values.iter().enumerate() {
                    if 0.6745 * (s[k] - med).abs() / mad > OUTLIER_Z {
                        keep[i] = false;
                    }
                }
            }
        }
    }
    let kept: Vec<&[f64; 2]> = values
        .iter()
        .zip(&keep)
        .filter(|(_, k)| **k)
        .map(|(s, _)| s)
        .collect();
    let n = kept.len();
    let mean = [0, 1].map(|k| kept.iter().map(|s| s[k]).sum::<f64>() / n as f64);
    let std = [0, 1].map(|k| {
        if n < 2 {
            0.0
        } else {
            (kept.iter().map(|s| (s[k] - mean[k]).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        }
    });
    Some(Aggregated {
        line,
        pose,
        mean,
        std,
        se: std.map(|s| s / (n as f64).sqrt()),
        count: n,
        rejected: values.len() - n,
    })
}
