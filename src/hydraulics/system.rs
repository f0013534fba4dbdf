//! The circulating system at one flow rate (MODEL.md Section 14 "The circulating system"):
//! `SPP(Q) = ΔPsurf + ΣΔPpipe + ΔPmotor + ΔPmwd + ΣΔPhot + ΔPbit + ΣΔPann`, each at the same Q
//! and mud, and the ECD at the bit `ρ + ΣΔPann/(g·TVDbit)`.

use super::bit::Bit;
use super::conduit::Conduit;
use super::datum::{FlowDatum, Motor};
use super::rheology::Rheology;
use super::tool::{HotTool, ToolError, ToolOperatingPoint};
use super::GRAVITY_M_PER_S2;
use serde::Serialize;

/// An interval of measured depth, `md_from_m` ≤ `md_to_m` (m MD from the surface).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MdSpan {
    /// Top of the interval (m MD).
    pub md_from_m: f64,
    /// Bottom of the interval (m MD).
    pub md_to_m: f64,
}

impl MdSpan {
    /// The interval's length (m).
    pub fn length_m(&self) -> f64 {
        self.md_to_m - self.md_from_m
    }
}

/// A component with where it sits in the string.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Placed<T> {
    /// Its measured-depth span.
    pub span: MdSpan,
    /// The component.
    pub item: T,
}

/// One pipe or annulus interval of the circuit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Interval {
    /// The string section's name (and `annulus` or `in casing` for the annulus).
    pub name: String,
    /// Where it is.
    pub span: MdSpan,
    /// Its cross-section.
    pub conduit: Conduit,
}

/// The whole circuit, surface to bit and back up, for one string at one bit depth.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CirculatingSystem {
    /// Mud density ρ (kg/m³).
    pub density_kg_m3: f64,
    /// The mud's power laws.
    pub rheology: Rheology,
    /// Surface equipment datum (scaled as ρ·Q^1.86), if given.
    pub surface: Option<FlowDatum>,
    /// Flow inside the string, top down (sections other than the bit, motor, MWD and HOT).
    pub pipe: Vec<Interval>,
    /// The motor, if the string has one and its sheet is given.
    pub motor: Option<Placed<Motor>>,
    /// The MWD datum (scaled as ρ·Q²), if given.
    pub mwd: Option<Placed<FlowDatum>>,
    /// The HOTs in the string, each with its catalogue entry (their drops add, Section 15).
    pub tools: Vec<Placed<HotTool>>,
    /// The bit's nozzles, at the bit depth.
    pub bit: Placed<Bit>,
    /// Flow up the annulus, bottom up.
    pub annulus: Vec<Interval>,
    /// True vertical depth of the bit (m).
    pub bit_tvd_m: f64,
}

/// What a component of the budget is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ComponentKind {
    /// Surface equipment (standpipe, hose, swivel, kelly or top drive).
    Surface,
    /// Flow inside the string.
    Pipe,
    /// The motor.
    Motor,
    /// The MWD.
    Mwd,
    /// A HOT.
    Hot,
    /// The bit's nozzles.
    Bit,
    /// Flow up the annulus.
    Annulus,
}

/// One line of the pressure budget (the `components[]` of the hydraulics JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Component {
    /// Its name.
    pub name: String,
    /// What it is.
    pub kind: ComponentKind,
    /// Top (m MD).
    pub md_from_m: f64,
    /// Bottom (m MD).
    pub md_to_m: f64,
    /// D (pipe), Dh (annulus), null otherwise (m).
    pub diameter_m: Option<f64>,
    /// Mean velocity (pipe, annulus) or nozzle velocity Q/At (bit), m/s.
    pub velocity_m_s: Option<f64>,
    /// Flow-behaviour index n (pipe, annulus).
    pub n: Option<f64>,
    /// Consistency index K (Pa·sⁿ).
    #[serde(rename = "K_Pa_sn")]
    pub k_pa_sn: Option<f64>,
    /// Reynolds number 8ρV²/τw.
    pub reynolds: Option<f64>,
    /// Fanning friction factor.
    pub fanning: Option<f64>,
    /// The component's pressure drop (Pa).
    #[serde(rename = "pressure_drop_Pa")]
    pub pressure_drop_pa: f64,
    /// Total flow area of the bit (m²).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tfa_m2: Option<f64>,
    /// Discharge coefficient of the bit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cd: Option<f64>,
}

