//! The synthetic slides of `calibrate hot` and the monitor's learning of the tool's effect
//! (MODEL.md 16.1): slide readings and rig logs written from the model at a known `δ0`.
//! Included by `tests/calibrate_hot.rs` and `tests/monitor_hot_learning.rs` with `#[path]`.

use hotadvisor::calibrate::{slide_drags, tool_drag, HotUnknown, SlideReading};
use hotadvisor::scenario::Scenario;

/// Two bit depths, two WOBs each.
pub const SLIDES: [(f64, f64); 4] = [
    (3450.0, 50e3),
    (3450.0, 70e3),
    (3600.0, 50e3),
    (3600.0, 70e3),
];

/// A slide reading at `bit_md_m` with `wob_n` and `hook_load_n`.
pub fn reading(bit_md_m: f64, wob_n: f64, hook_load_n: f64) -> SlideReading {
    SlideReading {
        time_s: 0.0,
        bit_md_m,
        hook_load_n,
        wob_n,
        place: format!("synthetic slide at {bit_md_m} m"),
    }
}

/// The frictionless hook load at a slide, and its drag with the tool at `delta0_mm` (or the
/// static drag without the tool for `None`).
pub fn truth(scenario: &Scenario, bit_md_m: f64, wob_n: f64, delta0_mm: Option<f64>) -> (f64, f64) {
    let probe = reading(bit_md_m, wob_n, 0.0);
    let drags = slide_drags(scenario, &probe).unwrap();
    let drag = match delta0_mm {
        Some(d) => {
            tool_drag(scenario, &probe, HotUnknown::Delta0, d)
                .unwrap()
                .drag_with_hot_n
        }
        None => drags.drag_without_hot_n,
    };
    (drags.frictionless_hook_load_n, drag)
}

/// A rig-log CSV: in slips, then each slide (on bottom, pumping, not rotating) with its hook
/// load and WOB and a ±`noise_n` pattern on every sample, then in slips.
pub fn slide_log(scenario: &Scenario, slides: &[(f64, f64, f64)], noise_n: f64) -> String {
    let block_kn = scenario.operation.block_weight_n / 1e3;
    let mut text = String::from(
        "time_s,bit_depth_m,hole_depth_m,hook_load_kN,rpm,torque_kNm,flow_L_min,spp_kPa,wob_kN\n",
    );
    let mut k = 0usize;
    let mut row = |bit: f64, hook_n: f64, flow: f64, wob_n: f64, noise: f64| {
        let pattern = (k * 7919 % 13) as f64 / 6.0 - 1.0;
        text.push_str(&format!(
            "{},{bit:.3},{:.3},{:.4},0,3.0,{flow},{},{:.4}\n",
            2.0 * k as f64,
            bit + 0.05,
            (hook_n + noise * pattern) / 1e3,
            if flow > 0.0 { 15000 } else { 0 },
            wob_n / 1e3
        ));
        k += 1;
    };
    for &(bit, wob_n, hook_n) in slides {
        for _ in 0..20 {
            row(bit - 1.0, block_kn * 1e3, 0.0, 0.0, 0.0);
        }
        for _ in 0..60 {
            row(bit, hook_n, 1800.0, wob_n, noise_n);
        }
    }
    for _ in 0..20 {
        row(slides[slides.len() - 1].0, block_kn * 1e3, 0.0, 0.0, 0.0);
    }
    text
}
