//! The WITSML importer: an editable scenario (TOML) from a well folder's trajectory,
//! wellbore geometry, tubular and bhaRun objects and its logs, with a comment at the top
//! saying what came from which file and what was assumed.
//!
//! - Survey: the trajectory's stations (MD, inclination, azimuth), in degrees.
//! - Casing: every wbGeometry section that is not open hole (riser, casing, liner) becomes a
//!   `[[wellbore.casing]]` (top, shoe, ID); the open-hole section's ID is the open-hole
//!   diameter (else the deepest casing's ID, stated).
//! - String: the tubular named by `tubular` (uid or name), or the one its bhaRun had in the
//!   hole at `at`; components bit end first (`sequence` 1 = bottom), the top one `"rest"`.
//!   A component without `wtPerLen` gets the plain-pipe steel mass from OD and ID (no tool
//!   joints or couplings: stated). The scenario needs a HOT: a 1 m `hot` section of the
//!   bottom component's size, mass and zero amplitude is put at the bit end (no effect on
//!   static hook loads, stated).
//! - Mud density: the flag, else the median non-zero `MWIN` of the logs, else an assumed
//!   1025 kg/m³ (seawater), stated. Block weight: the flag, else the empty-hook reading of the
//!   time log with the most hook-load readings (stated).

use super::error::WitsmlError;
use super::log::IndexKind;
use super::uom::UomQuantity;
use super::{Tubular, TubularComponent, WellObjects};
use crate::measured::bins::median;
use crate::measured::trips::empty_hook_reading_n;
use crate::measured::witsml::hook_load_curve;
use crate::time::format_iso8601;

