//! The resonance rule of MODEL.md Section 9 (Decision): a HOT frequency violates it when it lies
//! within a relative margin of a mode that couples the tool to the bit.
//!
//! The default coupling threshold, 0.15, is justified on [`ResonanceRule::DEFAULT_COUPLING`].

use super::{ModalError, Mode};

/// The resonance rule (MODEL.md Section 9, Decision): a HOT frequency `f` violates it when
/// `|f − fn| / fn < relative_margin` for some *strong* mode `n`, one whose coupling
/// `|φn(bit)|·|φn(HOT)|` ([`Mode::bit_hot_coupling`], max-|φ| normalised shapes) exceeds
/// `coupling_threshold`. Both fields are dimensionless. A long string has modes every
/// ~c/(2L) ≈ 0.65 Hz, closer than ±5 % above ~13 Hz, so the rule is only meaningful because
/// weakly coupled modes are ignored; see [`ResonanceRule::DEFAULT_COUPLING`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResonanceRule {
    /// Relative frequency margin around a strong mode, dimensionless (default 0.05, ±5 %).
    pub relative_margin: f64,
    /// A mode is strong when its coupling `|φ(bit)|·|φ(HOT)|` is strictly above this
    /// absolute value, dimensionless in `0..1` (default [`ResonanceRule::DEFAULT_COUPLING`]).
    pub coupling_threshold: f64,
}

/// The outcome of [`ResonanceRule::check`] for one HOT frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResonanceCheck {
    /// Relative distance to the nearest strong mode, `min |f − fn| / fn` over strong modes,
    /// dimensionless; `+∞` if no mode is strong; NaN for an invalid frequency or rule.
    pub margin: f64,
    /// Frequency of the strong mode attaining `margin`, Hz; `None` if no mode is strong.
    pub nearest_strong_mode_hz: Option<f64>,
    /// Coupling `|φ(bit)|·|φ(HOT)|` of that mode (dimensionless), 0 if none.
    pub nearest_strong_coupling: f64,
    /// `margin < relative_margin`: the frequency violates the rule. Always `true` for an
    /// invalid frequency or rule, so that nothing invalid passes as feasible.
    pub violates: bool,
}

impl ResonanceRule {
    /// Default relative margin, ±5 % (MODEL.md Section 9).
    pub const DEFAULT_MARGIN: f64 = 0.05;
    /// Default coupling threshold, dimensionless: a mode is strong when
    /// `|φ(bit)|·|φ(HOT)| > 0.15`.
    ///
    /// Why 0.15, from a chain like the reference well (MODEL.md Section 11: 3778 m of steel pipe,
    /// EA = 206 GPa × 2.46e-3 m², 23.4 kg/m lumped every ~5 m, the HOT a κ = 2e6 N/m element
    /// 206 m above the bit, kb = 5e7 N/m; test `default_coupling_threshold_on_a_reference_like_well`).
    /// Its 61 modes in 0–40 Hz fall into two populations:
    ///
    /// - *Upper-string modes* have `|φ(HOT)| ≈ 1` (the soft κ makes the tool's upper node almost a
    ///   free end) and a bit entry set by the spring divider κ/(κ + kb) = 0.038: their coupling
    ///   is 0.037–0.041 between clusters (10–13, 20–23, 30–34 Hz) and 0.05–0.08 below 9 Hz.
    /// - *Modes hybridised with the resonances of the 206 m below the tool on κ and kb*
    ///   (clusters near 16.5, 27 and 38 Hz) move the bit: couplings rise through 0.09–0.15 on
    ///   the cluster flanks to 0.167–0.407 at the peaks (15.96 Hz 0.187, 17.32 Hz 0.180,
    ///   26.37 Hz 0.167, 27.69 Hz 0.225, 37.38 Hz 0.319, 38.05 Hz 0.407).
    ///
    /// 0.15 (≈ 4 × κ/(κ + kb)) flags exactly the cluster peaks. Their ±5 % windows block
    /// 15.2–18.2, 25.1–29.1 and 35.5–40 Hz, which contain every mode with a coupling above 0.09
    /// (the flank modes, all within 4 % of a peak) and the bit-bounce modes themselves (16.51 and
    /// 16.77 Hz: their maximum lies elsewhere in the string, so their max-normalised coupling is
    /// only 0.05). So any threshold between ~0.10 and ~0.16 blocks nearly the same frequencies;
    /// 0.15 is chosen away from the 15.33 Hz mode (0.099), which at 0.10 would make the verdict
    /// on the paper's 15 Hz base case mesh-dependent. The field frequency 16 Hz violates; 15 Hz
    /// passes (6.0 % below 15.96 Hz). An absolute value is used rather than a fraction of the
    /// band's strongest coupling so that feasibility does not change when the searched band
    /// does. For a different tool or rock stiffness scale it as ≈ 4·κ/(κ + kb); with a free bit
    /// (kb = 0) every mode moves the bit and the rule blocks most frequencies, as it should.
    pub const DEFAULT_COUPLING: f64 = 0.15;

