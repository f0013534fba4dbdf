//! The tornado of MODEL.md 10.1 from the report's bar chart: one slot per unknown, largest
//! swing first, the DR with the unknown at each end of its range (the others at base), and
//! the base DR as a line.

use crate::optimize::UnknownSwing;
use crate::report::{BarChart, Marker};

/// The tornado of `swings` (largest first) around `base_dr` (fractions; the chart in %).
pub fn tornado_chart(title: &str, swings: &[UnknownSwing], base_dr: f64) -> BarChart {
    let mut bar = BarChart::new(title, "DR (%)");
    bar.x_label = "unknown, largest swing first".into();
    bar.categories = swings
        .iter()
        .map(|s| super::wording::unknown_words(s.low.unknown).to_string())
        .collect();
    let pct = |f: fn(&UnknownSwing) -> f64| swings.iter().map(|s| 100.0 * f(s)).collect();
    bar.groups = vec![
        ("at its low end".to_string(), pct(|s| s.dr_low)),
        ("at its high end".to_string(), pct(|s| s.dr_high)),
    ];
    bar.horizontal_markers = vec![Marker::new(
        100.0 * base_dr,
        &format!("base {:.1} %", 100.0 * base_dr),
    )];
    bar.height = 420;
    bar
}
