//! Where a setting's value came from (issue 14), so an error it causes later (a fixed time
//! step above the stability bound, found only when the mesh is built) points at the line and
//! key of the scenario file, or at the flag, whichever gave the value.

use super::Location;

/// The source of one setting's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    /// Not given: the built-in default.
    Default,
    /// A key of the scenario file.
    File {
        /// The file and the key's line.
        location: Location,
        /// The dotted key, e.g. `dynamics.dt`.
        key: &'static str,
    },
    /// A command-line flag.
    Flag {
        /// The flag, e.g. `--dt`.
        flag: &'static str,
        /// Its value as given.
        value: String,
    },
}

impl Origin {
    /// What to change: `file_fix` for a file key, `flag_fix` of the flag's name (as the caller
    /// named it) for a flag, `default_fix` when the value was not given.
    pub fn fix(
        &self,
        file_fix: &str,
        flag_fix: impl FnOnce(&str) -> String,
        default_fix: &str,
    ) -> String {
        match self {
            Origin::Default => default_fix.to_string(),
            Origin::File { .. } => file_fix.to_string(),
            Origin::Flag { flag, .. } => flag_fix(flag),
        }
    }
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Origin::Default => f.write_str("the default"),
            Origin::File { location, key } => write!(f, "{location}: {key}"),
            Origin::Flag { flag, value } => write!(f, "{flag} {value}"),
        }
    }
}
