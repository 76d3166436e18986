//! A fit the target cannot have never passes: N and E swapped (a reflection), readings of
//! the wrong kind (a quarter turn, a scale near 0), a sensor turned round; the refits that
//! name the setting; and one accuracy statement that the verdict and the settings share.

mod independent;
use inclinocal::input::{dataset_and_preview, TextInput};
use inclinocal::models::Parameters;
use inclinocal::points::ColumnOrder;
use inclinocal::readings::ReadingKind;
use inclinocal::report::{calibrate, ModelReport, Report};
use inclinocal::synth::{generate, SynthParams};

/// A 12-pose calibration on a local grid (E, N a few metres: no grid-magnitude hint),
/// precise enough that the right reading passes 0.02° with M3 and M4.
fn precise_local() -> SynthParams {
    SynthParams {
        centre_m: [3.0, 4.0, 1.0],
        point_sigma_mm: 0.01,
        reading_sigma_deg: 0.001,
        ..SynthParams::default()
    }
}

fn report(p: &SynthParams, columns: ColumnOrder, kind: ReadingKind, confirmed: bool) -> Report {
    report_surveyed(p, columns, kind, confirmed, None)
}

/// The paper's TS12 (2″, 1 mm + 1.5 ppm at 12 m) with all of its stated distance σ taken
/// as random per point: ~0.2° of roll per pose, far more than these data show.
fn pessimistic_survey() -> inclinocal::dataset::SurveyAccuracy {
    inclinocal::dataset::SurveyAccuracy {
        angle_sigma_arcsec: 2.0,
        distance_m: 12.0,
        distance_random_mm: None,
        ..Default::default()
    }
}

fn report_surveyed(
    p: &SynthParams,
    columns: ColumnOrder,
    kind: ReadingKind,
    confirmed: bool,
    survey: Option<inclinocal::dataset::SurveyAccuracy>,
) -> Report {
    let d = generate(p).unwrap();
    let mut input = TextInput {
        points: d.points_text,
        readings: d.readings_text,
        ..TextInput::default()
    };
    input.options.columns = columns;
    input.options.reading_kind = kind;
    input.options.settings.sensor_reversed_confirmed = Some(confirmed);
    input.options.settings.survey = survey;
    let (ds, problems, _) = dataset_and_preview(&input);
    assert!(problems.is_empty(), "{problems:?}");
    calibrate(&ds)
}

fn model<'a>(r: &'a Report, id: &str) -> &'a ModelReport {
    r.models.iter().find(|m| m.id.as_str() == id).unwrap()
}

fn within(m: &ModelReport) -> bool {
    m.verdict
        .as_ref()
        .is_some_and(|v| v.code == "verdict_within")
}

fn codes(r: &Report) -> Vec<&str> {
    r.problems.iter().map(|p| p.code).collect()
}

#[test]
fn the_right_reading_passes_with_m3_and_m4() {
    let r = report(
        &precise_local(),
        ColumnOrder::ENH,
        ReadingKind::Tilts,
        false,
    );
    assert!(
        within(model(&r, "M3")) && within(model(&r, "M4")),
        "{:?}",
        model(&r, "M4").verdict
    );
    assert!(r.models.iter().all(|m| m.implausible.is_none()));
    assert!(!codes(&r)
        .iter()
        .any(|c| c.starts_with("implausible") || c.starts_with("refit")));
}

