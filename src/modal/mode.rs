//! One undamped axial mode and its participation measures (MODEL.md Section 9).

/// An undamped axial mode of the chain (MODEL.md Section 9).
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Mode shape (dimensionless), length `n + 1`: `shape[0] = 0` (the fixed hook), normalised
    /// so that `max |φ| = 1`, signed so that the bit entry `shape[n]` is `>= 0`.
    pub shape: Vec<f64>,
}

impl Mode {
    /// Builds a mode from the free-node shape `phi` (nodes 1..=n, any scale and sign).
    pub(crate) fn from_free_shape(frequency_hz: f64, phi: &[f64]) -> Self {
        let peak = phi.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        let bit = phi.last().copied().unwrap_or(0.0);
        let mut factor = if peak > 0.0 && peak.is_finite() {
            1.0 / peak
        } else {
            1.0
        };
        if bit < 0.0 {
            factor = -factor;
        }
        let mut shape = Vec::with_capacity(phi.len() + 1);
        shape.push(0.0);
        shape.extend(phi.iter().map(|v| v * factor));
        Self {
            frequency_hz,
            shape,
        }
    }

    /// Index of the bit node `n` (the last entry of [`Mode::shape`]).
    pub fn bit_node(&self) -> usize {
        self.shape.len().saturating_sub(1)
    }

    /// Bit participation `|φ(bit)|` under the max-|φ| normalisation, in `0..=1`
    /// (dimensionless; MODEL.md Section 9).
    pub fn bit_participation(&self) -> f64 {
        self.shape.last().map_or(0.0, |v| v.abs())
    }

    /// The bit–HOT coupling `|φ(bit)|·|φ(hot_node)|` of MODEL.md Section 9, in `0..=1`
    /// (dimensionless). `hot_node` is the node where the HOT force acts (its upper node in the
    /// `external` mode, Section 5). A node outside the shape (or the hook, node 0) has no
    /// coupling: 0. [`super::ResonanceRule::try_check`] reports such a node as an error.
    pub fn bit_hot_coupling(&self, hot_node: usize) -> f64 {
        self.shape
            .get(hot_node)
            .map_or(0.0, |v| v.abs() * self.bit_participation())
    }

    /// The coupling of several tools (MODEL.md Section 15): the largest participation over
    /// them, `|φ(bit)|·maxᵢ|φ(HOTᵢ)|` (0 for none).
    pub fn bit_tools_coupling(&self, hot_nodes: &[usize]) -> f64 {
        hot_nodes
            .iter()
            .map(|&j| self.bit_hot_coupling(j))
            .fold(0.0, f64::max)
    }
}
