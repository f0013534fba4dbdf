//! Friction factors from a tripping log cut into segments (issue 12 item 4): every segment's
//! samples binned by bit depth, fitted jointly (both directions, one set of parameters) and
//! per direction (friction factors only, the other parameters at the joint values), with the
//! RMS error per segment and a leave-one-segment-out check (each segment predicted from a
//! fit to the others). Bins where the scenario's string cannot reach are left out and
//! listed.

use super::factor_interval::{factor_intervals, FactorInterval};
use super::fit_quality::{mean_relative_error, r_squared};
use super::friction_factor::{identifiable, FrictionFactorError};
use super::hook_load_fit::{
    bin_hook_load_n, fit_bins, fit_hook_loads, start_params, Efficiency, FitBin, HookLoadFit,
    HookLoadFitOptions, HookLoadParams, SolveCounter,
};
use super::hook_load_operation::HookLoadOperation;
use crate::job::{JobContext, Termination};
use crate::measured::trips::{TripDirection, TripSegment, TripSpan};
use crate::scenario::Scenario;
use rayon::prelude::*;

/// One segment at the joint fit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SegmentFit {
    /// The segment's number, direction and spans.
    #[serde(flatten)]
    pub span: TripSpan,
    /// Samples used (in bins the string reaches).
    pub points: usize,
    /// Bins used.
    pub bins: usize,
    /// Sample-weighted RMS error at the joint fit (N).
    pub rms_n: f64,
    /// Sample-weighted mean error, predicted − measured (N).
    pub mean_error_n: f64,
}

/// One segment predicted from a fit to the other segments.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LeaveOneOut {
    /// The segment left out.
    pub number: usize,
    /// Its direction.
    pub direction: TripDirection,
    /// Its samples.
    pub points: usize,
    /// Friction factor fitted without it (cased, or the one factor).
    pub friction_factor: f64,
    /// Sample-weighted mean error on it, predicted − measured (N).
    pub mean_error_n: f64,
    /// Sample-weighted RMS error on it (N).
    pub rms_n: f64,
    /// Mean relative error on its bins.
    pub mre: f64,
}

/// One bin at the joint fit, for charts and JSON.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BinFit {
    /// Segment number.
    pub segment: usize,
    /// Direction.
    pub direction: TripDirection,
    /// Bit depth (m MD).
    pub md_m: f64,
    /// Median measured hook load (N).
    pub measured_n: f64,
    /// Predicted hook load at the joint fit (N).
    pub predicted_n: f64,
    /// Samples.
    pub count: usize,
}

/// The calibration of a tripping log.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TripCalibration {
    /// Both directions, one parameter set.
    pub joint: HookLoadFit,
    /// Trip out only (friction factors fitted, the rest at the joint values), if any bins.
    pub trip_out: Option<HookLoadFit>,
    /// Trip in only, if any bins.
    pub trip_in: Option<HookLoadFit>,
    /// Per segment at the joint fit.
    pub segments: Vec<SegmentFit>,
    /// Leave-one-segment-out (with two or more segments).
    pub leave_one_out: Vec<LeaveOneOut>,
    /// Every bin at the joint fit.
    pub bins: Vec<BinFit>,
    /// Bins left out because the string cannot be built with the bit there: (segment, MD m).
    pub unreachable_bins: Vec<(usize, f64)>,
    /// Bin width used (m).
    pub bin_width_m: f64,
    /// Each factor's interval at the joint fit, widened to the per-direction fits (the
    /// `[optimize.unknowns]` entries of the fragment).
    pub intervals: Vec<FactorInterval>,
    /// Soft-string solves the whole calibration took.
    pub model_solves: usize,
    /// Whether every fit ran, or the stop flag ended the calibration after the joint fit
    /// (the per-direction and leave-one-out fits not run are missing).
    #[serde(rename = "interrupted")]
    pub termination: Termination,
}

/// The operation of a direction.
pub fn operation_of(direction: TripDirection) -> HookLoadOperation {
    match direction {
        TripDirection::TripOut => HookLoadOperation::PickUp,
        TripDirection::TripIn => HookLoadOperation::SlackOff,
    }
}

/// The bins of every segment, and the (segment, MD) of bins the string cannot reach.
fn segment_bins(
    scenario: &Scenario,
    segments: &[TripSegment],
    bin_width_m: f64,
) -> (Vec<FitBin>, Vec<(usize, f64)>) {
    let mut bins = Vec::new();
    let mut unreachable = Vec::new();
    for s in segments {
        let samples: Vec<(f64, f64, u64)> = s
            .samples
            .iter()
            .map(|x| (x.bit_md_m, x.hook_load_n, x.row as u64))
            .collect();
        let (b, u) = fit_bins(
            scenario,
            s.span.number,
            operation_of(s.span.direction),
            &samples,
            bin_width_m,
        );
        bins.extend(b);
        unreachable.extend(u.into_iter().map(|(md, _)| (s.span.number, md)));
    }
    (bins, unreachable)
}

