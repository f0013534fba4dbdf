//! Output paths checked before a command works and written together at its end (issue 23):
//! no output is one of the command's inputs (compared by canonical path, so symbolic links and
//! `..` count; no flag such as `--force` changes that), no output file is a folder or lies
//! under a file, no report folder is a file, and no two outputs are the same file.
//!
//! A command declares what it reads ([`OutputPlan::read`]) and where it writes
//! ([`OutputPlan::file`], [`OutputPlan::folder`]), calls [`OutputPlan::check`] before any work
//! starts, and writes every file with one [`OutputPlan::commit`] (all or none, see
//! [`super::write_all_atomic`]), which checks each file again, including the names of the
//! files it puts in a report folder.

use super::{write_all_atomic, OutputError};
use std::path::{Component, Path, PathBuf};

/// One file to write: the flag that named it (e.g. `--json`, `--out DIR`), its path and
/// contents.
pub type OutputFile<'a> = (&'a str, PathBuf, &'a [u8]);

/// What a command reads and where it writes (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct OutputPlan {
    /// (canonical path, path as given) of every input file that exists.
    inputs: Vec<(PathBuf, PathBuf)>,
    /// (flag, path as given, is a folder) of every output.
    targets: Vec<(String, PathBuf, bool)>,
}

impl OutputPlan {
    /// An empty plan.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records an input file (or, for a folder, every file directly in it); a path that
    /// does not exist is no input (the command's read reports it).
    pub fn read(&mut self, path: &Path) -> &mut Self {
        if path.is_dir() {
            let mut files: Vec<PathBuf> = std::fs::read_dir(path)
                .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
                .unwrap_or_default();
            files.sort();
            files.into_iter().filter(|f| f.is_file()).for_each(|f| {
                self.read(&f);
            });
        } else if let Ok(canonical) = path.canonicalize() {
            self.inputs.push((canonical, path.to_path_buf()));
        }
        self
    }

    /// Records every one of `paths` as an input ([`OutputPlan::read`]).
    pub fn read_all<'p>(&mut self, paths: impl IntoIterator<Item = &'p Path>) -> &mut Self {
        for p in paths {
            self.read(p);
        }
        self
    }

    /// Records an output file named by `flag`.
    pub fn file(&mut self, flag: &str, path: &Path) -> &mut Self {
        self.targets
            .push((flag.to_string(), path.to_path_buf(), false));
        self
    }

    /// Records an output folder named by `flag` (files go in it at [`OutputPlan::commit`]).
    pub fn folder(&mut self, flag: &str, dir: &Path) -> &mut Self {
        self.targets
            .push((flag.to_string(), dir.to_path_buf(), true));
        self
    }

    /// Checks every recorded output (see the module documentation); the error names the flag
    /// and the path.
    pub fn check(&self) -> Result<(), OutputError> {
        let mut files: Vec<(&str, PathBuf)> = Vec::new();
        for (flag, path, folder) in &self.targets {
            if *folder {
                check_folder(flag, path)?;
            } else {
                files.push((flag, self.check_file(flag, path)?));
            }
        }
        distinct(&files)
    }

    /// Checks every file of `files` as [`OutputPlan::check`] does, then writes them all or
    /// none.
    pub fn commit(&self, files: &[OutputFile]) -> Result<(), OutputError> {
        let mut resolved = Vec::with_capacity(files.len());
        for (flag, path, _) in files {
            resolved.push((*flag, self.check_file(flag, path)?));
        }
        distinct(&resolved)?;
        let writes: Vec<(&Path, &[u8])> = files.iter().map(|(_, p, b)| (p.as_path(), *b)).collect();
        write_all_atomic(&writes)
    }

    /// The canonical path `path` would have, after checking it is writable as a file and is
    /// no input.
    fn check_file(&self, flag: &str, path: &Path) -> Result<PathBuf, OutputError> {
        let refuse = |reason: String| target_error(flag, path, reason);
        if path.as_os_str().is_empty() {
            return Err(refuse("the path is empty".into()));
        }
        if path.is_dir() {
            return Err(refuse("that is a folder: give a file name".into()));
        }
        let canonical = resolve(path).map_err(|file| {
            refuse(format!(
                "it lies under {}, which is a file, not a folder",
                file.display()
            ))
        })?;
        if let Some((_, given)) = self.inputs.iter().find(|(c, _)| *c == canonical) {
            let which = if given == path {
                "an input of this command".to_string()
            } else {
                format!("the input {} by its canonical path", given.display())
            };
            return Err(refuse(format!(
                "it is {which}: writing there would replace it; choose another path (--force never overwrites an input)"
            )));
        }
        Ok(canonical)
    }
}

