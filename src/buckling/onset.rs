//! Where buckling starts as weight is set down: the smallest WOB (and its hook load) at which
//! some node reaches its sinusoidal or helical limit, and that hook load against bit depth,
//! the buckling-limit curve torque-and-drag tools draw on the slack-off side of a drag chart.

use super::assessment::BucklingKind;
use super::limits::BucklingLimits;
use crate::statics::{solve, StaticState, TripMode};
use crate::string::Mesh;
use crate::wellbore::Wellbore;

/// The first point of buckling as WOB grows from 0 (slack-off with the bit just touching).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BucklingOnset {
    /// Sinusoidal or helical.
    pub kind: BucklingKind,
    /// WOB at which the limit is first reached (N); 0 when slack-off alone buckles the string.
    pub wob_n: f64,
    /// Hook load there (N, block weight included).
    pub hook_load_n: f64,
    /// MD of the node that reaches its limit first (m).
    pub md_m: f64,
}

/// Sinusoidal and helical onsets; `None` when the whole string's weight can be set down
/// (hook load reaching 0) without reaching the limit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Onsets {
    /// Onset of sinusoidal buckling.
    pub sinusoidal: Option<BucklingOnset>,
    /// Onset of helical buckling.
    pub helical: Option<BucklingOnset>,
}

/// Largest `compression − limit` over the nodes and where (N, m MD).
fn worst_excess(state: &StaticState, limits: &BucklingLimits, kind: BucklingKind) -> (f64, f64) {
    let limit = match kind {
        BucklingKind::Helical => &limits.node_helical_n,
        _ => &limits.node_sinusoidal_n,
    };
    state
        .node_tension_n
        .iter()
        .zip(limit)
        .zip(&limits.node_md_m)
        .filter(|((_, l), _)| l.is_finite())
        .map(|((t, l), md)| (-t - l, *md))
        .fold((f64::NEG_INFINITY, f64::NAN), |best, c| {
            if c.0 > best.0 {
                c
            } else {
                best
            }
        })
}

/// The smallest WOB at which `kind` buckling starts, by bisection on WOB (the soft-string
/// compression grows monotonically with WOB), to 1 N. Sliding with WOB 0 is slack-off.
pub fn onset(
    mesh: &Mesh,
    limits: &BucklingLimits,
    element_mu: &[f64],
    block_weight_n: f64,
    kind: BucklingKind,
) -> Option<BucklingOnset> {
    let state_at = |wob_n: f64| solve(mesh, element_mu, TripMode::Sliding { wob_n }, None);
    // Done: buckled, or no weight left to set down (or a non-finite state).
    let done = |s: &StaticState| {
        let hook = s.node_tension_n.first().copied().unwrap_or(f64::NAN);
        worst_excess(s, limits, kind).0 >= 0.0 || hook.is_nan() || hook <= 0.0
    };
    let found = |wob_n: f64, s: &StaticState| {
        let (excess, md_m) = worst_excess(s, limits, kind);
        (excess >= 0.0).then(|| BucklingOnset {
            kind,
            wob_n,
            hook_load_n: s.hook_load_n(block_weight_n),
            md_m,
        })
    };
    let start = state_at(0.0);
    if done(&start) {
        return found(0.0, &start);
    }
    let mut low = 0.0;
    let mut high = mesh.buoyed_weight_n().abs().max(1e3);
    let mut high_state = state_at(high);
    let mut doublings = 0;
    while !done(&high_state) {
        if doublings >= 40 {
            return None;
        }
        low = high;
        high *= 2.0;
        high_state = state_at(high);
        doublings += 1;
    }
    for _ in 0..200 {
        if high - low <= 1.0 {
            break;
        }
        let mid = 0.5 * (low + high);
        let s = state_at(mid);
        if done(&s) {
            high = mid;
            high_state = s;
        } else {
            low = mid;
        }
    }
    found(high, &high_state)
}

/// Both onsets (see [`onset`]).
pub fn onsets(
    mesh: &Mesh,
    limits: &BucklingLimits,
    element_mu: &[f64],
    block_weight_n: f64,
) -> Onsets {
    Onsets {
        sinusoidal: onset(
            mesh,
            limits,
            element_mu,
            block_weight_n,
            BucklingKind::Sinusoidal,
        ),
        helical: onset(
            mesh,
            limits,
            element_mu,
            block_weight_n,
            BucklingKind::Helical,
        ),
    }
}

/// Buckling-onset curves for the drag chart at one friction factor: for each bit depth, the
/// hook load (block weight included) at which sinusoidal and helical buckling start when
/// weight is set down. NaN where the string cannot be built or cannot be buckled.
#[derive(Debug, Clone, serde::Serialize)]
pub struct OnsetCurves {
    /// Friction factor used everywhere (dimensionless).
    pub friction_factor: f64,
    /// Bit depths (m MD).
    pub bit_md_m: Vec<f64>,
    /// Hook load at the onset of sinusoidal buckling (N).
    pub sinusoidal_hook_load_n: Vec<f64>,
    /// Hook load at the onset of helical buckling (N).
    pub helical_hook_load_n: Vec<f64>,
    /// WOB at the onset of sinusoidal buckling (N).
    pub sinusoidal_wob_n: Vec<f64>,
    /// WOB at the onset of helical buckling (N).
    pub helical_wob_n: Vec<f64>,
}

/// Build the onset curves for the drag chart. `mesh_at` gives the string with its bit at a
/// depth (as for [`crate::statics::drag_chart`]), `friction_factor` is used on every element.
pub fn drag_chart_onsets(
    bit_md_m: &[f64],
    friction_factor: f64,
    block_weight_n: f64,
    wellbore: &Wellbore,
    mud_density_kg_per_m3: f64,
    mesh_at: &dyn Fn(f64) -> Option<Mesh>,
) -> OnsetCurves {
    let mut curves = OnsetCurves {
        friction_factor,
        bit_md_m: bit_md_m.to_vec(),
        sinusoidal_hook_load_n: Vec::with_capacity(bit_md_m.len()),
        helical_hook_load_n: Vec::with_capacity(bit_md_m.len()),
        sinusoidal_wob_n: Vec::with_capacity(bit_md_m.len()),
        helical_wob_n: Vec::with_capacity(bit_md_m.len()),
    };
    for &depth in bit_md_m {
        let found = mesh_at(depth).map(|mesh| {
            let limits = BucklingLimits::new(&mesh, wellbore, mud_density_kg_per_m3);
            onsets(
                &mesh,
                &limits,
                &vec![friction_factor; mesh.elements()],
                block_weight_n,
            )
        });
        let pick =
            |o: Option<BucklingOnset>| o.map_or((f64::NAN, f64::NAN), |o| (o.hook_load_n, o.wob_n));
        let (s, h) = match found {
            Some(o) => (pick(o.sinusoidal), pick(o.helical)),
            None => ((f64::NAN, f64::NAN), (f64::NAN, f64::NAN)),
        };
        curves.sinusoidal_hook_load_n.push(s.0);
        curves.sinusoidal_wob_n.push(s.1);
        curves.helical_hook_load_n.push(h.0);
        curves.helical_wob_n.push(h.1);
    }
    curves
}
