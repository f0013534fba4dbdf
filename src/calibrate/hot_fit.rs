//! The tool's effect learned from the job's own slides (MODEL.md 16.1): the one unknown θ
//! (δ0, or a factor η on the tool's force) for which the model's drag with the tool `D1(θ)`
//! matches the measured drag `Dm` over the slide readings, by bracketed least squares.
//!
//! - **Bracket**: `SSE(θ) = Σ (D1ᵢ(θ) − Dmᵢ)²` on `grid_points` values evenly over the
//!   range; the least and its two neighbours bracket the minimum.
//! - **Polish**: golden-section search inside the bracket, every trial a set of runs (one per
//!   slide), until the bracket is narrower than `tolerance` × the range's width.
//! - **Interval** (decision, MODEL.md says "from the residual scatter"): θ ± 2 standard
//!   errors, `s² = SSE/(n − 1)` over the slope `Σ (∂D1ᵢ/∂θ)²`, the slope from the two grid
//!   values around θ; clamped to the range.
//! - **Alarm**: θ at the range's low end (within the tolerance) means the slides show less
//!   effect than the tool gives at its weakest: it is not working as modelled.
//!
//! Every run is independent and the results are gathered in order, so the fit is the same
//! for any thread count. The stop flag is polled between rounds of runs.

use super::hot_error::HotFitError;
use super::hot_slides::{slide_drags, tool_drag, HotUnknown, SlideDrags, SlideReading, ToolDrag};
use super::toml_fragment::toml_float;
use crate::job::JobContext;
use crate::scenario::Scenario;
use rayon::prelude::*;
use serde::Serialize;

/// Options of [`fit_hot`] (MODEL.md 16.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HotFitOptions {
    /// What is fitted.
    pub unknown: HotUnknown,
    /// The range searched (mm for δ0); default [`HotUnknown::default_range`].
    pub range: (f64, f64),
    /// Values of the bracketing grid (at least 3); default 5.
    pub grid_points: usize,
    /// The polish stops when the bracket is narrower than this fraction of the range;
    /// default 0.02.
    pub tolerance: f64,
    /// Fewest slide readings; default 3 (MODEL.md 16.1).
    pub min_slides: usize,
    /// Fewest bit depths; default 2 (MODEL.md 16.1).
    pub min_depths: usize,
    /// Two bit depths count apart when at least this far apart (m); **decision** default
    /// 10 m (a slide drills a few metres: two readings of one slide are one depth).
    pub min_depth_spread_m: f64,
}

impl HotFitOptions {
    /// The defaults for `unknown`.
    pub fn new(unknown: HotUnknown) -> Self {
        HotFitOptions {
            unknown,
            range: unknown.default_range(),
            grid_points: 5,
            tolerance: 0.02,
            min_slides: 3,
            min_depths: 2,
            min_depth_spread_m: 10.0,
        }
    }
}

/// One slide with the fit: measured drag and the model's with and without the tool.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SlideFit {
    /// The reading and its static drags.
    #[serde(flatten)]
    pub drags: SlideDrags,
    /// The model with the tool at the fitted θ.
    #[serde(flatten)]
    pub with_hot: ToolDrag,
    /// `Dm − D1(θ)` (N).
    #[serde(rename = "residual_N")]
    pub residual_n: f64,
}

/// The tool's effect fitted to slides (MODEL.md 16.1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HotFit {
    /// What was fitted (`delta0` or `hot_force_factor`).
    pub unknown: HotUnknown,
    /// Its unit (`mm` or empty).
    pub unit: &'static str,
    /// The range searched.
    pub range: (f64, f64),
    /// The fitted θ.
    pub value: f64,
    /// The interval's low end (θ − 2 standard errors, within the range).
    pub low: f64,
    /// The interval's high end.
    pub high: f64,
    /// The standard error of θ from the residual scatter (same unit); infinite when the
    /// slides cannot tell θ apart (no slope).
    pub standard_error: f64,
    /// Mean drag reduction of the runs at the fitted θ (what θ implies).
    pub drag_reduction: f64,
    /// RMS of the residuals `Dm − D1(θ)` (N).
    #[serde(rename = "rms_residual_N")]
    pub rms_residual_n: f64,
    /// Whether θ is at the range's low end.
    pub at_low_end: bool,
    /// Whether θ is at the range's high end (the slides would pull it further).
    pub at_high_end: bool,
    /// The alarm: the tool is not working as modelled (θ at the low end).
    pub alarm: Option<String>,
    /// Slide readings fitted.
    pub n_slides: usize,
    /// Distinct bit depths among them.
    pub n_depths: usize,
    /// Dynamic runs made.
    pub runs: usize,
    /// `SSE(θ)` (N²) at each θ tried, in θ order.
    pub cost_curve: Vec<(f64, f64)>,
    /// Per slide.
    pub slides: Vec<SlideFit>,
}

