//! The struct-of-arrays layout the kernels read and write: the per-run node constants
//! (already scaled by the time step), the node variables, the vibrating zone's empirical
//! coefficients and the scalars of one step. Plain data, contiguous per quantity, so each
//! kernel pass streams a few arrays (MODEL.md Section 7).

/// Per-run node constants, already scaled by the time step.
pub(crate) struct NodeConsts {
    /// Element stiffness (N/m), N+1 entries (ghost 0 below the bit).
    pub k: Vec<f64>,
    /// dt/m (s/kg).
    pub dt_over_m: Vec<f64>,
    /// m/dt (kg/s), to turn a velocity correction back into a force.
    pub m_over_dt: Vec<f64>,
    /// Sliding friction capacity in velocity units, dt/m·μs·N (m/s).
    pub stick_cap: Vec<f64>,
    /// Dahl tangential stiffness Kt = μ0·N/δ0 (N/m).
    pub dahl_kt: Vec<f64>,
    /// dt/m·N (m/s per unit μ), for the rate-dependent D-R law.
    pub normal_dt_over_m: Vec<f64>,
}

/// Per-run node variables (struct of arrays).
pub(crate) struct NodeVars {
    /// Displacement at t_n (m), N+2 entries (ghost 0 below the bit).
    pub u: Vec<f64>,
    /// Displacement at t_{n+1} being written (m), N+2 entries.
    pub u_next: Vec<f64>,
    /// Velocity at t_{n+½} (m/s).
    pub v: Vec<f64>,
    /// Dahl state δ (m). Outside the zone of `dr+dahl` it is the anchor of a lazy update
    /// (see [`super::kernel::dahl_materialise`]); everywhere else the state itself.
    pub delta: Vec<f64>,
    /// Outside the zone of `dr+dahl`: the signed slip since the anchor over δ0, Σv·dt/δ0 (v
    /// keeps one sign within a segment, so its sign is the direction δ is driven).
    pub dahl_slip: Vec<f64>,
    /// Low-passed velocity v̄ (m/s) for the empirical zone.
    pub vbar: Vec<f64>,
    /// Lock-in accumulators Σ v·cos(ωt), Σ v·sin(ωt).
    pub lock_re: Vec<f64>,
    /// See `lock_re`.
    pub lock_im: Vec<f64>,
    /// Applied force per node: axial weight + HOT + bit (N).
    pub applied: Vec<f64>,
}

/// Vibrating-zone coefficients of the empirical law, refreshed each period.
pub(crate) struct EmpiricalZone {
    /// Signed mean friction force `−μdf·N·sgn(vs)` (N): its size from the node's ξ over the
    /// last complete period, its direction the commanded slide's, fixed for the run (MODEL.md
    /// Section 6, v5).
    pub mean_force: Vec<f64>,
    /// Equivalent damping ceq (N·s/m).
    pub ceq: Vec<f64>,
    /// dt/m·ceq.
    pub ceq_dt_over_m: Vec<f64>,
    /// 1/(1 + dt/m·ceq).
    pub inv_one_plus: Vec<f64>,
}

/// Scalars of one step.
#[derive(Clone, Copy)]
pub(crate) struct StepScalars {
    /// Time step (s).
    pub dt: f64,
    /// 1 − α·dt.
    pub keep: f64,
    /// α·dt·vs (m/s).
    pub drift: f64,
    /// cos(ω·t_{n+½}), sin(ω·t_{n+½}) of the lock-in.
    pub cos_phase: f64,
    /// See `cos_phase`.
    pub sin_phase: f64,
    /// dt/δ0 (1/m·s).
    pub dt_over_delta0: f64,
    /// δ0 (m).
    pub delta0: f64,
    /// 1 − e^(−dt·f), the v̄ low-pass gain.
    pub lowpass: f64,
    /// D-R parameters in the form [`super::kernel::dr_mu`] uses: μ* − a·ln V*, a − b, b, c, V* (mm/s), ε (mm/s).
    pub dr: [f64; 6],
}