/// Steel density assumed for a linear mass from OD and ID (kg/m³).
pub const STEEL_DENSITY_KG_PER_M3: f64 = 7850.0;
/// Mud density assumed when neither a flag nor a log gives one (kg/m³): seawater.
pub const SEAWATER_DENSITY_KG_PER_M3: f64 = 1025.0;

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
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The scenario (TOML).
    pub toml: String,
    /// One line per source or assumption (also the file's header comment).
    pub notes: Vec<String>,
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
    let (tubular, how) = choose_tubular(objects, &options.string, &options.names)?;
    let checked = super::consistency::check_well(trajectory, geometry, tubular)?;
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
    let mut toml = String::new();
    toml.push_str(&format!("name = \"{}\"\nunits = \"si\"\n\n[survey]\n# [MD m, inclination deg, azimuth deg] from the trajectory\nstations = [\n", options.name));
    for s in &trajectory.stations {
        toml.push_str(&format!(
            "    [{:.4}, {:.6}, {:.6}],\n",
            s.md_m,
            s.incl_rad.to_degrees(),
            s.azi_rad.to_degrees()
        ));
    }
    toml.push_str("]\n\n[wellbore]\n");
    let cased: Vec<_> = geometry.sections.iter().filter(|s| s.is_cased()).collect();
    let open = geometry.sections.iter().find(|s| !s.is_cased());
    let open_hole_m = match (open, cased.last()) {
        (Some(o), _) => o.id_m,
        (None, Some(c)) => {
            notes.push(format!("open hole: the wbGeometry has no open-hole section; its diameter is set to the deepest casing ID {:.4} m", c.id_m));
            c.id_m
        }
        (None, None) => {
            return Err(folder_error(
                objects,
                "the wbGeometry has no sections".into(),
            ))
        }
    };
    toml.push_str(&format!("open_hole_diameter = \"{open_hole_m:.6} m\"\nfriction_factor_cased = 0.25       # to calibrate\nfriction_factor_open_hole = 0.25   # to calibrate\n"));
    for c in &cased {
        toml.push_str(&format!(
            "\n[[wellbore.casing]]\nname = \"{} {:.3} in\"\ntop_md = \"{:.3} m\"\nshoe_md = \"{:.3} m\"\nid = \"{:.6} m\"\n",
            c.type_hole_casing,
            c.od_m.unwrap_or(c.id_m) / 0.0254,
            c.md_top_m,
            c.md_bottom_m,
            c.id_m
        ));
    }
    let (sections, string_notes) = string_tables(tubular)?;
    notes.extend(string_notes);
    toml.push_str(&sections);
    let mud = match options.mud_density_kg_per_m3 {
        Some(m) => {
            notes.push(format!(
                "mud density {m:.1} kg/m3: from {}",
                options.names.mud_density
            ));
            m
        }
        None => match log_mud_density(objects) {
            Some((m, file)) => {
                notes.push(format!(
                    "mud density {m:.1} kg/m3: median non-zero MWIN of {file}"
                ));
                m
            }
            None => {
                notes.push(format!("mud density {SEAWATER_DENSITY_KG_PER_M3} kg/m3: ASSUMED (seawater); no {} and no non-zero MWIN in the logs", options.names.mud_density));
                SEAWATER_DENSITY_KG_PER_M3
            }
        },
    };
    let block = match options.block_weight_n {
        Some(b) => {
            notes.push(format!(
                "block weight {:.1} kN: from {}",
                b * 1e-3,
                options.names.block_weight
            ));
            b
        }
        None => match log_block_weight(objects) {
            Some((b, file)) => {
                notes.push(format!("block weight {:.1} kN: the empty-hook reading (most common hook load) of {file}", b * 1e-3));
                b
            }
            None => {
                notes.push(format!(
                    "block weight 0: ASSUMED; no {} and no time log with a hook load",
                    options.names.block_weight
                ));
                0.0
            }
        },
    };
    let bit_md_m = tubular.length_m();
    toml.push_str(&format!(
        "\n[fluid]\nmud_density = \"{mud:.1} kg/m3\"\n\n[operation]\nbit_md = \"{bit_md_m:.3} m\"   # the tubular's length\nwob = 0\nrop = \"1 m/h\"\nblock_weight = \"{:.1} kN\"\n{}\n[hot]\n# No HOT in the imported string: the 1 m `hot` section at the bit end is a placeholder.\namplitude = 0\nfrequency = 16\nexcitation = \"external\"\n\n[friction]\nscheme = \"coulomb\"\ncoulomb_mu = 0.25\n",
        block * 1e-3,
        super::bha_window::string_window_line(&objects.bha_runs, &tubular.source.uid)
    ));
    let mut header = String::from(
        "# Imported from WITSML 1.4.1.1 by `hotadvisor import witsml`; edit freely.\n",
    );
    for n in &notes {
        header.push_str(&format!("# - {n}\n"));
    }
    header.push('\n');
    Ok(Imported {
        toml: header + &toml,
        notes,
    })
}

