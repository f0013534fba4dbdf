//! The lock-in vibration amplitude (MODEL.md Section 6): at the end of each excitation period
//! `va = |(2/T)·Σ v·e^(−i2πft)·dt|`, the amplitude of the velocity's Fourier component at f,
//! so self-excited or transient motion at other frequencies does not count.

use std::f64::consts::PI;

/// Phase tables of one excitation period sampled at the half steps `t = (k + ½)·dt`.
#[derive(Debug, Clone)]
pub struct LockIn {
    /// cos(ω·t_k).
    pub cos: Vec<f64>,
    /// sin(ω·t_k).
    pub sin: Vec<f64>,
}

impl LockIn {
    /// Tables for `steps_per_period` samples per period of `frequency_hz` at step `dt_s`.
    pub fn new(frequency_hz: f64, dt_s: f64, steps_per_period: usize) -> LockIn {
        let omega = 2.0 * PI * frequency_hz;
        let phase = |k: usize| omega * (k as f64 + 0.5) * dt_s;
        LockIn { cos: (0..steps_per_period).map(|k| phase(k).cos()).collect(), sin: (0..steps_per_period).map(|k| phase(k).sin()).collect() }
    }

    /// Amplitude from the accumulated `Σ v·cos`, `Σ v·sin` over one whole period.
    #[inline]
    pub fn amplitude(&self, sum_cos: f64, sum_sin: f64) -> f64 {
        2.0 / self.cos.len() as f64 * sum_cos.hypot(sum_sin)
    }

    /// Amplitude of one period of samples `v[k]` taken at the half steps (for tests and
    /// single signals; the solver accumulates the same sums node by node).
    pub fn amplitude_of(&self, samples: &[f64]) -> f64 {
        let (re, im) = samples.iter().zip(self.cos.iter().zip(&self.sin)).fold((0.0, 0.0), |(re, im), (v, (c, s))| (re + v * c, im + v * s));
        self.amplitude(re, im)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn returns_the_sinusoid_amplitude_and_ignores_other_frequencies() {
        let (f, steps) = (15.0, 97);
        let dt = 1.0 / (f * steps as f64);
        let lock = LockIn::new(f, dt, steps);
        // Sliding offset + the sinusoid at f (phase 0.7) + a component at 2.5·f + at 3f.
        let samples: Vec<f64> = (0..steps)
            .map(|k| {
                let t = (k as f64 + 0.5) * dt;
                3.3e-3 + 0.02 * (2.0 * PI * f * t + 0.7).cos() + 0.05 * (2.0 * PI * 3.0 * f * t).sin()
            })
            .collect();
        assert!((lock.amplitude_of(&samples) - 0.02).abs() < 1e-12);
    }
}
