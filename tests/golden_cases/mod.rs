//! The golden corpus: the data sets of `tests/golden/`, and how this build computes
//! each one's output (the only part that knows the engine's API).

use inclinocal::examples::{PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES};
use inclinocal::input::TextInput;
use inclinocal::synth::{generate, SynthParams};
use serde_json::{json, Value};

pub enum Mode {
    Fit,
    Verify,
    Apply,
}

pub struct Case {
    pub name: String,
    pub about: String,
    pub mode: Mode,
    pub input: TextInput,
    /// The options object as the JS API takes it.
    pub options: Value,
    /// The coefficient-set file (verify, apply).
    pub coefficients: Option<Value>,
    /// `{ text, options }` of `correct` (apply).
    pub apply: Option<Value>,
}

fn case(
    name: &str,
    about: &str,
    points: &str,
    readings: &str,
    references: &str,
    options: Value,
) -> Case {
    Case {
        name: name.into(),
        about: about.into(),
        mode: Mode::Fit,
        input: TextInput {
            points: points.into(),
            readings: readings.into(),
            references: references.into(),
            ..TextInput::default()
        },
        options,
        coefficients: None,
        apply: None,
    }
}

fn synth(name: &str, about: &str, p: SynthParams, options: Value) -> Case {
    let d = generate(&p).expect("generator settings in range");
    let mut options = options;
    if p.raw_tilts {
        options["reading_kind"] = json!("tilts");
    }
    case(name, about, &d.points_text, &d.readings_text, "", options)
}

/// Adds `delta` to column `col` (1 or 2) of the reading lines of pose `id`.
fn bump(readings: &str, id: &str, col: usize, delta: f64) -> String {
    readings
        .lines()
        .map(|l| {
            let mut f: Vec<String> = l.split('\t').map(String::from).collect();
            if f.first().map(String::as_str) == Some(id) && f.len() > col {
                let v: f64 = f[col].parse().unwrap();
                f[col] = format!("{:.6}", v + delta);
            }
            f.join("\t") + "\n"
        })
        .collect()
}

/// The reading lines without those of the listed point or pose ids.
fn without(text: &str, ids: &[&str]) -> String {
    text.lines()
        .filter(|l| !ids.contains(&l.split('\t').next().unwrap_or("")))
        .map(|l| format!("{l}\n"))
        .collect()
}

/// Each reading line three times, the copies ±0.002° on both columns; pose 4's third
/// copy off by 0.5° (an outlier for the repeated-sample rule).
fn repeated(readings: &str) -> String {
    let mut out = String::new();
    for l in readings.lines() {
        let f: Vec<&str> = l.split('\t').collect();
        if l.starts_with('#') || f.len() < 3 {
            out.push_str(l);
            out.push('\n');
            continue;
        }
        let (a, b): (f64, f64) = (f[1].parse().unwrap(), f[2].parse().unwrap());
        out.push_str(&format!("{l}\n"));
        out.push_str(&format!("{}\t{:.4}\t{:.4}\n", f[0], a + 0.002, b - 0.002));
        let extra = if f[0] == "4" { 0.5 } else { -0.002 };
        out.push_str(&format!("{}\t{:.4}\t{:.4}\n", f[0], a + extra, b + 0.002));
    }
    out
}

const M2_TABLE2: &str = r#"{"format":"inclinocal-coefficients","version":1,"model":"M2","angle_unit":"deg",
 "parameters":{"k1":0.99956,"b1":0.6832,"k2":1.00286,"b2":-1.2310},"tolerance_deg":0.02}"#;
const M4_SET: &str = r#"{"format":"inclinocal-coefficients","version":1,"model":"M4","angle_unit":"deg",
 "parameters":{"delta_alpha":-0.4,"delta_beta":0.6,"psi":2.0}}"#;
const M0_SET: &str = r#"{"format":"inclinocal-coefficients","version":1,"model":"M0",
 "parameters":{"b1":0.68,"b2":-1.23}}"#;
const BAD_SET: &str =
    r#"{"format":"inclinocal-coefficients","version":1,"model":"M9","parameters":{}}"#;

fn verify(name: &str, about: &str, base: Case, set: &str) -> Case {
    Case {
        name: name.into(),
        about: about.into(),
        mode: Mode::Verify,
        coefficients: Some(serde_json::from_str(set).unwrap()),
        ..base
    }
}

