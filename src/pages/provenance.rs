//! What every report records so a result can be reproduced: tool version, scenario file
//! and hash, every effective parameter, and the tortuosity added to the survey (MODEL.md
//! 2.1; null when off).

use crate::scenario::Scenario;
use serde_json::{json, Value};

/// Provenance block for JSON exports and report footers.
pub fn provenance(scenario: &Scenario) -> Value {
    json!({
        "tool": "hotadvisor",
        "tool_version": env!("CARGO_PKG_VERSION"),
        "scenario_name": scenario.name,
        "scenario_file": scenario.file.as_ref().map(|p| p.display().to_string()),
        "scenario_sha256": scenario.sha256,
        "effective_parameters": serde_json::to_value(scenario).unwrap_or(Value::Null),
        "survey_stations": scenario.survey_as_given.stations().len(),
        "tortuosity": scenario.tortuosity,
    })
}

/// One-line provenance for HTML footers and CSV comments.
pub fn provenance_line(scenario: &Scenario) -> String {
    format!(
        "hotadvisor {} · scenario {} · sha256 {}",
        env!("CARGO_PKG_VERSION"),
        scenario
            .file
            .as_ref()
            .map_or_else(|| scenario.name.clone(), |p| p.display().to_string()),
        &scenario.sha256
    )
}
