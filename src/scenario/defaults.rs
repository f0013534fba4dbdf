//! The defaults and accepted ranges of the scenario's numeric keys, each defined once: the
//! file check (`scenario/checks/`) reads them, `hotadvisor init` writes them into its starter
//! file (through [`expand_defaults`] and the one writer, [`super::writer`]), the WITSML
//! importer writes its assumed values from here, and the flags that override a key use the
//! same [`ValueLimit`] for their check and `--help`. Limits shared with flags and sweep files
//! that are not scenario keys live in [`crate::limits`].

use crate::limits::{ValueLimit, DAHL_DELTA0_MM, DURATION_S, ELEMENT_LENGTH_M, FREQUENCY_HZ};

/// A dimensionless factor in `0..=max` with a default.
const fn factor(what: &'static str, max: f64, default: f64) -> ValueLimit {
    ValueLimit {
        what,
        unit: "",
        min: 0.0,
        above_min: false,
        max,
        default: Some(default),
        why: "",
    }
}

/// `friction.coulomb_mu`: the Coulomb coefficient of the `coulomb` scheme and the static drag
/// (MODEL.md Section 4); also the default of both wellbore friction factors.
pub const COULOMB_MU: ValueLimit = factor("the Coulomb friction coefficient", 2.0, 0.25);

/// `wellbore.friction_factor_cased`, `…_open_hole`, `friction.rotating_friction_factor` and
/// `static --friction-factors`: friction factors; default [`COULOMB_MU`]'s (or the sliding μ).
pub const FRICTION_FACTOR: ValueLimit = ValueLimit {
    default: None,
    ..factor("a friction factor", 2.0, 0.0)
};

/// `dynamics.courant`: the Courant factor of `dt = "auto"` (MODEL.md Section 7).
pub const COURANT: ValueLimit = ValueLimit {
    min: 1e-3,
    ..factor("the Courant factor", 1.0, 0.9)
};

/// `dynamics.damping_alpha`: mass-proportional damping α (1/s), MODEL.md Section 7.
pub const DAMPING_ALPHA_PER_S: ValueLimit = ValueLimit {
    unit: "1/s",
    ..factor("the damping α", 1e3, 0.5)
};

/// `dynamics.bit_stiffness`: the bit–rock spring kb (N/m), MODEL.md Section 5.
pub const BIT_STIFFNESS_N_PER_M: ValueLimit = ValueLimit {
    what: "the bit–rock stiffness",
    unit: "N/m",
    min: 0.0,
    above_min: true,
    max: 1e12,
    default: Some(5e7),
    why: "",
};

/// `dynamics.bit_damping`: the bit–rock dashpot cb (N·s/m).
pub const BIT_DAMPING_N_S_PER_M: ValueLimit = ValueLimit {
    unit: "N·s/m",
    ..factor("the bit–rock damping", 1e12, 0.0)
};

/// `hot.stiffness`: the HOT's equivalent spring κ (N/m), MODEL.md Section 5.
pub const HOT_STIFFNESS_N_PER_M: ValueLimit = ValueLimit {
    what: "the HOT spring stiffness",
    default: Some(2e6),
    ..BIT_STIFFNESS_N_PER_M
};

/// `operation.bit_torque_n_m`: bit torque rotating on bottom (N·m), MODEL.md Section 4.1.
pub const BIT_TORQUE_N_M: ValueLimit = ValueLimit {
    unit: "N·m",
    ..factor("the bit torque", 1e6, 0.0)
};

/// `optimize.wob_fluctuation_limit`: the WOB fluctuation ratio limit (MODEL.md Section 10).
pub const WOB_FLUCTUATION_LIMIT: ValueLimit = ValueLimit {
    min: 1e-6,
    ..factor("the WOB fluctuation limit", 10.0, 0.15)
};

/// `optimize.resonance_margin`: relative margin kept from axial resonances (Section 10).
pub const RESONANCE_MARGIN: ValueLimit = factor("the resonance margin", 1.0, 0.05);

/// `optimize.resonance_coupling`: the coupling threshold of the resonance rule (default: the
/// modal module's).
pub const RESONANCE_COUPLING: ValueLimit = ValueLimit {
    default: None,
    ..factor("the resonance coupling threshold", 1.0, 0.0)
};

/// `optimize.amplitude`: the search box's force amplitudes (N).
pub const AMPLITUDE_RANGE_N: (f64, f64) = (10e3, 40e3);
/// `optimize.frequency`: the search box's frequencies (Hz).
pub const FREQUENCY_RANGE_HZ: (f64, f64) = (10.0, 25.0);
/// `optimize.placement`: the search box's placements, distance from the bit (m); the top is
/// cut at the string's length.
pub const PLACEMENT_RANGE_M: (f64, f64) = (100.0, 800.0);
/// `optimize.seed`: the search's random seed.
pub const SEED: u64 = 1;
/// `optimize.top` and `optimize.uncertainty.recommendations`: recommendations reported and
/// re-evaluated.
pub const DEFAULT_RECOMMENDATIONS: usize = 5;

