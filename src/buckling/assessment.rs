//! Buckling assessment of one static state: status per node, buckled MD intervals, the
//! lock-up risk, and the warnings an engineer reads.

use super::critical::helical_contact_force_n_per_m;
use super::limits::BucklingLimits;
use crate::statics::{StaticState, TripMode};
use crate::string::Mesh;
use crate::units::{UnitSystem, FOOT_M, INCH_M, KILOPOUND_FORCE_N};

/// Ratio of buckling drag to available set-down weight above which the lock-up risk is
/// [`LockUpRisk::High`] (**Decision**, ours to tune).
pub const HIGH_LOCK_UP_RATIO: f64 = 0.25;

/// Buckling state of the pipe at a point, from mildest to worst.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BucklingKind {
    /// Not buckled: in tension, or compression below the sinusoidal limit.
    None,
    /// Compression at or above the sinusoidal limit, below the helical limit.
    Sinusoidal,
    /// Compression at or above the helical limit.
    Helical,
}

impl BucklingKind {
    /// Lower-case name for messages.
    pub fn name(self) -> &'static str {
        match self {
            BucklingKind::None => "none",
            BucklingKind::Sinusoidal => "sinusoidal",
            BucklingKind::Helical => "helical",
        }
    }
}

/// Status of one node (N, compression positive).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NodeBuckling {
    /// Measured depth (m).
    pub md_m: f64,
    /// Compression `max(0, −T)` (N).
    pub compression_n: f64,
    /// Sinusoidal limit (N); infinite without clearance.
    pub sinusoidal_limit_n: f64,
    /// Helical limit (N); infinite without clearance.
    pub helical_limit_n: f64,
    /// Worst buckling state reached.
    pub kind: BucklingKind,
}

impl NodeBuckling {
    /// Compression minus the limit of `kind` (N); negative when below it, `−∞` for no clearance.
    pub fn excess_n(&self, kind: BucklingKind) -> f64 {
        match kind {
            BucklingKind::None => self.compression_n,
            BucklingKind::Sinusoidal => self.compression_n - self.sinusoidal_limit_n,
            BucklingKind::Helical => self.compression_n - self.helical_limit_n,
        }
    }
}

/// A continuous MD range of nodes at or beyond one buckling state. A sinusoidal interval
/// includes any helical part inside it (as torque-and-drag tools report it).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BucklingInterval {
    /// Sinusoidal (at least) or helical.
    pub kind: BucklingKind,
    /// Shallowest node of the range (m MD).
    pub top_md_m: f64,
    /// Deepest node of the range (m MD).
    pub bottom_md_m: f64,
    /// Largest compression in the range (N).
    pub max_compression_n: f64,
    /// Where it occurs (m MD).
    pub max_compression_md_m: f64,
    /// The limit of `kind` at that node (N).
    pub limit_at_max_n: f64,
    /// Largest `compression − limit` in the range (N).
    pub max_excess_n: f64,
}

impl BucklingInterval {
    /// `max_compression / limit_at_max − 1` (dimensionless, 0.94 = 94 % over the limit).
    pub fn excess_ratio(&self) -> f64 {
        if self.limit_at_max_n > 0.0 {
            self.max_compression_n / self.limit_at_max_n - 1.0
        } else {
            f64::INFINITY
        }
    }

    /// True when `md_m` lies in the interval (ends included).
    pub fn contains(&self, md_m: f64) -> bool {
        self.top_md_m <= md_m && md_m <= self.bottom_md_m
    }

    /// True when `[top_md_m, bottom_md_m]` overlaps the interval.
    pub fn overlaps(&self, top_md_m: f64, bottom_md_m: f64) -> bool {
        self.top_md_m <= bottom_md_m && top_md_m <= self.bottom_md_m
    }
}

/// Lock-up risk levels (see [`LockUp`] for the criterion).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LockUpRisk {
    /// No helical-buckling drag: no helically buckled element (or no friction on it).
    None,
    /// Helical buckling whose drag uses less than [`HIGH_LOCK_UP_RATIO`] of the available
    /// set-down weight.
    Low,
    /// Helical buckling drag between [`HIGH_LOCK_UP_RATIO`] and all of the available weight.
    High,
    /// The buckling drag needs at least all the weight available at the hook (or the hook
    /// load is already ≤ 0, or not finite): the string cannot deliver this state.
    LockUp,
}

