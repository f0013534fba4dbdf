//! Mud rheology: the API RP 13D (2006) power law, MODEL.md Section 14 "Mud".
//!
//! Fann readings are dial readings (degrees, numerically lbf/100ft²) at 600, 300, 100 and
//! 3 rpm. Pipe: `np = 3.32·log10(θ600/θ300)`, `Kp = 5.11·θ300/511^np` (dyne·sⁿ/cm²);
//! annulus: `na = 0.657·log10(θ100/θ3)`, `Ka = 5.11·θ100/170.2^na`; Pa·sⁿ is 0.1 of
//! dyne·sⁿ/cm².

/// A power-law fluid `τ = K·γ^n`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PowerLaw {
    /// Flow-behaviour index n (dimensionless, 0.1 < n ≤ 1 accepted).
    pub flow_behaviour_index: f64,
    /// Consistency index K (Pa·sⁿ).
    pub consistency_pa_sn: f64,
}

/// The mud's power law inside the string and in the annulus.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Rheology {
    /// For the pipe intervals (from θ600, θ300).
    pub pipe: PowerLaw,
    /// For the annulus intervals (from θ100, θ3; the pipe's law when only PV/YP are known).
    pub annulus: PowerLaw,
}

/// Fann viscometer dial readings (degrees, numerically lbf/100ft²).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FannReadings {
    /// θ600.
    pub theta600: f64,
    /// θ300.
    pub theta300: f64,
    /// θ100.
    pub theta100: f64,
    /// θ3.
    pub theta3: f64,
}

/// Why a rheology cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RheologyError {
    /// Readings not rising with the rotary speed.
    #[error(
        "Fann readings must rise with speed: θ{high_rpm} = {high} is below θ{low_rpm} = {low}"
    )]
    OutOfOrder {
        /// The higher speed (rpm) and its reading.
        high_rpm: u32,
        /// Reading at the higher speed.
        high: f64,
        /// The lower speed (rpm).
        low_rpm: u32,
        /// Reading at the lower speed.
        low: f64,
    },
    /// A reading or a Bingham parameter that is not a positive finite number.
    #[error("{what} must be a positive number, found {value}")]
    NotPositive {
        /// What it is (`θ3`, `the plastic viscosity`).
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A flow-behaviour index outside (0.1, 1].
    #[error("the {geometry} flow-behaviour index n = {n:.4} is outside (0.1, 1]: a power-law mud thins with shear (n ≤ 1) and the API RP 13D fits do not hold below 0.1")]
    IndexOutOfRange {
        /// `pipe` or `annulus`.
        geometry: &'static str,
        /// The index computed.
        n: f64,
    },
}

/// Dyne·sⁿ/cm² to Pa·sⁿ.
const DYNE_PER_CM2_PA: f64 = 0.1;

/// Pa per lbf/100ft² (the unit of a yield point; 0.4788 Pa).
pub const LBF_PER_100FT2_PA: f64 = 0.478_802_589_803_358;

/// A power law from the readings `high` and `low` with the API RP 13D index factor (3.32 or
/// 0.657), K from the reading `at` of shear rate `rate_s` (θ300 at 511 s⁻¹ in the pipe, θ100
/// at 170.2 s⁻¹ in the annulus).
fn fit(
    (high, low): (f64, f64),
    index_factor: f64,
    (at, rate_s): (f64, f64),
    geometry: &'static str,
) -> Result<PowerLaw, RheologyError> {
    let n = index_factor * (high / low).log10();
    if !(n > 0.1 && n <= 1.0) {
        return Err(RheologyError::IndexOutOfRange { geometry, n });
    }
    Ok(PowerLaw {
        flow_behaviour_index: n,
        consistency_pa_sn: DYNE_PER_CM2_PA * 5.11 * at / rate_s.powf(n),
    })
}

fn positive(what: &'static str, value: f64) -> Result<f64, RheologyError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RheologyError::NotPositive { what, value })
    }
}

fn rising(high_rpm: u32, high: f64, low_rpm: u32, low: f64) -> Result<(), RheologyError> {
    if high < low {
        Err(RheologyError::OutOfOrder {
            high_rpm,
            high,
            low_rpm,
            low,
        })
    } else {
        Ok(())
    }
}

