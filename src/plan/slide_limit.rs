//! The slide limit depth (MODEL.md Section 13): the first bit depth where the slide margin
//! reaches 0, interpolated linearly between the plan's depths; and the sliding hook load with
//! the HOT that the margin with the tool is taken from.

use crate::analysis::RunMetrics;
use crate::dynamics::BitMode;

/// The sliding hook load with the HOT (N), MODEL.md Section 13: the static sliding hook load
/// `static_sliding_n` plus the run's mean hook-load change; with the rock bit the run's WOB
/// gain `wob_gain_n` is added back, since it is drag saved that the force bit (WOB held at
/// the set point) would show at the hook.
pub fn sliding_hook_load_with_hot_n(
    static_sliding_n: f64,
    run: &RunMetrics,
    wob_gain_n: f64,
    bit: BitMode,
) -> f64 {
    let gain = if bit == BitMode::Rock {
        wob_gain_n
    } else {
        0.0
    };
    static_sliding_n + run.hook_load_change_n() + gain
}

/// The MD (m) where `margin_n` (one value per depth of `depths_m`, increasing) first reaches
/// 0, interpolated between the depths; `None` when it stays positive ("beyond TD"). A
/// margin already ≤ 0 at the first depth gives that depth.
pub fn slide_limit_md(depths_m: &[f64], margin_n: &[f64]) -> Option<f64> {
    let first = margin_n.iter().position(|&m| m <= 0.0)?;
    if first == 0 {
        return Some(depths_m[0]);
    }
    let (d0, d1) = (depths_m[first - 1], depths_m[first]);
    let (m0, m1) = (margin_n[first - 1], margin_n[first]);
    Some(d0 + (d1 - d0) * m0 / (m0 - m1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_the_first_zero_crossing() {
        let d = [1000.0, 2000.0, 3000.0];
        assert_eq!(slide_limit_md(&d, &[30.0, 10.0, -10.0]), Some(2500.0));
        assert_eq!(slide_limit_md(&d, &[30.0, 10.0, 5.0]), None);
        assert_eq!(slide_limit_md(&d, &[-1.0, 10.0, 5.0]), Some(1000.0));
        assert_eq!(slide_limit_md(&d, &[40.0, 0.0, -5.0]), Some(2000.0));
    }
}
