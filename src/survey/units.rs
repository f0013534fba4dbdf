//! Length units and dogleg-severity conversions (MODEL.md Section 1: SI inside, oilfield
//! units accepted at the edges).

pub use crate::units::FOOT_M;

/// The unit of a measured-depth column in a survey file (MODEL.md Section 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LengthUnit {
    /// Metres.
    Metre,
    /// International feet (0.3048 m).
    Foot,
}

impl LengthUnit {
    /// Metres per one of this unit, m (1 or 0.3048; MODEL.md Section 1).
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Foot => FOOT_M,
        }
    }

    /// The unit's symbol in the unit catalogue: `m` or `ft`.
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Metre => "m",
            LengthUnit::Foot => "ft",
        }
    }

    /// The unit's name for messages: `metres` or `feet` (MODEL.md Section 1).
    pub fn name(self) -> &'static str {
        match self {
            LengthUnit::Metre => "metres",
            LengthUnit::Foot => "feet",
        }
    }
}

/// Dogleg severity in degrees per 30 m, from rad/m (MODEL.md Section 2).
pub fn deg_per_30m(rad_per_m: f64) -> f64 {
    rad_per_m.to_degrees() * 30.0
}

/// Dogleg severity in degrees per 100 ft, from rad/m (MODEL.md Section 2).
pub fn deg_per_100ft(rad_per_m: f64) -> f64 {
    rad_per_m.to_degrees() * 100.0 * FOOT_M
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dls_conversions() {
        // 1°/30 m = 1.016°/100 ft, because 100 ft = 30.48 m.
        let r = 1f64.to_radians() / 30.0;
        assert!((deg_per_30m(r) - 1.0).abs() < 1e-12);
        assert!((deg_per_100ft(r) - 1.016).abs() < 1e-12);
        assert_eq!(LengthUnit::Foot.metres(), 0.3048);
    }
}
