//! One evaluation of the HOT problem: the reduced run (every relative phase with several
//! tools, MODEL.md Section 15), the axial modes of the resonance check (MODEL.md Section 9),
//! the constraints, and the penalised score the search maximises.

use super::candidate::{Candidate, FlowChoice, ResonanceSummary};
use super::constraint::Constraint;
use super::phases;
use super::problem::{HotProblem, SearchBox};
use super::unknown::Variant;
use super::Rejection;
use crate::analysis::{axial_chain, model_with_tools_at, RunMetrics};
use crate::dynamics::{simulate, DynamicModel, RunSpec, SimulationResult};
use crate::modal::Mode;
use crate::scenario::{HotSetting, Scenario};
use crate::solve::Objective;
use rayon::prelude::*;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

/// What the axial modes of a model depend on: the tools' placements, and a fingerprint of the
/// chain itself (every nodal mass, element stiffness, κ of the HOT elements included, and the
/// bit spring), so a model varied in κ or in the string never reuses another's modes.
fn modes_key(model: &DynamicModel, spec: &RunSpec, placements_m: &[f64]) -> Vec<u64> {
    let chain = axial_chain(model, spec);
    let mut hasher = DefaultHasher::new();
    let values = chain
        .node_mass_kg
        .iter()
        .chain(chain.element_stiffness_n_per_m);
    for v in values.chain([&chain.bit_spring_n_per_m]) {
        v.to_bits().hash(&mut hasher);
    }
    let mut key: Vec<u64> = placements_m.iter().map(|d| d.to_bits()).collect();
    key.push(hasher.finish());
    key
}

