//! The hot path: one fused, branch-free pass over a contiguous run of nodes for one friction
//! law (MODEL.md Sections 5–7). No allocation, no dynamic dispatch; the scheme picks the
//! loop bodies once per run through the [`SchemeKernel`] trait, so every loop is
//! monomorphised and vectorisable (forces from the previous displacement buffer, new
//! displacements into the other buffer).

use super::fastmath;
use super::layout::{EmpiricalZone, NodeConsts, NodeVars, StepScalars};

/// Internal force at node j from the old displacements: `k_j(u_{j+1}−u_j) − k_{j−1}(u_j−u_{j−1})`.
#[inline(always)]
fn internal(k_lo: f64, k_hi: f64, um: f64, u0: f64, up: f64) -> f64 {
    k_hi * (up - u0) - k_lo * (u0 - um)
}

/// `x` clamped to `[−cap, cap]` with plain compares (cheaper than `f64::min/max`, which
/// also handle NaN; a NaN is caught at the period end anyway).
#[inline(always)]
pub(crate) fn clamp_symmetric(x: f64, cap: f64) -> f64 {
    let upper = if x > cap { cap } else { x };
    if upper < -cap {
        -cap
    } else {
        upper
    }
}

/// Exact Dahl update over the slip v·dt (MODEL.md Section 6), branch-free.
#[inline(always)]
pub(crate) fn dahl_update<const FMA: bool>(delta: f64, v: f64, s: &StepScalars) -> f64 {
    let steady = s.delta0.copysign(v);
    steady + (delta - steady) * fastmath::exp::<FMA>(-v.abs() * s.dt_over_delta0)
}

/// The lazy form of [`dahl_update`] outside the zone: while v keeps one sign the exact updates
/// compose, `δ = δss + (δa − δss)·exp(−|Σv·dt|/δ0)` with `δss = δ0·sgn(Σv·dt)`, so only the
/// signed slip is summed per step and δ
/// is formed from the anchor δa when v reverses and when the node enters the zone (at a period
/// end). Same law to round-off, one exp per reversal instead of one per node-step.
#[inline(always)]
pub(crate) fn dahl_materialise<const FMA: bool>(
    anchor: f64,
    signed_slip_over_delta0: f64,
    delta0: f64,
) -> f64 {
    let steady = delta0.copysign(signed_slip_over_delta0);
    steady + (anchor - steady) * fastmath::exp::<FMA>(-signed_slip_over_delta0.abs())
}

/// D-R steady-state coefficient at |v| (m/s), MODEL.md Eq. 11–12, branch-free, in the
/// division-free form `μ = (μ* − a·ln V*) + (a − b)·ln x + b·ln(c·x + V*)`, `x = |v| + ε`
/// in mm/s (the same law: `ln(c + V*/x) = ln(c·x + V*) − ln x`). `s.dr` holds
/// `[μ* − a·ln V*, a − b, b, c, V*, ε]`.
#[inline(always)]
pub(crate) fn dr_mu<const FMA: bool>(v: f64, s: &StepScalars) -> f64 {
    let [offset, a_minus_b, b, c, v_star, eps] = s.dr;
    let x = v.abs() * 1e3 + eps;
    offset + a_minus_b * fastmath::ln::<FMA>(x) + b * fastmath::ln::<FMA>(c * x + v_star)
}

/// What a Coulomb node run does besides its friction law (a const parameter, so each
/// variant is its own loop).
pub(crate) mod companion {
    /// Nothing.
    pub const NONE: u8 = 0;
    /// Integrate the Dahl state, lazily (zonal `dr+dahl`: seamless entry into the zone; see
    /// [`super::dahl_materialise`]).
    pub const DAHL: u8 = 1;
    /// Low-pass the velocity (zonal `dr+empirical`).
    pub const LOW_PASS: u8 = 2;
}

