//! The starter scenario `hotadvisor init` writes: a commented template of a small horizontal
//! well, its defaults filled in by the one scenario writer ([`super::writer`]) from
//! [`super::defaults`], so a first run needs no hand-written TOML.

use super::writer::WriteError;

/// The starter scenario as a template (TOML): a value `"{default}"` is its key's default and a
/// comment's `{…}` token a default or range of [`super::defaults`], filled in
/// by [`starter_scenario`] through the one scenario writer.
pub const STARTER_TEMPLATE: &str = r#"# hotadvisor scenario: a starter file written by `hotadvisor init`. Edit it for your well.
#
# Every physical value is either a bare number in the file's unit system (`units` below) or a
# string with a unit, e.g. "12 m/h", "80 kN", "8.5 in", "1300 ft", "10.2 ppg", "26 L/s".
# Keys marked [optional] may be deleted; their default is then used.
# Try it:   hotadvisor static scenario.toml
#           hotadvisor simulate scenario.toml --duration 30

# Scenario name: names the report folder reports/<name>/ (letters, digits, - _ .)
# [optional; default: the file name without .toml].
name = "starter-well"
# Free text shown in reports [optional; default: empty].
description = "Starter horizontal well: 8 1/2 in hole, 5 in drill pipe, HOT 20 kN at 16 Hz"
# Unit system for bare numbers [optional; default "si"]:
#   "si":       m, m (diameters), kg/m, kg/m³, N, m/s, m³/s, N/m, Pa, Hz, s
#   "oilfield": ft, in (diameters), lb/ft, ppg, lbf, ft/h, gpm, lbf/in, psi, Hz, s
# Strings with a unit ("8.5 in") are read the same in both systems.
units = "si"

[survey]
# The trajectory: either inline stations or `csv = "survey.csv"` (a path relative to this
# file, with columns md, inc, azi; MD in the file's length unit, angles in degrees).
# Stations: [measured depth (m; ft with units = "oilfield"), inclination (deg), azimuth (deg)].
# MD must increase strictly; inclination 0–180°. The survey must reach the bit.
# Here: vertical to 300 m, build 10°/100 m to 90° at 1200 m, then horizontal to 2200 m.
stations = [
    [0.0, 0.0, 0.0],
    [300.0, 0.0, 0.0],
    [400.0, 10.0, 45.0],
    [500.0, 20.0, 45.0],
    [600.0, 30.0, 45.0],
    [700.0, 40.0, 45.0],
    [800.0, 50.0, 45.0],
    [900.0, 60.0, 45.0],
    [1000.0, 70.0, 45.0],
    [1100.0, 80.0, 45.0],
    [1200.0, 90.0, 45.0],
    [1500.0, 90.0, 45.0],
    [2000.0, 90.0, 45.0],
    [2200.0, 90.0, 45.0],
]
# Azimuth of the vertical-section plane of the well-path chart (deg)
# [optional; default: the azimuth of the deepest point].
# vertical_section_azimuth_deg = 45.0

[wellbore]
# Hole diameter below the deepest casing shoe (m; in with units = "oilfield"). Required.
open_hole_diameter = "8.5 in"
# Coulomb friction factors (dimensionless) used by the `coulomb` scheme and the static drag
# [optional; default: friction.coulomb_mu].
friction_factor_cased = 0.20
friction_factor_open_hole = 0.30

# One [[wellbore.casing]] table per casing string [optional; default: open hole throughout].
[[wellbore.casing]]
name = "9 5/8 in"          # label [optional; default "casing 1"]
top_md = 0.0               # top of the casing (m MD) [optional; default 0]
shoe_md = 1000.0           # shoe depth (m MD). Required.
id = "8.681 in"            # inner diameter (m; in with units = "oilfield"). Required.

# The string, one [[string]] table per section, listed FROM THE BIT UPWARD.
# Keys of a section:
#   kind            bit, motor, mwd, nmhwdp, hwdp, dp, dc, hot, jar, stabilizer, other. Required.
#   name            label [optional; default: the kind]
#   length          section length (m; ft), or "rest" for the top section only: it then
#                   reaches the surface from operation.bit_md. Required.
#   od, id          outer / inner diameter (m; in); id [optional; default 0 = solid]; id < od.
#   linear_mass     mass per length incl. tool joints (kg/m; lb/ft)
#                   [optional; default: steel_density × cross-section area]
#   youngs_modulus  (Pa; psi) [optional; default 206 GPa, i.e. "206 GPa"]
#   steel_density   (kg/m³; ppg) [optional; default 7850 kg/m³]
#   joint_length    pipe joint length for placement snapping (m; ft)
#                   [optional; default 9.144 m for dp and hwdp, none otherwise]
#   tool_joint_od   tool-joint OD: torque's contact radius is half of it (m; in)
#                   [optional; default the od]
# Exactly one section must have kind = "hot": the hydraulic oscillator (its length and mass).
[[string]]
name = "bit"
kind = "bit"
length = 0.3
od = "8.5 in"
id = "2 in"
linear_mass = 150

