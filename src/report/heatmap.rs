//! Heat maps: a value over a 2-D grid (e.g. drag reduction over HOT placement × amplitude).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::svg_util::{
    chart_err, clamp_size, clean_text, draw_no_data, format_tick, hex, insert_desc, label_axes,
    label_y_axis, ok, text_width, y_label_area_px, Chart2d, Extent, FONT,
};
use super::ReportError;

/// Colour of missing or infeasible (NaN) cells.
const MISSING: RGBColor = RGBColor(0xbe, 0xbe, 0xbe);
const SIDE_WIDTH: u32 = 160;
const MARGIN: u32 = 12;
const X_LABEL_AREA: u32 = 46;
const NAN_AREA: u32 = 64;
const COLOUR_STEPS: usize = 128;

/// A colour map of `values[iy][ix]` over cell centres `x` × `y`, rendered with
/// [`HeatMap::to_svg`], with a colour bar. NaN (or missing) cells are drawn grey and counted
/// in a legend under the colour bar.
///
/// Cell edges lie half-way between neighbouring centres, so uneven grids are drawn
/// faithfully. Centres need not be sorted; non-finite or repeated centres are dropped.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Title above the chart.
    pub title: String,
    /// X axis label, with units.
    pub x_label: String,
    /// Y axis label, with units.
    pub y_label: String,
    /// What the colour shows, with units (also the series name in `<desc>`).
    pub colour_label: String,
    /// Cell centres along x.
    pub x: Vec<f64>,
    /// Cell centres along y.
    pub y: Vec<f64>,
    /// `values[iy][ix]`; short rows or missing rows count as NaN.
    pub values: Vec<Vec<f64>>,
    /// A point to mark (e.g. the best placement), in axis coordinates.
    pub highlight: Option<(f64, f64)>,
    /// Width in pixels (clamped to 320..=8000).
    pub width: u32,
    /// Height in pixels (clamped to 220..=8000).
    pub height: u32,
}

/// Sorted, de-duplicated axis: original indices in order and the cell edges.
struct Axis {
    order: Vec<usize>,
    edges: Vec<f64>,
}

impl Axis {
    fn new(centres: &[f64]) -> Self {
        let mut order: Vec<usize> = (0..centres.len()).filter(|&i| ok(centres[i])).collect();
        order.sort_by(|&a, &b| centres[a].total_cmp(&centres[b]));
        order.dedup_by(|a, b| centres[*a] == centres[*b]);
        let c: Vec<f64> = order.iter().map(|&i| centres[i]).collect();
        let edges = match c.len() {
            0 => Vec::new(),
            1 => {
                let d = if c[0] != 0.0 { c[0].abs() * 0.05 } else { 0.5 };
                vec![c[0] - d, c[0] + d]
            }
            n => {
                let mut e = Vec::with_capacity(n + 1);
                e.push(c[0] - (c[1] - c[0]) / 2.0);
                e.extend(c.windows(2).map(|w| w[0] + (w[1] - w[0]) / 2.0));
                e.push(c[n - 1] + (c[n - 1] - c[n - 2]) / 2.0);
                e
            }
        };
        Axis { order, edges }
    }

    fn range(&self) -> (f64, f64) {
        match (self.edges.first(), self.edges.last()) {
            (Some(&a), Some(&b)) if b > a => (a, b),
            _ => (0.0, 1.0),
        }
    }
}

/// The viridis colour map at `t` in 0..=1.
pub(crate) fn viridis(t: f64) -> RGBColor {
    const STOPS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 44, 122),
        (59, 81, 139),
        (44, 113, 142),
        (33, 144, 141),
        (39, 173, 129),
        (92, 200, 99),
        (170, 220, 50),
        (253, 231, 37),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let pos = t * (STOPS.len() - 1) as f64;
    let i = (pos.floor() as usize).min(STOPS.len() - 2);
    let f = pos - i as f64;
    let lerp = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

impl HeatMap {
    /// An empty 900×500 heat map.
    pub fn new(title: &str, x_label: &str, y_label: &str, colour_label: &str) -> Self {
        HeatMap {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            colour_label: colour_label.to_string(),
            x: Vec::new(),
            y: Vec::new(),
            values: Vec::new(),
            highlight: None,
            width: 900,
            height: 500,
        }
    }

    fn value(&self, ix: usize, iy: usize) -> f64 {
        self.values
            .get(iy)
            .and_then(|r| r.get(ix))
            .copied()
            .filter(|v| ok(*v))
            .unwrap_or(f64::NAN)
    }