    /// Checks the parameters: the margin finite and `>= 0`, the threshold finite in `0..1`.
    pub fn validate(&self) -> Result<(), ModalError> {
        if !(self.relative_margin.is_finite() && self.relative_margin >= 0.0) {
            return Err(ModalError::BadRule(
                "relative_margin must be finite and >= 0",
            ));
        }
        if !(self.coupling_threshold.is_finite() && (0.0..1.0).contains(&self.coupling_threshold)) {
            return Err(ModalError::BadRule(
                "coupling_threshold must be finite and in [0, 1)",
            ));
        }
        Ok(())
    }

    /// Applies the rule to a HOT frequency `frequency_hz` (Hz) given the modes of the chain
    /// (typically [`super::AxialChain::modes_in_band`] over a band wider than the candidate
    /// frequencies by the margin) and the nodes where the HOT forces act, one per tool
    /// (MODEL.md Section 15: the coupling is the largest over the tools,
    /// `|φ(bit)|·maxᵢ|φ(HOTᵢ)|`). Modes with a non-positive or non-finite frequency are
    /// skipped; a node outside a mode's shape gives that mode no coupling (use
    /// [`Self::try_check`] to have it reported).
    pub fn check(&self, frequency_hz: f64, modes: &[Mode], hot_nodes: &[usize]) -> ResonanceCheck {
        if self.validate().is_err() || !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
            return ResonanceCheck {
                margin: f64::NAN,
                nearest_strong_mode_hz: None,
                nearest_strong_coupling: 0.0,
                violates: true,
            };
        }
        let mut best = ResonanceCheck {
            margin: f64::INFINITY,
            nearest_strong_mode_hz: None,
            nearest_strong_coupling: 0.0,
            violates: false,
        };
        for mode in modes {
            let fn_hz = mode.frequency_hz;
            let coupling = mode.bit_tools_coupling(hot_nodes);
            if !(fn_hz.is_finite() && fn_hz > 0.0) || coupling <= self.coupling_threshold {
                continue;
            }
            let distance = (frequency_hz - fn_hz).abs() / fn_hz;
            if distance < best.margin {
                best.margin = distance;
                best.nearest_strong_mode_hz = Some(fn_hz);
                best.nearest_strong_coupling = coupling;
            }
        }
        best.violates = best.margin < self.relative_margin;
        best
    }

    /// [`Self::check`] that refuses an invalid rule, a non-finite or negative frequency, and a
    /// HOT node that is not a free node (`1..=n`) of every mode's shape.
    pub fn try_check(
        &self,
        frequency_hz: f64,
        modes: &[Mode],
        hot_nodes: &[usize],
    ) -> Result<ResonanceCheck, ModalError> {
        self.validate()?;
        if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
            return Err(ModalError::BadFrequency(frequency_hz));
        }
        for &hot_node in hot_nodes {
            if let Some(mode) = modes
                .iter()
                .find(|m| hot_node == 0 || hot_node > m.bit_node())
            {
                return Err(ModalError::BadHotNode {
                    hot_node,
                    n: mode.bit_node(),
                });
            }
        }
        Ok(self.check(frequency_hz, modes, hot_nodes))
    }
}

impl Default for ResonanceRule {
    /// `relative_margin` 0.05 (MODEL.md Section 9) and `coupling_threshold`
    /// [`ResonanceRule::DEFAULT_COUPLING`].
    fn default() -> Self {
        Self {
            relative_margin: Self::DEFAULT_MARGIN,
            coupling_threshold: Self::DEFAULT_COUPLING,
        }
    }
}
