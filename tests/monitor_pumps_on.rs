//! Pumps-on readings corrected by the hydraulics (MODEL.md 16.1, issue 31 item 1). A
//! synthetic XX-1 log trips up and down off bottom at a known friction factor, once with the
//! pumps off and once with them on. The pumps-on hook loads are the model's pumps-off ones
//! less the flow's uphole forces, written here from the closed forms: the jet impact
//! `ρ·Q·(Q/At)`, the annulus's frictional pressure drop of each interval times the string's
//! envelope `π·OD²/4`, and the wall shear `ΔP·A_annulus/(wetted perimeter)` times the
//! string's share of the perimeter `π·OD`. Both logs must give the factor back within 0.01;
//! without a circulating system the pumps-on readings are flagged and uncorrected.

mod common;

use hotadvisor::analysis::hydraulics::circulating_system;
use hotadvisor::hydraulics::Conduit;
use hotadvisor::job::JobContext;
use hotadvisor::measured::rig_log::parse_rig_csv;
use hotadvisor::monitor::{monitor_log, ModelAt, Monitor, MonitorOptions, Operation};
use hotadvisor::scenario::Scenario;
use std::f64::consts::PI;
use std::sync::atomic::AtomicBool;

const MU: f64 = 0.30;
const FLOW_L_MIN: f64 = 1800.0;
const DT_S: f64 = 1.0;

/// The uphole force of the flow on the string with the bit at `bit_md_m` (N), from the
/// closed forms named in the module documentation.
fn flow_force_n(scenario: &Scenario, bit_md_m: f64, q_m3_s: f64) -> f64 {
    let at = scenario.at_bit_depth(bit_md_m).unwrap();
    let inputs = at.hydraulics.as_ref().unwrap();
    let rho = at.fluid.mud_density_kg_per_m3;
    let jet_n = rho * q_m3_s * q_m3_s / inputs.bit.total_flow_area_m2;
    let system = circulating_system(&at, inputs, None);
    let budget = system.budget(q_m3_s).unwrap();
    let mut annulus_n = 0.0;
    for interval in &system.annulus {
        let Conduit::Annulus {
            hole_diameter_m: dh,
            pipe_outer_diameter_m: od,
        } = interval.conduit
        else {
            unreachable!()
        };
        let drop_pa = budget
            .components
            .iter()
            .find(|c| c.name == interval.name && c.md_from_m == interval.span.md_from_m)
            .unwrap()
            .pressure_drop_pa;
        let area_annulus = PI / 4.0 * (dh * dh - od * od);
        let wall_shear_pa = drop_pa / interval.span.length_m() * area_annulus / (PI * (dh + od));
        annulus_n +=
            drop_pa * PI / 4.0 * od * od + wall_shear_pa * PI * od * interval.span.length_m();
    }
    jet_n + annulus_n
}

/// A CSV log off bottom: slips, pick-up 20 m, stand still, slack-off 20 m, slips; each hook
/// load the model's at `MU` at the row's bit depth, less the flow's force when `pumps_on`.
fn trip_log(scenario: &Scenario, top_md_m: f64, pumps_on: bool) -> String {
    let block_n = scenario.operation.block_weight_n;
    let q = FLOW_L_MIN / 6e4;
    let hole_m = top_md_m + 100.0;
    let mut text = String::from(
        "time_s,bit_depth_m,hole_depth_m,hook_load_kN,rpm,torque_kNm,flow_L_min,spp_kPa\n",
    );
    let mut t = 0.0;
    let (flow, spp) = if pumps_on {
        (FLOW_L_MIN, 15000.0)
    } else {
        (0.0, 0.0)
    };
    let mut row = |bit: f64, hook_n: f64, t: &mut f64| {
        text.push_str(&format!(
            "{t},{bit:.3},{hole_m:.3},{:.4},0,0,{flow},{spp}\n",
            hook_n / 1e3
        ));
        *t += DT_S;
    };
    let hook = |op, bit: f64| {
        let at = ModelAt::new(scenario, bit).unwrap();
        let off = at.value(op, MU, 0.0);
        off - if pumps_on {
            flow_force_n(scenario, bit, q)
        } else {
            0.0
        }
    };
    let bottom = top_md_m + 20.0;
    for _ in 0..30 {
        row(bottom, block_n, &mut t);
    }
    for k in 0..=80 {
        let bit = bottom - 0.25 * k as f64;
        row(bit, hook(Operation::PickUp, bit), &mut t);
    }
    for _ in 0..30 {
        row(top_md_m, hook(Operation::PickUp, top_md_m), &mut t);
    }
    for k in 0..=80 {
        let bit = top_md_m + 0.25 * k as f64;
        row(bit, hook(Operation::SlackOff, bit), &mut t);
    }
    for _ in 0..30 {
        row(bottom, block_n, &mut t);
    }
    text
}

