//! Grouped bar charts (e.g. candidate BHAs side by side).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::svg_util::{
    chart_err, chart_frame, clamp_size, clean_text, describe_markers, draw_boxed_label,
    draw_corner_legend, draw_no_data, format_tick, hex, insert_desc, label_y_axis, ok,
    reference_line, text_width, y_label_area_px, Chart2d, Extent, FONT, MARKER_COLOURS, PALETTE,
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
        let lay = self.layout();
        let mut buf = String::new();
        self.draw(&mut buf, &lay)?;
        Ok(insert_desc(buf, &lay.title, &self.describe(&lay)))
    }

    /// Where everything goes: the size, the slots and their names, and the value axis, from
    /// zero (or a little below the lowest value) up past the highest with headroom so that
    /// the bars stay below the legend box (upper right) and the value labels.
    fn layout(&self) -> BarLayout {
        let title = clean_text(&self.title);
        let (w, h) = clamp_size(self.width, self.height);
        let slots = self
            .groups
            .iter()
            .map(|g| g.1.len())
            .chain(std::iter::once(self.categories.len()))
            .max()
            .unwrap_or(0);
        let names: Vec<String> = (0..slots)
            .map(|i| match self.categories.get(i) {
                Some(c) => clean_text(c),
                None => format!("#{}", i + 1),
            })
            .collect();
        let (lo, hi) = self.value_range(slots);
        let span = hi - lo;
        let lo = if lo < 0.0 { lo - 0.05 * span } else { lo };
        let caption = if title.is_empty() { 0 } else { CAPTION_HEIGHT };
        let plot_h = h.saturating_sub(2 * MARGIN + caption + X_LABEL_AREA).max(1) as f64;
        let ng = self.groups.len();
        let legend_frac = if ng > 0 {
            ((ng as f64 * 20.0 + 28.0) / plot_h).min(0.5)
        } else {
            0.0
        };
        let top = hi + 0.08 * span;
        let hi = lo + (top - lo) / (1.0 - legend_frac);
        let y_area = y_label_area_px(lo, hi, false);
        let plot_w = w.saturating_sub(2 * MARGIN + y_area).max(1) as f64;
        BarLayout {
            title,
            w,
            h,
            slots,
            names,
            lo,
            hi,
            y_area,
            slot_px: plot_w / slots.max(1) as f64,
        }
    }

    /// The range of the plottable values over `slots` slots, zero and the reference lines
    /// included.
    fn value_range(&self, slots: usize) -> (f64, f64) {
        let mut ve = Extent::default();
        ve.add(0.0);
        for g in 0..self.groups.len() {
            for c in 0..slots {
                ve.add(self.value(g, c));
            }
        }
        for m in &self.horizontal_markers {
            ve.add(m.at);
        }
        ve.range(0.0)
    }

    /// Draw the laid-out chart into `buf`: frame and value axis, category names, the zero
    /// line when values go negative, the bars with their values, the reference lines, "no
    /// data" when empty, and the legend.
    fn draw(&self, buf: &mut String, lay: &BarLayout) -> Result<(), ReportError> {
        let err = chart_err(&lay.title);
        let root = SVGBackend::with_string(buf, (lay.w, lay.h)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        let (lo, hi, xmax) = (lay.lo, lay.hi, lay.x_max());
        let mut chart = chart_frame(&root, &lay.title, MARGIN, X_LABEL_AREA, lay.y_area)
            .build_cartesian_2d(0.0..xmax, lo..hi)
            .map_err(&err)?;
        let yspan = lay.y_span();
        let yf = move |v: &f64| format_tick(*v, yspan);
        let mut mesh = chart.configure_mesh();
        mesh.disable_x_mesh()
            .x_labels(0)
            .x_desc(clean_text(&self.x_label));
        label_y_axis(&mut mesh, &self.y_label, &yf)
            .bold_line_style(RGBColor(205, 205, 205))
            .light_line_style(RGBColor(244, 244, 244))
            .draw()
            .map_err(&err)?;
        draw_category_names(&root, &chart, lay)?;
        if lo < 0.0 {
            chart
                .draw_series(LineSeries::new(
                    [(0.0, 0.0), (xmax, 0.0)],
                    RGBColor(60, 60, 60).stroke_width(1),
                ))
                .map_err(&err)?;
        }
        self.draw_bars(&mut chart, lay)?;
        self.draw_markers(&mut chart, lay)?;
        if lay.slots == 0 || self.groups.is_empty() {
            draw_no_data(&mut chart, (xmax / 2.0, (lo + hi) / 2.0))?;
        }
        if !self.groups.is_empty() {
            draw_corner_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
        root.present().map_err(&err)?;
        Ok(())
    }

    /// Each group's bars in its colour, with its legend entry: `n/a` where a value is
    /// missing, and each value above its bar (below it when negative) where the label is
    /// about as narrow as the bar.
    fn draw_bars<'a, 'b: 'a>(
        &self,
        chart: &mut Chart2d<'a, 'b>,
        lay: &BarLayout,
    ) -> Result<(), ReportError> {
        let err = chart_err(&lay.title);
        let slot = 0.8 / self.groups.len().max(1) as f64;
        let bar_px = slot * lay.slot_px * 0.9;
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
            for i in 0..lay.slots {
                let left = i as f64 + 0.1 + g as f64 * slot;
                let right = left + slot * 0.9;
                let mid = (left + right) / 2.0;
                let v = self.value(g, i);
                if v.is_nan() {
                    texts.push(Text::new("n/a".to_string(), (mid, 0.0), na_font.clone()));
                    continue;
                }
                bars.push(Rectangle::new([(left, 0.0), (right, v)], c.filled()));
                let label = format_tick(v, lay.y_span() / 10.0);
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
                .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 18, y + 6)], c.filled()));
            chart.draw_series(texts).map_err(&err)?;
        }
        Ok(())
    }

    /// The horizontal reference lines across the plot, each labelled at its right end,
    /// clear of the legend (upper right) in most layouts.
    fn draw_markers(
        &self,
        chart: &mut Chart2d<'_, '_>,
        lay: &BarLayout,
    ) -> Result<(), ReportError> {
        let err = chart_err(&lay.title);
        let xmax = lay.x_max();
        for (k, m) in self.horizontal_markers.iter().enumerate() {
            if !ok(m.at) {
                continue;
            }
            let c = MARKER_COLOURS[k % MARKER_COLOURS.len()];
            chart
                .draw_series(reference_line((0.0, m.at), (xmax, m.at), c))
                .map_err(&err)?;
            draw_boxed_label(
                chart,
                (xmax, m.at),
                clean_text(&m.label),
                (-6, -3),
                (true, true),
                c,
            )?;
        }
        Ok(())
    }

    /// The `<desc>` text: the title, y label and category names, then a line per group
    /// (`points`: its values, `finite`: the plottable ones) and per reference line.
    fn describe(&self, lay: &BarLayout) -> String {
        let mut d = format!(
            "hotadvisor bar chart {:?}; y: {:?}\ncategories: {}\n",
            lay.title,
            clean_text(&self.y_label),
            lay.names
                .iter()
                .map(|s| format!("{s:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        for (g, (name, values)) in self.groups.iter().enumerate() {
            let finite = (0..lay.slots)
                .filter(|&i| !self.value(g, i).is_nan())
                .count();
            d.push_str(&format!(
                "series {:?} style=bars colour={} points={} finite={finite}\n",
                clean_text(name),
                hex(PALETTE[g % PALETTE.len()]),
                values.len(),
            ));
        }
        d.push_str(&describe_markers("horizontal", &self.horizontal_markers));
        d
    }
}

/// Where everything of a bar chart goes before anything is drawn. Along x each slot (a
/// category) is one unit wide.
struct BarLayout {
    /// The cleaned title (empty: no caption).
    title: String,
    /// Width of the whole SVG (px).
    w: u32,
    /// Height of the whole SVG (px).
    h: u32,
    /// How many slots: the most of the category names and of any group's values.
    slots: usize,
    /// The name under each slot, cleaned (`#k` where the k-th category name is missing).
    names: Vec<String>,
    /// Bottom of the value axis.
    lo: f64,
    /// Top of the value axis, with headroom for the legend.
    hi: f64,
    /// Width of the y tick-label area (px).
    y_area: u32,
    /// Width of one slot (px).
    slot_px: f64,
}

impl BarLayout {
    /// The right end of the x axis: the number of slots, at least one.
    fn x_max(&self) -> f64 {
        self.slots.max(1) as f64
    }

    /// The span of the value axis.
    fn y_span(&self) -> f64 {
        self.hi - self.lo
    }
}

/// The category names centred under their slots, shortened to fit a slot.
fn draw_category_names(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    chart: &Chart2d<'_, '_>,
    lay: &BarLayout,
) -> Result<(), ReportError> {
    let err = chart_err(&lay.title);
    let name_font = (FONT, 13)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Top));
    let max_chars = ((lay.slot_px - 6.0) / text_width("0", 13.0)).max(1.0) as usize;
    for (i, name) in lay.names.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(i as f64 + 0.5, lay.lo));
        root.draw(&Text::new(
            shorten(name, max_chars),
            (px, py + 8),
            name_font.clone(),
        ))
        .map_err(&err)?;
    }
    Ok(())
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
