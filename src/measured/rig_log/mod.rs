//! The rig's surface time log as the well monitor reads it (MODEL.md Section 16): time, bit
//! depth, hole depth, hook load, surface rotary speed, surface torque, flow in, standpipe
//! pressure, and where logged the slips flag and the surface WOB, all SI, one value per row
//! (NaN = missing), from a CSV or LAS file or from the parts of one WITSML time log.
//!
//! - CSV through the one table reader ([`crate::table`]): `time` (ISO 8601, or a number in
//!   the header's time unit, default s), `bit_depth`, `hole_depth`, `hook_load`, `rpm`,
//!   `torque`, `flow`, `spp`, optional `in_slips` (1 = in slips) and `wob`, each with its unit
//!   as a suffix or in brackets (`bit_depth_m`, `hook_load_kN`, `flow_L_min`, `torque_kNm`,
//!   `spp_kPa`); a column the file lacks is a missing curve, never a guessed one.
//! - WITSML 1.4.1.1 time logs: the parts of one log in any order, or a folder (the time log
//!   with the most of these curves is used). Curves: bit depth `BITDEP`, `DBTM`, `Depth`;
//!   hole depth `MDEPTH`, `DMEA`; hook load `HKLD`, `HKLA`, `HKL`; rotary speed `SURF_RPM`,
//!   `RPM`; torque `TORQUE`, `TQA`; flow `FLOWIN`, `TFLO`; standpipe pressure `PUMP`, `SPPA`;
//!   slips `INSLIPS_STATUS`; WOB `WOB`, `SWOB`.
//! - LAS 1.2/2.0 time logs (`las`): the index curve `TIME` (or `ETIM`, `ETIME`, `TIM`) in
//!   seconds (or the `~C` unit: `S`, `MIN`, `H`), or as ISO 8601 date-times, and the curves
//!   by the WITSML mnemonics above, each in its `~C` unit; a `NULL` value is a missing sample
//!   of that curve alone.
//!
//! `follow` reads a growing CSV or LAS file by the lines appended since the last poll.
//!
//! Checks: a time going backwards inside one file or part is an error naming the file and
//! line (a repeated stamp is dropped, as at part boundaries); a part whose `uidWell` differs
//! from the others' is an error naming both wells.

mod csv;
pub mod follow;
mod las;
mod text;
mod time_order;

pub use follow::{FollowUpdate, RigLogFollower};

use super::error::MeasuredError;
use crate::units::QuantityKind;
use crate::witsml::{read_objects, IndexKind, WitsmlLog, WitsmlObject};
use std::path::{Path, PathBuf};
use text::TextLog;

/// A curve of the rig log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RigCurve {
    /// Bit depth (m MD).
    BitDepth,
    /// Hole depth (m MD).
    HoleDepth,
    /// Hook load (N).
    HookLoad,
    /// Surface rotary speed (rev/s).
    Rpm,
    /// Surface torque (N·m).
    Torque,
    /// Flow rate in (m³/s).
    Flow,
    /// Standpipe pressure (Pa).
    Spp,
    /// Slips flag (1 = in slips).
    InSlips,
    /// Surface weight on bit (N).
    Wob,
}

impl RigCurve {
    /// Every curve, in column order.
    pub const ALL: [RigCurve; 9] = [
        RigCurve::BitDepth,
        RigCurve::HoleDepth,
        RigCurve::HookLoad,
        RigCurve::Rpm,
        RigCurve::Torque,
        RigCurve::Flow,
        RigCurve::Spp,
        RigCurve::InSlips,
        RigCurve::Wob,
    ];