    /// Render to a standalone SVG document. Never panics; an empty grid gives a framed chart
    /// saying "no data".
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let grid = self.grid();
        let mut buf = String::new();
        self.draw(&mut buf, &grid)?;
        Ok(insert_desc(buf, &grid.title, &self.describe(&grid)))
    }

    /// The grid: the sorted axes and their ranges, the colour scale over the cells' values,
    /// the missing cells, and the highlight if it lies on the grid.
    fn grid(&self) -> Grid {
        let ax = Axis::new(&self.x);
        let ay = Axis::new(&self.y);
        let (x, y) = (ax.range(), ay.range());
        let mut ve = Extent::default();
        let mut missing = 0usize;
        for &iy in &ay.order {
            for &ix in &ax.order {
                let v = self.value(ix, iy);
                if v.is_nan() {
                    missing += 1;
                }
                ve.add(v);
            }
        }
        let cells = ax.order.len() * ay.order.len();
        let best = self.highlight.filter(|&(px, py)| {
            ok(px) && ok(py) && cells > 0 && (x.0..=x.1).contains(&px) && (y.0..=y.1).contains(&py)
        });
        Grid {
            title: clean_text(&self.title),
            ax,
            ay,
            x,
            y,
            v: ve.range(0.0),
            has_values: !ve.is_empty(),
            cells,
            missing,
            best,
        }
    }

    /// Draw the chart into `buf`: the title, the plot (left) and the colour bar with the
    /// key of missing cells (right).
    fn draw(&self, buf: &mut String, grid: &Grid) -> Result<(), ReportError> {
        let err = chart_err(&grid.title);
        let (w, h) = clamp_size(self.width, self.height);
        let root = SVGBackend::with_string(buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        let area = if grid.title.is_empty() {
            root.clone()
        } else {
            root.margin(10, 0, 0, 0)
                .titled(&grid.title, (FONT, 22).into_font().style(FontStyle::Bold))
                .map_err(&err)?
        };
        let (aw, _) = area.dim_in_pixel();
        let (main, side) = area.split_horizontally(aw.saturating_sub(SIDE_WIDTH));
        self.draw_plot(&main, grid)?;
        self.draw_colour_bar(&side, grid)?;
        root.present().map_err(&err)?;
        Ok(())
    }

    /// The plot on `area`: the labelled axes, the cells, "no data" when there are none, and
    /// the highlighted point.
    fn draw_plot(&self, area: &Area<'_>, grid: &Grid) -> Result<(), ReportError> {
        let err = chart_err(&grid.title);
        let ((x0, x1), (y0, y1)) = (grid.x, grid.y);
        let mut chart = ChartBuilder::on(area)
            .margin(MARGIN)
            .x_label_area_size(X_LABEL_AREA)
            .y_label_area_size(y_label_area_px(y0, y1, false))
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(&err)?;
        let (xspan, yspan) = (x1 - x0, y1 - y0);
        let xf = move |v: &f64| format_tick(*v, xspan);
        let yf = move |v: &f64| format_tick(*v, yspan);
        label_axes(
            chart.configure_mesh().disable_mesh(),
            &self.x_label,
            &self.y_label,
            &xf,
            &yf,
        )
        .draw()
        .map_err(&err)?;
        chart.draw_series(self.cells(grid)).map_err(&err)?;
        if grid.cells == 0 {
            draw_no_data(&mut chart, ((x0 + x1) / 2.0, (y0 + y1) / 2.0))?;
        }
        if let Some(p) = grid.best {
            draw_best(&mut chart, p, grid)?;
        }
        Ok(())
    }

    /// The cells between their edges, each in its value's viridis colour (grey when NaN).
    fn cells(&self, grid: &Grid) -> Vec<Rectangle<(f64, f64)>> {
        let (ax, ay) = (&grid.ax, &grid.ay);
        let (v0, v1) = grid.v;
        let mut rects = Vec::with_capacity(grid.cells);
        for (ky, &iy) in ay.order.iter().enumerate() {
            for (kx, &ix) in ax.order.iter().enumerate() {
                let v = self.value(ix, iy);
                let colour = if v.is_nan() {
                    MISSING
                } else {
                    viridis((v - v0) / (v1 - v0))
                };
                rects.push(Rectangle::new(
                    [
                        (ax.edges[kx], ay.edges[ky]),
                        (ax.edges[kx + 1], ay.edges[ky + 1]),
                    ],
                    colour.filled(),
                ));
            }
        }
        rects
    }

    /// The colour bar on the right (`side`), aligned with the plot area and labelled with
    /// what the colour shows; under it, the key of missing cells when there are any.
    fn draw_colour_bar(&self, side: &Area<'_>, grid: &Grid) -> Result<(), ReportError> {
        let err = chart_err(&grid.title);
        let (_, sh) = side.dim_in_pixel();
        let (bar_area, nan_area) = side.split_vertically(sh.saturating_sub(NAN_AREA));
        let (v0, v1) = grid.v;
        let mut bar = ChartBuilder::on(&bar_area)
            .margin_top(MARGIN)
            .margin_bottom(0)
            .margin_left(22)
            .margin_right(4)
            .right_y_label_area_size(80)
            .build_cartesian_2d(0.0..1.0, v0..v1)
            .map_err(&err)?;
        let vspan = v1 - v0;
        let vf = move |v: &f64| format_tick(*v, vspan);
        label_y_axis(
            bar.configure_mesh().disable_mesh().x_labels(0),
            &self.colour_label,
            &vf,
        )
        .draw()
        .map_err(&err)?;
        bar.draw_series((0..COLOUR_STEPS).map(|k| {
            let t0 = k as f64 / COLOUR_STEPS as f64;
            let t1 = (k + 1) as f64 / COLOUR_STEPS as f64;
            Rectangle::new(
                [(0.0, v0 + t0 * vspan), (1.0, v0 + t1 * vspan)],
                viridis((t0 + t1) / 2.0).filled(),
            )
        }))
        .map_err(&err)?;
        if grid.missing > 0 {
            draw_missing_key(&nan_area, grid)?;
        }
        Ok(())
    }

    /// The `<desc>` text: the title and labels, the series line (cells, finite and missing
    /// ones, grid size, the colour scale's range when any value is plottable), the missing
    /// colour and the highlighted point.
    fn describe(&self, grid: &Grid) -> String {
        let mut d = format!(
            "hotadvisor heat map {:?}; x: {:?}; y: {:?}; colour: {:?}\n",
            grid.title,
            clean_text(&self.x_label),
            clean_text(&self.y_label),
            clean_text(&self.colour_label)
        );
        let name = if self.colour_label.is_empty() {
            "value".to_string()
        } else {
            clean_text(&self.colour_label)
        };
        d.push_str(&format!(
            "series {:?} points={} finite={} missing={} grid={}x{}",
            name,
            grid.cells,
            grid.cells - grid.missing,
            grid.missing,
            grid.ax.order.len(),
            grid.ay.order.len()
        ));
        if grid.has_values {
            d.push_str(&format!(" range={}..{}", grid.v.0, grid.v.1));
        }
        d.push_str(&format!("\nmissing colour={}\n", hex(MISSING)));
        if let Some((x, y)) = grid.best {
            d.push_str(&format!("best x={x} y={y}\n"));
        }
        d
    }
}

