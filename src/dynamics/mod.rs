//! Axial dynamics of the drillstring (MODEL.md Sections 5–8): explicit central differences
//! over the lumped mesh, starting from the static state, with a friction scheme chosen once
//! per run.
//!
//! [`DynamicModel`] is the frozen model (built once per mesh), [`RunSpec`] says what one run
//! does, [`simulate`] runs it and forms the [`SimulationResult`].
//!
//! One run, as diffsol separates problem, method and state:
//! - `layout`: the struct-of-arrays data the kernels stream (node constants, node variables,
//!   the empirical zone's coefficients, the scalars of one step);
//! - `constants`: what does not change in a run (time step, node constants, step scalars,
//!   lock-in and excitation tables);
//! - `state`: what the step changes (node variables, the vibrating zone, the clock);
//! - `step_method`: one step's face, implemented by the fused kernels (`kernel`, per friction
//!   law, chosen once per run) and by `reference` (clear, with the energy ledger);
//! - `recorder`: observes the state after each step and period, produces the [`RawRun`];
//! - `simulation`: [`run`], a short loop over periods, each returning its outcome;
//! - `metrics`: the [`SimulationResult`] from the raw runs.

mod config;
mod constants;
mod fastmath;
mod kernel;
mod layout;
mod lockin;
mod metrics;
mod model;
mod recorder;
mod reference;
mod simulation;
mod spec;
mod state;
mod step_method;

pub use config::{
    BitMode, DynamicsSettings, ExcitationMode, FrictionParams, FrictionScheme, TimeStep,
};
pub use constants::choose_time_step;
pub use lockin::LockIn;
pub use metrics::{propagation, NodeProfile, Propagation, SimulationResult};
pub use model::DynamicModel;
pub use recorder::{EnergyLedger, RawRun, Stats, TimeSeries};
pub use simulation::{run, simd_level, Stepper};
pub use spec::{ExtraSources, ReducedRun, RunSpec, Source, MAX_EXTRA_SOURCES};

/// Why a run stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// A given time step above the stability bound.
    #[error("the time step {dt_s:.3e} s is above the stability bound {bound_s:.3e} s of this mesh and friction scheme (MODEL.md Section 7)")]
    UnstableTimeStep {
        /// Requested step (s).
        dt_s: f64,
        /// Gershgorin bound (s).
        bound_s: f64,
    },
    /// The step is so small a period would need more than 1e9 steps.
    #[error("time step {dt_s:.3e} s would need more than 1e9 steps per excitation period of {period_s:.3e} s")]
    TooManySteps {
        /// Step (s).
        dt_s: f64,
        /// Period (s).
        period_s: f64,
    },
    /// Duration × frequency beyond [`crate::limits::RUN_PERIODS`] (refused before any memory
    /// is taken).
    #[error("{duration_s} s at {frequency_hz} Hz is {periods:.3e} excitation periods, more than the {max} a run may have: shorten the run or lower the frequency")]
    TooManyPeriods {
        /// Requested simulated time (s).
        duration_s: f64,
        /// HOT frequency (Hz).
        frequency_hz: f64,
        /// Whole periods the run would need.
        periods: f64,
        /// The limit.
        max: usize,
    },
    /// NaN or infinity appeared.
    #[error("the simulation diverged (NaN or infinity) at t = {time_s:.3} s, node {node} ({md_m:.1} m MD): reduce the Courant factor or check the inputs")]
    Diverged {
        /// Simulated time (s).
        time_s: f64,
        /// Node index.
        node: usize,
        /// Node MD (m).
        md_m: f64,
    },
    /// A velocity grew without bound.
    #[error("runaway motion at t = {time_s:.3} s: node {node} ({md_m:.1} m MD) moves at {velocity_m_per_s:.3e} m/s; reduce the Courant factor or the HOT amplitude")]
    Runaway {
        /// Simulated time (s).
        time_s: f64,
        /// Node index.
        node: usize,
        /// Node MD (m).
        md_m: f64,
        /// Velocity (m/s).
        velocity_m_per_s: f64,
    },
    /// `dr+empirical` without a slide: its mean force opposes the commanded sliding direction
    /// `sgn(vs)` (MODEL.md Section 6, v5), and at vs = 0 there is none.
    #[error("the dr+empirical scheme needs a slide: its mean force opposes the commanded sliding direction sgn(vs) (MODEL.md Section 6, v5), and the sliding velocity is {sliding_velocity_m_per_s} m/s, so the law has no direction; give a ROP or choose another scheme")]
    EmpiricalWithoutSlide {
        /// The model's sliding velocity vs (m/s).
        sliding_velocity_m_per_s: f64,
    },
    /// An extra source on a tool the model does not have.
    #[error("an excitation source drives tool {tool}, but the string has {tools} HOT(s)")]
    NoSuchTool {
        /// 1-based tool number asked for.
        tool: usize,
        /// Tools in the model.
        tools: usize,
    },
    /// A run input out of range.
    #[error("{what}, found {value}")]
    BadInput {
        /// What is wrong.
        what: String,
        /// The value.
        value: f64,
    },
}

/// Run the HOT simulation and (for `dr`) the no-HOT baseline, and form the metrics.
pub fn simulate(
    model: &DynamicModel,
    spec: &RunSpec,
    placement_m: f64,
    warnings: Vec<String>,
) -> Result<SimulationResult, DynamicsError> {
    let hot = run(model, spec, Stepper::Fast)?;
    let baseline = if spec.friction.scheme == FrictionScheme::DieterichRuina {
        Some(run(model, &spec.without_hot(), Stepper::Fast)?)
    } else {
        None
    };
    Ok(metrics::metrics(
        model,
        spec,
        placement_m,
        hot,
        baseline.as_ref(),
        warnings,
    ))
}