/// Lock-up check. **Criterion** (the standard torque-and-drag one: the incremental drag from
/// buckling exceeds the available weight): the helical-buckling drag
/// `D_hel = Σ μe·r·F̄e²/(4·E·I)·Le` over the helically buckled elements (Mitchell's contact
/// force with the element's mean compression F̄e) is compared with the weight still available
/// to slack off at the hook, `A` = the state's hook load (block weight excluded), plus `D_hel`
/// itself when the state already includes the helical contact (so both readings measure the
/// weight before the buckling drag). `ratio = D_hel / A`; risk none (D_hel = 0),
/// low (< 0.25), high (< 1), lock-up (≥ 1, or A ≤ 0, or a non-finite state).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LockUp {
    /// Risk level.
    pub risk: LockUpRisk,
    /// Helical-buckling drag `D_hel` (N).
    pub helical_drag_n: f64,
    /// Available set-down weight `A` (N).
    pub available_n: f64,
    /// `D_hel / A` (dimensionless; infinite when A ≤ 0 and D_hel > 0).
    pub ratio: f64,
}

/// A stretch of string whose pipe fills the hole (no radial clearance): not assessed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct NoClearance {
    /// Section name.
    pub section: String,
    /// Section OD (m).
    pub outer_diameter_m: f64,
    /// Shallowest node (m MD).
    pub top_md_m: f64,
    /// Deepest node (m MD).
    pub bottom_md_m: f64,
}

/// Buckling assessment of one static state.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Assessment {
    /// The operation the state is for.
    pub mode: TripMode,
    /// True when the state's normal force already includes the helical contact.
    pub contact_in_state: bool,
    /// Status per node, node 0 at the surface.
    pub nodes: Vec<NodeBuckling>,
    /// Ranges at or above the sinusoidal limit (helical parts included), shallowest first.
    pub sinusoidal: Vec<BucklingInterval>,
    /// Ranges at or above the helical limit, shallowest first.
    pub helical: Vec<BucklingInterval>,
    /// Largest compression in the string (N, 0 if none) and its MD (m; NaN if none).
    pub max_compression: (f64, f64),
    /// Lock-up check.
    pub lock_up: LockUp,
    /// Stretches with no radial clearance (not assessed).
    pub no_clearance: Vec<NoClearance>,
    /// Names of sections without bending stiffness (E·I ≤ 0 or not finite): limits 0 there.
    pub no_stiffness: Vec<String>,
}

/// Assess `state` on `mesh` against `limits`. `contact_in_state` says whether the state was
/// solved with the helical contact force (it changes only the lock-up reading, see [`LockUp`]).
/// Never panics; a state whose vectors do not match the mesh is assessed over the common part.
pub fn assess(
    mesh: &Mesh,
    limits: &BucklingLimits,
    state: &StaticState,
    contact_in_state: bool,
) -> Assessment {
    let n_nodes = state.node_tension_n.len().min(limits.node_md_m.len());
    let nodes: Vec<NodeBuckling> = (0..n_nodes)
        .map(|j| {
            let t = state.node_tension_n[j];
            let compression_n = if t < 0.0 { -t } else { 0.0 };
            let (sin, hel) = (limits.node_sinusoidal_n[j], limits.node_helical_n[j]);
            let kind = if compression_n > 0.0 && compression_n >= hel {
                BucklingKind::Helical
            } else if compression_n > 0.0 && compression_n >= sin {
                BucklingKind::Sinusoidal
            } else {
                BucklingKind::None
            };
            NodeBuckling {
                md_m: limits.node_md_m[j],
                compression_n,
                sinusoidal_limit_n: sin,
                helical_limit_n: hel,
                kind,
            }
        })
        .collect();
    let max_compression =
        nodes
            .iter()
            .filter(|n| n.compression_n > 0.0)
            .fold((0.0, f64::NAN), |best, n| {
                if n.compression_n > best.0 {
                    (n.compression_n, n.md_m)
                } else {
                    best
                }
            });
    Assessment {
        mode: state.mode,
        contact_in_state,
        sinusoidal: intervals(&nodes, BucklingKind::Sinusoidal),
        helical: intervals(&nodes, BucklingKind::Helical),
        max_compression,
        lock_up: lock_up(mesh, limits, state, contact_in_state),
        no_clearance: no_clearance(mesh, limits),
        no_stiffness: no_stiffness(mesh, limits),
        nodes,
    }
}

