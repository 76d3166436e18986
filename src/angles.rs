//! The crate's one roll–pitch pair.

/// Roll α and pitch β, degrees, or one statistic of each (an RMS, a largest |value|, a
/// 1σ, a 95 % bound): a reference attitude without azimuth, a reading as angles, a
/// corrected reading, a residual. In JSON `{ "roll_deg": …, "pitch_deg": … }` wherever it
/// appears (report, data set, coefficient file).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct RollPitch {
    /// α, or the statistic of α, degrees.
    pub roll_deg: f64,
    /// β, or the statistic of β, degrees.
    pub pitch_deg: f64,
}

impl RollPitch {
    pub const fn new(roll_deg: f64, pitch_deg: f64) -> Self {
        RollPitch {
            roll_deg,
            pitch_deg,
        }
    }

    /// `f` applied to both angles.
    pub fn map(self, f: impl Fn(f64) -> f64) -> Self {
        RollPitch::new(f(self.roll_deg), f(self.pitch_deg))
    }

    /// The larger of the two.
    pub fn max(self) -> f64 {
        self.roll_deg.max(self.pitch_deg)
    }
}
