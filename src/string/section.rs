//! One drillstring section (MODEL.md Section 2).

use std::f64::consts::PI;

/// What a section is; `Hot` marks the hydraulic oscillator tool.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SectionKind {
    /// Drill bit.
    Bit,
    /// Mud motor (bent housing).
    Motor,
    /// MWD / LWD tools.
    Mwd,
    /// Non-magnetic heavy-weight drill pipe.
    Nmhwdp,
    /// Heavy-weight drill pipe.
    Hwdp,
    /// Drill pipe.
    Dp,
    /// Drill collar.
    Dc,
    /// Hydraulic oscillator tool (agitator).
    Hot,
    /// Drilling jar.
    Jar,
    /// Stabilizer.
    Stabilizer,
    /// Anything else (subs, crossovers, rotary-steerable parts).
    Other,
}

impl SectionKind {
    /// Parse a kind as written in a scenario file (case-insensitive).
    pub fn parse(text: &str) -> Option<SectionKind> {
        use SectionKind::*;
        Some(match text.trim().to_ascii_lowercase().as_str() {
            "bit" => Bit,
            "motor" => Motor,
            "mwd" | "lwd" => Mwd,
            "nmhwdp" => Nmhwdp,
            "hwdp" => Hwdp,
            "dp" => Dp,
            "dc" => Dc,
            "hot" => Hot,
            "jar" => Jar,
            "stabilizer" => Stabilizer,
            "other" => Other,
            _ => return None,
        })
    }

    /// The accepted spellings, for error messages.
    pub const NAMES: &'static str =
        "bit, motor, mwd, nmhwdp, hwdp, dp, dc, hot, jar, stabilizer, other";
}

/// A drillstring section (SI units).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Section {
    /// Label shown in reports.
    pub name: String,
    /// Component kind.
    pub kind: SectionKind,
    /// Length (m).
    pub length_m: f64,
    /// Outer diameter (m).
    pub outer_diameter_m: f64,
    /// Inner diameter (m); 0 for a solid component.
    pub inner_diameter_m: f64,
    /// Linear mass including tool joints (kg/m).
    pub linear_mass_kg_per_m: f64,
    /// Young's modulus (Pa).
    pub youngs_modulus_pa: f64,
    /// Steel density (kg/m³), used for the buoyancy factor.
    pub steel_density_kg_per_m3: f64,
    /// Pipe joint length for placement snapping (m), if the section is jointed pipe.
    pub joint_length_m: Option<f64>,
    /// Tool-joint outer diameter (m), if given: the contact radius of torque is half of it
    /// (MODEL.md Section 4.1), else half the body OD.
    pub tool_joint_od_m: Option<f64>,
}

impl Section {
    /// Default Young's modulus of steel (Pa), MODEL.md Section 2.
    pub const DEFAULT_YOUNGS_MODULUS_PA: f64 = 206e9;
    /// Default steel density (kg/m³), MODEL.md Section 2.
    pub const DEFAULT_STEEL_DENSITY_KG_PER_M3: f64 = 7850.0;

    /// Steel cross-section area `π/4·(OD² − ID²)` (m²), MODEL.md Section 3.
    pub fn area_m2(&self) -> f64 {
        PI / 4.0 * (self.outer_diameter_m.powi(2) - self.inner_diameter_m.powi(2))
    }

    /// Contact radius of the wall contact for torque (m): half the tool-joint OD where one is
    /// given, else half the body OD (MODEL.md Section 4.1).
    pub fn contact_radius_m(&self) -> f64 {
        0.5 * self.tool_joint_od_m.unwrap_or(self.outer_diameter_m)
    }

    /// Axial rigidity E·A (N).
    pub fn axial_rigidity_n(&self) -> f64 {
        self.youngs_modulus_pa * self.area_m2()
    }

    /// Bending stiffness E·I (N·m²), `I = π/64·(OD⁴ − ID⁴)`.
    pub fn bending_stiffness_n_m2(&self) -> f64 {
        self.youngs_modulus_pa * PI / 64.0
            * (self.outer_diameter_m.powi(4) - self.inner_diameter_m.powi(4))
    }

    /// Buoyancy factor `1 − ρm/ρsteel` (MODEL.md Section 2).
    pub fn buoyancy_factor(&self, mud_density_kg_per_m3: f64) -> f64 {
        1.0 - mud_density_kg_per_m3 / self.steel_density_kg_per_m3
    }

    /// Buoyed weight per metre (N/m).
    pub fn buoyed_weight_n_per_m(&self, mud_density_kg_per_m3: f64) -> f64 {
        self.linear_mass_kg_per_m
            * super::GRAVITY_M_PER_S2
            * self.buoyancy_factor(mud_density_kg_per_m3)
    }

    /// Axial bar wave speed `sqrt(E·A/m_lin)` (m/s), with the section's actual linear mass.
    pub fn wave_speed_m_per_s(&self) -> f64 {
        (self.axial_rigidity_n() / self.linear_mass_kg_per_m).sqrt()
    }

    /// True when two sections are mechanically the same pipe (all properties but name and
    /// length equal), so joining them changes nothing but element boundaries.
    pub fn same_pipe_as(&self, other: &Section) -> bool {
        self.kind == other.kind
            && self.outer_diameter_m == other.outer_diameter_m
            && self.inner_diameter_m == other.inner_diameter_m
            && self.linear_mass_kg_per_m == other.linear_mass_kg_per_m
            && self.youngs_modulus_pa == other.youngs_modulus_pa
            && self.steel_density_kg_per_m3 == other.steel_density_kg_per_m3
            && self.joint_length_m == other.joint_length_m
            && self.tool_joint_od_m == other.tool_joint_od_m
    }
}