/// `wellbore.friction_factor_cased` and `…_open_hole` of an imported scenario, before any
/// calibration: [`COULOMB_MU`]'s default, so an imported well drags as a starter scenario's
/// `coulomb` scheme does until `calibrate` fits its own factors.
pub const IMPORTED_FRICTION_FACTOR: ValueLimit = ValueLimit {
    default: COULOMB_MU.default,
    ..FRICTION_FACTOR
};

/// `hot.frequency` of an imported scenario's placeholder HOT (Hz): its amplitude is 0
/// ([`PLACEHOLDER_HOT_AMPLITUDE_N`]), so the value changes no result; 16 Hz is the starter
/// file's, a mid-range hydraulic oscillator (5–30 Hz), so a user who gives the HOT an
/// amplitude starts from a plausible tool.
pub const PLACEHOLDER_HOT_FREQUENCY_HZ: ValueLimit = ValueLimit {
    default: Some(16.0),
    ..FREQUENCY_HZ
};

/// `hot.amplitude` of an imported scenario's placeholder HOT (N): none, as the imported
/// string has no HOT (a static hook load is the same with or without it).
pub const PLACEHOLDER_HOT_AMPLITUDE_N: f64 = 0.0;

/// The length of an imported scenario's placeholder `hot` section (m): the scenario needs one
/// `hot` section; a metre changes a hook load by the mass of a metre of the bottom component's
/// size, which it is given.
pub const PLACEHOLDER_HOT_LENGTH_M: f64 = 1.0;

/// `operation.wob` of an imported scenario (N): none, the trips an import is calibrated on
/// are made off bottom.
pub const IMPORTED_WOB_N: f64 = 0.0;

/// `operation.rop` of an imported scenario (m/h, written with its unit): a slow slide for the
/// dynamic commands until the user gives the planned ROP; hook loads of trips do not use it.
pub const IMPORTED_ROP_M_PER_H: f64 = 1.0;

/// `operation.block_weight` of an imported scenario when neither the flag nor a time log gives
/// one (N): none, as for a scenario without the key.
pub const IMPORTED_BLOCK_WEIGHT_N: f64 = 0.0;

/// The default of `limit`, for a `const` item (a limit without a default fails the build
/// there): `const MU: f64 = default_of(COULOMB_MU);`.
pub const fn default_of(limit: ValueLimit) -> f64 {
    match limit.default {
        Some(d) => d,
        None => panic!("default_of: the limit has no default"),
    }
}

/// `fluid.mud_density` of an imported scenario when neither the flag nor a log gives one
/// (kg/m³): seawater, the lightest mud an offshore well is drilled with.
pub const SEAWATER_DENSITY_KG_PER_M3: f64 = 1025.0;

/// The keys whose [`ValueLimit`] `init` writes, by their scenario key.
const KEYS: [(&str, ValueLimit); 13] = [
    ("friction.coulomb_mu", COULOMB_MU),
    ("hot.frequency", FREQUENCY_HZ),
    ("friction.dahl.delta0_mm", DAHL_DELTA0_MM),
    ("dynamics.element_length", ELEMENT_LENGTH_M),
    ("dynamics.courant", COURANT),
    ("dynamics.duration", DURATION_S),
    ("dynamics.damping_alpha", DAMPING_ALPHA_PER_S),
    ("dynamics.bit_stiffness", BIT_STIFFNESS_N_PER_M),
    ("dynamics.bit_damping", BIT_DAMPING_N_S_PER_M),
    ("operation.bit_torque_n_m", BIT_TORQUE_N_M),
    ("optimize.wob_fluctuation_limit", WOB_FLUCTUATION_LIMIT),
    ("optimize.resonance_margin", RESONANCE_MARGIN),
    ("hot.stiffness", HOT_STIFFNESS_N_PER_M),
];

/// The [`ValueLimit`] of a scenario key with a default (`dynamics.courant`), if it has one.
pub fn key_limit(key: &str) -> Option<ValueLimit> {
    KEYS.iter().find(|(k, _)| *k == key).map(|(_, l)| *l)
}

/// The default of a scenario key in SI; `None` for a key without one.
pub fn key_default(key: &str) -> Option<f64> {
    key_limit(key).and_then(|l| l.default)
}

