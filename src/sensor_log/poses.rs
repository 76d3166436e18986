//! A sensor log as the readings of a calibration: its samples ([`crate::sensor_log::parse`]),
//! its stationary plateaus ([`crate::sensor_log::plateaus`]) paired in order with the surveyed
//! poses, each plateau's samples then averaged as repeated readings are.

use crate::message;
use crate::problem::{Input, Problem};
use crate::readings::rows::{aggregate_values, Aggregated};
use crate::sensor_log::decimals::parse_log_detecting;
use crate::sensor_log::plateaus::{apply_edits, detect};
use crate::sensor_log::preview::{LogFormat, LogPreview, PlateauOut, Series, SERIES_POINTS};
use crate::sensor_log::settings::LogOptions;
use crate::text::units::AngleUnit;

fn series(t: &[f64], v: &[[f64; 2]]) -> Series {
    let n = t.len().min(v.len());
    let mut s = Series::default();
    if n <= SERIES_POINTS {
        s.t_s = t[..n].to_vec();
        s.first = v[..n].iter().map(|x| x[0]).collect();
        s.second = v[..n].iter().map(|x| x[1]).collect();
        return s;
    }
    let per = n.div_ceil(SERIES_POINTS / 2);
    for (tc, vc) in t[..n].chunks(per).zip(v[..n].chunks(per)) {
        let ends = [
            tc.first().copied().unwrap_or(0.0),
            tc.last().copied().unwrap_or(0.0),
        ];
        let range = |a: usize| {
            vc.iter()
                .map(|x| x[a])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                })
        };
        let (a, b) = (range(0), range(1));
        s.t_s.extend(ends);
        s.first.extend([a.0, a.1]);
        s.second.extend([b.0, b.1]);
    }
    s
}

/// A setting, or its default (and a problem) when it is out of its range.
fn setting(v: f64, ok: bool, default: f64, field: &str, problems: &mut Vec<Problem>) -> f64 {
    if ok {
        return v;
    }
    crate::problem::push_bounded(
        problems,
        Problem::new(message!(
            "log_setting_invalid",
            "{field} = {value} is out of range; using {default}",
            field,
            value = v,
            default
        ))
        .input(Input::Options)
        .field(field),
    );
    default
}