fn apply(name: &str, about: &str, set: &str, text: &str, options: Value) -> Case {
    Case {
        mode: Mode::Apply,
        coefficients: Some(serde_json::from_str(set).unwrap()),
        apply: Some(json!({ "text": text, "options": options })),
        ..case(name, about, "", "", "", json!({}))
    }
}

pub fn cases() -> Vec<Case> {
    let t2 = || {
        case(
            "",
            "",
            "",
            PAPER_TABLE2_READINGS,
            PAPER_TABLE2_REFERENCES,
            json!({}),
        )
    };
    let d = SynthParams::default();
    let gen = generate(&d).unwrap();
    let gen3 = generate(&SynthParams {
        reflectors: 3,
        ..d.clone()
    })
    .unwrap();
    let angles = SynthParams {
        raw_tilts: false,
        ..d.clone()
    };
    let gen_angles = generate(&angles).unwrap();
    let tilts = json!({"reading_kind": "tilts"});
    let collinear = "1a\t0\t0\t0\n1b\t1\t0\t0\n1c\t2\t0\t0\n";
    let mut v = vec![
        case("table2", "The paper's Table 2, defaults", "", PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES, json!({})),
        case("table2-tolerance-0.01", "Table 2 against a 0.01° tolerance", "", PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES, json!({"tolerance_deg": 0.01})),
        case("table2-excluded", "Table 2 with poses 6 and 10 excluded", "", PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES, json!({"excluded": ["6", "10"]})),
        case("table2-reference-sigma", "Table 2 with a reference σ and inclinometer σ given", "", PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES, json!({"reference_sigma_deg": 0.003, "inclinometer_sigma_deg": 0.002})),
        case("table2-repeated", "Table 2 with three samples per pose, one outlier in pose 4", "", &repeated(PAPER_TABLE2_READINGS), PAPER_TABLE2_REFERENCES, json!({})),
        case("table2-blunder", "Table 2 with pose 7's roll reading off by 0.3°", "", &bump(PAPER_TABLE2_READINGS, "7", 1, 0.3), PAPER_TABLE2_REFERENCES, json!({})),
        case("table2-missing-reading", "Table 2 without pose 3's reading", "", &without(PAPER_TABLE2_READINGS, &["3"]), PAPER_TABLE2_REFERENCES, json!({})),
        case("table2-bad-lines", "Table 2 with malformed lines in both texts", "", &(PAPER_TABLE2_READINGS.to_string() + "11\tabc\t0.1\n12\t1.0\n"), &(PAPER_TABLE2_REFERENCES.to_string() + "11\t0.2\t0.x\n"), json!({})),
        case("table2-mrad", "Table 2's readings in mrad (values as degrees: a unit mistake)", "", PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES, json!({"reading_unit": "mrad"})),
        case("table2-bad-options", "Table 2 with out-of-range settings", "", PAPER_TABLE2_READINGS, PAPER_TABLE2_REFERENCES, json!({"tolerance_deg": -1, "inclinometer_sigma_deg": -0.1})),
        synth("synth-default", "The generator's default set (4 reflectors, raw tilts, noise)", d.clone(), json!({"survey": {"point_sigma_mm": 0.05}})),
        synth("synth-no-noise", "Generator without noise", SynthParams { point_sigma_mm: 0.0, reading_sigma_deg: 0.0, ..d.clone() }, json!({})),
        synth("synth-3-reflectors", "Generator with 3 reflectors", SynthParams { reflectors: 3, ..d.clone() }, json!({"reflectors": 3})),
        synth("synth-angles", "Generator writing angles, not raw tilts", angles.clone(), json!({})),
        synth("synth-heading-0", "No heading error (ψ = 0)", SynthParams { psi_deg: 0.0, ..d.clone() }, json!({})),
        synth("synth-heading-8", "Large heading error (ψ = 8°)", SynthParams { psi_deg: 8.0, ..d.clone() }, json!({})),
        synth("synth-scale", "Scale error of +1 %", SynthParams { scale: 0.01, ..d.clone() }, json!({})),
        synth("synth-noisy", "Noisy survey (1 mm) and readings (0.02°)", SynthParams { point_sigma_mm: 1.0, reading_sigma_deg: 0.02, seed: 7, ..d.clone() }, json!({"survey": {"point_sigma_mm": 1.0}, "inclinometer_sigma_deg": 0.02})),
        synth("synth-60", "60 poses", SynthParams { poses: 60, seed: 3, ..d.clone() }, json!({})),
        synth("synth-4-poses", "Four poses: just enough for every model", SynthParams { poses: 4, seed: 5, ..d.clone() }, json!({})),
        synth("synth-2-poses", "Two poses: some models cannot be fitted", SynthParams { poses: 2, ..d.clone() }, json!({})),
        synth("synth-1-pose", "One pose", SynthParams { poses: 1, ..d.clone() }, json!({})),
        synth("synth-flat", "All poses at nearly one attitude (tilt range 0.01°)", SynthParams { tilt_range_deg: 0.01, ..d.clone() }, json!({})),
        synth("synth-four-point", "Four-point frame", d.clone(), json!({"frame": "four_point"})),
        synth("synth-station", "Survey accuracy from a station position", d.clone(), json!({"survey": {"station_enh": [499990.0, 2999985.0, 21.5], "angle_sigma_arcsec": 1.0}})),
        case("synth-blunder", "A reflector blunder: pose 5's b moved 20 mm east", &gen.points_text.replace(&gen.points_text.lines().find(|l| l.starts_with("5b")).unwrap().to_string(), &{
            let l = gen.points_text.lines().find(|l| l.starts_with("5b")).unwrap();
            let f: Vec<&str> = l.split('\t').collect();
            format!("5b\t{:.4}\t{}\t{}", f[1].parse::<f64>().unwrap() + 0.02, f[2], f[3])
        }), &gen.readings_text, "", tilts.clone()),
        case("synth-missing-c", "Pose 3 without reflector c", &without(&gen.points_text, &["3c"]), &gen.readings_text, "", tilts.clone()),
        case("synth-3-by-order", "Three reflectors, grouped by order", &gen3.points_text, &gen3.readings_text, "", json!({"reading_kind": "tilts", "reflectors": 3})),
        case("synth-neh", "Points given N E H with the column setting", &gen.points_text.lines().map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            if f.len() == 4 { format!("{}\t{}\t{}\t{}\n", f[0], f[2], f[1], f[3]) } else { format!("{l}\n") }
        }).collect::<String>(), &gen.readings_text, "", json!({"reading_kind": "tilts", "columns": "NEH"})),
        case("synth-excluded", "Generator set with poses 2 and 9 excluded", &gen_angles.points_text, &gen_angles.readings_text, "", json!({"excluded": ["2", "9"]})),
        case("synth-mixed-references", "Reflectors for some poses, angles for others", &without(&gen_angles.points_text, &["1a", "1b", "1c", "1d"]), &gen_angles.readings_text, "1\t5.0\t-3.0\n", json!({})),
        case("collinear", "Collinear reflectors: no frame", collinear, "1\t0.1\t0.2\n", "", json!({"reflectors": 3})),
        case("empty", "Nothing pasted", "", "", "", json!({})),
        case("comments-only", "Only comments and blank lines", "# nothing\n\n", "# none\n", "", json!({})),
        case("duplicate-references", "A pose's reference given twice", "", PAPER_TABLE2_READINGS, &(PAPER_TABLE2_REFERENCES.to_string() + "3\t-4.0\t-0.9\n"), json!({})),
        case("gsi", "Leica GSI-8 points", "110001+0000001a 81..00+00515836 82..00+00525871 83..00+00003079\n110002+0000001b 81..00+00516236 82..00+00525871 83..00+00003079\n110003+0000001c 81..00+00515836 82..00+00525871 83..00+00003479\n", "1\t0.1\t0.2\n", "", json!({"reflectors": 3})),
        case("gon-dms", "Readings in gon, references in DMS", "", "1\t1.1111\t2.2222\n2\t-3.3333\t0.5555\n3\t4.4444\t-1.1111\n4\t0.2\t0.3\n", "1\t1°00'00\"\t2°00'00\"\n2\t-3°00'00\"\t0°30'00\"\n3\t4°00'00\"\t-1°00'00\"\n4\t0°10'48\"\t0°16'12\"\n", json!({"reading_unit": "gon", "reference_unit": "dms"})),
    ];
    v.push(verify(
        "verify-table2-m2",
        "Table 2 against a given M2 set",
        t2(),
        M2_TABLE2,
    ));
    v.push(verify(
        "verify-table2-m0",
        "Table 2 against a given M0 set",
        t2(),
        M0_SET,
    ));
    v.push(verify(
        "verify-synth-m4",
        "The generator's set against its true M4 set",
        synth("", "", d.clone(), json!({})),
        M4_SET,
    ));
    v.push(verify(
        "verify-bad-set",
        "Table 2 against a set with an unknown model",
        t2(),
        BAD_SET,
    ));
    v.push(apply(
        "apply-m2",
        "Readings corrected with the M2 set",
        M2_TABLE2,
        "a\t1.0\t2.0\nb\t-3.5\t0.25\nc\tx\t1\n",
        json!({}),
    ));
    v.push(apply(
        "apply-m4-tilts",
        "Raw tilts corrected with the M4 set",
        M4_SET,
        "1\t2.0\t-1.0\n2\t89.5\t89.5\n",
        json!({"reading_kind": "tilts"}),
    ));
    v.push(apply(
        "apply-bad-set",
        "Apply with an unknown model",
        BAD_SET,
        "1\t1\t1\n",
        json!({}),
    ));
    v
}

