//! Drawing a line chart laid out by `layout`: the shaded ranges, the bands, the series with
//! their end labels, the reference lines with their labels, and the legend (in a corner by
//! plotters, or in the band below the plot by hand).

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::series::DashedLineSeries;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::layout::{Axes, Layout, END_ROW_PX, LABEL_FONT, LABEL_ROW_PX, LEGEND_ROW_PX, MARGIN};
use super::{legend_label, Marker, Prepared};
use crate::report::axis::TickedAxis;
use crate::report::series::{Band, SeriesStyle, DASHES};
use crate::report::svg_util::{
    chart_err, clean_text, draw_boxed_label, ok, reference_line, Chart2d, FONT, MARKER_COLOURS,
    PALETTE, SHADE_COLOURS,
};

/// The chart every part is drawn on.
type Chart<'a, 'b> = Chart2d<'a, 'b, TickedAxis, TickedAxis>;
use crate::report::ReportError;

/// How a legend entry is drawn.
#[derive(Debug, Clone, Copy)]
pub(super) enum Swatch {
    Line(RGBColor),
    Dashed(RGBColor, (u32, u32)),
    Point(RGBColor),
    Fill(RGBColor, f64),
}

/// The shaded x ranges, full height, each its shade (legend: a filled box).
pub(super) fn shaded_ranges<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    shaded: &[(f64, f64, String)],
    a: &Axes,
    legend: &mut Vec<(String, Swatch)>,
) -> Result<(), ReportError> {
    let err = chart_err("shaded range");
    for (k, (lo, hi, label)) in shaded.iter().enumerate() {
        let colour = SHADE_COLOURS[k % SHADE_COLOURS.len()];
        let fill = colour.mix(0.22).filled();
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(*lo, a.y.0), (*hi, a.y.1)],
                fill,
            )))
            .map_err(&err)?
            .label(label.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], fill));
        legend.push((label.clone(), Swatch::Fill(colour, 0.22)));
    }
    Ok(())
}

/// The bands (shaded areas between two curves), in their series' colour.
pub(super) fn bands<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    polygons: &[(usize, Vec<(f64, f64)>)],
    bands: &[Band],
    legend: &mut Vec<(String, Swatch)>,
) -> Result<(), ReportError> {
    let err = chart_err("band");
    for ((colour_of, polygon), band) in polygons.iter().zip(bands) {
        let colour = PALETTE[colour_of % PALETTE.len()];
        let fill = colour.mix(0.2).filled();
        let drawn = chart
            .draw_series(std::iter::once(Polygon::new(polygon.clone(), fill)))
            .map_err(&err)?;
        if !band.name.is_empty() {
            drawn
                .label(clean_text(&band.name))
                .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], fill));
            legend.push((clean_text(&band.name), Swatch::Fill(colour, 0.2)));
        }
    }
    Ok(())
}

/// Every series in its style, a lone point as a dot, and its end label (if any) above its
/// last point, `end_rows[i]` rows up so that no two labels overlap.
pub(super) fn series<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    series: &[Prepared],
    end_rows: &[usize],
    legend: &mut Vec<(String, Swatch)>,
) -> Result<(), ReportError> {
    let err = chart_err("series");
    for (s, &row) in series.iter().zip(end_rows) {
        let c = s.colour;
        let stroke = c.stroke_width(2);
        let label = legend_label(s);
        let pts = s.points.iter().copied();
        let dash = DASHES[s.dash % DASHES.len()];
        let (drawn, swatch) = match s.style {
            SeriesStyle::Line | SeriesStyle::Step => (
                chart
                    .draw_series(LineSeries::new(pts, stroke))
                    .map_err(&err)?,
                Swatch::Line(c),
            ),
            SeriesStyle::Dashed => (
                chart
                    .draw_series(DashedLineSeries::new(pts, dash.0, dash.1, stroke))
                    .map_err(&err)?,
                Swatch::Dashed(c, dash),
            ),
            SeriesStyle::Points => (
                chart
                    .draw_series(pts.map(|p| Circle::new(p, 3, c.filled())))
                    .map_err(&err)?,
                Swatch::Point(c),
            ),
        };
        if s.in_legend {
            drawn
                .label(label.clone())
                .legend(move |(x, y)| swatch_element(swatch, (x, y)));
            legend.push((label, swatch));
        }
        if s.points.len() == 1 && s.style != SeriesStyle::Points {
            chart
                .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, c.filled())))
                .map_err(&err)?;
        }
        if let (Some(text), Some(&end)) = (&s.end_label, s.points.last()) {
            let font = (FONT, LABEL_FONT - 1.0).into_font().color(&c);
            let style = font.pos(Pos::new(HPos::Center, VPos::Bottom));
            let dy = -(2.0 + END_ROW_PX * row as f64) as i32;
            let element = EmptyElement::at(end) + Text::new(text.clone(), (0, dy), style);
            chart.draw_series(std::iter::once(element)).map_err(&err)?;
        }
    }
    Ok(())
}

