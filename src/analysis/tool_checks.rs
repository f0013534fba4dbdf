//! Every tool of one placement checked (issue 30 item 5): whether it sits in a buckled
//! interval of the sliding string (the buckling check of issue 6), how near its frequency lies
//! to an axial mode that couples it to the bit (MODEL.md Section 9, per tool: Section 15 takes
//! the largest coupling over the tools, so the placement violates the rule exactly when one
//! tool does), and its own pressure drop in the budget (MODEL.md Sections 14–15). The
//! optimizer's recommendations, the plan's at TD and the comparison's cases carry these, and
//! every page and console words them through one function.

use super::hydraulics::HydraulicsAnalysis;
use super::modes::{axial_chain, resonance_rule};
use crate::buckling::{hot_placement_buckling, BucklingInterval, PlacementBuckling};
use crate::dynamics::RunSpec;
use crate::hydraulics::ComponentKind;
use crate::modal::ResonanceCheck;
use crate::scenario::{HotSetting, Scenario};

/// One tool of a placement, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolCheck {
    /// Where the tool sits against the buckled intervals (its number, placement, MD span).
    pub buckling: PlacementBuckling,
    /// The resonance rule for this tool alone: the nearest mode whose coupling
    /// `|φ(bit)|·|φ(this tool)|` is strong, and whether the frequency is within the margin.
    pub resonance: ResonanceCheck,
    /// The tool's own mean pressure drop at the recommended flow (Pa); `None` for the free
    /// (Fa, f) box, where no flow is set.
    pub pressure_drop_pa: Option<f64>,
}

/// Every tool of one placement, checked, with the buckled intervals of the sliding string the
/// checks were made on.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolChecks {
    /// Bit depth of the check (m MD).
    pub bit_md_m: f64,
    /// WOB set point the string slides with (N).
    pub wob_n: f64,
    /// The HOT frequency checked (Hz).
    pub frequency_hz: f64,
    /// The resonance rule's relative margin (dimensionless, MODEL.md Section 9).
    pub resonance_margin_required: f64,
    /// Sinusoidally buckled intervals of the sliding string, top down.
    pub sinusoidal: Vec<BucklingInterval>,
    /// Helically buckled intervals of the sliding string, top down.
    pub helical: Vec<BucklingInterval>,
    /// Each tool, bit first.
    pub tools: Vec<ToolCheck>,
    /// The buckling warnings of this string (compression against the limits, lock-up risk),
    /// as [`super::ScenarioBuckling::warnings_in`] gives them in the scenario's display units.
    pub warnings: Vec<String>,
}

impl ToolChecks {
    /// Whether any tool sits in a buckled interval.
    pub fn any_tool_buckled(&self) -> bool {
        self.tools.iter().any(|t| t.buckling.interval.is_some())
    }
}

/// Check every tool of `setting` (its placements from the bit, bit first, and its frequency)
/// on `scenario` at its bit depth: the string rebuilt with the tools there, its sliding state
/// assessed for buckling (the contact state when the scenario asks for it), the axial modes of
/// the frozen model with the bit spring of `spec`, and each tool's drop from `hydraulics` (the
/// budget at that placement). `None` when the tools cannot be placed there.
pub fn tool_checks(
    scenario: &Scenario,
    spec: &RunSpec,
    setting: &HotSetting,
    hydraulics: Option<&HydraulicsAnalysis>,
) -> Option<ToolChecks> {
    let mesh = scenario.mesh_with_hots_at(&setting.placements_m()).ok()?;
    let picture = super::check(scenario, &mesh);
    let model = super::evaluate::frozen_model(scenario, &mesh, picture.sliding_state());
    let rule = resonance_rule(scenario);
    let f = setting.frequency_hz;
    // The band of the run warnings (guards::resonance_warning): every mode the margin reaches.
    let modes = axial_chain(&model, spec)
        .modes_in_band(0.0, f * (1.0 + rule.relative_margin) + 1.0)
        .unwrap_or_default();
    let force_nodes = model.hot_force_nodes();
    let tools = hot_placement_buckling(&picture.sliding, &mesh)
        .into_iter()
        .zip(&force_nodes)
        .map(|(buckling, &node)| ToolCheck {
            pressure_drop_pa: hydraulics.and_then(|h| tool_drop_pa(h, buckling.bottom_md_m)),
            resonance: rule.check(f, &modes, &[node]),
            buckling,
        })
        .collect();
    Some(ToolChecks {
        bit_md_m: mesh.bit_md_m(),
        wob_n: scenario.operation.wob_n,
        frequency_hz: f,
        resonance_margin_required: rule.relative_margin,
        sinusoidal: picture.sliding.sinusoidal.clone(),
        helical: picture.sliding.helical.clone(),
        tools,
        warnings: picture.warnings_in(scenario.display_units),
    })
}

/// The pressure drop of the budget's HOT whose lower end is nearest `bottom_md_m` (Pa).
fn tool_drop_pa(hydraulics: &HydraulicsAnalysis, bottom_md_m: f64) -> Option<f64> {
    hydraulics
        .budget
        .components
        .iter()
        .filter(|c| c.kind == ComponentKind::Hot)
        .min_by(|a, b| {
            (a.md_to_m - bottom_md_m)
                .abs()
                .total_cmp(&(b.md_to_m - bottom_md_m).abs())
        })
        .map(|c| c.pressure_drop_pa)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modal::ResonanceRule;

    /// The reference well with a second HOT 400 m above the first: each tool's check is the
    /// rule applied to that tool alone, and the placement violates it exactly when one does
    /// (MODEL.md Section 15: the coupling is the largest over the tools).
    #[test]
    fn each_tool_is_checked_and_the_placement_fails_when_one_tool_does() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/well-xx1.toml");
        let scenario = Scenario::from_path(std::path::Path::new(path))
            .unwrap()
            .with_tool_count(2)
            .unwrap();
        let spec = RunSpec::reduced(&scenario);
        let mut violations = 0;
        for f in [14.0, 15.0, 15.96, 16.5, 17.3] {
            let setting = HotSetting::single(20e3, f, 206.3).with_scenario_tools(&scenario);
            let checks = tool_checks(&scenario, &spec, &setting, None).unwrap();
            assert_eq!(checks.tools.len(), 2);
            let placements = setting.placements_m();
            for (i, t) in checks.tools.iter().enumerate() {
                assert_eq!(t.buckling.tool, i + 1);
                assert!((t.buckling.placement_from_bit_m - placements[i]).abs() < 5.0);
                assert!(t.pressure_drop_pa.is_none());
            }
            // The whole placement, as the optimizer checks it.
            let (_, model) = crate::analysis::model_with_tools_at(&scenario, &placements).unwrap();
            let rule: ResonanceRule = resonance_rule(&scenario);
            let modes = axial_chain(&model, &spec)
                .modes_in_band(0.0, f * (1.0 + rule.relative_margin) + 1.0)
                .unwrap();
            let whole = rule.check(f, &modes, &model.hot_force_nodes());
            let any = checks.tools.iter().any(|t| t.resonance.violates);
            assert_eq!(whole.violates, any, "at {f} Hz");
            violations += usize::from(any);
            let nearest = checks
                .tools
                .iter()
                .map(|t| t.resonance.margin)
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest == whole.margin || (nearest - whole.margin).abs() < 1e-12,
                "{nearest} vs {}",
                whole.margin
            );
        }
        // The field's 16 Hz cluster (MODEL.md 9): some frequencies here do violate the rule.
        assert!(
            violations > 0 && violations < 5,
            "{violations} of 5 violate"
        );
    }
}
