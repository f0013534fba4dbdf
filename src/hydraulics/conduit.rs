//! One interval of the circulating system: flow inside a pipe or up an annulus, MODEL.md
//! Section 14 "Each pipe or annulus interval".
//!
//! Pipe: D = the ID, `γN = 8V/D`, `G = (3n+1)/(4n)`. Annulus: `Dh = Dhole − OD`,
//! `γN = 12V/Dh`, `G = (2n+1)/(3n)`. Both: `γw = G·γN`, `τw = K·γw^n`, `Re = 8ρV²/τw`,
//! Fanning f from [`super::friction_factor::fanning`], `dP/dL = 2·f·ρ·V²/D`.

use super::friction_factor::fanning;
use super::rheology::PowerLaw;
use std::f64::consts::PI;

/// The cross-section the mud flows through.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Conduit {
    /// Inside a pipe of inner diameter (m).
    Pipe {
        /// Inner diameter (m).
        inner_diameter_m: f64,
    },
    /// Between a pipe and the hole (or the casing).
    Annulus {
        /// Hole diameter, or the casing ID inside casing (m).
        hole_diameter_m: f64,
        /// The pipe's outer diameter (m).
        pipe_outer_diameter_m: f64,
    },
}

impl Conduit {
    /// Flow area (m²).
    pub fn area_m2(&self) -> f64 {
        match *self {
            Conduit::Pipe {
                inner_diameter_m: d,
            } => PI / 4.0 * d * d,
            Conduit::Annulus {
                hole_diameter_m: h,
                pipe_outer_diameter_m: od,
            } => PI / 4.0 * (h * h - od * od),
        }
    }

    /// The diameter of the loss law: D in a pipe, `Dh = Dhole − OD` in an annulus (m).
    pub fn diameter_m(&self) -> f64 {
        match *self {
            Conduit::Pipe { inner_diameter_m } => inner_diameter_m,
            Conduit::Annulus {
                hole_diameter_m,
                pipe_outer_diameter_m,
            } => hole_diameter_m - pipe_outer_diameter_m,
        }
    }

    /// The Newtonian wall shear rate per velocity (1/m): 8/D or 12/Dh.
    fn newtonian_rate_per_velocity(&self) -> f64 {
        match self {
            Conduit::Pipe { .. } => 8.0 / self.diameter_m(),
            Conduit::Annulus { .. } => 12.0 / self.diameter_m(),
        }
    }

    /// The geometry factor G of a power law of index n: (3n+1)/(4n) or (2n+1)/(3n).
    pub fn geometry_factor(&self, n: f64) -> f64 {
        match self {
            Conduit::Pipe { .. } => (3.0 * n + 1.0) / (4.0 * n),
            Conduit::Annulus { .. } => (2.0 * n + 1.0) / (3.0 * n),
        }
    }

    /// The flow of `flow_rate_m3_s` of a mud of density `density_kg_m3` and law `law`.
    pub fn flow(&self, law: &PowerLaw, density_kg_m3: f64, flow_rate_m3_s: f64) -> ConduitFlow {
        let n = law.flow_behaviour_index;
        let diameter_m = self.diameter_m();
        let velocity_m_s = flow_rate_m3_s / self.area_m2();
        let newtonian_rate = self.newtonian_rate_per_velocity() * velocity_m_s;
        let wall_shear_rate_s = self.geometry_factor(n) * newtonian_rate;
        let wall_shear_stress_pa = law.consistency_pa_sn * wall_shear_rate_s.powf(n);
        let reynolds = if wall_shear_stress_pa > 0.0 {
            8.0 * density_kg_m3 * velocity_m_s * velocity_m_s / wall_shear_stress_pa
        } else {
            0.0
        };
        let fanning = fanning(reynolds, n);
        ConduitFlow {
            diameter_m,
            velocity_m_s,
            wall_shear_rate_s,
            wall_shear_stress_pa,
            reynolds,
            fanning,
            pressure_gradient_pa_per_m: 2.0 * fanning * density_kg_m3 * velocity_m_s * velocity_m_s
                / diameter_m,
        }
    }
}

/// The flow in one conduit at one flow rate.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ConduitFlow {
    /// D (pipe) or Dh (annulus), m.
    pub diameter_m: f64,
    /// Mean velocity V (m/s).
    pub velocity_m_s: f64,
    /// Wall shear rate γw = G·γN (1/s).
    pub wall_shear_rate_s: f64,
    /// Wall shear stress τw = K·γw^n (Pa).
    pub wall_shear_stress_pa: f64,
    /// Reynolds number 8ρV²/τw.
    pub reynolds: f64,
    /// Fanning friction factor.
    pub fanning: f64,
    /// Frictional pressure gradient dP/dL = 2fρV²/D (Pa/m).
    pub pressure_gradient_pa_per_m: f64,
}
