//! Plans whose arithmetic has no answer are refused with the setting named, before any
//! number is computed: a tolerance of 0 (which put NaN into the plot), survey values no
//! total station gives (σ 1e154 gave a 95 % of `null` / 3.9e152 and no problem), a station
//! 1e308 m away (blamed on a "degenerate layout"). Every number a refused plan returns is
//! finite or absent.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::SurveyAccuracy;
use inclinocal::plan::{plan_of, PlanParams};

fn refused(p: &PlanParams) -> (&'static str, String) {
    let out = plan_of(p);
    let mut numbers = out.clone();
    numbers.problems.clear();
    let json = serde_json::to_string(&numbers).unwrap();
    assert!(!json.contains("NaN") && !json.contains("inf"), "{json}");
    assert_eq!(out.predicted_95_deg, None, "nothing predicted");
    assert_eq!(out.poses_needed, None);
    let m = out.problems.first().expect("a problem");
    (m.code, m.message.clone())
}

#[test]
fn a_tolerance_of_zero_or_none_is_refused() {
    for tol in [0.0, -0.01, f64::NAN, f64::INFINITY, 11.0] {
        let (code, text) = refused(&PlanParams {
            tolerance_deg: tol,
            ..Default::default()
        });
        assert_eq!(code, "plan_tolerance_range", "{tol}: {text}");
    }
    // The default plan is not refused.
    assert!(plan_of(&PlanParams::default()).problems.is_empty());
}

#[test]
fn survey_values_beyond_any_instrument_are_refused_with_their_name() {
    let with = |survey: SurveyAccuracy| PlanParams {
        survey,
        ..Default::default()
    };
    let (code, text) = refused(&with(SurveyAccuracy {
        point_sigma_mm: Some(1e154),
        ..Default::default()
    }));
    assert_eq!(code, "survey_too_large");
    assert!(text.contains("point σ (mm) = 1e154"), "{text}");
    let (code, text) = refused(&with(SurveyAccuracy {
        distance_m: 1e308,
        ..Default::default()
    }));
    assert_eq!(code, "survey_too_large");
    assert!(text.contains("station distance (m)"), "{text}");
    let (code, _) = refused(&PlanParams {
        inclinometer_sigma_deg: 1e200,
        ..Default::default()
    });
    assert_eq!(code, "plan_inclinometer_range");
}
