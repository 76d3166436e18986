//! Joining points, readings and references into poses.

use crate::angles::RollPitch;
use crate::dataset::{Dataset, PoseInput, Reading, ReadingStats, Reflectors};
use crate::input::options::TextInput;
use crate::message;
use crate::points::read::parse_points;
use crate::points::{Grouping, PointsOptions, PosePoints};
use crate::problem::Input;
use crate::problem::Problem;
use crate::readings::rows::{aggregate, first_per_pose, parse_angle_rows, AngleRow, Ids};
use crate::readings::ReadingKind;
use crate::sensor_log::detect::looks_like_log;
use crate::sensor_log::poses::log_rows;
use crate::sensor_log::settings::ReadingsFormat;
use crate::text::table::Separator;
use std::collections::HashMap;

/// How the texts were read, for the preview shown before trusting the numbers.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Preview {
    /// `"table"`, `"gsi8"` or `"gsi16"`.
    pub points_format: &'static str,
    /// `"tab"`, `"semicolon"`, `"comma"`, `"blank"`, or `null` for GSI.
    pub points_separator: Option<&'static str>,
    /// The skipped header line of the points, if any.
    pub points_header: Option<Vec<String>>,
    /// What each column was read as, e.g. `["id", "E", "N", "H"]`.
    pub points_columns: Vec<&'static str>,
    /// How the points were read, in words: columns by header or by order, how bare X/Y
    /// were taken, records skipped, the handedness assumed.
    pub points_read_as: Vec<crate::message::Message>,
    pub grouping: Grouping,
    pub points_read: usize,
    /// Per pose: its id and the line of each reflector a, b, c, d (`null` if missing).
    pub groups: Vec<PreviewGroup>,
    /// Reading lines read and poses they average into.
    pub reading_lines: usize,
    pub reading_poses: usize,
    /// Units and what the reading columns hold, as read.
    pub reading_columns: [&'static str; 2],
    pub reading_unit: &'static str,
    pub reference_unit: &'static str,
    /// How a sensor log in the readings was read and cut into poses (`null` for
    /// readings typed per pose).
    pub log: Option<crate::sensor_log::preview::LogPreview>,
}

/// One pose of the preview.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PreviewGroup {
    pub pose: String,
    pub lines: [Option<usize>; 4],
}

fn separator_name(s: Separator) -> &'static str {
    match s {
        Separator::Tab => "tab",
        Separator::Semicolon => "semicolon",
        Separator::Comma => "comma",
        Separator::Whitespace => "blank",
    }
}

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
    reference: Option<RollPitch>,
    reading: Option<Reading>,
    stats: Option<ReadingStats>,
    /// A reflector computed from the other three (see [`PosePoints::completed`]).
    derived: Option<char>,
}

/// The poses gathered so far, in the order first seen: key (see [`key`]) and contents.
#[derive(Default)]
struct Poses {
    index: HashMap<String, usize>,
    gathered: Vec<(String, Gathered)>,
}

impl Poses {
    fn entry(&mut self, id: &str) -> &mut Gathered {
        let k = key(id);
        let len = self.gathered.len();
        let slot = *self.index.entry(k.clone()).or_insert(len);
        // A new key's slot is the vector's length: the entry is pushed there, so the
        // index below is always in range (`min` makes that hold by construction).
        let slot = slot.min(len);
        if slot == self.gathered.len() {
            self.gathered.push((
                k,
                Gathered {
                    id: id.trim().to_string(),
                    ..Gathered::default()
                },
            ));
        }
        &mut self.gathered[slot].1
    }
}

/// Parses the three texts and builds a data set. Poses lacking a reference or a reading
/// are left out and reported; everything else goes in.
pub fn dataset_from_text(input: &TextInput) -> (Dataset, Vec<Problem>) {
    let (ds, problems, _) = dataset_and_preview(input);
    (ds, problems)
}

