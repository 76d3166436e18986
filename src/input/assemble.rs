//! Joining points, readings and references into poses.

use super::angle_rows::{parse_angle_rows, AngleRow};
use super::points::parse_points;
use super::{ReadingKind, TextInput, INPUT_READINGS, INPUT_REFERENCES};
use crate::dataset::{Dataset, PoseInput, Reading, ReferenceAngles, Reflectors};
use crate::problem::Problem;
use std::collections::HashMap;

/// Key under which pose ids are matched: trimmed, and all-digit ids without leading
/// zeros (so `01` and `1` are the same pose).
fn key(id: &str) -> String {
    let t = id.trim();
    if !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit()) {
        let s = t.trim_start_matches('0');
        if s.is_empty() { "0" } else { s }.to_string()
    } else {
        t.to_string()
    }
}

#[derive(Default)]
struct Gathered {
    id: String,
    reflectors: Option<Reflectors>,
    has_points: bool,
    reference: Option<ReferenceAngles>,
    reading: Option<Reading>,
}

fn entry<'a>(
    poses: &'a mut HashMap<String, Gathered>,
    order: &mut Vec<String>,
    id: &str,
) -> &'a mut Gathered {
    let k = key(id);
    if !poses.contains_key(&k) {
        order.push(k.clone());
    }
    poses.entry(k).or_insert_with(|| Gathered {
        id: id.trim().to_string(),
        ..Gathered::default()
    })
}

/// Parses the three texts and builds a data set. Poses lacking a reference or a reading
/// are left out and reported; everything else goes in.
pub fn dataset_from_text(input: &TextInput) -> (Dataset, Vec<Problem>) {
    let mut problems = Vec::new();
    let opts = &input.options;
    let per_pose = match opts.reflectors {
        3 | 4 => opts.reflectors as usize,
        other => {
            problems.push(
                Problem::new(format!(
                    "reflectors per pose must be 3 or 4, not {other}; using 4"
                ))
                .input("options")
                .field("reflectors"),
            );
            4
        }
    };
    let (point_poses, _) = parse_points(&input.points, opts.columns, per_pose, &mut problems);
    let names = match opts.reading_kind {
        ReadingKind::Angles => ["roll α′", "pitch β′"],
        ReadingKind::Tilts => ["θx", "θy"],
    };
    let readings = parse_angle_rows(&input.readings, INPUT_READINGS, names, &mut problems);
    let references = parse_angle_rows(
        &input.references,
        INPUT_REFERENCES,
        ["roll α", "pitch β"],
        &mut problems,
    );

    let mut order: Vec<String> = Vec::new();
    let mut poses: HashMap<String, Gathered> = HashMap::new();
    for pp in &point_poses {
        let g = entry(&mut poses, &mut order, &pp.pose);
        g.has_points = true;
        g.reflectors = pp.reflectors();
        if g.reflectors.is_none() {
            let missing: Vec<char> = ['a', 'b', 'c']
                .into_iter()
                .zip(&pp.slots)
                .filter(|(_, s)| s.is_none())
                .map(|(c, _)| c)
                .collect();
            let missing: String = missing
                .iter()
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(", ");
            problems.push(
                Problem::at_pose(
                    &pp.pose,
                    format!("reflector(s) {missing} missing: no reference for this pose"),
                )
                .input("points"),
            );
        } else if per_pose == 4 && pp.slots[3].is_none() {
            problems.push(
                Problem::at_pose(
                    &pp.pose,
                    "reflector d missing (4 reflectors per pose chosen); a, b, c used",
                )
                .input("points"),
            );
        }
    }
    for AngleRow { line, pose, values } in &references {
        let g = entry(&mut poses, &mut order, pose);
        if g.has_points {
            problems.push(
                Problem::at_line(INPUT_REFERENCES, *line, "pose has reflectors too: the reflector frame is used, this reference is ignored")
                    .pose(pose.clone()),
            );
        } else {
            g.reference = Some(ReferenceAngles {
                roll_deg: values[0],
                pitch_deg: values[1],
            });
        }
    }
    for AngleRow { pose, values, .. } in &readings {
        let g = entry(&mut poses, &mut order, pose);
        g.reading = Some(match opts.reading_kind {
            ReadingKind::Angles => Reading::Angles {
                roll_deg: values[0],
                pitch_deg: values[1],
            },
            ReadingKind::Tilts => Reading::Tilts {
                tilt_x_deg: values[0],
                tilt_y_deg: values[1],
            },
        });
    }

    let excluded: Vec<String> = opts.excluded.iter().map(|s| key(s)).collect();
    let mut dataset = Dataset {
        poses: Vec::with_capacity(order.len()),
        settings: opts.settings.clone(),
    };
    for k in &order {
        let Some(g) = poses.remove(k) else { continue };
        let has_reference = g.reflectors.is_some() || g.reference.is_some();
        match (g.reading, has_reference) {
            (Some(reading), true) => dataset.poses.push(PoseInput {
                excluded: excluded.contains(k),
                id: g.id,
                reflectors: g.reflectors,
                reference: g.reference,
                inclinometer: reading,
            }),
            (None, true) => problems.push(
                Problem::at_pose(&g.id, "no inclinometer reading for this pose")
                    .input(INPUT_READINGS),
            ),
            (Some(_), false) if !g.has_points => problems.push(
                Problem::at_pose(
                    &g.id,
                    "reading has no reference: no reflectors and no reference angles for this pose",
                )
                .input(INPUT_READINGS),
            ),
            _ => {}
        }
    }
    (dataset, problems)
}