/// A legend swatch centred vertically at `(x, y)`, 20 px long.
fn swatch_element<DB: DrawingBackend>(
    swatch: Swatch,
    (x, y): (i32, i32),
) -> DynElement<'static, DB, (i32, i32)> {
    match swatch {
        Swatch::Line(c) => {
            PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)).into_dyn()
        }
        Swatch::Dashed(c, (on, off)) => {
            DashedPathElement::new(vec![(x, y), (x + 20, y)], on, off, c.stroke_width(2)).into_dyn()
        }
        Swatch::Point(c) => Circle::new((x + 10, y), 3, c.filled()).into_dyn(),
        Swatch::Fill(c, alpha) => {
            Rectangle::new([(x, y - 6), (x + 20, y + 6)], c.mix(alpha).filled()).into_dyn()
        }
    }
}

/// The vertical reference lines, each label in its row (`rows[k]`) below the top; the
/// horizontal ones, each label above its line at the left.
pub(super) fn markers<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    (vertical, horizontal): (&[Marker], &[Marker]),
    rows: &[usize],
    a: &Axes,
    inverted: bool,
) -> Result<(), ReportError> {
    let err = chart_err("marker");
    let (x0, x1) = a.x;
    let (y0, y1) = a.y;
    for (k, (m, &row)) in vertical.iter().zip(rows).enumerate() {
        if !ok(m.at) {
            continue;
        }
        let c = MARKER_COLOURS[k % MARKER_COLOURS.len()];
        chart
            .draw_series(reference_line((m.at, y0), (m.at, y1), c))
            .map_err(&err)?;
        let right = (m.at - x0) / (x1 - x0) > 0.75;
        let dx = if right { -5 } else { 5 };
        let dy = (4.0 + LABEL_ROW_PX * row as f64) as i32;
        draw_boxed_label(
            chart,
            (m.at, y1),
            clean_text(&m.label),
            (dx, dy),
            (right, false),
            c,
        )?;
    }
    for (k, m) in horizontal.iter().enumerate() {
        if !ok(m.at) {
            continue;
        }
        let at = if inverted { -m.at } else { m.at };
        let c = MARKER_COLOURS[k % MARKER_COLOURS.len()];
        chart
            .draw_series(reference_line((x0, at), (x1, at), c))
            .map_err(&err)?;
        draw_boxed_label(
            chart,
            (x0, at),
            clean_text(&m.label),
            (6, -3),
            (false, true),
            c,
        )?;
    }
    Ok(())
}

/// The legend in the band `area` below the plot: `entries` in rows of the layout's columns,
/// aligned with the plot's left edge.
pub(super) fn legend_below(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    entries: &[(String, Swatch)],
    layout: &Layout,
    columns: usize,
) -> Result<(), ReportError> {
    let err = chart_err("legend");
    let left = (MARGIN + layout.y_area) as i32;
    let font = (FONT, LABEL_FONT).into_font().color(&RGBColor(30, 30, 30));
    let style = font.pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, swatch)) in entries.iter().enumerate() {
        let x = left + ((i % columns) as f64 * layout.legend_column_px) as i32;
        let y = (6.0 + LEGEND_ROW_PX * (i / columns) as f64 + LEGEND_ROW_PX / 2.0) as i32;
        area.draw(&swatch_element(*swatch, (x, y))).map_err(&err)?;
        area.draw(&Text::new(label.clone(), (x + 26, y), style.clone()))
            .map_err(&err)?;
    }
    Ok(())
}
