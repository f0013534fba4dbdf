//! The report's drag-reduction maps over HOT placement × amplitude at the best frequency.
//!
//! The feasible region around the best point is often an island between two strongly coupled
//! axial modes (MODEL.md Section 9: a mode moves with the placement), narrower than a cell of a
//! map over the whole search box. So there are two maps: the whole box on an even grid with the
//! best point's own placement and amplitude added as a column and a row (the cell under the
//! best marker is then the best itself, never a neighbour's grey cell), and a fine map around
//! the best that resolves the island.

use super::candidate::Candidate;
use crate::scenario::HotSetting;

/// DR map: placements (m), amplitudes (N), `DR[amplitude][placement]` (NaN where infeasible).
pub type DrMap = (Vec<f64>, Vec<f64>, Vec<Vec<f64>>);

/// Placements across the search box on the whole-box map (before the best's is added).
const BOX_PLACEMENTS: usize = 8;
/// Amplitudes across the search box on the whole-box map (before the best's is added).
const BOX_AMPLITUDES: usize = 6;
/// Fine-map placements on each side of the best, over half a whole-box step.
const NEAR_PLACEMENTS_EACH_SIDE: i32 = 5;
/// Fine-map amplitudes on each side of the best, over half a whole-box step.
const NEAR_AMPLITUDES_EACH_SIDE: i32 = 2;

/// The grid of one map: sorted, distinct placements (m, distance from the bit to the HOT's
/// lower end) and amplitudes (N).
#[derive(Debug, Clone, PartialEq)]
pub struct MapGrid {
    /// Placements (m), ascending.
    pub placements_m: Vec<f64>,
    /// Amplitudes (N), ascending.
    pub amplitudes_n: Vec<f64>,
}

/// `n` evenly spaced values from `lo` to `hi`.
pub(super) fn even(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1).max(1) as f64)
        .collect()
}

/// Sorted, without values within 1e-9 of the previous one.
fn sorted_distinct(mut v: Vec<f64>) -> Vec<f64> {
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
    v
}

/// `best + k·step` for `k` in `−each_side..=each_side`, inside `lo..=hi`, through `snap`.
fn around(
    best: f64,
    step: f64,
    each_side: i32,
    (lo, hi): (f64, f64),
    snap: &dyn Fn(f64) -> f64,
) -> Vec<f64> {
    sorted_distinct(
        (-each_side..=each_side)
            .map(|k| best + k as f64 * step)
            .filter(|v| (lo - 1e-9..=hi + 1e-9).contains(v))
            .map(snap)
            .chain(std::iter::once(best))
            .collect(),
    )
}

impl MapGrid {
    /// The whole search box (`placement_box_m`, `amplitude_box_n`) on an even grid, plus the
    /// best's own placement and amplitude. Placements go through `snap` (the optimizer's
    /// placement snap), so every one is a placement the optimizer could choose.
    pub fn whole_box(
        placement_box_m: (f64, f64),
        amplitude_box_n: (f64, f64),
        best: &HotSetting,
        snap: &dyn Fn(f64) -> f64,
    ) -> Self {
        let (p0, p1) = placement_box_m;
        let (a0, a1) = amplitude_box_n;
        MapGrid {
            placements_m: sorted_distinct(
                even(p0, p1, BOX_PLACEMENTS)
                    .into_iter()
                    .map(snap)
                    .chain(std::iter::once(best.placement_m))
                    .collect(),
            ),
            amplitudes_n: sorted_distinct(
                even(a0, a1, BOX_AMPLITUDES)
                    .into_iter()
                    .chain(std::iter::once(best.amplitude_n))
                    .collect(),
            ),
        }
    }

    /// Around the best: half a whole-box step either side in placement and in amplitude,
    /// inside the box, the best a grid node.
    pub fn near_best(
        placement_box_m: (f64, f64),
        amplitude_box_n: (f64, f64),
        best: &HotSetting,
        snap: &dyn Fn(f64) -> f64,
    ) -> Self {
        let half_step = |(lo, hi): (f64, f64), n: usize| 0.5 * (hi - lo) / (n - 1) as f64;
        let p_step = half_step(placement_box_m, BOX_PLACEMENTS) / NEAR_PLACEMENTS_EACH_SIDE as f64;
        let a_step = half_step(amplitude_box_n, BOX_AMPLITUDES) / NEAR_AMPLITUDES_EACH_SIDE as f64;
        MapGrid {
            placements_m: around(
                best.placement_m,
                p_step,
                NEAR_PLACEMENTS_EACH_SIDE,
                placement_box_m,
                snap,
            ),
            amplitudes_n: around(
                best.amplitude_n,
                a_step,
                NEAR_AMPLITUDES_EACH_SIDE,
                amplitude_box_n,
                &|a| a,
            ),
        }
    }

    /// The settings to evaluate, amplitude-major (row by row), all at `frequency_hz`.
    pub fn settings(&self, frequency_hz: f64) -> Vec<HotSetting> {
        self.amplitudes_n
            .iter()
            .flat_map(|&amplitude_n| {
                self.placements_m
                    .iter()
                    .map(move |&placement_m| HotSetting {
                        amplitude_n,
                        frequency_hz,
                        placement_m,
                        further_placements_m: Default::default(),
                    })
            })
            .collect()
    }

    /// The map from the candidates of [`MapGrid::settings`], in that order: DR where
    /// feasible, NaN where not.
    pub fn map(&self, evaluated: &[Candidate]) -> DrMap {
        let n = self.placements_m.len();
        let values = evaluated
            .chunks(n.max(1))
            .take(self.amplitudes_n.len())
            .map(|row| {
                row.iter()
                    .map(|c| {
                        if c.feasible {
                            c.metrics.drag_reduction
                        } else {
                            f64::NAN
                        }
                    })
                    .collect()
            })
            .collect();
        (self.placements_m.clone(), self.amplitudes_n.clone(), values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn best() -> HotSetting {
        HotSetting {
            amplitude_n: 40e3,
            frequency_hz: 23.4,
            placement_m: 480.0,
            further_placements_m: Default::default(),
        }
    }

    #[test]
    fn whole_box_holds_the_best_as_a_node() {
        let snap = |d: f64| (d / 5.0).round() * 5.0;
        let g = MapGrid::whole_box((100.0, 800.0), (10e3, 40e3), &best(), &snap);
        assert!(g.placements_m.contains(&480.0), "{:?}", g.placements_m);
        assert!(g.amplitudes_n.contains(&40e3));
        // 8 even placements (snapped) + the best; 40 kN is already the top amplitude.
        assert_eq!(g.placements_m.len(), 9);
        assert_eq!(g.amplitudes_n.len(), 6);
        assert!(g.placements_m.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(g.settings(23.4).len(), 54);
    }

    #[test]
    fn near_map_spans_half_a_box_step_each_side_inside_the_box() {
        let snap = |d: f64| (d / 5.0).round() * 5.0;
        let g = MapGrid::near_best((100.0, 800.0), (10e3, 40e3), &best(), &snap);
        // Placement: whole-box step 100 m, so 430..530 m in 10 m steps.
        assert_eq!(g.placements_m.first(), Some(&430.0));
        assert_eq!(g.placements_m.last(), Some(&530.0));
        assert_eq!(g.placements_m.len(), 11);
        // Amplitude: step 6 kN, half of it below 40 kN (the box's top) in 1.5 kN steps.
        assert_eq!(g.amplitudes_n, vec![37e3, 38.5e3, 40e3]);
    }
}
