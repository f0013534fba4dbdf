//! Measured hook-load logs from CSV, read by the one table reader ([`crate::table`]): a
//! depth column (`md_<unit>`, `MD (ft)`), a time column (`time_<unit>`) and a hook-load column
//! (`hook_load_<unit>`), any order, any case, extra columns ignored, the unit from the header
//! suffix or brackets (any length, time or force unit of [`crate::units::catalog`]: `md_ft`,
//! `time_min`, `hook_load_klbf`, `hook_load_kip`, `hook_load_daN`, `hook_load_tonne` …).
//!
//! A row whose hook-load field or index field (the depth, else the time) is empty is skipped and counted in
//! [`MeasuredLog::skipped_rows`]; any other value that is not a finite number in range is an
//! error naming the line and column.

use super::error::MeasuredError;
use super::{valid_hook_load, LogFormat, MeasuredLog, MeasuredPoint};
use crate::table::{self, ColumnSpec};
use crate::units::QuantityKind;

/// The columns of a measured log: depth, time, hook load (values in m, s, N).
const COLUMNS: [ColumnSpec; 3] = [
    ColumnSpec {
        name: "depth",
        aliases: &["md"],
        kind: Some(QuantityKind::Length),
        unit: None,
        default_unit: None,
    },
    ColumnSpec {
        name: "time",
        aliases: &["time"],
        kind: Some(QuantityKind::Time),
        unit: None,
        default_unit: None,
    },
    ColumnSpec {
        name: "hook load",
        aliases: &["hook_load"],
        kind: Some(QuantityKind::Force),
        unit: None,
        default_unit: None,
    },
];

/// Parses a measured hook-load log from CSV text; `source_name` names it in messages.
///
/// Needs a hook-load column and a depth or time column (see the module documentation of
/// [`crate::measured`]); values are converted to m, s and N.
pub fn parse_csv(text: &str, source_name: &str) -> Result<MeasuredLog, MeasuredError> {
    let table = table::read(text, source_name, &COLUMNS).map_err(|e| match e {
        table::TableError::Empty { source_name, .. } => table::TableError::Empty {
            source_name,
            expected: "a depth column (md_m or md_ft) or a time column (time_s), and a hook-load column (hook_load_N, hook_load_kN or hook_load_klbf)".to_string(),
        },
        e => e,
    })?;
    let hook = table.require(2, "hook-load column `hook_load_N`, `hook_load_kN`, `hook_load_lbf` or `hook_load_klbf` (any force unit)")?;
    let depth = table.columns[0].as_ref();
    let time = table.columns[1].as_ref();
    if depth.is_none() && time.is_none() {
        return Err(table
            .missing("depth column (`md_m` or `md_ft`) and no time column (`time_s`, `time_min` or `time_h`)")
            .into());
    }
    let mut points = Vec::new();
    let mut skipped_rows = 0;
    for row in &table.rows {
        let md_m = depth.map(|c| table.number(row, c)).transpose()?.flatten();
        let time_s = time.map(|c| table.number(row, c)).transpose()?.flatten();
        let Some(hook_load_n) = table.number(row, hook)? else {
            skipped_rows += 1;
            continue;
        };
        // The index is the depth when there is a depth column, else the time.
        if super::index_missing(depth.is_some(), md_m, time_s) {
            skipped_rows += 1;
            continue;
        }
        if !valid_hook_load(hook_load_n) {
            return Err(table.invalid(row, hook, "a positive hook load").into());
        }
        if let (Some(md), Some(column)) = (md_m, depth) {
            if md < 0.0 {
                return Err(table.invalid(row, column, "a depth >= 0").into());
            }
        }
        points.push(MeasuredPoint {
            md_m,
            time_s,
            hook_load_n,
            line: row.line as u64,
        });
    }
    if points.is_empty() {
        return Err(MeasuredError::NoData {
            source_name: source_name.to_string(),
            detail: format!("all {skipped_rows} rows have an empty depth, time or hook-load field"),
        });
    }
    Ok(MeasuredLog {
        source: source_name.to_string(),
        format: LogFormat::Csv,
        points,
        skipped_rows,
        warnings: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_comments_and_empty_fields() {
        let text = "# log\nmd_ft,extra,hook_load_klbf\n1000,x,100\n\n2000,y,\n3000,z,110.5\n";
        let log = parse_csv(text, "t.csv").unwrap();
        assert_eq!(log.points.len(), 2);
        assert_eq!(log.skipped_rows, 1);
        assert!((log.points[0].md_m.unwrap() - 304.8).abs() < 1e-9);
        assert!((log.points[1].hook_load_n - 110.5 * 4_448.221_615_260_5).abs() < 1e-6);
        assert_eq!(log.points[1].line, 6);
    }

    #[test]
    fn every_force_unit_of_the_table_reads() {
        for (unit, newtons) in [
            ("kip", 4_448.221_615_260_5),
            ("daN", 10.0),
            ("tonne", 9_806.65),
        ] {
            let log = parse_csv(&format!("md_m,hook_load_{unit}\n100,2\n"), "t.csv").unwrap();
            assert_eq!(log.points[0].hook_load_n, 2.0 * newtons, "{unit}");
        }
    }

    #[test]
    fn errors_name_line_and_column() {
        let err = parse_csv("md_m,hook_load_kN\n100,1\n200,abc\n", "t.csv").unwrap_err();
        assert!(
            err.to_string()
                .contains("t.csv, line 3, column `hook_load_kN`"),
            "{err}"
        );
        let err = parse_csv("md_m,load\n100,1\n", "t.csv").unwrap_err();
        assert!(
            err.to_string().contains("line 1: no hook-load column"),
            "{err}"
        );
        let err = parse_csv("hook_load_N\n100\n", "t.csv").unwrap_err();
        assert!(err.to_string().contains("no depth column"), "{err}");
        let err = parse_csv("md_m,hook_load_N\n100,-5\n", "t.csv").unwrap_err();
        assert!(
            err.to_string()
                .contains("expected a positive hook load (newtons), found `-5`"),
            "{err}"
        );
        let err = parse_csv("md_m,hook_load_ton\n100,5\n", "t.csv").unwrap_err();
        assert!(
            err.to_string().contains("unit `ton` is not accepted"),
            "{err}"
        );
    }
}
