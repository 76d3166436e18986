//! Poses found in a continuous log: the stationary plateaus, edited by the user, paired
//! in order with the surveyed poses.
//!
//! A plateau is a run of samples whose spread (max − min) stays within `spread_deg` on
//! both axes for at least `min_duration_s`. The log is scanned once, left to right, with
//! running minima and maxima (monotone queues: O(n)): the window grows while it stays
//! within the spread; when a sample would break it, the window is a plateau if it lasted
//! long enough (the next one starts at that sample), else its start moves on until the
//! window fits again. Samples while the target moves belong to no plateau.

use crate::sensor_log::parse::Sample;
use crate::sensor_log::settings::{EditOp, PlateauEdit};
use std::collections::VecDeque;

/// Running minimum (or maximum, with `sign` −1) of a sliding window.
struct Extreme {
    queue: VecDeque<(usize, f64)>,
    sign: f64,
}

impl Extreme {
    fn new(sign: f64) -> Self {
        Extreme {
            queue: VecDeque::new(),
            sign,
        }
    }

    fn push(&mut self, k: usize, v: f64) {
        let v = v * self.sign;
        while self.queue.back().is_some_and(|&(_, b)| b >= v) {
            self.queue.pop_back();
        }
        self.queue.push_back((k, v));
    }

    /// Drops what lies before `start`.
    fn trim(&mut self, start: usize) {
        while self.queue.front().is_some_and(|&(k, _)| k < start) {
            self.queue.pop_front();
        }
    }

    fn value(&self) -> f64 {
        self.queue.front().map_or(0.0, |&(_, v)| v * self.sign)
    }

    fn clear(&mut self) {
        self.queue.clear();
    }
}

/// The plateaus of `samples` at times `t_s` (same length, non-decreasing): half-open
/// sample ranges `start..end`.
pub fn detect(
    samples: &[Sample],
    t_s: &[f64],
    spread_deg: f64,
    min_duration_s: f64,
) -> Vec<(usize, usize)> {
    let n = samples.len().min(t_s.len());
    let mut out = Vec::new();
    let mut lo = [Extreme::new(1.0), Extreme::new(1.0)];
    let mut hi = [Extreme::new(-1.0), Extreme::new(-1.0)];
    let spread = |lo: &[Extreme; 2], hi: &[Extreme; 2]| {
        (0..2)
            .map(|a| hi[a].value() - lo[a].value())
            .fold(0.0, f64::max)
    };
    let lasted =
        |start: usize, end: usize| end > start && t_s[end - 1] - t_s[start] >= min_duration_s;
    let mut start = 0;
    for (r, s) in samples.iter().enumerate().take(n) {
        // A sample that is not a number ends the window and belongs to none.
        if !s.values.iter().all(|v| v.is_finite()) {
            if lasted(start, r) {
                out.push((start, r));
            }
            for q in lo.iter_mut().chain(hi.iter_mut()) {
                q.clear();
            }
            start = r + 1;
            continue;
        }
        for a in 0..2 {
            lo[a].push(r, s.values[a]);
            hi[a].push(r, s.values[a]);
        }
        if spread(&lo, &hi) <= spread_deg {
            continue;
        }
        if lasted(start, r) {
            out.push((start, r));
            for q in lo.iter_mut().chain(hi.iter_mut()) {
                q.clear();
            }
            start = r;
            for a in 0..2 {
                lo[a].push(r, s.values[a]);
                hi[a].push(r, s.values[a]);
            }
            continue;
        }
        while start < r && spread(&lo, &hi) > spread_deg {
            start += 1;
            for q in lo.iter_mut().chain(hi.iter_mut()) {
                q.trim(start);
            }
        }
    }
    if start < n && lasted(start, n) {
        out.push((start, n));
    }
    out
}

/// Why an edit could not be made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EditError {
    /// 1-based index of the edit in the list.
    pub edit: usize,
    pub plateau: usize,
    /// Plateaus there were when it came.
    pub count: usize,
}

