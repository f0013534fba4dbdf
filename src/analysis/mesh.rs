//! The string and friction of a scenario as the physics modules take them: the mesh (with the
//! HOT at the scenario's placement or at another D, at another bit depth, with another element
//! length), the friction factor per element, the drag-chart operation loads, and the sliding
//! state (with the helical contact for `buckling = "contact"`).
//!
//! These are methods of [`Scenario`] defined here, in the analysis layer, so the scenario
//! module stays the validated input and nothing more.

use super::EvaluationError;
use crate::dynamics::FrictionScheme;
use crate::scenario::{BucklingMode, Scenario};
use crate::statics::{self, StaticState, StaticsModel, TripMode};
use crate::string::{place_hot, place_hots, Mesh, MeshError, Section};
use serde::Serialize;

/// Where an interval's field friction factor comes from (MODEL.md Section 6 v5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FactorSource {
    /// The scenario's key (`wellbore.friction_factor_cased` / `…_open_hole`).
    ScenarioKey,
    /// Not given, D-R based scheme: the D-R steady state at the sliding velocity, `μDR(vs)`
    /// (scale s = 1, the lab laws as fitted).
    DrAtSlidingVelocity,
    /// Not given, `coulomb` scheme: `friction.coulomb_mu`.
    CoulombMu,
}

/// The field friction factor μf of one interval (cased or open hole) and its source.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FieldFactor {
    /// `"cased"` or `"open hole"`.
    pub interval: &'static str,
    /// The factor μf (dimensionless).
    pub mu: f64,
    /// Where it came from.
    pub source: FactorSource,
    /// The scenario key that sets it.
    pub key: &'static str,
}

impl FieldFactor {
    /// One phrase for consoles: `open hole μ 0.2432 (default: μDR(vs) at 3.33 mm/s)`.
    pub fn describe(&self, sliding_velocity_m_per_s: f64) -> String {
        let from = match self.source {
            FactorSource::ScenarioKey => self.key.to_string(),
            FactorSource::DrAtSlidingVelocity => format!(
                "default: μDR(vs) at {:.2} mm/s; set {} to scale the lab laws",
                sliding_velocity_m_per_s * 1e3,
                self.key
            ),
            FactorSource::CoulombMu => "default: friction.coulomb_mu".to_string(),
        };
        format!("{} μ {:.4} ({from})", self.interval, self.mu)
    }
}

impl Scenario {
    /// The sliding coefficient μs of the lab law (MODEL.md Section 6): the D-R steady state at
    /// vs for the D-R based schemes, the Coulomb μ for `coulomb`. The field factors scale the
    /// laws from it (`s = μf/μDR(vs)`, see [`Scenario::field_factor`]).
    pub fn sliding_mu(&self) -> f64 {
        self.friction.sliding_mu(self.sliding_velocity_m_per_s())
    }

    /// The field friction factor of the cased (`true`) or open-hole interval under the
    /// scenario's scheme (MODEL.md Section 6 v5): the scenario's key where given, else
    /// `μDR(vs)` under the D-R based schemes and `coulomb_mu` under `coulomb`, each interval
    /// on its own.
    pub fn field_factor(&self, cased: bool) -> FieldFactor {
        let w = &self.wellbore;
        let (interval, key, given, value) = if cased {
            (
                "cased",
                "wellbore.friction_factor_cased",
                w.friction_factor_cased_given,
                w.friction_factor_cased,
            )
        } else {
            (
                "open hole",
                "wellbore.friction_factor_open_hole",
                w.friction_factor_open_hole_given,
                w.friction_factor_open_hole,
            )
        };
        let (mu, source) = match (given, self.friction.scheme) {
            (true, _) => (value, FactorSource::ScenarioKey),
            (false, FrictionScheme::Coulomb) => (self.friction.coulomb_mu, FactorSource::CoulombMu),
            (false, _) => (self.sliding_mu(), FactorSource::DrAtSlidingVelocity),
        };
        FieldFactor {
            interval,
            mu,
            source,
            key,
        }
    }

    /// The scenario with the field friction factor of the cased (`true`) or open-hole
    /// interval set to `mu` as if the scenario's key gave it (the monitor's measured factor,
    /// MODEL.md Section 16): every reader of the factor ([`Scenario::field_factor`], hence
    /// the statics, the line factors and the dynamics) then uses it.
    pub fn with_field_factor(&self, cased: bool, mu: f64) -> Scenario {
        let mut at = self.clone();
        at.set_field_factor(cased, mu);
        at
    }

