//! WITSML 1.4.1.1 data objects (the industry's XML exchange standard for well data): a reader
//! for `trajectory`, `wbGeometry`, `tubular`, `bhaRun` and `log` objects returning plain SI
//! data, the joining of multi-part logs, trip segmentation of a time log, and the importer
//! that writes an editable scenario.
//!
//! The object type comes from the root element (file names carry no meaning); every value is
//! converted from its `uom` ([`uom`]); missing values (`nullValue`, −999.25, 32767) are NaN.
//! XML is parsed with roxmltree (a read-only DOM that keeps node positions, so every error
//! names the file, element, line and column).

mod bha_window;
mod error;
mod geometry;
pub mod import;
mod log;
pub mod measured;
mod source;
mod time;
mod trajectory;
mod tubular;
pub mod uom;
mod xml;

pub use bha_window::string_window;
pub use error::WitsmlError;
pub use geometry::{GeometrySection, WbGeometry};
pub use log::{join_logs, IndexKind, LogCurve, WitsmlLog, SENTINELS};
pub use source::ObjectSource;
pub use time::{format_iso8601, parse_iso8601_s};
pub use trajectory::{Trajectory, TrajectoryStation};
pub use tubular::{BhaRun, Tubular, TubularComponent};
pub use xml::ObjectKind;

use std::path::{Path, PathBuf};

/// One WITSML object read from a file.
#[derive(Debug, Clone, PartialEq)]
pub enum WitsmlObject {
    /// A trajectory.
    Trajectory(Trajectory),
    /// A wellbore geometry.
    WbGeometry(WbGeometry),
    /// A tubular.
    Tubular(Tubular),
    /// A BHA run.
    BhaRun(BhaRun),
    /// One part of a log (join the parts with [`join_logs`]).
    Log(WitsmlLog),
    /// Another object type, not read (its root element name).
    Other(String),
}

/// Reads the WITSML object in `text` (the contents of `file`).
pub fn parse_object(file: &str, text: &str) -> Result<WitsmlObject, WitsmlError> {
    let doc = xml::parse(file, text)?;
    let ctx = xml::Ctx { file, doc: &doc };
    Ok(match ctx.object_kind()? {
        ObjectKind::Trajectory => WitsmlObject::Trajectory(trajectory::read_trajectory(&ctx)?),
        ObjectKind::WbGeometry => WitsmlObject::WbGeometry(geometry::read_geometry(&ctx)?),
        ObjectKind::Tubular => WitsmlObject::Tubular(tubular::read_tubular(&ctx)?),
        ObjectKind::BhaRun => WitsmlObject::BhaRun(tubular::read_bha_run(&ctx)?),
        ObjectKind::Log => WitsmlObject::Log(log::read_log(&ctx, text)?),
        ObjectKind::Other(name) => WitsmlObject::Other(name),
    })
}

/// Reads the WITSML object in the file at `path`.
pub fn read_object(path: &Path) -> Result<WitsmlObject, WitsmlError> {
    let text = read_text(path)?;
    parse_object(&path.display().to_string(), &text)
}

fn read_text(path: &Path) -> Result<String, WitsmlError> {
    let bytes = std::fs::read(path).map_err(|source| WitsmlError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| WitsmlError::NotXml {
        file: path.display().to_string(),
        line: 1,
        column: 1,
        message: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// Whether a file's first non-blank character is `<` (an XML file), read from its start.
pub fn looks_like_xml(path: &Path) -> bool {
    use std::io::Read;
    let mut head = [0u8; 256];
    let n = std::fs::File::open(path)
        .and_then(|mut f| f.read(&mut head))
        .unwrap_or(0);
    let text = String::from_utf8_lossy(&head[..n]);
    text.trim_start_matches('\u{feff}')
        .trim_start()
        .starts_with('<')
}

/// Every object of a well folder, by type; logs joined.
#[derive(Debug, Clone, Default)]
pub struct WellObjects {
    /// The folder read.
    pub dir: PathBuf,
    /// Trajectories.
    pub trajectories: Vec<Trajectory>,
    /// Wellbore geometries.
    pub geometries: Vec<WbGeometry>,
    /// Tubulars.
    pub tubulars: Vec<Tubular>,
    /// BHA runs.
    pub bha_runs: Vec<BhaRun>,
    /// Logs, each joined from its parts.
    pub logs: Vec<WitsmlLog>,
    /// Files not read: (file, why), e.g. another object type or not XML.
    pub skipped: Vec<(String, String)>,
}

/// Reads every file directly inside `dir` (sub-folders are not entered) whose contents start
/// with `<`; other files are listed in `skipped`. Files are visited in name order, so the
/// result does not depend on the file system's listing order.
pub fn read_well_dir(dir: &Path) -> Result<WellObjects, WitsmlError> {
    let io = |source| WitsmlError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    paths.sort();
    let mut set = WellObjects {
        dir: dir.to_path_buf(),
        ..WellObjects::default()
    };
    let mut log_parts = Vec::new();
    for path in paths {
        let name = path.display().to_string();
        if !looks_like_xml(&path) {
            set.skipped.push((name, "not XML".into()));
            continue;
        }
        match read_object(&path)? {
            WitsmlObject::Trajectory(t) => set.trajectories.push(t),
            WitsmlObject::WbGeometry(g) => set.geometries.push(g),
            WitsmlObject::Tubular(t) => set.tubulars.push(t),
            WitsmlObject::BhaRun(b) => set.bha_runs.push(b),
            WitsmlObject::Log(l) => log_parts.push(l),
            WitsmlObject::Other(root) => set.skipped.push((name, format!("<{root}> not used"))),
        }
    }
    set.logs = join_logs(log_parts)?;
    Ok(set)
}

/// Reads log files (the parts of one log, in any order) and joins them; every file must be a
/// WITSML `log`, and together they must make exactly one log.
pub fn read_log_files(paths: &[PathBuf]) -> Result<WitsmlLog, WitsmlError> {
    let mut parts = Vec::new();
    for path in paths {
        match read_object(path)? {
            WitsmlObject::Log(l) => parts.push(l),
            other => {
                return Err(WitsmlError::File {
                    file: path.display().to_string(),
                    message: format!(
                    "a WITSML {} object, not a log: a measured log must be a WITSML <logs> file",
                    object_name(&other)
                ),
                })
            }
        }
    }
    let mut logs = join_logs(parts)?;
    if logs.len() != 1 {
        let names: Vec<String> = logs
            .iter()
            .map(|l| format!("`{}` (uid {}: {})", l.name, l.uid, l.files.join(", ")))
            .collect();
        return Err(WitsmlError::File {
            file: paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", "),
            message: format!(
                "the files hold {} different logs ({}); give the parts of one log",
                logs.len(),
                names.join("; ")
            ),
        });
    }
    Ok(logs.remove(0))
}

fn object_name(o: &WitsmlObject) -> String {
    match o {
        WitsmlObject::Trajectory(_) => "trajectory".into(),
        WitsmlObject::WbGeometry(_) => "wbGeometry".into(),
        WitsmlObject::Tubular(_) => "tubular".into(),
        WitsmlObject::BhaRun(_) => "bhaRun".into(),
        WitsmlObject::Log(_) => "log".into(),
        WitsmlObject::Other(root) => format!("<{root}>"),
    }
}
