//! The tornados of MODEL.md 10.1 from the report's bar chart: one slot per unknown, largest
//! swing of DR first, the figure with the unknown at each end of its range (the others at
//! base), and the base as a line: one of DR, one of the slide margin.

use crate::optimize::UnknownSwing;
use crate::report::{BarChart, Marker};

/// A tornado of `swings` (largest first): the figure `ends` gives at each end, shown × `scale`
/// on the `y_label` axis, around `base` (× `scale` too) labelled `base_label`.
fn tornado(
    title: &str,
    y_label: &str,
    swings: &[UnknownSwing],
    ends: fn(&UnknownSwing) -> (f64, f64),
    base: (f64, &str),
    scale: f64,
) -> BarChart {
    let mut bar = BarChart::new(title, y_label);
    bar.x_label = "unknown, largest swing of DR first".into();
    bar.categories = swings
        .iter()
        .map(|s| super::wording::unknown_words(s.low.unknown).to_string())
        .collect();
    let low = swings.iter().map(|s| scale * ends(s).0).collect();
    let high = swings.iter().map(|s| scale * ends(s).1).collect();
    bar.groups = vec![
        ("at its low end".to_string(), low),
        ("at its high end".to_string(), high),
    ];
    bar.horizontal_markers = vec![Marker::new(scale * base.0, base.1)];
    bar.height = 420;
    bar
}

/// The tornado of DR over `swings` (largest first) around `base_dr` (fractions; the chart
/// in %).
pub fn tornado_chart(title: &str, swings: &[UnknownSwing], base_dr: f64) -> BarChart {
    let label = format!("base {:.1} %", 100.0 * base_dr);
    let ends = |s: &UnknownSwing| (s.dr_low, s.dr_high);
    tornado(title, "DR (%)", swings, ends, (base_dr, &label), 100.0)
}

/// The tornado of the slide margin over `swings` around `base_margin_n` (N; the chart in
/// kN).
pub fn slide_margin_tornado(title: &str, swings: &[UnknownSwing], base_margin_n: f64) -> BarChart {
    let label = format!("base {:.1} kN", base_margin_n / 1e3);
    let ends = |s: &UnknownSwing| (s.slide_margin_low_n, s.slide_margin_high_n);
    let base = (base_margin_n, label.as_str());
    tornado(title, "slide margin (kN)", swings, ends, base, 1e-3)
}