/// This build's output for a case, in the JS API's shape.
pub fn output(case: &Case, inputs: &Value) -> Value {
    let mut input = case.input.clone();
    for (slot, key) in [
        (&mut input.points, "points"),
        (&mut input.readings, "readings"),
        (&mut input.references, "references"),
    ] {
        *slot = inputs[key].as_str().unwrap_or_default().to_string();
    }
    input.options =
        serde_json::from_value(inputs["options"].clone()).expect("options of the corpus");
    let v = |x: &dyn erased::Ser| -> Value { x.value() };
    let set = case.coefficients.as_ref().map(|c| {
        serde_json::from_value::<inclinocal::files::coefficient_set::CoefficientSet>(c.clone())
            .map_err(|e| {
                inclinocal::message!(
                    "coefficients_malformed",
                    "not a valid coefficient set: {detail}",
                    detail = e
                )
            })
            .and_then(|s| s.coefficients().map(|_| s))
    });
    match case.mode {
        Mode::Fit | Mode::Verify => {
            let (dataset, problems, preview) = inclinocal::input::dataset_and_preview(&input);
            let report = match set {
                // As the page and `calibrateText` / `verifyText` read texts.
                None => inclinocal::report::calibrate_read_as(
                    &dataset,
                    input.options.reading_kind,
                    input.options.reading_unit,
                ),
                Some(Ok(s)) => inclinocal::report::verify_read_as(
                    &dataset,
                    &s,
                    Some(input.options.reading_kind),
                    Some(input.options.reading_unit),
                ),
                Some(Err(e)) => inclinocal::report::without_models(
                    &dataset,
                    inclinocal::problem::Problem::new(e)
                        .input(inclinocal::problem::Input::Coefficients),
                ),
            };
            json!({ "problems": v(&problems), "preview": v(&preview), "report": v(&report) })
        }
        Mode::Apply => {
            let a = case.apply.as_ref().unwrap();
            let kind = match a["options"]["reading_kind"].as_str() {
                Some("tilts") => Some(inclinocal::readings::ReadingKind::Tilts),
                Some(_) => Some(inclinocal::readings::ReadingKind::Angles),
                None => None,
            };
            let text = a["text"].as_str().unwrap();
            match set.unwrap() {
                Ok(s) => v(&inclinocal::apply::correct_text(
                    &s,
                    text,
                    kind,
                    Some(inclinocal::text::units::AngleUnit::Deg),
                )),
                Err(e) => v(&inclinocal::apply::Corrected {
                    model: None,
                    corrected: Vec::new(),
                    problems: vec![inclinocal::problem::Problem::new(e)
                        .input(inclinocal::problem::Input::Coefficients)],
                }),
            }
        }
    }
}

mod erased {
    pub trait Ser {
        fn value(&self) -> serde_json::Value;
    }
    impl<T: serde::Serialize> Ser for T {
        fn value(&self) -> serde_json::Value {
            serde_json::to_value(self).expect("serializable")
        }
    }
}
