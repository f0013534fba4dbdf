//! The scenario file as written (TOML, serde): every table rejects unknown keys, and every
//! physical value is a [`Quantity`] (a bare number in the file's unit system, or a string with
//! a unit). `scenario/checks/` turns this into a validated, SI [`super::Scenario`].

mod hydraulics;
mod plan;
mod survey;

pub use hydraulics::{
    BitTable, DatumTable, HotToolTable, HydraulicLimitsTable, MotorTable, PumpTable,
};
pub use plan::PlanTable;
use serde::Deserialize;
pub use survey::{SurveyTable, TortuosityTable};

/// A physical value as written: `80000`, `80e3` or `"80 kN"`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Quantity {
    /// A bare number, read in the file's unit system.
    Number(f64),
    /// A number followed by a unit, e.g. `"12 m/h"`.
    Text(String),
}

/// A section length: a quantity, or `"rest"` for the top section, which then reaches the
/// surface from the bit depth given in `[operation]`.
pub type LengthOrRest = Quantity;

/// The whole scenario file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario name; default: the file stem. Names the report folder.
    pub name: Option<String>,
    /// Free text shown in reports.
    pub description: Option<String>,
    /// Unit system for bare numbers: `"si"` (default) or `"oilfield"`.
    #[serde(default)]
    pub units: crate::units::UnitSystem,
    /// Trajectory.
    pub survey: SurveyTable,
    /// Casing and open hole.
    pub wellbore: WellboreTable,
    /// String sections, from the bit upward (`[[string]]`).
    pub string: Vec<SectionTable>,
    /// Drilling fluid.
    pub fluid: FluidTable,
    /// Operating point.
    pub operation: OperationTable,
    /// HOT excitation and placement.
    pub hot: HotTable,
    /// Friction scheme and law parameters.
    #[serde(default)]
    pub friction: FrictionTable,
    /// Solver and run-length settings.
    #[serde(default)]
    pub dynamics: DynamicsTable,
    /// Optimizer search box and constraints.
    #[serde(default)]
    pub optimize: OptimizeTable,
    /// The section plan (MODEL.md Section 13): `[plan]`.
    #[serde(default)]
    pub plan: PlanTable,
    /// Buckling: `"check"` (default: limits and warnings only) or `"contact"` (also add the
    /// helical-buckling wall contact force to the normal force).
    pub buckling: Option<String>,
    /// The static model (MODEL.md Section 4.2): `[statics]`.
    #[serde(default)]
    pub statics: StaticsTable,
    /// Candidate BHAs to compare with this base case (`[[variant]]`, see [`VariantTable`]).
    #[serde(default)]
    pub variant: Vec<VariantTable>,
    /// The bit's nozzles (`[bit]`, MODEL.md Section 14).
    pub bit: Option<BitTable>,
    /// The motor's sheet (`[motor]`).
    pub motor: Option<MotorTable>,
    /// The MWD's pressure-drop datum (`[mwd]`).
    pub mwd: Option<DatumTable>,
    /// The surface equipment's pressure-drop datum (`[surface]`).
    pub surface: Option<DatumTable>,
    /// The HOT catalogue (`[[hot_tool]]`).
    #[serde(default)]
    pub hot_tool: Vec<HotToolTable>,
    /// Pump and line limits (`[pump]`).
    pub pump: Option<PumpTable>,
    /// Hole cleaning and the ECD limit (`[hydraulic_limits]`).
    pub hydraulic_limits: Option<HydraulicLimitsTable>,
}

/// `[statics]`: `model = "soft"` (default, MODEL.md Section 4) or `"stiff"` (Section 4.2).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StaticsTable {
    /// `"soft"` or `"stiff"`.
    pub model: Option<String>,
}

/// `[wellbore]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WellboreTable {
    /// Open-hole diameter below the deepest casing shoe.
    pub open_hole_diameter: Quantity,
    /// Coulomb friction factor inside casing (default: `friction.coulomb_mu`).
    pub friction_factor_cased: Option<f64>,
    /// Coulomb friction factor in open hole (default: `friction.coulomb_mu`).
    pub friction_factor_open_hole: Option<f64>,
    /// Casing strings (`[[wellbore.casing]]`).
    #[serde(default)]
    pub casing: Vec<CasingTable>,
}

