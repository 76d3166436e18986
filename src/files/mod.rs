//! Files the tool writes and reads back: the coefficient set (a fitted model with its
//! context) and the page state carried by a link or the autosave.

pub mod coefficient_set;
pub mod share;
