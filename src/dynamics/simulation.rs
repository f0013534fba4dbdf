//! One run as a short loop over periods, diffsol-style: the [`RunConstants`] (what does not
//! change in a run), the [`RunState`] (what the step changes), a step method (the fused
//! kernels or the clear reference) and the [`Recorder`] that observes the state after each
//! step and period and produces the [`RawRun`] (MODEL.md Sections 5–8).

use super::constants::RunConstants;
use super::kernel::{
    CoulombScheme, DahlScheme, DrDahlScheme, DrEmpiricalScheme, DrScheme, SchemeKernel,
};
use super::recorder::{RawRun, Recorder};
use super::reference::Reference;
use super::state::RunState;
use super::step_method::{Fused, StepMethod};
use super::{DynamicModel, DynamicsError, FrictionScheme, RunSpec};

/// Which step implementation runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepper {
    /// The fused, monomorphised kernels (production).
    Fast,
    /// A clear per-node loop with an energy ledger (verification).
    Reference,
}

/// Run one simulation of `model` as `spec` asks, with the fast kernels or the reference.
pub fn run(
    model: &DynamicModel,
    spec: &RunSpec,
    stepper: Stepper,
) -> Result<RawRun, DynamicsError> {
    let sim = Simulation::new(model, spec)?;
    match (stepper, spec.friction.scheme) {
        (Stepper::Reference, _) => sim.drive::<Reference>(),
        (Stepper::Fast, FrictionScheme::Coulomb) => sim.drive_fast::<CoulombScheme>(),
        (Stepper::Fast, FrictionScheme::Dahl) => sim.drive_fast::<DahlScheme>(),
        (Stepper::Fast, FrictionScheme::DrDahl) => sim.drive_fast::<DrDahlScheme>(),
        (Stepper::Fast, FrictionScheme::DrEmpirical) => sim.drive_fast::<DrEmpiricalScheme>(),
        (Stepper::Fast, FrictionScheme::DieterichRuina) => sim.drive_fast::<DrScheme>(),
    }
}

/// Which instruction set the fast kernels run with, detected at run time: `"avx512"`
/// (AVX-512 F/DQ/VL with AVX2 and FMA), `"avx2"` (AVX2 and FMA), else `"baseline"`.
/// `HOTADVISOR_SIMD=avx2` or `HOTADVISOR_SIMD=baseline` narrows the choice. The two AVX paths
/// give the same results bit for bit; the baseline (no fused multiply-add) agrees to round-off.
pub fn simd_level() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        let forced = std::env::var("HOTADVISOR_SIMD").ok();
        let allow = |level: &str| match forced.as_deref() {
            Some("baseline") => false,
            Some("avx2") => level == "avx2",
            _ => true,
        };
        let avx2 = std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma");
        if allow("avx512")
            && avx2
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512dq")
            && std::arch::is_x86_feature_detected!("avx512vl")
        {
            return "avx512";
        }
        if allow("avx2") && avx2 {
            return "avx2";
        }
    }
    "baseline"
}

/// What an excitation period ended in (a divergence is the `Err` of the period call).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PeriodOutcome {
    /// More periods to run.
    Continue,
    /// The run's last period is done.
    Done,
}

/// A running simulation: constants, state and recorder.
struct Simulation<'m> {
    constants: RunConstants<'m>,
    state: RunState,
    recorder: Recorder,
}

impl<'m> Simulation<'m> {
    fn new(model: &'m DynamicModel, spec: &RunSpec) -> Result<Self, DynamicsError> {
        let constants = RunConstants::new(model, spec)?;
        Ok(Simulation {
            state: RunState::new(&constants),
            recorder: Recorder::new(&constants),
            constants,
        })
    }

    /// One excitation period with step method `M`: its steps, then the period end (lock-in,
    /// zone, divergence guard) and the recorder's look at it.
    #[inline(always)]
    fn period<M: StepMethod>(&mut self) -> Result<PeriodOutcome, DynamicsError> {
        let (c, state, rec) = (&self.constants, &mut self.state, &mut self.recorder);
        let accumulate = c.in_averaging_window(state.period);
        for _ in 0..c.steps_per_period {
            M::step(c, state, rec, accumulate);
        }
        let zone_nodes = state.close_period(c)?;
        rec.observe_period(c, state, zone_nodes, accumulate);
        state.period += 1;
        Ok(if state.period == c.total_periods {
            PeriodOutcome::Done
        } else {
            PeriodOutcome::Continue
        })
    }

    /// The run: periods until done, then the recorder's results.
    #[inline(always)]
    fn drive<M: StepMethod>(mut self) -> Result<RawRun, DynamicsError> {
        while self.period::<M>()? == PeriodOutcome::Continue {}
        Ok(self.recorder.finish(&self.constants, &self.state))
    }

    /// Drive the whole run with the fused kernels of scheme `S`, on the widest instruction
    /// set the processor offers.
    fn drive_fast<S: SchemeKernel>(self) -> Result<RawRun, DynamicsError> {
        #[cfg(target_arch = "x86_64")]
        match simd_level() {
            // SAFETY: the processor supports these instructions (checked by `simd_level`).
            "avx512" => return unsafe { self.drive_avx512::<S>() },
            "avx2" => return unsafe { self.drive_avx2::<S>() },
            _ => {}
        }
        self.drive::<Fused<S, false>>()
    }

    /// The same loop compiled with AVX2 (vector width 4), with fused multiply-adds in `exp`
    /// and `ln`: results agree with the baseline path to round-off, not bit for bit (each path
    /// is deterministic on its own).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn drive_avx2<S: SchemeKernel>(self) -> Result<RawRun, DynamicsError> {
        self.drive::<Fused<S, true>>()
    }

    /// The same loop compiled with AVX-512 (vector width 8); the same arithmetic as the AVX2
    /// path node by node, so the same results bit for bit.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
    unsafe fn drive_avx512<S: SchemeKernel>(self) -> Result<RawRun, DynamicsError> {
        self.drive::<Fused<S, true>>()
    }
}
