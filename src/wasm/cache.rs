//! The parse cache of `calibrateText` / `verifyText`.

use crate::dataset::{Dataset, Settings};
use crate::input::{dataset_and_preview, Preview, TextInput};
use crate::problem::Problem;

/// The last texts parsed and what came of them. Re-parsing is skipped when only the
/// settings changed (tolerance, accuracies, frame: they are not used by the parser), as
/// when a user edits a setting of a large data set.
struct LastParse {
    key: TextInput,
    dataset: Dataset,
    problems: Vec<Problem>,
    preview: Preview,
}

thread_local! {
    static LAST_PARSE: std::cell::RefCell<Option<LastParse>> = const { std::cell::RefCell::new(None) };
}

/// `dataset_and_preview` with a one-entry cache keyed on everything but the settings.
pub(super) fn parsed_text(text: TextInput) -> (Dataset, Vec<Problem>, Preview) {
    let settings = text.options.settings.clone();
    let mut key = text;
    key.options.settings = Settings::default();
    LAST_PARSE.with(|cell| {
        let mut last = cell.borrow_mut();
        let hit = last.as_ref().filter(|l| l.key == key);
        let l = match hit {
            Some(l) => l,
            None => {
                let (dataset, problems, preview) = dataset_and_preview(&key);
                last.insert(LastParse {
                    key,
                    dataset,
                    problems,
                    preview,
                })
            }
        };
        let mut dataset = l.dataset.clone();
        dataset.settings = settings;
        (dataset, l.problems.clone(), l.preview.clone())
    })
}
