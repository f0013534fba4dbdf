//! The error type of the modal analysis (MODEL.md Section 9).

/// Why a modal computation was refused. Every invalid input yields one of these; the modal code
/// never panics on its input.
#[derive(thiserror::Error, Debug, Clone, PartialEq)]
pub enum ModalError {
    /// The chain has no free node: `element_stiffness_n_per_m` is empty.
    #[error("the axial chain has no elements: at least one element (one free node) is needed")]
    Empty,
    /// `node_mass_kg.len()` is not `element_stiffness_n_per_m.len() + 1`.
    #[error(
        "length mismatch: {masses} node masses for {elements} elements \
         (expected {elements} + 1, node 0 being the hook)"
    )]
    LengthMismatch {
        /// Number of node masses given (including the hook, node 0).
        masses: usize,
        /// Number of element stiffnesses given.
        elements: usize,
    },
    /// A free node's mass (kg) is zero, negative or not finite.
    #[error("node {node}: mass {value} kg must be finite and > 0")]
    BadMass {
        /// Node index (1..=n).
        node: usize,
        /// The offending value, kg.
        value: f64,
    },
    /// An element's stiffness (N/m) is zero, negative or not finite.
    #[error("element {element}: stiffness {value} N/m must be finite and > 0")]
    BadStiffness {
        /// Element index (0..n), joining nodes `element` and `element + 1`.
        element: usize,
        /// The offending value, N/m.
        value: f64,
    },
    /// The bit ground spring (N/m) is negative or not finite (0 means a free bit).
    #[error("bit spring {0} N/m must be finite and >= 0 (0 = free bit)")]
    BadBitSpring(f64),
    /// The mass-scaled matrix `M^(-1/2) K M^(-1/2)` overflows or underflows to zero (absurd
    /// stiffness/mass ratios).
    #[error(
        "node {node}: the stiffness/mass ratio k/m overflows or underflows the mass-scaled matrix"
    )]
    Overflow {
        /// Node index (1..=n) where the entry overflowed.
        node: usize,
    },
    /// A frequency argument (Hz) is not finite.
    #[error("frequency {0} Hz is not finite")]
    BadFrequency(f64),
    /// A frequency band with `lo > hi` or a negative lower edge (Hz).
    #[error("empty or invalid frequency band [{lo}, {hi}] Hz: need 0 <= lo <= hi")]
    BadBand {
        /// Lower edge, Hz.
        lo: f64,
        /// Upper edge, Hz.
        hi: f64,
    },
    /// A resonance rule parameter is out of range (see [`super::ResonanceRule`]).
    #[error("resonance rule: {0}")]
    BadRule(&'static str),
    /// The HOT node index is not a free node of the chain (1..=n) of the given modes.
    #[error("HOT node {hot_node} is outside the free nodes 1..={n} of the mode shapes")]
    BadHotNode {
        /// The node index given.
        hot_node: usize,
        /// The bit node index (number of free nodes) of the mode shapes.
        n: usize,
    },
}
