//! Helpers shared by the charts: colours, text cleaning, ranges, tick labels, axes, the
//! "no data" label, the corner legend, reference lines, `<desc>` lines and embedding.

use plotters::chart::MeshStyle;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::series::DashedLineSeries;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::RGBColor;

use super::{Marker, ReportError};

/// Font family used for all chart text (no font files are needed: SVG viewers resolve it).
pub(crate) const FONT: &str = "sans-serif";
/// Values with a larger magnitude are treated like non-finite ones (not plottable).
pub(crate) const MAX_ABS: f64 = 1e100;

/// The frame of a cartesian chart on `root`: `margin` pixels round it, label areas of
/// `x_area` pixels below and `y_area` pixels left of the plot, and `title` in bold above
/// (no caption when it is empty).
pub(crate) fn chart_frame<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    margin: u32,
    x_area: u32,
    y_area: u32,
) -> ChartBuilder<'a, 'static, DB> {
    let mut builder = ChartBuilder::on(root);
    builder
        .margin(margin)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area);
    if !title.is_empty() {
        builder.caption(title, (FONT, 22).into_font().style(FontStyle::Bold));
    }
    builder
}

/// The labelled y axis of a chart: its title, the tick formatter `yf`, 8 ticks, 13 px tick
/// labels, a 15 px title and a dark axis line ([`label_axes`] adds a numeric x axis).
pub(crate) fn label_y_axis<'m, 'a, 'b, X: Ranged, Y: Ranged, DB: DrawingBackend>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    y_label: &str,
    yf: &'b dyn Fn(&Y::ValueType) -> String,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB> {
    mesh.y_desc(clean_text(y_label))
        .y_label_formatter(yf)
        .y_labels(8)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .axis_style(RGBColor(60, 60, 60))
}

/// The labelled axes of a chart with numeric ticks on both: the [`label_y_axis`], and the x
/// axis title with the tick formatter `xf` and 10 ticks across.
pub(crate) fn label_axes<'m, 'a, 'b, X: Ranged, Y: Ranged, DB: DrawingBackend>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    x_label: &str,
    y_label: &str,
    xf: &'b dyn Fn(&X::ValueType) -> String,
    yf: &'b dyn Fn(&Y::ValueType) -> String,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB> {
    label_y_axis(mesh, y_label, yf)
        .x_desc(clean_text(x_label))
        .x_label_formatter(xf)
        .x_labels(10)
}

/// Width in pixels of the area left of a plot for the y tick labels over `lo..hi` (13 px;
/// negated when `negate`) and the axis title beside them.
pub(crate) fn y_label_area_px(lo: f64, hi: f64, negate: bool) -> u32 {
    (text_width("0", 13.0) * tick_label_len(lo, hi, negate) as f64) as u32 + 46
}

/// Draw the grey, centred "no data" label of an empty chart at `at` (data coordinates).
pub(crate) fn draw_no_data<X, Y>(
    chart: &mut Chart2d<'_, '_, X, Y>,
    at: (f64, f64),
) -> Result<(), ReportError>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let font = (FONT, 18)
        .into_font()
        .color(&RGBColor(120, 120, 120))
        .pos(Pos::new(HPos::Center, VPos::Center));
    chart
        .draw_series(std::iter::once(Text::new("no data", at, font)))
        .map_err(chart_err("no data"))?;
    Ok(())
}

/// Draw the legend of the chart's labelled series inside the plot at `position`: a
/// grey-bordered, nearly opaque white box with 13 px labels.
pub(crate) fn draw_corner_legend<'a, 'b: 'a, X, Y>(
    chart: &mut Chart2d<'a, 'b, X, Y>,
    position: SeriesLabelPosition,
) -> Result<(), ReportError>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    chart
        .configure_series_labels()
        .position(position)
        .margin(10)
        .legend_area_size(26)
        .border_style(RGBColor(90, 90, 90))
        .background_style(WHITE.mix(0.92))
        .label_font((FONT, 13))
        .draw()
        .map_err(chart_err("legend"))
}

/// A reference line from `from` to `to` (data coordinates) in `colour`: dashed (7 px on,
/// 5 px off), 1 px wide.
pub(crate) fn reference_line(
    from: (f64, f64),
    to: (f64, f64),
    colour: RGBColor,
) -> DashedLineSeries<std::array::IntoIter<(f64, f64), 2>, i32> {
    DashedLineSeries::new([from, to], 7, 5, colour.stroke_width(1))
}

/// The `<desc>` lines of reference lines, one a marker: `{kind} marker "label" at=…`.
pub(crate) fn describe_markers(kind: &str, markers: &[Marker]) -> String {
    markers
        .iter()
        .map(|m| format!("{kind} marker {:?} at={}\n", clean_text(&m.label), m.at))
        .collect()
}