    /// Set the field friction factor of the cased (`true`) or open-hole interval to `mu` in
    /// place, value and `_given` flag together: the one place a factor is set (the monitor's
    /// measured factor, the band's friction-factor unknowns).
    pub fn set_field_factor(&mut self, cased: bool, mu: f64) {
        let w = &mut self.wellbore;
        if cased {
            w.friction_factor_cased = mu;
            w.friction_factor_cased_given = true;
        } else {
            w.friction_factor_open_hole = mu;
            w.friction_factor_open_hole_given = true;
        }
    }

    /// The factors of both intervals, cased first (for reports).
    pub fn field_factors(&self) -> [FieldFactor; 2] {
        [self.field_factor(true), self.field_factor(false)]
    }

    /// The field factors as one console line: `friction factors: cased μ … (…); open hole μ … (…)`.
    pub fn field_factor_line(&self) -> String {
        let vs = self.sliding_velocity_m_per_s();
        let [cased, open] = self.field_factors();
        format!(
            "friction factors: {}; {}",
            cased.describe(vs),
            open.describe(vs)
        )
    }

    /// Friction coefficient per element for every static operation and the state the
    /// dynamics start from: the field factor μf of the element's interval, cased or open hole
    /// (MODEL.md Section 6 v5; the mesh splits elements at the shoes, so each lies in one).
    pub fn element_mu(&self, mesh: &Mesh) -> Vec<f64> {
        let [cased, open] = self.field_factors();
        (0..mesh.elements())
            .map(|e| {
                if self.wellbore.is_cased_at(mesh.element_mid_md_m(e)) {
                    cased.mu
                } else {
                    open.mu
                }
            })
            .collect()
    }

    /// Rotating friction factor μr per element (MODEL.md Section 4.1): the `[friction]`
    /// rotating factor where given, else the sliding μ of the element (`element_mu`).
    pub fn rotating_mu(&self, mesh: &Mesh) -> Vec<f64> {
        match self.rotating_friction_factor {
            Some(mu) => vec![mu; mesh.elements()],
            None => self.element_mu(mesh),
        }
    }

    /// Friction factor per element of a drag-chart line: `open_hole_mu` in the open hole, the
    /// cased field factor held inside casing (MODEL.md Sections 13 and 6 v5).
    pub fn line_mu(&self, mesh: &Mesh, open_hole_mu: f64) -> Vec<f64> {
        let cased_mu = self.field_factor(true).mu;
        (0..mesh.elements())
            .map(|e| {
                if self.wellbore.is_cased_at(mesh.element_mid_md_m(e)) {
                    cased_mu
                } else {
                    open_hole_mu
                }
            })
            .collect()
    }

    /// Hook loads and surface torques of the five drag-chart operations on `mesh` with the
    /// sliding factors `sliding_mu` and rotating factors `rotating_mu` (MODEL.md Section 4.1).
    pub fn operation_loads(
        &self,
        mesh: &Mesh,
        sliding_mu: &[f64],
        rotating_mu: &[f64],
    ) -> statics::OperationLoads {
        statics::operation_loads(
            mesh,
            statics::OperationInputs {
                sliding_mu,
                rotating_mu,
                wob_n: self.operation.wob_n,
                bit_torque_n_m: self.operation.bit_torque_n_m,
                block_weight_n: self.operation.block_weight_n,
            },
        )
    }

    /// The mesh of the scenario's string with the HOT at its scenario placement.
    pub fn mesh(&self) -> Result<Mesh, MeshError> {
        self.mesh_of(
            &self.sections,
            self.operation.bit_md_m,
            self.dynamics.element_length_m,
        )
    }

    /// The mesh with the HOT moved to `placement_from_bit_m` (MODEL.md Section 11 rule).
    pub fn mesh_with_hot_at(&self, placement_from_bit_m: f64) -> Result<Mesh, EvaluationError> {
        let sections = place_hot(&self.sections, placement_from_bit_m)?;
        Ok(self.mesh_of(
            &sections,
            self.operation.bit_md_m,
            self.dynamics.element_length_m,
        )?)
    }

