//! Grouped bar charts (e.g. candidate BHAs side by side).

use plotters::prelude::*;
use plotters::series::DashedLineSeries;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::svg_util::{
    chart_err, chart_frame, clamp_size, clean_text, draw_boxed_label, format_tick, hex,
    insert_desc, no_data_text, ok, text_width, tick_label_len, Extent, FONT, MARKER_COLOURS,
    PALETTE,
};
use super::{Marker, ReportError};

const MARGIN: u32 = 14;
const X_LABEL_AREA: u32 = 50;
const CAPTION_HEIGHT: u32 = 34;

/// A grouped bar chart rendered with [`BarChart::to_svg`]: one slot per category, one bar
/// per group inside each slot, one legend entry per group.
///
/// Example: categories are candidate BHAs, groups are metrics such as "DR (%)" for two
/// flow rates. NaN values are drawn as `n/a`. Category names too long for their slot are
/// shortened with `…` on the chart (the `<desc>` keeps them whole).
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Title above the chart.
    pub title: String,
    /// X axis label (may be empty).
    pub x_label: String,
    /// Y axis label, with units.
    pub y_label: String,
    /// Category names along x.
    pub categories: Vec<String>,
    /// `(group name, one value per category)`; missing values count as NaN.
    pub groups: Vec<(String, Vec<f64>)>,
    /// Horizontal reference lines (e.g. a required minimum).
    pub horizontal_markers: Vec<Marker>,
    /// Print each value above its bar when there is room (default true).
    pub show_values: bool,
    /// Width in pixels (clamped to 320..=8000).
    pub width: u32,
    /// Height in pixels (clamped to 220..=8000).
    pub height: u32,
}

impl BarChart {
    /// An empty 900×500 bar chart.
    pub fn new(title: &str, y_label: &str) -> Self {
        BarChart {
            title: title.to_string(),
            x_label: String::new(),
            y_label: y_label.to_string(),
            categories: Vec::new(),
            groups: Vec::new(),
            horizontal_markers: Vec::new(),
            show_values: true,
            width: 900,
            height: 500,
        }
    }

    fn value(&self, g: usize, c: usize) -> f64 {
        self.groups[g]
            .1
            .get(c)
            .copied()
            .filter(|v| ok(*v))
            .unwrap_or(f64::NAN)
    }

    /// Render to a standalone SVG document. Never panics; no categories gives a framed
    /// chart saying "no data".
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let title = clean_text(&self.title);
        let (w, h) = clamp_size(self.width, self.height);
        let n = self
            .groups
            .iter()
            .map(|g| g.1.len())
            .chain(std::iter::once(self.categories.len()))
            .max()
            .unwrap_or(0);
        let ng = self.groups.len();
        let names: Vec<String> = (0..n)
            .map(|i| match self.categories.get(i) {
                Some(c) => clean_text(c),
                None => format!("#{}", i + 1),
            })
            .collect();
        let mut ve = Extent::default();
        ve.add(0.0);
        for g in 0..ng {
            for c in 0..n {
                ve.add(self.value(g, c));
            }
        }
        for m in &self.horizontal_markers {
            ve.add(m.at);
        }
        let (lo, hi) = ve.range(0.0);
        let span = hi - lo;
        let lo = if lo < 0.0 { lo - 0.05 * span } else { lo };
        let caption = if title.is_empty() { 0 } else { CAPTION_HEIGHT };
        let plot_h = h.saturating_sub(2 * MARGIN + caption + X_LABEL_AREA).max(1) as f64;
        // Headroom so the bars stay below the legend box (upper right) and the value labels.
        let legend_frac = if ng > 0 {
            ((ng as f64 * 20.0 + 28.0) / plot_h).min(0.5)
        } else {
            0.0
        };
        let top = hi + 0.08 * span;
        let hi = lo + (top - lo) / (1.0 - legend_frac);
        let yspan = hi - lo;
        let y_area = (text_width("0", 13.0) * tick_label_len(lo, hi, false) as f64) as u32 + 46;
        let plot_w = w.saturating_sub(2 * MARGIN + y_area).max(1) as f64;
        let xmax = n.max(1) as f64;
        let slot_px = plot_w / xmax;