/// Series colours (Tableau 10), distinct on white and for most colour-blind readers.
pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0xe3, 0x77, 0xc2),
    RGBColor(0x7f, 0x7f, 0x7f),
    RGBColor(0xbc, 0xbd, 0x22),
    RGBColor(0x17, 0xbe, 0xcf),
];
/// Reference-line colours (dark, drawn dashed), distinct from the series palette.
pub(crate) const MARKER_COLOURS: [RGBColor; 4] = [
    RGBColor(0x22, 0x22, 0x22),
    RGBColor(0xa0, 0x00, 0x00),
    RGBColor(0x00, 0x30, 0x90),
    RGBColor(0x00, 0x60, 0x20),
];
/// Fill colours for shaded ranges (drawn at low opacity).
pub(crate) const SHADE_COLOURS: [RGBColor; 4] = [
    RGBColor(0xff, 0xb0, 0x00),
    RGBColor(0x60, 0xa0, 0xe0),
    RGBColor(0x70, 0xc0, 0x70),
    RGBColor(0xc0, 0x80, 0xe0),
];

/// `#RRGGBB` as the SVG backend writes it.
pub(crate) fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Text safe for an SVG/XML text node: control characters (invalid in XML) become spaces.
pub(crate) fn clean_text(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// Escape `&<>"'` for XML text and attributes, dropping characters XML forbids.
pub(crate) fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Whether a value is plottable.
pub(crate) fn ok(v: f64) -> bool {
    v.is_finite() && v.abs() <= MAX_ABS
}

/// Width and height clamped to a drawable size.
pub(crate) fn clamp_size(w: u32, h: u32) -> (u32, u32) {
    (w.clamp(320, 8000), h.clamp(220, 8000))
}

/// Map a plotting error to [`ReportError::Chart`].
pub(crate) fn chart_err<E: std::fmt::Display>(title: &str) -> impl Fn(E) -> ReportError + '_ {
    move |e| ReportError::Chart {
        title: title.to_string(),
        message: e.to_string(),
    }
}

/// A running min/max of finite values.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Extent(Option<(f64, f64)>);

impl Extent {
    /// Include `v` if it is plottable.
    pub(crate) fn add(&mut self, v: f64) {
        if ok(v) {
            self.0 = Some(match self.0 {
                Some((lo, hi)) => (lo.min(v), hi.max(v)),
                None => (v, v),
            });
        }
    }

    /// The smallest and largest value added, if any.
    pub(crate) fn bounds(&self) -> Option<(f64, f64)> {
        self.0
    }

    /// Whether any value was added.
    pub(crate) fn is_empty(&self) -> bool {
        self.0.is_none()
    }

    /// The range widened by `pad` (a fraction of the span) on each side; a zero span becomes a
    /// small range around the value, and no data becomes `0..1`.
    pub(crate) fn range(&self, pad: f64) -> (f64, f64) {
        match self.0 {
            None => (0.0, 1.0),
            Some((lo, hi)) => {
                let span = hi - lo;
                let scale = lo.abs().max(hi.abs());
                if span <= scale * 1e-9 || span == 0.0 {
                    let d = if scale > 0.0 { scale * 0.05 } else { 1.0 };
                    (lo - d, hi + d)
                } else {
                    (lo - span * pad, hi + span * pad)
                }
            }
        }
    }
}

/// A tick label for `v` on an axis spanning `span`: enough decimals for the tick step,
/// trailing zeros trimmed, scientific notation for very large or very small magnitudes.
pub(crate) fn format_tick(v: f64, span: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let span = if span.is_finite() && span > 0.0 {
        span
    } else {
        1.0
    };
    let mag = v.abs();
    if mag >= 1e6 || (mag > 0.0 && mag < 1e-4 && span < 1e-3) {
        let s = format!("{v:.2e}");
        return s.replace(".00e", "e").replace("0e", "e");
    }
    if mag < span * 1e-9 {
        return "0".to_string();
    }
    let decimals = (-(span / 10.0).log10()).ceil() + 1.0;
    let decimals = decimals.clamp(0.0, 10.0) as usize;
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".to_string();
    }
    s
}

/// The longest tick label (in characters) an axis over `lo..hi` is likely to show.
pub(crate) fn tick_label_len(lo: f64, hi: f64, negate: bool) -> usize {
    let span = hi - lo;
    let sign = if negate { -1.0 } else { 1.0 };
    (0..=10)
        .map(|i| {
            format_tick(sign * (lo + span * i as f64 / 10.0), span)
                .chars()
                .count()
        })
        .max()
        .unwrap_or(1)
}

