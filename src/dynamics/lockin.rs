//! The lock-in vibration amplitude (MODEL.md Section 6): at the end of each excitation period
//! `va = |(2/T)·Σ v·e^(−i2πft)·dt|`, the amplitude of the velocity's Fourier component at f,
//! so self-excited or transient motion at other frequencies does not count.
//!
//! **Decision**: the velocity's linear trend over the period is removed before the Fourier
//! sum (from the velocity change over the period). A rectangular one-period window lets a
//! slow acceleration leak into the component at f (a ramp of Δv over the period reads as
//! va ≈ Δv/π); while the string re-balances after the HOT starts, that leak made the whole
//! string look "vibrating". For a steady periodic motion the trend is zero and the value is
//! the plain lock-in.

use std::f64::consts::PI;

/// Phase tables of one excitation period sampled at the half steps `t = (k + ½)·dt`.
#[derive(Debug, Clone)]
pub struct LockIn {
    /// cos(ω·t_k).
    pub cos: Vec<f64>,
    /// sin(ω·t_k).
    pub sin: Vec<f64>,
    /// Σ t_k·cos(ω·t_k) and Σ t_k·sin(ω·t_k) over the period (t in periods), for detrending.
    ramp: (f64, f64),
}

impl LockIn {
    /// Tables for `steps_per_period` samples per period of `frequency_hz` at step `dt_s`.
    pub fn new(frequency_hz: f64, dt_s: f64, steps_per_period: usize) -> LockIn {
        let omega = 2.0 * PI * frequency_hz;
        let phase = |k: usize| omega * (k as f64 + 0.5) * dt_s;
        let n = steps_per_period as f64;
        let ramp = (0..steps_per_period).fold((0.0, 0.0), |(c, s), k| {
            let t = (k as f64 + 0.5) / n;
            (c + t * phase(k).cos(), s + t * phase(k).sin())
        });
        LockIn {
            cos: (0..steps_per_period).map(|k| phase(k).cos()).collect(),
            sin: (0..steps_per_period).map(|k| phase(k).sin()).collect(),
            ramp,
        }
    }

    /// Amplitude from the accumulated `Σ v·cos`, `Σ v·sin` over one whole period, with
    /// the linear trend `velocity_change` (end of period minus end of the previous one)
    /// removed.
    #[inline]
    pub fn amplitude(&self, sum_cos: f64, sum_sin: f64, velocity_change: f64) -> f64 {
        let re = sum_cos - velocity_change * self.ramp.0;
        let im = sum_sin - velocity_change * self.ramp.1;
        2.0 / self.cos.len() as f64 * (re * re + im * im).sqrt()
    }

    /// Amplitude of one period of samples `v[k]` taken at the half steps, `previous` being
    /// the sample just before the period (for tests and single signals; the solver
    /// accumulates the same sums node by node).
    pub fn amplitude_of(&self, previous: f64, samples: &[f64]) -> f64 {
        let (re, im) = samples
            .iter()
            .zip(self.cos.iter().zip(&self.sin))
            .fold((0.0, 0.0), |(re, im), (v, (c, s))| (re + v * c, im + v * s));
        self.amplitude(re, im, samples.last().map_or(0.0, |last| last - previous))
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
        let signal = |t: f64| {
            3.3e-3 + 0.02 * (2.0 * PI * f * t + 0.7).cos() + 0.05 * (2.0 * PI * 3.0 * f * t).sin()
        };
        let samples: Vec<f64> = (0..steps).map(|k| signal((k as f64 + 0.5) * dt)).collect();
        assert!((lock.amplitude_of(signal(-0.5 * dt), &samples) - 0.02).abs() < 1e-12);
    }

    #[test]
    fn a_slow_acceleration_does_not_read_as_vibration() {
        let (f, steps) = (15.0, 97);
        let dt = 1.0 / (f * steps as f64);
        let lock = LockIn::new(f, dt, steps);
        // The velocity ramps by 10 mm/s over the period on top of a 2 mm/s vibration.
        let signal = |t: f64| 3.3e-3 + 0.01 * t * f + 0.002 * (2.0 * PI * f * t).sin();
        let samples: Vec<f64> = (0..steps).map(|k| signal((k as f64 + 0.5) * dt)).collect();
        assert!((lock.amplitude_of(signal(-0.5 * dt), &samples) - 0.002).abs() < 1e-9);
    }
}