impl Component {
    /// A component with a lumped drop (surface, motor, MWD, HOT).
    fn lumped(name: &str, kind: ComponentKind, span: MdSpan, pressure_drop_pa: f64) -> Component {
        Component {
            name: name.to_string(),
            kind,
            md_from_m: span.md_from_m,
            md_to_m: span.md_to_m,
            diameter_m: None,
            velocity_m_s: None,
            n: None,
            k_pa_sn: None,
            reynolds: None,
            fanning: None,
            pressure_drop_pa,
            tfa_m2: None,
            cd: None,
        }
    }
}

/// The circuit at one flow rate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PressureBudget {
    /// Flow rate Q (m³/s).
    pub flow_rate_m3_s: f64,
    /// Mud density ρ (kg/m³).
    pub mud_density_kg_m3: f64,
    /// Every component's drop, in the mud's path: surface, pipe, tools, bit, annulus.
    pub components: Vec<Component>,
    /// Each HOT at this flow.
    pub tools: Vec<ToolOperatingPoint>,
    /// Standpipe pressure, the sum of every drop (Pa).
    pub spp_pa: f64,
    /// The annulus's frictional drop ΣΔPann (Pa).
    pub annulus_pressure_drop_pa: f64,
    /// Equivalent circulating density at the bit (kg/m³).
    pub ecd_kg_m3: f64,
}

impl PressureBudget {
    /// The sum of the drops of the components of `kind` (Pa).
    pub fn drop_of(&self, kind: ComponentKind) -> f64 {
        self.components
            .iter()
            .filter(|c| c.kind == kind)
            .map(|c| c.pressure_drop_pa)
            .sum()
    }
}

impl CirculatingSystem {
    /// The pressure budget at `flow_rate_m3_s` (MODEL.md Section 14 "The circulating system":
    /// SPP the sum of every drop, ECD at the bit `ρ + ΣΔPann/(g·TVDbit)`); an error only for a
    /// tool curve that does not reach this flow.
    pub fn budget(&self, flow_rate_m3_s: f64) -> Result<PressureBudget, ToolError> {
        let (rho, q) = (self.density_kg_m3, flow_rate_m3_s);
        let mut components =
            Vec::with_capacity(self.pipe.len() + self.annulus.len() + 4 + self.tools.len());
        components.extend(self.surface_component(rho, q));
        let (inside, tools) = self.inside_components(rho, q)?;
        components.extend(inside);
        components.push(self.bit_component(rho, q));
        components.extend(
            self.annulus
                .iter()
                .map(|i| self.interval_component(i, ComponentKind::Annulus, rho, q)),
        );
        let mut budget = PressureBudget {
            flow_rate_m3_s: q,
            mud_density_kg_m3: rho,
            spp_pa: components.iter().map(|c| c.pressure_drop_pa).sum(),
            components,
            tools,
            annulus_pressure_drop_pa: 0.0,
            ecd_kg_m3: rho,
        };
        budget.annulus_pressure_drop_pa = budget.drop_of(ComponentKind::Annulus);
        budget.ecd_kg_m3 =
            rho + budget.annulus_pressure_drop_pa / (GRAVITY_M_PER_S2 * self.bit_tvd_m);
        Ok(budget)
    }

