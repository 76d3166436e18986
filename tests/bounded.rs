//! Bounded cost: a text of hundreds of thousands of bad lines gives a bounded list of
//! problems (the first ones in full, then one summary per kind with its count).

use inclinocal::input::{dataset_and_preview, TextInput};
use inclinocal::problem::{LISTED, MORE_LIKE_THIS};

fn count_of(p: &inclinocal::problem::Problem) -> usize {
    p.params
        .iter()
        .find(|(k, _)| *k == "count")
        .unwrap()
        .1
        .parse()
        .unwrap()
}

#[test]
fn repeated_lines_are_summarised_with_their_count() {
    // 200,000 lines of one repeated reflector: 199,999 "given twice", listed 100 then
    // summarised.
    let points: String = (0..200_000).map(|_| "P1a 1 2 3\n").collect();
    let (_, problems, _) = dataset_and_preview(&TextInput {
        points,
        ..TextInput::default()
    });
    assert!(problems.len() <= LISTED + 3, "{} problems", problems.len());
    let repeated = problems
        .iter()
        .filter(|p| p.code == "reflector_repeated")
        .count();
    let summary = problems
        .iter()
        .find(|p| p.code == MORE_LIKE_THIS && p.params[0].1 == "reflector_repeated")
        .expect("a summary");
    assert_eq!(repeated + count_of(summary), 199_999);
    assert!(
        summary.message.starts_with("… and 199"),
        "{}",
        summary.message
    );
}

#[test]
fn bad_lines_are_summarised_per_kind() {
    // 100,000 lines of "x" and a few of another kind after them: one summary per kind.
    let mut readings: String = (0..100_000).map(|_| "x\n").collect();
    readings.push_str("1 a b\n2 c d\n");
    let (_, problems, _) = dataset_and_preview(&TextInput {
        readings,
        ..TextInput::default()
    });
    assert!(problems.len() <= LISTED + 3);
    let summaries: Vec<_> = problems
        .iter()
        .filter(|p| p.code == MORE_LIKE_THIS)
        .collect();
    assert!(summaries.len() >= 2, "{summaries:?}");
    let total: usize = summaries.iter().map(|p| count_of(p)).sum();
    assert_eq!(total + (problems.len() - summaries.len()), 100_000 + 4);
}
