//! WITSML 1.4.1.1 data objects (the industry's XML exchange standard for well data): a reader
//! for `trajectory`, `wbGeometry`, `tubular`, `bhaRun` and `log` objects returning plain SI
//! data, and the joining of multi-part logs. It knows nothing of what the data is used for: the
//! measured-log adapter is [`crate::measured::witsml`], the importer a job of its own.
//!
//! The object type comes from the root element (file names carry no meaning); every value is
//! converted from its `uom` ([`uom`]); missing values (`nullValue`, −999.25, 32767) are NaN.
//! XML is parsed with roxmltree (a read-only DOM that keeps node positions, so every error
//! names the file, element, line and column).
//!
//! - `xml`, `text`, `error`, `source`: the document (WITSML 1.4.1.x, UTF-8 or UTF-16), its
//!   errors at file, element, line and column, and which object and item a value came from;
//! - [`uom`]: `uom` spellings to SI;
//! - `trajectory`, `geometry`, `tubular`: the survey, the casing programme and hole sections,
//!   the string and its bhaRuns;
//! - `log`: time- and depth-indexed logs (`log/columns`: the header, `log/rows`: the rows and
//!   missing values, `log/join`: the parts of a log joined on the index);
//! - `consistency`: the imported well checked across its objects ([`check_well`]);
//! - `bha_window`: the time window a string was in the hole ([`string_window`]).

mod bha_window;
mod consistency;
mod error;
mod geometry;
mod log;
mod source;
pub mod text;
mod trajectory;
mod tubular;
pub mod uom;
mod xml;

pub use bha_window::string_window;
pub use consistency::check_well;
pub use error::WitsmlError;
pub use geometry::{GeometrySection, WbGeometry};
pub use log::{join_logs, IndexKind, LogCurve, WitsmlLog, SENTINELS};
pub use source::{ItemPlace, ObjectSource};
pub use text::looks_like_xml;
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

/// Reads every WITSML object in `text` (the contents of `file`), in file order: a file holds
/// one or more objects of one type under its plural root (`<tubulars>` may hold several
/// `<tubular>`), or one `Other` for a root hotadvisor does not read.
pub fn parse_objects(file: &str, text: &str) -> Result<Vec<WitsmlObject>, WitsmlError> {
    let doc = xml::parse(file, text)?;
    let ctx = xml::Ctx { file, doc: &doc };
    type Reader = fn(&xml::Ctx, roxmltree::Node, &str) -> Result<WitsmlObject, WitsmlError>;
    let (singular, read): (&str, Reader) = match ctx.object_kind()? {
        ObjectKind::Trajectory => ("trajectory", |c, n, _| {
            Ok(WitsmlObject::Trajectory(trajectory::read_trajectory(c, n)?))
        }),
        ObjectKind::WbGeometry => ("wbGeometry", |c, n, _| {
            Ok(WitsmlObject::WbGeometry(geometry::read_geometry(c, n)?))
        }),
        ObjectKind::Tubular => ("tubular", |c, n, _| {
            Ok(WitsmlObject::Tubular(tubular::read_tubular(c, n)?))
        }),
        ObjectKind::BhaRun => ("bhaRun", |c, n, _| {
            Ok(WitsmlObject::BhaRun(tubular::read_bha_run(c, n)?))
        }),
        ObjectKind::Log => ("log", |c, n, text| {
            Ok(WitsmlObject::Log(log::read_log(c, n, text)?))
        }),
        ObjectKind::Other(name) => return Ok(vec![WitsmlObject::Other(name)]),
    };
    ctx.objects(singular)?
        .into_iter()
        .map(|node| read(&ctx, node, text))
        .collect()
}

/// Reads every WITSML object in the file at `path` (UTF-8, or UTF-16 with or without a byte
/// order mark, see [`text::decode`]).
pub fn read_objects(path: &Path) -> Result<Vec<WitsmlObject>, WitsmlError> {
    let bytes = crate::input_file::read_input(path).map_err(|source| WitsmlError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let file = path.display().to_string();
    let text = text::decode(&file, bytes)?;
    parse_objects(&file, &text)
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
        for object in read_objects(&path)? {
            match object {
                WitsmlObject::Trajectory(t) => set.trajectories.push(t),
                WitsmlObject::WbGeometry(g) => set.geometries.push(g),
                WitsmlObject::Tubular(t) => set.tubulars.push(t),
                WitsmlObject::BhaRun(b) => set.bha_runs.push(b),
                WitsmlObject::Log(l) => log_parts.push(l),
                WitsmlObject::Other(root) => set
                    .skipped
                    .push((name.clone(), format!("<{root}> not used"))),
            }
        }
    }
    set.logs = join_logs(log_parts)?;
    Ok(set)
}

/// Reads log files (the parts of one log, in any order) and joins them; every file must hold
/// WITSML `log` objects only, and together they must make exactly one log.
pub fn read_log_files(paths: &[PathBuf]) -> Result<WitsmlLog, WitsmlError> {
    let files: Vec<(String, Vec<WitsmlObject>)> = paths
        .iter()
        .map(|p| Ok((p.display().to_string(), read_objects(p)?)))
        .collect::<Result<_, WitsmlError>>()?;
    one_log(files)
}

/// The one log of WITSML `text` (the contents of `file`), its parts joined.
pub fn parse_log(file: &str, text: &str) -> Result<WitsmlLog, WitsmlError> {
    one_log(vec![(file.to_string(), parse_objects(file, text)?)])
}

/// The objects of `files` (file, its objects) as one log: each object a log, all parts of the
/// same log (log uid and well uid).
fn one_log(files: Vec<(String, Vec<WitsmlObject>)>) -> Result<WitsmlLog, WitsmlError> {
    let label = files
        .iter()
        .map(|(f, _)| f.as_str())
        .collect::<Vec<_>>()
        .join(", ");
    let mut parts = Vec::new();
    for (file, objects) in files {
        for object in objects {
            match object {
                WitsmlObject::Log(l) => parts.push(l),
                other => {
                    return Err(WitsmlError::File {
                        file,
                        message: format!(
                        "a WITSML {} object, not a log: a measured log must be a WITSML <logs> file",
                        object_name(&other)
                    ),
                    })
                }
            }
        }
    }
    let mut logs = join_logs(parts)?;
    if logs.len() != 1 {
        let names: Vec<String> = logs
            .iter()
            .map(|l| {
                format!(
                    "`{}` (uid {}, uidWell {}: {})",
                    l.name,
                    l.uid,
                    l.well_uid,
                    l.files.join(", ")
                )
            })
            .collect();
        let what = if logs.iter().all(|l| l.uid == logs[0].uid) {
            format!(
                "{} logs of the same uid {} whose uidWell differs, i.e. logs of different wells",
                logs.len(),
                logs[0].uid
            )
        } else {
            format!("{} different logs", logs.len())
        };
        return Err(WitsmlError::File {
            file: label,
            message: format!(
                "the files hold {what} ({}); give the parts of one log of one well",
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
