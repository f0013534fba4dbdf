//! The joining of a log split over several files (its parts: same well and log `uid`) on its
//! index: rows of all parts in increasing index, the rows of one index value merged into one,
//! curves matched by mnemonic.

use super::{index_text, LogCurve, WitsmlLog};
use crate::witsml::error::WitsmlError;

/// A row of a part: (position of the part, row in it).
type PartRow = (usize, usize);

/// Joins the parts of each log (same well and log `uid`) on the index: rows of all parts in
/// increasing index, a row whose index equals the previous row's dropped. Curves are matched
/// by mnemonic (the column order may differ between parts); a curve missing from a part is
/// missing (NaN) on its rows. Logs come back in the order of their first file.
pub fn join_logs(parts: Vec<WitsmlLog>) -> Result<Vec<WitsmlLog>, WitsmlError> {
    let mut groups: Vec<Vec<WitsmlLog>> = Vec::new();
    for part in parts {
        match groups
            .iter_mut()
            .find(|g| g[0].uid == part.uid && g[0].well_uid == part.well_uid)
        {
            Some(g) => g.push(part),
            None => groups.push(vec![part]),
        }
    }
    groups.into_iter().map(join_group).collect()
}

/// The parts of one log joined into one (see [`join_logs`]).
fn join_group(mut parts: Vec<WitsmlLog>) -> Result<WitsmlLog, WitsmlError> {
    parts.sort_by(|a, b| {
        let first = |l: &WitsmlLog| l.index.first().copied().unwrap_or(f64::INFINITY);
        first(a).total_cmp(&first(b))
    });
    let files: Vec<String> = parts.iter().map(|p| p.files[0].clone()).collect();
    check_same_index(&parts, &files)?;
    let mnemonics = curve_units(&parts, &files)?;
    let order = rows_in_index_order(&parts);
    let groups = same_index_groups(&parts, &order);
    let curves = mnemonics
        .into_iter()
        .map(|(mnemonic, unit)| merged_curve(&parts, &files, &groups, mnemonic, unit))
        .collect::<Result<Vec<_>, _>>()?;
    let kept: Vec<PartRow> = groups.iter().map(|g| g[0]).collect();
    let head = &parts[0];
    Ok(WitsmlLog {
        files,
        uid: head.uid.clone(),
        name: head.name.clone(),
        well_uid: head.well_uid.clone(),
        index_kind: head.index_kind,
        index_mnemonic: head.index_mnemonic.clone(),
        index: kept.iter().map(|&(p, r)| parts[p].index[r]).collect(),
        curves,
        row_origin: kept
            .iter()
            .map(|&(p, r)| (p, parts[p].row_origin[r].1))
            .collect(),
        repeated_rows_dropped: order.len() - groups.len(),
        warnings: parts
            .iter()
            .flat_map(|p| p.warnings.iter().cloned())
            .collect(),
    })
}

/// Refuses parts (from `files`) whose index kind or index curve differs from the first's.
fn check_same_index(parts: &[WitsmlLog], files: &[String]) -> Result<(), WitsmlError> {
    let head = &parts[0];
    for p in &parts[1..] {
        if p.index_kind != head.index_kind || p.index_mnemonic != head.index_mnemonic {
            return Err(WitsmlError::File {
                file: files.join(", "),
                message: format!(
                    "parts of log `{}` (uid {}) have different indexes",
                    head.name, head.uid
                ),
            });
        }
    }
    Ok(())
}

/// Every curve of the parts (from `files`) as (mnemonic, unit), in the order first met; an
/// error for a curve whose unit differs between parts.
fn curve_units(
    parts: &[WitsmlLog],
    files: &[String],
) -> Result<Vec<(String, String)>, WitsmlError> {
    let mut mnemonics: Vec<(String, String)> = Vec::new();
    for p in parts {
        for c in &p.curves {
            match mnemonics.iter().find(|(m, _)| *m == c.mnemonic) {
                Some((_, unit)) if *unit != c.unit => {
                    return Err(WitsmlError::File {
                        file: files.join(", "),
                        message: format!(
                            "curve {} of log `{}` is in `{unit}` in one part and `{}` in another",
                            c.mnemonic, parts[0].name, c.unit
                        ),
                    })
                }
                Some(_) => {}
                None => mnemonics.push((c.mnemonic.clone(), c.unit.clone())),
            }
        }
    }
    Ok(mnemonics)
}

/// Every row of the parts, in increasing index (rows of one index value in part order).
fn rows_in_index_order(parts: &[WitsmlLog]) -> Vec<PartRow> {
    let mut order: Vec<PartRow> = parts
        .iter()
        .enumerate()
        .flat_map(|(p, l)| (0..l.index.len()).map(move |r| (p, r)))
        .collect();
    order.sort_by(|a, b| parts[a.0].index[a.1].total_cmp(&parts[b.0].index[b.1]));
    order
}

/// The rows of `order` (in increasing index) cut into runs of one index value: each becomes
/// one row of the joined log.
fn same_index_groups<'a>(parts: &[WitsmlLog], order: &'a [PartRow]) -> Vec<&'a [PartRow]> {
    let at = |&(p, r): &PartRow| parts[p].index[r];
    let mut groups: Vec<&[PartRow]> = Vec::new();
    let mut rest = order;
    while let Some(first) = rest.first() {
        let n = rest.iter().take_while(|row| at(row) == at(first)).count();
        groups.push(&rest[..n]);
        rest = &rest[n..];
    }
    groups
}

/// Curve `mnemonic` (in `unit`) on the joined rows `groups`: per row the reading of the parts
/// that have one (NaN when none). A curve's readings on the rows of one index value must agree
/// (missing ones aside); values that differ are refused, never resolved by file order.
fn merged_curve(
    parts: &[WitsmlLog],
    files: &[String],
    groups: &[&[PartRow]],
    mnemonic: String,
    unit: String,
) -> Result<LogCurve, WitsmlError> {
    let head = &parts[0];
    let per_part: Vec<Option<&LogCurve>> = parts.iter().map(|p| p.curve(&mnemonic)).collect();
    let value = |&(p, r): &PartRow| per_part[p].map_or(f64::NAN, |c| c.values[r]);
    let mut values = Vec::with_capacity(groups.len());
    for group in groups {
        let readings: Vec<&PartRow> = group.iter().filter(|row| !value(row).is_nan()).collect();
        if let Some(b) = readings.iter().find(|row| value(row) != value(readings[0])) {
            let a = readings[0];
            let place = |&(p, r): &PartRow| format!("{}:{}", files[p], parts[p].row_origin[r].1);
            return Err(WitsmlError::File {
                file: files.join(", "),
                message: format!(
                    "log `{}`: the rows at {} ({}) give curve {mnemonic} as {} at {} and {} at {}; which is right is not known: remove one of the rows",
                    head.name,
                    index_text(head.index_kind, parts[a.0].index[a.1]),
                    head.index_mnemonic,
                    value(a),
                    place(a),
                    value(b),
                    place(b)
                ),
            });
        }
        values.push(readings.first().map_or(f64::NAN, |row| value(row)));
    }
    Ok(LogCurve {
        mnemonic,
        unit,
        values,
    })
}