fn run<'a>(scenario: &'a Scenario, text: &str) -> Monitor<'a> {
    let log = parse_rig_csv(text, "trips.csv").unwrap();
    monitor_log(
        scenario,
        &log,
        MonitorOptions::default(),
        &JobContext::quiet(&AtomicBool::new(false)),
    )
}

/// The (operation, factor, reading) of every pick-up and slack-off reading.
fn trip_readings<'m>(m: &'m Monitor) -> Vec<&'m hotadvisor::monitor::Reading> {
    m.readings
        .iter()
        .filter(|r| matches!(r.raw.operation, Operation::PickUp | Operation::SlackOff))
        .collect()
}

#[test]
fn a_pumps_on_log_gives_the_factor_of_the_same_log_pumps_off() {
    let scenario = common::well_xx1();
    assert!(
        scenario.hydraulics.is_some(),
        "XX-1 has its circulating system"
    );
    let top = 3400.0;
    let off = run(&scenario, &trip_log(&scenario, top, false));
    let on = run(&scenario, &trip_log(&scenario, top, true));
    let (off, on) = (trip_readings(&off), trip_readings(&on));
    assert_eq!(off.len(), 2, "a pick-up and a slack-off: {off:?}");
    assert_eq!(on.len(), 2, "a pick-up and a slack-off: {on:?}");
    for (r_off, r_on) in off.iter().zip(&on) {
        assert_eq!(r_off.raw.operation, r_on.raw.operation);
        assert!(!r_off.raw.pumps_on && r_on.raw.pumps_on);
        assert!(r_off.pumps_on_correction.is_none());
        let mu_off = r_off.friction_factor.expect("a pumps-off factor");
        let mu_on = r_on.friction_factor.expect("a corrected pumps-on factor");
        assert!((mu_off - MU).abs() < 0.01, "pumps off {mu_off}");
        assert!(
            (mu_on - mu_off).abs() < 0.01,
            "{:?}: pumps on {mu_on}, pumps off {mu_off}",
            r_on.raw.operation
        );
        // The correction shown is the force the log was written with.
        let c = r_on.pumps_on_correction.expect("a correction");
        println!(
            "{:?} at {:.1} m: pumps off {mu_off:.4}, pumps on corrected {mu_on:.4}; correction {:.1} kN (jet {:.2}, annulus pressure {:.1}, shear {:.1})",
            r_on.raw.operation,
            r_on.raw.bit_md_m,
            c.total_n / 1e3,
            c.jet_impact_n / 1e3,
            c.annulus_pressure_n / 1e3,
            c.annulus_shear_n / 1e3
        );
        let written = flow_force_n(&scenario, r_on.raw.bit_md_m, FLOW_L_MIN / 6e4);
        assert!(
            (c.total_n - written).abs() < 0.01 * written,
            "correction {} N, written {written} N",
            c.total_n
        );
        assert!(c.jet_impact_n > 0.0 && c.annulus_pressure_n > 0.0 && c.annulus_shear_n > 0.0);
        let json = hotadvisor::monitor::json::reading_json(r_on);
        let total = json["pumps_on_correction"]["total_N"].as_f64().unwrap();
        assert!((total - c.total_n).abs() < 1e-6);
    }

    // Without the circulating system the same pumps-on readings stay uncorrected, say so,
    // and their factors are off by more than the tolerance (the correction matters).
    let mut dry = scenario.clone();
    dry.hydraulics = None;
    let m = run(&dry, &trip_log(&scenario, top, true));
    let uncorrected = trip_readings(&m);
    assert_eq!(uncorrected.len(), 2);
    for r in &uncorrected {
        assert!(r.pumps_on_correction.is_none());
        let note = r.pumps_on_note.as_deref().expect("a note");
        assert!(note.contains("no circulating system"), "{note}");
        let mu = r.friction_factor.expect("a factor");
        println!("{:?} uncorrected: {mu:.4}", r.raw.operation);
        assert!((mu - MU).abs() > 0.01, "uncorrected {mu} should miss {MU}");
    }
}
