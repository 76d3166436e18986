//! A 12-pose calibration recorded through a simulated total station (GeoCOM and GSI
//! Online, `fake_station`) and the generator's inclinometer readings, measured pose by
//! pose as the page's "Calibrate live" run does (`inclinocal::instrument::run`): the
//! first pose aimed by hand, the later ones turned to the first pose's directions and
//! centred by ATR; with a warning, a "no prism found", a reply that never comes. The
//! data set it writes gives the same coefficients as the generator's data set typed in.
#![cfg(not(target_arch = "wasm32"))]

use inclinocal::input::{dataset_from_text, TextInput, TextOptions};
use inclinocal::instrument::run::{
    direction_of, pose_lines, PrismSettings, PrismStep, Protocol, Stage,
};
use inclinocal::readings::ReadingKind;
use inclinocal::report::{calibrate, Report};
use inclinocal::synth::{generate, SynthData, SynthParams};

mod fake_station;
use fake_station::{typed_poses, FakeStation, Fault};

const LETTERS: [char; 4] = ['a', 'b', 'c', 'd'];

fn generated() -> SynthData {
    generate(&SynthParams {
        poses: 12,
        tilt_range_deg: 5.0,
        centre_m: [500_000.0, 3_000_000.0, 20.0],
        ..SynthParams::default()
    })
    .unwrap()
}

fn fit(points: &str, readings: &str) -> Report {
    let input = TextInput {
        points: points.into(),
        readings: readings.into(),
        options: TextOptions {
            reflectors: 4,
            reading_kind: ReadingKind::Tilts,
            ..TextOptions::default()
        },
        ..TextInput::default()
    };
    let (ds, problems) = dataset_from_text(&input);
    assert!(problems.is_empty(), "{problems:?}");
    calibrate(&ds)
}

/// One prism measured to the end (a failure retried once, as the user presses Measure
/// again), the step's lines sent to the station; the codes said, collected. Returns the
/// point and Hz, V, slope distance.
fn measure(
    station: &mut FakeStation,
    settings: PrismSettings,
    transaction: &mut u32,
    said: &mut Vec<&'static str>,
) -> ([f64; 3], [f64; 3]) {
    for _press in 0..2 {
        let mut step = PrismStep::start(settings.clone(), *transaction);
        while let Some(line) = step.send.clone() {
            let reply = station.answer(&line);
            step = step.reply(reply.as_deref());
            said.extend(step.said.iter().map(|m| m.code));
        }
        *transaction = step.transaction;
        match step.stage {
            Stage::Done => return (step.point.unwrap(), step.polar.unwrap()),
            Stage::Failed => {
                // The page says why and leaves the prism to measure again; the prisms
                // already measured are kept. Nothing stale is ever returned.
                assert!(step.point.is_none());
            }
            other => panic!("stopped at {other:?}"),
        }
    }
    panic!("prism not measured after two presses: {said:?}");
}

/// The whole run: texts as the page would hold them, and what was said.
fn record(
    gen: &SynthData,
    gsi_online: bool,
    coordinates: bool,
) -> (String, String, Vec<&'static str>) {
    // 25 m behind the target along its azimuth (30°: the station looks down the tunnel
    // at the prisms), the Hz zero 37.5° east of north, the axis 1.5 m above the centre.
    let mut station = FakeStation::new(
        gsi_online,
        [500_000.0 - 12.5, 3_000_000.0 - 21.650_635, 21.5],
        37.5f64.to_radians(),
    );
    station.faults = if gsi_online {
        [Fault::NoPrism, Fault::Silent].into()
    } else {
        [Fault::Warning, Fault::NoPrism, Fault::Silent].into()
    };
    let protocol = if gsi_online {
        Protocol::GsiOnline
    } else {
        Protocol::Geocom
    };
    let (mut points, mut readings, mut said) = (String::new(), String::new(), Vec::new());
    let mut directions: Vec<[f64; 2]> = Vec::new();
    let mut transaction = 0;
    for (n, (prisms_typed, reading)) in typed_poses(&gen.points_text, &gen.readings_text)
        .into_iter()
        .enumerate()
    {
        station.prisms = prisms_typed;
        let mut prisms = Vec::new();
        for (k, letter) in LETTERS.iter().enumerate() {
            // The first pose (and every pose over GSI Online, which cannot turn): the
            // user aims; later GeoCOM poses turn to pose 1's direction and use ATR.
            let motorised = !gsi_online && n > 0;
            if !motorised {
                station.aim_by_hand(k);
            }
            let settings = PrismSettings {
                protocol,
                aim_rad: motorised.then(|| directions[k]),
                atr: motorised,
                coordinates,
                max_attempts: 3,
                terminator: "\r\n".into(),
            };
            let (point, polar) = measure(&mut station, settings, &mut transaction, &mut said);
            if n == 0 {
                // The direction to turn to in the later poses: the instrument's own Hz
                // and V, which in the instrument's frame is the point's direction.
                if !coordinates {
                    let d = direction_of(point).unwrap();
                    assert!((d[0] - polar[0]).abs() < 1e-9 && (d[1] - polar[1]).abs() < 1e-9);
                }
                directions.push([polar[0], polar[1]]);
            }
            prisms.push((*letter, point));
        }
        // The inclinometer, still during the pose: five samples of the pose's reading.
        let samples = vec![reading; 5];
        let (p, r) = pose_lines(&(n + 1).to_string(), &prisms, &samples);
        points += &p;
        readings += &r;
    }
    (points, readings, said)
}