impl Rheology {
    /// From Fann readings (MODEL.md Section 14): pipe from θ600/θ300, annulus from θ100/θ3.
    pub fn from_fann(r: &FannReadings) -> Result<Rheology, RheologyError> {
        positive("θ600", r.theta600)?;
        positive("θ300", r.theta300)?;
        positive("θ100", r.theta100)?;
        positive("θ3", r.theta3)?;
        rising(600, r.theta600, 300, r.theta300)?;
        rising(300, r.theta300, 100, r.theta100)?;
        rising(100, r.theta100, 3, r.theta3)?;
        let pipe = fit((r.theta600, r.theta300), 3.32, (r.theta300, 511.0), "pipe")?;
        let annulus = fit(
            (r.theta100, r.theta3),
            0.657,
            (r.theta100, 170.2),
            "annulus",
        )?;
        Ok(Rheology { pipe, annulus })
    }

    /// From Bingham plastic viscosity (Pa·s) and yield point (Pa): `θ600 = 2·PV + YP`,
    /// `θ300 = PV + YP` with PV in cP and YP in lbf/100ft², and the pipe's law in the annulus
    /// too (MODEL.md Section 14).
    pub fn from_bingham(
        plastic_viscosity_pa_s: f64,
        yield_point_pa: f64,
    ) -> Result<Rheology, RheologyError> {
        let pv_cp = positive("the plastic viscosity", plastic_viscosity_pa_s)? * 1e3;
        let yp = positive("the yield point", yield_point_pa)? / LBF_PER_100FT2_PA;
        let (theta600, theta300) = (2.0 * pv_cp + yp, pv_cp + yp);
        let pipe = fit((theta600, theta300), 3.32, (theta300, 511.0), "pipe")?;
        Ok(Rheology {
            pipe,
            annulus: pipe,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fann(theta600: f64, theta300: f64, theta100: f64, theta3: f64) -> FannReadings {
        FannReadings {
            theta600,
            theta300,
            theta100,
            theta3,
        }
    }

    /// API RP 13D worked numbers: θ600 = 56, θ300 = 36 gives np = 3.32·log10(56/36) = 0.6371
    /// and Kp = 5.11·36/511^0.6371 = 3.494 dyne·sⁿ/cm² (0.3494 Pa·sⁿ).
    #[test]
    fn pipe_and_annulus_laws_follow_the_api_formulas() {
        let r = Rheology::from_fann(&fann(56.0, 36.0, 25.0, 4.0)).unwrap();
        let np = 3.32 * (56.0f64 / 36.0).log10();
        assert!((r.pipe.flow_behaviour_index - np).abs() < 1e-12);
        assert!((np - 0.6371).abs() < 1e-4);
        assert!((r.pipe.consistency_pa_sn - 0.1 * 5.11 * 36.0 / 511f64.powf(np)).abs() < 1e-12);
        let na = 0.657 * (25.0f64 / 4.0).log10();
        assert!((r.annulus.flow_behaviour_index - na).abs() < 1e-12);
        assert!(
            (r.annulus.consistency_pa_sn - 0.1 * 5.11 * 25.0 / 170.2f64.powf(na)).abs() < 1e-12
        );
    }

    #[test]
    fn bingham_converts_to_dial_readings_and_uses_the_pipe_law_in_the_annulus() {
        // PV 20 cP, YP 16 lbf/100ft² → θ600 = 56, θ300 = 36.
        let r = Rheology::from_bingham(0.020, 16.0 * LBF_PER_100FT2_PA).unwrap();
        let np = 3.32 * (56.0f64 / 36.0).log10();
        assert!((r.pipe.flow_behaviour_index - np).abs() < 1e-12);
        assert_eq!(r.pipe, r.annulus);
    }

    #[test]
    fn readings_out_of_order_and_indices_out_of_range_are_refused() {
        assert!(matches!(
            Rheology::from_fann(&fann(30.0, 36.0, 25.0, 4.0)),
            Err(RheologyError::OutOfOrder {
                high_rpm: 600,
                low_rpm: 300,
                ..
            })
        ));
        assert!(matches!(
            Rheology::from_fann(&fann(56.0, 36.0, 3.0, 4.0)),
            Err(RheologyError::OutOfOrder {
                high_rpm: 100,
                low_rpm: 3,
                ..
            })
        ));
        // θ600 = 2.2·θ300: n = 1.14 > 1.
        assert!(matches!(
            Rheology::from_fann(&fann(79.2, 36.0, 25.0, 4.0)),
            Err(RheologyError::IndexOutOfRange {
                geometry: "pipe",
                ..
            })
        ));
        // θ100 ≈ θ3: n ≈ 0.
        assert!(matches!(
            Rheology::from_fann(&fann(56.0, 36.0, 4.1, 4.0)),
            Err(RheologyError::IndexOutOfRange {
                geometry: "annulus",
                ..
            })
        ));
    }
}