[[string]]
name = "motor"
kind = "motor"
length = 8.0
od = "6.75 in"
id = "2 in"
linear_mass = 150

[[string]]
name = "MWD"
kind = "mwd"
length = 10.0
od = "6.75 in"
id = "3 in"
linear_mass = 130

[[string]]
name = "HWDP"
kind = "hwdp"
length = 55.0
od = "5 in"
id = "3 in"
linear_mass = "49.3 lb/ft"

[[string]]
name = "DP below HOT"
kind = "dp"
length = 150.0
od = "5 in"
id = "4.276 in"
linear_mass = "21.9 lb/ft"

[[string]]
name = "HOT"
kind = "hot"
length = 4.0
od = "6.75 in"
id = "2.25 in"
linear_mass = 120

[[string]]
name = "DP to surface"
kind = "dp"
length = "rest"            # fills up to the surface: bit_md minus the sections below
od = "5 in"
id = "4.276 in"
linear_mass = "21.9 lb/ft"
youngs_modulus = "206 GPa" # the default, shown for the form
steel_density = 7850       # kg/m³, the default

[fluid]
# Mud density, inside and outside the pipe (kg/m³; ppg). Required; below the steel density.
mud_density = "10 ppg"     # = 1198 kg/m³

[operation]
# Bit depth (m MD; ft). Required when the top section is "rest"; otherwise it must equal the
# sum of the section lengths [optional then].
bit_md = 2000.0
# Weight on bit set point (N; lbf). Required.
wob = "40 kN"
# Rate of penetration while sliding = the sliding velocity (m/s; ft/h). Required.
# A bare SI number is in m/s: write "12 m/h" rather than 12.
rop = "12 m/h"
# Planned flow rate (m³/s; gpm) [optional; ties the HOT to optimize.tool_curve].
flow_rate = "26 L/s"
# Travelling-block weight added to hook loads (N; lbf) [optional; default 0].
block_weight = "0 kN"
# Bit torque rotating on bottom, a bare number in N·m, {range operation.bit_torque_n_m}
# [optional; default {default operation.bit_torque_n_m}].
# bit_torque_n_m = {value operation.bit_torque_n_m}

[hot]
# Excitation force amplitude Fa (N; lbf). Required.
amplitude = "20 kN"
# Excitation frequency f (Hz in both systems; "900 rpm" also accepted). Required, {range hot.frequency}.
frequency = 16
# Distance from the bit to the HOT's lower end (m; ft), between 0 and the string length
# without the tool [optional; default: where the [[string]] list puts the hot section].
placement = 223.3
# Equivalent spring stiffness κ of the tool (N/m; lbf/in) [optional; default {default hot.stiffness}].
stiffness = "{default}"
# How the force enters the string: "external" (on the tool's upper node) or "pair" (equal
# and opposite on both ends) [optional; default "external"].
excitation = "external"

[friction]
# Friction scheme: coulomb, dr, dahl, dr+dahl, dr+empirical [optional; default "dr+dahl"].
scheme = "dr+dahl"
# Coulomb friction coefficient (dimensionless, {range friction.coulomb_mu})
# [optional; default {default friction.coulomb_mu}].
coulomb_mu = "{default}"
# Rotating friction factor for torque and the rotating hook loads (dimensionless, 0–2)
# [optional; default the sliding μ of each interval].
# rotating_friction_factor = 0.25

# Dieterich–Ruina rate-and-state law (dimensionless except the velocities, in mm/s)
# [optional table; defaults: the paper's lab fit, shown here].
[friction.dr]
mu_star = "{default}"
v_star_mm_s = "{default}"
a = "{default}"
b = "{default}"
c = "{default}"
eps_mm_s = "{default}"

# Dahl pre-sliding [optional table].
[friction.dahl]
delta0_mm = "{default}"            # pre-sliding distance δ0 (mm) [default {default friction.dahl.delta0_mm}]
# mu0 = 0.3                # μ0 [default: the sliding coefficient μs]

# Empirical velocity law (scheme dr+empirical) [optional table].
[friction.empirical]
reading = "as-printed"     # "as-printed" or "scaled" [default "as-printed"]

[dynamics]
# Target element length h (m; ft) [optional; default {default dynamics.element_length}]; {range dynamics.element_length}.
element_length = "{default}"
# Time step: "auto" (Courant factor × stability bound) or a value in s [default "auto"].
dt = "auto"
# Courant factor for dt = "auto" ({range dynamics.courant}) [default {default dynamics.courant}].
courant = "{default}"
# Full-run simulated time (s), {range dynamics.duration} [default {default dynamics.duration}].
duration = "{default}"
# Averaging window at the end of the full run (s) [default 20 s]. Or give `settle` (s)
# instead: averaging = duration − settle.
averaging = 20
# Mass-proportional damping α (1/s) [default {default dynamics.damping_alpha}].
damping_alpha = "{default}"
# Bit boundary: "rock" (spring-dashpot, WOB fluctuates) or "force" (constant WOB)
# [default "rock"].
bit = "rock"
# Bit–rock spring kb (N/m; lbf/in) [default {default dynamics.bit_stiffness}] and dashpot cb (N·s/m)
# [default {default dynamics.bit_damping}].
bit_stiffness = "{default}"
bit_damping = "{default}"