#[test]
fn north_and_east_swapped_never_pass_and_the_refit_names_the_setting() {
    let r = report(
        &precise_local(),
        ColumnOrder::NEH,
        ReadingKind::Tilts,
        false,
    );
    let m3 = model(&r, "M3");
    let Some(Parameters::M3(p)) = &m3.parameters else {
        panic!()
    };
    let det = p.K[0][0] * p.K[1][1] - p.K[0][1] * p.K[1][0];
    // The reflection fits as well as the truth: without the rule M3 would pass.
    assert!(det < -0.9, "det K = {det}");
    let rms = m3.rms_deg.unwrap();
    assert!(rms.roll_deg < 0.01 && rms.pitch_deg < 0.01, "{rms:?}");
    assert_eq!(
        m3.implausible.as_ref().unwrap().code,
        "implausible_mirrored"
    );
    assert_eq!(m3.verdict.as_ref().unwrap().code, "verdict_implausible");
    assert!(!m3.pass && m3.cautions.is_empty());
    let m2 = model(&r, "M2");
    assert_eq!(
        m2.implausible.as_ref().unwrap().code,
        "implausible_mirrored"
    );
    // No model is suggested for misread data (not even a valid M0 with 10° residuals).
    assert_eq!(r.recommended, None);
    assert_eq!(
        r.recommendation.as_ref().map(|m| m.code),
        Some("recommend_none_misread")
    );
    let refit = r
        .problems
        .iter()
        .find(|p| p.code == "refit_north_east")
        .expect("refit said");
    assert!(
        refit.message.contains("Coordinate columns"),
        "{}",
        refit.message
    );
    // The coefficient set of a mirrored model is not a pass either.
    assert_eq!(
        m3.coefficient_set
            .as_ref()
            .and_then(|s| s.fit.as_ref())
            .and_then(|f| f.pass),
        Some(false)
    );
}

#[test]
fn a_confirmed_reversed_sensor_may_reflect_but_not_turn_a_quarter() {
    let r = report(&precise_local(), ColumnOrder::NEH, ReadingKind::Tilts, true);
    assert!(model(&r, "M3").implausible.is_none());
    assert!(within(model(&r, "M3")));
    let r = report(
        &precise_local(),
        ColumnOrder::ENH,
        ReadingKind::Angles,
        true,
    );
    assert_eq!(
        model(&r, "M4").implausible.as_ref().map(|m| m.code),
        Some("implausible_quarter_turn")
    );
}

#[test]
fn raw_tilts_read_as_angles_are_a_quarter_turn_and_the_refit_says_so() {
    let r = report(
        &precise_local(),
        ColumnOrder::ENH,
        ReadingKind::Angles,
        false,
    );
    let m4 = model(&r, "M4");
    let Some(Parameters::M4(p)) = &m4.parameters else {
        panic!()
    };
    assert!((p.psi_deg.abs() - 90.0).abs() < 5.0, "ψ = {}", p.psi_deg);
    assert_eq!(
        m4.implausible.as_ref().unwrap().code,
        "implausible_quarter_turn"
    );
    assert_eq!(
        model(&r, "M3").implausible.as_ref().unwrap().code,
        "implausible_quarter_turn"
    );
    assert!(r.models.iter().all(|m| !within(m)));
    let refit = r
        .problems
        .iter()
        .find(|p| p.code == "refit_as_tilts")
        .expect("refit said");
    assert!(refit.message.contains("Readings are"), "{}", refit.message);
    // The numbers of the refit are the right reading's.
    let right = report(
        &precise_local(),
        ColumnOrder::ENH,
        ReadingKind::Tilts,
        false,
    );
    let best = right
        .models
        .iter()
        .filter_map(|m| m.rms_deg)
        .map(|r| r.roll_deg.hypot(r.pitch_deg))
        .fold(f64::INFINITY, f64::min);
    assert!(best < 0.01);
    let said = refit
        .params
        .iter()
        .find(|(k, _)| *k == "roll_deg")
        .unwrap()
        .1
        .clone();
    assert!(said.parse::<f64>().unwrap() < 0.01, "{said}");
}

#[test]
fn a_sensor_turned_round_is_a_half_turn_unless_confirmed() {
    let p = SynthParams {
        psi_deg: 180.0,
        ..precise_local()
    };
    let r = report(&p, ColumnOrder::ENH, ReadingKind::Tilts, false);
    assert_eq!(
        model(&r, "M4").implausible.as_ref().map(|m| m.code),
        Some("implausible_half_turn")
    );
    let r = report(&p, ColumnOrder::ENH, ReadingKind::Tilts, true);
    assert!(model(&r, "M4").implausible.is_none());
    assert!(within(model(&r, "M4")));
}

