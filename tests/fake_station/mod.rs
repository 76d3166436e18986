//! A simulated total station for the calibration run's tests: its prisms sit on a target
//! posed by the built-in generator (grid coordinates), seen from a station at `axis`
//! whose Hz zero points `orientation_rad` east of north. It answers GeoCOM requests
//! (9027 turn, 9037 ATR fine adjust, 2008 measure, 2108 Hz/V/slope distance, 2082 the
//! grid coordinates of a station set up on the grid, with the
//! transaction id) or GSI Online's `GET/M/WI21/WI22/WI31` (GSI-16 words, gon to 1e-5,
//! metres to 0.01 mm), and can be told to answer once with a warning, once with "no
//! prism found", or not at all. The polar values are written from the geometry here
//! (Hz clockwise from the zero, V from the zenith), independently of the core's reader.
#![allow(dead_code)]

use std::collections::VecDeque;

/// A fault the next matching request meets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    /// The next 2108 reply carries 1284 (accuracy not guaranteed), values kept.
    Warning,
    /// The next ATR fine adjust (or GSI Online measurement) finds no prism.
    NoPrism,
    /// The next request gets no reply.
    Silent,
}

pub struct FakeStation {
    pub gsi_online: bool,
    pub axis: [f64; 3],
    pub orientation_rad: f64,
    /// The current pose's prisms, grid E, N, H.
    pub prisms: Vec<[f64; 3]>,
    /// The prism the telescope is on (the user aimed, or ATR found it).
    pub aimed: Option<usize>,
    pub telescope: [f64; 2],
    pub faults: VecDeque<Fault>,
    /// Requests received.
    pub requests: Vec<String>,
}

impl FakeStation {
    pub fn new(gsi_online: bool, axis: [f64; 3], orientation_rad: f64) -> Self {
        FakeStation {
            gsi_online,
            axis,
            orientation_rad,
            prisms: Vec::new(),
            aimed: None,
            telescope: [0.0, 0.0],
            faults: VecDeque::new(),
            requests: Vec::new(),
        }
    }

    /// Hz, V (radians) and slope distance of a grid point.
    pub fn polar(&self, p: [f64; 3]) -> [f64; 3] {
        let d = [
            p[0] - self.axis[0],
            p[1] - self.axis[1],
            p[2] - self.axis[2],
        ];
        let slope = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let hz = (d[0].atan2(d[1]) - self.orientation_rad).rem_euclid(std::f64::consts::TAU);
        [hz, (d[2] / slope).acos(), slope]
    }

    /// The user aims the telescope at prism `k` by hand.
    pub fn aim_by_hand(&mut self, k: usize) {
        self.aimed = Some(k);
        let [hz, v, _] = self.polar(self.prisms[k]);
        self.telescope = [hz, v];
    }

    fn fault(&mut self, f: Fault) -> bool {
        if self.faults.front() == Some(&f) {
            self.faults.pop_front();
            true
        } else {
            false
        }
    }

    /// The reply to one request line; `None` for none.
    pub fn answer(&mut self, line: &str) -> Option<String> {
        self.requests.push(line.to_string());
        if self.fault(Fault::Silent) {
            return None;
        }
        let line = line.trim();
        if self.gsi_online {
            if line != "GET/M/WI21/WI22/WI31" {
                return Some("@W127".into());
            }
            if self.fault(Fault::NoPrism) {
                return Some("@E139".into());
            }
            let k = self.aimed?;
            let [hz, v, d] = self.polar(self.prisms[k]);
            let gon = |r: f64| (r.to_degrees() / 0.9 * 1e5).round() as i64;
            return Some(format!(
                "*21.322+{:016} 22.322+{:016} 31..08+{:016}",
                gon(hz),
                gon(v),
                (d * 1e5).round() as i64
            ));
        }
        let body = line.strip_prefix("%R1Q,")?;
        let (head, params) = body.split_once(':')?;
        let mut head = head.split(',');
        let rpc: u32 = head.next()?.parse().ok()?;
        let id: u32 = head.next().and_then(|v| v.parse().ok()).unwrap_or(0);
        let params: Vec<f64> = params.split(',').filter_map(|v| v.parse().ok()).collect();
        let reply = |rc: u32, values: &str| Some(format!("%R1P,0,{id}:{rc}{values}"));
        match rpc {
            0 => reply(0, ""),
            9027 => {
                self.telescope = [*params.first()?, *params.get(1)?];
                self.aimed = None;
                reply(0, "")
            }
            9037 => {
                if self.fault(Fault::NoPrism) {
                    return reply(8710, "");
                }
                let (range_hz, range_v) = (*params.first()?, *params.get(1)?);
                // The prism nearest the telescope's direction within the search range.
                let off = |k: usize| {
                    let [hz, v, _] = self.polar(self.prisms[k]);
                    let dhz = ((hz - self.telescope[0] + 9.0 * std::f64::consts::PI)
                        .rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI)
                        .abs();
                    (dhz, (v - self.telescope[1]).abs())
                };
                let found = (0..self.prisms.len())
                    .filter(|&k| off(k).0 <= range_hz && off(k).1 <= range_v)
                    .min_by(|&i, &j| {
                        let (a, b) = (off(i), off(j));
                        a.0.hypot(a.1).total_cmp(&b.0.hypot(b.1))
                    });
                match found {
                    Some(k) => {
                        self.aim_by_hand(k);
                        reply(0, "")
                    }
                    None => reply(8710, ""),
                }
            }
            2008 => reply(0, ""),
            2108 => match self.aimed {
                None => reply(1292, ""),
                Some(k) => {
                    let [hz, v, d] = self.polar(self.prisms[k]);
                    let rc = if self.fault(Fault::Warning) { 1284 } else { 0 };
                    reply(rc, &format!(",{hz:.12},{v:.12},{d:.6}"))
                }
            },
            // The station set up on the grid: the prism's grid coordinates.
            2082 => match self.aimed {
                None => reply(1292, ""),
                Some(k) => {
                    let [e, n, h] = self.prisms[k];
                    reply(0, &format!(",{e:.6},{n:.6},{h:.6},0,0,0,0,0"))
                }
            },
            _ => reply(3081, ""),
        }
    }
}

/// The generator's texts as a user would type them: each pose's prisms (`id E N H`
/// lines, ids `1a 1b 1c 1d`, in order) and its reading (`id x y`), at the texts'
/// precision, so that the station's prisms sit where the typed data put them.
pub fn typed_poses(points_text: &str, readings_text: &str) -> Vec<(Vec<[f64; 3]>, [f64; 2])> {
    let numbers = |line: &str| -> Vec<f64> {
        line.split_whitespace()
            .skip(1)
            .filter_map(|v| v.parse().ok())
            .collect()
    };
    let rows = |text: &str| -> Vec<Vec<f64>> {
        text.lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
            .map(numbers)
            .collect()
    };
    let points = rows(points_text);
    rows(readings_text)
        .iter()
        .enumerate()
        .map(|(k, r)| {
            let prisms = points[4 * k..4 * k + 4]
                .iter()
                .map(|p| [p[0], p[1], p[2]])
                .collect();
            (prisms, [r[0], r[1]])
        })
        .collect()
}