/// A drawing area of the heat map's SVG.
type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;

/// A heat map's grid and what is drawn from it, worked out before anything is drawn.
struct Grid {
    /// The cleaned title (empty: no caption).
    title: String,
    /// The x axis: its cells in order and their edges.
    ax: Axis,
    /// The y axis: its cells in order and their edges.
    ay: Axis,
    /// The x axis's range (the outer cell edges; `0..1` without cells).
    x: (f64, f64),
    /// The y axis's range (the outer cell edges; `0..1` without cells).
    y: (f64, f64),
    /// The colour scale's range (`0..1` without plottable values).
    v: (f64, f64),
    /// Whether any cell has a plottable value.
    has_values: bool,
    /// How many cells the grid has.
    cells: usize,
    /// How many of them are NaN, infeasible or missing.
    missing: usize,
    /// The point to mark, when it lies on the grid.
    best: Option<(f64, f64)>,
}

/// The highlighted point `p`: a ringed circle, with its coordinates in a white box beside
/// it, on the side away from the plot's right and top edges.
fn draw_best(chart: &mut Chart2d<'_, '_>, p: (f64, f64), grid: &Grid) -> Result<(), ReportError> {
    let ((x0, x1), (y0, y1)) = (grid.x, grid.y);
    let (xspan, yspan) = (x1 - x0, y1 - y0);
    let label = format!(
        "best: {}, {}",
        format_tick(p.0, xspan / 10.0),
        format_tick(p.1, yspan / 10.0)
    );
    let tw = text_width(&label, 13.0) as i32 + 10;
    let left = (p.0 - x0) / xspan > 0.65;
    let top = (p.1 - y0) / yspan > 0.8;
    let bx = if left { -14 - tw } else { 14 };
    let by = if top { 8 } else { -30 };
    let font = (FONT, 13)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Top));
    chart
        .draw_series(std::iter::once(
            EmptyElement::at(p)
                + Circle::new((0, 0), 9, WHITE.stroke_width(4))
                + Circle::new((0, 0), 9, BLACK.stroke_width(2))
                + Rectangle::new([(bx, by), (bx + tw, by + 22)], WHITE.mix(0.9).filled())
                + Text::new(label, (bx + 5, by + 4), font),
        ))
        .map_err(chart_err(&grid.title))?;
    Ok(())
}

/// The key of missing cells on `area` (under the colour bar): a grey swatch, "infeasible /
/// missing" and how many of the cells.
fn draw_missing_key(area: &Area<'_>, grid: &Grid) -> Result<(), ReportError> {
    let font = (FONT, 12)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Top));
    let count = format!("({} of {} cells)", grid.missing, grid.cells);
    area.draw(
        &(EmptyElement::at((22, 14))
            + Rectangle::new([(0, 0), (16, 16)], MISSING.filled())
            + Rectangle::new([(0, 0), (16, 16)], RGBColor(90, 90, 90))
            + Text::new("infeasible / missing", (22, 2), font.clone())
            + Text::new(count, (22, 20), font)),
    )
    .map_err(chart_err(&grid.title))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_sorts_and_dedups() {
        let a = Axis::new(&[3.0, 1.0, f64::NAN, 2.0, 1.0]);
        assert_eq!(a.order, vec![1, 3, 0]);
        assert_eq!(a.edges, vec![0.5, 1.5, 2.5, 3.5]);
        assert_eq!(Axis::new(&[0.0]).edges, vec![-0.5, 0.5]);
        assert!(Axis::new(&[]).edges.is_empty());
    }

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }
}
