//! The WITSML import job: an editable scenario (TOML) from a well folder's trajectory,
//! wellbore geometry, tubular and bhaRun objects (read by [`crate::witsml`]) and its logs,
//! with a comment at the top saying what came from which file and what was assumed. The file
//! is written through the one scenario writer ([`crate::scenario::writer`]); every assumed
//! value comes from [`crate::scenario::defaults`].
//!
//! - Survey and casing ([`geometry`]): the trajectory's stations (MD, inclination, azimuth),
//!   in degrees; every wbGeometry section that is not open hole (riser, casing, liner) becomes
//!   a `[[wellbore.casing]]` (top, shoe, ID); the open-hole section's ID is the open-hole
//!   diameter (else the deepest casing's ID, stated).
//! - String ([`choose`], [`string`]): the tubular named by `tubular` (uid or name), or the one
//!   its bhaRun had in the hole at `at`; components bit end first (`sequence` 1 = bottom), the
//!   top one `"rest"`. A component without `wtPerLen` gets the plain-pipe steel mass from OD
//!   and ID (no tool joints or couplings: stated). The scenario needs a HOT: a 1 m `hot`
//!   section of the bottom component's size, mass and zero amplitude is put at the bit end (no
//!   effect on static hook loads, stated).
//! - Mud density and block weight ([`logs`], [`operation`]): the flag, else the median
//!   non-zero `MWIN` of the logs, else an assumed 1025 kg/m³ (seawater), stated; the flag,
//!   else the empty-hook reading of the time log with the most hook-load readings (stated).

mod choose;
mod geometry;
mod logs;
mod operation;
mod string;

use crate::scenario::writer::{text, ScenarioWriter, WriteError};
use crate::witsml::{WellObjects, WitsmlError};

/// Which string to import.
#[derive(Debug, Clone, PartialEq)]
pub enum StringChoice {
    /// The tubular with this uid or name.
    Tubular(String),
    /// The tubular whose bhaRun was in the hole at this time (s since the Unix epoch).
    At(f64),
    /// The only tubular of the folder.
    Only,
}

/// What the importer is told beyond the folder.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportOptions {
    /// Scenario name.
    pub name: String,
    /// Which string.
    pub string: StringChoice,
    /// Mud density (kg/m³), if given.
    pub mud_density_kg_per_m3: Option<f64>,
    /// Block weight (N), if given.
    pub block_weight_n: Option<f64>,
    /// How the caller names these options, for the file's notes and the errors.
    pub names: OptionNames,
}

/// How the caller names the import options (the command line: its flags), so the notes and
/// errors tell the user what to give without the library knowing the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OptionNames {
    /// The choice of a tubular by uid or name (`--tubular ID`).
    pub tubular: &'static str,
    /// The choice of the tubular in the hole at a time (`--at TIME`).
    pub at: &'static str,
    /// The mud density (`--mud-density`).
    pub mud_density: &'static str,
    /// The block weight (`--block-weight`).
    pub block_weight: &'static str,
}

/// The scenario text and what it was made from.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The scenario (TOML).
    pub toml: String,
    /// One line per source or assumption (also the file's header comment).
    pub notes: Vec<String>,
    /// The file as written, key by key ([`ScenarioWriter::written_values`]): what reading the
    /// file back must give.
    pub written: Vec<(String, toml::Value)>,
}

/// The one object of a kind in the folder; a folder error saying `none` when there is none,
/// or `many(found)` when there are several.
fn only_one<'a, T>(
    objects: &WellObjects,
    found: &'a [T],
    none: &str,
    many: impl FnOnce(&[T]) -> String,
) -> Result<&'a T, WitsmlError> {
    match found {
        [one] => Ok(one),
        [] => Err(folder_error(objects, none.to_string())),
        several => Err(folder_error(objects, many(several))),
    }
}

/// An error about the folder as a whole, listing the files it did not read.
fn folder_error(objects: &WellObjects, message: String) -> WitsmlError {
    let skipped = if objects.skipped.is_empty() {
        String::new()
    } else {
        let list: Vec<String> = objects
            .skipped
            .iter()
            .map(|(f, why)| format!("{f}: {why}"))
            .collect();
        format!(" (files not read: {})", list.join("; "))
    };
    WitsmlError::File {
        file: objects.dir.display().to_string(),
        message: format!("{message}{skipped}"),
    }
}

/// Builds the scenario (see the module documentation).
pub fn import_scenario(
    objects: &WellObjects,
    options: &ImportOptions,
) -> Result<Imported, WitsmlError> {
    let trajectory = only_one(
        objects,
        &objects.trajectories,
        "no WITSML trajectory object in the folder",
        |many| {
            format!(
                "{} trajectory objects ({}); keep one in the folder",
                many.len(),
                many.iter()
                    .map(|t| t.source.file.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        },
    )?;
    let geometry = only_one(
        objects,
        &objects.geometries,
        "no WITSML wbGeometry object in the folder (the casing programme)",
        |many| format!("{} wbGeometry objects; keep one in the folder", many.len()),
    )?;
    let (tubular, how) = choose::choose_tubular(objects, &options.string, &options.names)?;
    let checked = crate::witsml::check_well(trajectory, geometry, tubular)?;
    let mut notes = vec![
        format!(
            "survey: {} (trajectory uid {}, {} stations, azimuth {})",
            trajectory.source.file,
            trajectory.source.uid,
            trajectory.stations.len(),
            trajectory
                .azi_ref
                .as_deref()
                .unwrap_or("reference not given")
        ),
        format!(
            "casing: {} (wbGeometry uid {})",
            geometry.source.file, geometry.source.uid
        ),
        format!(
            "string: {} (tubular uid {}, `{}`), {how}",
            tubular.source.file, tubular.source.uid, tubular.name
        ),
    ];
    notes.extend(checked);
    notes.extend(
        objects
            .logs
            .iter()
            .flat_map(|l| l.warnings.iter().map(|w| format!("log: {w}"))),
    );
    let mut writer = ScenarioWriter::new();
    writer
        .root()
        .key("name", text(&options.name))
        .key("units", text("si"));
    geometry::write_survey(&mut writer, trajectory);
    let (open_hole_m, open_hole_note) = geometry::open_hole_m(geometry)
        .ok_or_else(|| folder_error(objects, "the wbGeometry has no sections".into()))?;
    notes.extend(open_hole_note);
    let unwritable = |e: WriteError| folder_error(objects, e.to_string());
    geometry::write_wellbore(&mut writer, geometry, open_hole_m).map_err(unwritable)?;
    notes.extend(string::write_string(&mut writer, tubular).map_err(unwritable)?);
    let mud = logs::mud_density(objects, options);
    let block = logs::block_weight(objects, options);
    notes.extend([mud.note.clone(), block.note.clone()]);
    operation::write_run_tables(&mut writer, objects, tubular, &mud, &block);
    let mut header =
        String::from("Imported from WITSML 1.4.1.1 by `hotadvisor import witsml`; edit freely.\n");
    for n in &notes {
        header.push_str(&format!("- {n}\n"));
    }
    writer.header(&header);
    Ok(Imported {
        toml: writer.finish(),
        notes,
        written: writer.written_values(),
    })
}
