//! The planner on arbitrary plans: every number from the input bytes (NaN, infinities,
//! huge and tiny values, degenerate layouts, tilts at ±90°): a prediction or a reason,
//! never a panic, and a bounded search.
#![no_main]
use inclinocal::dataset::{FrameKind, RollPitch, SurveyAccuracy};
use inclinocal::models::ModelId;
use inclinocal::plan::{curve, poses_needed, predict, PlanInput};
use libfuzzer_sys::fuzz_target;
use nalgebra::Vector3;

#[path = "common/bytes.rs"]
mod bytes;
use bytes::Bytes;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let flags = b.u8();
    let model = [ModelId::M0, ModelId::M1, ModelId::M2, ModelId::M3, ModelId::M4][(flags % 5) as usize];
    let frame = if flags & 8 == 8 { FrameKind::FourPoint } else { FrameKind::ThreePoint };
    let n = (b.u8() % 40) as usize;
    let tilts_deg = (0..n).map(|_| RollPitch { roll_deg: b.f64(), pitch_deg: b.f64() }).collect();
    let layout_m = [0; 4].map(|_| {
        let p = b.p3();
        Vector3::new(p[0], p[1], p[2])
    });
    let survey = SurveyAccuracy {
        angle_sigma_arcsec: b.f64(),
        distance_sigma_mm: b.f64(),
        distance_ppm: b.f64(),
        distance_m: b.f64(),
        station_enh: (flags & 16 == 16).then(|| b.p3()),
        point_sigma_mm: (flags & 32 == 32).then(|| b.f64()),
        distance_random_mm: (flags & 64 == 64).then(|| b.f64()),
    };
    let plan = PlanInput {
        model,
        frame,
        tilts_deg,
        use_range_deg: RollPitch { roll_deg: b.f64(), pitch_deg: b.f64() },
        layout_m,
        survey,
        inclinometer_sigma_deg: b.f64(),
        readings_per_pose: b.u8() as usize,
        station_direction: None,
    };
    let _ = predict(&plan);
    let _ = poses_needed(&plan, b.f64(), 200);
    let _ = curve(&plan, &[0, 1, 3, 7, 50]);
});
