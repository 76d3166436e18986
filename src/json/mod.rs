//! A small JSON layer for the JS boundary and the tool's files (coefficient sets, share
//! and autosave state): a parser into [`Value`], a writer, and the [`ToJson`] /
//! [`FromJson`] traits that the boundary types implement by hand in `types_in` and
//! `types_out`. Hand-written instead of serde derives: the shipped wasm is a third the
//! size (README, "Size and speed").

/// `impl ToJson` writing the listed fields under their own names, in order.
macro_rules! json_fields {
    ($t:ty { $($f:ident),* $(,)? }) => {
        impl $crate::json::ToJson for $t {
            #[cfg_attr(ship, optimize(size))]
            fn write_json(&self, w: &mut $crate::json::Writer) {
                w.object(|o| {
                    $(o.field(stringify!($f), &self.$f);)*
                });
            }
        }
    };
}
// Also used by the wasm bindings (compiled for wasm32 only).
#[cfg_attr(not(target_arch = "wasm32"), allow(unused_imports))]
pub(crate) use json_fields;

/// `impl ToJson` for a unit-only enum written as fixed strings.
macro_rules! json_names {
    ($t:ty { $($v:path => $s:literal),* $(,)? }) => {
        impl ToJson for $t {
            #[cfg_attr(ship, optimize(size))]
            fn write_json(&self, w: &mut Writer) {
                let s: &str = match self { $($v => $s,)* };
                s.write_json(w);
            }
        }
    };
}

mod files_out;
mod read;
mod tape;
mod tape_in;
pub mod types_in;
mod types_out;
mod value;
mod write;

pub use read::{from_str, one_of, FromJson, Obj};
pub use tape::Tape;
pub use tape_in::from_tape;
pub use types_in::dataset_lenient;
pub use value::{parse, Value, MAX_DEPTH};
pub use write::{number_text, to_string, to_tape, Members, ToJson, Writer};