/// A folder output: an existing path must be a folder, and no file may stand where a folder
/// of the path would be created.
fn check_folder(flag: &str, dir: &Path) -> Result<(), OutputError> {
    if dir.exists() && !dir.is_dir() {
        return Err(target_error(
            flag,
            dir,
            "it exists and is not a folder".into(),
        ));
    }
    resolve(dir).map(|_| ()).map_err(|file| {
        target_error(
            flag,
            dir,
            format!(
                "it lies under {}, which is a file, not a folder",
                file.display()
            ),
        )
    })
}

/// No two outputs are the same file.
fn distinct(files: &[(&str, PathBuf)]) -> Result<(), OutputError> {
    for (k, (flag, path)) in files.iter().enumerate() {
        if let Some((other, _)) = files[..k].iter().find(|(_, p)| p == path) {
            return Err(target_error(
                flag,
                path,
                format!("the same file as {other}: give each output its own path"),
            ));
        }
    }
    Ok(())
}

fn target_error(flag: &str, path: &Path, reason: String) -> OutputError {
    OutputError::Target {
        flag: flag.to_string(),
        path: path.to_path_buf(),
        reason,
    }
}

/// The canonical form of `path`, which need not exist: its deepest existing ancestor
/// canonicalized (links followed), the rest appended with `.` and `..` applied. An error gives
/// the existing ancestor that is a file, not a folder.
fn resolve(path: &Path) -> Result<PathBuf, PathBuf> {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()
            .unwrap_or_else(|_| PathBuf::from("."))
            .join(path)
    };
    let mut existing = absolute.as_path();
    let mut rest: Vec<Component> = Vec::new();
    while !existing.exists() && existing.symlink_metadata().is_err() {
        match (existing.parent(), existing.components().next_back()) {
            (Some(parent), Some(last)) => {
                rest.push(last);
                existing = parent;
            }
            _ => break,
        }
    }
    let mut canonical = existing
        .canonicalize()
        .unwrap_or_else(|_| existing.to_path_buf());
    if !rest.is_empty() && !canonical.is_dir() {
        return Err(existing.to_path_buf());
    }
    for component in rest.into_iter().rev() {
        match component {
            Component::ParentDir => {
                canonical.pop();
            }
            Component::CurDir => {}
            other => canonical.push(other),
        }
    }
    Ok(canonical)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_and_dot_dot_name_the_same_input() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("trajectory.xml");
        std::fs::write(&input, "<x/>").unwrap();
        std::os::unix::fs::symlink(&input, dir.path().join("link.xml")).unwrap();
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        let mut plan = OutputPlan::new();
        plan.read(&input);
        for out in [
            input.clone(),
            dir.path().join("link.xml"),
            dir.path().join("sub/../trajectory.xml"),
            dir.path().join("new/../trajectory.xml"),
        ] {
            let e = plan.commit(&[("--out", out.clone(), b"toml")]).unwrap_err();
            assert!(
                e.to_string().contains("--force never overwrites an input"),
                "{}: {e}",
                out.display()
            );
        }
        assert_eq!(std::fs::read(&input).unwrap(), b"<x/>");
        plan.commit(&[("--out", dir.path().join("sub/ok.toml"), b"toml")])
            .unwrap();
    }

    #[test]
    fn folders_files_under_files_and_twice_the_same_file_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("a.txt");
        std::fs::write(&file, "a").unwrap();
        let mut plan = OutputPlan::new();
        plan.file("--json", dir.path());
        assert!(plan
            .check()
            .unwrap_err()
            .to_string()
            .contains("that is a folder"));
        let mut plan = OutputPlan::new();
        plan.file("--json", &file.join("x.json"));
        assert!(plan
            .check()
            .unwrap_err()
            .to_string()
            .contains("which is a file"));
        let mut plan = OutputPlan::new();
        plan.folder("--out", &file);
        assert!(plan
            .check()
            .unwrap_err()
            .to_string()
            .contains("not a folder"));
        let mut plan = OutputPlan::new();
        plan.file("--output", &dir.path().join("s.jsonl"))
            .file("--csv", &dir.path().join("./s.jsonl"));
        let e = plan.check().unwrap_err().to_string();
        assert!(
            e.starts_with("--csv ") && e.contains("the same file as --output"),
            "{e}"
        );
    }
}
