//! The soft-string balance, element by element from the bit up (MODEL.md Section 4).

use crate::string::{wrap_angle_rad, ElementTurn, Mesh};

/// What the string is doing, which sets the bit force and the sign of friction.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TripMode {
    /// Sliding while drilling: moving downhole with `T(bit) = −WOB` (N).
    Sliding {
        /// Weight on bit (N).
        wob_n: f64,
    },
    /// Slacking off, off bottom: moving downhole, `T(bit) = 0`.
    SlackOff,
    /// Picking up, off bottom: moving uphole, `T(bit) = 0`, friction acts downhole.
    PickUp,
    /// Off bottom without axial motion or friction (rotating-off-bottom weight).
    FreeHanging,
    /// Rotating on bottom (drilling): `T(bit) = −WOB`, no axial friction (MODEL.md 4.1).
    RotatingOnBottom {
        /// Weight on bit (N).
        wob_n: f64,
    },
}

impl TripMode {
    /// Force at the bit node (N, tension positive).
    pub fn bit_tension_n(self) -> f64 {
        match self {
            TripMode::Sliding { wob_n } | TripMode::RotatingOnBottom { wob_n } => -wob_n,
            _ => 0.0,
        }
    }

    /// Sign of the friction term in `T_upper = T + W·cos θ̄ + sign·μ·Fn`.
    pub(super) fn friction_sign(self) -> f64 {
        match self {
            TripMode::Sliding { .. } | TripMode::SlackOff => -1.0,
            TripMode::PickUp => 1.0,
            TripMode::FreeHanging | TripMode::RotatingOnBottom { .. } => 0.0,
        }
    }
}

/// An extra normal force per element from the element's lower-end tension, e.g. the helical
/// buckling wall contact (issue: buckling). Returns N for element e at tension T (N).
pub trait ContactAddition {
    /// Extra normal force (N) on element `e` at lower-end tension `tension_n`.
    fn extra_normal_force_n(&self, element: usize, tension_n: f64) -> f64;
}

/// Static state of the string: tension at every node, normal force on every element and node.
#[derive(Debug, Clone, serde::Serialize)]
pub struct StaticState {
    /// Operation this state is for.
    pub mode: TripMode,
    /// Axial force at each node (N, tension positive), node 0 at the surface.
    pub node_tension_n: Vec<f64>,
    /// Normal contact force of each element `Fn` (N).
    pub element_normal_force_n: Vec<f64>,
    /// Node normal force `Nj`: half of each adjacent element's `Fn` (N).
    pub node_normal_force_n: Vec<f64>,
    /// Friction coefficient used on each element.
    pub element_mu: Vec<f64>,
}

impl StaticState {
    /// Static hook load: T at node 0 plus the block weight (N), MODEL.md Section 4.
    pub fn hook_load_n(&self, block_weight_n: f64) -> f64 {
        self.node_tension_n[0] + block_weight_n
    }

    /// Tension of the top element as the lumped dynamic model sees it: the mean of its end
    /// tensions (N), MODEL.md Section 8.
    pub fn top_element_tension_n(&self) -> f64 {
        0.5 * (self.node_tension_n[0] + self.node_tension_n[1])
    }

    /// Tension of element e in the lumped model: the mean of its end tensions (N).
    pub fn element_tension_n(&self, e: usize) -> f64 {
        0.5 * (self.node_tension_n[e] + self.node_tension_n[e + 1])
    }

    /// Largest compression (N, positive) and the node where it occurs; (0, None) if none.
    pub fn max_compression(&self) -> (f64, Option<usize>) {
        self.node_tension_n
            .iter()
            .enumerate()
            .filter(|(_, &t)| t < 0.0)
            .map(|(j, &t)| (-t, Some(j)))
            .fold((0.0, None), |best, c| if c.0 > best.0 { c } else { best })
    }

    /// Total friction (drag) force `Σ μ·Fn` over the string (N).
    pub fn drag_n(&self) -> f64 {
        self.element_mu
            .iter()
            .zip(&self.element_normal_force_n)
            .map(|(m, f)| m * f)
            .sum()
    }
}

/// The balance of an element over its arc pieces (bottom first, see
/// [`crate::string::ArcPiece`]): each piece is the Section 4 balance with its share of the
/// weight `weight_n`, from the tension `lower_tension_n` at the element's lower end up, with
/// the signed friction coefficient `signed_mu`. Returns (the element's `Fn` = Σ pieces', the
/// tension at its upper end).
fn pieced_balance(
    pieces: &[crate::string::ArcPiece],
    lower_tension_n: f64,
    weight_n: f64,
    signed_mu: f64,
) -> (f64, f64) {
    pieces
        .iter()
        .fold((0.0, lower_tension_n), |(normal_sum, t), p| {
            let [th_up, th_lo] = p.inclination_rad;
            let d_phi = wrap_angle_rad(p.azimuth_rad[0] - p.azimuth_rad[1]);
            let mean = 0.5 * (th_up + th_lo);
            let w = weight_n * p.length_fraction;
            let normal = (t * d_phi * mean.sin()).hypot(t * (th_up - th_lo) + w * mean.sin());
            (normal_sum + normal, t + w * mean.cos() + signed_mu * normal)
        })
}

