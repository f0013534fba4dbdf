//! Loading a scenario: the file read whole (bounded, see [`crate::input_file`]), parsed as
//! the file format ([`super::file`]), checked into a [`Scenario`] ([`super::checks`]), and each
//! `[[variant]]` merged into the base and checked as a full scenario ([`super::variant`]).

use super::checks::{from_raw, parse};
use super::error::{Location, ScenarioError};
use super::model::Scenario;
use super::variant::variants_of;
use std::path::Path;

impl Scenario {
    /// Load and check a scenario file.
    pub fn from_path(path: &Path) -> Result<Scenario, ScenarioError> {
        let text = crate::input_file::read_input(path).map_err(|source| ScenarioError::Read {
            file: path.to_path_buf(),
            source,
        })?;
        let text = String::from_utf8(text).map_err(|e| ScenarioError::Syntax {
            location: Location { file: path.to_path_buf(), line: None, column: None },
            message: format!("the file is not UTF-8 text (invalid byte at offset {}): is this really a scenario TOML file?", e.utf8_error().valid_up_to()),
        })?;
        Scenario::from_text(&text, path)
    }

    /// Parse and check scenario text; `path` names it in messages and anchors relative paths.
    pub fn from_text(text: &str, path: &Path) -> Result<Scenario, ScenarioError> {
        let raw = parse(text, path)?;
        let mut scenario = from_raw(&raw, text, path)?;
        scenario.variants = variants_of(&raw, &scenario.name, text, path)?;
        Ok(scenario)
    }
}
