//! A documented generator of synthetic calibration data (the paper's §2.1 made
//! concrete): a target placed at known attitudes, reflectors measured with survey noise,
//! and an inclinometer with a known mounting error and noise.
//!
//! For each pose the target attitude (α, β, γ) is drawn uniformly: α, β in
//! ±`tilt_range_deg`, γ = `azimuth_deg` ± 5°. The reflectors sit at
//! `a = (−w, 0, −h)`, `b = (w, 0, −h)`, `c = (−w, 0, h)`, `d = (w, 0, h)` in the target
//! frame and at `p = Rᵀ·p_s + centre` in the engineering frame, plus Gaussian noise of
//! `point_sigma_mm` per coordinate. The sensor sees `u_q = Q·u_s` with
//! `Q = Ry(δβ)·Rx(δα)·Rz(ψ)`, reads `θ = asin(u_q)·(1 + scale)` per axis, plus Gaussian
//! noise `reading_sigma_deg`. Same seed, same data, on every platform (SplitMix64 and
//! Box–Muller, no platform maths beyond IEEE sin/cos/asin/ln/sqrt).

use crate::format::fixed;
use crate::geometry::{matrix_from_attitude, rot_x, rot_y, rot_z, up_from_roll_pitch, Attitude};
use crate::inclinometer::angles_from_tilts;
use crate::message;
use crate::message::Message;
use nalgebra::Vector3;

/// Generator settings.
/// Every member is optional in JSON (defaults as [`SynthParams::default`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct SynthParams {
    /// Number of poses, 1–200 000.
    pub poses: usize,
    /// Half-range of α and β, degrees, 0–60.
    pub tilt_range_deg: f64,
    /// Mounting error δα (about target X), degrees.
    pub delta_alpha_deg: f64,
    /// Mounting error δβ (about target Y), degrees.
    pub delta_beta_deg: f64,
    /// Heading mounting error ψ (about the vertical), degrees.
    pub psi_deg: f64,
    /// Scale error of both sensor axes (0.01 = +1 %).
    pub scale: f64,
    /// 3 or 4 reflectors.
    pub reflectors: u8,
    /// Half-width w and half-height h of the reflector rectangle, metres.
    pub half_width_m: f64,
    pub half_height_m: f64,
    /// Standard deviation of each reflector coordinate, millimetres.
    pub point_sigma_mm: f64,
    /// Standard deviation of each raw tilt, degrees.
    pub reading_sigma_deg: f64,
    /// Mean azimuth γ of the target, degrees.
    pub azimuth_deg: f64,
    /// Target centre [E, N, H], metres.
    pub centre_m: [f64; 3],
    /// Write readings as raw tilts (θx, θy) instead of angles (α′, β′).
    pub raw_tilts: bool,
    /// Seed of the random generator.
    pub seed: u64,
    /// The poses' true tilts (roll α, pitch β), degrees, each within ±60°, instead of
    /// random ones within `tilt_range_deg` (`poses` is then their number): a plan's
    /// tilts, say.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tilts_deg: Option<Vec<crate::angles::RollPitch>>,
}

impl Default for SynthParams {
    fn default() -> Self {
        SynthParams {
            poses: 12,
            tilt_range_deg: 10.0,
            delta_alpha_deg: -0.4,
            delta_beta_deg: 0.6,
            psi_deg: 2.0,
            scale: 0.0,
            reflectors: 4,
            half_width_m: 0.2,
            half_height_m: 0.2,
            point_sigma_mm: 0.05,
            reading_sigma_deg: 0.003,
            azimuth_deg: 30.0,
            centre_m: [500_000.0, 3_000_000.0, 20.0],
            raw_tilts: true,
            seed: 1,
            tilts_deg: None,
        }
    }
}

/// One generated pose, with its true values.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct SynthPose {
    pub id: String,
    /// True attitude, degrees.
    pub roll_deg: f64,
    pub pitch_deg: f64,
    pub azimuth_deg: f64,
    /// Measured reflectors a, b, c, (d), `[E, N, H]` metres.
    pub points: Vec<[f64; 3]>,
    /// Readings as written: (θx, θy) or (α′, β′), degrees.
    pub reading: [f64; 2],
}

/// Generated data, also as pasteable texts.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct SynthData {
    pub poses: Vec<SynthPose>,
    /// `id E N H` lines, tab separated, ids `1a 1b 1c (1d)`.
    pub points_text: String,
    /// `id v1 v2` lines.
    pub readings_text: String,
    pub params: SynthParams,
}