impl HotProblem<'_> {
    /// Axial modes of `model` (the string with the HOTs at `placements_m`) in the band the
    /// search box needs; computed once per placement and model (see `modes_key`), shared by
    /// every phase of a candidate.
    pub fn modes_at(&self, model: &DynamicModel, placements_m: &[f64]) -> Arc<Vec<Mode>> {
        let key = modes_key(model, &self.spec, placements_m);
        if let Some(m) = self.modes.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return m;
        }
        let chain = axial_chain(model, &self.spec);
        let rho = self.scenario.fluid.mud_density_kg_per_m3;
        let top = match &self.search_box {
            SearchBox::Flow(windows) => windows
                .iter()
                .filter_map(|w| w.tool.at(rho, w.window.q_max_m3_s).ok())
                .map(|p| p.frequency_hz)
                .fold(0.0, f64::max),
            _ => self
                .fixed_hot()
                .map_or(self.scenario.optimize.frequency_hz.1, |(_, f)| f),
        };
        let modes = Arc::new(
            chain
                .modes_in_band(0.0, top * (1.0 + self.rule.relative_margin) + 1.0)
                .unwrap_or_default(),
        );
        if let Ok(mut cache) = self.modes.lock() {
            cache.insert(key, modes.clone());
        }
        modes
    }

    /// Evaluate one setting with a given run spec (the optimizer's, or another for the
    /// uncertainty re-evaluation); no flow recorded.
    pub fn evaluate_setting(&self, setting: HotSetting, spec: &RunSpec) -> Candidate {
        self.evaluate_in(self.scenario, setting, spec)
    }

    /// Evaluate `candidate`'s setting again with `spec` (at another depth's problem, or
    /// another run), keeping its flow rate and tool.
    pub fn re_evaluate(&self, candidate: &Candidate, spec: &RunSpec) -> Candidate {
        Candidate {
            flow: candidate.flow.clone(),
            ..self.evaluate_setting(candidate.setting, spec)
        }
    }

    /// Evaluate one setting under a variant of the model's unknowns (MODEL.md 10.1): the
    /// problem's scenario and run spec with the variant's unknowns set.
    pub fn evaluate_variant(&self, setting: HotSetting, variant: &Variant) -> Candidate {
        match variant.apply(self.scenario, &self.spec) {
            (Some(varied), spec) => self.evaluate_in(&varied, setting, &spec),
            (None, spec) => self.evaluate_in(self.scenario, setting, &spec),
        }
    }

    /// The runs of one setting on `scenario`'s string (normally the problem's own; a varied
    /// one for the band), checked against the problem's constraints.
    fn evaluate_in(&self, scenario: &Scenario, setting: HotSetting, spec: &RunSpec) -> Candidate {
        let placements = setting.placements_m();
        let model = match model_with_tools_at(scenario, &placements) {
            Ok((_, model)) => model,
            Err(e) => return Candidate::failed(setting, Rejection::Placement(e)),
        };
        let run_spec = spec.with_hot(setting.amplitude_n, setting.frequency_hz);
        // Every phase on the one model (MODEL.md Section 15); one tool: one run.
        let phase_set = phases::phase_set(self.tools());
        let runs: Result<Vec<SimulationResult>, _> = phase_set
            .par_iter()
            .map(|phase| {
                let spec = RunSpec {
                    extra_sources: phases::extra_sources(setting.amplitude_n, phase, 1.0),
                    ..run_spec
                };
                simulate(&model, &spec, setting.placement_m, Vec::new())
            })
            .collect();
        let runs = match runs {
            Ok(r) => r,
            Err(e) => {
                let why = Rejection::Run(crate::analysis::with_origin(scenario, e));
                return Candidate::failed(setting, why);
            }
        };
        let several = self.tools() > 1;
        let metrics = match several {
            true => phases::metrics_over_phases(&runs, self.phase_objective),
            false => RunMetrics::of(&runs[0]),
        };
        let wob_gain_n = runs.iter().map(|r| r.wob_gain_n).sum::<f64>() / runs.len() as f64;
        let (resonance, constraints) = self.constraints(&model, &placements, &setting, &metrics);
        let rejections: Vec<Rejection> = constraints.iter().filter_map(|c| c.rejection()).collect();
        Candidate {
            setting,
            metrics,
            wob_gain_n,
            resonance,
            feasible: rejections.is_empty(),
            rejections,
            constraints,
            flow: None,
            placements_m: if several { placements } else { Vec::new() },
            phases: match several {
                true => phase_set
                    .iter()
                    .zip(&runs)
                    .map(|(phase, run)| phases::outcome(phase, run))
                    .collect(),
                false => Vec::new(),
            },
            objective: several.then_some(self.phase_objective),
        }
    }

    /// The resonance check on `model`'s modes and the constraints of MODEL.md Sections 9–10,
    /// in the order the rejections are listed: WOB fluctuation, resonance.
    fn constraints(
        &self,
        model: &DynamicModel,
        placements_m: &[f64],
        setting: &HotSetting,
        metrics: &RunMetrics,
    ) -> (ResonanceSummary, Vec<Constraint>) {
        let modes = self.modes_at(model, placements_m);
        let check = self
            .rule
            .check(setting.frequency_hz, &modes, &model.hot_force_nodes());
        let constraints = vec![
            Constraint::WobFluctuation {
                ratio: metrics.wob_fluctuation_ratio,
                limit: self.scenario.optimize.wob_fluctuation_limit,
            },
            Constraint::Resonance {
                frequency_hz: setting.frequency_hz,
                margin: check.margin,
                required: self.rule.relative_margin,
                mode_hz: check.nearest_strong_mode_hz,
                coupling: check.nearest_strong_coupling,
                violates: check.violates,
            },
        ];
        let resonance = ResonanceSummary {
            margin: check.margin,
            nearest_mode_hz: check.nearest_strong_mode_hz,
            coupling: check.nearest_strong_coupling,
            violates: check.violates,
        };
        (resonance, constraints)
    }
}

impl Objective for HotProblem<'_> {
    type Output = Candidate;

    fn dims(&self) -> usize {
        self.base_dims() + self.tools() - 1
    }

    fn snap(&self, x: &[f64]) -> Vec<f64> {
        self.unit(&self.setting_of(x), self.flow_of(x).as_ref())
    }

    /// The score is the DR (−1 when the run failed) less each violated constraint's penalty.
    fn evaluate(&self, snapped: &[f64]) -> (Candidate, f64, bool) {
        let flow: Option<FlowChoice> = self.flow_of(snapped);
        let mut candidate = self.evaluate_setting(self.setting_of(snapped), &self.spec);
        candidate.flow = flow;
        let mut score = if candidate.metrics.drag_reduction.is_finite() {
            candidate.metrics.drag_reduction
        } else {
            -1.0
        };
        for c in &candidate.constraints {
            score -= c.penalty();
        }
        let feasible = candidate.feasible;
        (candidate, score, feasible)
    }
}