/// Merge consecutive nodes at or beyond `kind` into intervals.
fn intervals(nodes: &[NodeBuckling], kind: BucklingKind) -> Vec<BucklingInterval> {
    let mut out: Vec<BucklingInterval> = Vec::new();
    let mut open = false;
    for node in nodes {
        if node.kind < kind {
            open = false;
            continue;
        }
        let limit = match kind {
            BucklingKind::Helical => node.helical_limit_n,
            _ => node.sinusoidal_limit_n,
        };
        let excess = node.compression_n - limit;
        match out.last_mut() {
            Some(current) if open => {
                current.bottom_md_m = node.md_m;
                current.max_excess_n = current.max_excess_n.max(excess);
                if node.compression_n > current.max_compression_n {
                    current.max_compression_n = node.compression_n;
                    current.max_compression_md_m = node.md_m;
                    current.limit_at_max_n = limit;
                }
            }
            _ => {
                out.push(BucklingInterval {
                    kind,
                    top_md_m: node.md_m,
                    bottom_md_m: node.md_m,
                    max_compression_n: node.compression_n,
                    max_compression_md_m: node.md_m,
                    limit_at_max_n: limit,
                    max_excess_n: excess,
                });
                open = true;
            }
        }
    }
    out
}

/// Helical drag, available weight and risk (criterion in [`LockUp`]).
fn lock_up(
    mesh: &Mesh,
    limits: &BucklingLimits,
    state: &StaticState,
    contact_in_state: bool,
) -> LockUp {
    let n = limits
        .element_helical_n
        .len()
        .min(state.element_mu.len())
        .min(mesh.element_length_m.len())
        .min(state.node_tension_n.len().saturating_sub(1));
    let mut helical_drag_n = 0.0;
    let mut length_ok = true;
    for e in 0..n {
        let compression = -0.5 * (state.node_tension_n[e] + state.node_tension_n[e + 1]);
        if compression > 0.0 && compression >= limits.element_helical_n[e] {
            let length = mesh.element_length_m[e];
            length_ok &= length.is_finite();
            let wc = helical_contact_force_n_per_m(
                limits.element_radial_clearance_m[e],
                limits.element_ei_n_m2[e],
                compression,
            );
            helical_drag_n += state.element_mu[e].abs() * wc * length.max(0.0);
        }
    }
    let hook = state.node_tension_n.first().copied().unwrap_or(f64::NAN);
    let available_n = if contact_in_state {
        hook + helical_drag_n
    } else {
        hook
    };
    let finite = hook.is_finite()
        && helical_drag_n.is_finite()
        && length_ok
        && state.node_tension_n.iter().all(|t| t.is_finite());
    let ratio = if available_n > 0.0 {
        helical_drag_n / available_n
    } else if helical_drag_n > 0.0 {
        f64::INFINITY
    } else {
        0.0
    };
    let risk = if !finite || (contact_in_state && hook <= 0.0) {
        LockUpRisk::LockUp
    } else if helical_drag_n <= 0.0 {
        LockUpRisk::None
    } else if ratio >= 1.0 {
        LockUpRisk::LockUp
    } else if ratio >= HIGH_LOCK_UP_RATIO {
        LockUpRisk::High
    } else {
        LockUpRisk::Low
    };
    LockUp {
        risk,
        helical_drag_n,
        available_n,
        ratio,
    }
}

