//! The words of the optimize and plan pages for what the jobs give as data: the binding
//! constraint, how `H_min` was set, which bit model gives the hook load with the HOT, and the
//! sensitivity's variables. The JSON carries these sentences under the keys it has always had.

use crate::dynamics::BitMode;
use crate::optimize::{Constraint, SensitivityVariable, Unknown};
use crate::plan::HMinBasis;
use crate::units::UnitSystem;

/// The binding constraint in full, e.g. `resonance margin 7.3 % of the required 5 %`
/// (empty when there is none).
pub fn binding_constraint(binding: Option<&Constraint>) -> String {
    match binding {
        None => String::new(),
        Some(Constraint::WobFluctuation { ratio, limit }) => {
            format!("WOB fluctuation {ratio:.3} of the limit {limit}")
        }
        Some(Constraint::Resonance {
            margin, required, ..
        }) => format!(
            "resonance margin {:.1} % of the required {:.0} %",
            100.0 * margin,
            100.0 * required
        ),
    }
}

/// The binding constraint in a few words for tables, e.g. `resonance 7.3 %`.
pub fn binding_short(binding: Option<&Constraint>) -> String {
    match binding {
        None => String::new(),
        Some(Constraint::WobFluctuation { ratio, .. }) => format!("WOB fluct. {ratio:.3}"),
        Some(Constraint::Resonance { margin, .. }) => {
            format!("resonance {:.1} %", 100.0 * margin)
        }
    }
}

/// How `H_min` was set, in words, with its forces and depth in `units` alone (the JSON's
/// in SI), a block weight of 0 said in words.
pub fn h_min_basis_in(basis: &HMinBasis, units: UnitSystem) -> String {
    use super::quantity::{one, Kind};
    match basis {
        HMinBasis::Given => "given".to_string(),
        HMinBasis::BlockWeightAndBuoyedWeight {
            block_weight_n,
            bit_md_m,
            buoyed_weight_n,
        } => {
            let buoyed = format!(
                "10 % of the string's buoyed weight at {} MD ({})",
                one(*bit_md_m, Kind::Depth, units),
                one(*buoyed_weight_n, Kind::Force, units)
            );
            match *block_weight_n > 0.0 {
                true => format!(
                    "block weight {} + {buoyed}",
                    one(*block_weight_n, Kind::Force, units)
                ),
                false => format!("{buoyed}; the scenario gives no block weight"),
            }
        }
    }
}

/// Which bit model gives the plan's hook load with the HOT, and why.
pub fn hook_load_basis(bit: BitMode) -> &'static str {
    match bit {
        BitMode::Rock => "rock bit: the run's mean hook load plus its WOB gain (the face advances at ROP, so the drag saved shows up as WOB; the driller picks it up to hold the planned WOB)",
        BitMode::Force => "force bit: the run's mean hook load at the planned WOB",
    }
}

/// The sensitivity table's variable and step in a drilling engineer's words and units.
pub fn sensitivity_step(variable: SensitivityVariable, step: f64) -> (String, String) {
    match variable {
        SensitivityVariable::Amplitude => ("amplitude".into(), format!("{:.1} kN", step / 1e3)),
        SensitivityVariable::Frequency => ("frequency".into(), format!("{step:.2} Hz")),
        SensitivityVariable::Placement => ("HOT distance from bit".into(), format!("{step:.1} m")),
    }
}

/// An unknown of MODEL.md 10.1 in a drilling engineer's words (the pages and the console;
/// the scenario key is [`Unknown::name`]).
pub fn unknown_words(unknown: Unknown) -> &'static str {
    match unknown {
        Unknown::FrictionFactorOpenHole => "open-hole friction factor",
        Unknown::FrictionFactorCased => "cased-hole friction factor",
        Unknown::PreslidingDistance => "Dahl pre-sliding distance δ0",
        Unknown::HotSpring => "tool spring stiffness κ",
        Unknown::Damping => "damping α",
        Unknown::Excitation => "how the tool's force enters the string",
        Unknown::EmpiricalReading => "velocity reading of the lab table",
        Unknown::TortuosityPhase => "where the doglegs fall (tortuosity phase)",
        Unknown::HotForceFactor => "the force the tool delivers (η × its set force)",
    }
}

/// Where an unknown's range is set: its scenario key in `[optimize.unknowns]`, or that it is
/// a choice the band always takes both ways of.
pub fn unknown_key(unknown: Unknown) -> String {
    match unknown {
        Unknown::Excitation | Unknown::EmpiricalReading | Unknown::TortuosityPhase => {
            "always varied".to_string()
        }
        u => format!("optimize.unknowns.{}", u.name()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_binding_constraint_in_words() {
        let wob = Constraint::WobFluctuation {
            ratio: 0.1234,
            limit: 0.15,
        };
        assert_eq!(
            binding_constraint(Some(&wob)),
            "WOB fluctuation 0.123 of the limit 0.15"
        );
        assert_eq!(binding_short(Some(&wob)), "WOB fluct. 0.123");
        let resonance = Constraint::Resonance {
            frequency_hz: 15.0,
            margin: 0.073,
            required: 0.05,
            mode_hz: Some(16.2),
            coupling: 0.2,
            violates: false,
        };
        assert_eq!(
            binding_constraint(Some(&resonance)),
            "resonance margin 7.3 % of the required 5 %"
        );
        assert_eq!(binding_short(Some(&resonance)), "resonance 7.3 %");
        assert_eq!(binding_constraint(None), "");
    }
}