/// One fused pass: internal force from the old displacements, trial velocity with damping
/// on the departure from steady sliding, the law's `$body` (turning the trial velocity `$vt`
/// of run index `$i` into the new velocity), then the lock-in sums and the new displacement.
macro_rules! node_loop {
    ($n:expr, $s:expr, [$k_lo:ident, $k_hi:ident, $um:ident, $u0:ident, $up:ident, $applied:ident, $dt_m:ident, $v:ident, $u_next:ident, $re:ident, $im:ident], |$vt:ident, $i:ident| $body:block) => {{
        let n: usize = $n;
        let s: &StepScalars = $s;
        let ($k_lo, $k_hi, $um, $u0, $up, $applied, $dt_m) = (
            &$k_lo[..n],
            &$k_hi[..n],
            &$um[..n],
            &$u0[..n],
            &$up[..n],
            &$applied[..n],
            &$dt_m[..n],
        );
        let ($v, $u_next, $re, $im) = (
            &mut $v[..n],
            &mut $u_next[..n],
            &mut $re[..n],
            &mut $im[..n],
        );
        for $i in 0..n {
            let f = internal($k_lo[$i], $k_hi[$i], $um[$i], $u0[$i], $up[$i]) + $applied[$i];
            let $vt = ($v[$i] * s.keep + s.drift) + $dt_m[$i] * f;
            let vn: f64 = $body;
            $v[$i] = vn;
            $u_next[$i] = $u0[$i] + s.dt * vn;
            $re[$i] += vn * s.cos_phase;
            $im[$i] += vn * s.sin_phase;
        }
    }};
}

/// Every array a node run touches, sliced to the run `lo..hi` (displacements shifted by −1,
/// 0, +1 nodes). The law loops take these as separate reference parameters so the compiler
/// knows they do not alias and vectorises without run-time checks.
struct Run<'a> {
    n: usize,
    k_lo: &'a [f64],
    k_hi: &'a [f64],
    um: &'a [f64],
    u0: &'a [f64],
    up: &'a [f64],
    applied: &'a [f64],
    dt_m: &'a [f64],
    v: &'a mut [f64],
    u_next: &'a mut [f64],
    re: &'a mut [f64],
    im: &'a mut [f64],
    delta: &'a mut [f64],
    slip: &'a mut [f64],
    vbar: &'a mut [f64],
    fsum: &'a mut [f64],
}

#[inline(always)]
fn run_of<'a>(
    c: &'a NodeConsts,
    x: &'a mut NodeVars,
    friction_sum: &'a mut [f64],
    lo: usize,
    hi: usize,
) -> Run<'a> {
    let NodeVars {
        u,
        u_next,
        v,
        delta,
        dahl_slip,
        vbar,
        lock_re,
        lock_im,
        applied,
    } = x;
    Run {
        n: hi - lo,
        k_lo: &c.k[lo - 1..hi - 1],
        k_hi: &c.k[lo..hi],
        um: &u[lo - 1..hi - 1],
        u0: &u[lo..hi],
        up: &u[lo + 1..hi + 1],
        applied: &applied[lo..hi],
        dt_m: &c.dt_over_m[lo..hi],
        v: &mut v[lo..hi],
        u_next: &mut u_next[lo..hi],
        re: &mut lock_re[lo..hi],
        im: &mut lock_im[lo..hi],
        delta: &mut delta[lo..hi],
        slip: &mut dahl_slip[lo..hi],
        vbar: &mut vbar[lo..hi],
        fsum: &mut friction_sum[lo..hi],
    }
}

/// Re-anchor the lazy Dahl state of the nodes of a run whose velocity now opposes their
/// segment: δ at the start of the step becomes the anchor and this step's slip the new
/// segment's first. Inlined, so it is compiled with the caller's
/// instruction set (its `FMA` needs the fused instruction, not a library call).
#[inline(always)]
fn dahl_reanchor<const FMA: bool>(v: &[f64], delta: &mut [f64], slip: &mut [f64], s: &StepScalars) {
    for ((&vn, delta), slip) in v.iter().zip(delta).zip(slip) {
        if vn * *slip < 0.0 {
            *delta = dahl_materialise::<FMA>(*delta, *slip, s.delta0);
            *slip = vn * s.dt_over_delta0;
        }
    }
}

/// The friction laws of the schemes, as node-run loops over `lo..hi`.
pub(crate) struct Kernels<'a> {
    /// Constants.
    pub c: &'a NodeConsts,
    /// Empirical zone coefficients.
    pub emp: &'a EmpiricalZone,
}

