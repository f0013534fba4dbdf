//! Which tubular of the folder becomes the imported string: the one named by uid or name, the
//! one whose bhaRun was in the hole at a time, or the folder's only one; every other case is
//! an error listing what the folder has.

use super::{folder_error, OptionNames, StringChoice};
use crate::time::format_iso8601;
use crate::witsml::{BhaRun, Tubular, WellObjects, WitsmlError};

/// The tubular `choice` names and how it was chosen (for the scenario's notes).
pub(super) fn choose_tubular<'a>(
    objects: &'a WellObjects,
    choice: &StringChoice,
    names: &OptionNames,
) -> Result<(&'a Tubular, String), WitsmlError> {
    match choice {
        StringChoice::Tubular(id) => find_tubular(objects, id, names.tubular)
            .map(|t| (t, format!("named by {}", names.tubular))),
        StringChoice::Only => only_tubular(objects, names),
        StringChoice::At(time_s) => tubular_at(objects, *time_s),
    }
}

/// The folder's tubulars as "uid `name`", comma separated, for messages.
fn tubular_list(objects: &WellObjects) -> String {
    objects
        .tubulars
        .iter()
        .map(|t| format!("{} `{}`", t.source.uid, t.name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The one tubular of uid `id` (else of name `id`), `named_by` saying where `id` came from:
/// several are an error, never the first in file order.
fn find_tubular<'a>(
    objects: &'a WellObjects,
    id: &str,
    named_by: &str,
) -> Result<&'a Tubular, WitsmlError> {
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
            format!(
                "no tubular with uid or name `{id}` ({named_by}); the folder has: {}",
                tubular_list(objects)
            ),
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
}

/// The folder's only tubular; an error for none, or for several (naming the options that
/// pick one).
fn only_tubular<'a>(
    objects: &'a WellObjects,
    names: &OptionNames,
) -> Result<(&'a Tubular, String), WitsmlError> {
    match objects.tubulars.as_slice() {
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
                tubular_list(objects),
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
    }
}

/// The tubular of the bhaRun in the hole at `time_s` (s since the Unix epoch), and how it was
/// chosen.
fn tubular_at(objects: &WellObjects, time_s: f64) -> Result<(&Tubular, String), WitsmlError> {
    let at = format_iso8601(time_s);
    let run = run_at(objects, time_s, &at)?;
    let tubular = find_tubular(
        objects,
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

/// The last bhaRun (by start time) in the hole at `time_s` (s since the Unix epoch, `at` as
/// written): from its start to its stop, else to the next run's start; an error listing the
/// runs when none is.
fn run_at<'a>(objects: &'a WellObjects, time_s: f64, at: &str) -> Result<&'a BhaRun, WitsmlError> {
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
    runs.iter()
        .enumerate()
        .filter(|(k, r)| {
            let start = r.start_s.unwrap_or(f64::INFINITY);
            let end = r
                .stop_s
                .or_else(|| runs.get(k + 1).and_then(|n| n.start_s))
                .unwrap_or(f64::INFINITY);
            start <= time_s && time_s < end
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
        })
}
