//! Reflector points into poses: by id when every id ends in a reflector letter a–d
//! (`1a`, `P1-a`, `3.b`), else by order in groups of 3 or 4 (a, b, c[, d]).

use crate::message;
use crate::points::{Point, PosePoints};
use crate::problem::Input;
use crate::problem::Problem;
use std::collections::HashMap;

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

/// Groups points by the reflector letter their ids end in; an id without one, and a
/// reflector given twice, are problems.
pub(super) fn group_by_id(points: &[Point], problems: &mut Vec<Problem>) -> Vec<PosePoints> {
    let mut poses: Vec<PosePoints> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::default();
    for p in points {
        let Some((pose, slot)) = p.id.as_deref().and_then(split_pose_letter) else {
            crate::problem::push_bounded(
                problems,
                Problem::at_line(
                    Input::Points,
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
            crate::problem::push_bounded(problems,
                Problem::at_line(
                    Input::Points,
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

/// Groups points by order, `per_pose` to a pose numbered 1, 2, 3, …; points left over
/// are problems. A `per_pose` other than 3 or 4 (from a caller of the public
/// [`crate::points::read::parse_points`]) is read as 4, as the text options' check does.
pub(super) fn group_by_order(
    points: &[Point],
    per_pose: usize,
    problems: &mut Vec<Problem>,
) -> Vec<PosePoints> {
    let per_pose = if per_pose == 3 { 3 } else { 4 };
    let chunks = points.chunks(per_pose);
    let mut poses = Vec::new();
    for (k, chunk) in chunks.enumerate() {
        let pose = (k + 1).to_string();
        if chunk.len() < per_pose {
            // Said once, at the first of them.
            if let Some(p) = chunk.first() {
                crate::problem::push_bounded(problems,
                    Problem::at_line(
                        Input::Points,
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
        for (entry, p) in pp.slots.iter_mut().zip(chunk) {
            *entry = Some((p.enh, p.line));
        }
        poses.push(pp);
    }
    poses
}
