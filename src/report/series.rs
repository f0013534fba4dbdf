//! What a line chart draws: its series, reference lines and shaded bands.

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SeriesStyle {
    /// A solid line through the points.
    #[default]
    Line,
    /// A dashed line through the points.
    Dashed,
    /// A dot at each point, no line.
    Points,
    /// A staircase: each value holds until the next point's `x`.
    Step,
}

impl SeriesStyle {
    pub(crate) fn as_str(self) -> &'static str {
        match self {
            SeriesStyle::Line => "line",
            SeriesStyle::Dashed => "dashed",
            SeriesStyle::Points => "points",
            SeriesStyle::Step => "step",
        }
    }
}

/// One named data series of a [`LineChart`].
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend name (include units or context, e.g. `Tension, static (kN)`).
    pub name: String,
    /// `(x, y)` points in drawing order; points with a non-finite coordinate (or one beyond
    /// ±1e100) are skipped.
    pub points: Vec<(f64, f64)>,
    /// How the series is drawn.
    pub style: SeriesStyle,
    /// Whether it has its own legend entry (a family of lines can share one).
    pub in_legend: bool,
    /// Draw it in the colour of the series at this index instead of its own.
    pub colour_of: Option<usize>,
    /// Text written at its last point (a drag chart's friction factor at each line's end).
    pub end_label: Option<String>,
    /// Which dash pattern a dashed series uses ([`DASHES`], cycled): one per friction
    /// factor, so a μ reads the same on every operation and every page.
    pub dash: usize,
}

/// The dash patterns of dashed series, `(dash, gap)` in pixels.
pub(crate) const DASHES: [(u32, u32); 4] = [(8, 5), (3, 3), (14, 4), (6, 2)];

impl Series {
    /// A series with the given style.
    pub fn new(name: &str, points: Vec<(f64, f64)>, style: SeriesStyle) -> Self {
        Series {
            name: name.to_string(),
            points,
            style,
            in_legend: true,
            colour_of: None,
            end_label: None,
            dash: 0,
        }
    }

    /// The same series without a legend entry of its own.
    pub fn unlisted(self) -> Self {
        Series {
            in_legend: false,
            ..self
        }
    }

    /// The same series in the colour of the series at `index`.
    pub fn coloured_as(self, index: usize) -> Self {
        Series {
            colour_of: Some(index),
            ..self
        }
    }

    /// The same series with `text` written at its last point.
    pub fn labelled_at_end(self, text: &str) -> Self {
        Series {
            end_label: Some(text.to_string()),
            ..self
        }
    }

    /// The same series drawn with dash pattern `k` (see [`Series::dash`]).
    pub fn dashed_as(self, k: usize) -> Self {
        Series { dash: k, ..self }
    }

    /// A solid-line series.
    pub fn line(name: &str, points: Vec<(f64, f64)>) -> Self {
        Self::new(name, points, SeriesStyle::Line)
    }
}

/// A labelled reference line (vertical: at an `x`; horizontal: at a `y`), drawn dashed.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Position on the axis the line crosses.
    pub at: f64,
    /// Text drawn next to the line, e.g. `HOT at 2450 m`.
    pub label: String,
}

impl Marker {
    /// A marker at `at` with `label`.
    pub fn new(at: f64, label: &str) -> Self {
        Marker {
            at,
            label: label.to_string(),
        }
    }
}

/// A shaded area between two curves, e.g. the uncertainty band of a DR curve: the polygon
/// through `lower` and back along `upper`, in the colour of the series at `colour_of`.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Legend name.
    pub name: String,
    /// One edge, `(x, y)` in drawing order.
    pub lower: Vec<(f64, f64)>,
    /// The other edge, `(x, y)` in the same order as `lower`.
    pub upper: Vec<(f64, f64)>,
    /// Fill in the colour of the series at this index.
    pub colour_of: usize,
}