/// The `[[string]]` tables, bit end first, and the notes on what was assumed.
fn string_tables(tubular: &Tubular) -> Result<(String, Vec<String>), WitsmlError> {
    let mut notes = Vec::new();
    let mut text = String::from("\n# String from the bit up (tubular components by sequence).\n");
    let first = &tubular.components[0];
    let (first_mass, _) = linear_mass(first);
    text.push_str(&format!(
        "\n[[string]]\nname = \"HOT placeholder (none in the string)\"\nkind = \"hot\"\nlength = 1.0\nod = \"{:.6} m\"\nid = \"{:.6} m\"\nlinear_mass = {first_mass:.3}\n",
        first.od_m,
        first.id_m.unwrap_or(0.0)
    ));
    let last = tubular.components.len() - 1;
    // The placeholder's metre comes out of the longest component below the top one when that
    // is longer than 10 m, else out of the top ("rest") section.
    let shortened = (0..last)
        .filter(|&k| tubular.components[k].len_m > 10.0)
        .max_by(|&a, &b| {
            tubular.components[a]
                .len_m
                .total_cmp(&tubular.components[b].len_m)
        });
    notes.push(format!(
        "HOT: none in the string; a 1 m placeholder `hot` section of the bottom component's size and mass at the bit end, amplitude 0 (no effect on static hook loads), its metre taken from {}",
        match shortened {
            Some(k) => format!("{} (sequence {})", tubular.components[k].kind, tubular.components[k].sequence),
            None => "the top section".into(),
        }
    ));
    for (k, c) in tubular.components.iter().enumerate() {
        let (mass, assumed) = linear_mass(c);
        if assumed {
            notes.push(format!("{} (sequence {}): no wtPerLen; linear mass {mass:.2} kg/m ASSUMED from OD/ID at {STEEL_DENSITY_KG_PER_M3} kg/m3 (plain pipe: no tool joints or couplings)", c.kind, c.sequence));
        }
        let kind = section_kind(&c.kind);
        if kind == "other" {
            notes.push(format!("{} (sequence {}): written as kind \"other\" (its OD, ID, length and mass are kept; the kind only labels it)", c.kind, c.sequence));
        }
        let length = if k == last {
            format!("\"rest\"   # {:.3} m in the tubular", c.len_m)
        } else if Some(k) == shortened {
            format!(
                "{:.3}   # {:.3} m less the 1 m placeholder",
                c.len_m - 1.0,
                c.len_m
            )
        } else {
            format!("{:.3}", c.len_m)
        };
        let joint = c
            .joint_length_m
            .map_or(String::new(), |j| format!("joint_length = {j:.3}\n"));
        text.push_str(&format!(
            "\n[[string]]\nname = \"{} (sequence {})\"\nkind = \"{}\"\nlength = {length}\nod = \"{:.6} m\"\nid = \"{:.6} m\"\nlinear_mass = {mass:.3}\n{joint}",
            c.kind,
            c.sequence,
            kind,
            c.od_m,
            c.id_m.unwrap_or(0.0)
        ));
    }
    Ok((text, notes))
}

/// The scenario's section kind for a WITSML `typeTubularComp`.
fn section_kind(witsml: &str) -> &'static str {
    match witsml.to_ascii_lowercase().as_str() {
        "drill pipe" => "dp",
        "heavy weight drill pipe" | "hwdp" => "hwdp",
        "drill collar" | "non-magnetic drill collar" => "dc",
        "bit" => "bit",
        "jar" => "jar",
        "stabilizer" | "near bit stabilizer" => "stabilizer",
        "mwd tool" | "lwd tool" | "mwd" | "lwd" => "mwd",
        "mud motor" | "motor" => "motor",
        _ => "other",
    }
}

/// The component's linear mass (kg/m) and whether it was assumed from OD/ID (the reader
/// checked the ID is below the OD).
fn linear_mass(c: &TubularComponent) -> (f64, bool) {
    if let Some(w) = c.wt_per_len_kg_per_m.filter(|w| *w > 0.0) {
        return (w, false);
    }
    let id = c.id_m.unwrap_or(0.0);
    let area = std::f64::consts::PI / 4.0 * (c.od_m * c.od_m - id * id);
    (STEEL_DENSITY_KG_PER_M3 * area, true)
}

