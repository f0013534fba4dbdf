//! Line charts: series against an axis, with reference lines and shaded ranges.

use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::series::DashedLineSeries;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::TickedAxis;
use super::downsample::{downsample_min_max, MAX_DRAWN_POINTS};
use super::series::DASHES;
pub use super::series::{Band, Marker, Series, SeriesStyle};
use super::svg_util::{
    chart_err, chart_frame, clamp_size, clean_text, corner, corner_ink, draw_boxed_label,
    format_tick, hex, insert_desc, label_axes, no_data_text, ok, text_width, tick_label_len,
    Extent, FONT, MARKER_COLOURS, PALETTE, SHADE_COLOURS,
};
use super::ReportError;

const MARGIN: u32 = 14;
const X_LABEL_AREA: u32 = 46;
const CAPTION_HEIGHT: u32 = 34;
const LABEL_FONT: f64 = 13.0;

/// An x–y line chart rendered to SVG with [`LineChart::to_svg`].
///
/// Axes cover all finite data, markers and shaded ranges. Series longer than
/// [`MAX_DRAWN_POINTS`] are downsampled with [`downsample_min_max`] (peaks survive).
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the chart.
    pub title: String,
    /// X axis label, with units.
    pub x_label: String,
    /// Y axis label, with units.
    pub y_label: String,
    /// The data series, coloured in order.
    pub series: Vec<Series>,
    /// Vertical reference lines at x positions.
    pub vertical_markers: Vec<Marker>,
    /// Horizontal reference lines at y positions.
    pub horizontal_markers: Vec<Marker>,
    /// Shaded x intervals `(from, to, legend label)`, e.g. the HOT's propagation extent.
    pub shaded_x_ranges: Vec<(f64, f64, String)>,
    /// Shaded areas between two curves (an uncertainty band).
    pub bands: Vec<Band>,
    /// Draw the y axis increasing downwards (depth axes, TVD).
    pub y_inverted: bool,
    /// The physical range the x axis stays within whatever the data and legend (DR 0–100 %).
    pub x_bounds: Option<(f64, f64)>,
    /// The physical range the y axis stays within (in data values, before any inversion).
    pub y_bounds: Option<(f64, f64)>,
    /// Width in pixels (clamped to 320..=8000).
    pub width: u32,
    /// Height in pixels (clamped to 220..=8000).
    pub height: u32,
}

/// A series ready to draw.
struct Prepared {
    name: String,
    colour: RGBColor,
    style: SeriesStyle,
    in_legend: bool,
    end_label: Option<String>,
    dash: usize,
    input: usize,
    finite: usize,
    /// Drawn vertices, in chart coordinates (y negated when the axis is inverted).
    points: Vec<(f64, f64)>,
}