/// (samples, weighted mean error, weighted RMS error) of bins `idx` predicted as `pred`.
fn error_stats(bins: &[FitBin], idx: &[usize], pred: &[f64]) -> (usize, f64, f64) {
    let n: usize = idx.iter().map(|&i| bins[i].count).sum();
    let w = |i: usize| bins[i].count as f64;
    let mean = idx
        .iter()
        .map(|&i| w(i) * (pred[i] - bins[i].measured_n))
        .sum::<f64>()
        / n.max(1) as f64;
    let rms = (idx
        .iter()
        .map(|&i| w(i) * (pred[i] - bins[i].measured_n).powi(2))
        .sum::<f64>()
        / n.max(1) as f64)
        .sqrt();
    (n, mean, rms)
}

fn of_segment(bins: &[FitBin], number: usize) -> Vec<usize> {
    (0..bins.len())
        .filter(|&i| bins[i].group == number)
        .collect()
}

/// Per-segment figures and per-bin values of `bins` predicted as `predicted`.
fn segment_figures(
    bins: &[FitBin],
    segments: &[TripSegment],
    predicted: &[f64],
) -> (Vec<SegmentFit>, Vec<BinFit>) {
    let figures = segments
        .iter()
        .map(|s| {
            let idx = of_segment(bins, s.span.number);
            let (points, mean_error_n, rms_n) = error_stats(bins, &idx, predicted);
            SegmentFit {
                span: s.span,
                points,
                bins: idx.len(),
                rms_n,
                mean_error_n,
            }
        })
        .collect();
    let bin_fits = bins
        .iter()
        .zip(predicted)
        .map(|(b, &p)| BinFit {
            segment: b.group,
            direction: match b.operation {
                HookLoadOperation::PickUp => TripDirection::TripOut,
                _ => TripDirection::TripIn,
            },
            md_m: b.md_m,
            measured_n: b.measured_n,
            predicted_n: p,
            count: b.count,
        })
        .collect();
    (figures, bin_fits)
}

/// The model at given parameters against a tripping log (`validate` on trips).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TripPrediction {
    /// The parameters used.
    pub params: HookLoadParams,
    /// Per segment.
    pub segments: Vec<SegmentFit>,
    /// Every bin.
    pub bins: Vec<BinFit>,
    /// Sample-weighted RMS error over all bins (N).
    pub rms_n: f64,
    /// Mean relative error of the bin medians.
    pub mre: f64,
    /// Samples compared.
    pub points: usize,
    /// Bins left out because the string cannot be built with the bit there: (segment, MD m).
    pub unreachable_bins: Vec<(usize, f64)>,
}

/// The model at `params` (pick-up for trip-out bins, slack-off for trip-in bins) against the
/// binned segments.
pub fn predict_trips(
    scenario: &Scenario,
    segments: &[TripSegment],
    bin_width_m: f64,
    params: &HookLoadParams,
) -> TripPrediction {
    let counter = SolveCounter::default();
    let (bins, unreachable_bins) = segment_bins(scenario, segments, bin_width_m);
    let predicted: Vec<f64> = bins
        .par_iter()
        .map(|b| bin_hook_load_n(b, params, scenario.operation.wob_n, &counter))
        .collect();
    let all: Vec<usize> = (0..bins.len()).collect();
    let (points, _, rms_n) = error_stats(&bins, &all, &predicted);
    let measured: Vec<f64> = bins.iter().map(|b| b.measured_n).collect();
    let (segments, bins) = segment_figures(&bins, segments, &predicted);
    TripPrediction {
        params: *params,
        segments,
        bins,
        rms_n,
        mre: mean_relative_error(&predicted, &measured),
        points,
        unreachable_bins,
    }
}

/// Calibrates on `segments` (see the module documentation). `ctx` is told after each fit
/// (stage "fitting": the joint fit, the two directions, one per segment left out) and its stop
/// flag is polled before each fit after the joint one: once set, the fits not run are left out
/// and the calibration is `Termination::Interrupted`.
pub fn calibrate_trips(
    scenario: &Scenario,
    segments: &[TripSegment],
    bin_width_m: f64,
    options: &HookLoadFitOptions,
    ctx: &JobContext,
) -> Result<TripCalibration, FrictionFactorError> {
    let (bins, unreachable_bins) = segment_bins(scenario, segments, bin_width_m);
    check_fittable(&bins, options)?;
    let leave_one_out_fits = if segments.len() < 2 {
        0
    } else {
        segments.len()
    };
    let fitter = Fitter {
        bins: &bins,
        options,
        wob_n: scenario.operation.wob_n,
        counter: SolveCounter::default(),
        ctx,
        done: std::cell::Cell::new(0),
        fits: 3 + leave_one_out_fits,
    };
    let joint = fitter.fit(&bins, options, start_params(options));
    let trip_out = fitter.per_direction(HookLoadOperation::PickUp, &joint);
    let trip_in = fitter.per_direction(HookLoadOperation::SlackOff, &joint);
    let predicted: Vec<f64> = bins
        .iter()
        .map(|b| bin_hook_load_n(b, &joint.params, fitter.wob_n, &fitter.counter))
        .collect();
    let (segment_fits, bin_fits) = segment_figures(&bins, segments, &predicted);
    let measured: Vec<f64> = bins.iter().map(|b| b.measured_n).collect();
    let directions: Vec<&HookLoadFit> = trip_out.iter().chain(&trip_in).collect();
    let intervals = factor_intervals(&joint, r_squared(&predicted, &measured), &directions);
    let leave_one_out = if leave_one_out_fits == 0 {
        Vec::new()
    } else {
        segments
            .iter()
            .filter_map(|s| fitter.leave_segment_out(s, &joint))
            .collect()
    };
    Ok(TripCalibration {
        joint,
        trip_out,
        trip_in,
        segments: segment_fits,
        leave_one_out,
        bins: bin_fits,
        unreachable_bins,
        bin_width_m,
        intervals,
        model_solves: fitter.counter.get(),
        termination: ctx.termination(),
    })
}