# Run length inside the optimizer and sweeps [optional table; default: per scheme].
# [dynamics.reduced]
# settle = "8 s"
# averaging = "4 s"

[optimize]
# Search box of `hotadvisor optimize` and defaults of sweeps: [min, max] each.
amplitude = "{default}"   # N; lbf [default {amplitude}]
frequency = "{default}"             # Hz [default {frequency}]
placement = "{default}"           # m from the bit; ft [default {placement}]
# Placement snapping: "element" or "joint" (pipe joints) [default "element"].
snap = "element"
# WOB fluctuation ratio limit (dimensionless, {range optimize.wob_fluctuation_limit})
# [default {default optimize.wob_fluctuation_limit}].
wob_fluctuation_limit = "{default}"
# Relative margin kept from axial resonances (dimensionless, {range optimize.resonance_margin})
# [default {default optimize.resonance_margin}].
resonance_margin = "{default}"
# Random seed of the search [default {seed}].
seed = "{default}"
# Number of recommendations to report [default {top}].
top = "{default}"

# The section plan of `hotadvisor plan` (MODEL.md Section 13): one HOT placement for the bit
# moving from from_md to to_md. Uncomment to set; the flags of `plan` override these.
# [plan]
# from_md = 1000          # first bit depth [default the deepest casing shoe, else 1000 m above the bit]
# to_md = 2000            # last bit depth [default operation.bit_md]
# depths = 10             # bit depths, both ends included [default 10]; or step = "100 m"
# h_min = "100 kN"        # lowest hook load to slide with [default block weight + 10 % of the buoyed string]
# friction_factors = [0.1, 0.2, 0.3, 0.4, 0.5]   # roadmap lines, open hole (cased factor held)
# objective = "worst"     # "worst" or "mean" DR over the depths
"#;

/// The starter scenario, as written by `hotadvisor init`, with every default and range taken
/// from the one table the file checks read.
pub fn starter_scenario() -> Result<String, WriteError> {
    super::writer::expand_defaults(STARTER_TEMPLATE)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::defaults::key_default;
    use crate::scenario::Scenario;

    /// Every token is filled in, and the file loads to the defaults of the one table.
    #[test]
    fn starter_scenario_states_the_defaults_the_checks_use() {
        let text = starter_scenario().unwrap();
        for token in ["{value ", "{default", "{range ", "{amplitude}", "{top}"] {
            assert!(
                !text.contains(token),
                "unfilled {token} in the starter file"
            );
        }
        let s = Scenario::from_text(&text, std::path::Path::new("starter.toml")).unwrap();
        let d = |key| key_default(key).unwrap();
        assert_eq!(s.dynamics.element_length_m, d("dynamics.element_length"));
        assert_eq!(s.dynamics.courant, d("dynamics.courant"));
        assert_eq!(s.dynamics.duration_s, d("dynamics.duration"));
        assert_eq!(s.dynamics.damping_alpha_per_s, d("dynamics.damping_alpha"));
        assert_eq!(
            s.dynamics.bit_stiffness_n_per_m,
            d("dynamics.bit_stiffness")
        );
        assert_eq!(s.hot.stiffness_n_per_m, d("hot.stiffness"));
        assert_eq!(s.friction.coulomb_mu, d("friction.coulomb_mu"));
        assert_eq!(
            s.friction.dahl.presliding_distance_m,
            d("friction.dahl.delta0_mm") * 1e-3
        );
        assert_eq!(
            s.optimize.wob_fluctuation_limit,
            d("optimize.wob_fluctuation_limit")
        );
        assert_eq!(s.optimize.resonance_margin, d("optimize.resonance_margin"));
        assert!(text.contains("[default 0.9]") && text.contains("within 0.05 to 100 m"));
    }

    /// A file that leaves the keys out gets the same defaults (the table is the one the
    /// checks read, not a copy).
    #[test]
    fn left_out_keys_take_the_table_defaults() {
        let text = starter_scenario()
            .unwrap()
            .lines()
            .filter(|l| !l.starts_with("courant") && !l.starts_with("element_length"))
            .collect::<Vec<_>>()
            .join("\n");
        let s = Scenario::from_text(&text, std::path::Path::new("starter.toml")).unwrap();
        assert_eq!(s.dynamics.courant, key_default("dynamics.courant").unwrap());
        assert_eq!(
            s.dynamics.element_length_m,
            key_default("dynamics.element_length").unwrap()
        );
    }
}
