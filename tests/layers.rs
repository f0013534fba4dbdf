//! The layers of docs/architecture.md, checked against the code: every `crate::module` path in
//! a library source file (outside its `#[cfg(test)]` part) must name a module of the same layer
//! or a lower one. The layer table is read from the document itself, so the document and the
//! code cannot drift apart: a new module must be placed in the table, and an import that
//! reaches up fails here with the file and line.
//!
//! Imports that still reach up are listed in `KNOWN_UPWARD` with the reason; the list may only
//! shrink (an entry that no longer occurs fails too, so it is removed when it is fixed).
//!
//! Within a layer nothing may go round in a circle either: the modules (`witsml`, `measured`)
//! and the files of a module (`calibrate/friction_factor`, `calibrate/hook_load_fit`) that
//! use each other must form no cycle, so every file can be read after the ones it uses.

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Upward imports that exist today: (importing module as the layer table names it, imported
/// module). Each is a known defect of the layering, to be removed.
const KNOWN_UPWARD: &[(&str, &str)] = &[
    // The lab-table reader names which reading of the vibration table it was asked for with
    // the friction law's type.
    ("calibrate/lab_data", "friction"),
];

/// One row of the layer table: its rank (1, 2, 2.5, ...) and its module paths.
struct Layer {
    rank: f64,
    name: String,
    modules: Vec<String>,
}

fn layers() -> Vec<Layer> {
    let text = std::fs::read_to_string(common::repo("docs/architecture.md")).unwrap();
    let mut out = Vec::new();
    for line in text.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 {
            continue;
        }
        let Some((rank, name)) = cells[1].split_once(". ") else {
            continue;
        };
        let Ok(rank) = rank.replace('½', ".5").replace('¾', ".75").parse::<f64>() else {
            continue;
        };
        // The module names are the backticked words of the second cell, before any bracket.
        let modules = cells[2]
            .split('`')
            .skip(1)
            .step_by(2)
            .filter(|m| {
                m.chars()
                    .all(|c| c.is_ascii_lowercase() || c == '_' || c == '/')
            })
            .map(str::to_string)
            .collect();
        out.push(Layer {
            rank,
            name: name.to_string(),
            modules,
        });
    }
    assert!(out.len() >= 6, "docs/architecture.md has no layer table");
    out
}

/// The layer of a module path (`survey/parse`, `witsml`): the longest table entry that is the
/// path or a prefix of it.
fn layer_of<'a>(path: &str, layers: &'a [Layer]) -> Option<(&'a Layer, &'a str)> {
    let mut best: Option<(&Layer, &str)> = None;
    for layer in layers {
        for m in &layer.modules {
            let matches = path == m || path.starts_with(&format!("{m}/"));
            if matches && best.is_none_or(|(_, entry)| m.len() > entry.len()) {
                best = Some((layer, m));
            }
        }
    }
    best
}

/// Library source files with their module path (`src/survey/parse.rs` → `survey/parse`); the
/// binary's files (main.rs, cli/, interrupt.rs) and lib.rs are left out.
fn library_files() -> Vec<(String, std::path::PathBuf)> {
    fn walk(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let src = common::repo("src");
    let mut files = Vec::new();
    walk(&src, &mut files);
    files.sort();
    files
        .into_iter()
        .filter_map(|path| {
            let rel = path
                .strip_prefix(&src)
                .unwrap()
                .to_string_lossy()
                .to_string();
            let module = rel
                .trim_end_matches(".rs")
                .trim_end_matches("/mod")
                .to_string();
            let binary = module == "main" || module == "interrupt" || module.starts_with("cli");
            (!binary && module != "lib").then_some((module, path))
        })
        .collect()
}

/// `crate::a::b` paths in the code part of a file (comments and the test part left out), as
/// (line, `a` or `a/b`) pairs.
fn crate_paths(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let code = line.split("//").next().unwrap_or_default();
        let mut rest = code;
        while let Some(at) = rest.find("crate::") {
            let after = &rest[at + "crate::".len()..];
            let words: Vec<&str> = after
                .split("::")
                .take(2)
                .map(|w| {
                    w.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                        .next()
                        .unwrap_or_default()
                })
                .collect();
            if let Some(first) = words.first().filter(|w| !w.is_empty()) {
                let mut path = first.to_string();
                if let Some(second) = words.get(1).filter(|w| {
                    !w.is_empty() && w.chars().next().is_some_and(|c| c.is_ascii_lowercase())
                }) {
                    path.push('/');
                    path.push_str(second);
                }
                out.push((i + 1, path));
            }
            rest = after;
        }
    }
    out
}

