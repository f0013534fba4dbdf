//! Errors of the survey module (MODEL.md Section 2, "Survey").
//!
//! Every error says where it happened: the source name (a file name, or `stations` for a
//! station list built in code), and where it applies the 1-based line (as an editor counts),
//! the column name and the 0-based station index.

use std::fmt;

/// Where in the survey input an error was found (MODEL.md Section 2); lines are 1-based,
/// station indices 0-based.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// Source name: the file name given to [`super::parse_csv`] / [`super::read_csv`], or
    /// `stations` for stations passed to [`super::Survey::new`].
    pub file: String,
    /// 1-based line number in the file, when the error comes from a file.
    pub line: Option<usize>,
    /// Column name exactly as written in the header, when one column is at fault.
    pub column: Option<String>,
    /// 0-based station index (data row index for a file), when one station is at fault.
    pub station: Option<usize>,
}

impl Location {
    /// A location naming only the source (MODEL.md Section 2).
    pub fn source(file: &str) -> Location {
        Location {
            file: file.to_string(),
            line: None,
            column: None,
            station: None,
        }
    }

    /// This location at a 1-based line (MODEL.md Section 2).
    pub fn with_line(mut self, line: usize) -> Location {
        self.line = Some(line);
        self
    }

    /// This location in a named column (MODEL.md Section 2).
    pub fn with_column(mut self, column: &str) -> Location {
        self.column = Some(column.to_string());
        self
    }

    /// This location at a 0-based station index (MODEL.md Section 2).
    pub fn with_station(mut self, station: usize) -> Location {
        self.station = Some(station);
        self
    }
}

impl fmt::Display for Location {
    /// `volve.csv, line 12, column `inc_deg`` or `stations: station 3` (the station index is
    /// shown only when there is no line number).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        match (self.line, self.station) {
            (Some(line), _) => write!(f, ", line {line}")?,
            (None, Some(station)) => write!(f, " station {station}")?,
            (None, None) => {}
        }
        if let Some(column) = &self.column {
            write!(f, ", column `{column}`")?;
        }
        Ok(())
    }
}

/// Everything that can go wrong reading or validating a survey (MODEL.md Section 2).
#[derive(thiserror::Error, Debug)]
pub enum SurveyError {
    /// The file could not be read.
    #[error("{at}: cannot read the file: {cause}")]
    Io {
        /// The file.
        at: Box<Location>,
        /// The operating-system error.
        #[source]
        cause: std::io::Error,
    },
    /// The file is not UTF-8 text (binary data or another encoding).
    #[error("{at}: the file is not UTF-8 text (invalid byte sequence); save it as UTF-8 CSV")]
    InvalidUtf8 {
        /// The file and the line of the first invalid byte.
        at: Box<Location>,
    },
    /// The file holds no header row: it is empty, or blank lines and `#` comments only.
    #[error("{at}: the file is empty (no header row; only blank lines or `#` comments)")]
    Empty {
        /// The file.
        at: Box<Location>,
    },
    /// A header row but no data rows.
    #[error("{at}: the header is there but no survey stations follow it")]
    NoStations {
        /// The file and the header line.
        at: Box<Location>,
    },
    /// The header lacks a required column.
    #[error("{at}: missing column(s) {missing}; found columns {found}")]
    MissingColumns {
        /// The file and the header line.
        at: Box<Location>,
        /// Which columns are missing and the names accepted for each.
        missing: String,
        /// The header's columns as written.
        found: String,
    },
    /// The table breaks the table rules: duplicate column, unit, row width, a field that is
    /// not a number, malformed CSV (see [`crate::table::TableError`]).
    #[error("{error}")]
    Table {
        /// The file and, when known, the line.
        at: Box<Location>,
        /// What is wrong, with file, line and column.
        #[source]
        error: crate::table::TableError,
    },
    /// Fewer than two stations.
    #[error("{at}: a survey needs at least 2 stations, found {count}")]
    TooFewStations {
        /// The source.
        at: Box<Location>,
        /// The number of stations given.
        count: usize,
    },
    /// A station value is NaN or infinite.
    #[error("{at}: {quantity} must be a finite number, found {value}")]
    NonFinite {
        /// The source and the station.
        at: Box<Location>,
        /// `measured depth`, `inclination` or `azimuth`.
        quantity: &'static str,
        /// The value found.
        value: f64,
    },
    /// A negative measured depth.
    #[error("{at}: measured depth must be ≥ 0 m, found {} m", short(*.md_m))]
    NegativeMd {
        /// The source and the station.
        at: Box<Location>,
        /// The MD found, m.
        md_m: f64,
    },
    /// MD does not increase strictly from one station to the next.
    #[error(
        "{at}: measured depth must increase strictly, but station {} is at {} m and station {station} at {} m",
        .station.saturating_sub(1), short(*.previous_md_m), short(*.md_m)
    )]
    MdNotIncreasing {
        /// The source and the later station.
        at: Box<Location>,
        /// 0-based index of the later station (the earlier one is `station - 1`).
        station: usize,
        /// MD of the earlier station, m.
        previous_md_m: f64,
        /// MD of the later station, m.
        md_m: f64,
    },
    /// An inclination outside 0–180°.
    #[error("{at}: inclination must be within 0–180°, found {}°", short(*.inclination_deg))]
    InclinationOutOfRange {
        /// The source and the station.
        at: Box<Location>,
        /// The inclination found, degrees.
        inclination_deg: f64,
    },
    /// Two consecutive stations point in opposite directions: no circular arc joins them.
    #[error(
        "{at}: the dogleg from station {} to station {station} is {}°, a reversal: no minimum-curvature arc is defined",
        .station.saturating_sub(1), short(*.dogleg_deg)
    )]
    Reversal {
        /// The source and the later station.
        at: Box<Location>,
        /// 0-based index of the later station.
        station: usize,
        /// The dogleg angle, degrees.
        dogleg_deg: f64,
    },
}

impl SurveyError {
    /// Where the error happened: file, line, column, station (MODEL.md Section 2).
    pub fn location(&self) -> &Location {
        match self {
            SurveyError::Io { at, .. }
            | SurveyError::InvalidUtf8 { at }
            | SurveyError::Empty { at }
            | SurveyError::NoStations { at }
            | SurveyError::MissingColumns { at, .. }
            | SurveyError::Table { at, .. }
            | SurveyError::TooFewStations { at, .. }
            | SurveyError::NonFinite { at, .. }
            | SurveyError::NegativeMd { at, .. }
            | SurveyError::MdNotIncreasing { at, .. }
            | SurveyError::InclinationOutOfRange { at, .. }
            | SurveyError::Reversal { at, .. } => at.as_ref(),
        }
    }
}

impl SurveyError {
    /// A table-reader error of `file`, located at its line.
    pub(crate) fn table(file: &Location, error: crate::table::TableError) -> SurveyError {
        let at = match error.line() {
            Some(line) => file.clone().with_line(line),
            None => file.clone(),
        };
        SurveyError::Table {
            at: Box::new(at),
            error,
        }
    }
}

/// A number for a message: at most 6 decimals, trailing zeros dropped (`190`, `3500.5`).
fn short(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}
