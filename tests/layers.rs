//! The layers of docs/architecture.md, checked against the code: every `crate::module` path in
//! a library source file (outside its `#[cfg(test)]` part) must name a module of the same layer
//! or a lower one. The layer table is read from the document itself, so the document and the
//! code cannot drift apart: a new module must be placed in the table, and an import that
//! reaches up fails here with the file and line.
//!
//! Imports that still reach up are listed in `KNOWN_UPWARD` with the reason; the list may only
//! shrink (an entry that no longer occurs fails too, so it is removed when it is fixed).

mod common;

use std::collections::BTreeSet;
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
        let Ok(rank) = rank.replace('½', ".5").parse::<f64>() else {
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
    let text = "use crate::units::table::Unit;\n// crate::pages in a comment\nlet x = crate::survey::parse::read(1);\n#[cfg(test)]\nuse crate::scenario::Scenario;\n";
    assert_eq!(
        crate_paths(text),
        [
            (1, "units/table".to_string()),
            (3, "survey/parse".to_string())
        ]
    );
}