/// As [`dataset_from_text`], with the preview of how the texts were read.
pub fn dataset_and_preview(input: &TextInput) -> (Dataset, Vec<Problem>, Preview) {
    let mut problems = Vec::new();
    let opts = &input.options;
    let per_pose = match opts.reflectors {
        3 | 4 => opts.reflectors as usize,
        other => {
            crate::problem::push_bounded(
                &mut problems,
                Problem::new(message!(
                    "reflector_count_invalid",
                    "reflectors per pose must be 3 or 4, not {count}; using 4",
                    count = other
                ))
                .input(Input::Options)
                .field("reflectors"),
            );
            4
        }
    };
    let pts = parse_points(
        &input.points,
        &PointsOptions {
            order: opts.columns,
            format: opts.points_format,
            xy: opts.xy,
            per_pose,
        },
        &mut problems,
    );
    let names = match opts.reading_kind {
        ReadingKind::Angles => ["roll α′", "pitch β′"],
        ReadingKind::Tilts => ["θx", "θy"],
    };
    // The references come before the readings (a log pairs with their poses); their
    // problems are said after the readings' still.
    let mut reference_problems = Vec::new();
    let reference_rows = parse_angle_rows(
        &input.references,
        Input::References,
        ["roll α", "pitch β"],
        opts.reference_unit,
        Ids::Required,
        &mut reference_problems,
    );
    let references = first_per_pose(reference_rows, Input::References, &mut reference_problems);
    let as_log = match opts.readings_format {
        ReadingsFormat::Log => true,
        ReadingsFormat::Poses => false,
        ReadingsFormat::Auto => looks_like_log(&input.readings),
    };
    let (readings, reading_lines, log) = if as_log {
        log_rows(
            &input.readings,
            &opts.log,
            opts.reading_unit,
            Input::Readings,
            // The surveyed poses, in order (points first, then reference angles), which
            // the log's plateaus pair with (asked for only when a log is read).
            || {
                let mut seen = std::collections::HashSet::new();
                pts.poses
                    .iter()
                    .map(|p| p.pose.as_str())
                    .chain(references.iter().map(|r| r.pose.as_str()))
                    .filter(|id| seen.insert(key(id)))
                    .map(str::to_string)
                    .collect()
            },
            &mut problems,
        )
    } else {
        let reading_rows = parse_angle_rows(
            &input.readings,
            Input::Readings,
            names,
            opts.reading_unit,
            Ids::Required,
            &mut problems,
        );
        let lines = reading_rows.len();
        (aggregate(reading_rows), lines, None)
    };
    problems.append(&mut reference_problems);
    // A log that does not pair with the poses has said so once; its poses are not each
    // reported without a reading.
    let log_unpaired = log.as_ref().is_some_and(|l| !l.paired && l.samples > 0);

    let mut poses = Poses::default();
    add_points(&mut poses, &pts.poses, per_pose, &mut problems);
    for AngleRow { line, pose, values } in &references {
        let g = poses.entry(pose);
        if g.has_points {
            crate::problem::push_bounded(&mut problems,
                Problem::at_line(
                    Input::References,
                    *line,
                    message!(
                        "reference_and_reflectors",
                        "pose has reflectors too: the reflector frame is used, this reference is ignored"
                    ),
                )
                .pose(pose.clone()),
            );
        } else {
            g.reference = Some(RollPitch {
                roll_deg: values[0],
                pitch_deg: values[1],
            });
        }
    }
    for r in &readings {
        let g = poses.entry(&r.pose);
        g.reading = Some(opts.reading_kind.reading(r.mean));
        g.stats = (r.count + r.rejected > 1).then_some(ReadingStats {
            count: r.count,
            std_deg: r.std,
            se_deg: r.se,
            rejected: r.rejected,
        });
    }

    let excluded: HashMap<String, usize> = opts.excluded.iter().map(|s| (key(s), 0)).collect();
    // Points grouped by order (no reflector letters) of which most poses have no reading:
    // a survey, not calibration poses; said once, before the poses' own problems.
    if pts.grouping == crate::points::Grouping::ByOrder && !log_unpaired {
        let grouped = pts.poses.len();
        let unread = poses
            .gathered
            .iter()
            .filter(|(_, g)| g.has_points && g.reading.is_none())
            .count();
        if grouped >= 3 && unread * 2 > grouped {
            problems.insert(
                0,
                Problem::new(message!(
                    "points_look_like_survey",
                    "the {count} points' ids carry no reflector letters, so they were grouped by order into {poses} poses, and {unread} of those have no inclinometer reading: this looks like a survey, not calibration poses. Calibration poses name each reflector by its pose and letter (1a 1b 1c 1d, P2-a …), with a reading per pose",
                    count = pts.count,
                    poses = grouped,
                    unread
                ))
                .input(Input::Points),
            );
        }
    }
    let mut dataset = Dataset {
        poses: Vec::with_capacity(poses.gathered.len()),
        settings: opts.settings.clone(),
    };
    for (k, g) in poses.gathered {
        let has_reference = g.reflectors.is_some() || g.reference.is_some();
        match (g.reading, has_reference) {
            (Some(reading), true) => dataset.poses.push(PoseInput {
                excluded: excluded.contains_key(&k),
                id: g.id.into(),
                reflectors: g.reflectors,
                reference: g.reference,
                inclinometer: reading,
                reading_stats: g.stats,
                derived_reflector: g.derived,
            }),
            (None, true) if log_unpaired => {}
            (None, true) => crate::problem::push_bounded(&mut problems,
                Problem::at_pose(
                    &g.id,
                    message!("reading_missing", "no inclinometer reading for this pose"),
                )
                    .input(Input::Readings),
            ),
            (Some(_), false) if !g.has_points => crate::problem::push_bounded(&mut problems,
                Problem::at_pose(
                    &g.id,
                    message!(
                        "reference_missing",
                        "reading has no reference: no reflectors and no reference angles for this pose"
                    ),
                )
                .input(Input::Readings),
            ),
            _ => {}
        }
    }
    let preview = Preview {
        points_format: pts.format,
        points_separator: pts.separator.map(separator_name),
        points_header: pts.header,
        points_columns: pts.columns,
        points_read_as: pts.notes,
        grouping: pts.grouping,
        points_read: pts.count,
        groups: pts
            .poses
            .iter()
            .map(|p| PreviewGroup {
                pose: p.pose.clone(),
                lines: p.slots.map(|s| s.map(|(_, l)| l)),
            })
            .collect(),
        reading_lines,
        reading_poses: readings.len(),
        reading_columns: names,
        reading_unit: opts.reading_unit.label(),
        reference_unit: opts.reference_unit.label(),
        log,
    };
    (dataset, problems, preview)
}