/// The golden-section ratio (√5 − 1)/2.
const GOLDEN: f64 = 0.618_033_988_749_895;

/// The drags with the tool of every slide at one θ.
type Trial = (f64, Vec<ToolDrag>);

/// Fits `options.unknown` to `slides` on `scenario` (MODEL.md 16.1; see the module
/// documentation for the method).
pub fn fit_hot(
    scenario: &Scenario,
    slides: &[SlideReading],
    options: HotFitOptions,
    ctx: &JobContext,
) -> Result<HotFit, HotFitError> {
    check_options(&options)?;
    let options = HotFitOptions {
        grid_points: options.grid_points.max(3),
        tolerance: options.tolerance.max(1e-6),
        ..options
    };
    options.unknown.check(scenario)?;
    let n_depths = check_slides(slides, &options)?;
    let drags: Vec<SlideDrags> = slides
        .iter()
        .map(|r| slide_drags(scenario, r))
        .collect::<Result<_, _>>()?;
    let (low, high) = options.range;
    // Rounds for the progress: the grid, then golden section from an interior bracket of two
    // grid steps down to the tolerance (two starting trials, one per round after).
    let bracket = 2.0 / (options.grid_points - 1) as f64;
    let polish = ((options.tolerance / bracket).ln() / GOLDEN.ln())
        .ceil()
        .max(0.0) as usize;
    let rounds_total = options.grid_points + 2 + polish;
    let mut trials: Vec<Trial> = Vec::new();
    let trial = |theta: f64, trials: &mut Vec<Trial>| -> Result<f64, HotFitError> {
        if ctx.stopped() {
            return Err(HotFitError::Interrupted);
        }
        let with: Vec<ToolDrag> = slides
            .par_iter()
            .map(|r| tool_drag(scenario, r, options.unknown, theta))
            .collect::<Result<_, _>>()?;
        let cost = sse(&drags, &with);
        trials.push((theta, with));
        ctx.report("fitting", trials.len(), rounds_total);
        Ok(cost)
    };
    let grid: Vec<f64> = (0..options.grid_points)
        .map(|i| low + (high - low) * i as f64 / (options.grid_points - 1) as f64)
        .collect();
    let mut costs = Vec::with_capacity(grid.len());
    for &theta in &grid {
        costs.push(trial(theta, &mut trials)?);
    }
    let best = (0..grid.len())
        .min_by(|&a, &b| costs[a].total_cmp(&costs[b]))
        .unwrap_or(0);
    let (mut a, mut b) = (
        grid[best.saturating_sub(1)],
        grid[(best + 1).min(grid.len() - 1)],
    );
    // Golden section (the cost is evaluated at the ends through the grid already).
    let ratio = GOLDEN;
    let width = options.tolerance * (high - low);
    let mut c = b - ratio * (b - a);
    let mut d = a + ratio * (b - a);
    let (mut fc, mut fd) = (trial(c, &mut trials)?, trial(d, &mut trials)?);
    while b - a > width {
        if fc <= fd {
            (b, d, fd) = (d, c, fc);
            c = b - ratio * (b - a);
            fc = trial(c, &mut trials)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + ratio * (b - a);
            fd = trial(d, &mut trials)?;
        }
    }
    Ok(result(&drags, trials, &grid, &options, n_depths))
}