    /// The CSV column name (and the name in messages and JSON).
    pub fn name(self) -> &'static str {
        match self {
            RigCurve::BitDepth => "bit_depth",
            RigCurve::HoleDepth => "hole_depth",
            RigCurve::HookLoad => "hook_load",
            RigCurve::Rpm => "rpm",
            RigCurve::Torque => "torque",
            RigCurve::Flow => "flow",
            RigCurve::Spp => "spp",
            RigCurve::InSlips => "in_slips",
            RigCurve::Wob => "wob",
        }
    }

    /// The kind of quantity (its units), `None` for the slips flag.
    fn kind(self) -> Option<QuantityKind> {
        match self {
            RigCurve::BitDepth | RigCurve::HoleDepth => Some(QuantityKind::Length),
            RigCurve::HookLoad | RigCurve::Wob => Some(QuantityKind::Force),
            RigCurve::Rpm => Some(QuantityKind::Frequency),
            RigCurve::Torque => Some(QuantityKind::Torque),
            RigCurve::Flow => Some(QuantityKind::FlowRate),
            RigCurve::Spp => Some(QuantityKind::Pressure),
            RigCurve::InSlips => None,
        }
    }

    /// An SI value of this curve as text with its unit (`NaN` = missing).
    pub fn si_text(self, value: f64) -> String {
        if value.is_nan() {
            return "no value".to_string();
        }
        match self {
            RigCurve::BitDepth | RigCurve::HoleDepth => format!("{value:.2} m"),
            RigCurve::HookLoad | RigCurve::Wob => format!("{:.1} kN", value / 1e3),
            RigCurve::Rpm => format!("{:.1} rpm", value * 60.0),
            RigCurve::Torque => format!("{:.2} kN·m", value / 1e3),
            RigCurve::Flow => format!("{:.0} L/min", value * 6e4),
            RigCurve::Spp => format!("{:.0} kPa", value / 1e3),
            RigCurve::InSlips => format!("{value}"),
        }
    }

    /// WITSML and LAS mnemonics, in order of preference.
    fn mnemonics(self) -> &'static [&'static str] {
        match self {
            RigCurve::BitDepth => &crate::measured::witsml::BIT_DEPTH_CURVES,
            RigCurve::HoleDepth => &["MDEPTH", "DMEA"],
            RigCurve::HookLoad => &crate::measured::witsml::HOOK_LOAD_CURVES,
            RigCurve::Rpm => &["SURF_RPM", "RPM"],
            RigCurve::Torque => &["TORQUE", "TQA"],
            RigCurve::Flow => &["FLOWIN", "TFLO"],
            RigCurve::Spp => &["PUMP", "SPPA"],
            RigCurve::InSlips => &["INSLIPS_STATUS"],
            RigCurve::Wob => &["WOB", "SWOB"],
        }
    }

    /// CSV header aliases (without the unit).
    fn aliases(self) -> &'static [&'static str] {
        match self {
            RigCurve::BitDepth => &["bit_depth", "bit_md", "dbtm"],
            RigCurve::HoleDepth => &["hole_depth", "hole_md", "dmea"],
            RigCurve::HookLoad => &["hook_load", "hkld"],
            RigCurve::Rpm => &["rpm", "rotary_speed", "surf_rpm"],
            RigCurve::Torque => &["torque", "surface_torque"],
            RigCurve::Flow => &["flow", "flow_in", "flowin"],
            RigCurve::Spp => &["spp", "standpipe_pressure", "pump_pressure"],
            RigCurve::InSlips => &["in_slips", "slips"],
            RigCurve::Wob => &["wob", "surface_wob"],
        }
    }

    /// The unit of a CSV header that names none (`rpm` alone is rev/min).
    fn default_unit(self) -> Option<&'static str> {
        match self {
            RigCurve::Rpm => Some("rpm"),
            _ => None,
        }
    }
}

/// A rig time log (SI), rows in increasing time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RigLog {
    /// The file(s) it came from.
    pub files: Vec<String>,
    /// The WITSML well uid (empty for CSV and LAS).
    pub well_uid: String,
    /// Time of each row (s; since the Unix epoch for ISO 8601 and WITSML times).
    pub time_s: Vec<f64>,
    /// Per curve of [`RigCurve::ALL`]: its values, or `None` when the log lacks it.
    pub curves: [Option<Vec<f64>>; 9],
    /// Per curve the log has: the column or mnemonic it came from.
    pub sources: Vec<(RigCurve, String)>,
    /// Per row: (index in `files`, 1-based line).
    pub row_origin: Vec<(usize, u32)>,
    /// Rows dropped because their time repeated the previous row's.
    pub repeated_rows_dropped: usize,
}

impl RigLog {
    /// Rows.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// The values of `curve`, if the log has it.
    pub fn curve(&self, curve: RigCurve) -> Option<&[f64]> {
        self.curves[curve as usize].as_deref()
    }

    /// Value of `curve` at `row` (NaN when missing).
    pub fn value(&self, curve: RigCurve, row: usize) -> f64 {
        self.curve(curve).map_or(f64::NAN, |c| c[row])
    }