/// `[[wellbore.casing]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CasingTable {
    /// Label, e.g. `"9 5/8 in"`.
    pub name: Option<String>,
    /// Top of the casing string (MD); default 0.
    pub top_md: Option<Quantity>,
    /// Shoe depth (MD).
    pub shoe_md: Quantity,
    /// Inner diameter.
    pub id: Quantity,
}

/// `[[string]]`: one section, listed from the bit upward (MODEL.md Section 2).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionTable {
    /// Label, e.g. `"HWDP"`.
    pub name: Option<String>,
    /// bit, motor, mwd, nmhwdp, hwdp, dp, dc, hot, jar, stabilizer, other.
    pub kind: String,
    /// Length, or `"rest"` (top section only) to reach the surface.
    pub length: LengthOrRest,
    /// Outer diameter.
    pub od: Quantity,
    /// Inner diameter (0 or omitted for a solid component).
    pub id: Option<Quantity>,
    /// Linear mass including tool joints; default steel density × area.
    pub linear_mass: Option<Quantity>,
    /// Young's modulus; default 206 GPa.
    pub youngs_modulus: Option<Quantity>,
    /// Steel density; default 7850 kg/m³.
    pub steel_density: Option<Quantity>,
    /// Pipe joint length for placement snapping (dp/hwdp default 9.144 m).
    pub joint_length: Option<Quantity>,
    /// Tool-joint OD: the contact radius for torque (MODEL.md Section 4.1); default the OD.
    pub tool_joint_od: Option<Quantity>,
}

/// `[fluid]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidTable {
    /// Mud density.
    pub mud_density: Quantity,
    /// Fann dial reading at 600 rpm (degrees, numerically lbf/100ft²; MODEL.md Section 14).
    pub fann_600: Option<f64>,
    /// Fann dial reading at 300 rpm.
    pub fann_300: Option<f64>,
    /// Fann dial reading at 100 rpm.
    pub fann_100: Option<f64>,
    /// Fann dial reading at 3 rpm.
    pub fann_3: Option<f64>,
    /// Or the Bingham plastic viscosity (e.g. `"20 cP"`).
    pub plastic_viscosity: Option<Quantity>,
    /// And yield point (e.g. `"16 lbf/100ft2"`).
    pub yield_point: Option<Quantity>,
}

/// `[operation]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperationTable {
    /// Bit depth (MD). Required when the top section's length is `"rest"`; otherwise it must
    /// equal the sum of the section lengths if given.
    pub bit_md: Option<Quantity>,
    /// Weight on bit set point.
    pub wob: Quantity,
    /// Rate of penetration while sliding (the sliding velocity vs).
    pub rop: Quantity,
    /// Planned flow rate (ties the HOT to a tool curve).
    pub flow_rate: Option<Quantity>,
    /// Travelling-block weight added to hook loads; default 0.
    pub block_weight: Option<Quantity>,
    /// Bit torque while rotating on bottom (N·m); default 0 (MODEL.md Section 4.1).
    pub bit_torque_n_m: Option<f64>,
    /// `[START, END]` (ISO 8601): when the string was in the hole (the bhaRun's time window,
    /// written by `import witsml`); measured trips outside it were made with another string.
    pub string_in_hole: Option<Vec<String>>,
}

/// One value, or one per HOT bit first (`placement = [206.3, 606.3]`, MODEL.md Section 15).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum QuantityList {
    /// One value: tool 1's (the placement) or every tool's (amplitude, stiffness, frequency).
    One(Quantity),
    /// One value per tool, bit first.
    Many(Vec<Quantity>),
}

impl QuantityList {
    /// The values as a slice, one or many.
    pub fn values(&self) -> &[Quantity] {
        match self {
            QuantityList::One(q) => std::slice::from_ref(q),
            QuantityList::Many(v) => v,
        }
    }
}

/// `[hot]`: the tool, or each of up to three tools bit first (MODEL.md Sections 5, 11, 15).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HotTable {
    /// Excitation force amplitude Fa: one for every tool, or one per tool.
    pub amplitude: QuantityList,
    /// Excitation frequency f; one frequency for every tool (v5 refuses different ones).
    pub frequency: QuantityList,
    /// Distance from the bit to each HOT's lower end (MODEL.md Section 11 rule); default: where
    /// the `[[string]]` list puts the `hot` sections.
    pub placement: Option<QuantityList>,
    /// Equivalent spring stiffness κ, one for every tool or one per tool; default 2e6 N/m.
    pub stiffness: Option<QuantityList>,
    /// `"external"` (default) or `"pair"` (MODEL.md Section 5).
    pub excitation: Option<String>,
    /// Least distance between the lower ends of two tools (default 30 m, MODEL.md Section 15).
    pub min_spacing: Option<Quantity>,
}

