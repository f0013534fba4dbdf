//! Deterministic space-filling designs for the optimizer's start (Latin hypercube from a
//! seeded SplitMix64 generator: the same seed gives the same points on any machine).

use crate::rng::SplitMix64;

/// `count` points of a Latin hypercube in `[0, 1]^dims`: each dimension's range is cut into
/// `count` strata and every stratum holds exactly one point.
pub fn latin_hypercube(count: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64::new(seed);
    let mut columns: Vec<Vec<f64>> = Vec::with_capacity(dims);
    for _ in 0..dims {
        let mut strata: Vec<usize> = (0..count).collect();
        for i in (1..count).rev() {
            let j = (rng.next_u64() % (i as u64 + 1)) as usize;
            strata.swap(i, j);
        }
        columns.push(
            strata
                .iter()
                .map(|&s| (s as f64 + rng.next_f64()) / count as f64)
                .collect(),
        );
    }
    (0..count)
        .map(|i| columns.iter().map(|c| c[i]).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_point_per_stratum_and_reproducible() {
        let a = latin_hypercube(10, 3, 7);
        assert_eq!(a, latin_hypercube(10, 3, 7));
        for d in 0..3 {
            let mut strata: Vec<usize> = a.iter().map(|p| (p[d] * 10.0) as usize).collect();
            strata.sort();
            assert_eq!(strata, (0..10).collect::<Vec<_>>());
        }
    }
}