/// Refuses bins that cannot determine the factors: fewer bins than factors, or (with
/// `separate`) no bin telling the cased and open-hole factors apart.
fn check_fittable(
    bins: &[FitBin],
    options: &HookLoadFitOptions,
) -> Result<(), FrictionFactorError> {
    if bins.len() < 1 + usize::from(options.separate) {
        return Err(FrictionFactorError::TooFewPoints {
            source_name: "the trip segments".into(),
            factors: 1 + usize::from(options.separate),
            got: bins.len(),
        });
    }
    if options.separate {
        let masks: Vec<Vec<bool>> = bins.iter().map(|b| b.cased.clone()).collect();
        identifiable(&masks, "the trip segments")?;
    }
    Ok(())
}

/// The fits of one calibration: the bins, the solve count and the progress told to `ctx`.
struct Fitter<'a> {
    /// Every segment's bins.
    bins: &'a [FitBin],
    /// What the joint fit fits.
    options: &'a HookLoadFitOptions,
    /// WOB of sliding bins (N).
    wob_n: f64,
    /// Soft-string solves so far.
    counter: SolveCounter,
    /// Told after each fit; its stop flag ends the calibration.
    ctx: &'a JobContext<'a>,
    /// Fits done (or skipped as empty) so far.
    done: std::cell::Cell<usize>,
    /// Fits in all: joint, two directions, the segments left out.
    fits: usize,
}

impl Fitter<'_> {
    /// Fits `bins` with `options` from `start` and reports one more fit done.
    fn fit(
        &self,
        bins: &[FitBin],
        options: &HookLoadFitOptions,
        start: HookLoadParams,
    ) -> HookLoadFit {
        let fit = fit_hook_loads(bins, options, start, self.wob_n, &self.counter);
        self.fitted();
        fit
    }

    /// Reports one more fit done (stage "fitting").
    fn fitted(&self) {
        self.done.set(self.done.get() + 1);
        self.ctx.report("fitting", self.done.get(), self.fits);
    }

    /// The friction factors fitted to the bins of `op` alone, block weight and hook-load
    /// factors held at `joint`; `None` when stopped or without bins of `op`.
    fn per_direction(&self, op: HookLoadOperation, joint: &HookLoadFit) -> Option<HookLoadFit> {
        if self.ctx.stopped() {
            return None;
        }
        let sub: Vec<FitBin> = self
            .bins
            .iter()
            .filter(|b| b.operation == op)
            .cloned()
            .collect();
        if sub.is_empty() {
            self.fitted();
            return None;
        }
        let held = HookLoadFitOptions {
            fit_block_weight: false,
            efficiency: Efficiency::Fixed {
                trip_out: joint.params.efficiency_out,
                trip_in: joint.params.efficiency_in,
            },
            block_weight_n: joint.params.block_weight_n,
            ..*self.options
        };
        Some(self.fit(&sub, &held, joint.params))
    }

    /// Segment `s` predicted from a fit (started at `joint`) to the other segments; `None`
    /// when stopped, or when `s` or the rest has no bins.
    fn leave_segment_out(&self, s: &TripSegment, joint: &HookLoadFit) -> Option<LeaveOneOut> {
        if self.ctx.stopped() {
            return None;
        }
        let bins = self.bins;
        let idx = of_segment(bins, s.span.number);
        let rest: Vec<FitBin> = bins
            .iter()
            .filter(|b| b.group != s.span.number)
            .cloned()
            .collect();
        if idx.is_empty() || rest.is_empty() {
            return None;
        }
        let fit = self.fit(&rest, self.options, joint.params);
        let mut pred = vec![f64::NAN; bins.len()];
        for &i in &idx {
            pred[i] = bin_hook_load_n(&bins[i], &fit.params, self.wob_n, &self.counter);
        }
        let (points, mean_error_n, rms_n) = error_stats(bins, &idx, &pred);
        let p: Vec<f64> = idx.iter().map(|&i| pred[i]).collect();
        let m: Vec<f64> = idx.iter().map(|&i| bins[i].measured_n).collect();
        Some(LeaveOneOut {
            number: s.span.number,
            direction: s.span.direction,
            points,
            friction_factor: fit.params.mu_cased,
            mean_error_n,
            rms_n,
            mre: mean_relative_error(&p, &m),
        })
    }
}