/// One element's soft-string balance at its lower-end tension (MODEL.md Section 4), N.
#[derive(Debug, Clone, Copy)]
pub(super) struct ElementBalance {
    /// Lateral (azimuthal) part of `Fn`: `T·Δφ·sin θ̄` (N).
    pub lateral_n: f64,
    /// Vertical (high-side) part of `Fn`: `T·Δθ + W·sin θ̄` (N).
    pub vertical_n: f64,
    /// Axial weight term `W·cos θ̄` of `T_upper` (N).
    pub axial_weight_n: f64,
}

/// The soft-string balance of element `e` at lower-end tension `t` (N) with the element's
/// `turn`, MODEL.md Section 4.
pub(super) fn element_balance(mesh: &Mesh, e: usize, t: f64, turn: &ElementTurn) -> ElementBalance {
    let w = mesh.element_buoyed_weight_n[e];
    ElementBalance {
        lateral_n: t * turn.azimuth_change_rad * turn.mean_inclination_sin,
        vertical_n: t * turn.inclination_change_rad + w * turn.mean_inclination_sin,
        axial_weight_n: w * turn.mean_inclination_cos,
    }
}

impl StaticState {
    /// The state of `mode` from its node tensions and element normal forces, each node
    /// taking half of each adjacent element's `Fn` (MODEL.md Section 4).
    pub(super) fn from_elements(
        mode: TripMode,
        node_tension_n: Vec<f64>,
        element_normal_force_n: Vec<f64>,
        element_mu: &[f64],
    ) -> StaticState {
        let n = element_normal_force_n.len();
        let mut node_normal = vec![0.0; n + 1];
        for (e, f) in element_normal_force_n.iter().enumerate() {
            node_normal[e] += 0.5 * f;
            node_normal[e + 1] += 0.5 * f;
        }
        StaticState {
            mode,
            node_tension_n,
            element_normal_force_n,
            node_normal_force_n: node_normal,
            element_mu: element_mu.to_vec(),
        }
    }
}

/// One element of the soft-string balance from the bit up (MODEL.md Section 4): at its
/// lower-end tension `t` (N), with the signed friction coefficient `signed_mu` (`sign·μ`) and
/// the `contact` addition, the element's `Fn` and its upper-end tension (N). An element that
/// spans a station where the path changes plane or curvature is balanced over its arc pieces;
/// the others with their `turn(e)`.
pub(super) fn soft_element_step(
    mesh: &Mesh,
    e: usize,
    t: f64,
    signed_mu: f64,
    contact: Option<&dyn ContactAddition>,
    turn: impl Fn(usize) -> ElementTurn,
) -> (f64, f64) {
    let extra = contact.map_or(0.0, |c| c.extra_normal_force_n(e, t));
    let pieces = &mesh.element_arc_pieces[e];
    if !pieces.is_empty() {
        let (normal, upper) = pieced_balance(pieces, t, mesh.element_buoyed_weight_n[e], signed_mu);
        return (normal + extra, upper + signed_mu * extra);
    }
    let balance = element_balance(mesh, e, t, &turn(e));
    let normal = balance.lateral_n.hypot(balance.vertical_n) + extra;
    (normal, t + balance.axial_weight_n + signed_mu * normal)
}

/// Solve the soft-string balance (MODEL.md Section 4) for `mode` with friction coefficient
/// `element_mu[e]` on each element and each element's turn from `turn(e)` (its own chord's,
/// [`ElementTurn::of`], or the stiff string's, kept in its [`crate::string::PathGeometry`]).
/// With `contact` the extra normal force is added to `Fn` and used for friction; the balance
/// is explicit from the bit up, so one pass is exact.
pub(super) fn solve_with_turns(
    mesh: &Mesh,
    element_mu: &[f64],
    mode: TripMode,
    contact: Option<&dyn ContactAddition>,
    turn: impl Fn(usize) -> ElementTurn,
) -> StaticState {
    let n = mesh.elements();
    let mut tension = vec![0.0; n + 1];
    let mut fn_element = vec![0.0; n];
    tension[n] = mode.bit_tension_n();
    let sign = mode.friction_sign();
    for e in (0..n).rev() {
        let (normal, upper) = soft_element_step(
            mesh,
            e,
            tension[e + 1],
            sign * element_mu[e],
            contact,
            &turn,
        );
        fn_element[e] = normal;
        tension[e] = upper;
    }
    StaticState::from_elements(mode, tension, fn_element, element_mu)
}
