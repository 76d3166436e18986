//! Angle units of pasted readings, references and coefficients: chosen explicitly,
//! never guessed.
//!
//! | unit | text | example |
//! |---|---|---|
//! | `deg` | decimal degrees | `-1.4329` |
//! | `gon` | gon (400 per turn) | `-1.5921` |
//! | `dms` | `d°m′s″` (also `d°m's"`, `d m s` with `°'"`), sign in front | `-1°25′58.4″` |
//! | `ddd_mmss` | `DDD.MMSSs…` packed degrees, minutes, seconds | `-1.25584` = −1°25′58.4″ |
//! | `mrad` | milliradians | `-25.009` |
//! | `arcsec` | arc seconds | `-5158.4` |

use crate::message;
use crate::message::Message;
use crate::text::table::{parse_number, Separator};

/// The international foot, metres (exact, by the 1959 agreement): what SDR33's and GSI's
/// "feet" units are.
pub const FOOT_M: f64 = 0.3048;

/// An angle unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum AngleUnit {
    #[default]
    Deg,
    Gon,
    Dms,
    DddMmss,
    Mrad,
    Arcsec,
}

impl AngleUnit {
    /// Short label for reports.
    pub fn label(self) -> &'static str {
        match self {
            AngleUnit::Deg => "degrees",
            AngleUnit::Gon => "gon",
            AngleUnit::Dms => "d°m′s″",
            AngleUnit::DddMmss => "DDD.MMSS",
            AngleUnit::Mrad => "mrad",
            AngleUnit::Arcsec => "arcsec",
        }
    }

    /// Degrees from a value in this unit (not for the DMS text forms).
    pub fn to_deg(self, v: f64) -> f64 {
        match self {
            AngleUnit::Deg | AngleUnit::Dms | AngleUnit::DddMmss => v,
            AngleUnit::Gon => v * 0.9,
            AngleUnit::Mrad => (v / 1000.0).to_degrees(),
            AngleUnit::Arcsec => v / 3600.0,
        }
    }

    /// A value in this unit from degrees (inverse of [`AngleUnit::to_deg`]).
    pub fn from_deg(self, deg: f64) -> f64 {
        match self {
            AngleUnit::Deg | AngleUnit::Dms | AngleUnit::DddMmss => deg,
            AngleUnit::Gon => deg / 0.9,
            AngleUnit::Mrad => deg.to_radians() * 1000.0,
            AngleUnit::Arcsec => deg * 3600.0,
        }
    }
}

fn dms_parts(field: &str) -> Result<f64, Message> {
    let f = field.trim();
    let (neg, body) = match f.strip_prefix('-').or_else(|| f.strip_prefix('−')) {
        Some(rest) => (true, rest),
        None => (false, f.strip_prefix('+').unwrap_or(f)),
    };
    let mut parts = [0.0f64; 3];
    let mut count = 0;
    let mut current = String::new();
    let flush =
        |cur: &mut String, count: &mut usize, parts: &mut [f64; 3]| -> Result<(), Message> {
            if cur.is_empty() {
                return Ok(());
            }
            if *count >= 3 {
                return Err(message!(
                    "dms_too_many_parts",
                    "'{value}' has more than degrees, minutes and seconds",
                    value = f
                ));
            }
            parts[*count] = parse_number(cur, Separator::Tab).map_err(|_| {
                message!(
                    "dms_unreadable",
                    "'{value}' is not an angle in d°m′s″",
                    value = f
                )
            })?;
            *count += 1;
            cur.clear();
            Ok(())
        };
    for ch in body.chars() {
        match ch {
            '°' | '\'' | '′' | '"' | '″' | 'd' | 'm' | 's' | ' ' | ':' => {
                flush(&mut current, &mut count, &mut parts)?
            }
            _ => current.push(ch),
        }
    }
    flush(&mut current, &mut count, &mut parts)?;
    if count == 0 {
        return Err(message!(
            "dms_unreadable",
            "'{value}' is not an angle in d°m′s″",
            value = f
        ));
    }
    if parts[1] < 0.0 || parts[1] >= 60.0 || parts[2] < 0.0 || parts[2] >= 60.0 || parts[0] < 0.0 {
        return Err(message!(
            "dms_out_of_range",
            "'{value}': minutes and seconds must lie in 0–60, the sign goes in front",
            value = f
        ));
    }
    let deg = parts[0] + parts[1] / 60.0 + parts[2] / 3600.0;
    Ok(if neg { -deg } else { deg })
}

fn ddd_mmss(v: f64, field: &str) -> Result<f64, Message> {
    let a = v.abs();
    let d = a.trunc();
    let rest = (a - d) * 100.0;
    // Guard against 0.59999… from binary fractions.
    let m = (rest + 1e-9).trunc();
    let s = (rest - m) * 100.0;
    if m >= 60.0 || s >= 60.0 + 1e-6 {
        return Err(message!(
            "ddd_mmss_out_of_range",
            "'{value}' is not DDD.MMSS: minutes and seconds must be below 60",
            value = field
        ));
    }
    let deg = d + m / 60.0 + s.max(0.0) / 3600.0;
    Ok(deg.copysign(v))
}

/// For a field that `unit` cannot read but another unit would: which one to choose.
fn unit_hint(field: &str, unit: AngleUnit) -> Option<Message> {
    let f = field.trim();
    let number = |t: &str| parse_number(t, Separator::Tab).is_ok();
    if unit != AngleUnit::Dms && f.contains(['°', '′', '″', '\'', '"']) && dms_parts(f).is_ok()
    {
        return Some(message!(
            "unit_looks_dms",
            "'{value}' is not a number in the unit chosen: it reads as degrees, minutes and seconds; choose the unit d°m′s″",
            value = f
        ));
    }
    let gon = f
        .strip_suffix("gon")
        .or_else(|| f.strip_suffix('g'))
        .or_else(|| f.strip_suffix('ᵍ'))
        .map(str::trim);
    if unit != AngleUnit::Gon && gon.is_some_and(number) {
        return Some(message!(
            "unit_looks_gon",
            "'{value}' is not a number in the unit chosen: it reads as gon; choose the unit gon (and write the numbers without the suffix)",
            value = f
        ));
    }
    None
}

/// Parses one angle field in `unit` to degrees.
pub fn parse_angle(field: &str, unit: AngleUnit, sep: Separator) -> Result<f64, Message> {
    angle_in(field, unit, sep).map_err(|e| unit_hint(field, unit).unwrap_or(e))
}

fn angle_in(field: &str, unit: AngleUnit, sep: Separator) -> Result<f64, Message> {
    match unit {
        AngleUnit::Dms => {
            if let Ok(v) = parse_number(field, sep) {
                return Ok(v);
            }
            dms_parts(field)
        }
        AngleUnit::DddMmss => {
            let v = parse_number(field, sep)?;
            ddd_mmss(v, field)
        }
        other => Ok(other.to_deg(parse_number(field, sep)?)),
    }
}
