//! Golden reports: every number and message the engine gives for a corpus of data sets,
//! compared against the reports committed in `tests/golden/`.
//!
//! Each golden file holds its inputs (the texts and options a user would paste, the
//! coefficient set for verify and apply) and the output of that call, in the JS API's
//! shapes (`calibrateText`/`verifyText`: `{ problems, preview, report }`; `correct`:
//! `{ model, corrected, problems }`). The files were written by the build before the JS
//! boundary moved to serde (commit d4d18fa), so they pin the engine's answers across
//! that change.
//!
//! Tolerance: numbers must agree within 1e-12 relative (with an absolute floor of
//! 1e-15 for values that are zero up to rounding); strings exactly. The test also
//! counts the numbers that are not bit-identical and prints them, so a change of
//! operation order shows. `INCLINOCAL_GOLDEN=write cargo test --test golden` rewrites
//! the files from the current build (only on purpose: say why in the commit).
#![cfg(not(target_arch = "wasm32"))]

mod golden_cases;

use golden_cases::{cases, Case, Mode};
use serde_json::{json, Value};
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// Relative tolerance of every number.
const REL_TOL: f64 = 1e-12;
/// Absolute floor, for values that are zero up to rounding.
const ABS_FLOOR: f64 = 1e-15;

#[derive(Default)]
struct Diff {
    errors: Vec<String>,
    not_bitwise: Vec<String>,
    numbers: usize,
}

fn compare(path: &str, want: &Value, got: &Value, d: &mut Diff) {
    match (want, got) {
        (Value::Number(a), Value::Number(b)) => {
            d.numbers += 1;
            let (a, b) = (
                a.as_f64().unwrap_or(f64::NAN),
                b.as_f64().unwrap_or(f64::NAN),
            );
            if a.to_bits() != b.to_bits() {
                let ok = (a - b).abs() <= REL_TOL * a.abs().max(b.abs()) + ABS_FLOOR;
                let line = format!("{path}: {a:e} → {b:e}");
                if ok {
                    d.not_bitwise.push(line);
                } else {
                    d.errors.push(line);
                }
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            for (k, va) in a {
                match b.get(k) {
                    Some(vb) => compare(&format!("{path}.{k}"), va, vb, d),
                    None => d.errors.push(format!("{path}.{k}: missing")),
                }
            }
            for k in b.keys().filter(|k| !a.contains_key(*k)) {
                d.errors.push(format!("{path}.{k}: not in the golden file"));
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                d.errors
                    .push(format!("{path}: length {} → {}", a.len(), b.len()));
            }
            for (i, (va, vb)) in a.iter().zip(b).enumerate() {
                compare(&format!("{path}[{i}]"), va, vb, d);
            }
        }
        (a, b) if a == b => {}
        (a, b) => d.errors.push(format!("{path}: {a} → {b}")),
    }
}

/// The golden file's content for a case, computed by this build.
fn run(case: &Case, inputs: Option<&Value>) -> Value {
    let mut file = json!({
        "name": case.name,
        "about": case.about,
        "mode": match case.mode { Mode::Fit => "fit", Mode::Verify => "verify", Mode::Apply => "apply" },
        "input": {
            "points": case.input.points,
            "readings": case.input.readings,
            "references": case.input.references,
            "options": case.options,
        },
    });
    // The golden file's inputs when there is one: it is the source of the texts (a
    // generator change must not change what is compared).
    if let Some(i) = inputs {
        file["input"] = i.clone();
    }
    let output = golden_cases::output(case, &file["input"].clone());
    if let Some(c) = &case.coefficients {
        file["coefficients"] = c.clone();
    }
    if let Some(a) = &case.apply {
        file["apply"] = a.clone();
    }
    file["output"] = output;
    file
}

#[test]
fn corpus_is_large_enough_and_named_once() {
    let all = cases();
    assert!(all.len() >= 30, "{} cases", all.len());
    let mut names: Vec<&str> = all.iter().map(|c| c.name.as_str()).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), all.len(), "case names must be unique");
}

#[test]
fn reports_match_the_golden_files() {
    let write = std::env::var("INCLINOCAL_GOLDEN").as_deref() == Ok("write");
    let mut failures = Vec::new();
    let (mut numbers, mut not_bitwise) = (0, 0);
    for case in cases() {
        let path = dir().join(format!("{}.json", case.name));
        if write {
            let got = run(&case, None);
            std::fs::create_dir_all(dir()).unwrap();
            let text = serde_json::to_string_pretty(&got).unwrap();
            std::fs::write(&path, text + "\n").unwrap();
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (write it with INCLINOCAL_GOLDEN=write)",
                path.display()
            )
        });
        let want: Value = serde_json::from_str(&text).unwrap();
        let got = run(&case, Some(&want["input"]));
        let mut d = Diff::default();
        compare(&case.name, &want["output"], &got["output"], &mut d);
        numbers += d.numbers;
        not_bitwise += d.not_bitwise.len();
        for l in d.not_bitwise.iter().take(5) {
            println!("within tolerance, not bit-identical: {l}");
        }
        failures.extend(d.errors);
    }
    println!("{numbers} numbers compared, {not_bitwise} not bit-identical (all within {REL_TOL:e} relative)");
    assert!(
        failures.is_empty(),
        "{} differences:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_comparison_catches_a_changed_number_and_a_changed_message() {
    let want = json!({"a": [1.0, {"m": "pose 2: no reading"}], "b": 0.5});
    let mut d = Diff::default();
    compare(
        "t",
        &want,
        &json!({"a": [1.0, {"m": "pose 2: no reading"}], "b": 0.5}),
        &mut d,
    );
    assert!(d.errors.is_empty() && d.not_bitwise.is_empty());
    let mut d = Diff::default();
    compare(
        "t",
        &want,
        &json!({"a": [1.0 + 1e-9, {"m": "pose 2: no readings"}], "b": 0.5}),
        &mut d,
    );
    assert_eq!(d.errors.len(), 2, "{:?}", d.errors);
    let mut d = Diff::default();
    compare(
        "t",
        &want,
        &json!({"a": [1.0 + 2e-16, {"m": "pose 2: no reading"}]}),
        &mut d,
    );
    assert_eq!(d.not_bitwise.len(), 1);
    assert_eq!(d.errors, vec!["t.b: missing".to_string()]);
}
