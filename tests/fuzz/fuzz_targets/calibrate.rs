//! calibrate and verify on arbitrary data sets: every number comes from the input bytes
//! (NaN, infinities, huge and tiny values, coincident points all reachable).
#![no_main]
use inclinocal::files::coefficient_set::CoefficientSet;
use inclinocal::dataset::{
    Dataset, FrameKind, PoseInput, Reading, RollPitch, Reflectors, Settings, SurveyAccuracy,
};
use inclinocal::models::Coefficients;
use libfuzzer_sys::fuzz_target;

#[path = "common/bytes.rs"]
mod bytes;
use bytes::Bytes;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let n = (b.u8() % 12) as usize;
    let mut poses = Vec::new();
    for i in 0..n {
        let flags = b.u8();
        let reflectors = (flags & 1 == 1).then(|| Reflectors {
            a: b.p3(),
            b: b.p3(),
            c: b.p3(),
            d: (flags & 2 == 2).then(|| b.p3()),
        });
        let reference = (flags & 4 == 4).then(|| RollPitch {
            roll_deg: b.f64(),
            pitch_deg: b.f64(),
        });
        let inclinometer = if flags & 8 == 8 {
            Reading::Tilts {
                tilt_x_deg: b.f64(),
                tilt_y_deg: b.f64(),
            }
        } else {
            Reading::Angles {
                roll_deg: b.f64(),
                pitch_deg: b.f64(),
            }
        };
        poses.push(PoseInput {
            id: if flags & 16 == 16 {
                "dup".into()
            } else {
                i.to_string().into()
            },
            reflectors,
            reference,
            inclinometer,
            excluded: flags & 32 == 32,
            reading_stats: None,
            derived_reflector: None,
        });
    }
    let s = b.u8();
    let settings = Settings {
        tolerance_deg: (s & 1 == 1).then(|| b.f64()),
        frame: Some(if s & 2 == 2 {
            FrameKind::FourPoint
        } else {
            FrameKind::ThreePoint
        }),
        survey: (s & 4 == 4).then(|| SurveyAccuracy {
            angle_sigma_arcsec: b.f64(),
            distance_sigma_mm: b.f64(),
            distance_ppm: b.f64(),
            distance_m: b.f64(),
            station_enh: (s & 8 == 8).then(|| b.p3()),
            point_sigma_mm: (s & 16 == 16).then(|| b.f64()),
            distance_random_mm: (b.u8() & 1 == 1).then(|| b.f64()),
        }),
        inclinometer_sigma_deg: (s & 32 == 32).then(|| b.f64()),
        reference_sigma_deg: (s & 64 == 64).then(|| b.f64()),
        rigid_tolerance_mm: (s & 128 == 128).then(|| b.f64()),
        sensor_reversed_confirmed: Some(b.u8() & 1 == 1),
        // A measured random part per prism, any numbers (the report says whether it is used).
        random_part_measured: (b.u8() & 1 == 1).then(|| inclinocal::dataset::RandomPartEstimate {
            distance_random_mm: b.f64(),
            low_mm: b.f64(),
            high_mm: b.f64(),
            prisms: usize::from(b.u8()),
            shots: usize::from(b.u8()),
            degrees_of_freedom: usize::from(b.u8()),
        }),
    };
    let ds = Dataset { poses, settings };
    let report = inclinocal::report::calibrate(&ds);
    let set = CoefficientSet::from_coefficients(&Coefficients::M4 {
        delta_alpha_rad: b.f64(),
        delta_beta_rad: b.f64(),
        psi_rad: b.f64(),
    });
    let _ = inclinocal::report::verify(&ds, &set);
    for m in &report.models {
        if let Some(set) = &m.coefficient_set {
            let _ = inclinocal::report::verify(&ds, set);
        }
    }
});
