//! Field friction factors reach every scheme (MODEL.md Section 6, v5): the lab laws give the
//! shape, the factor the level. With factors set, every scheme's static state is the
//! `coulomb` one with the same factors; the dynamics start from it and stay in equilibrium
//! without the HOT (every scheme but `dr`); the mesh splits at the casing shoe.

mod common;

use common::{repo, scenario_from};
use hotadvisor::analysis::{model_at, FactorSource, StaticAnalysis};
use hotadvisor::dynamics::{simulate, BitMode, FrictionScheme, RunSpec};
use hotadvisor::scenario::Scenario;

/// The shoe of the casing added to the reference well (m MD), in the 30° tangent.
const SHOE_MD_M: f64 = 1502.5;

/// The reference well with a 9 5/8 in casing to `SHOE_MD_M`, a cased factor 0.20 and an
/// open-hole factor 0.30 (the example), under `scheme`.
fn with_factors(scheme: FrictionScheme) -> Scenario {
    let text = std::fs::read_to_string(repo("scenarios/well-xx1.toml"))
        .unwrap()
        .replacen(
            "open_hole_diameter = \"171.5 mm\"",
            &format!("open_hole_diameter = \"171.5 mm\"\nfriction_factor_cased = 0.20\nfriction_factor_open_hole = 0.30\n\n[[wellbore.casing]]\nname = \"9 5/8 in\"\nshoe_md = \"{SHOE_MD_M} m\"\nid = \"8.535 in\""),
            1,
        );
    let mut s = scenario_from(&text);
    s.friction.scheme = scheme;
    s
}

#[test]
fn factors_and_their_source_are_resolved_per_interval() {
    let s = with_factors(FrictionScheme::DrDahl);
    let [cased, open] = s.field_factors();
    assert_eq!((cased.mu, cased.source), (0.20, FactorSource::ScenarioKey));
    assert_eq!((open.mu, open.source), (0.30, FactorSource::ScenarioKey));
    let reference = common::well_xx1();
    let [cased, open] = reference.field_factors();
    assert_eq!(cased.source, FactorSource::DrAtSlidingVelocity);
    assert_eq!(open.mu, reference.sliding_mu());
    let mut coulomb = common::well_xx1();
    coulomb.friction.scheme = FrictionScheme::Coulomb;
    let open = coulomb.field_factor(false);
    assert_eq!(
        (open.mu, open.source),
        (coulomb.friction.coulomb_mu, FactorSource::CoulombMu)
    );
    assert!(s
        .field_factor_line()
        .contains("open hole μ 0.3000 (wellbore.friction_factor_open_hole)"));
}

#[test]
fn the_mesh_splits_at_the_casing_shoe() {
    let s = with_factors(FrictionScheme::DrDahl);
    let mesh = s.mesh().unwrap();
    assert!(
        mesh.node_md_m
            .iter()
            .any(|&md| (md - SHOE_MD_M).abs() < 1e-6),
        "no node at the shoe"
    );
    let mu = s.element_mu(&mesh);
    for e in 0..mesh.elements() {
        let (top, bottom) = (mesh.node_md_m[e], mesh.node_md_m[e + 1]);
        assert!(
            !(top < SHOE_MD_M - 1e-6 && bottom > SHOE_MD_M + 1e-6),
            "element {e} straddles the shoe"
        );
        let expected = if bottom <= SHOE_MD_M + 1e-6 {
            0.20
        } else {
            0.30
        };
        assert_eq!(mu[e], expected, "element {e} at {top:.1}–{bottom:.1} m");
        assert!(mesh.element_length_m[e] <= 5.0 + 1e-9);
    }
}

#[test]
fn every_scheme_gives_the_coulomb_static_hook_loads_with_the_same_factors() {
    let coulomb = StaticAnalysis::compute(&with_factors(FrictionScheme::Coulomb), &[0.2]).unwrap();
    let unscaled = StaticAnalysis::compute(&common::well_xx1(), &[0.2]).unwrap();
    let drag_change = coulomb.summary.sliding_drag_n / unscaled.summary.sliding_drag_n - 1.0;
    assert!(
        drag_change > 0.05,
        "the factors should move the sliding drag: {drag_change:+.4}"
    );
    for scheme in FrictionScheme::ALL {
        let s = with_factors(scheme);
        let a = StaticAnalysis::compute(&s, &[0.2]).unwrap();
        let (x, c) = (&a.summary, &coulomb.summary);
        for (what, got, want) in [
            ("sliding", x.hook_load_n, c.hook_load_n),
            ("pick-up", x.pickup_hook_load_n, c.pickup_hook_load_n),
            ("slack-off", x.slackoff_hook_load_n, c.slackoff_hook_load_n),
            (
                "rotating on bottom",
                x.rotating_on_hook_load_n,
                c.rotating_on_hook_load_n,
            ),
            ("torque off bottom", x.torque_off_n_m, c.torque_off_n_m),
            ("torque on bottom", x.torque_on_n_m, c.torque_on_n_m),
        ] {
            assert_eq!(got, want, "{scheme}: {what}");
        }
        // The dynamics start from the same state, and the D-R law is scaled to the factor:
        // s·μDR(vs)·N is the node's sliding friction μf·N.
        let (_, model) = model_at(&s, 400.0).unwrap();
        let (_, reference) = model_at(&with_factors(FrictionScheme::Coulomb), 400.0).unwrap();
        assert_eq!(
            model.static_hook_load_n, reference.static_hook_load_n,
            "{scheme}"
        );
        let mu_dr = s.friction.dieterich_ruina.mu(s.sliding_velocity_m_per_s());
        for j in 0..model.nodes() {
            let scaled = mu_dr * model.node_dr_normal_force_n[j];
            let friction = model.node_sliding_friction_n[j];
            assert!(
                (scaled - friction).abs() <= 1e-12 * friction.abs().max(1.0),
                "{scheme} node {j}: {scaled} vs {friction}"
            );
        }
    }
}

#[test]
fn with_factors_the_string_stays_in_equilibrium_without_the_hot() {
    use FrictionScheme::{Coulomb, Dahl, DrDahl, DrEmpirical};
    for scheme in [Coulomb, Dahl, DrDahl, DrEmpirical] {
        let s = with_factors(scheme);
        let (_, model) = model_at(&s, 206.3).unwrap();
        for bit in [BitMode::Rock, BitMode::Force] {
            let spec = RunSpec {
                duration_s: 6.0,
                averaging_s: 2.0,
                record_series: false,
                bit,
                ..RunSpec::full(&s)
            }
            .with_hot(0.0, 15.0);
            let r = simulate(&model, &spec, 206.3, vec![]).unwrap();
            let hook = (r.hook_load.mean - r.hook_load_static_n) / r.hook_load_static_n;
            let wob = (r.wob.mean - s.operation.wob_n) / s.operation.wob_n;
            assert!(
                hook.abs() < 1e-3,
                "{scheme} {bit:?}: hook load moved by {hook:.3e}"
            );
            assert!(wob.abs() < 1e-3, "{scheme} {bit:?}: WOB moved by {wob:.3e}");
            assert!(
                r.drag_reduction.abs() < 1e-3,
                "{scheme} {bit:?}: DR {}",
                r.drag_reduction
            );
        }
    }
}