/// SplitMix64 with Box–Muller normals.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal.
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Generates a data set; `Err` names a setting out of range.
pub fn generate(p: &SynthParams) -> Result<SynthData, Message> {
    let poses = p.tilts_deg.as_ref().map_or(p.poses, Vec::len);
    if poses == 0 || poses > 200_000 {
        return Err(message!(
            "synth_poses",
            "poses must be between 1 and 200000"
        ));
    }
    if !(0.0..=60.0).contains(&p.tilt_range_deg) {
        return Err(message!(
            "synth_tilt_range",
            "tilt range must be between 0° and 60°"
        ));
    }
    if p.reflectors != 3 && p.reflectors != 4 {
        return Err(message!("synth_reflectors", "reflectors must be 3 or 4"));
    }
    let all = [
        p.delta_alpha_deg,
        p.delta_beta_deg,
        p.psi_deg,
        p.scale,
        p.half_width_m,
        p.half_height_m,
        p.point_sigma_mm,
        p.reading_sigma_deg,
        p.azimuth_deg,
        p.centre_m[0],
        p.centre_m[1],
        p.centre_m[2],
    ];
    if all.iter().any(|v| !v.is_finite()) {
        return Err(message!(
            "synth_not_finite",
            "every setting must be a finite number"
        ));
    }
    if p.half_width_m <= 0.0 || p.half_height_m <= 0.0 {
        return Err(message!(
            "synth_size",
            "reflector half-width and half-height must be positive"
        ));
    }
    if p.point_sigma_mm < 0.0 || p.reading_sigma_deg < 0.0 {
        return Err(message!("synth_noise", "noise must not be negative"));
    }
    if p.tilts_deg.as_ref().is_some_and(|t| {
        t.iter()
            .any(|x| !(x.roll_deg.abs() <= 60.0 && x.pitch_deg.abs() <= 60.0))
    }) {
        return Err(message!(
            "synth_tilts",
            "each given tilt must be a number of degrees within ±60°"
        ));
    }
    let mut rng = Rng::new(p.seed);
    let q = rot_y(p.delta_beta_deg.to_radians())
        * rot_x(p.delta_alpha_deg.to_radians())
        * rot_z(p.psi_deg.to_radians());
    let (w, h) = (p.half_width_m, p.half_height_m);
    let layout = [
        Vector3::new(-w, 0.0, -h),
        Vector3::new(w, 0.0, -h),
        Vector3::new(-w, 0.0, h),
        Vector3::new(w, 0.0, h),
    ];
    let centre = Vector3::new(p.centre_m[0], p.centre_m[1], p.centre_m[2]);
    let letters = ['a', 'b', 'c', 'd'];
    let mut out = SynthData {
        poses: Vec::with_capacity(poses),
        points_text: String::new(),
        readings_text: String::new(),
        params: p.clone(),
    };
    out.points_text
        .push_str("# synthetic data (inclinocal generator): id E N H, metres\n");
    out.readings_text.push_str(if p.raw_tilts {
        "# synthetic data: pose θx θy, degrees (raw tilts)\n"
    } else {
        "# synthetic data: pose α′ β′, degrees\n"
    });
    for i in 0..poses {
        let range = p.tilt_range_deg.to_radians();
        let (roll_rad, pitch_rad) = (
            (2.0 * rng.uniform() - 1.0) * range,
            (2.0 * rng.uniform() - 1.0) * range,
        );
        let (roll_rad, pitch_rad) = match p.tilts_deg.as_ref().and_then(|t| t.get(i)) {
            Some(t) => (t.roll_deg.to_radians(), t.pitch_deg.to_radians()),
            None => (roll_rad, pitch_rad),
        };
        let att = Attitude {
            roll_rad,
            pitch_rad,
            azimuth_rad: (p.azimuth_deg + (2.0 * rng.uniform() - 1.0) * 5.0).to_radians(),
        };
        let r = matrix_from_attitude(&att);
        let id = (i + 1).to_string();
        let mut points = Vec::with_capacity(4);
        for (k, ps) in layout.iter().take(p.reflectors as usize).enumerate() {
            let mut pn = r.transpose() * ps + centre;
            for v in pn.iter_mut() {
                *v += rng.normal() * p.point_sigma_mm / 1000.0;
            }
            out.points_text.push_str(&format!(
                "{id}{}\t{}\t{}\t{}\n",
                letters[k],
                fixed(pn.x, 5),
                fixed(pn.y, 5),
                fixed(pn.z, 5)
            ));
            points.push([pn.x, pn.y, pn.z]);
        }
        let u_q = q * up_from_roll_pitch(att.roll_rad, att.pitch_rad);
        let mut tilts = [0.0f64; 2];
        for (k, t) in tilts.iter_mut().enumerate() {
            *t = u_q[k].clamp(-1.0, 1.0).asin() * (1.0 + p.scale)
                + rng.normal() * p.reading_sigma_deg.to_radians();
        }
        let reading = if p.raw_tilts {
            [tilts[0].to_degrees(), tilts[1].to_degrees()]
        } else {
            let (a, b) = angles_from_tilts(tilts[0], tilts[1]).map_err(|e| e.message())?;
            [a.to_degrees(), b.to_degrees()]
        };
        out.readings_text.push_str(&format!(
            "{id}\t{}\t{}\n",
            fixed(reading[0], 6),
            fixed(reading[1], 6)
        ));
        out.poses.push(SynthPose {
            id,
            roll_deg: att.roll_rad.to_degrees(),
            pitch_deg: att.pitch_rad.to_degrees(),
            azimuth_deg: att.azimuth_rad.to_degrees(),
            points,
            reading,
        });
    }
    Ok(out)
}

impl SynthData {
    /// The generated poses as a data set at full precision (the texts round to 0.01 mm
    /// and 1e-6°): reflectors and readings as generated (raw tilts or angles).
    pub fn dataset(&self) -> crate::dataset::Dataset {
        use crate::dataset::{Dataset, PoseInput, Reflectors};
        use crate::readings::ReadingKind;
        Dataset {
            poses: self
                .poses
                .iter()
                .map(|p| PoseInput {
                    id: p.id.as_str().into(),
                    reflectors: match p.points.as_slice() {
                        [a, b, c, rest @ ..] => Some(Reflectors {
                            a: *a,
                            b: *b,
                            c: *c,
                            d: rest.first().copied(),
                        }),
                        _ => None,
                    },
                    reference: None,
                    inclinometer: if self.params.raw_tilts {
                        ReadingKind::Tilts
                    } else {
                        ReadingKind::Angles
                    }
                    .reading(p.reading),
                    excluded: false,
                    reading_stats: None,
                    derived_reflector: None,
                })
                .collect(),
            ..Dataset::default()
        }
    }
}
