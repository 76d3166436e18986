//! Message codes: every `message!` of the core has a stable code with one English text,
//! and the page's Chinese texts (`www/messages.zh.js`) have a template for every code,
//! naming the same parameters. Read from the sources, so a new message without its
//! Chinese text fails here.
#![cfg(not(target_arch = "wasm32"))]

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The string literal at the start of `s` (after blanks), unescaped enough for
/// comparison, and the rest.
fn literal(s: &str) -> Option<(String, &str)> {
    let s = s.trim_start().strip_prefix('"')?;
    let mut out = String::new();
    let mut chars = s.char_indices();
    while let Some((i, c)) = chars.next() {
        match c {
            '\\' => out.push(chars.next()?.1),
            '"' => return Some((out, &s[i + 1..])),
            c => out.push(c),
        }
    }
    None
}

/// `{name}` placeholders of a template (`{{` and `}}` are literal braces).
fn placeholders(t: &str) -> BTreeSet<String> {
    let t = t.replace("{{", "").replace("}}", "");
    let mut out = BTreeSet::new();
    let mut rest = t.as_str();
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        let Some(close) = after.find('}') else { break };
        let name = &after[..close];
        if !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            out.insert(name.to_string());
        }
        rest = &after[close + 1..];
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// code → English templates, from every `message!("code", "text", …)` in src/.
fn core_messages() -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        // Comments (the doc examples among them) are not messages.
        let code_only: String = text
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .collect::<Vec<_>>()
            .join("\n");
        for (at, _) in code_only.match_indices("message!(") {
            let rest = &code_only[at + "message!(".len()..];
            let Some((code, rest)) = literal(rest) else {
                continue;
            };
            let rest = rest.trim_start().strip_prefix(',').unwrap_or(rest);
            let (english, _) =
                literal(rest).unwrap_or_else(|| panic!("{}: {code}: no text", f.display()));
            out.entry(code).or_default().insert(english);
        }
    }
    out
}

/// code → Chinese template, from `www/messages.zh.js`'s `MESSAGES` object.
fn chinese() -> BTreeMap<String, String> {
    let js =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("www/messages.zh.js"))
            .unwrap();
    let body = js
        .split("export const MESSAGES = {")
        .nth(1)
        .unwrap()
        .split("\n};")
        .next()
        .unwrap();
    body.lines()
        .filter_map(|l| {
            let l = l.trim();
            let (k, v) = l.split_once(": '")?;
            Some((k.to_string(), v.strip_suffix("',")?.to_string()))
        })
        .collect()
}

#[test]
fn every_code_has_one_english_text_and_a_chinese_template_with_its_parameters() {
    let core = core_messages();
    assert!(
        core.len() >= 90,
        "only {} codes found: is the scan broken?",
        core.len()
    );
    let zh = chinese();
    let mut failures = Vec::new();
    for (code, texts) in &core {
        if texts.len() != 1 {
            failures.push(format!("{code}: {} English texts: {texts:?}", texts.len()));
        }
        let english = texts.iter().next().unwrap();
        match zh.get(code) {
            None => failures.push(format!("{code}: no Chinese text")),
            Some(t) if placeholders(t) != placeholders(english) => failures.push(format!(
                "{code}: Chinese names {:?}, English {:?}",
                placeholders(t),
                placeholders(english)
            )),
            Some(_) => {}
        }
    }
    for code in zh
        .keys()
        .filter(|c| !core.contains_key(*c) && !c.starts_with("link_"))
    {
        failures.push(format!(
            "{code}: Chinese text for a code the core no longer has"
        ));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_scan_sees_the_macro_as_written() {
    let (code, rest) = literal(r#" "a_code", "x {y} \"z\"", y = 1)"#).unwrap();
    assert_eq!(code, "a_code");
    let (text, _) = literal(rest.trim_start().strip_prefix(',').unwrap()).unwrap();
    assert_eq!(text, "x {y} \"z\"");
    assert_eq!(
        placeholders("a {b} {{c}} {d_e}"),
        ["b", "d_e"].map(String::from).into()
    );
}

#[test]
fn a_message_carries_its_code_and_values() {
    let count = 3;
    let m = inclinocal::message!("too_few_poses", "only {count} usable pose(s)", count);
    assert_eq!(m.code, "too_few_poses");
    assert_eq!(m.params, vec![("count", "3".to_string())]);
    assert_eq!(m.message, "only 3 usable pose(s)");
    let json = serde_json::to_value(&m).unwrap();
    assert_eq!(
        json,
        serde_json::json!({"code": "too_few_poses", "params": {"count": "3"}, "message": "only 3 usable pose(s)"})
    );
}

#[test]
fn every_geocom_return_code_has_its_chinese_meaning() {
    // The names `meaning` gives (src/instrument/geocom.rs), each with a Chinese meaning in
    // messages.zh.js's GRC table: the "geocom_return" message says it in the page's
    // language, not the English text of its parameter.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let rust = std::fs::read_to_string(root.join("src/instrument/geocom.rs")).unwrap();
    let zh = std::fs::read_to_string(root.join("www/messages.zh.js")).unwrap();
    let table = &zh[zh.find("const GRC = {").expect("the GRC table")..];
    let table = &table[..table.find("};").unwrap()];
    let names: BTreeSet<&str> = rust
        .split('"')
        .filter(|s| s.starts_with("GRC_") && s.chars().all(|c| c.is_ascii_uppercase() || c == '_'))
        .collect();
    assert!(names.len() >= 25, "{names:?}");
    for name in names {
        assert!(
            table.contains(&format!("{name}: '")),
            "{name} has no Chinese meaning"
        );
    }
}