/// Declare a friction law's fused pass over the node run `lo..hi` as a [`Kernels`] method.
/// The method slices the run's arrays ([`run_of`]) and hands them, with the law's own
/// slices (`name: &[f64] = value`, the values in terms of the kernels `$k` and the run `$r`),
/// to an inner loop function as separate reference parameters, so the compiler knows none
/// alias and vectorises without run-time checks; the loop is [`node_loop!`] with the law's
/// body, which turns the trial velocity `$vt` of run index `$i` into the new velocity. The
/// optional `let mut $acc` is a counter the body may raise; the pass returns it.
macro_rules! fused_law {
    (
        $(#[$doc:meta])*
        $vis:vis fn $method:ident<$(const $g:ident: $gt:ty),*>($k:ident, $r:ident, $lo:ident, $hi:ident, $s:ident) $(-> $ret:ty)?
        [$($arg:ident: &$($mutable:ident)? [f64] = $value:expr),* $(,)?]
        $(let mut $acc:ident = $init:expr;)?
        |$vt:ident, $i:ident, $dt_m:ident| $body:block
    ) => {
        $(#[$doc])*
        #[inline(always)]
        $vis fn $method<$(const $g: $gt),*>(
            &self,
            x: &mut NodeVars,
            fsum: &mut [f64],
            $lo: usize,
            $hi: usize,
            $s: &StepScalars,
        ) $(-> $ret)? {
            #[inline(always)]
            #[allow(clippy::too_many_arguments)]
            fn fused<$(const $g: $gt),*>(
                n: usize,
                $s: &StepScalars,
                k_lo: &[f64],
                k_hi: &[f64],
                um: &[f64],
                u0: &[f64],
                up: &[f64],
                applied: &[f64],
                $dt_m: &[f64],
                v: &mut [f64],
                u_next: &mut [f64],
                re: &mut [f64],
                im: &mut [f64],
                $($arg: &$($mutable)? [f64]),*
            ) $(-> $ret)? {
                $(let $arg = &$($mutable)? $arg[..n];)*
                $(let mut $acc = $init;)?
                node_loop!(n, $s, [k_lo, k_hi, um, u0, up, applied, $dt_m, v, u_next, re, im], |$vt, $i| $body);
                $($acc)?
            }
            let $k = self;
            let $r = run_of($k.c, x, fsum, $lo, $hi);
            fused::<$($g),*>(
                $r.n, $s, $r.k_lo, $r.k_hi, $r.um, $r.u0, $r.up, $r.applied, $r.dt_m, $r.v,
                $r.u_next, $r.re, $r.im, $($value),*
            )
        }
    };
}

impl Kernels<'_> {
    /// Coulomb with stick projection (μs), plus the companion state (MODEL.md Section 6).
    #[inline(always)]
    pub fn coulomb<const ACC: bool, const COMPANION: u8, const FMA: bool>(
        &self,
        x: &mut NodeVars,
        fsum: &mut [f64],
        lo: usize,
        hi: usize,
        s: &StepScalars,
    ) {
        let reversed = self.coulomb_pass::<ACC, COMPANION, FMA>(x, fsum, lo, hi, s);
        if COMPANION == companion::DAHL && reversed != 0 {
            dahl_reanchor::<FMA>(
                &x.v[lo..hi],
                &mut x.delta[lo..hi],
                &mut x.dahl_slip[lo..hi],
                s,
            );
        }
    }

    fused_law! {
        /// The pass of [`Kernels::coulomb`] at capacity `cap` (dt/m·μs·N). Returns non-zero
        /// when a node of the run reversed against its lazy Dahl segment (only with the
        /// `DAHL` companion), so the caller re-anchors it.
        fn coulomb_pass<const ACC: bool, const COMPANION: u8, const FMA: bool>(k, r, lo, hi, s) -> u64
        [
            cap: &[f64] = &k.c.stick_cap[lo..hi],
            m_dt: &[f64] = &k.c.m_over_dt[lo..hi],
            slip: &mut [f64] = r.slip,
            vbar: &mut [f64] = r.vbar,
            fsum: &mut [f64] = r.fsum,
        ]
        let mut reversed = 0u64;
        |vt, i, dt_m| {
            let held = clamp_symmetric(vt, cap[i]);
            let vn = vt - held;
            if COMPANION == companion::DAHL {
                // Sum the slip while v keeps the segment's sign; a reversal is re-anchored
                // by the caller (`Kernels::coulomb`), which then counts this step's slip.
                let against = vn * slip[i] < 0.0;
                reversed |= against as u64;
                let step_slip = vn * s.dt_over_delta0;
                slip[i] = if against {
                    slip[i]
                } else {
                    slip[i] + step_slip
                };
            } else if COMPANION == companion::LOW_PASS {
                vbar[i] += s.lowpass * (vn - vbar[i]);
            }
            if ACC {
                fsum[i] -= held * m_dt[i];
            }
            vn
        }
    }

    fused_law! {
        /// Dahl friction `−Kt·δ` with the exact state update (MODEL.md Section 6, law 3).
        pub fn dahl<const ACC: bool, const FMA: bool>(k, r, lo, hi, s)
        [
            kt: &[f64] = &k.c.dahl_kt[lo..hi],
            delta: &mut [f64] = r.delta,
            fsum: &mut [f64] = r.fsum,
        ]
        |vt, i, dt_m| {
            let friction = -kt[i] * delta[i];
            let vn = vt + dt_m[i] * friction;
            delta[i] = dahl_update::<FMA>(delta[i], vn, s);
            if ACC {
                fsum[i] += friction;
            }
            vn
        }
    }

    fused_law! {
        /// Empirical zone: mean force `−μdf·N·sgn(vs)` (size refreshed each period, direction
        /// fixed for the run) plus implicit equivalent damping `−ceq·(v − v̄)` (MODEL.md
        /// Section 6 v5, `dr+empirical`).
        pub fn empirical<const ACC: bool>(k, r, lo, hi, s)
        [
            mean_force: &[f64] = &k.emp.mean_force[lo..hi],
            ceq: &[f64] = &k.emp.ceq[lo..hi],
            a: &[f64] = &k.emp.ceq_dt_over_m[lo..hi],
            inv: &[f64] = &k.emp.inv_one_plus[lo..hi],
            vbar: &mut [f64] = r.vbar,
            fsum: &mut [f64] = r.fsum,
        ]
        |vt, i, dt_m| {
            let mean = mean_force[i];
            let trial = vt + dt_m[i] * mean;
            let vn = (trial + a[i] * vbar[i]) * inv[i];
            if ACC {
                fsum[i] += mean - ceq[i] * (vn - vbar[i]);
            }
            vbar[i] += s.lowpass * (vn - vbar[i]);
            vn
        }
    }

    fused_law! {
        /// Dieterich–Ruina at the trial velocity with stick projection (MODEL.md Section 6,
        /// `dr`).
        pub fn dieterich_ruina<const ACC: bool, const FMA: bool>(k, r, lo, hi, s)
        [
            normal_dt_m: &[f64] = &k.c.normal_dt_over_m[lo..hi],
            m_dt: &[f64] = &k.c.m_over_dt[lo..hi],
            fsum: &mut [f64] = r.fsum,
        ]
        |vt, i, dt_m| {
            let cap = dr_mu::<FMA>(vt, s) * normal_dt_m[i];
            let held = clamp_symmetric(vt, cap);
            if ACC {
                fsum[i] -= held * m_dt[i];
            }
            vt - held
        }
    }
}

/// A friction scheme as the pair of loops it runs outside and inside the vibrating zone.
pub(crate) trait SchemeKernel {
    /// Nodes outside the zone (or every node for non-zonal schemes).
    fn outside<const ACC: bool, const FMA: bool>(
        k: &Kernels,
        x: &mut NodeVars,
        fsum: &mut [f64],
        lo: usize,
        hi: usize,
        s: &StepScalars,
    );
    /// Nodes inside the zone.
    fn inside<const ACC: bool, const FMA: bool>(
        k: &Kernels,
        x: &mut NodeVars,
        fsum: &mut [f64],
        lo: usize,
        hi: usize,
        s: &StepScalars,
    );
}

/// Declare a scheme: a unit type whose [`SchemeKernel`] runs `$outside` outside the zone
/// and `$inside` inside it (both calls on the [`Kernels`] `k`).
macro_rules! scheme {
    ($(#[$doc:meta])* $name:ident, outside: |$k1:ident, $x1:ident, $f1:ident, $lo1:ident, $hi1:ident, $s1:ident| $outside:expr, inside: |$k2:ident, $x2:ident, $f2:ident, $lo2:ident, $hi2:ident, $s2:ident| $inside:expr) => {
        $(#[$doc])*
        pub(crate) struct $name;

        impl SchemeKernel for $name {
            #[inline(always)]
            fn outside<const ACC: bool, const FMA: bool>($k1: &Kernels, $x1: &mut NodeVars, $f1: &mut [f64], $lo1: usize, $hi1: usize, $s1: &StepScalars) {
                $outside
            }
            #[inline(always)]
            fn inside<const ACC: bool, const FMA: bool>($k2: &Kernels, $x2: &mut NodeVars, $f2: &mut [f64], $lo2: usize, $hi2: usize, $s2: &StepScalars) {
                $inside
            }
        }
    };
}

scheme!(
    /// `coulomb`: Coulomb with stick projection everywhere.
    CoulombScheme,
    outside: |k, x, f, lo, hi, s| k.coulomb::<ACC, { companion::NONE }, FMA>(x, f, lo, hi, s),
    inside: |k, x, f, lo, hi, s| k.coulomb::<ACC, { companion::NONE }, FMA>(x, f, lo, hi, s)
);
scheme!(
    /// `dahl`: Dahl everywhere.
    DahlScheme,
    outside: |k, x, f, lo, hi, s| k.dahl::<ACC, FMA>(x, f, lo, hi, s),
    inside: |k, x, f, lo, hi, s| k.dahl::<ACC, FMA>(x, f, lo, hi, s)
);
scheme!(
    /// `dr+dahl`: Coulomb at μs outside (integrating the Dahl state lazily), Dahl inside.
    DrDahlScheme,
    outside: |k, x, f, lo, hi, s| k.coulomb::<ACC, { companion::DAHL }, FMA>(x, f, lo, hi, s),
    inside: |k, x, f, lo, hi, s| k.dahl::<ACC, FMA>(x, f, lo, hi, s)
);
scheme!(
    /// `dr+empirical`: Coulomb at μs outside (low-passing v), empirical mean force + damping inside.
    DrEmpiricalScheme,
    outside: |k, x, f, lo, hi, s| k.coulomb::<ACC, { companion::LOW_PASS }, FMA>(x, f, lo, hi, s),
    inside: |k, x, f, lo, hi, s| k.empirical::<ACC>(x, f, lo, hi, s)
);
scheme!(
    /// `dr`: Dieterich–Ruina at the trial velocity everywhere.
    DrScheme,
    outside: |k, x, f, lo, hi, s| k.dieterich_ruina::<ACC, FMA>(x, f, lo, hi, s),
    inside: |k, x, f, lo, hi, s| k.dieterich_ruina::<ACC, FMA>(x, f, lo, hi, s)
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::friction::DieterichRuina;

    #[test]
    fn lazy_dahl_update_is_the_stepwise_exact_update() {
        let s = StepScalars {
            dt: 7e-4,
            keep: 1.0,
            drift: 0.0,
            cos_phase: 1.0,
            sin_phase: 0.0,
            dt_over_delta0: 7e-4 / 1e-4,
            delta0: 1e-4,
            lowpass: 0.0,
            dr: [0.0; 6],
        };
        // A velocity history that slides, sticks, reverses and slides back, as a node near
        // the zone edge does: v = vs + va·cos(ωt) with va slightly above vs.
        let velocities: Vec<f64> = (0..400)
            .map(|k| {
                let v = 3.3e-3 + 3.6e-3 * (2.0 * std::f64::consts::PI * k as f64 / 57.0).cos();
                if (100..110).contains(&k) {
                    0.0
                } else {
                    v
                }
            })
            .collect();
        let mut eager = 0.3e-4;
        let (mut anchor, mut slip) = (eager, 0.0);
        for &v in &velocities {
            eager = dahl_update::<false>(eager, v, &s);
            // One node of the fused loop, then its re-anchoring.
            if v * slip < 0.0 {
                dahl_reanchor::<false>(
                    &[v],
                    std::slice::from_mut(&mut anchor),
                    std::slice::from_mut(&mut slip),
                    &s,
                );
            } else {
                slip += v * s.dt_over_delta0;
            }
            let lazy = if slip == 0.0 {
                anchor
            } else {
                dahl_materialise::<false>(anchor, slip, s.delta0)
            };
            assert!((lazy - eager).abs() < 1e-12 * s.delta0, "{lazy} vs {eager}");
        }
    }

    #[test]
    fn division_free_dr_form_is_the_law() {
        let law = DieterichRuina::PAPER;
        let s = StepScalars {
            dt: 1e-3,
            keep: 1.0,
            drift: 0.0,
            cos_phase: 1.0,
            sin_phase: 0.0,
            dt_over_delta0: 10.0,
            delta0: 1e-4,
            lowpass: 0.0,
            dr: StepScalars::dr_form(&law),
        };
        for v in [0.0, 1e-5, 3.3e-3, -2e-3, 0.05, 1.0] {
            assert!((dr_mu::<false>(v, &s) - law.mu(v)).abs() < 1e-14, "v {v}");
            assert!((dr_mu::<true>(v, &s) - law.mu(v)).abs() < 1e-14, "v {v}");
        }
    }
}