fn choose_tubular<'a>(
    objects: &'a WellObjects,
    choice: &StringChoice,
    names: &OptionNames,
) -> Result<(&'a Tubular, String), WitsmlError> {
    let list = || {
        objects
            .tubulars
            .iter()
            .map(|t| format!("{} `{}`", t.source.uid, t.name))
            .collect::<Vec<_>>()
            .join(", ")
    };
    // The one tubular of this uid (else of this name): several are an error, never the
    // first in file order.
    let find = |id: &str, named_by: &str| -> Result<&'a Tubular, WitsmlError> {
        let by_uid: Vec<&Tubular> = objects
            .tubulars
            .iter()
            .filter(|t| t.source.uid == id)
            .collect();
        let found = if by_uid.is_empty() {
            objects.tubulars.iter().filter(|t| t.name == id).collect()
        } else {
            by_uid
        };
        match found.as_slice() {
            [one] => Ok(one),
            [] => Err(folder_error(
                objects,
                format!("no tubular with uid or name `{id}` ({named_by}); the folder has: {}", list()),
            )),
            several => Err(folder_error(
                objects,
                format!(
                    "{} tubulars have uid or name `{id}` ({named_by}): {}; give each tubular its own uid",
                    several.len(),
                    several
                        .iter()
                        .map(|t| format!("`{}` in {}", t.name, t.source.file))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )),
        }
    };
    match choice {
        StringChoice::Tubular(id) => {
            find(id, names.tubular).map(|t| (t, format!("named by {}", names.tubular)))
        }
        StringChoice::Only => match objects.tubulars.as_slice() {
            [t] => Ok((t, "the folder's only tubular".into())),
            [] => Err(folder_error(
                objects,
                "no WITSML tubular object in the folder".into(),
            )),
            _ => Err(folder_error(
                objects,
                format!(
                    "{} tubulars ({}); pick one with {}{}",
                    objects.tubulars.len(),
                    list(),
                    names.tubular,
                    if objects.bha_runs.iter().any(|r| r.start_s.is_some()) {
                        format!(" or {} (the bhaRun in the hole then)", names.at)
                    } else {
                        format!(
                            " (the folder has no bhaRun with a start time, so {} cannot choose)",
                            names.at.split(' ').next().unwrap_or(names.at)
                        )
                    }
                ),
            )),
        },
        StringChoice::At(time_s) => {
            let mut runs: Vec<_> = objects
                .bha_runs
                .iter()
                .filter(|r| r.start_s.is_some())
                .collect();
            runs.sort_by(|a, b| {
                a.start_s
                    .unwrap_or(0.0)
                    .total_cmp(&b.start_s.unwrap_or(0.0))
            });
            let at = format_iso8601(*time_s);
            let run = runs
                .iter()
                .enumerate()
                .filter(|(k, r)| {
                    let start = r.start_s.unwrap_or(f64::INFINITY);
                    let end = r
                        .stop_s
                        .or_else(|| runs.get(k + 1).and_then(|n| n.start_s))
                        .unwrap_or(f64::INFINITY);
                    start <= *time_s && *time_s < end
                })
                .map(|(_, r)| *r)
                .next_back()
                .ok_or_else(|| {
                    let spans: Vec<String> = runs
                        .iter()
                        .map(|r| {
                            format!(
                                "{} from {}",
                                r.name,
                                format_iso8601(r.start_s.unwrap_or(0.0))
                            )
                        })
                        .collect();
                    folder_error(
                        objects,
                        format!(
                            "{at} falls in no bhaRun (runs: {})",
                            if spans.is_empty() {
                                "none with a dTimStart".into()
                            } else {
                                spans.join(", ")
                            }
                        ),
                    )
                })?;
            let tubular = find(
                &run.tubular_uid,
                &format!(
                    "the tubular uidRef of bhaRun `{}` in {}, in the hole at {at}",
                    run.name, run.source.file
                ),
            )?;
            Ok((
                tubular,
                format!(
                    "in the hole at {at} (bhaRun `{}`, {}, from {})",
                    run.name,
                    run.source.file,
                    format_iso8601(run.start_s.unwrap_or(0.0))
                ),
            ))
        }
    }
}

fn log_mud_density(objects: &WellObjects) -> Option<(f64, String)> {
    objects.logs.iter().find_map(|l| {
        let (_, values) = l.curve_si(&["MWIN"], UomQuantity::Density).ok()??;
        let mut nonzero: Vec<f64> = values
            .into_iter()
            .filter(|v| v.is_finite() && *v > 0.0)
            .collect();
        (!nonzero.is_empty()).then(|| (median(&mut nonzero), l.files.join(", ")))
    })
}

fn log_block_weight(objects: &WellObjects) -> Option<(f64, String)> {
    objects
        .logs
        .iter()
        .filter(|l| l.index_kind == IndexKind::Time)
        .filter_map(|l| {
            let (_, hook) = hook_load_curve(l).ok()?;
            let n = hook.iter().filter(|h| h.is_finite()).count();
            Some((
                n,
                empty_hook_reading_n(&hook)?,
                format!("log `{}` ({})", l.name, l.files.join(", ")),
            ))
        })
        .max_by_key(|(n, _, _)| *n)
        .map(|(_, b, f)| (b, f))
}
