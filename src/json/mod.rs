//! A small JSON layer for the JS boundary and the tool's files (coefficient sets, share
//! and autosave state): a parser into [`Value`], a writer, and the [`ToJson`] /
//! [`FromJson`] traits that the boundary types implement by hand in `types_in` and
//! `types_out`. Hand-written instead of serde derives: the shipped wasm is a third the
//! size (README, "Size and speed").

mod read;
pub mod types_in;
mod types_out;
mod value;
mod write;

pub use read::{from_str, one_of, FromJson, Obj};
pub use types_in::dataset_lenient;
pub use value::{parse, Value, MAX_DEPTH};
pub use write::{number_text, to_string, to_tape, Members, Tape, ToJson, Writer};