impl LineChart {
    /// An empty 900×500 chart.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        LineChart {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            series: Vec::new(),
            vertical_markers: Vec::new(),
            horizontal_markers: Vec::new(),
            shaded_x_ranges: Vec::new(),
            bands: Vec::new(),
            y_inverted: false,
            x_bounds: None,
            y_bounds: None,
            width: 900,
            height: 500,
        }
    }

    /// Render to a standalone SVG document. Both ends of each axis carry a tick label; a
    /// depth axis (inverted y) runs exactly from the shallowest to the deepest plotted depth
    /// (a legend that finds no free corner widens the value axis instead).
    ///
    /// Never panics: empty or all-NaN data gives a framed chart saying "no data"; an error is
    /// returned only if the plotting library itself fails.
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let title = clean_text(&self.title);
        let (w, mut h) = clamp_size(self.width, self.height);
        let inv = self.y_inverted;
        let tf = move |y: f64| if inv { -y } else { y };
        let series: Vec<Prepared> = self
            .series
            .iter()
            .enumerate()
            .map(|(i, s)| prepare(i, s, inv))
            .collect();

        let mut xe = Extent::default();
        let mut ye = Extent::default();
        for s in &series {
            for &(x, y) in &s.points {
                xe.add(x);
                ye.add(y);
            }
        }
        let bands: Vec<(usize, Vec<(f64, f64)>)> = self
            .bands
            .iter()
            .map(|b| (b.colour_of, band_polygon(b, inv)))
            .collect();
        for (_, polygon) in &bands {
            for &(x, y) in polygon {
                xe.add(x);
                ye.add(y);
            }
        }
        let has_data = !xe.is_empty();
        for m in &self.vertical_markers {
            xe.add(m.at);
        }
        for m in &self.horizontal_markers {
            ye.add(tf(m.at));
        }
        let shaded: Vec<(f64, f64, String)> = self
            .shaded_x_ranges
            .iter()
            .filter(|(a, b, _)| ok(*a) && ok(*b))
            .map(|(a, b, l)| (a.min(*b), a.max(*b), clean_text(l)))
            .collect();
        for (a, b, _) in &shaded {
            xe.add(*a);
            xe.add(*b);
        }
        // The independent axis is tight (depth along x, or depth down y); the other is padded.
        let y_bounds = self
            .y_bounds
            .map(|(a, b)| if inv { (-b, -a) } else { (a, b) });
        let (x0, mut x1) = within(xe.range(if inv { 0.05 } else { 0.0 }), self.x_bounds);
        let (y0, mut y1) = within(ye.range(if inv { 0.0 } else { 0.05 }), y_bounds);
        let xspan = x1 - x0;

        let y_area0 =
            (text_width("0", LABEL_FONT) * tick_label_len(y0, y1, inv) as f64) as u32 + 46;
        let caption = if title.is_empty() { 0 } else { CAPTION_HEIGHT };
        let plot_w = w.saturating_sub(2 * MARGIN + y_area0).max(1) as f64;
        let mut plot_h = h.saturating_sub(2 * MARGIN + caption + X_LABEL_AREA).max(1) as f64;

        // Where the legend goes: the corner with the least ink.
        let mut labels: Vec<String> = series
            .iter()
            .filter(|s| s.in_legend)
            .map(legend_label)
            .collect();
        labels.extend(shaded.iter().map(|s| s.2.clone()));
        labels.extend(self.bands.iter().map(|b| clean_text(&b.name)));
        let legend_w = labels
            .iter()
            .map(|l| text_width(l, LABEL_FONT))
            .fold(0.0, f64::max)
            + 50.0;
        let legend_h = labels.len() as f64 * 20.0 + 24.0;
        let norm = |(x, y): (f64, f64)| ((x - x0) / xspan, (y - y0) / (y1 - y0));
        let mut ink: Vec<(f64, f64)> = Vec::new();
        for (_, polygon) in &bands {
            ink.extend(polygon.iter().map(|&p| norm(p)));
        }
        for s in &series {
            ink.extend(s.points.iter().map(|&p| norm(p)));
            if s.style != SeriesStyle::Points && s.points.len() < 500 {
                for seg in s.points.windows(2) {
                    for k in 1..20 {
                        let t = k as f64 / 20.0;
                        let p = (
                            seg[0].0 + t * (seg[1].0 - seg[0].0),
                            seg[0].1 + t * (seg[1].1 - seg[0].1),
                        );
                        ink.push(norm(p));
                    }
                }
            }
        }
        let mut label_ink: Vec<(f64, f64)> = Vec::new();
        for (k, m) in self.vertical_markers.iter().enumerate() {
            let level = (k % 3) as f64;
            let y = 1.0 - (10.0 + 16.0 * level) / plot_h;
            let (nx, _) = norm((m.at, y0));
            let dx = text_width(&m.label, LABEL_FONT) / plot_w;
            let (a, b) = if nx > 0.75 {
                (nx - dx, nx)
            } else {
                (nx, nx + dx)
            };
            for k in 0..=10 {
                label_ink.push((a + (b - a) * k as f64 / 10.0, y));
            }
        }
        for m in &self.horizontal_markers {
            let (_, ny) = norm((x0, tf(m.at)));
            let dx = text_width(&m.label, LABEL_FONT) / plot_w;
            for k in 0..=10 {
                ink.push((dx * k as f64 / 10.0, ny + 8.0 / plot_h));
            }
        }
        let (bw, mut bh) = (legend_w / plot_w, legend_h / plot_h);
        let mut all_ink = ink.clone();
        all_ink.extend_from_slice(&label_ink);
        let counts = corner_ink(&all_ink, bw, bh);
        let mut legend_pos = corner(0);
        if let Some(free) = counts.iter().position(|&c| c == 0) {
            legend_pos = corner(free);
        } else if !labels.is_empty() {
            // A legend taller than the band can hold (45 % of the plot) makes the chart taller,
            // so the band below (or above) the data holds it whole instead of covering curves.
            if bh > 0.45 {
                let grow = (legend_h / 0.45 - plot_h).ceil() as u32;
                h = clamp_size(w, h + grow).1;
                plot_h = h.saturating_sub(2 * MARGIN + caption + X_LABEL_AREA).max(1) as f64;
                bh = legend_h / plot_h;
            }
            // No free corner: extend the value axis so the legend sits in an empty band (at
            // the top, on the side with fewer reference-line labels; beside the data, at the
            // high end of the value axis, when y is a depth axis, which stays exact), never
            // past the axis's physical bounds.
            let label_counts = corner_ink(&label_ink, bw, bh);
            // Where a bound stops the widening, the legend goes to the corner with the least
            // ink.
            let least = (0..4).min_by_key(|&k| counts[k]).unwrap_or(0);
            if inv {
                let frac = bw.min(0.45) + 0.03;
                let wanted = x0 + (x1 - x0) / (1.0 - frac);
                x1 = within((x0, wanted), self.x_bounds).1;
                legend_pos = corner(if x1 < wanted { least } else { 0 });
            } else {
                let frac = bh.min(0.45) + 0.03;
                let wanted = y0 + (y1 - y0) / (1.0 - frac);
                y1 = within((y0, wanted), y_bounds).1;
                legend_pos = if y1 < wanted {
                    corner(least)
                } else {
                    corner(usize::from(label_counts[1] < label_counts[0]))
                };
            }
        }
        let xspan = x1 - x0;
        let yspan = y1 - y0;
        let y_area = (text_width("0", LABEL_FONT) * tick_label_len(y0, y1, inv) as f64) as u32 + 46;

        let mut buf = String::new();
        {
            let err = chart_err(&title);
            let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
            root.fill(&WHITE).map_err(&err)?;
            let mut chart = chart_frame(&root, &title, MARGIN, X_LABEL_AREA, y_area)
                .build_cartesian_2d(TickedAxis::new(x0, x1, 10), TickedAxis::new(y0, y1, 8))
                .map_err(&err)?;
            let xf = move |v: &f64| format_tick(*v, xspan);
            let yf = move |v: &f64| format_tick(tf(*v), yspan);
            label_axes(
                &mut chart.configure_mesh(),
                &self.x_label,
                &self.y_label,
                &xf,
                &yf,
            )
            .bold_line_style(RGBColor(205, 205, 205))
            .light_line_style(RGBColor(244, 244, 244))
            .draw()
            .map_err(&err)?;

            for (k, (a, b, label)) in shaded.iter().enumerate() {
                let fill = SHADE_COLOURS[k % SHADE_COLOURS.len()].mix(0.22).filled();
                chart
                    .draw_series(std::iter::once(Rectangle::new([(*a, y0), (*b, y1)], fill)))
                    .map_err(&err)?
                    .label(label.as_str())
                    .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], fill));
            }

            for ((colour_of, polygon), band) in bands.iter().zip(&self.bands) {
                let fill = PALETTE[colour_of % PALETTE.len()].mix(0.2).filled();
                let drawn = chart
                    .draw_series(std::iter::once(Polygon::new(polygon.clone(), fill)))
                    .map_err(&err)?;
                if !band.name.is_empty() {
                    drawn
                        .label(clean_text(&band.name))
                        .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], fill));
                }
            }

            for s in &series {
                let c = s.colour;
                let stroke = c.stroke_width(2);
                let label = legend_label(s);
                let pts = s.points.iter().copied();
                let listed = s.in_legend;
                let dash = DASHES[s.dash % DASHES.len()];
                match s.style {
                    SeriesStyle::Line | SeriesStyle::Step => {
                        let drawn = chart
                            .draw_series(LineSeries::new(pts, stroke))
                            .map_err(&err)?;
                        if listed {
                            drawn.label(label).legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], stroke)
                            });
                        }
                    }
                    SeriesStyle::Dashed => {
                        let drawn = chart
                            .draw_series(DashedLineSeries::new(pts, dash.0, dash.1, stroke))
                            .map_err(&err)?;
                        if listed {
                            drawn.label(label).legend(move |(x, y)| {
                                DashedPathElement::new(
                                    vec![(x, y), (x + 20, y)],
                                    dash.0,
                                    dash.1,
                                    stroke,
                                )
                            });
                        }
                    }
                    SeriesStyle::Points => {
                        let drawn = chart
                            .draw_series(pts.map(|p| Circle::new(p, 3, c.filled())))
                            .map_err(&err)?;
                        if listed {
                            drawn
                                .label(label)
                                .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
                        }
                    }
                }
                if s.points.len() == 1 && s.style != SeriesStyle::Points {
                    chart
                        .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, c.filled())))
                        .map_err(&err)?;
                }
                if let (Some(text), Some(&end)) = (&s.end_label, s.points.last()) {
                    let font = (FONT, LABEL_FONT - 1.0).into_font().color(&c);
                    let style = font.pos(Pos::new(HPos::Center, VPos::Top));
                    chart
                        .draw_series(std::iter::once(Text::new(text.clone(), end, style)))
                        .map_err(&err)?;
                }
            }

            for (k, m) in self.vertical_markers.iter().enumerate() {
                if !ok(m.at) {
                    continue;
                }
                let c = MARKER_COLOURS[k % MARKER_COLOURS.len()];
                chart
                    .draw_series(DashedLineSeries::new(
                        [(m.at, y0), (m.at, y1)],
                        7,
                        5,
                        c.stroke_width(1),
                    ))
                    .map_err(&err)?;
                let right = (m.at - x0) / xspan > 0.75;
                let dx = if right { -5 } else { 5 };
                let dy = 4 + 17 * (k % 3) as i32;
                draw_boxed_label(
                    &mut chart,
                    (m.at, y1),
                    clean_text(&m.label),
                    (dx, dy),
                    (right, false),
                    c,
                )?;
            }
            for (k, m) in self.horizontal_markers.iter().enumerate() {
                if !ok(m.at) {
                    continue;
                }
                let at = tf(m.at);
                let c = MARKER_COLOURS[k % MARKER_COLOURS.len()];
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x0, at), (x1, at)],
                        7,
                        5,
                        c.stroke_width(1),
                    ))
                    .map_err(&err)?;
                draw_boxed_label(
                    &mut chart,
                    (x0, at),
                    clean_text(&m.label),
                    (6, -3),
                    (false, true),
                    c,
                )?;
            }

            if !has_data {
                chart
                    .draw_series(std::iter::once(no_data_text((
                        (x0 + x1) / 2.0,
                        (y0 + y1) / 2.0,
                    ))))
                    .map_err(&err)?;
            }
            if !labels.is_empty() {
                chart
                    .configure_series_labels()
                    .position(legend_pos)
                    .margin(10)
                    .legend_area_size(26)
                    .border_style(RGBColor(90, 90, 90))
                    .background_style(WHITE.mix(0.92))
                    .label_font((FONT, LABEL_FONT))
                    .draw()
                    .map_err(&err)?;
            }
            root.present().map_err(&err)?;
        }
        let axes = ((x0, x1), if inv { (-y1, -y0) } else { (y0, y1) });
        Ok(insert_desc(buf, &title, &self.describe(&series, axes)))
    }

    /// The `<desc>` text: the axes' ranges (`axis x from=… to=…`, in data values), then one
    /// line per series (with the extent of its drawn points, `x=lo..hi y=lo..hi`), band,
    /// marker and shaded range.
    fn describe(&self, series: &[Prepared], (x, y): ((f64, f64), (f64, f64))) -> String {
        let mut d = format!(
            "hotadvisor line chart {:?}; x: {:?}; y: {:?}{}\naxis x from={} to={}\naxis y from={} to={}\n",
            clean_text(&self.title),
            clean_text(&self.x_label),
            clean_text(&self.y_label),
            if self.y_inverted { " (downwards)" } else { "" },
            x.0,
            x.1,
            y.0,
            y.1
        );
        let sign = if self.y_inverted { -1.0 } else { 1.0 };
        for s in series {
            let (mut xe, mut ye) = (Extent::default(), Extent::default());
            for &(px, py) in &s.points {
                xe.add(px);
                ye.add(sign * py);
            }
            let extent = match (xe.bounds(), ye.bounds()) {
                (Some((xa, xb)), Some((ya, yb))) => format!(" x={xa}..{xb} y={ya}..{yb}"),
                _ => String::new(),
            };
            d.push_str(&format!(
                "series {:?} style={} colour={} points={} finite={} drawn={}{extent}\n",
                s.name,
                s.style.as_str(),
                hex(s.colour),
                s.input,
                s.finite,
                s.points.len()
            ));
        }
        for b in &self.bands {
            d.push_str(&format!(
                "band {:?} points={}\n",
                clean_text(&b.name),
                b.lower.len() + b.upper.len()
            ));
        }
        for m in &self.vertical_markers {
            d.push_str(&format!(
                "vertical marker {:?} at={}\n",
                clean_text(&m.label),
                m.at
            ));
        }
        for m in &self.horizontal_markers {
            d.push_str(&format!(
                "horizontal marker {:?} at={}\n",
                clean_text(&m.label),
                m.at
            ));
        }
        for (a, b, l) in &self.shaded_x_ranges {
            d.push_str(&format!(
                "shaded range {:?} from={a} to={b}\n",
                clean_text(l)
            ));
        }
        d
    }
}

