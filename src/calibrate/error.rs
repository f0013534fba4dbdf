//! Errors of the friction calibration (MODEL.md Section 12).

use std::path::PathBuf;

/// Everything that can go wrong while reading lab data or fitting a friction law to it.
///
/// File errors name the source (a path or the name given to a `parse_*` function), the 1-based
/// line and the column, and say what was expected there.
#[derive(Debug, thiserror::Error)]
pub enum CalibrationError {
    /// A lab file could not be read from disk.
    #[error("cannot read lab data file `{path}`: {source}")]
    Io {
        /// The file that could not be read.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },

    /// The lab table breaks the table rules: header, columns, units, row width, values (see
    /// [`crate::table::TableError`]).
    #[error(transparent)]
    Table(#[from] crate::table::TableError),

    /// A point handed to a fit directly (not read from a file) has an invalid value.
    #[error("point {index} (0-based), field `{field}`: expected {expected}, found {value}")]
    InvalidPoint {
        /// 0-based index of the point in the slice passed to the fit.
        index: usize,
        /// The struct field's name.
        field: &'static str,
        /// What the field must hold.
        expected: &'static str,
        /// The value found.
        value: f64,
    },

    /// Fewer points (or distinct abscissae) than free parameters.
    #[error("too few points to fit {law}: {parameters} free parameters need at least {needed} points with distinct {abscissa}, got {got}")]
    TooFewPoints {
        /// The law being fitted.
        law: &'static str,
        /// Number of free parameters.
        parameters: usize,
        /// Number of distinct abscissae required.
        needed: usize,
        /// Number of distinct abscissae found.
        got: usize,
        /// What must be distinct (e.g. "velocities").
        abscissa: &'static str,
    },

    /// A fit option is out of range (e.g. a non-positive starting value).
    #[error("invalid fit option `{option}`: expected {expected}, found {value}")]
    InvalidOption {
        /// The option's name.
        option: &'static str,
        /// What the option must hold.
        expected: &'static str,
        /// The value found.
        value: f64,
    },

    /// The optimizer failed or found no finite optimum.
    #[error("the {law} fit failed: {message}")]
    Optimizer {
        /// The law being fitted.
        law: &'static str,
        /// What went wrong.
        message: String,
    },
}

/// Check that every `(field, value)` of point `index` is positive and finite
/// ([`CalibrationError::InvalidPoint`] otherwise).
pub(crate) fn check_positive_fields(
    index: usize,
    fields: &[(&'static str, f64)],
) -> Result<(), CalibrationError> {
    match fields
        .iter()
        .find(|(_, value)| !(value.is_finite() && *value > 0.0))
    {
        Some(&(field, value)) => Err(CalibrationError::InvalidPoint {
            index,
            field,
            expected: "a positive finite number",
            value,
        }),
        None => Ok(()),
    }
}

impl From<crate::solve::SolveError> for CalibrationError {
    /// A minimiser failure is the fit's optimizer failing (the message names the method).
    fn from(e: crate::solve::SolveError) -> Self {
        CalibrationError::Optimizer {
            law: crate::solve::SolveError::METHOD,
            message: e.to_string(),
        }
    }
}
