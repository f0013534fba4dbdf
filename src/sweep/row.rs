//! One sweep row: the point's inputs and the simulate metrics (or why the run failed), as a
//! JSON line and as CSV.

use super::SweepPoint;
use crate::analysis::RunMetrics;
use crate::dynamics::SimulationResult;
use crate::output::csv_field;
use serde::{Deserialize, Serialize};

/// One line of a sweep file after the header.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// Point index in the grid.
    pub index: usize,
    /// Stable point id.
    pub point_id: String,
    /// Friction scheme name.
    pub scheme: String,
    /// HOT amplitude (N).
    #[serde(rename = "amplitude_N")]
    pub amplitude_n: f64,
    /// HOT frequency (Hz).
    #[serde(rename = "frequency_Hz")]
    pub frequency_hz: f64,
    /// HOT placement from the bit (m).
    pub placement_m: f64,
    /// The metrics, when the run succeeded.
    #[serde(flatten)]
    pub metrics: Option<RunMetrics>,
    /// Why the run failed, when it did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

impl SweepRow {
    /// The row of `point` from the run's outcome. Non-finite metrics count as a failure.
    pub fn new(point: &SweepPoint, outcome: Result<SimulationResult, String>) -> SweepRow {
        let (metrics, error) = match outcome.map(|r| RunMetrics::of(&r)) {
            Ok(m) if m.is_finite() => (Some(m), None),
            Ok(_) => (
                None,
                Some("the run gave non-finite metrics (NaN or infinity)".to_string()),
            ),
            Err(e) => (None, Some(e)),
        };
        SweepRow {
            index: point.index,
            point_id: point.id.clone(),
            scheme: point.scheme.name().to_string(),
            amplitude_n: point.setting.amplitude_n,
            frequency_hz: point.setting.frequency_hz,
            placement_m: point.setting.placement_m,
            metrics,
            error,
        }
    }

