//! Reflector points: the texts a total station exports (tables with or without a header,
//! South CASS and raw records, Sokkia SDR33, Leica GSI) and their grouping into poses.
//!
//! The shared types are here; [`read::parse_points`] detects the format and reads it.
//! The readers are built with the `points` feature only (the page's first module has
//! `read` from `absent.rs`, which says that points need the whole module).

pub mod columns;
#[cfg(feature = "points")]
pub mod groups;
#[cfg(feature = "points")]
pub mod gsi;
#[cfg(feature = "points")]
pub mod read;
#[cfg(not(feature = "points"))]
#[path = "absent.rs"]
pub mod read;
#[cfg(feature = "points")]
pub mod records;
#[cfg(feature = "points")]
pub mod sdr33;
#[cfg(feature = "points")]
pub mod south;
#[cfg(feature = "points")]
pub mod table;

use crate::dataset::Reflectors;
use crate::message::Message;
use crate::text::table::Separator;

/// Column order of the coordinates after the point id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum ColumnOrder {
    /// Easting, northing, height.
    #[default]
    #[serde(alias = "enh")]
    ENH,
    /// Northing, easting, height (as some exporters write); mapped to E, N, H.
    #[serde(alias = "neh")]
    NEH,
}

impl ColumnOrder {
    /// Column names in file order.
    pub fn names(self) -> [&'static str; 3] {
        match self {
            ColumnOrder::ENH => ["E", "N", "H"],
            ColumnOrder::NEH => ["N", "E", "H"],
        }
    }

    /// File-order values to `[E, N, H]`.
    pub fn to_enh(self, v: [f64; 3]) -> [f64; 3] {
        match self {
            ColumnOrder::ENH => v,
            ColumnOrder::NEH => [v[1], v[0], v[2]],
        }
    }
}

/// How a header's bare `X` and `Y` are read: survey X is North in China (and much of
/// Europe's surveying), East elsewhere. Never guessed: the preview says which was used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum XyAxes {
    /// X = North, Y = East (Chinese survey convention).
    #[default]
    XNorth,
    /// X = East, Y = North.
    XEast,
}

/// Format of the points text (auto-detected: GSI words, SDR33 records, South-family
/// records, CASS rows, else a table).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum PointsFormat {
    /// GSI when the first word looks like a GSI word, else a table.
    #[default]
    Auto,
    /// `point-id E N H` rows.
    Table,
    /// Leica GSI-8 or GSI-16.
    Gsi,
    /// South CASS `.dat`: `point,code,E,N,H`, no header.
    Cass,
    /// South-family / GeoMax / NWI raw records: a point line, then `NEZ` or `ENZ`.
    South,
    /// Sokkia SDR33 `08KI` coordinate records.
    Sdr33,
}

/// Reflectors of one pose as parsed (any may be missing).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PosePoints {
    pub pose: String,
    /// a, b, c, d as `[E, N, H]` with the line each came from.
    pub slots: [Option<([f64; 3], usize)>; 4],
}

impl PosePoints {
    /// With four reflectors configured and one of a, b, c missing: all four, the missing
    /// one computed from the others and the target's rectangle (`b − a = d − c`, so
    /// `a = b + c − d`, `b = a + d − c`, `c = a + d − b`), and its letter.
    pub fn completed(&self) -> Option<(Reflectors, char)> {
        let s = self.slots.map(|s| s.map(|(p, _)| p));
        let missing: Vec<usize> = (0..4).filter(|&i| s[i].is_none()).collect();
        let [k] = missing[..] else { return None };
        let (a, b, c, d) = (s[0], s[1], s[2], s[3]);
        let comb = |p: [f64; 3], q: [f64; 3], r: [f64; 3]| [0, 1, 2].map(|i| p[i] + q[i] - r[i]);
        let (a, b, c, d) = match k {
            0 => (comb(b?, c?, d?), b?, c?, d?),
            1 => (a?, comb(a?, d?, c?), c?, d?),
            2 => (a?, b?, comb(a?, d?, b?), d?),
            _ => return None,
        };
        Some((
            Reflectors {
                a,
                b,
                c,
                d: Some(d),
            },
            ['a', 'b', 'c'][k],
        ))
    }

    /// Complete reflectors (a, b, c present), else `None`.
    pub fn reflectors(&self) -> Option<Reflectors> {
        Some(Reflectors {
            a: self.slots[0]?.0,
            b: self.slots[1]?.0,
            c: self.slots[2]?.0,
            d: self.slots[3].map(|s| s.0),
        })
    }
}

/// How the points were grouped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Grouping {
    ById,
    ByOrder,
}

/// What the points parser did, for the preview.
#[derive(Debug, Clone, PartialEq)]
pub struct PointsParse {
    pub poses: Vec<PosePoints>,
    pub grouping: Grouping,
    /// `"table"`, `"gsi8"` or `"gsi16"`.
    pub format: &'static str,
    pub separator: Option<Separator>,
    /// The header line's fields, when one was skipped.
    pub header: Option<Vec<String>>,
    /// Points read.
    pub count: usize,
    /// What each column was read as.
    pub columns: Vec<&'static str>,
    /// How the text was read, for the preview.
    pub notes: Vec<Message>,
}

#[cfg(feature = "points")]
pub(crate) struct Point<'a> {
    pub(crate) line: usize,
    /// Borrowed from a table's text; owned when read from GSI words.
    pub(crate) id: Option<std::borrow::Cow<'a, str>>,
    pub(crate) enh: [f64; 3],
}

/// How the points text is to be read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointsOptions {
    pub order: ColumnOrder,
    pub format: PointsFormat,
    pub xy: XyAxes,
    /// Reflectors per pose when grouped by order: 3 or 4 (any other value is read as 4).
    pub per_pose: usize,
}