/// The TOML text of a scenario key's default, for a template value
/// [`super::writer::DEFAULT_MARKER`]: a [`key_limit`]'s default as a bare SI number, the
/// search's seed and number of recommendations, and its box (`["10 kN", "40 kN"]`,
/// `[10, 25]` Hz, `[100, 800]` m); `None` for a key without a default.
pub fn key_default_text(key: &str) -> Option<String> {
    use crate::units::compact_number as n;
    let pair = |(lo, hi): (f64, f64)| format!("[{}, {}]", n(lo), n(hi));
    match key {
        "optimize.seed" => Some(SEED.to_string()),
        "optimize.top" => Some(DEFAULT_RECOMMENDATIONS.to_string()),
        "optimize.amplitude" => {
            let (lo, hi) = AMPLITUDE_RANGE_N;
            Some(format!("[\"{} kN\", \"{} kN\"]", n(lo / 1e3), n(hi / 1e3)))
        }
        "optimize.frequency" => Some(pair(FREQUENCY_RANGE_HZ)),
        "optimize.placement" => Some(pair(PLACEMENT_RANGE_M)),
        _ => match key.strip_prefix("friction.dr.") {
            Some(parameter) => dr_default(parameter).map(n),
            None => key_default(key).map(n),
        },
    }
}

/// A `[friction.dr]` parameter's default: the paper's lab fit
/// ([`crate::friction::DieterichRuina::PAPER`], MODEL.md Section 6).
fn dr_default(parameter: &str) -> Option<f64> {
    let p = crate::friction::DieterichRuina::PAPER;
    Some(match parameter {
        "mu_star" => p.mu_star,
        "v_star_mm_s" => p.v_star_mm_s,
        "a" => p.a,
        "b" => p.b,
        "c" => p.c,
        "eps_mm_s" => p.eps_mm_s,
        _ => return None,
    })
}

/// A comment's `text` with every `{value KEY}` replaced by the key's default as a bare SI
/// number, `{default KEY}` by the default with its unit and `{range KEY}` by the accepted
/// values (`within 0.001 to 1`); the other search-box defaults as `{amplitude}`,
/// `{frequency}`, `{placement}`, `{seed}`, `{top}`. An unknown token is left as written (a
/// test checks that the starter file has none).
pub(crate) fn expand_tokens(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after
            .find('}')
            .and_then(|close| Some((close, token(&after[..close])?)))
        {
            Some((close, value)) => {
                out.push_str(&value);
                rest = &after[close + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The text of one `{…}` token, `None` if it is not one.
fn token(inside: &str) -> Option<String> {
    use crate::units::compact_number as n;
    let range = |(lo, hi): (f64, f64), scale: f64, unit: &str| {
        format!("{}–{} {unit}", n(lo / scale), n(hi / scale))
    };
    match inside {
        "amplitude" => return Some(range(AMPLITUDE_RANGE_N, 1e3, "kN")),
        "frequency" => return Some(range(FREQUENCY_RANGE_HZ, 1.0, "Hz")),
        "placement" => return Some(range(PLACEMENT_RANGE_M, 1.0, "m")),
        "seed" => return Some(SEED.to_string()),
        "top" => return Some(DEFAULT_RECOMMENDATIONS.to_string()),
        _ => {}
    }
    let (what, key) = inside.split_once(' ')?;
    let limit = key_limit(key)?;
    match what {
        "value" => limit.default.map(n),
        "default" => Some(limit.default_text()),
        "range" => Some(limit.range_text()),
        _ => None,
    }
}

/// The default of `plan.h_min` (N), the lowest hook load a slide may reach (MODEL.md
/// Section 13): the block weight `block_weight_n` plus 10 % of the string's buoyed weight
/// `buoyed_weight_n` at the section's deepest bit depth (the plan, the monitor's plan update)
/// or at the reading's depth (the monitor's slide alarm).
pub fn h_min_default_n(block_weight_n: f64, buoyed_weight_n: f64) -> f64 {
    block_weight_n + 0.1 * buoyed_weight_n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_expand_and_other_braces_stay() {
        assert_eq!(
            expand_tokens("courant = {value dynamics.courant} # {range dynamics.courant} [default {default dynamics.courant}]"),
            "courant = 0.9 # within 0.001 to 1 [default 0.9]"
        );
        assert_eq!(expand_tokens("{default dynamics.element_length}"), "5 m");
        assert_eq!(
            expand_tokens("a = {x = 1} {value nope}"),
            "a = {x = 1} {value nope}"
        );
        assert_eq!(expand_tokens("{amplitude} {top}"), "10–40 kN 5");
        assert_eq!(key_default("hot.stiffness"), Some(2e6));
        assert_eq!(
            key_default_text("optimize.placement").as_deref(),
            Some("[100, 800]")
        );
    }
}
