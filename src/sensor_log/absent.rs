//! [`log_rows`] of a build without the `logs` feature (the page's first module): a log is
//! not read; one problem says that the whole module reads it.

use crate::message;
use crate::problem::{Input, Problem};
use crate::readings::rows::Aggregated;
use crate::sensor_log::preview::LogPreview;
use crate::sensor_log::settings::LogOptions;
use crate::text::units::AngleUnit;

/// No readings, no preview, and the problem `log_needs_whole_module` on `input`.
pub fn log_rows(
    _text: &str,
    _opts: &LogOptions,
    _unit: AngleUnit,
    input: Input,
    _surveyed: impl FnOnce() -> Vec<String>,
    problems: &mut Vec<Problem>,
) -> (Vec<Aggregated>, usize, Option<LogPreview>) {
    crate::problem::push_bounded(
        problems,
        Problem::new(message!(
            "log_needs_whole_module",
            "sensor logs are read by the whole module (this one reads readings per pose only)"
        ))
        .input(input),
    );
    (Vec::new(), 0, None)
}