    /// The surface equipment's drop ΔPsurf at mud density `rho` (kg/m³) and flow `q` (m³/s),
    /// if its datum is given.
    fn surface_component(&self, rho: f64, q: f64) -> Option<Component> {
        let surface = self.surface.as_ref()?;
        let at_surface = MdSpan {
            md_from_m: 0.0,
            md_to_m: 0.0,
        };
        Some(Component::lumped(
            "surface equipment",
            ComponentKind::Surface,
            at_surface,
            surface.pressure_drop_at(rho, q),
        ))
    }

    /// The drop along the pipe or annulus interval `i` (its power law by `kind`) at mud density
    /// `rho` (kg/m³) and flow `q` (m³/s): the pressure gradient times the interval's length.
    fn interval_component(&self, i: &Interval, kind: ComponentKind, rho: f64, q: f64) -> Component {
        let law = match kind {
            ComponentKind::Annulus => &self.rheology.annulus,
            _ => &self.rheology.pipe,
        };
        let flow = i.conduit.flow(law, rho, q);
        Component {
            diameter_m: Some(flow.diameter_m),
            velocity_m_s: Some(flow.velocity_m_s),
            n: Some(law.flow_behaviour_index),
            k_pa_sn: Some(law.consistency_pa_sn),
            reynolds: Some(flow.reynolds),
            fanning: Some(flow.fanning),
            ..Component::lumped(
                &i.name,
                kind,
                i.span,
                flow.pressure_gradient_pa_per_m * i.span.length_m(),
            )
        }
    }

    /// The drops inside the string (pipe intervals, HOTs, MWD, motor) at mud density `rho`
    /// (kg/m³) and flow `q` (m³/s), in the mud's path (down the string, top first), with each
    /// HOT's operating point; an error for a tool curve that does not reach `q`.
    fn inside_components(
        &self,
        rho: f64,
        q: f64,
    ) -> Result<(Vec<Component>, Vec<ToolOperatingPoint>), ToolError> {
        let mut inside: Vec<Component> = self
            .pipe
            .iter()
            .map(|i| self.interval_component(i, ComponentKind::Pipe, rho, q))
            .collect();
        let mut tools = Vec::with_capacity(self.tools.len());
        for tool in &self.tools {
            let point = tool.item.at(rho, q)?;
            inside.push(Component::lumped(
                &tool.item.name,
                ComponentKind::Hot,
                tool.span,
                point.pressure_drop_pa,
            ));
            tools.push(point);
        }
        if let Some(mwd) = &self.mwd {
            inside.push(Component::lumped(
                "MWD",
                ComponentKind::Mwd,
                mwd.span,
                mwd.item.pressure_drop_at(rho, q),
            ));
        }
        if let Some(motor) = &self.motor {
            inside.push(Component::lumped(
                "motor",
                ComponentKind::Motor,
                motor.span,
                motor.item.pressure_drop_at(rho, q),
            ));
        }
        inside.sort_by(|a, b| a.md_from_m.total_cmp(&b.md_from_m));
        Ok((inside, tools))
    }

    /// The bit nozzles' drop ΔPbit at mud density `rho` (kg/m³) and flow `q` (m³/s), with the
    /// nozzle velocity, total flow area and discharge coefficient.
    fn bit_component(&self, rho: f64, q: f64) -> Component {
        let bit = &self.bit.item;
        Component {
            velocity_m_s: Some(bit.nozzle_velocity_m_s(q)),
            tfa_m2: Some(bit.total_flow_area_m2),
            cd: Some(bit.discharge_coefficient),
            ..Component::lumped(
                "bit nozzles",
                ComponentKind::Bit,
                self.bit.span,
                bit.pressure_drop_pa(rho, q),
            )
        }
    }

    /// The largest annulus flow area (m²): where the annular velocity is lowest (hole cleaning).
    pub fn largest_annulus_area_m2(&self) -> f64 {
        self.annulus
            .iter()
            .map(|i| i.conduit.area_m2())
            .fold(0.0, f64::max)
    }
}