/// `(lo, hi)` cut to `bounds` where given (an axis inside its physical range); a range
/// wholly outside the bounds is kept as it is.
fn within((lo, hi): (f64, f64), bounds: Option<(f64, f64)>) -> (f64, f64) {
    match bounds {
        Some((a, b)) if lo.max(a) < hi.min(b) => (lo.max(a), hi.min(b)),
        _ => (lo, hi),
    }
}

/// The closed outline of a band in chart coordinates (`lower`, then `upper` backwards;
/// non-finite points dropped; y negated on an inverted axis).
fn band_polygon(b: &Band, inv: bool) -> Vec<(f64, f64)> {
    b.lower
        .iter()
        .chain(b.upper.iter().rev())
        .copied()
        .filter(|&(x, y)| ok(x) && ok(y))
        .map(|(x, y)| (x, if inv { -y } else { y }))
        .collect()
}

/// The legend text of a series.
fn legend_label(s: &Prepared) -> String {
    if s.finite == 0 {
        format!("{} (no data)", s.name)
    } else {
        s.name.clone()
    }
}

/// Filter, transform, downsample and (for steps) expand one series.
fn prepare(i: usize, s: &Series, inv: bool) -> Prepared {
    let finite: Vec<(f64, f64)> = s
        .points
        .iter()
        .copied()
        .filter(|&(x, y)| ok(x) && ok(y))
        .map(|(x, y)| (x, if inv { -y } else { y }))
        .collect();
    let points = match s.style {
        SeriesStyle::Step => {
            let d = downsample_min_max(&finite, MAX_DRAWN_POINTS / 2);
            let mut out = Vec::with_capacity(2 * d.len());
            for (k, &p) in d.iter().enumerate() {
                if k > 0 {
                    out.push((p.0, d[k - 1].1));
                }
                out.push(p);
            }
            out
        }
        _ => downsample_min_max(&finite, MAX_DRAWN_POINTS),
    };
    Prepared {
        name: clean_text(&s.name),
        colour: PALETTE[s.colour_of.unwrap_or(i) % PALETTE.len()],
        style: s.style,
        in_legend: s.in_legend,
        end_label: s.end_label.as_deref().map(clean_text),
        dash: s.dash,
        input: s.points.len(),
        finite: finite.len(),
        points,
    }
}
