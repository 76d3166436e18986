//! The source tree has no import circle: no module uses one that uses it back, directly
//! or around a circle, between files and between the top-level rooms (`points`,
//! `sensor_log`, `report`, …). Read from the files themselves: every `crate::…` and
//! `super::…` path outside comments and test modules is an edge to the module it names.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src/ is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `src/a/b.rs` → `["a", "b"]`, `src/a/mod.rs` → `["a"]`, `src/lib.rs` → `[]`.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).expect("under src/");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    parts
}

/// The code of a file without comments and without its `#[cfg(test)]` module.
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(at) => &text[..at],
        None => text,
    };
    text.lines()
        .map(|l| match l.find("//") {
            Some(at) => &l[..at],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Paths named in `code`, as segments after `crate::` or `super::` (resolved from
/// `module`), including each member of a `use a::{b, c::d}` group.
fn paths(code: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let bytes: Vec<char> = code.chars().collect();
    let mut i = 0;
    while i < bytes.len() {
        let starts_word = i == 0
            || !(bytes[i - 1].is_alphanumeric() || bytes[i - 1] == '_' || bytes[i - 1] == ':');
        let rest: String = bytes[i..bytes.len().min(i + 7)].iter().collect();
        let base: Option<(Vec<String>, usize)> = if starts_word && rest.starts_with("crate::") {
            Some((Vec::new(), 7))
        } else if starts_word && rest.starts_with("super::") {
            // The parent module (for `a/b.rs` and `a/b/mod.rs` alike: `a`).
            let mut m = module.to_vec();
            m.pop();
            Some((m, 7))
        } else {
            None
        };
        let Some((mut prefix, skip)) = base else {
            i += 1;
            continue;
        };
        i += skip;
        // Further `super::`.
        while bytes[i..].iter().collect::<String>().starts_with("super::") {
            prefix.pop();
            i += 7;
        }
        let mut seg = String::new();
        let mut segs = prefix.clone();
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_alphanumeric() || c == '_' {
                seg.push(c);
                i += 1;
            } else if c == ':' && bytes.get(i + 1) == Some(&':') {
                segs.push(std::mem::take(&mut seg));
                i += 2;
                if bytes.get(i) == Some(&'{') {
                    // A group: each member is a path from here.
                    let end = (i..bytes.len())
                        .find(|&j| bytes[j] == '}')
                        .unwrap_or(bytes.len());
                    let group: String = bytes[i + 1..end].iter().collect();
                    for member in group.split(',') {
                        let mut p = segs.clone();
                        p.extend(
                            member
                                .trim()
                                .split("::")
                                .map(|s| s.trim().to_string())
                                .filter(|s| !s.is_empty() && s != "self"),
                        );
                        out.push(p);
                    }
                    i = end;
                    segs.clear();
                    break;
                }
            } else {
                break;
            }
        }
        if !segs.is_empty() {
            if !seg.is_empty() {
                segs.push(seg);
            }
            out.push(segs);
        }
    }
    out
}

/// Strongly connected components with more than one member (Tarjan's algorithm,
/// written plainly: the graph has a few dozen nodes).
fn circles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    let nodes: Vec<&String> = graph.keys().collect();
    let reach = |from: &String| {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(n) = stack.pop() {
            for m in graph.get(&n).into_iter().flatten() {
                if seen.insert(m.clone()) {
                    stack.push(m.clone());
                }
            }
        }
        seen
    };
    let reaches: BTreeMap<&String, BTreeSet<String>> =
        nodes.iter().map(|n| (*n, reach(n))).collect();
    let mut done = BTreeSet::new();
    let mut out = Vec::new();
    for n in &nodes {
        if done.contains(*n) || !reaches[n].contains(*n) {
            continue;
        }
        let comp: Vec<String> = nodes
            .iter()
            .filter(|m| reaches[n].contains(**m) && reaches[*m].contains(*n))
            .map(|m| (*m).clone())
            .collect();
        done.extend(comp.iter().cloned());
        out.push(comp);
    }
    out
}

struct Tree {
    /// File module path ("points::read") → the modules it names.
    edges: BTreeMap<String, BTreeSet<String>>,
}

fn tree() -> Tree {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(&src, f)).collect();
    let mut edges = BTreeMap::new();
    for f in &files {
        let module = module_of(&src, f);
        let text = std::fs::read_to_string(f).expect("a source file");
        let mut to = BTreeSet::new();
        for p in paths(&code(&text), &module) {
            // The longest prefix that is a file's module.
            let target = (0..=p.len())
                .rev()
                .map(|k| p[..k].to_vec())
                .find(|m| modules.contains(m));
            if let Some(t) = target {
                if t != module && !t.is_empty() {
                    to.insert(t.join("::"));
                }
            }
        }
        edges.insert(module.join("::"), to);
    }
    Tree { edges }
}

#[test]
fn no_file_uses_one_that_uses_it_back() {
    let t = tree();
    assert!(
        t.edges.contains_key("points::read"),
        "the tree was read: {:?}",
        t.edges.keys()
    );
    assert!(
        t.edges["points::read"].contains("points::gsi"),
        "{:?}",
        t.edges["points::read"]
    );
    let found = circles(&t.edges);
    assert!(found.is_empty(), "import circles between files: {found:?}");
}

#[test]
fn no_room_uses_one_that_uses_it_back() {
    let t = tree();
    let room = |m: &str| m.split("::").next().unwrap_or(m).to_string();
    let mut rooms: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (from, to) in &t.edges {
        let entry = rooms.entry(room(from)).or_default();
        entry.extend(to.iter().map(|m| room(m)).filter(|r| *r != room(from)));
    }
    let found = circles(&rooms);
    assert!(
        found.is_empty(),
        "import circles between rooms: {found:?}\n{rooms:#?}"
    );
}

#[test]
fn the_checker_sees_a_circle() {
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    g.insert("a".into(), ["b".to_string()].into());
    g.insert("b".into(), ["c".to_string()].into());
    g.insert("c".into(), ["a".to_string()].into());
    g.insert("d".into(), ["a".to_string()].into());
    assert_eq!(
        circles(&g),
        vec![vec!["a".to_string(), "b".into(), "c".into()]]
    );
    let p = paths(
        "use crate::points::{read::parse_points, Grouping};\nlet x = super::y::z;",
        &["input".into(), "assemble".into()],
    );
    assert_eq!(
        p,
        vec![
            vec!["points".to_string(), "read".into(), "parse_points".into()],
            vec!["points".into(), "Grouping".into()],
            vec!["input".into(), "y".into(), "z".into()],
        ]
    );
}
