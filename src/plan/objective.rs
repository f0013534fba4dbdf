//! The plan's objective over the depths (MODEL.md Section 13): the one place the worst case
//! and the mean are formed, for the search's scores and the recommendations' DR alike.

use crate::scenario::PlanObjective;

/// The worst (lowest) or the mean of `values` (one per depth); the worst of none is +∞, the
/// mean of none NaN.
pub fn over_depths(objective: PlanObjective, values: impl IntoIterator<Item = f64>) -> f64 {
    let values = values.into_iter();
    match objective {
        PlanObjective::Worst => values.fold(f64::INFINITY, f64::min),
        PlanObjective::Mean => {
            let (sum, count) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
            sum / count as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worst_and_mean() {
        let v = [0.3, 0.1, 0.2];
        assert_eq!(over_depths(PlanObjective::Worst, v), 0.1);
        assert!((over_depths(PlanObjective::Mean, v) - 0.2).abs() < 1e-15);
    }
}