/// `[friction]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionTable {
    /// coulomb, dr, dahl, dr+dahl (default), dr+empirical.
    pub scheme: Option<String>,
    /// Coulomb friction coefficient (default 0.25).
    pub coulomb_mu: Option<f64>,
    /// Rotating friction factor μr for torque and the rotating hook loads (MODEL.md Section
    /// 4.1); default the sliding μ of each interval.
    pub rotating_friction_factor: Option<f64>,
    /// `[friction.dr]`.
    pub dr: Option<DrTable>,
    /// `[friction.dahl]`.
    pub dahl: Option<DahlTable>,
    /// `[friction.empirical]`.
    pub empirical: Option<EmpiricalTable>,
}

/// `[friction.dr]`: Dieterich–Ruina parameters (velocities in mm/s).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrTable {
    /// μ*.
    pub mu_star: Option<f64>,
    /// V* (mm/s).
    pub v_star_mm_s: Option<f64>,
    /// a.
    pub a: Option<f64>,
    /// b.
    pub b: Option<f64>,
    /// c.
    pub c: Option<f64>,
    /// ε (mm/s).
    pub eps_mm_s: Option<f64>,
}

/// `[friction.dahl]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DahlTable {
    /// Pre-sliding distance δ0 (mm); default 0.1.
    pub delta0_mm: Option<f64>,
    /// μ0; default μs.
    pub mu0: Option<f64>,
}

/// `[friction.empirical]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalTable {
    /// `"as-printed"` (default) or `"scaled"`: which fit of the lab table to use.
    pub reading: Option<String>,
    /// k (overrides the reading's value).
    pub k: Option<f64>,
    /// c (overrides the reading's value).
    pub c: Option<f64>,
}

/// `[dynamics]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicsTable {
    /// Target element length h; default 5 m.
    pub element_length: Option<Quantity>,
    /// Time step: `"auto"` (default) or a value in s.
    pub dt: Option<Quantity>,
    /// Courant factor for `dt = "auto"`; default 0.9.
    pub courant: Option<f64>,
    /// Full-run simulated time; default 120 s.
    pub duration: Option<Quantity>,
    /// Full-run settle time before averaging; default: duration − averaging.
    pub settle: Option<Quantity>,
    /// Full-run averaging window; default 20 s.
    pub averaging: Option<Quantity>,
    /// Mass-proportional damping α (1/s); default 0.5.
    pub damping_alpha: Option<f64>,
    /// `"rock"` (default) or `"force"`.
    pub bit: Option<String>,
    /// Bit–rock spring kb; default 5e7 N/m.
    pub bit_stiffness: Option<Quantity>,
    /// Bit–rock dashpot cb (N·s/m); default 0.
    pub bit_damping: Option<f64>,
    /// `[dynamics.reduced]`: run length used inside the optimizer.
    pub reduced: Option<ReducedTable>,
}

/// `[dynamics.reduced]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReducedTable {
    /// Settle time of a reduced run.
    pub settle: Option<Quantity>,
    /// Averaging window of a reduced run.
    pub averaging: Option<Quantity>,
}

/// `[optimize]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizeTable {
    /// Amplitude search range `[min, max]`.
    pub amplitude: Option<Vec<Quantity>>,
    /// Frequency search range `[min, max]` (Hz).
    pub frequency: Option<Vec<Quantity>>,
    /// Placement search range `[min, max]` (distance from bit).
    pub placement: Option<Vec<Quantity>>,
    /// Placement snapping: `"element"` (default) or `"joint"`.
    pub snap: Option<String>,
    /// Several tools' objective over their relative phase: `"mean"` (default) or `"worst"`.
    pub phase: Option<String>,
    /// WOB fluctuation ratio limit; default 0.15.
    pub wob_fluctuation_limit: Option<f64>,
    /// Resonance relative margin; default 0.05.
    pub resonance_margin: Option<f64>,
    /// Resonance coupling threshold |φ(bit)|·|φ(HOT)|.
    pub resonance_coupling: Option<f64>,
    /// Random seed of the search; default 1.
    pub seed: Option<u64>,
    /// Evaluation budget of the search.
    pub budget: Option<usize>,
    /// How many recommendations to report; default 5.
    pub top: Option<usize>,
    /// `[optimize.uncertainty]`.
    pub uncertainty: Option<UncertaintyTable>,
    /// `[optimize.unknowns]`: an unknown's range by its name (MODEL.md 10.1).
    pub unknowns: Option<std::collections::BTreeMap<String, UnknownTable>>,
    /// `[[optimize.tool_curve]]`: the HOT's frequency and amplitude against flow rate.
    pub tool_curve: Option<Vec<ToolCurvePointTable>>,
}