#[test]
fn an_undetermined_scale_is_not_called_a_misreading() {
    // All poses at one attitude: k cannot be determined, so its value near 0 says nothing
    // about the settings (the degrees-of-freedom rules judge such data).
    let p = SynthParams {
        tilt_range_deg: 0.01,
        ..SynthParams::default()
    };
    let r = report(&p, ColumnOrder::ENH, ReadingKind::Tilts, false);
    assert!(r.models.iter().all(|m| m.implausible.is_none()));
}

#[test]
fn one_accuracy_statement_the_data_override_pessimistic_settings() {
    // Pessimistic survey settings predict ~0.2° per pose; the data are far better: the
    // report says the data show the tolerance, not "not measurable" beside a pass.
    let r = report_surveyed(
        &precise_local(),
        ColumnOrder::ENH,
        ReadingKind::Tilts,
        false,
        Some(pessimistic_survey()),
    );
    assert!(r.accuracy.expected_sigma_deg.roll_deg > 0.1);
    assert_eq!(r.accuracy.message.code, "accuracy_shown_by_data");
    assert!(r.accuracy.measurable);
    let m4 = model(&r, "M4");
    assert_eq!(m4.noise_check.as_ref().unwrap().code, "noise_pessimistic");
    // When neither can show it, "not measurable" says what would.
    let noisy = SynthParams {
        point_sigma_mm: 0.5,
        ..precise_local()
    };
    let r = report_surveyed(
        &noisy,
        ColumnOrder::ENH,
        ReadingKind::Tilts,
        false,
        Some(pessimistic_survey()),
    );
    assert!(!r.accuracy.measurable);
    assert_eq!(r.accuracy.message.code, "accuracy_not_measurable");
    assert!(r.accuracy.message.message.contains("closer station"));
}

#[test]
fn a_well_determined_scale_near_zero_never_passes() {
    // Angle references and readings whose roll moves 0.3 (then 3) times as much as the
    // reference: M2 fits it exactly (k₁ = 3.33, then 0.33), and it must not pass.
    for gain in [0.3, 3.0] {
        scale_case(gain);
    }
}

fn scale_case(gain: f64) {
    let mut refs = String::new();
    let mut reads = String::new();
    for i in 0..10 {
        let (a, b) = (i as f64 - 4.5, 0.5 * i as f64 - 2.0);
        refs += &format!("{i} {a} {b}\n");
        reads += &format!("{i} {} {}\n", gain * a + 0.1, b - 0.2);
    }
    let input = TextInput {
        readings: reads,
        references: refs,
        ..TextInput::default()
    };
    let r = calibrate(&dataset_and_preview(&input).0);
    let m2 = model(&r, "M2");
    assert!(m2.rms_deg.unwrap().roll_deg < 1e-9, "{:?}", m2.parameters);
    assert_eq!(
        m2.implausible.as_ref().map(|m| m.code),
        Some("implausible_scale"),
        "{:?} {:?}",
        m2.parameters,
        r.problems
    );
    assert!(!m2.pass && !within(m2));
    assert!(r
        .problems
        .iter()
        .any(|p| p.code == "implausible_scale" && p.message.contains("Readings are")));
}