#[test]
fn no_module_imports_from_a_layer_above_its_own() {
    let layers = layers();
    let mut upward = Vec::new();
    let mut seen_known: BTreeSet<(String, String)> = BTreeSet::new();
    let mut unplaced = BTreeSet::new();
    for (module, path) in library_files() {
        let Some((own, entry)) = layer_of(&module, &layers) else {
            unplaced.insert(module.split('/').next().unwrap().to_string());
            continue;
        };
        let text = std::fs::read_to_string(&path).unwrap();
        for (line, target) in crate_paths(&text) {
            let Some((theirs, _)) = layer_of(&target, &layers) else {
                unplaced.insert(target.split('/').next().unwrap().to_string());
                continue;
            };
            if theirs.rank <= own.rank {
                continue;
            }
            let from = entry.to_string();
            let to = target.split('/').next().unwrap().to_string();
            if KNOWN_UPWARD.contains(&(from.as_str(), to.as_str())) {
                seen_known.insert((from, to));
                continue;
            }
            upward.push(format!(
                "src/{}:{line}: {module} ({}) uses crate::{} ({})",
                path.strip_prefix(common::repo("src")).unwrap().display(),
                own.name,
                target.replace('/', "::"),
                theirs.name
            ));
        }
    }
    assert!(
        unplaced.is_empty(),
        "modules missing from the layer table of docs/architecture.md: {unplaced:?}"
    );
    assert!(
        upward.is_empty(),
        "imports from a higher layer:\n{}",
        upward.join("\n")
    );
    let gone: Vec<_> = KNOWN_UPWARD
        .iter()
        .filter(|(a, b)| !seen_known.contains(&(a.to_string(), b.to_string())))
        .collect();
    assert!(
        gone.is_empty(),
        "fixed, so remove from KNOWN_UPWARD: {gone:?}"
    );
}

#[test]
fn the_path_reader_finds_crate_paths_outside_comments_and_tests() {
    let text = "use crate::units::catalog::Unit;\n// crate::pages in a comment\nlet x = crate::survey::parse::read(1);\n#[cfg(test)]\nuse crate::scenario::Scenario;\n";
    assert_eq!(
        crate_paths(text),
        [
            (1, "units/catalog".to_string()),
            (3, "survey/parse".to_string())
        ]
    );
}

/// The code part of a file (comments and the test part left out), line by line.
fn code_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines()
        .take_while(|l| !l.trim_start().starts_with("#[cfg(test)]"))
        .map(|l| l.split("//").next().unwrap_or_default())
}

