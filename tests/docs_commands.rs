//! Every `hotadvisor` command line shown in README.md and docs/*.md parses with the binary's
//! own command-line definition: in code blocks (fenced or indented), in inline code that starts
//! with `hotadvisor `, and the `cargo run --release -- ...` form. A line with a syntax
//! placeholder (`[...]`, `a|b`, `...`) is a synopsis, not a command, and is skipped; a command
//! with a placeholder word (SCENARIO, LOG) still has to parse, so a renamed flag or command in
//! the docs fails here.

mod common;

#[allow(dead_code)]
#[path = "../src/cli/mod.rs"]
mod cli;
#[allow(dead_code)]
#[path = "../src/interrupt.rs"]
mod interrupt;

use clap::Parser;
use cli::Cli;

/// The documents an engineer reads: the README and every page under docs/.
fn documents() -> Vec<std::path::PathBuf> {
    let mut files = vec![common::repo("README.md")];
    let mut docs: Vec<_> = std::fs::read_dir(common::repo("docs"))
        .expect("docs/ folder")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    files
}

/// The arguments after `hotadvisor` when `line` is a command line, else None.
fn command_of(line: &str) -> Option<&str> {
    let line = line.trim().trim_start_matches("$ ");
    line.strip_prefix("hotadvisor ")
        .or_else(|| line.strip_prefix("cargo run --release -- "))
}

/// Shell-like words: blanks separate, single and double quotes group, `#` starts a comment.
fn words(command: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut in_word = false;
    let mut quote: Option<char> = None;
    for ch in command.chars() {
        match (quote, ch) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.push(c),
            (None, '\'' | '"') => {
                quote = Some(ch);
                in_word = true;
            }
            (None, '#') if !in_word => break,
            (None, c) if c.is_whitespace() => {
                if in_word {
                    out.push(std::mem::take(&mut word));
                    in_word = false;
                }
            }
            (None, c) => {
                word.push(c);
                in_word = true;
            }
        }
    }
    if in_word {
        out.push(word);
    }
    out
}

/// Every command line of one document, with its line number.
fn commands_in(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fenced = false;
    let lines: Vec<&str> = text.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let number = i + 1;
        i += 1;
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        let in_block = fenced || line.starts_with("    ");
        if in_block {
            if let Some(c) = command_of(line) {
                // A shell line continued with a trailing backslash.
                let mut command = c.to_string();
                while command.ends_with('\\') && i < lines.len() {
                    command.pop();
                    command.push(' ');
                    command.push_str(lines[i].trim());
                    i += 1;
                }
                out.push((number, command));
            }
            continue;
        }
        // Inline code spans: `hotadvisor COMMAND ARGS...`; a bare `hotadvisor plan` names the
        // command in prose and is not a command line.
        for (k, span) in line.split('`').enumerate() {
            if k % 2 == 1 {
                if let Some(c) = command_of(span).filter(|c| c.trim().contains(' ')) {
                    out.push((number, c.to_string()));
                }
            }
        }
    }
    out
}

fn is_synopsis(command: &str) -> bool {
    command.contains('[')
        || command.contains('|')
        || command.contains("...")
        || command.contains('…')
}

#[test]
fn every_command_in_the_readme_and_docs_parses() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for file in documents() {
        let text = std::fs::read_to_string(&file).unwrap();
        for (line, command) in commands_in(&text) {
            if is_synopsis(&command) {
                continue;
            }
            let argv = std::iter::once("hotadvisor".to_string()).chain(words(&command));
            checked += 1;
            if let Err(e) = Cli::try_parse_from(argv) {
                let first = e.to_string().lines().next().unwrap_or_default().to_string();
                failures.push(format!(
                    "{}:{line}: `hotadvisor {command}` does not parse: {first}",
                    file.display()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The README alone shows the quick start, the workflow and the benchmark.
    assert!(
        checked >= 10,
        "only {checked} command lines found in the docs"
    );
}

#[test]
fn the_readme_has_the_two_commands_and_stays_short() {
    let readme = std::fs::read_to_string(common::repo("README.md")).unwrap();
    assert!(readme.contains("cargo run --release -- plan scenarios/well-xx1.toml"));
    assert!(readme.contains("cargo test --release"));
    assert!(readme.contains("cargo install --path ."));
    let lines = readme.lines().count();
    assert!(
        lines <= 200,
        "README.md has {lines} lines; depth goes to docs/"
    );
    // Every linked document exists.
    for part in readme.split("](").skip(1) {
        let target = part.split(')').next().unwrap();
        if target.starts_with("http") || target.starts_with('#') {
            continue;
        }
        let path = target.split('#').next().unwrap();
        assert!(
            common::repo(path).exists(),
            "README links to missing {path}"
        );
    }
}

#[test]
fn the_word_splitter_reads_quotes_and_comments() {
    assert_eq!(
        words(r#"calibrate x.toml --block-weight "659.4 kN"   # a comment"#),
        ["calibrate", "x.toml", "--block-weight", "659.4 kN"]
    );
    assert_eq!(words("sweep 'a=1,2' b"), ["sweep", "a=1,2", "b"]);
}