        let mut buf = String::new();
        {
            let err = chart_err(&title);
            let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
            root.fill(&WHITE).map_err(&err)?;
            let mut chart = chart_frame(&root, &title, MARGIN, X_LABEL_AREA, y_area)
                .build_cartesian_2d(0.0..xmax, lo..hi)
                .map_err(&err)?;
            let yf = move |v: &f64| format_tick(*v, yspan);
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(0)
                .y_labels(8)
                .x_desc(clean_text(&self.x_label))
                .y_desc(clean_text(&self.y_label))
                .y_label_formatter(&yf)
                .label_style((FONT, 13))
                .axis_desc_style((FONT, 15))
                .bold_line_style(RGBColor(205, 205, 205))
                .light_line_style(RGBColor(244, 244, 244))
                .axis_style(RGBColor(60, 60, 60))
                .draw()
                .map_err(&err)?;

            // Category names under their slots.
            let name_font = (FONT, 13)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Top));
            let max_chars = ((slot_px - 6.0) / text_width("0", 13.0)).max(1.0) as usize;
            for (i, name) in names.iter().enumerate() {
                let (px, py) = chart.backend_coord(&(i as f64 + 0.5, lo));
                root.draw(&Text::new(
                    shorten(name, max_chars),
                    (px, py + 8),
                    name_font.clone(),
                ))
                .map_err(&err)?;
            }

            if lo < 0.0 {
                chart
                    .draw_series(LineSeries::new(
                        [(0.0, 0.0), (xmax, 0.0)],
                        RGBColor(60, 60, 60).stroke_width(1),
                    ))
                    .map_err(&err)?;
            }

            let slot = 0.8 / ng.max(1) as f64;
            let bar_px = slot * slot_px * 0.9;
            let value_font = (FONT, 11)
                .into_font()
                .color(&RGBColor(40, 40, 40))
                .pos(Pos::new(HPos::Center, VPos::Bottom));
            let na_font = (FONT, 11)
                .into_font()
                .color(&RGBColor(120, 120, 120))
                .pos(Pos::new(HPos::Center, VPos::Bottom));
            for (g, (name, _)) in self.groups.iter().enumerate() {
                let c = PALETTE[g % PALETTE.len()];
                let mut bars = Vec::new();
                let mut texts = Vec::new();
                for i in 0..n {
                    let left = i as f64 + 0.1 + g as f64 * slot;
                    let right = left + slot * 0.9;
                    let mid = (left + right) / 2.0;
                    let v = self.value(g, i);
                    if v.is_nan() {
                        texts.push(Text::new("n/a".to_string(), (mid, 0.0), na_font.clone()));
                        continue;
                    }
                    bars.push(Rectangle::new([(left, 0.0), (right, v)], c.filled()));
                    let label = format_tick(v, yspan / 10.0);
                    if self.show_values && text_width(&label, 11.0) <= bar_px + 8.0 {
                        let font = if v < 0.0 {
                            value_font.pos(Pos::new(HPos::Center, VPos::Top))
                        } else {
                            value_font.clone()
                        };
                        texts.push(Text::new(label, (mid, v), font));
                    }
                }
                chart
                    .draw_series(bars)
                    .map_err(&err)?
                    .label(clean_text(name))
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 6), (x + 18, y + 6)], c.filled())
                    });
                chart.draw_series(texts).map_err(&err)?;
            }

            for (k, m) in self.horizontal_markers.iter().enumerate() {
                if !ok(m.at) {
                    continue;
                }
                let c = MARKER_COLOURS[k % MARKER_COLOURS.len()];
                chart
                    .draw_series(DashedLineSeries::new(
                        [(0.0, m.at), (xmax, m.at)],
                        7,
                        5,
                        c.stroke_width(1),
                    ))
                    .map_err(&err)?;
                // At the right end, clear of the legend (upper right) in most layouts.
                draw_boxed_label(
                    &mut chart,
                    (xmax, m.at),
                    clean_text(&m.label),
                    (-6, -3),
                    (true, true),
                    c,
                )?;
            }

            if n == 0 || ng == 0 {
                chart
                    .draw_series(std::iter::once(no_data_text((xmax / 2.0, (lo + hi) / 2.0))))
                    .map_err(&err)?;
            }
            if ng > 0 {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .margin(10)
                    .legend_area_size(26)
                    .border_style(RGBColor(90, 90, 90))
                    .background_style(WHITE.mix(0.92))
                    .label_font((FONT, 13))
                    .draw()
                    .map_err(&err)?;
            }
            root.present().map_err(&err)?;
        }

        let mut d = format!(
            "hotadvisor bar chart {:?}; y: {:?}\ncategories: {}\n",
            title,
            clean_text(&self.y_label),
            names
                .iter()
                .map(|s| format!("{s:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        for (g, (name, _)) in self.groups.iter().enumerate() {
            let finite = (0..n).filter(|&i| !self.value(g, i).is_nan()).count();
            d.push_str(&format!(
                "series {:?} style=bars colour={} points={} finite={finite}\n",
                clean_text(name),
                hex(PALETTE[g % PALETTE.len()]),
                self.groups[g].1.len(),
            ));
        }
        for m in &self.horizontal_markers {
            d.push_str(&format!(
                "horizontal marker {:?} at={}\n",
                clean_text(&m.label),
                m.at
            ));
        }
        Ok(insert_desc(buf, &title, &d))
    }
}

/// `text` cut to at most `max` characters, ending in `…` when cut.
fn shorten(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_string()
    } else {
        let mut s: String = text.chars().take(max.saturating_sub(1)).collect();
        s.push('…');
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shorten_names() {
        assert_eq!(shorten("abc", 3), "abc");
        assert_eq!(shorten("abcdef", 4), "abc…");
        assert_eq!(shorten("abcdef", 1), "…");
    }
}