/// The readings of log `text`: each plateau's samples averaged under its pose's id, when
/// the plateaus pair with the poses `surveyed` gives (none otherwise); the number of samples they hold;
/// and the preview of how the log was read (`absent.rs`, without the `logs` feature, has
/// the same function: no readings, no preview and a problem saying why).
pub fn log_rows(
    text: &str,
    opts: &LogOptions,
    unit: AngleUnit,
    input: Input,
    surveyed: impl FnOnce() -> Vec<String>,
    problems: &mut Vec<Problem>,
) -> (Vec<Aggregated>, usize, Option<LogPreview>) {
    let surveyed = surveyed();
    let d = LogOptions::default();
    let decimals = match opts.frame68_decimals {
        None | Some(2 | 3) => opts.frame68_decimals,
        Some(other) => {
            // Named, then detected.
            setting(f64::from(other), false, 2.0, "frame68_decimals", problems);
            None
        }
    };
    // Each must be a finite number above 0 (the shortest plateau may be 0).
    let [spread, min_s, interval] = [
        (opts.spread_deg, d.spread_deg, "spread_deg", false),
        (
            opts.min_duration_s,
            d.min_duration_s,
            "min_duration_s",
            true,
        ),
        (opts.interval_s, d.interval_s, "interval_s", false),
    ]
    .map(|(v, default, field, zero_ok)| {
        let ok = v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0));
        setting(v, ok, default, field, problems)
    });

    let (log, decimals_used, decimals_note) =
        parse_log_detecting(text, decimals, unit, input, problems);
    let n = log.samples.len();
    let t0 = log.samples.first().and_then(|s| s.t_s).unwrap_or(0.0);
    let mut t: Vec<f64> = log
        .samples
        .iter()
        .enumerate()
        .map(|(k, s)| s.t_s.map_or(k as f64 * interval, |v| v - t0))
        .collect();
    // Times must not go back: a sample stamped before the one above it takes that time.
    // (A time that is not a number takes the one before too.)
    for k in 1..t.len() {
        if t[k].partial_cmp(&t[k - 1]) != Some(std::cmp::Ordering::Greater) && t[k] != t[k - 1] {
            t[k] = t[k - 1];
        }
    }
    if log.not_samples > 0 {
        crate::problem::push_bounded(problems,
            Problem::new(message!(
                "log_lines_skipped",
                "{count} line(s) of the log hold no reading and were skipped (the first is line {first})",
                count = log.not_samples,
                first = log.first_not_sample.unwrap_or(0)
            ))
            .input(input),
        );
    }
    let found = detect(&log.samples, &t, spread, min_s);
    let (plateaus, edit_errors) = apply_edits(found, &t, &opts.edits);
    for e in edit_errors {
        crate::problem::push_bounded(problems,
            Problem::new(message!(
                "plateau_edit_invalid",
                "plateau edit {edit} names plateau {plateau}, which cannot be changed so (there are {count}); edit skipped",
                edit = e.edit,
                plateau = e.plateau,
                count = e.count
            ))
            .input(Input::Options)
            .field("log.edits"),
        );
    }
    let paired = !plateaus.is_empty() && plateaus.len() == surveyed.len();
    if n > 0 && !paired {
        crate::problem::push_bounded(problems,
            Problem::new(message!(
                "log_count_mismatch",
                "the log has {plateaus} stationary plateau(s) and {poses} pose(s) were surveyed: merge, split or drop plateaus (or change the plateau settings) until they match; no reading is paired until then",
                plateaus = plateaus.len(),
                poses = surveyed.len()
            ))
            .input(input),
        );
    }
    let mut readings = Vec::new();
    let mut used = 0;
    let mut out = Vec::with_capacity(plateaus.len());
    for (k, &(start, end)) in plateaus.iter().enumerate() {
        let pose = paired.then(|| surveyed.get(k).cloned()).flatten();
        let samples = log.samples.get(start..end).unwrap_or_default();
        let values: Vec<[f64; 2]> = samples.iter().map(|s| s.values).collect();
        let first_line = samples.first().map_or(0, |s| s.line);
        let id = pose.clone().unwrap_or_else(|| format!("plateau {}", k + 1));
        let Some(stats) = aggregate_values(first_line, id, &values) else {
            continue;
        };
        out.push(PlateauOut {
            number: k + 1,
            start_s: t.get(start).copied().unwrap_or(0.0),
            end_s: t.get(end.saturating_sub(1)).copied().unwrap_or(0.0),
            first_line,
            last_line: samples.last().map_or(0, |s| s.line),
            count: stats.count,
            rejected: stats.rejected,
            mean_deg: stats.mean,
            std_deg: stats.std,
            se_deg: stats.se,
            pose,
        });
        if paired {
            used += values.len();
            readings.push(stats);
        }
    }
    let values: Vec<[f64; 2]> = log.samples.iter().map(|s| s.values).collect();
    let preview = LogPreview {
        format: log.format,
        samples: n,
        sent_skipped: log.sent,
        not_samples: log.not_samples,
        first_not_sample: log.first_not_sample,
        times: log.times,
        duration_s: t.last().copied().unwrap_or(0.0),
        spread_deg: spread,
        min_duration_s: min_s,
        plateaus: out,
        surveyed,
        paired,
        series: series(&t, &values),
        frame68_decimals: (log.format == Some(LogFormat::Frame68)).then_some(decimals_used),
        notes: decimals_note.into_iter().collect(),
    };
    (readings, used, Some(preview))
}