/// `plateaus` after `edits` (see [`PlateauEdit`]); an edit naming a plateau that is not
/// there is skipped and returned.
pub fn apply_edits(
    mut plateaus: Vec<(usize, usize)>,
    t_s: &[f64],
    edits: &[PlateauEdit],
) -> (Vec<(usize, usize)>, Vec<EditError>) {
    let mut errors = Vec::new();
    for (k, e) in edits.iter().enumerate() {
        let plateau = e.plateau;
        let i = plateau.wrapping_sub(1);
        let needed = if e.op == EditOp::Merge {
            i.saturating_add(1)
        } else {
            i
        };
        if plateau == 0 || needed >= plateaus.len() {
            errors.push(EditError {
                edit: k + 1,
                plateau,
                count: plateaus.len(),
            });
            continue;
        }
        match e.op {
            EditOp::Merge => {
                let next = plateaus.remove(i + 1);
                plateaus[i].1 = next.1;
            }
            EditOp::Drop => {
                plateaus.remove(i);
            }
            EditOp::Split => {
                let (start, end) = plateaus[i];
                let time = |k: usize| t_s.get(k).copied().unwrap_or(0.0);
                let cut_t = e
                    .at_s
                    .unwrap_or_else(|| (time(start) + time(end - 1)) / 2.0);
                let cut = (start..end).find(|&k| time(k) >= cut_t).unwrap_or(end);
                if cut <= start || cut >= end {
                    errors.push(EditError {
                        edit: k + 1,
                        plateau,
                        count: plateaus.len(),
                    });
                    continue;
                }
                plateaus[i] = (start, cut);
                plateaus.insert(i + 1, (cut, end));
            }
        }
    }
    (plateaus, errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn log(values: &[[f64; 2]]) -> (Vec<Sample>, Vec<f64>) {
        let s = values
            .iter()
            .enumerate()
            .map(|(k, v)| Sample {
                line: k + 1,
                t_s: None,
                values: *v,
            })
            .collect();
        (s, (0..values.len()).map(|k| k as f64 * 0.1).collect())
    }

    /// `n` samples at `v`, then a move of `m` samples to the next.
    fn steps(levels: &[[f64; 2]], n: usize, m: usize) -> Vec<[f64; 2]> {
        let mut out = Vec::new();
        for (k, l) in levels.iter().enumerate() {
            out.extend(std::iter::repeat_n(*l, n));
            if let Some(next) = levels.get(k + 1) {
                for j in 1..=m {
                    let f = j as f64 / (m + 1) as f64;
                    out.push([l[0] + f * (next[0] - l[0]), l[1] + f * (next[1] - l[1])]);
                }
            }
        }
        out
    }

    #[test]
    fn three_holds_give_three_plateaus_without_the_moves() {
        let (s, t) = log(&steps(&[[0.0, 0.0], [5.0, -3.0], [-4.0, 2.0]], 40, 10));
        assert_eq!(
            detect(&s, &t, 0.05, 3.0),
            vec![(0, 40), (50, 90), (100, 140)]
        );
        // Too short a hold is no plateau.
        assert_eq!(detect(&s, &t, 0.05, 4.0), vec![]);
    }

    #[test]
    fn noise_within_the_spread_is_one_plateau_and_a_bump_splits_it() {
        let mut v: Vec<[f64; 2]> = (0..100).map(|k| [0.01 * ((k % 3) as f64), 0.0]).collect();
        let (s, t) = log(&v);
        assert_eq!(detect(&s, &t, 0.05, 3.0), vec![(0, 100)]);
        v[50] = [0.3, 0.0];
        let (s, t) = log(&v);
        let found = detect(&s, &t, 0.05, 3.0);
        assert_eq!(found, vec![(0, 50), (51, 100)]);
        let (merged, e) = apply_edits(found, &t, &[PlateauEdit::merge(1)]);
        assert_eq!((merged, e), (vec![(0, 100)], vec![]));
    }

    #[test]
    fn edits_split_drop_and_refuse_what_is_not_there() {
        let t: Vec<f64> = (0..100).map(|k| k as f64 * 0.1).collect();
        let (p, e) = apply_edits(
            vec![(0, 40), (50, 90)],
            &t,
            &[
                PlateauEdit::split(1, Some(2.0)),
                PlateauEdit::drop(3),
                PlateauEdit::merge(2),
                PlateauEdit::split(1, None),
            ],
        );
        assert_eq!(p, vec![(0, 10), (10, 20), (20, 40)]);
        assert_eq!(
            e,
            vec![EditError {
                edit: 3,
                plateau: 2,
                count: 2
            }]
        );
    }

    #[test]
    fn a_nan_sample_belongs_to_no_plateau() {
        let mut v = vec![[1.0, 1.0]; 80];
        v[40] = [f64::NAN, 1.0];
        let (s, t) = log(&v);
        assert_eq!(detect(&s, &t, 0.05, 3.0), vec![(0, 40), (41, 80)]);
    }
}
