//! Where everything of a line chart goes before anything is drawn: the axes (from the data,
//! markers and shaded ranges, inside the physical bounds), the plot's size in pixels, the
//! rows of the reference-line and end labels (so no two overlap), and the legend: in the
//! corner with no ink, else in a band below the plot (the axes keep to the data).

use super::{LineChart, Prepared};
use crate::report::series::SeriesStyle;
use crate::report::svg_util::{
    clamp_size, clean_text, corner_ink, ok, text_width, y_label_area_px, Extent,
};

pub(super) const MARGIN: u32 = 14;
pub(super) const X_LABEL_AREA: u32 = 46;
const CAPTION_HEIGHT: u32 = 34;
pub(super) const LABEL_FONT: f64 = 13.0;
/// Height of one row of reference-line labels (px).
pub(super) const LABEL_ROW_PX: f64 = 17.0;
/// Height of one row of end labels (px).
pub(super) const END_ROW_PX: f64 = 14.0;
/// Height of one legend row (px).
pub(super) const LEGEND_ROW_PX: f64 = 20.0;

/// The axes in chart coordinates (y negated when the axis is inverted).
#[derive(Debug, Clone, Copy)]
pub(super) struct Axes {
    pub x: (f64, f64),
    pub y: (f64, f64),
    pub has_data: bool,
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum LegendPlace {
    /// No entries.
    None,
    /// Inside the plot, in the [`crate::report::svg_util::corner`] of this index.
    Corner(usize),
    /// In a band of `rows` rows of `columns` entries below the plot.
    Below { columns: usize, rows: usize },
}

/// The chart's pixel layout.
#[derive(Debug, Clone)]
pub(super) struct Layout {
    /// Width and height of the whole SVG (px).
    pub w: u32,
    pub h: u32,
    /// Height of the chart above a legend band (the whole height without one).
    pub chart_h: u32,
    /// Width of the y tick-label area (px).
    pub y_area: u32,
    pub legend: LegendPlace,
    /// The legend's entry width when it is below the plot (px).
    pub legend_column_px: f64,
    /// The label row of each vertical marker.
    pub marker_rows: Vec<usize>,
    /// The row (counted upward from the end point) of each series' end label.
    pub end_rows: Vec<usize>,
}

/// A pixel box `(left, top, right, bottom)` in plot coordinates (origin top left).
type PxBox = (f64, f64, f64, f64);

fn overlaps(a: &PxBox, b: &PxBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// The first row `k` at which `at(k)` overlaps none of `placed`; the box is then placed.
fn free_row(placed: &mut Vec<PxBox>, at: &dyn Fn(usize) -> PxBox) -> usize {
    let row = (0..64)
        .find(|&k| !placed.iter().any(|p| overlaps(p, &at(k))))
        .unwrap_or(0);
    placed.push(at(row));
    row
}

/// `(lo, hi)` cut to `bounds` where given (an axis inside its physical range); a range
/// wholly outside the bounds is kept as it is.
pub(super) fn within((lo, hi): (f64, f64), bounds: Option<(f64, f64)>) -> (f64, f64) {
    match bounds {
        Some((a, b)) if lo.max(a) < hi.min(b) => (lo.max(a), hi.min(b)),
        _ => (lo, hi),
    }
}

/// The axes over every series, band, marker and shaded range. The independent axis is
/// tight (depth along x, or depth down y); the other is padded by 5 %; both stay inside
/// the chart's physical bounds.
pub(super) fn axes(
    c: &LineChart,
    series: &[Prepared],
    bands: &[(usize, Vec<(f64, f64)>)],
    shaded: &[(f64, f64, String)],
) -> Axes {
    let inv = c.y_inverted;
    let (mut xe, mut ye) = (Extent::default(), Extent::default());
    let points = series.iter().flat_map(|s| &s.points);
    for &(x, y) in points.chain(bands.iter().flat_map(|b| &b.1)) {
        xe.add(x);
        ye.add(y);
    }
    let has_data = !xe.is_empty();
    for m in &c.vertical_markers {
        xe.add(m.at);
    }
    for m in &c.horizontal_markers {
        ye.add(if inv { -m.at } else { m.at });
    }
    for (a, b, _) in shaded {
        xe.add(*a);
        xe.add(*b);
    }
    let y_bounds = c.y_bounds.map(|(a, b)| if inv { (-b, -a) } else { (a, b) });
    Axes {
        x: within(xe.range(if inv { 0.05 } else { 0.0 }), c.x_bounds),
        y: within(ye.range(if inv { 0.0 } else { 0.05 }), y_bounds),
        has_data,
    }
}

/// The legend's entries: each listed series, then each shaded range, then each band.
pub(super) fn legend_labels(
    c: &LineChart,
    series: &[Prepared],
    shaded: &[(f64, f64, String)],
) -> Vec<String> {
    let mut labels: Vec<String> = series
        .iter()
        .filter(|s| s.in_legend)
        .map(super::legend_label)
        .collect();
    labels.extend(shaded.iter().map(|s| s.2.clone()));
    labels.extend(c.bands.iter().map(|b| clean_text(&b.name)));
    labels
}

/// The chart's layout: its size, the label rows and the legend's place.
pub(super) fn layout(
    c: &LineChart,
    title: &str,
    series: &[Prepared],
    bands: &[(usize, Vec<(f64, f64)>)],
    labels: &[String],
    a: &Axes,
) -> Layout {
    let (w, h) = clamp_size(c.width, c.height);
    let (x0, x1) = a.x;
    let (y0, y1) = a.y;
    let y_area = y_label_area_px(y0, y1, c.y_inverted);
    let caption = if title.is_empty() { 0 } else { CAPTION_HEIGHT };
    let plot_w = w.saturating_sub(2 * MARGIN + y_area).max(1) as f64;
    let plot_h = h.saturating_sub(2 * MARGIN + caption + X_LABEL_AREA).max(1) as f64;
    let px = |(x, y): (f64, f64)| {
        (
            (x - x0) / (x1 - x0) * plot_w,
            (1.0 - (y - y0) / (y1 - y0)) * plot_h,
        )
    };
    let mut placed: Vec<PxBox> = Vec::new();
    for m in c.horizontal_markers.iter().filter(|m| ok(m.at)) {
        let (_, y) = px((x0, if c.y_inverted { -m.at } else { m.at }));
        let tw = text_width(&clean_text(&m.label), LABEL_FONT);
        placed.push((3.0, y - 20.0, 9.0 + tw + 3.0, y - 2.0));
    }
    let marker_rows = c
        .vertical_markers
        .iter()
        .map(|m| {
            let (x, _) = px((m.at, y0));
            let tw = text_width(&clean_text(&m.label), LABEL_FONT) + 6.0;
            let right = (m.at - x0) / (x1 - x0) > 0.75;
            let (l, r) = if right {
                (x - 5.0 - tw, x - 5.0)
            } else {
                (x + 5.0, x + 5.0 + tw)
            };
            free_row(&mut placed, &|k| {
                let top = 3.0 + LABEL_ROW_PX * k as f64;
                (l, top, r, top + LABEL_ROW_PX)
            })
        })
        .collect();
    let end_rows = end_label_rows(series, &mut placed, &px);
    let legend_w = labels
        .iter()
        .map(|l| text_width(l, LABEL_FONT))
        .fold(0.0, f64::max)
        + 50.0;
    let legend_h = labels.len() as f64 * LEGEND_ROW_PX + 24.0;
    let mut legend = legend_place(
        series,
        bands,
        &placed,
        (legend_w, legend_h),
        (plot_w, plot_h),
        &px,
        labels.len(),
    );
    let column_px = legend_w - 10.0;
    let mut below = 0;
    if let LegendPlace::Below { columns, rows } = &mut legend {
        *columns = ((plot_w / column_px).floor() as usize).clamp(1, labels.len());
        *rows = labels.len().div_ceil(*columns);
        below = (*rows as f64 * LEGEND_ROW_PX + 12.0).ceil() as u32;
    }
    Layout {
        w,
        h: clamp_size(w, h + below).1,
        chart_h: h,
        y_area,
        legend,
        legend_column_px: column_px,
        marker_rows,
        end_rows,
    }
}

/// The row of each series' end label: the first, counted upward from its end point, where
/// it overlaps no label placed before it.
fn end_label_rows(
    series: &[Prepared],
    placed: &mut Vec<PxBox>,
    px: &dyn Fn((f64, f64)) -> (f64, f64),
) -> Vec<usize> {
    series
        .iter()
        .map(|s| match (&s.end_label, s.points.last()) {
            (Some(text), Some(&end)) => {
                let (x, y) = px(end);
                let half = text_width(text, LABEL_FONT - 1.0) / 2.0 + 2.0;
                free_row(placed, &|k| {
                    let bottom = y - 2.0 - END_ROW_PX * k as f64;
                    (x - half, bottom - END_ROW_PX, x + half, bottom)
                })
            }
            _ => 0,
        })
        .collect()
}

/// The corner with no ink (data, bands, labels) for a `legend_px` legend, else the band
/// below the plot.
fn legend_place(
    series: &[Prepared],
    bands: &[(usize, Vec<(f64, f64)>)],
    labels_px: &[PxBox],
    (legend_w, legend_h): (f64, f64),
    (plot_w, plot_h): (f64, f64),
    px: &dyn Fn((f64, f64)) -> (f64, f64),
    entries: usize,
) -> LegendPlace {
    if entries == 0 {
        return LegendPlace::None;
    }
    // Ink in normalised plot coordinates (0..1, y upward), as `corner_ink` counts it.
    let norm = |p: (f64, f64)| {
        let (x, y) = px(p);
        (x / plot_w, 1.0 - y / plot_h)
    };
    let mut ink: Vec<(f64, f64)> = bands
        .iter()
        .flat_map(|b| b.1.iter().map(|&p| norm(p)))
        .collect();
    for s in series {
        ink.extend(s.points.iter().map(|&p| norm(p)));
        if s.style != SeriesStyle::Points && s.points.len() < 500 {
            for seg in s.points.windows(2) {
                for k in 1..20 {
                    let t = k as f64 / 20.0;
                    ink.push(norm((
                        seg[0].0 + t * (seg[1].0 - seg[0].0),
                        seg[0].1 + t * (seg[1].1 - seg[0].1),
                    )));
                }
            }
        }
    }
    for b in labels_px {
        for k in 0..=10 {
            let x = b.0 + (b.2 - b.0) * k as f64 / 10.0;
            for y in [b.1, b.3] {
                ink.push((x / plot_w, 1.0 - y / plot_h));
            }
        }
    }
    let counts = corner_ink(&ink, legend_w / plot_w, legend_h / plot_h);
    match counts.iter().position(|&c| c == 0) {
        Some(free) if legend_h <= 0.6 * plot_h => LegendPlace::Corner(free),
        _ => LegendPlace::Below {
            columns: 1,
            rows: entries,
        },
    }
}
