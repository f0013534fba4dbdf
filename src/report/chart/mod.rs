//! Line charts: series against an axis, with reference lines and shaded ranges.

//!
//! - `layout`: the axes, the plot's size, the label rows and the legend's place.
//! - `draw`: drawing each part.
//! - this file: the chart type, its rendering and its `<desc>`.

mod draw;
mod layout;

use plotters::prelude::*;

use super::axis::TickedAxis;
use super::downsample::{downsample_min_max, MAX_DRAWN_POINTS};
pub use super::series::{Band, Marker, Series, SeriesStyle};
use super::svg_util::{
    chart_err, chart_frame, clean_text, corner, describe_markers, draw_corner_legend, draw_no_data,
    format_tick, hex, insert_desc, label_axes, ok, Extent, PALETTE,
};
use super::ReportError;
use layout::{MARGIN, X_LABEL_AREA};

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

    /// Render to a standalone SVG document. Both ends of each axis carry a tick label; the
    /// axes keep to the data (a depth axis, inverted y, runs exactly from the shallowest to
    /// the deepest plotted depth), inside the physical bounds; a legend that finds no free
    /// corner goes in a band below the plot; reference-line and end labels never overlap.
    ///
    /// Never panics: empty or all-NaN data gives a framed chart saying "no data"; an error is
    /// returned only if the plotting library itself fails.
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let title = clean_text(&self.title);
        let inv = self.y_inverted;
        let series: Vec<Prepared> = self
            .series
            .iter()
            .enumerate()
            .map(|(i, s)| prepare(i, s, inv))
            .collect();
        let bands: Vec<(usize, Vec<(f64, f64)>)> = self
            .bands
            .iter()
            .map(|b| (b.colour_of, band_polygon(b, inv)))
            .collect();
        let shaded: Vec<(f64, f64, String)> = self
            .shaded_x_ranges
            .iter()
            .filter(|(a, b, _)| ok(*a) && ok(*b))
            .map(|(a, b, l)| (a.min(*b), a.max(*b), clean_text(l)))
            .collect();
        let axes = layout::axes(self, &series, &bands, &shaded);
        let labels = layout::legend_labels(self, &series, &shaded);
        let place = layout::layout(self, &title, &series, &bands, &labels, &axes);
        let mut buf = String::new();
        self.draw(&mut buf, &title, (&series, &bands, &shaded), &axes, &place)?;
        let (x, y) = (axes.x, axes.y);
        let described = (x, if inv { (-y.1, -y.0) } else { y });
        Ok(insert_desc(buf, &title, &self.describe(&series, described)))
    }

    /// Draw the laid-out chart into `buf`: frame and axes, shaded ranges, bands, series,
    /// reference lines, "no data" when empty, and the legend.
    fn draw(
        &self,
        buf: &mut String,
        title: &str,
        (series, bands, shaded): (
            &[Prepared],
            &[(usize, Vec<(f64, f64)>)],
            &[(f64, f64, String)],
        ),
        a: &layout::Axes,
        place: &layout::Layout,
    ) -> Result<(), ReportError> {
        let err = chart_err(title);
        let root = SVGBackend::with_string(buf, (place.w, place.h)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        let (upper, lower) = root.split_vertically(place.chart_h);
        let ((x0, x1), (y0, y1)) = (a.x, a.y);
        let mut chart = chart_frame(&upper, title, MARGIN, X_LABEL_AREA, place.y_area)
            .build_cartesian_2d(TickedAxis::new(x0, x1, 10), TickedAxis::new(y0, y1, 8))
            .map_err(&err)?;
        let inv = self.y_inverted;
        let (xspan, yspan) = (x1 - x0, y1 - y0);
        let xf = move |v: &f64| format_tick(*v, xspan);
        let yf = move |v: &f64| format_tick(if inv { -*v } else { *v }, yspan);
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
        let mut legend = Vec::new();
        draw::shaded_ranges(&mut chart, shaded, a, &mut legend)?;
        draw::bands(&mut chart, bands, &self.bands, &mut legend)?;
        draw::series(&mut chart, series, &place.end_rows, &mut legend)?;
        let markers = (&self.vertical_markers[..], &self.horizontal_markers[..]);
        draw::markers(&mut chart, markers, &place.marker_rows, a, inv)?;
        if !a.has_data {
            draw_no_data(&mut chart, ((x0 + x1) / 2.0, (y0 + y1) / 2.0))?;
        }
        match place.legend {
            layout::LegendPlace::Corner(k) => draw_corner_legend(&mut chart, corner(k))?,
            layout::LegendPlace::Below { columns, .. } => {
                draw::legend_below(&lower, &legend, place, columns)?
            }
            layout::LegendPlace::None => {}
        }
        root.present().map_err(&err)?;
        Ok(())
    }

    /// The `<desc>` text: the axes' ranges (`axis x from=… to=…`, in data values), then one
    /// line per series and band (with the extent of its drawn points, `x=lo..hi y=lo..hi`),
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
            let (mut xe, mut ye) = (Extent::default(), Extent::default());
            for &(px, py) in b.lower.iter().chain(&b.upper) {
                if ok(px) && ok(py) {
                    xe.add(px);
                    ye.add(py);
                }
            }
            let extent = match (xe.bounds(), ye.bounds()) {
                (Some((xa, xb)), Some((ya, yb))) => format!(" x={xa}..{xb} y={ya}..{yb}"),
                _ => String::new(),
            };
            d.push_str(&format!(
                "band {:?} points={}{extent}\n",
                clean_text(&b.name),
                b.lower.len() + b.upper.len()
            ));
        }
        d.push_str(&describe_markers("vertical", &self.vertical_markers));
        d.push_str(&describe_markers("horizontal", &self.horizontal_markers));
        for (a, b, l) in &self.shaded_x_ranges {
            d.push_str(&format!(
                "shaded range {:?} from={a} to={b}\n",
                clean_text(l)
            ));
        }
        d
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