    /// "file, line N" of `row`.
    pub fn place(&self, row: usize) -> String {
        let (file, line) = self.row_origin[row];
        format!("{}, line {line}", self.files[file])
    }

    /// The source description, files comma separated.
    pub fn source(&self) -> String {
        self.files.join(", ")
    }

    /// Appends the rows `rows` of `other` (same curves; used while following a growing log).
    /// Rows not later than this log's last row are skipped.
    pub fn append_rows(&mut self, other: &RigLog, rows: std::ops::Range<usize>) {
        self.adopt(other);
        for row in rows {
            self.append_row(other, row);
        }
    }

    /// Takes `other`'s curves and files when this log has none yet, and its files it lacks.
    pub fn adopt(&mut self, other: &RigLog) {
        if self.files.is_empty() {
            self.files = other.files.clone();
            self.well_uid = other.well_uid.clone();
            self.sources = other.sources.clone();
            for (mine, theirs) in self.curves.iter_mut().zip(&other.curves) {
                *mine = theirs.as_ref().map(|_| Vec::new());
            }
        }
        for f in &other.files {
            if !self.files.contains(f) {
                self.files.push(f.clone());
            }
        }
    }

    /// Appends row `row` of `other` (same curves, its file already in `files`), unless it is
    /// not later than this log's last row.
    pub fn append_row(&mut self, other: &RigLog, row: usize) {
        let t = other.time_s[row];
        if self.time_s.last().is_some_and(|&last| t <= last) {
            return;
        }
        self.time_s.push(t);
        for (mine, theirs) in self.curves.iter_mut().zip(&other.curves) {
            if let Some(mine) = mine.as_mut() {
                mine.push(theirs.as_ref().map_or(f64::NAN, |c| c[row]));
            }
        }
        let (file, line) = other.row_origin[row];
        let file = self
            .files
            .iter()
            .position(|f| *f == other.files[file])
            .unwrap_or(0);
        self.row_origin.push((file, line));
    }
}

/// Reads a rig time log: one CSV or LAS file, WITSML files holding the parts of one time
/// log, or a folder of WITSML files (see the module documentation).
pub fn read_rig_log(paths: &[PathBuf]) -> Result<RigLog, MeasuredError> {
    let files = expand(paths)?;
    match files.as_slice() {
        [one] if !super::is_witsml(one) => {
            let text = read_text(one)?;
            Ok(TextLog::read(&text, one)?.1)
        }
        _ if files.iter().all(|p| super::is_witsml(p)) => read_witsml_parts(&files),
        _ => Err(MeasuredError::NoData {
            source_name: joined(&files),
            detail: "several files are read only as the parts of one WITSML time log; give one CSV or LAS file, or the WITSML parts or their folder".into(),
        }),
    }
}

/// The files of `paths`, a folder replaced by the XML files directly inside it (name order).
pub fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>, MeasuredError> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut inside: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|source| MeasuredError::Io {
                    path: p.clone(),
                    source,
                })?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.is_file() && crate::witsml::looks_like_xml(f))
                .collect();
            inside.sort();
            if inside.is_empty() {
                return Err(MeasuredError::NoData {
                    source_name: p.display().to_string(),
                    detail: "the folder holds no WITSML (XML) file".into(),
                });
            }
            out.extend(inside);
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

