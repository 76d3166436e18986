//! The texts a user gives, joined into a data set: pasted texts → a [`Dataset`](crate::dataset::Dataset) plus the problems found.
//!
//! Three texts: reflector points (`points`), inclinometer readings (`readings`) and,
//! optionally, reference angles (`references`). See the README's "Entering data".

pub mod assemble;
pub mod options;

pub use assemble::{dataset_and_preview, dataset_from_text, Preview, PreviewGroup};
pub use options::{TextInput, TextOptions};