/// The path segments after a `crate::` or `super::` at the start of `rest`: `a::b::C` gives
/// `[[a, b, C]]`, a group `{a::X, b}` gives `[[a, X], [b]]`.
fn paths_after(rest: &str) -> Vec<Vec<String>> {
    let ident = |t: &str| -> String {
        t.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    if let Some(group) = rest.strip_prefix('{') {
        let inner = group.split('}').next().unwrap_or_default();
        return inner
            .split(',')
            .map(|item| item.trim().split("::").map(ident).collect::<Vec<_>>())
            .filter(|p| p.first().is_some_and(|w| !w.is_empty()))
            .collect();
    }
    let mut out = Vec::new();
    for segment in rest.split("::") {
        let word = ident(segment);
        if word.is_empty() {
            break;
        }
        let whole = word.len() == segment.len();
        out.push(word);
        if !whole {
            break;
        }
    }
    vec![out]
}

/// The modules a file of `module` uses by `crate::` and `super::` paths (`super` is the module
/// above the file's own, for a `mod.rs` as for any other file): for each path, the longest
/// prefix that is a module of `modules`.
fn used_modules(module: &str, text: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let longest = |base: Vec<String>, tail: &[String]| -> Option<String> {
        (0..=tail.len()).rev().find_map(|n| {
            let path = base
                .iter()
                .chain(&tail[..n])
                .cloned()
                .collect::<Vec<_>>()
                .join("/");
            modules.contains(&path).then_some(path)
        })
    };
    let mut out = BTreeSet::new();
    for line in code_lines(text) {
        let mut rest = line;
        while let Some(at) = rest
            .find("crate::")
            .into_iter()
            .chain(rest.find("super::"))
            .min()
        {
            let after_crate = rest[at..].strip_prefix("crate::");
            let (base, tail) = match after_crate {
                Some(tail) => (Vec::new(), tail),
                None => {
                    // `super::` once or more: up from the file's own module.
                    let mut base: Vec<String> = module.split('/').map(str::to_string).collect();
                    base.pop();
                    let mut tail = &rest[at + "super::".len()..];
                    while let Some(t) = tail.strip_prefix("super::") {
                        base.pop();
                        tail = t;
                    }
                    (base, tail)
                }
            };
            for path in paths_after(tail) {
                if let Some(m) = longest(base.clone(), &path) {
                    out.insert(m);
                }
            }
            rest = &rest[at + 1..];
        }
    }
    out
}

#[test]
fn no_modules_or_files_use_each_other_in_a_circle() {
    let files = library_files();
    let modules: BTreeSet<String> = files.iter().map(|(m, _)| m.clone()).collect();
    let related = |a: &str, b: &str| {
        a == b || a.starts_with(&format!("{b}/")) || b.starts_with(&format!("{a}/"))
    };
    // Two graphs: the crate's top modules, and the files (a parent and its children use each
    // other by design, through the parent's `mod` and `pub use` lines, so those edges are left
    // out).
    let mut top: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut file: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (module, path) in &files {
        let text = std::fs::read_to_string(path).unwrap();
        for used in used_modules(module, &text, &modules) {
            let (a, b) = (
                module.split('/').next().unwrap(),
                used.split('/').next().unwrap(),
            );
            if a != b {
                top.entry(a.to_string()).or_default().insert(b.to_string());
            }
            if !related(module, &used) {
                file.entry(module.clone()).or_default().insert(used);
            }
        }
    }
    let cycles: Vec<String> = [("modules", &top), ("files", &file)]
        .into_iter()
        .flat_map(|(what, graph)| {
            cycles_of(graph)
                .into_iter()
                .map(move |c| format!("{what}: {c}"))
        })
        .collect();
    assert!(
        cycles.is_empty(),
        "modules or files that use each other in a circle (each uses the next):\n{}",
        cycles.join("\n")
    );
}

/// Every cycle of `graph` found by a depth-first walk, each written `a -> b -> a`.
fn cycles_of(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<String> {
    fn walk<'a>(
        node: &'a str,
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        stack: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
        out: &mut BTreeSet<String>,
    ) {
        stack.push(node);
        for next in graph.get(node).into_iter().flatten() {
            if let Some(at) = stack.iter().position(|n| n == next) {
                let mut cycle: Vec<&str> = stack[at..].to_vec();
                cycle.push(next);
                out.insert(cycle.join(" -> "));
            } else if !done.contains(next.as_str()) {
                walk(next, graph, stack, done, out);
            }
        }
        stack.pop();
        done.insert(node);
    }
    let mut out = BTreeSet::new();
    let mut done = BTreeSet::new();
    for node in graph.keys() {
        if !done.contains(node.as_str()) {
            walk(node, graph, &mut Vec::new(), &mut done, &mut out);
        }
    }
    out.into_iter().collect()
}

#[test]
fn the_use_reader_resolves_super_and_groups() {
    let modules: BTreeSet<String> = ["calibrate", "calibrate/fit", "calibrate/error", "units"]
        .iter()
        .map(|m| m.to_string())
        .collect();
    let text = "use super::fit::{a, b};\nuse super::{error::E, Thing};\nuse crate::units::Unit;\n// super::gone\n";
    let used = used_modules("calibrate/dahl", text, &modules);
    assert_eq!(
        used.into_iter().collect::<Vec<_>>(),
        ["calibrate", "calibrate/error", "calibrate/fit", "units"]
    );
}
