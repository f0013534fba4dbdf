//! Atomic file writing: a single file ([`write_atomic`]), several files all or none
//! ([`write_all_atomic`]) or a set of files in one directory ([`OutputSet`]).

use std::fs::{self, OpenOptions};
use std::io::Write;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use super::OutputError;

/// Distinguishes temp files of concurrent writes from the same process.
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Write `bytes` to `path` atomically.
///
/// Creates missing parent directories, writes a hidden temp file in the same directory
/// (`.NAME.PID.N.tmp`), fsyncs it, then renames it over the target, so readers see either the
/// old file or the complete new one. On any failure the temp file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    stage(path, bytes)?.commit()
}

/// Write several files, all or none: every file is first written to its temp file (as in
/// [`write_atomic`]), and only when all are written are they renamed over their targets. If
/// any temp file cannot be written, no target is touched and every temp file is removed.
/// (A rename in the same directory failing after the first succeeded is the one case that
/// leaves some targets new; the error names the file.)
pub fn write_all_atomic(files: &[(&Path, &[u8])]) -> Result<(), OutputError> {
    let mut staged = Vec::with_capacity(files.len());
    for (path, bytes) in files {
        match stage(path, bytes) {
            Ok(s) => staged.push(s),
            Err(e) => {
                staged.into_iter().for_each(Staged::discard);
                return Err(e);
            }
        }
    }
    let mut staged = staged.into_iter();
    while let Some(s) = staged.next() {
        if let Err(e) = s.commit() {
            staged.for_each(Staged::discard);
            return Err(e);
        }
    }
    Ok(())
}

/// A complete, fsynced temp file waiting to be renamed over its target.
struct Staged {
    tmp: PathBuf,
    path: PathBuf,
    parent: PathBuf,
}

/// Write `bytes` to a temp file next to `path` (creating the directory); on failure the temp
/// file is removed.
fn stage(path: &Path, bytes: &[u8]) -> Result<Staged, OutputError> {
    let file_name = path
        .file_name()
        .ok_or_else(|| OutputError::InvalidFileName {
            name: path.display().to_string(),
            reason: "the path has no file name",
        })?
        .to_string_lossy()
        .into_owned();
    if path.is_dir() {
        let e = std::io::Error::from(std::io::ErrorKind::IsADirectory);
        return Err(OutputError::io("write", path, e));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&parent)
        .map_err(|e| OutputError::io("create the directory for", path, e))?;
    let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = parent.join(format!(".{file_name}.{}.{n}.tmp", std::process::id()));
    let result = (|| {
        let mut f = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()
    })();
    let staged = Staged {
        tmp,
        path: path.to_path_buf(),
        parent,
    };
    match result {
        Ok(()) => Ok(staged),
        Err(e) => {
            staged.discard();
            Err(OutputError::io("write", path, e))
        }
    }
}

impl Staged {
    /// Rename the temp file over the target and persist the rename; on failure the temp file
    /// is removed.
    fn commit(self) -> Result<(), OutputError> {
        if let Err(e) = fs::rename(&self.tmp, &self.path) {
            let path = self.path.clone();
            self.discard();
            return Err(OutputError::io("write", &path, e));
        }
        // Persist the rename itself; not every file system supports syncing a directory.
        if let Ok(d) = fs::File::open(&self.parent) {
            let _ = d.sync_all();
        }
        Ok(())
    }

    /// Remove the temp file (it may not exist when opening it failed; nothing else to do if
    /// removal fails).
    fn discard(self) {
        let _ = fs::remove_file(&self.tmp);
    }
}

/// A set of output files prepared in memory, then committed together with [`OutputSet::commit`].
#[derive(Debug, Default, Clone)]
pub struct OutputSet {
    files: Vec<(String, Vec<u8>)>,
}

impl OutputSet {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a file (a relative name such as `static.csv` or `charts/dr.svg`). Adding a name again
    /// replaces its contents and keeps its original position.
    pub fn add(&mut self, file_name: &str, bytes: Vec<u8>) {
        match self.files.iter_mut().find(|(n, _)| n == file_name) {
            Some(entry) => entry.1 = bytes,
            None => self.files.push((file_name.to_string(), bytes)),
        }
    }

    /// The file names in the order they were added.
    pub fn names(&self) -> Vec<&str> {
        self.files.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// Every file as it would be written into `dir`, tagged with `flag` (the flag naming the
    /// folder), for [`super::OutputPlan::commit`]; the names are checked as in
    /// [`OutputSet::commit`].
    pub fn in_folder<'a>(
        &'a self,
        flag: &'a str,
        dir: &Path,
    ) -> Result<Vec<super::OutputFile<'a>>, OutputError> {
        self.files
            .iter()
            .map(|(name, bytes)| {
                check_name(name)?;
                Ok((flag, dir.join(name), bytes.as_slice()))
            })
            .collect()
    }

    /// Write every file into `dir` (created if missing), each atomically, in the order added.
    ///
    /// All names are checked before anything is written (no absolute paths, no `..`). If one
    /// write fails, files already written by this commit stay as complete files, no temp files
    /// remain, and the error names the failed file (and lists the written ones).
    /// Returns the written paths.
    pub fn commit(&self, dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
        for (name, _) in &self.files {
            check_name(name)?;
        }
        let mut written = Vec::with_capacity(self.files.len());
        for (name, bytes) in &self.files {
            let path = dir.join(name);
            if let Err(e) = write_atomic(&path, bytes) {
                if written.is_empty() {
                    return Err(e);
                }
                return Err(OutputError::PartialCommit {
                    written,
                    failed: Box::new(e),
                });
            }
            written.push(path);
        }
        Ok(written)
    }
}

/// Accept only plain relative names made of normal components.
fn check_name(name: &str) -> Result<(), OutputError> {
    let bad = |reason| {
        Err(OutputError::InvalidFileName {
            name: name.to_string(),
            reason,
        })
    };
    if name.is_empty() {
        return bad("the name is empty");
    }
    if name.ends_with('/') || name.ends_with(std::path::MAIN_SEPARATOR) {
        return bad("the name ends with a path separator");
    }
    if !Path::new(name)
        .components()
        .all(|c| matches!(c, Component::Normal(_)))
    {
        return bad("use a relative name inside the output directory, without '..' or '.'");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_checked() {
        assert!(check_name("static.csv").is_ok());
        assert!(check_name("charts/dr.svg").is_ok());
        for bad in ["", "/etc/passwd", "../x", "a/../b", "./a", "dir/"] {
            assert!(check_name(bad).is_err(), "{bad:?} accepted");
        }
    }

    #[test]
    fn add_replaces_same_name() {
        let mut set = OutputSet::new();
        set.add("a", b"1".to_vec());
        set.add("b", b"2".to_vec());
        set.add("a", b"3".to_vec());
        assert_eq!(set.names(), vec!["a", "b"]);
        assert_eq!(set.files[0].1, b"3");
    }

    #[test]
    fn error_message_names_path_and_hint() {
        let e = OutputError::io(
            "write",
            "reports/well-xx1/static.csv",
            std::io::Error::from(std::io::ErrorKind::PermissionDenied),
        );
        assert_eq!(
            e.to_string(),
            "cannot write reports/well-xx1/static.csv: permission denied; check the directory or write the report elsewhere"
        );
    }
}
