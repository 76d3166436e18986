//! The random part per prism measured by the run's repeated shots of pose 1's prisms:
//! the pooled scatter and its 95 % interval against values worked by hand and χ² tables,
//! the floor, the refusals, and the report and the plan saying whether they use it.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::{Settings, SurveyAccuracy};
use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::plan::{plan_of, PlanParams};
use inclinocal::quality::{random_part_from_repeats, RandomPartEstimate};
use inclinocal::report::calibrate;
use inclinocal::synth::{generate, SynthParams};

/// Three prisms shot 4 times each, 0, +0.3, −0.3, 0 mm about their mean.
fn three_prisms() -> Vec<Vec<f64>> {
    [31.2004, 31.5571, 31.0018]
        .iter()
        .map(|d| vec![*d, d + 0.0003, d - 0.0003, *d])
        .collect()
}

#[test]
fn the_pooled_scatter_and_its_interval_match_the_hand_values_and_the_chi2_table() {
    let e = random_part_from_repeats(&three_prisms()).unwrap();
    // Σ (d − d̄)² = 3 × 0.18 mm², ν = 3 × 3 = 9: s = √(0.54 / 9) = 0.24495 mm.
    assert!(
        (e.distance_random_mm - 0.06f64.sqrt()).abs() < 1e-6,
        "{e:?}"
    );
    assert_eq!((e.prisms, e.shots, e.degrees_of_freedom), (3, 12, 9));
    // χ²(9): 19.023 (0.975) and 2.700 (0.025), the tables' values: within 1 %.
    let s = 0.06f64.sqrt();
    let (low, high) = (s * (9.0f64 / 19.023).sqrt(), s * (9.0f64 / 2.700).sqrt());
    assert!((e.low_mm / low - 1.0).abs() < 0.01, "{} vs {low}", e.low_mm);
    assert!(
        (e.high_mm / high - 1.0).abs() < 0.01,
        "{} vs {high}",
        e.high_mm
    );
    // ν = 30 (10 prisms × 4 shots): 46.979 and 16.791.
    let ten: Vec<Vec<f64>> = (0..10).map(|i| three_prisms()[i % 3].clone()).collect();
    let e = random_part_from_repeats(&ten).unwrap();
    assert_eq!(e.degrees_of_freedom, 30);
    assert!((e.low_mm / (s * (30.0f64 / 46.979).sqrt()) - 1.0).abs() < 0.005);
    assert!((e.high_mm / (s * (30.0f64 / 16.791).sqrt()) - 1.0).abs() < 0.005);
}

#[test]
fn identical_shots_give_the_floor_and_too_few_or_bad_shots_are_refused() {
    let same = vec![vec![20.0; 4]; 4];
    let e = random_part_from_repeats(&same).unwrap();
    assert_eq!(
        e.distance_random_mm,
        inclinocal::quality::repeatability::FLOOR_MM
    );
    // 2 prisms × 2 shots: ν = 2.
    let few = random_part_from_repeats(&[vec![20.0, 20.0001], vec![21.0, 21.0002]]).unwrap_err();
    assert_eq!(few.code, "repeats_too_few");
    assert!(
        few.message
            .starts_with("4 shot(s) of 2 prism(s) give 2 degree(s) of freedom"),
        "{}",
        few.message
    );
    for bad in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let mut d = three_prisms();
        d[1][2] = bad;
        assert_eq!(
            random_part_from_repeats(&d).unwrap_err().code,
            "repeats_not_distances"
        );
    }
    assert_eq!(
        random_part_from_repeats(&vec![vec![1.0; 2]; 101])
            .unwrap_err()
            .code,
        "repeats_too_many"
    );
}

fn measured() -> RandomPartEstimate {
    random_part_from_repeats(&three_prisms()).unwrap()
}

fn report_with(random_mm: Option<f64>) -> inclinocal::report::Report {
    let data = generate(&SynthParams::default()).unwrap();
    let e = measured();
    let options = TextOptions {
        settings: Settings {
            survey: Some(SurveyAccuracy {
                distance_random_mm: random_mm,
                ..Default::default()
            }),
            random_part_measured: Some(e),
            ..Default::default()
        },
        ..Default::default()
    };
    let (ds, _) = dataset_from_text(&TextInput {
        points: data.points_text,
        readings: data.readings_text,
        references: String::new(),
        options,
    });
    calibrate(&ds)
}

#[test]
fn the_report_says_when_its_random_part_is_the_runs_measurement() {
    let e = measured();
    let used = report_with(Some((e.distance_random_mm * 100.0).round() / 100.0));
    let m = used.accuracy.random_part.expect("said");
    assert_eq!(m.code, "random_part_measured_used");
    assert_eq!(
        m.message,
        "the random part per prism, 0.24 mm, is the run's own measurement (12 shots of pose 1's 3 prisms; 95 %: 0.17–0.45 mm; their repeatability, the least it can be)"
    );
    let other = report_with(Some(0.3)).accuracy.random_part.expect("said");
    assert_eq!(other.code, "random_part_measured_not_used");
    assert!(
        other
            .message
            .ends_with("the setting 0.3 mm is used instead"),
        "{}",
        other.message
    );
    // Without a measurement, nothing is said.
    let data = generate(&SynthParams::default()).unwrap();
    let (ds, _) = dataset_from_text(&TextInput {
        points: data.points_text,
        readings: data.readings_text,
        references: String::new(),
        options: TextOptions::default(),
    });
    assert!(calibrate(&ds).accuracy.random_part.is_none());
}

#[test]
fn the_plan_says_when_it_plans_with_the_runs_measurement() {
    let e = measured();
    let plan = |random_mm: f64| {
        plan_of(&PlanParams {
            survey: SurveyAccuracy {
                distance_random_mm: Some(random_mm),
                ..Default::default()
            },
            random_part_measured: Some(e),
            ..Default::default()
        })
    };
    assert_eq!(
        plan(0.24).random_part.unwrap().code,
        "random_part_measured_used"
    );
    assert_eq!(
        plan(0.3).random_part.unwrap().code,
        "random_part_measured_not_used"
    );
    // The measured 0.24 mm needs fewer poses than the datasheet's 0.3 mm.
    assert!(plan(0.24).poses_needed < plan(0.3).poses_needed);
    assert!(plan_of(&PlanParams::default()).random_part.is_none());
}
