//! Errors of `calibrate hot`, the tool's effect learned from slides (MODEL.md 16.1). Each
//! says what was found, where, and what would do.

/// Everything that stops a fit of the tool's effect to slide readings.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HotFitError {
    /// Too few slide readings with a WOB, or all at one bit depth.
    #[error("not enough slides: {slides} slide reading(s) with a WOB at {depths} bit depth(s) ({span}); the fit needs at least {min_slides} at {min_depths} bit depths at least {min_spread_m} m apart, so no value is given")]
    NotEnoughSlides {
        /// Slide readings with a WOB.
        slides: usize,
        /// Distinct bit depths among them (at least `min_spread_m` apart).
        depths: usize,
        /// Their bit depths, in words.
        span: String,
        /// Fewest slides.
        min_slides: usize,
        /// Fewest bit depths.
        min_depths: usize,
        /// Least distance between two bit depths that count apart (m).
        min_spread_m: f64,
    },
    /// The scenario has no tool whose effect could be learned.
    #[error("the scenario has no HOT with force ([hot] amplitude is 0): there is no tool's effect to learn from the slides")]
    NoTool,
    /// `--fit delta0` on a scheme without the Dahl law.
    #[error("--fit delta0: the friction scheme `{scheme}` has no Dahl δ0 (only `dahl` and `dr+dahl` have); use --fit force (a factor on the tool's force)")]
    NoDelta0 {
        /// The scheme's name.
        scheme: &'static str,
    },
    /// A range that is empty, reversed, not finite or not above 0.
    #[error("--range: expected LOW,HIGH with 0 < LOW < HIGH, both finite, found {low} to {high}")]
    BadRange {
        /// Its low end.
        low: f64,
        /// Its high end.
        high: f64,
    },
    /// The string cannot put the bit at a reading's depth.
    #[error("{place}: the scenario's string cannot put the bit at {bit_md_m:.1} m MD (its top section would vanish, or the survey does not reach)")]
    NoString {
        /// Where the reading came from.
        place: String,
        /// Its bit depth (m MD).
        bit_md_m: f64,
    },
    /// A dynamic run failed.
    #[error("{place}: the run with the tool failed: {message}")]
    Run {
        /// Where the reading came from.
        place: String,
        /// The run's error.
        message: String,
    },
    /// The stop flag ended the fit.
    #[error("the fit was stopped before it was done")]
    Interrupted,
}