/// Consecutive elements without radial clearance, by section.
fn no_clearance(mesh: &Mesh, limits: &BucklingLimits) -> Vec<NoClearance> {
    let mut out: Vec<NoClearance> = Vec::new();
    let mut previous: Option<usize> = None;
    for (e, &r) in limits.element_radial_clearance_m.iter().enumerate() {
        if r > 0.0 || e + 1 >= mesh.node_md_m.len() {
            previous = None;
            continue;
        }
        let section_index = mesh.element_section.get(e).copied().unwrap_or(0);
        let Some(section) = mesh.sections.get(section_index) else {
            continue;
        };
        match out.last_mut() {
            Some(last) if previous == Some(section_index) => {
                last.bottom_md_m = mesh.node_md_m[e + 1]
            }
            _ => out.push(NoClearance {
                section: section.name.clone(),
                outer_diameter_m: section.outer_diameter_m,
                top_md_m: mesh.node_md_m[e],
                bottom_md_m: mesh.node_md_m[e + 1],
            }),
        }
        previous = Some(section_index);
    }
    out
}

/// Names of sections (on the mesh) without a positive, finite E·I.
fn no_stiffness(mesh: &Mesh, limits: &BucklingLimits) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for (e, &ei) in limits.element_ei_n_m2.iter().enumerate() {
        if ei.is_finite() && ei > 0.0 {
            continue;
        }
        if let Some(section) = mesh
            .element_section
            .get(e)
            .and_then(|&s| mesh.sections.get(s))
        {
            if !names.contains(&section.name) {
                names.push(section.name.clone());
            }
        }
    }
    names
}

/// "sliding with WOB 80 kN" and the like.
pub fn mode_label(mode: TripMode) -> String {
    mode_label_in(mode, &WarningUnits(UnitSystem::Si))
}

/// [`mode_label`] with the WOB in `units`.
fn mode_label_in(mode: TripMode, units: &WarningUnits) -> String {
    match mode {
        TripMode::Sliding { wob_n } => format!("sliding with WOB {}", units.force(wob_n)),
        TripMode::SlackOff => "slack-off (off bottom)".to_string(),
        TripMode::PickUp => "pick-up (off bottom)".to_string(),
        TripMode::FreeHanging => "free hanging".to_string(),
        TripMode::RotatingOnBottom { wob_n } => {
            format!("rotating on bottom with WOB {}", units.force(wob_n))
        }
    }
}

/// How the warnings show their quantities: SI as kN and m, oilfield as klbf and ft (whole
/// numbers for compression and depths, one more decimal for the lock-up drag).
struct WarningUnits(UnitSystem);

impl WarningUnits {
    /// A force (N), whole kN or klbf to one decimal.
    fn force(&self, newtons: f64) -> String {
        match self.0 {
            UnitSystem::Si => format!("{:.0} kN", newtons / 1e3),
            UnitSystem::Oilfield => format!("{:.1} klbf", newtons / KILOPOUND_FORCE_N),
        }
    }

    /// A force (N) one decimal finer than [`WarningUnits::force`].
    fn force_fine(&self, newtons: f64) -> String {
        match self.0 {
            UnitSystem::Si => format!("{:.1} kN", newtons / 1e3),
            UnitSystem::Oilfield => format!("{:.2} klbf", newtons / KILOPOUND_FORCE_N),
        }
    }

    /// A depth (m) as a whole number in the unit of [`WarningUnits::depth_unit`].
    fn depth(&self, metres: f64) -> String {
        match self.0 {
            UnitSystem::Si => format!("{metres:.0}"),
            UnitSystem::Oilfield => format!("{:.0}", metres / FOOT_M),
        }
    }

    /// `m` or `ft`.
    fn depth_unit(&self) -> &'static str {
        match self.0 {
            UnitSystem::Si => "m",
            UnitSystem::Oilfield => "ft",
        }
    }

    /// A pipe diameter (m): mm to one decimal or in to three.
    fn diameter(&self, metres: f64) -> String {
        match self.0 {
            UnitSystem::Si => format!("{:.1} mm", metres * 1e3),
            UnitSystem::Oilfield => format!("{:.3} in", metres / INCH_M),
        }
    }
}

impl Assessment {
    /// True when any node is at or beyond the sinusoidal limit.
    pub fn is_buckled(&self) -> bool {
        !self.sinusoidal.is_empty()
    }