#[test]
fn more_poses_are_named_when_the_scatter_allows_it() {
    // A tolerance just under the best valid model's 95 % with 6 poses, above 1.96·s and
    // above the inclinometer's floor: more poses would show it, and the number is the
    // verdict's formula solved for n.
    let p = SynthParams {
        poses: 6,
        point_sigma_mm: 0.02,
        reading_sigma_deg: 0.002,
        ..precise_local()
    };
    let d = generate(&p).unwrap();
    let mut input = TextInput {
        points: d.points_text,
        readings: d.readings_text,
        ..TextInput::default()
    };
    input.options.reading_kind = ReadingKind::Tilts;
    input.options.settings.inclinometer_sigma_deg = Some(0.0005);
    let r = calibrate(&dataset_and_preview(&input).0);
    let (best, worst95) = r
        .models
        .iter()
        .filter(|m| m.implausible.is_none() && m.insufficient.is_none())
        .filter_map(|m| Some((m, m.predicted_95_deg?)))
        .map(|(m, p)| (m, p.roll_deg.max(p.pitch_deg)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let tol = worst95 * 0.97;
    input.options.settings.tolerance_deg = Some(tol);
    let r = calibrate(&dataset_and_preview(&input).0);
    assert_eq!(
        r.accuracy.message.code, "accuracy_needs_poses",
        "{}",
        r.accuracy.message.message
    );
    let said: f64 = r
        .accuracy
        .message
        .params
        .iter()
        .find(|(k, _)| *k == "poses")
        .unwrap()
        .1
        .parse()
        .unwrap();
    // Independently: s per angle = RMS·√(n/(n − p)), all of it counted (the settings'
    // σ are far from it), so a corrected reading's variance is s² plus the parameters'
    // part c/N: c = s²·p for the per-angle models, and for M4 (ψ shared)
    // n·(w[a][0]·s_roll² + w[a][1]·s_pitch²) with the leverage weights of its readings
    // (tests/independent); N ≥ c / ((tol/1.96)² − s²) on both angles.
    let (n, pp) = (6.0, best.parameter_count as f64 / 2.0);
    let rms = best.rms_deg.unwrap();
    let s = [rms.roll_deg, rms.pitch_deg].map(|v| v * (n / (n - pp)).sqrt());
    // The parameters' part over the calibrated range (tests/independent: the box the
    // readings span widened by half a step, 9 × 9 points), and Student's factor
    // k = t95(n − p)/1.96 on what the residuals estimate: N ≥ c / (((tol/1.96)² − σ_incl²)
    // /k² − (s² − σ_incl²)).
    let readings = independent::used_readings(&r);
    let points = independent::range_points(&readings);
    let c = match best.id.as_str() {
        "M4" => {
            let w = independent::weights_over(&readings, &points);
            [0, 1].map(|a| n * (w[a][0] * s[0] * s[0] + w[a][1] * s[1] * s[1]))
        }
        "M2" => [0, 1].map(|a| {
            let pick = |x: &(f64, f64)| if a == 0 { x.0 } else { x.1 };
            let xs: Vec<f64> = readings.iter().map(pick).collect();
            let at: Vec<f64> = points.iter().map(pick).collect();
            n * independent::line_leverage_over(&xs, &at) * s[a] * s[a]
        }),
        // An offset per angle: 1/n everywhere.
        _ => s.map(|v| v * v),
    };
    let incl2 = 0.0005f64.powi(2);
    let k2 = (inclinocal::stats::t95(n - pp) / 1.96).powi(2);
    let want = [0, 1]
        .map(|a| c[a] / (((tol / 1.96).powi(2) - incl2) / k2 - (s[a] * s[a] - incl2)))
        .into_iter()
        .fold(pp + 1.0, f64::max)
        .ceil();
    assert_eq!(said, want, "{}", best.id.as_str());
    // As you go: the same model's verdict line names the poses still missing (the same
    // count) and where to put them, spread over the tilts covered so far.
    let best_now = r.models.iter().find(|m| m.id == best.id).unwrap();
    let more = best_now.more_poses.as_ref().unwrap();
    assert_eq!(
        more.message.code, "more_poses_needed",
        "{}",
        more.message.message
    );
    assert_eq!(more.count, Some(want as usize - 6));
    assert_eq!(more.tilts_deg.len(), want as usize - 6);
    let cover = r
        .poses
        .iter()
        .filter_map(|p| p.reference.as_ref())
        .map(|a| a.roll_deg.abs())
        .fold(0.5, f64::max);
    assert!(more
        .tilts_deg
        .iter()
        .all(|t| t.roll_deg.abs() <= cover + 1e-12));
    // With the tolerance as wide as the 95 % itself, it is shown: no more are needed.
    input.options.settings.tolerance_deg = Some(worst95 * 1.01);
    let r = calibrate(&dataset_and_preview(&input).0);
    let m = r.models.iter().find(|m| m.id == best.id).unwrap();
    let more = m.more_poses.as_ref().unwrap();
    assert_eq!(
        (more.message.code, more.count),
        ("more_poses_shown", Some(0))
    );
    assert!(said > 6.0);
}