/// Every number of the two reports' model parameters agrees within `tol`.
fn same_coefficients(a: &Report, b: &Report, tol: f64) {
    fn walk(a: &serde_json::Value, b: &serde_json::Value, tol: f64, path: &str) {
        use serde_json::Value::*;
        match (a, b) {
            (Number(x), Number(y)) => {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                // ψ is read from how the two angles couple over the ±5° tilts: an
                // error in the angles reaches it amplified by about 1 / 0.087.
                let tol = if path.contains("psi") {
                    tol * 10.0
                } else {
                    tol
                };
                assert!((x - y).abs() <= tol, "{path}: {x} vs {y}");
            }
            (Object(x), Object(y)) => {
                for (k, v) in x {
                    walk(v, &y[k], tol, &format!("{path}.{k}"));
                }
            }
            (Array(x), Array(y)) => {
                assert_eq!(x.len(), y.len(), "{path}");
                for (k, (v, w)) in x.iter().zip(y).enumerate() {
                    walk(v, w, tol, &format!("{path}[{k}]"));
                }
            }
            _ => assert_eq!(a, b, "{path}"),
        }
    }
    assert_eq!(a.models.len(), b.models.len());
    let mut compared = 0;
    for (x, y) in a.models.iter().zip(&b.models) {
        assert_eq!(x.parameters.is_some(), y.parameters.is_some(), "{:?}", x.id);
        if let (Some(p), Some(q)) = (&x.parameters, &y.parameters) {
            let (p, q) = (
                serde_json::to_value(p).unwrap(),
                serde_json::to_value(q).unwrap(),
            );
            walk(&p, &q, tol, &format!("{:?}", x.id));
            compared += 1;
        }
    }
    assert!(compared >= 4, "{compared} models compared");
}

#[test]
fn geocom_run_gives_the_generators_coefficients() {
    let gen = generated();
    let typed = fit(&gen.points_text, &gen.readings_text);
    let (points, readings, said) = record(&gen, false, false);
    assert_eq!(points.lines().count(), 48);
    // The warning was said and its values kept; no prism found, then found; the silent
    // request retried.
    for code in ["geocom_return", "run_no_reply"] {
        assert!(said.contains(&code), "{said:?}");
    }
    let run = fit(&points, &readings);
    assert_eq!(run.poses.len(), 12);
    // The station's prisms sit at the typed coordinates; it writes 1e-12 rad and 1 µm,
    // and the run's texts keep 1 µm: under 1 µm over the 0.4 m target is 2.5e-6 rad
    // (1.4e-4°) per pose, and every coefficient agrees within 2e-4 (ψ within 2e-3).
    same_coefficients(&typed, &run, 2e-4);
    // And the angles themselves, pose by pose.
    for (g, r) in typed.poses.iter().zip(&run.poses) {
        let (g, r) = (g.reference.as_ref().unwrap(), r.reference.as_ref().unwrap());
        assert!((g.roll_deg - r.roll_deg).abs() < 2e-4, "{g:?} {r:?}");
        assert!((g.pitch_deg - r.pitch_deg).abs() < 2e-4, "{g:?} {r:?}");
    }
}

#[test]
fn gsi_online_run_gives_the_generators_coefficients() {
    let gen = generated();
    let typed = fit(&gen.points_text, &gen.readings_text);
    let (points, readings, said) = record(&gen, true, false);
    // The fake station answers "@E139" (no prism): said with its meaning.
    assert!(said.contains(&"gsi_online_code_meaning"), "{said:?}");
    let run = fit(&points, &readings);
    // GSI-16 words: 1e-5 gon (4 µm at 25 m) and 0.01 mm: within 1e-3 (ψ 1e-2).
    same_coefficients(&typed, &run, 1e-3);
}

#[test]
fn geocom_coordinates_give_the_typed_grid_points() {
    // A station set up on the grid (2082): the run's points are the typed points (to the
    // 1 µm the run writes), azimuths included.
    let gen = generated();
    let (points, readings, _) = record(&gen, false, true);
    let typed = fit(&gen.points_text, &gen.readings_text);
    let run = fit(&points, &readings);
    same_coefficients(&typed, &run, 1e-5);
    for (g, r) in typed.poses.iter().zip(&run.poses) {
        let (g, r) = (g.reference.as_ref().unwrap(), r.reference.as_ref().unwrap());
        assert!(
            (g.azimuth_deg.unwrap() - r.azimuth_deg.unwrap()).abs() < 1e-4,
            "{g:?} {r:?}"
        );
    }
}

#[test]
fn a_pose_that_does_not_fit_the_target_is_seen_at_once() {
    use inclinocal::quality::rigid::{check_against, pair_distances};
    let gen = generated();
    let four =
        |p: &[[f64; 3]]| -> [Option<[f64; 3]>; 4] { std::array::from_fn(|k| p.get(k).copied()) };
    let earlier: Vec<[f64; 6]> = gen.poses[..3]
        .iter()
        .map(|p| pair_distances(&four(&p.points)))
        .collect();
    let good = check_against(&earlier, &pair_distances(&four(&gen.poses[3].points)), 2.0).unwrap();
    assert!(good.ok, "{good:?}");
    // Prism c sighted on the neighbouring prism's edge: 5 mm off.
    let mut bad = gen.poses[3].points.clone();
    bad[2][0] += 0.005;
    let bad = check_against(&earlier, &pair_distances(&four(&bad)), 2.0).unwrap();
    assert!(!bad.ok && bad.suspect == Some('c'), "{bad:?}");
    // Nothing to compare with before a first pose of three reflectors.
    assert!(check_against(&[], &pair_distances(&four(&gen.poses[0].points)), 2.0).is_none());
}