    /// Worst buckling state over the MD range `[top_md_m, bottom_md_m]` (e.g. a HOT's ends),
    /// with the interval that holds it; `(None, None)` when the range is not buckled.
    pub fn worst_in(
        &self,
        top_md_m: f64,
        bottom_md_m: f64,
    ) -> (BucklingKind, Option<BucklingInterval>) {
        let (top, bottom) = if top_md_m <= bottom_md_m {
            (top_md_m, bottom_md_m)
        } else {
            (bottom_md_m, top_md_m)
        };
        if let Some(i) = self.helical.iter().find(|i| i.overlaps(top, bottom)) {
            return (BucklingKind::Helical, Some(*i));
        }
        match self.sinusoidal.iter().find(|i| i.overlaps(top, bottom)) {
            Some(i) => (BucklingKind::Sinusoidal, Some(*i)),
            None => (BucklingKind::None, None),
        }
    }

    /// Plain-English warnings, one line each, empty when the string is not buckled and
    /// nothing needs saying. Example: "sliding with WOB 80 kN: sinusoidal buckling
    /// 2405–2630 m MD, compression up to 157 kN vs limit 81 kN (+94 %)". In SI (the JSON's);
    /// [`Assessment::warnings_in`] for a page.
    pub fn warnings(&self) -> Vec<String> {
        self.warnings_in(UnitSystem::Si)
    }

    /// [`Assessment::warnings`] with forces and depths in `system` (klbf and ft on an
    /// oilfield page).
    pub fn warnings_in(&self, system: UnitSystem) -> Vec<String> {
        let u = WarningUnits(system);
        let label = mode_label_in(self.mode, &u);
        let md = u.depth_unit();
        let mut out = Vec::new();
        for interval in self.sinusoidal.iter().chain(&self.helical) {
            out.push(format!(
                "{label}: {} buckling {}–{} {md} MD, compression up to {} at {} {md} vs limit {} there ({})",
                interval.kind.name(),
                u.depth(interval.top_md_m),
                u.depth(interval.bottom_md_m),
                u.force(interval.max_compression_n),
                u.depth(interval.max_compression_md_m),
                u.force(interval.limit_at_max_n),
                percent(interval.excess_ratio()),
            ));
        }
        out.extend(self.lock_up_warning(&label, &u));
        for gap in &self.no_clearance {
            out.push(format!(
                "{} ({} OD) fills the hole at {}–{} {md} MD: no radial clearance, buckling not assessed there",
                gap.section,
                u.diameter(gap.outer_diameter_m),
                u.depth(gap.top_md_m),
                u.depth(gap.bottom_md_m)
            ));
        }
        for name in &self.no_stiffness {
            out.push(format!(
                "{name} has no bending stiffness (E·I ≤ 0): it buckles under any compression"
            ));
        }
        out
    }

    /// The lock-up warning of [`Assessment::warnings_in`], none without a risk.
    fn lock_up_warning(&self, label: &str, u: &WarningUnits) -> Option<String> {
        let l = &self.lock_up;
        match l.risk {
            LockUpRisk::None => None,
            LockUpRisk::LockUp if !l.available_n.is_finite() || !l.helical_drag_n.is_finite() => {
                Some(format!("{label}: LOCK-UP: the soft-string balance with buckling contact does not stay finite (compression runs away in the helically buckled pipe)"))
            }
            LockUpRisk::LockUp if l.available_n <= 0.0 => Some(format!(
                "{label}: LOCK-UP: helical-buckling drag {} and no weight left at the hook ({}): the string cannot be slacked off to this state",
                u.force_fine(l.helical_drag_n),
                u.force_fine(l.available_n)
            )),
            risk => Some(format!(
                "{label}: lock-up risk {}: helical-buckling drag {} is {:.0} % of the {} available at the hook",
                match risk {
                    LockUpRisk::Low => "low",
                    LockUpRisk::High => "HIGH",
                    _ => "LOCK-UP",
                },
                u.force_fine(l.helical_drag_n),
                100.0 * l.ratio,
                u.force_fine(l.available_n)
            )),
        }
    }
}

/// "+94 %", or "limit 0" for an infinite ratio (a zero limit).
fn percent(ratio: f64) -> String {
    if ratio.is_finite() {
        format!("{:+.0} %", 100.0 * ratio)
    } else {
        "limit 0".to_string()
    }
}
