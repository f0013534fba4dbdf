//! The step methods' common face: one time step of the nodes, the recorder's look at the
//! state, then the clock. Two implement it: [`Fused`] here (the monomorphised kernels of
//! [`super::kernel`], production) and [`super::reference::Reference`] (clear, with the energy
//! ledger); [`super::simulation`] drives either.

use super::constants::RunConstants;
use super::kernel::{Kernels, SchemeKernel};
use super::recorder::Recorder;
use super::state::RunState;
use std::marker::PhantomData;

/// How one step advances the state (the method, in diffsol's terms): the nodes, then the
/// recorder's look at the state, then the clock.
pub(crate) trait StepMethod {
    /// One time step; `accumulate` in the averaging window.
    fn step(c: &RunConstants, state: &mut RunState, rec: &mut Recorder, accumulate: bool);
}

/// The fused, monomorphised kernels of scheme `S`; `FMA` selects fused multiply-adds in the
/// friction laws' `exp` and `ln`.
pub(crate) struct Fused<S, const FMA: bool>(PhantomData<S>);

impl<S: SchemeKernel, const FMA: bool> StepMethod for Fused<S, FMA> {
    #[inline(always)]
    fn step(c: &RunConstants, state: &mut RunState, rec: &mut Recorder, accumulate: bool) {
        let k_in_period = state.step_in_period(c);
        state.apply_boundary_forces(c, k_in_period);
        let s = c.step_scalars(k_in_period);
        let kernels = Kernels {
            c: &c.nodes,
            emp: &state.emp,
        };
        let (x, fsum) = (&mut state.vars, &mut rec.friction_sum_n);
        for &(lo, hi, inside) in &state.zone.runs {
            match (inside, accumulate) {
                (false, false) => S::outside::<false, FMA>(&kernels, x, fsum, lo, hi, &s),
                (false, true) => S::outside::<true, FMA>(&kernels, x, fsum, lo, hi, &s),
                (true, false) => S::inside::<false, FMA>(&kernels, x, fsum, lo, hi, &s),
                (true, true) => S::inside::<true, FMA>(&kernels, x, fsum, lo, hi, &s),
            }
        }
        rec.observe_step(c, state, accumulate);
        state.advance(c);
    }
}
