//! The JS API (wasm32 only): a thin shell that converts between JS objects and the core
//! types. Bad data comes back as `problems` inside the returned object; nothing here
//! panics or throws on user input. See the README's "JS API" for the shapes.

use crate::examples;
use crate::input::TextOptions;
use crate::problem::{Input, Problem};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// `benchCalibrate`, only in the benchmark's build (`--features bench`): not shipped.
#[cfg(feature = "bench")]
mod bench;
mod convert;
/// `geocomRequest`, `geocomReply`, `gsiOnlineRequest`, `gsiOnlineReply`: not in the page's
/// first module.
#[cfg(feature = "tools")]
mod instrument;
/// `readLog`: not in the page's first module.
#[cfg(feature = "tools")]
mod logs;
/// `plan`: not in the page's first module.
#[cfg(feature = "tools")]
mod plan;
/// `checkState`: not in the page's first module.
#[cfg(feature = "tools")]
mod state;
/// Verify, apply and the data-set-object entries: not in the page's first module either.
#[cfg(feature = "tools")]
mod tools;
/// The page's handle: the texts, the data set and the last report.
mod workbench;

#[cfg(feature = "bench")]
pub use bench::bench_calibrate;
use convert::to_js;
#[cfg(feature = "tools")]
pub use instrument::{
    connect_reply, connect_start, direction_of, geocom_reply, geocom_request, gsi_online_reply,
    gsi_online_request, pose_check, pose_lines, prism_reply, prism_start, random_part_from_repeats,
};
#[cfg(feature = "tools")]
pub use logs::read_log;
#[cfg(feature = "tools")]
pub use plan::plan;
#[cfg(feature = "tools")]
pub use state::check_state;
#[cfg(feature = "tools")]
pub use tools::{
    calibrate, calibrate_text, correct, dataset_from_text_js, simulate, verify, verify_text,
};
pub use workbench::Workbench;

/// Declarations the types derived with `tsify` refer to but cannot derive.
#[wasm_bindgen(typescript_custom_section)]
const ALIASES: &str = r#"
/** A pose's id (`Arc<str>` in the core). */
export type PoseId = string;
"#;

/// What `example` gives for a name that is not a string.
#[derive(Serialize)]
struct NotAnExample {
    problems: Vec<Problem>,
}

#[derive(Serialize)]
struct Example {
    name: &'static str,
    label: &'static str,
    points: String,
    readings: String,
    references: String,
    options: TextOptions,
}

/// `example(name)`: the embedded examples as pasteable texts; names `"paper-table2"`
/// and (in the whole module) `"synthetic"`. Unknown names give `null`; a name that is
/// not a string gives `{ problems }` saying so.
#[wasm_bindgen]
pub fn example(name: JsValue) -> Result<JsValue, JsError> {
    let Some(name) = name.as_string() else {
        return to_js(&NotAnExample {
            problems: vec![convert::not_a_string(Input::Name)],
        });
    };
    let ex = match name.as_str() {
        "paper-table2" => Example {
            name: "paper-table2",
            label: "The paper's Table 2 (reference angles and readings as printed)",
            points: String::new(),
            readings: examples::PAPER_TABLE2_READINGS.into(),
            references: examples::PAPER_TABLE2_REFERENCES.into(),
            options: TextOptions::default(),
        },
        // The generator is only in the whole module (see tools.rs).
        #[cfg(feature = "tools")]
        "synthetic" => tools::synthetic_example()?,
        _ => return Ok(JsValue::NULL),
    };
    to_js(&ex)
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
