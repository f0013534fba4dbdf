//! Helical-buckling wall contact force in the soft-string balance (`buckling = "contact"`):
//! Mitchell's `wc = r·F²/(4·E·I)` per unit length, added to the soft-string normal force of
//! each element whose compression is at or above its helical limit, so statics (tension, hook
//! load) and the dynamic friction (the node normal forces) both see it.
//!
//! **Decision**: the contact is applied only at or above the helical limit (Mitchell's
//! formula describes a pipe wound on the wall; a sinusoidally buckled pipe's extra contact
//! is small and is not added). The element's compression is its **mean** tension
//! `(T_lower + T_upper)/2` ([`ContactTension::Mean`], the default): the soft-string march
//! from the bit up only knows `T_lower` when it reaches an element, so the upper tension is
//! taken from the previous pass and the passes are repeated to a fixed point.
//! [`ContactTension::LowerEnd`] uses the lower-end tension: one pass is then self-consistent.

use super::critical::helical_contact_force_n_per_m;
use super::limits::BucklingLimits;
use crate::statics::{solve, ContactAddition, StaticState, TripMode};
use crate::string::Mesh;

/// Which tension of an element sets its helical contact force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactTension {
    /// The lower-end tension, as the soft-string march sees it (one pass, no iteration).
    LowerEnd,
    /// The mean of the element's end tensions, iterated to a fixed point (default).
    Mean,
}

/// Fixed-point settings for the contact solve.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactOptions {
    /// Tension used for the contact force.
    pub tension: ContactTension,
    /// Converged when no node tension changes by more than this between passes (N).
    pub tolerance_n: f64,
    /// Most passes of the soft-string march.
    pub max_iterations: usize,
}

impl Default for ContactOptions {
    /// Mean tension, 1 N, 100 passes.
    fn default() -> ContactOptions {
        ContactOptions {
            tension: ContactTension::Mean,
            tolerance_n: 1.0,
            max_iterations: 100,
        }
    }
}

/// The helical contact as a [`ContactAddition`] for [`crate::statics::solve`]: for element e
/// at compression `F ≥ F_hel,e`, `r_e·F²/(4·E·I_e)·L_e` (N), else 0.
#[derive(Debug, Clone, Copy)]
pub struct HelicalContact<'a> {
    /// Limits, clearance and E·I per element.
    pub limits: &'a BucklingLimits,
    /// Element lengths (m).
    pub element_length_m: &'a [f64],
    /// Node tensions of the previous pass (N): with them the element's mean tension is used,
    /// without them its lower-end tension.
    pub previous_tension_n: Option<&'a [f64]>,
}

impl HelicalContact<'_> {
    /// Helical contact force (N) on element `e` at compression `compression_n` (N, positive).
    pub fn force_n(&self, e: usize, compression_n: f64) -> f64 {
        let (Some(&limit), Some(&r), Some(&ei), Some(&length)) = (
            self.limits.element_helical_n.get(e),
            self.limits.element_radial_clearance_m.get(e),
            self.limits.element_ei_n_m2.get(e),
            self.element_length_m.get(e),
        ) else {
            return 0.0;
        };
        if !(compression_n > 0.0 && compression_n >= limit && length > 0.0) {
            return 0.0;
        }
        helical_contact_force_n_per_m(r, ei, compression_n) * length
    }
}

impl ContactAddition for HelicalContact<'_> {
    fn extra_normal_force_n(&self, element: usize, tension_n: f64) -> f64 {
        let tension = match self.previous_tension_n.and_then(|p| p.get(element)) {
            Some(&upper) if upper.is_finite() => 0.5 * (tension_n + upper),
            _ => tension_n,
        };
        self.force_n(element, -tension)
    }
}

/// A static state solved with the helical contact force, and how the fixed point went.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ContactSolution {
    /// The state (its normal forces include the helical contact).
    pub state: StaticState,
    /// Soft-string passes made (1 for [`ContactTension::LowerEnd`]).
    pub iterations: usize,
    /// True when the last pass changed no node tension by more than the tolerance.
    pub converged: bool,
    /// Largest node-tension change in the last pass (N; 0 after a single pass).
    pub last_change_n: f64,
    /// True when the state is finite everywhere (false: compression ran away = lock-up).
    pub finite: bool,
    /// Total helical contact force added, `Σ` over elements (N).
    pub helical_contact_n: f64,
}

#[cfg(test)]
thread_local! {
    /// Contact solves run on this thread (test builds only): the analysis layer's tests
    /// count them to check one evaluation solves the contact state once.
    pub(crate) static CONTACT_SOLVES: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// Solve the soft-string balance for `mode` with friction `element_mu`, adding the helical
/// contact force (module doc). Never panics; a run-away (non-finite) state stops the
/// iteration and is returned with `finite = false`.
pub fn solve_with_buckling(
    mesh: &Mesh,
    element_mu: &[f64],
    mode: TripMode,
    limits: &BucklingLimits,
    options: &ContactOptions,
) -> ContactSolution {
    #[cfg(test)]
    CONTACT_SOLVES.with(|n| n.set(n.get() + 1));
    let first = HelicalContact {
        limits,
        element_length_m: &mesh.element_length_m,
        previous_tension_n: None,
    };
    let mut state = solve(mesh, element_mu, mode, Some(&first));
    let mut iterations = 1;
    let mut last_change_n = 0.0;
    let mut converged = options.tension == ContactTension::LowerEnd;
    let is_finite = |s: &StaticState| {
        s.node_tension_n
            .iter()
            .chain(&s.element_normal_force_n)
            .all(|v| v.is_finite())
    };
    if options.tension == ContactTension::Mean {
        while iterations < options.max_iterations.max(1) && is_finite(&state) {
            let contact = HelicalContact {
                limits,
                element_length_m: &mesh.element_length_m,
                previous_tension_n: Some(&state.node_tension_n),
            };
            let next = solve(mesh, element_mu, mode, Some(&contact));
            iterations += 1;
            last_change_n = next
                .node_tension_n
                .iter()
                .zip(&state.node_tension_n)
                .map(|(a, b)| (a - b).abs())
                .fold(
                    0.0,
                    |m: f64, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
                );
            state = next;
            if last_change_n <= options.tolerance_n {
                converged = true;
                break;
            }
        }
    }
    let finite = is_finite(&state);
    converged &= finite;
    let helical_contact_n = match options.tension {
        ContactTension::LowerEnd => (0..mesh.elements())
            .map(|e| first.force_n(e, -state.node_tension_n[e + 1]))
            .sum(),
        ContactTension::Mean => (0..mesh.elements())
            .map(|e| first.force_n(e, -state.element_tension_n(e)))
            .sum(),
    };
    ContactSolution {
        state,
        iterations,
        converged,
        last_change_n,
        finite,
        helical_contact_n,
    }
}
