//! The stated 95 % of a corrected reading against simulated calibrations (the
//! generator, src/synth.rs): M2 fitted to 12 poses within ±5° (a 0.4 m × 0.3 m target,
//! 0.3 mm per coordinate, an inclinometer of 0.003°, the true σ given as the settings),
//! then 20 new readings at random over the same ±5° corrected with its coefficients. The
//! share of their errors within the stated 95 %, per angle, over 600 calibrations
//! (12,000 readings; with a calibration's readings sharing its parameters' error the
//! share's own σ is about 0.4 %): within 94–96.5 %, at random tilts and at the plan's.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::angles::RollPitch;
use inclinocal::apply::{correct, ReadingIn};
use inclinocal::dataset::{Reading, SurveyAccuracy};
use inclinocal::report::calibrate;
use inclinocal::synth::{generate, SynthParams};

fn params(seed: u64, poses: usize, tilts: Option<Vec<RollPitch>>) -> SynthParams {
    SynthParams {
        poses,
        tilt_range_deg: 5.0,
        psi_deg: 0.0,
        half_width_m: 0.2,
        half_height_m: 0.15,
        point_sigma_mm: 0.3,
        reading_sigma_deg: 0.003,
        raw_tilts: false,
        seed,
        tilts_deg: tilts,
        ..Default::default()
    }
}

/// Share of new readings' errors within the stated 95 %, roll and pitch.
fn coverage(runs: u64, tilts: Option<Vec<RollPitch>>) -> [f64; 2] {
    let mut within = [0usize; 2];
    let mut total = 0usize;
    for k in 0..runs {
        let cal = generate(&params(1000 + 2 * k, 12, tilts.clone())).unwrap();
        let mut ds = cal.dataset();
        ds.settings.tolerance_deg = Some(1.0);
        ds.settings.inclinometer_sigma_deg = Some(0.003);
        ds.settings.survey = Some(SurveyAccuracy {
            point_sigma_mm: Some(0.3),
            ..Default::default()
        });
        let report = calibrate(&ds);
        let m2 = report
            .models
            .iter()
            .find(|m| m.id.as_str() == "M2")
            .unwrap();
        let (Some(p95), Some(set)) = (m2.predicted_95_deg, m2.coefficient_set.as_ref()) else {
            continue;
        };
        let new = generate(&params(1001 + 2 * k, 20, None)).unwrap();
        let readings: Vec<ReadingIn> = new
            .poses
            .iter()
            .map(|p| ReadingIn {
                id: None,
                reading: Reading::Angles {
                    roll_deg: p.reading[0],
                    pitch_deg: p.reading[1],
                },
            })
            .collect();
        let out = correct(set, &readings);
        for (c, truth) in out.corrected.iter().zip(&new.poses) {
            let err = [
                c.roll_deg.unwrap() - truth.roll_deg,
                c.pitch_deg.unwrap() - truth.pitch_deg,
            ];
            within[0] += usize::from(err[0].abs() <= p95.roll_deg);
            within[1] += usize::from(err[1].abs() <= p95.pitch_deg);
            total += 1;
        }
    }
    assert!(total >= runs as usize * 19, "{total}");
    within.map(|w| w as f64 / total as f64)
}

#[test]
fn the_stated_95_covers_95_percent_of_new_readings_at_random_tilts() {
    let c = coverage(600, None);
    eprintln!("random tilts: {c:?}");
    for share in c {
        assert!((0.94..=0.965).contains(&share), "{c:?}");
    }
}

#[test]
fn the_stated_95_covers_95_percent_of_new_readings_at_the_plan_s_tilts() {
    let tilts = inclinocal::plan::suggested_tilts(12, RollPitch::new(5.0, 5.0));
    let c = coverage(600, Some(tilts));
    eprintln!("planned tilts: {c:?}");
    for share in c {
        assert!((0.94..=0.965).contains(&share), "{c:?}");
    }
}
