//! The plan names the instrument term that decides it, with the numbers: each term at a
//! third of its value, the others kept, is planned again independently here.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::dataset::SurveyAccuracy;
use inclinocal::plan::{plan_of, PlanParams, PlanTarget};

fn params(random_mm: f64, distance_m: f64) -> PlanParams {
    PlanParams {
        tolerance_deg: 0.02,
        target: PlanTarget {
            width_m: 0.5,
            height_m: 0.35,
            reflectors: None,
        },
        survey: SurveyAccuracy {
            distance_m,
            distance_random_mm: Some(random_mm),
            ..Default::default()
        },
        ..Default::default()
    }
}

#[test]
fn the_plan_names_the_term_that_decides_it() {
    let plan = plan_of(&params(0.3, 30.0));
    let needed = plan.poses_needed.unwrap();
    // The random part per prism at a third (0.1 mm), planned on its own.
    let third = plan_of(&params(0.1, 30.0)).poses_needed.unwrap();
    assert!(needed >= 3 * third, "{needed} vs {third}");
    let effect = plan
        .sensitivity
        .iter()
        .find(|e| e.term == "distance_random_mm")
        .unwrap();
    assert_eq!(effect.poses_needed, Some(third));
    assert!((effect.third - 0.1).abs() < 1e-12);
    let m = plan.decided_by.as_ref().expect("a term decides this plan");
    assert_eq!(m.code, "plan_decided_by");
    assert!(
        m.message.starts_with(&format!(
            "the random part per prism decides this plan: 0.1 mm → {third} poses, 0.3 mm → {needed}"
        )),
        "{}",
        m.message
    );
    // Every other term at a third changes the number less; the station at 10 m among them
    // (head-on, roll rests on the distance differences between the prisms).
    let near = plan_of(&params(0.3, 10.0)).poses_needed.unwrap();
    let d = plan
        .sensitivity
        .iter()
        .find(|e| e.term == "distance_m")
        .unwrap();
    assert_eq!(d.poses_needed, Some(near));
    for e in &plan.sensitivity {
        assert!(e.poses_needed.unwrap_or(usize::MAX) >= third, "{e:?}");
    }
}