/// The fit from every trial made: the least-cost θ, its interval and the alarm.
fn result(
    drags: &[SlideDrags],
    mut trials: Vec<Trial>,
    grid: &[f64],
    options: &HotFitOptions,
    n_depths: usize,
) -> HotFit {
    let (low, high) = options.range;
    let runs = trials.len() * drags.len();
    trials.sort_by(|x, y| x.0.total_cmp(&y.0));
    let cost_curve: Vec<(f64, f64)> = trials.iter().map(|(t, w)| (*t, sse(drags, w))).collect();
    let best = (0..trials.len())
        .min_by(|&x, &y| cost_curve[x].1.total_cmp(&cost_curve[y].1))
        .expect("the grid was tried");
    let (value, with) = trials[best].clone();
    let n = drags.len();
    let cost = cost_curve[best].1;
    // The slope ∂D1/∂θ per slide from the two grid values around θ.
    let upper = grid
        .iter()
        .position(|&g| g > value)
        .unwrap_or(grid.len() - 1)
        .max(1);
    let at = |theta: f64| {
        &trials
            .iter()
            .find(|(t, _)| *t == theta)
            .expect("a grid trial")
            .1
    };
    let (g0, g1) = (grid[upper - 1], grid[upper]);
    let slope_sq: f64 = at(g0)
        .iter()
        .zip(at(g1))
        .map(|(x, y)| ((y.drag_with_hot_n - x.drag_with_hot_n) / (g1 - g0)).powi(2))
        .sum();
    let variance = cost / (n - 1) as f64;
    let standard_error = (variance / slope_sq).sqrt();
    let half = if standard_error.is_finite() {
        2.0 * standard_error
    } else {
        f64::INFINITY
    };
    let end = options.tolerance * (high - low);
    let at_low_end = value - low <= end;
    let at_high_end = high - value <= end;
    let symbol = options.unknown.symbol();
    let alarm = at_low_end.then(|| {
        format!(
            "{symbol} is at the low end of its range ({}{}): the slides show less drag reduction than the tool gives at its weakest; the tool is not working as modelled",
            toml_float(low, 3),
            match options.unknown.unit() {
                "" => String::new(),
                unit => format!(" {unit}"),
            }
        )
    });
    let drag_reduction = with.iter().map(|w| w.drag_reduction).sum::<f64>() / n as f64;
    let slides = drags
        .iter()
        .zip(&with)
        .map(|(d, w)| SlideFit {
            drags: d.clone(),
            with_hot: *w,
            residual_n: d.measured_drag_n - w.drag_with_hot_n,
        })
        .collect();
    HotFit {
        unknown: options.unknown,
        unit: options.unknown.unit(),
        range: options.range,
        value,
        low: (value - half).max(low),
        high: (value + half).min(high),
        standard_error,
        drag_reduction,
        rms_residual_n: (cost / n as f64).sqrt(),
        at_low_end,
        at_high_end,
        alarm,
        n_slides: n,
        n_depths,
        runs,
        cost_curve,
        slides,
    }
}

/// `Σ (D1ᵢ − Dmᵢ)²` (N²).
fn sse(drags: &[SlideDrags], with: &[ToolDrag]) -> f64 {
    drags
        .iter()
        .zip(with)
        .map(|(d, w)| (w.drag_with_hot_n - d.measured_drag_n).powi(2))
        .sum()
}

fn check_options(options: &HotFitOptions) -> Result<(), HotFitError> {
    let (low, high) = options.range;
    if !(low.is_finite() && high.is_finite() && low > 0.0 && low < high) {
        return Err(HotFitError::BadRange { low, high });
    }
    Ok(())
}

/// The number of distinct bit depths, or the "not enough slides" error.
fn check_slides(slides: &[SlideReading], options: &HotFitOptions) -> Result<usize, HotFitError> {
    let mut depths: Vec<f64> = slides.iter().map(|s| s.bit_md_m).collect();
    depths.sort_by(f64::total_cmp);
    let mut distinct = 0;
    let mut last = f64::NEG_INFINITY;
    for &d in &depths {
        if d - last >= options.min_depth_spread_m {
            distinct += 1;
            last = d;
        }
    }
    if slides.len() >= options.min_slides && distinct >= options.min_depths {
        return Ok(distinct);
    }
    let span = match (depths.first(), depths.last()) {
        (Some(a), Some(b)) => format!("{a:.1}–{b:.1} m MD"),
        _ => "none".to_string(),
    };
    Err(HotFitError::NotEnoughSlides {
        slides: slides.len(),
        depths: distinct,
        span,
        min_slides: options.min_slides,
        min_depths: options.min_depths,
        min_spread_m: options.min_depth_spread_m,
    })
}

impl HotFit {
    /// `calibrate-hot.toml`: the value and its interval under `[optimize.unknowns]` in the
    /// form that table takes (`name = { base, low, high, source }`, δ0 in mm, η a factor),
    /// and for δ0 the value itself in `[friction.dahl]` so the runs use it. `log` names the
    /// slide log in `source`.
    pub fn scenario_fragment(&self, log: &str) -> String {
        let mut s = format!(
            "# calibrate hot on {log}: {} fitted to {} slides at {} bit depths, interval ±2 standard errors; DR at the value {:.1} %\n",
            self.unknown.symbol(),
            self.n_slides,
            self.n_depths,
            100.0 * self.drag_reduction
        );
        if let Some(alarm) = &self.alarm {
            s.push_str(&format!("# ALARM: {alarm}\n"));
        }
        if self.unknown == HotUnknown::Delta0 {
            s.push_str(&format!(
                "[friction.dahl]\ndelta0_mm = {}\n\n",
                toml_float(self.value, 4)
            ));
        }
        s.push_str(&format!(
            "[optimize.unknowns]\n{} = {{ base = {}, low = {}, high = {}, source = \"calibrate hot on {}\" }}\n",
            self.unknown.name(),
            toml_float(self.value, 4),
            toml_float(self.low, 4),
            toml_float(self.high, 4),
            log.replace('\\', "/").replace('"', "'")
        ));
        s
    }
}