/// `[optimize.uncertainty]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintyTable {
    /// How many top recommendations to re-evaluate; default 5.
    pub recommendations: Option<usize>,
}

/// One `[optimize.unknowns]` entry, `name = { base, low, high, source }` in the unknown's
/// table unit (δ0 in mm, κ in N/m, α in 1/s, friction factors dimensionless).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnknownTable {
    /// The value a calibration found (optional; within `[low, high]`).
    pub base: Option<f64>,
    /// The range's low end.
    pub low: f64,
    /// The range's high end.
    pub high: f64,
    /// Where the range came from (printed beside it).
    pub source: Option<String>,
}

/// One `[[optimize.tool_curve]]` point.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToolCurvePointTable {
    /// Flow rate.
    pub flow_rate: Quantity,
    /// Excitation frequency at that flow rate.
    pub frequency: Quantity,
    /// Excitation force amplitude at that flow rate.
    pub amplitude: Quantity,
}

/// `[[variant]]`: a candidate BHA, the base scenario with its string (and optionally its HOT)
/// changed, for `hotadvisor compare`. Everything else is the base scenario's.
///
/// ```toml
/// [[variant]]
/// name = "hwdp-216"                              # names the case (letters, digits, - _ .)
/// description = "HWDP 216 m instead of 108 m"    # optional
/// replace = [ { section = 7, length = 216 } ]    # change fields of base [[string]] sections
///
/// [[variant]]
/// name = "heavier-hot"
/// replace = [ { section = 5, length = 5.5, linear_mass = 95 } ]
/// hot = { amplitude = "25 kN" }                  # change [hot] keys
/// ```
///
/// `replace` entries name a base section by its 0-based index in the `[[string]]` list (0 =
/// the first table, normally the bit; the same index error messages show as `string[N]`) and
/// give only the keys to change. `string = [ { kind = "bit", ... }, ... ]` (or
/// `[[variant.string]]` tables) replaces the whole list instead. A variant that changes the
/// string puts the HOT where its own string lists the `hot` section unless it sets
/// `hot.placement`; a `"rest"` top section absorbs any change in length.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariantTable {
    /// Case name, unique in the file and different from the scenario's name.
    pub name: String,
    /// Free text shown in the comparison.
    pub description: Option<String>,
    /// Field changes to base sections.
    pub replace: Option<Vec<SectionPatch>>,
    /// A complete string, bit first, in the `[[string]]` format (instead of `replace`).
    pub string: Option<Vec<SectionTable>>,
    /// Changes to `[hot]` (amplitude, frequency, placement, stiffness, excitation).
    pub hot: Option<HotPatch>,
}

/// One `replace` entry of a `[[variant]]`: the base section `section` (0-based) with the keys
/// given here changed; keys as in `[[string]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionPatch {
    /// 0-based index of the base `[[string]]` section to change.
    pub section: usize,
    /// New label.
    pub name: Option<String>,
    /// New kind.
    pub kind: Option<String>,
    /// New length (or `"rest"` for the top section).
    pub length: Option<LengthOrRest>,
    /// New outer diameter.
    pub od: Option<Quantity>,
    /// New inner diameter.
    pub id: Option<Quantity>,
    /// New linear mass.
    pub linear_mass: Option<Quantity>,
    /// New Young's modulus.
    pub youngs_modulus: Option<Quantity>,
    /// New steel density.
    pub steel_density: Option<Quantity>,
    /// New joint length.
    pub joint_length: Option<Quantity>,
}

/// The `hot` table of a `[[variant]]`: the `[hot]` keys to change.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HotPatch {
    /// New force amplitude.
    pub amplitude: Option<QuantityList>,
    /// New frequency.
    pub frequency: Option<QuantityList>,
    /// New placement (distance from the bit to the tool's lower end).
    pub placement: Option<QuantityList>,
    /// New spring stiffness.
    pub stiffness: Option<QuantityList>,
    /// New excitation mode.
    pub excitation: Option<String>,
}