    /// The JSON line (without the newline).
    pub fn to_line(&self) -> String {
        // Plain data with finite floats: serialisation cannot fail.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Parse one JSON line of a sweep file: the fields are those of [`csv_text`]'s header
    /// (an unknown field, a partial set of metrics or a missing point field is an error
    /// naming them), with exactly one of metrics and error.
    pub fn from_line(text: &str) -> Result<SweepRow, String> {
        let map: serde_json::Map<String, serde_json::Value> =
            serde_json::from_str(text).map_err(|e| format!("not a sweep row: {e}"))?;
        let names: Vec<&str> = CSV_HEADER.split(',').collect();
        let (point, rest) = names.split_at(POINT_FIELDS);
        let metrics = &rest[..METRIC_FIELDS];
        if let Some(k) = map.keys().find(|k| !names.contains(&k.as_str())) {
            return Err(format!(
                "unknown field `{k}` (a sweep row has the fields {CSV_HEADER})"
            ));
        }
        let absent = |keys: &[&str]| -> Vec<String> {
            keys.iter()
                .filter(|k| !map.contains_key(**k))
                .map(|k| format!("`{k}`"))
                .collect()
        };
        let missing_point = absent(point);
        if !missing_point.is_empty() {
            return Err(format!(
                "the row lacks the field(s) {}",
                missing_point.join(", ")
            ));
        }
        let missing_metrics = absent(metrics);
        if !missing_metrics.is_empty() && missing_metrics.len() < METRIC_FIELDS {
            return Err(format!(
                "partial metrics: the row lacks {}",
                missing_metrics.join(", ")
            ));
        }
        let row: SweepRow = serde_json::from_value(serde_json::Value::Object(map))
            .map_err(|e| format!("not a sweep row: {e}"))?;
        row.check()?;
        Ok(row)
    }

    /// Check a parsed row: exactly one of metrics and error.
    pub fn check(&self) -> Result<(), String> {
        match (&self.metrics, &self.error) {
            (Some(_), None) | (None, Some(_)) => Ok(()),
            (Some(_), Some(_)) => Err("the row has both metrics and an error".into()),
            (None, None) => Err("the row has neither complete metrics nor an error".into()),
        }
    }
}

/// Fields naming the point (index, id, scheme, amplitude, frequency, placement).
const POINT_FIELDS: usize = 6;
/// Fields of [`RunMetrics`].
const METRIC_FIELDS: usize = 15;

const CSV_HEADER: &str = "index,point_id,scheme,amplitude_N,frequency_Hz,placement_m,drag_reduction,propagation_m,propagation_above_m,propagation_below_m,hook_load_mean_N,hook_load_static_N,wob_mean_N,wob_amplitude_N,wob_fluctuation_ratio,stick_slip,dt_s,steps,nodes,duration_s,averaging_s,error";

/// CSV text of rows (header line, then one line per row in the given order; failed points
/// have empty metric cells and the message in `error`).
pub fn csv_text(rows: &[SweepRow]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for r in rows {
        let mut cells = vec![
            r.index.to_string(),
            r.point_id.clone(),
            csv_field(&r.scheme),
            r.amplitude_n.to_string(),
            r.frequency_hz.to_string(),
            r.placement_m.to_string(),
        ];
        match &r.metrics {
            Some(m) => cells.extend([
                m.drag_reduction.to_string(),
                m.propagation_m.to_string(),
                m.propagation_above_m.to_string(),
                m.propagation_below_m.to_string(),
                m.hook_load_mean_n.to_string(),
                m.hook_load_static_n.to_string(),
                m.wob_mean_n.to_string(),
                m.wob_amplitude_n.to_string(),
                m.wob_fluctuation_ratio.to_string(),
                m.stick_slip.to_string(),
                m.dt_s.to_string(),
                m.steps.to_string(),
                m.nodes.to_string(),
                m.duration_s.to_string(),
                m.averaging_s.to_string(),
            ]),
            None => cells.extend(std::iter::repeat_n(String::new(), METRIC_FIELDS)),
        }
        cells.push(r.error.as_deref().map(csv_field).unwrap_or_default());
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::FrictionScheme;
    use crate::scenario::HotSetting;

    fn failed() -> SweepRow {
        let p = SweepPoint::new(
            3,
            FrictionScheme::Dahl,
            HotSetting {
                amplitude_n: 1e4,
                frequency_hz: 12.5,
                placement_m: 9e3,
                further_placements_m: Default::default(),
            },
        );
        SweepRow::new(
            &p,
            Err("the HOT cannot go 9000 m from the bit, \"beyond\" the string".into()),
        )
    }

    #[test]
    fn error_rows_round_trip_and_csv_quotes() {
        let row = failed();
        let line = row.to_line();
        assert!(line.starts_with("{\"index\":3,"), "{line}");
        let back: SweepRow = serde_json::from_str(&line).unwrap();
        assert_eq!(back, row);
        assert!(back.check().is_ok());
        let csv = csv_text(&[row]);
        let fields = csv.lines().nth(1).unwrap();
        assert!(
            fields
                .ends_with("\"the HOT cannot go 9000 m from the bit, \"\"beyond\"\" the string\""),
            "{fields}"
        );
        assert_eq!(csv.lines().next().unwrap().split(',').count(), 22);
    }

    #[test]
    fn rows_without_metrics_or_error_are_refused() {
        let line = failed().to_line().replace(",\"error\":", ",\"note\":");
        let row: SweepRow = serde_json::from_str(&line).unwrap();
        assert!(row.check().is_err());
        let e = SweepRow::from_line(&line).unwrap_err();
        assert!(e.contains("unknown field `note`"), "{e}");
    }

    #[test]
    fn rows_need_every_point_field_and_all_or_no_metrics() {
        let good = failed().to_line();
        assert_eq!(SweepRow::from_line(&good).unwrap(), failed());
        let no_id = good.replace("\"point_id\"", "\"id\"");
        assert!(SweepRow::from_line(&no_id)
            .unwrap_err()
            .contains("unknown field `id`"));
        let partial = good.replace("{\"index\":3,", "{\"index\":3,\"dt_s\":0.001,");
        let e = SweepRow::from_line(&partial).unwrap_err();
        assert!(
            e.starts_with("partial metrics") && e.contains("`drag_reduction`"),
            "{e}"
        );
        let e = SweepRow::from_line("{\"index\":3}").unwrap_err();
        assert!(e.contains("`point_id`"), "{e}");
    }
}
