//! Which evaluated settings count as different recommendations: the one rule of `optimize`
//! and `plan` (docs/decisions.md, "One distinctness rule").

use crate::scenario::HotSetting;

/// Frequencies closer than this are one recommendation (Hz): the width of the ±5 %
/// resonance margin at the top of the usual 10–20 Hz box, so two settings closer than this
/// share one modal neighbourhood.
pub const DISTINCT_FREQUENCY_HZ: f64 = 1.0;

/// Placements closer than this many elements are one recommendation (the placement is
/// resolved to one element; two apart is the least change the model can tell).
pub const DISTINCT_PLACEMENT_ELEMENTS: f64 = 2.0;

/// Whether `b` is a different recommendation from `a`: placements at least
/// [`DISTINCT_PLACEMENT_ELEMENTS`] elements (`element_length_m` each) apart, or frequencies
/// more than [`DISTINCT_FREQUENCY_HZ`] apart. The amplitude is no criterion: with a tool it
/// follows the flow as the frequency does, and in the free box a stronger setting at the same
/// place and frequency is the same advice turned up (docs/decisions.md).
pub fn distinct(a: &HotSetting, b: &HotSetting, element_length_m: f64) -> bool {
    (a.placement_m - b.placement_m).abs() >= DISTINCT_PLACEMENT_ELEMENTS * element_length_m
        || (a.frequency_hz - b.frequency_hz).abs() > DISTINCT_FREQUENCY_HZ
}

/// The best `count` distinct items of `pool` (score, item): by score, highest first (equal
/// scores in the pool's order), each kept when it is [`distinct`] from every one kept before.
pub fn best_distinct<T>(
    mut pool: Vec<(f64, T)>,
    setting: impl Fn(&T) -> &HotSetting,
    count: usize,
    element_length_m: f64,
) -> Vec<T> {
    pool.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut kept: Vec<T> = Vec::new();
    for (_, item) in pool {
        if kept.len() == count {
            break;
        }
        if kept
            .iter()
            .all(|k| distinct(setting(k), setting(&item), element_length_m))
        {
            kept.push(item);
        }
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_rule_on_each_variable() {
        let a = HotSetting::single(20e3, 15.0, 400.0);
        let h = 5.0;
        assert!(!distinct(&a, &HotSetting::single(21e3, 15.9, 405.0), h));
        assert!(!distinct(&a, &HotSetting::single(35e3, 15.0, 400.0), h));
        assert!(distinct(&a, &HotSetting::single(20e3, 15.0, 410.0), h));
        assert!(distinct(&a, &HotSetting::single(20e3, 16.1, 400.0), h));
        let pool = vec![
            (0.20, HotSetting::single(20e3, 15.0, 400.0)),
            (0.25, HotSetting::single(20e3, 15.0, 405.0)),
            (0.22, HotSetting::single(20e3, 15.0, 500.0)),
            (0.10, HotSetting::single(30e3, 15.5, 400.0)),
        ];
        let best = best_distinct(pool, |s| s, 2, h);
        assert_eq!(
            best.iter().map(|s| s.placement_m).collect::<Vec<_>>(),
            [405.0, 500.0]
        );
    }
}
