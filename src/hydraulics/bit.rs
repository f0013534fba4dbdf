//! The bit's nozzles, MODEL.md Section 14 "Bit": `ΔPbit = ρ·Q²/(2·Cd²·At²)`, At the total
//! flow area from nozzle sizes in 32nds of an inch (`3x13, 2x12`) or given as TFA.

use std::f64::consts::PI;

/// One 32nd of an inch (m).
pub const THIRTY_SECOND_INCH_M: f64 = 0.0254 / 32.0;

/// The default discharge coefficient Cd (MODEL.md Section 14).
pub const DEFAULT_DISCHARGE_COEFFICIENT: f64 = 0.95;

/// The bit's nozzles.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bit {
    /// Total flow area At (m²).
    pub total_flow_area_m2: f64,
    /// Discharge coefficient Cd (dimensionless).
    pub discharge_coefficient: f64,
}

impl Bit {
    /// The pressure drop across the nozzles (Pa) at `flow_rate_m3_s` of density `density_kg_m3`.
    pub fn pressure_drop_pa(&self, density_kg_m3: f64, flow_rate_m3_s: f64) -> f64 {
        let (cd, at) = (self.discharge_coefficient, self.total_flow_area_m2);
        density_kg_m3 * flow_rate_m3_s * flow_rate_m3_s / (2.0 * cd * cd * at * at)
    }

    /// The mean jet velocity Q/At (m/s).
    pub fn nozzle_velocity_m_s(&self, flow_rate_m3_s: f64) -> f64 {
        flow_rate_m3_s / self.total_flow_area_m2
    }
}

/// Why a nozzle string cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("cannot read the nozzle `{item}` of `{text}`: expected sizes in 32nds of an inch, e.g. `3x13, 2x12` or `13, 13, 12` (count x size, each size 1 to 64)")]
pub struct NozzleError {
    /// The whole string.
    pub text: String,
    /// The part that did not parse.
    pub item: String,
}

/// The total flow area (m²) of a nozzle string such as `3x13, 2x12` (count × size in 32nds of
/// an inch; a bare size is one nozzle; `×` and `X` also separate).
pub fn parse_nozzles(text: &str) -> Result<f64, NozzleError> {
    let error = |item: &str| NozzleError {
        text: text.to_string(),
        item: item.trim().to_string(),
    };
    let mut area_m2 = 0.0;
    for item in text.split([',', ';']) {
        let normalised = item.replace(['×', 'X'], "x");
        let (count, size) = match normalised.split_once('x') {
            Some((count, size)) => (count.trim().parse::<u32>().map_err(|_| error(item))?, size),
            None => (1, normalised.as_str()),
        };
        let size: f64 = size.trim().parse().map_err(|_| error(item))?;
        if count == 0 || count > 20 || !(1.0..=64.0).contains(&size) {
            return Err(error(item));
        }
        let d = size * THIRTY_SECOND_INCH_M;
        area_m2 += f64::from(count) * PI / 4.0 * d * d;
    }
    Ok(area_m2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_thirteens_are_0_3889_square_inches() {
        let at = parse_nozzles("3x13").unwrap() / (0.0254 * 0.0254);
        assert!((at - 0.3889).abs() < 1e-4, "{at}");
        let mixed = parse_nozzles("3x13, 2x12").unwrap();
        let each = parse_nozzles("13,13, 13 ,12;12").unwrap();
        assert!((mixed - each).abs() < 1e-18);
    }

    #[test]
    fn strings_that_do_not_parse_are_refused() {
        for bad in [
            "", "3x", "x13", "3x13,", "thirteen", "0x13", "3x0", "3x13.5.1", "3x100",
        ] {
            assert!(parse_nozzles(bad).is_err(), "`{bad}`");
        }
    }
}
