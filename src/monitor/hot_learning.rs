//! The tool's effect learned as slides come in (MODEL.md 16.1, issue 28 item 4): with a HOT
//! in the string, every slide reading with a WOB is kept, and once there are enough (the
//! `calibrate hot` rule: 3 slides at 2 bit depths 10 m apart) the fit `calibrate hot` runs
//! ([`crate::calibrate::fit_hot`], the same function) is made again, only when a new slide
//! reading arrives. Before that the state says how many slides it still needs.
//!
//! **Decisions**: the unknown is `δ0` where the scheme has the Dahl law, else the force factor
//! η (as `calibrate hot --fit force`), over `calibrate hot`'s default range; slides outside
//! the string's time window are left out (made with another string).

use super::readings::Operation;
use super::Reading;
use crate::calibrate::{fit_hot, HotFit, HotFitError, HotFitOptions, HotUnknown, SlideReading};
use crate::job::JobContext;
use crate::scenario::Scenario;
use std::sync::atomic::AtomicBool;

/// Where the learning of the tool's effect stands.
#[derive(Debug, Clone, PartialEq)]
pub enum HotLearningState {
    /// Not enough slides yet: what it has and what it still needs (in words).
    NeedsSlides {
        /// Slide readings with a WOB so far.
        slides: usize,
        /// Distinct bit depths among them.
        depths: usize,
        /// More slides needed (at least).
        more_slides: usize,
        /// More bit depths needed (at least).
        more_depths: usize,
    },
    /// The fit of the slides so far.
    Fitted(Box<HotFit>),
    /// The fit failed (a run failed, or the scheme has no unknown to fit): why.
    Failed(String),
}

/// The slides kept and the latest fit.
#[derive(Debug, Clone, PartialEq)]
pub struct HotLearning {
    /// What is fitted.
    pub unknown: HotUnknown,
    /// The slide readings with a WOB, in order.
    pub slides: Vec<SlideReading>,
    /// The state after the latest slide.
    pub state: HotLearningState,
}

impl HotLearning {
    /// The learning for `scenario`, `None` without a HOT with force in the string.
    pub fn new(scenario: &Scenario) -> Option<HotLearning> {
        if scenario.hot.setting.amplitude_n <= 0.0 {
            return None;
        }
        let unknown = if HotUnknown::Delta0.check(scenario).is_ok() {
            HotUnknown::Delta0
        } else {
            HotUnknown::Force
        };
        let options = HotFitOptions::new(unknown);
        Some(HotLearning {
            unknown,
            slides: Vec::new(),
            state: HotLearningState::NeedsSlides {
                slides: 0,
                depths: 0,
                more_slides: options.min_slides,
                more_depths: options.min_depths,
            },
        })
    }

    /// Takes `reading` if it is a slide with a WOB made with the scenario's string (true),
    /// without refitting; other readings change nothing (false).
    pub fn push_slide(&mut self, scenario: &Scenario, reading: &Reading, place: String) -> bool {
        let raw = &reading.raw;
        let Some(wob_n) = raw.wob_n.filter(|w| w.is_finite()) else {
            return false;
        };
        if raw.operation != Operation::Slide
            || scenario
                .operation
                .outside_string_window(raw.time_s)
                .is_some()
        {
            return false;
        }
        self.slides.push(SlideReading {
            time_s: raw.time_s,
            bit_md_m: raw.bit_md_m,
            hook_load_n: raw.value,
            wob_n,
            place,
        });
        true
    }

    /// Takes `reading` as [`HotLearning::push_slide`] does and refits at once when it was a
    /// slide (the fit blocks: the monitor of a finished log does this).
    pub fn add(&mut self, scenario: &Scenario, reading: &Reading, place: String) {
        if self.push_slide(scenario, reading, place) {
            let stop = AtomicBool::new(false);
            self.state = fit_state(
                scenario,
                self.unknown,
                &self.slides,
                &JobContext::quiet(&stop),
            );
        }
    }

    /// The fit when it is sound enough to use in the plan update (MODEL.md 10.1: a fit at a
    /// bound is never used): fitted, inside its range at both ends, with a finite standard
    /// error; else why not, in words.
    pub fn sound_fit(&self) -> Result<&HotFit, String> {
        let symbol = self.unknown.symbol();
        match &self.state {
            HotLearningState::Fitted(fit) if fit.at_low_end || fit.at_high_end => Err(format!(
                "the fitted {symbol} is at the {} end of its range (not sound)",
                if fit.at_low_end { "low" } else { "high" }
            )),
            HotLearningState::Fitted(fit) if !fit.standard_error.is_finite() => Err(format!(
                "the slides cannot tell {symbol} apart (no standard error; not sound)"
            )),
            HotLearningState::Fitted(fit) => Ok(fit),
            HotLearningState::NeedsSlides { .. } => Err(format!("{symbol} is not fitted yet")),
            HotLearningState::Failed(why) => Err(format!("the fit of {symbol} failed: {why}")),
        }
    }

    /// The state in words, for the page and the console.
    pub fn describe(&self) -> String {
        let symbol = self.unknown.symbol();
        let unit = self.unknown.unit();
        match &self.state {
            HotLearningState::NeedsSlides {
                slides,
                depths,
                more_slides,
                more_depths,
            } => format!(
                "the tool's effect ({symbol}) is learned from 3 slides with a WOB at 2 bit depths 10 m apart: {slides} slide(s) at {depths} bit depth(s) so far; {} more slide(s){} needed",
                more_slides.max(&usize::from(*more_depths > 0)),
                if *more_depths > 0 {
                    format!(", at {more_depths} more bit depth(s)")
                } else {
                    String::new()
                }
            ),
            HotLearningState::Fitted(fit) => format!(
                "{symbol} = {:.3} {unit} ({:.3} to {:.3}) from {} slides at {} bit depths: drag reduction {:.1} %{}",
                fit.value,
                fit.low,
                fit.high,
                fit.n_slides,
                fit.n_depths,
                100.0 * fit.drag_reduction,
                fit.alarm.as_ref().map_or(String::new(), |a| format!("; ALARM: {a}"))
            ),
            HotLearningState::Failed(why) => format!("the tool's effect could not be fitted: {why}"),
        }
    }
}

/// The learning state of a fit of `unknown` to `slides` (the `calibrate hot` fit; `ctx`'s
/// stop ends it early, as when newer slides supersede it on the monitor's worker).
pub fn fit_state(
    scenario: &Scenario,
    unknown: HotUnknown,
    slides: &[SlideReading],
    ctx: &JobContext,
) -> HotLearningState {
    match fit_hot(scenario, slides, HotFitOptions::new(unknown), ctx) {
        Ok(fit) => HotLearningState::Fitted(Box::new(fit)),
        Err(HotFitError::NotEnoughSlides {
            slides,
            depths,
            min_slides,
            min_depths,
            ..
        }) => HotLearningState::NeedsSlides {
            slides,
            depths,
            more_slides: min_slides.saturating_sub(slides),
            more_depths: min_depths.saturating_sub(depths),
        },
        Err(e) => HotLearningState::Failed(e.to_string()),
    }
}