/// The poses' reflectors from the points read, with a problem for each pose that lacks
/// some. (Without the `points` feature no points are read: the function below.)
#[cfg(feature = "points")]
fn add_points(
    poses: &mut Poses,
    points: &[PosePoints],
    per_pose: usize,
    problems: &mut Vec<Problem>,
) {
    for pp in points {
        let g = poses.entry(&pp.pose);
        g.has_points = true;
        g.reflectors = pp.reflectors();
        if g.reflectors.is_none() && per_pose == 4 {
            if let Some((r, letter)) = pp.completed() {
                g.reflectors = Some(r);
                g.derived = Some(letter);
            }
        }
        if g.reflectors.is_none() {
            let missing: Vec<String> = ['a', 'b', 'c']
                .into_iter()
                .zip(&pp.slots)
                .filter(|(_, s)| s.is_none())
                .map(|(c, _)| c.to_string())
                .collect();
            crate::problem::push_bounded(
                problems,
                Problem::at_pose(
                    &pp.pose,
                    message!(
                        "reflectors_missing",
                        "reflector(s) {missing} missing: no reference for this pose",
                        missing = missing.join(", ")
                    ),
                )
                .input(Input::Points),
            );
        } else if per_pose == 4 && pp.slots[3].is_none() {
            crate::problem::push_bounded(
                problems,
                Problem::at_pose(
                    &pp.pose,
                    message!(
                        "reflector_d_missing",
                        "reflector d missing (4 reflectors per pose chosen); a, b, c used"
                    ),
                )
                .input(Input::Points),
            );
        }
    }
}

#[cfg(not(feature = "points"))]
fn add_points(_: &mut Poses, _: &[PosePoints], _: usize, _: &mut Vec<Problem>) {}