fn joined(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn read_text(path: &Path) -> Result<String, MeasuredError> {
    let bytes = crate::input_file::read_input(path).map_err(|source| MeasuredError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| MeasuredError::NotText {
        source_name: path.display().to_string(),
        offset: e.utf8_error().valid_up_to(),
    })
}

/// The WITSML time-log parts among `files` joined into the rig log: other objects and depth
/// logs are passed over; with several time logs, the one with the most rig curves is used.
fn read_witsml_parts(files: &[PathBuf]) -> Result<RigLog, MeasuredError> {
    let mut parts: Vec<WitsmlLog> = Vec::new();
    for path in files {
        for object in read_objects(path)? {
            if let WitsmlObject::Log(log) = object {
                if log.index_kind == IndexKind::Time {
                    check_part_order(&log)?;
                    parts.push(log);
                }
            }
        }
    }
    let Some(first) = parts.first() else {
        return Err(MeasuredError::NoData {
            source_name: joined(files),
            detail: "no WITSML time log (a <log> with indexType `date time`) among the files"
                .into(),
        });
    };
    let well = first.well_uid.clone();
    if let Some(other) = parts.iter().find(|p| p.well_uid != well) {
        return Err(MeasuredError::Row {
            place: other.files[0].clone(),
            message: format!(
                "a log part of well `{}`, while {} is of well `{well}`: give the parts of one well's log",
                other.well_uid, first.files[0]
            ),
        });
    }
    let logs = crate::witsml::join_logs(parts)?;
    let best = logs
        .iter()
        .max_by_key(|l| {
            let curves = RigCurve::ALL
                .iter()
                .filter(|c| c.mnemonics().iter().any(|m| l.curve(m).is_some()))
                .count();
            (curves, l.index.len())
        })
        .expect("at least one log");
    rig_log_of(best)
}

/// A time going backwards inside one part is an error (a repeated stamp is not).
fn check_part_order(log: &WitsmlLog) -> Result<(), MeasuredError> {
    match log.index.windows(2).position(|w| w[1] < w[0]) {
        Some(i) => Err(MeasuredError::Row {
            place: {
                let (file, line) = log.row_origin[i + 1];
                format!("{}, line {line}", log.files[file])
            },
            message: format!(
                "time {} goes back from the previous row's {} inside one part of log `{}`; expected rows in increasing time",
                crate::time::format_iso8601(log.index[i + 1]),
                crate::time::format_iso8601(log.index[i]),
                log.name
            ),
        }),
        None => Ok(()),
    }
}

/// A joined WITSML time log as a rig log.
pub fn rig_log_of(log: &WitsmlLog) -> Result<RigLog, MeasuredError> {
    let mut out = RigLog {
        files: log.files.clone(),
        well_uid: log.well_uid.clone(),
        time_s: log.index.clone(),
        row_origin: log.row_origin.clone(),
        repeated_rows_dropped: log.repeated_rows_dropped,
        ..RigLog::default()
    };
    for curve in RigCurve::ALL {
        let found = match curve.kind() {
            Some(kind) => log.curve_si(curve.mnemonics(), kind)?,
            None => curve
                .mnemonics()
                .iter()
                .find_map(|m| log.curve(m))
                .map(|c| (c.mnemonic.clone(), c.values.clone())),
        };
        if let Some((mnemonic, values)) = found {
            out.sources.push((curve, mnemonic));
            out.curves[curve as usize] = Some(values);
        }
    }
    Ok(out)
}

/// Parses a CSV rig log (see the module documentation); `source_name` names it in messages.
pub fn parse_rig_csv(text: &str, source_name: &str) -> Result<RigLog, MeasuredError> {
    let (layout, rows) = csv::CsvLayout::read(text, source_name)?;
    let mut out = layout.empty_log();
    layout.push_rows(&rows, None, &mut out)?;
    Ok(out)
}

/// Parses a LAS 1.2/2.0 rig time log (see the module documentation); `source_name` names it
/// in messages.
pub fn parse_rig_las(text: &str, source_name: &str) -> Result<RigLog, MeasuredError> {
    Ok(las::LasLayout::read(text, source_name)?.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_units_iso_times_and_missing_curves() {
        let text = "time,bit_depth_ft,hook_load_kN,rpm,flow_L_min\n\
                    2016-10-05T00:00:00Z,1000,800,60,0\n\
                    2016-10-05T00:00:10Z,1001,,0,600\n";
        let log = parse_rig_csv(text, "a.csv").unwrap();
        assert_eq!(log.len(), 2);
        assert_eq!(log.time_s[1] - log.time_s[0], 10.0);
        assert!((log.value(RigCurve::BitDepth, 0) - 304.8).abs() < 1e-9);
        assert_eq!(log.value(RigCurve::HookLoad, 0), 800e3);
        assert!(log.value(RigCurve::HookLoad, 1).is_nan());
        assert_eq!(log.value(RigCurve::Rpm, 0), 1.0);
        assert!((log.value(RigCurve::Flow, 1) - 0.01).abs() < 1e-12);
        assert!(log.curve(RigCurve::Torque).is_none());
    }

    #[test]
    fn time_going_back_names_the_line() {
        let text = "time_s,hook_load_kN\n0,800\n10,800\n5,800\n";
        let e = parse_rig_csv(text, "b.csv").unwrap_err().to_string();
        assert!(
            e.contains("b.csv, line 4") && e.contains("goes back"),
            "{e}"
        );
    }
}
