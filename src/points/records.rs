//! A coordinate record read from an instrument family's own format (South-family raw
//! files: `south.rs`; Sokkia SDR33: `sdr33.rs`), its order said by the file.

/// A point read from records.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordPoint {
    pub line: usize,
    pub id: String,
    pub enh: [f64; 3],
}
