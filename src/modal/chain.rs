//! The axial chain (hook, lumped masses, element springs, bit spring) and its natural
//! frequencies and mode shapes (MODEL.md Sections 3, 5 and 9).

use std::f64::consts::PI;

use super::tridiag::SymTridiag;
use super::{inverse, sturm, ModalError, Mode};

/// Borrowed description of the lumped axial chain, SI units (MODEL.md Sections 3 and 9).
///
/// Node 0 is the hook (displacement prescribed, so fixed in the modal problem); nodes `1..=n`
/// are free; element `e` (`0..n`) joins nodes `e` and `e + 1`; node `n` is the bit. The HOT is
/// simply the element whose stiffness is κ.
#[derive(Debug, Clone, Copy)]
pub struct AxialChain<'a> {
    /// Lumped nodal masses, kg, length `n + 1`; index 0 (the hook) is ignored.
    pub node_mass_kg: &'a [f64],
    /// Element stiffnesses `EA/L` (κ for the HOT element), N/m, length `n`.
    pub element_stiffness_n_per_m: &'a [f64],
    /// Ground spring at the bit node `n` (bit–rock stiffness kb), N/m; 0 means a free bit.
    pub bit_spring_n_per_m: f64,
}

/// `λ = ω² = (2πf)²`, rad²/s², for a frequency in Hz.
fn lambda_of(f_hz: f64) -> f64 {
    let omega = 2.0 * PI * f_hz;
    omega * omega
}

/// The next representable double above a non-negative finite `x` (`f64::next_up` needs a newer
/// Rust than this crate's minimum).
fn next_up(x: f64) -> f64 {
    f64::from_bits(x.to_bits() + 1)
}

impl AxialChain<'_> {
    /// Number of free nodes `n` (the bit's node index); 0 for an empty chain.
    pub fn free_nodes(&self) -> usize {
        self.element_stiffness_n_per_m.len()
    }

    /// Checks lengths (`n >= 1` elements, `n + 1` masses), that every free-node mass (kg) and
    /// element stiffness (N/m) is finite and positive, and that the bit spring (N/m) is finite
    /// and non-negative.
    pub fn validate(&self) -> Result<(), ModalError> {
        let n = self.element_stiffness_n_per_m.len();
        if n == 0 {
            return Err(ModalError::Empty);
        }
        if self.node_mass_kg.len() != n + 1 {
            return Err(ModalError::LengthMismatch {
                masses: self.node_mass_kg.len(),
                elements: n,
            });
        }
        if let Some((i, &value)) = self.node_mass_kg[1..]
            .iter()
            .enumerate()
            .find(|(_, m)| !(m.is_finite() && **m > 0.0))
        {
            return Err(ModalError::BadMass { node: i + 1, value });
        }
        if let Some((element, &value)) = self
            .element_stiffness_n_per_m
            .iter()
            .enumerate()
            .find(|(_, k)| !(k.is_finite() && **k > 0.0))
        {
            return Err(ModalError::BadStiffness { element, value });
        }
        let kb = self.bit_spring_n_per_m;
        if !(kb.is_finite() && kb >= 0.0) {
            return Err(ModalError::BadBitSpring(kb));
        }
        Ok(())
    }

    /// Number of natural frequencies strictly below `f_hz` (Hz), by a Sturm count of
    /// `A − (2πf)²I`, O(n). A frequency `<= 0` has none below it; a non-finite one is an error.
    pub fn count_below(&self, f_hz: f64) -> Result<usize, ModalError> {
        if !f_hz.is_finite() {
            return Err(ModalError::BadFrequency(f_hz));
        }
        let t = SymTridiag::assemble(self)?;
        if f_hz <= 0.0 {
            return Ok(0);
        }
        Ok(sturm::count_below(&t, (lambda_of(f_hz) / t.scale).min(2.0)))
    }

    /// The natural frequencies (Hz) with `lo_hz <= f <= hi_hz`, ascending, by Sturm bisection
    /// on `λ = ω²` to relative precision 1e-13, O(n) per count. Which modes belong to the band
    /// is decided by the Sturm counts at its edges.
    pub fn frequencies_in_band(&self, lo_hz: f64, hi_hz: f64) -> Result<Vec<f64>, ModalError> {
        let (t, lambdas) = self.band_eigenvalues(lo_hz, hi_hz)?;
        Ok(lambdas
            .iter()
            .map(|l| (l * t.scale).sqrt() / (2.0 * PI))
            .collect())
    }

    /// All modes with `lo_hz <= f <= hi_hz` (Hz), ascending in frequency: eigenvalues by Sturm
    /// bisection, shapes by inverse iteration with a pivoted tridiagonal solve at each
    /// eigenvalue, `φ = M^(-1/2) y` (MODEL.md Section 9). O(n) per mode, plus Gram–Schmidt
    /// among modes closer than 1e-3 of the spectral radius. An empty band yields no modes;
    /// `lo > hi`, a negative `lo` or a non-finite edge is an error.
    pub fn modes_in_band(&self, lo_hz: f64, hi_hz: f64) -> Result<Vec<Mode>, ModalError> {
        let (t, lambdas) = self.band_eigenvalues(lo_hz, hi_hz)?;
        let vectors = inverse::eigenvectors(&t, &lambdas);
        Ok(lambdas
            .iter()
            .zip(vectors)
            .map(|(l, y)| {
                let phi: Vec<f64> = y.iter().zip(&t.inv_sqrt_mass).map(|(a, b)| a * b).collect();
                Mode::from_free_shape((l * t.scale).sqrt() / (2.0 * PI), &phi)
            })
            .collect())
    }

    /// The scaled matrix and the scaled eigenvalues of the band (see [`Self::modes_in_band`]).
    fn band_eigenvalues(
        &self,
        lo_hz: f64,
        hi_hz: f64,
    ) -> Result<(SymTridiag, Vec<f64>), ModalError> {
        for f in [lo_hz, hi_hz] {
            if !f.is_finite() {
                return Err(ModalError::BadFrequency(f));
            }
        }
        if lo_hz < 0.0 || lo_hz > hi_hz {
            return Err(ModalError::BadBand {
                lo: lo_hz,
                hi: hi_hz,
            });
        }
        let t = SymTridiag::assemble(self)?;
        // Every scaled eigenvalue is <= 1 (Gershgorin), so capping at 2 loses none and keeps a
        // huge but finite edge finite.
        let lam_lo = (lambda_of(lo_hz) / t.scale).min(2.0);
        let lam_hi = next_up((lambda_of(hi_hz) / t.scale).min(2.0));
        let first = sturm::count_below(&t, lam_lo);
        let end = sturm::count_below(&t, lam_hi);
        let wanted = end.saturating_sub(first);
        let lambdas = sturm::bisect(&t, lam_lo, lam_hi, first, wanted);
        Ok((t, lambdas))
    }
}