    /// The mesh with each HOT moved to its distance from the bit, bit first (MODEL.md
    /// Section 15; the Section 11 rule once per tool).
    pub fn mesh_with_hots_at(
        &self,
        placements_from_bit_m: &[f64],
    ) -> Result<Mesh, EvaluationError> {
        let sections = place_hots(&self.sections, placements_from_bit_m)?;
        Ok(self.mesh_of(
            &sections,
            self.operation.bit_md_m,
            self.dynamics.element_length_m,
        )?)
    }

    /// The mesh with a different element length h.
    pub fn mesh_with_element_length(&self, element_length_m: f64) -> Result<Mesh, MeshError> {
        self.mesh_of(&self.sections, self.operation.bit_md_m, element_length_m)
    }

    /// The string with the bit at another depth: the top section shortened or lengthened
    /// (how torque-and-drag tools build a drag chart). `None` when the top section would
    /// vanish or the survey does not reach.
    pub fn mesh_at_bit_depth(&self, bit_md_m: f64) -> Option<Mesh> {
        let mut sections = self.sections.clone();
        let top = sections.last_mut()?;
        top.length_m += bit_md_m - self.operation.bit_md_m;
        if top.length_m <= 0.0 {
            return None;
        }
        self.mesh_of(&sections, bit_md_m, self.dynamics.element_length_m)
            .ok()
    }

    /// The mesh of `sections` with the bit at `bit_md_m` and element length `h`, split at
    /// every casing shoe (MODEL.md Section 6 v5), carrying the survey path when
    /// `statics.model = "stiff"` so every static solve on it is the stiff string (MODEL.md
    /// Section 4.2).
    fn mesh_of(&self, sections: &[Section], bit_md_m: f64, h: f64) -> Result<Mesh, MeshError> {
        let mesh = Mesh::build_split_at(
            sections,
            bit_md_m,
            &self.survey,
            h,
            &self.hot.stiffnesses_n_per_m(),
            self.fluid.mud_density_kg_per_m3,
            &self.wellbore.shoe_md_m(),
        )?;
        Ok(match self.statics_model {
            StaticsModel::Soft => mesh,
            StaticsModel::Stiff => mesh.with_stiff_path(Some(self.survey.clone())),
        })
    }

    /// Static state while sliding with WOB at the bit (MODEL.md Section 4); with
    /// `buckling = "contact"` the helical-buckling wall contact force is included.
    pub fn sliding_state(&self, mesh: &Mesh) -> StaticState {
        match self.buckling {
            BucklingMode::Check => self.plain_sliding_state(mesh),
            BucklingMode::Contact => super::sliding_state_with_buckling(self, mesh).state,
        }
    }

    /// Soft-string sliding state without any buckling contact force.
    pub fn plain_sliding_state(&self, mesh: &Mesh) -> StaticState {
        statics::solve(
            mesh,
            &self.element_mu(mesh),
            TripMode::Sliding {
                wob_n: self.operation.wob_n,
            },
            None,
        )
    }
}

/// A bit depth the scenario's string cannot be moved to (a measured log's sample): the top
/// section would vanish, or the survey does not reach.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{source_name}, line {line}: cannot place the bit at {md_m:.1} m MD: the scenario's string reaches from {shallowest_m:.1} m (its top section shortened to nothing) to the survey's end at {deepest_m:.1} m")]
pub struct BitDepthOutOfRange {
    /// The measured file.
    pub source_name: String,
    /// 1-based line of the sample.
    pub line: u64,
    /// The depth (m MD).
    pub md_m: f64,
    /// Shallowest bit depth the string allows (m MD).
    pub shallowest_m: f64,
    /// Deepest (m MD): the survey's final MD.
    pub deepest_m: f64,
}

impl BitDepthOutOfRange {
    /// The error for the sample at `line` of `source_name`, bit at `md_m` (m MD).
    pub fn new(scenario: &Scenario, source_name: &str, line: u64, md_m: f64) -> Self {
        let top = scenario.sections.last().map_or(0.0, |t| t.length_m);
        BitDepthOutOfRange {
            source_name: source_name.to_string(),
            line,
            md_m,
            shallowest_m: scenario.operation.bit_md_m - top,
            deepest_m: scenario.survey.final_md_m(),
        }
    }
}