/// Estimated pixel width of `text` at `size` (the same estimate plotters uses without fonts).
pub(crate) fn text_width(text: &str, size: f64) -> f64 {
    size / 1.24 / 1.24 * 0.7 * text.chars().count() as f64
}

/// Insert `<desc>` (and `<title>`) right after the opening `<svg ...>` tag.
pub(crate) fn insert_desc(svg: String, title: &str, desc: &str) -> String {
    let Some(start) = svg.find("<svg") else {
        return svg;
    };
    let Some(end) = svg[start..].find('>').map(|i| start + i + 1) else {
        return svg;
    };
    let mut out = String::with_capacity(svg.len() + desc.len() + 64);
    out.push_str(&svg[..end]);
    out.push_str("\n<desc>");
    out.push_str(&xml_escape(desc));
    out.push_str("</desc>\n<title>");
    out.push_str(&xml_escape(title));
    out.push_str("</title>");
    out.push_str(&svg[end..]);
    out
}

/// Legend corners in order of preference (upper right, upper left, lower right, lower left).
pub(crate) fn corner(i: usize) -> SeriesLabelPosition {
    match i {
        1 => SeriesLabelPosition::UpperLeft,
        2 => SeriesLabelPosition::LowerRight,
        3 => SeriesLabelPosition::LowerLeft,
        _ => SeriesLabelPosition::UpperRight,
    }
}

/// How many of `points` a legend box would cover in each [`corner`].
///
/// `points` are in normalised plot coordinates (0..1, y upwards); `box_w`/`box_h` are the
/// legend's estimated size as fractions of the plot.
pub(crate) fn corner_ink(points: &[(f64, f64)], box_w: f64, box_h: f64) -> [usize; 4] {
    [(true, true), (false, true), (true, false), (false, false)].map(|(right, upper)| {
        points
            .iter()
            .filter(|&&(x, y)| {
                let in_x = if right { x >= 1.0 - box_w } else { x <= box_w };
                let in_y = if upper { y >= 1.0 - box_h } else { y <= box_h };
                in_x && in_y
            })
            .count()
    })
}

/// The chart type all our x–y charts use.
pub(crate) type Chart2d<'a, 'b, X = RangedCoordf64, Y = RangedCoordf64> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>;

/// Draw a label with a translucent white box behind it, offset `(dx, dy)` pixels from the
/// data point `at`; `right` anchors the text's right end, `bottom` its bottom edge.
pub(crate) fn draw_boxed_label<X, Y>(
    chart: &mut Chart2d<'_, '_, X, Y>,
    at: (f64, f64),
    text: String,
    (dx, dy): (i32, i32),
    (right, bottom): (bool, bool),
    colour: RGBColor,
) -> Result<(), ReportError>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let size = 13.0;
    let tw = text_width(&text, size).round() as i32;
    let th = 15;
    let x0 = if right { dx - tw } else { dx };
    let y0 = if bottom { dy - th } else { dy };
    let font = (FONT, size)
        .into_font()
        .color(&colour)
        .pos(Pos::new(HPos::Left, VPos::Top));
    let element = EmptyElement::at(at)
        + Rectangle::new(
            [(x0 - 3, y0 - 1), (x0 + tw + 3, y0 + th + 1)],
            WHITE.mix(0.8).filled(),
        )
        + Text::new(text, (x0, y0 + 1), font);
    chart
        .draw_series(std::iter::once(element))
        .map_err(chart_err("label"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks() {
        assert_eq!(format_tick(250.0, 1000.0), "250");
        assert_eq!(format_tick(0.30000000000000004, 1.0), "0.3");
        assert_eq!(format_tick(-0.0, 1.0), "0");
        assert_eq!(format_tick(1e-17, 1.0), "0");
        assert_eq!(format_tick(2.5e6, 1e6), "2.5e6");
        assert_eq!(format_tick(12345.0, 3000.0), "12345");
    }

    #[test]
    fn extent_degenerate() {
        let mut e = Extent::default();
        assert_eq!(e.range(0.05), (0.0, 1.0));
        e.add(f64::NAN);
        e.add(0.0);
        assert_eq!(e.range(0.05), (-1.0, 1.0));
        let mut e = Extent::default();
        e.add(100.0);
        assert_eq!(e.range(0.0), (95.0, 105.0));
    }

    #[test]
    fn desc_goes_after_svg_tag() {
        let s = insert_desc("<svg a=\"1\">\n<rect/></svg>".into(), "T", "x<y");
        assert!(s.starts_with("<svg a=\"1\">\n<desc>x&lt;y</desc>"));
    }
}
