//! The mass-scaled symmetric tridiagonal matrix `A = M^(-1/2) K M^(-1/2)` of an axial chain
//! (MODEL.md Section 9), whose eigenvalues are `λ = ω²` (rad²/s²).
//!
//! It is stored divided by its Gershgorin norm, `Â = A / scale` with `‖Â‖∞ = 1`, so that the
//! pivot guards and the inverse-iteration growth stay far from underflow and overflow whatever
//! the units of the input; eigenvalues convert as `λ = scale · λ̂`.

use super::{AxialChain, ModalError};

/// `Â = A / scale` for the free nodes 1..=n (row `i` is node `i + 1`), stored as its diagonal
/// and its off-diagonal, plus what the Sturm count and the inverse iteration need.
#[derive(Debug, Clone)]
pub(crate) struct SymTridiag {
    /// `A[i][i] = (k[i] + k[i+1]) / m[i+1]` (the last row has `kb` instead of `k[n]`), over
    /// `scale`.
    pub diag: Vec<f64>,
    /// `A[i][i+1] = -k[i+1] / sqrt(m[i+1]·m[i+2])` over `scale`, length n − 1.
    pub off: Vec<f64>,
    /// `off[i]²`, precomputed for the Sturm recurrence.
    pub off_sq: Vec<f64>,
    /// `1 / sqrt(m[i+1])`, 1/sqrt(kg): converts an eigenvector `y` of `A` to `φ = M^(-1/2) y`.
    pub inv_sqrt_mass: Vec<f64>,
    /// Gershgorin bound on `‖A‖∞` (≥ the largest eigenvalue), rad²/s²: `A = scale · Â`.
    pub scale: f64,
    /// Smallest pivot magnitude allowed in the Sturm recurrence (LAPACK `pivmin`).
    pub pivmin: f64,
}

impl SymTridiag {
    /// Assembles `A` from a chain that has passed [`AxialChain::validate`].
    pub fn assemble(chain: &AxialChain<'_>) -> Result<Self, ModalError> {
        chain.validate()?;
        let k = chain.element_stiffness_n_per_m;
        let m = &chain.node_mass_kg[1..];
        let n = k.len();
        let inv_sqrt_mass: Vec<f64> = m.iter().map(|&mi| 1.0 / mi.sqrt()).collect();
        let diag: Vec<f64> = (0..n)
            .map(|i| {
                let below = k.get(i + 1).copied().unwrap_or(chain.bit_spring_n_per_m);
                (k[i] + below) / m[i]
            })
            .collect();
        let off: Vec<f64> = (0..n.saturating_sub(1))
            .map(|i| -k[i + 1] * inv_sqrt_mass[i] * inv_sqrt_mass[i + 1])
            .collect();
        let mut norm = 0.0_f64;
        for i in 0..n {
            let left = if i > 0 { off[i - 1].abs() } else { 0.0 };
            let right = off.get(i).map_or(0.0, |b| b.abs());
            let row = diag[i].abs() + left + right;
            if !row.is_finite() || !inv_sqrt_mass[i].is_finite() {
                return Err(ModalError::Overflow { node: i + 1 });
            }
            norm = norm.max(row);
        }
        if norm <= 0.0 {
            return Err(ModalError::Overflow { node: 1 });
        }
        let diag: Vec<f64> = diag.iter().map(|a| a / norm).collect();
        let off: Vec<f64> = off.iter().map(|b| b / norm).collect();
        let off_sq: Vec<f64> = off.iter().map(|b| b * b).collect();
        Ok(Self {
            diag,
            off,
            off_sq,
            inv_sqrt_mass,
            scale: norm,
            // LAPACK's `pivmin = safmin · max(1, max b²)`, with max b² <= 1 after scaling.
            pivmin: f64::MIN_POSITIVE,
        })
    }

    /// Order of the matrix (number of free nodes).
    pub fn len(&self) -> usize {
        self.diag.len()
    }
}
