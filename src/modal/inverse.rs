//! Eigenvectors of the mass-scaled tridiagonal matrix by inverse iteration at the bisected
//! eigenvalues (MODEL.md Section 9), O(n) per mode plus re-orthogonalisation inside clusters.
//!
//! This follows LAPACK `dstein`: the shifted matrix `A − σI` is factorised by Gaussian
//! elimination with partial pivoting (the Thomas algorithm with row interchanges, which stays
//! stable although `A − σI` is indefinite and nearly singular), tiny pivots of `U` are replaced
//! by `±ε‖A‖`, a deterministic pseudo-random start vector is iterated, and eigenvalues closer
//! than `10⁻³‖A‖` to their neighbour are treated as a cluster whose vectors are kept orthogonal
//! by modified Gram–Schmidt.

use super::tridiag::SymTridiag;
use crate::rng::SplitMix64;

/// Neighbouring eigenvalues closer than this fraction of `‖A‖` form a cluster (as in `dstein`).
const CLUSTER_FRACTION: f64 = 1e-3;
/// Most inverse-iteration solves per eigenvector.
const MAX_SOLVES: usize = 5;
/// Solves done after the residual test first passes (`dstein` uses 2 in total with its test).
const EXTRA_SOLVES: usize = 1;

/// LU factors of a tridiagonal `T` with partial pivoting: `P T = L U`, `U` upper with two
/// super-diagonals (LAPACK `dgttrf` layout).
struct PivotedLu {
    /// Multipliers of `L`.
    dl: Vec<f64>,
    /// Diagonal of `U` (small entries replaced by `±tol`).
    d: Vec<f64>,
    /// First super-diagonal of `U`.
    du: Vec<f64>,
    /// Second super-diagonal of `U` (non-zero only after an interchange).
    du2: Vec<f64>,
    /// Whether rows `i` and `i + 1` were interchanged at step `i`.
    swapped: Vec<bool>,
}

impl PivotedLu {
    /// Factorises `A − σI`; pivots of `U` smaller than `tol` in magnitude become `±tol`.
    fn new(t: &SymTridiag, sigma: f64, tol: f64) -> Self {
        let n = t.len();
        let mut d: Vec<f64> = t.diag.iter().map(|a| a - sigma).collect();
        let mut dl = t.off.clone();
        let mut du = t.off.clone();
        let mut du2 = vec![0.0; n.saturating_sub(2)];
        let mut swapped = vec![false; n.saturating_sub(1)];
        for i in 0..n.saturating_sub(1) {
            if d[i].abs() >= dl[i].abs() {
                if d[i] != 0.0 {
                    let fact = dl[i] / d[i];
                    dl[i] = fact;
                    d[i + 1] -= fact * du[i];
                }
            } else {
                let fact = d[i] / dl[i];
                d[i] = dl[i];
                dl[i] = fact;
                let temp = du[i];
                du[i] = d[i + 1];
                d[i + 1] = temp - fact * d[i + 1];
                if i + 2 < n {
                    du2[i] = du[i + 1];
                    du[i + 1] *= -fact;
                }
                swapped[i] = true;
            }
        }
        for di in &mut d {
            if di.abs() < tol {
                *di = if *di < 0.0 { -tol } else { tol };
            }
        }
        Self {
            dl,
            d,
            du,
            du2,
            swapped,
        }
    }

    /// Solves `(A − σI) x = b` in place.
    fn solve(&self, b: &mut [f64]) {
        let n = self.d.len();
        for i in 0..n.saturating_sub(1) {
            if self.swapped[i] {
                let temp = b[i];
                b[i] = b[i + 1];
                b[i + 1] = temp - self.dl[i] * b[i];
            } else {
                b[i + 1] -= self.dl[i] * b[i];
            }
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            if i + 1 < n {
                s -= self.du[i] * b[i + 1];
            }
            if i + 2 < n {
                s -= self.du2[i] * b[i + 2];
            }
            b[i] = s / self.d[i];
        }
    }
}

fn norm2(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn scale(x: &mut [f64], s: f64) {
    x.iter_mut().for_each(|v| *v *= s);
}

/// Unit eigenvectors `y` of `Â` (Euclidean norm 1) for its ascending eigenvalues `lambdas`
/// (scaled units, see `tridiag`).
pub(crate) fn eigenvectors(t: &SymTridiag, lambdas: &[f64]) -> Vec<Vec<f64>> {
    let n = t.len();
    let eps = f64::EPSILON;
    // The stored matrix has ‖Â‖∞ = 1 (see `tridiag`), so ε‖Â‖ = ε.
    let pivot_tol = eps;
    let cluster_gap = CLUSTER_FRACTION;
    let mut vectors: Vec<Vec<f64>> = Vec::with_capacity(lambdas.len());
    let mut cluster_start = 0;
    let mut prev_shift = f64::NEG_INFINITY;
    for (j, &lambda) in lambdas.iter().enumerate() {
        let mut shift = lambda;
        if j > 0 {
            if lambda - lambdas[j - 1] > cluster_gap {
                cluster_start = j;
            } else {
                // Equal (to rounding) eigenvalues get distinct shifts, as in `dstein`.
                let pert = (10.0 * eps * lambda.abs()).max(t.pivmin);
                if shift - prev_shift < pert {
                    shift = prev_shift + pert;
                }
            }
        }
        prev_shift = shift;
        let lu = PivotedLu::new(t, shift, pivot_tol);
        let residual_tol = (1e3 * eps).max(1e-11 * shift.abs());
        let mut rng = SplitMix64::new(0x5EED_0000_0000_0000 ^ (j as u64).wrapping_mul(0x2545_F491));
        let mut x: Vec<f64> = (0..n).map(|_| rng.next_signed_unit()).collect();
        let mut passed = 0;
        for _ in 0..MAX_SOLVES {
            let nx = norm2(&x);
            if nx > 0.0 && nx.is_finite() {
                scale(&mut x, 1.0 / nx);
            }
            lu.solve(&mut x);
            for v in &vectors[cluster_start..j] {
                let dot: f64 = v.iter().zip(&x).map(|(a, b)| a * b).sum();
                x.iter_mut().zip(v).for_each(|(xi, vi)| *xi -= dot * vi);
            }
            // ‖(A − σI) ŷ‖ ≈ 1/‖y‖ for the unit vector ŷ = y/‖y‖.
            let growth = norm2(&x);
            if growth * residual_tol >= 1.0 {
                passed += 1;
                if passed > EXTRA_SOLVES {
                    break;
                }
            }
        }
        let nx = norm2(&x);
        if nx > 0.0 && nx.is_finite() {
            scale(&mut x, 1.0 / nx);
        }
        vectors.push(x);
    }
    vectors
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small indefinite tridiagonal whose LU needs row interchanges.
    fn matrix() -> SymTridiag {
        SymTridiag {
            diag: vec![0.01, 0.3, -0.2, 0.05, 0.4],
            off: vec![-0.5, 0.25, -0.3, 0.1],
            off_sq: vec![0.25, 0.0625, 0.09, 0.01],
            inv_sqrt_mass: vec![1.0; 5],
            scale: 1.0,
            pivmin: f64::MIN_POSITIVE,
        }
    }

    fn times(t: &SymTridiag, sigma: f64, x: &[f64]) -> Vec<f64> {
        let n = x.len();
        (0..n)
            .map(|i| {
                let mut s = (t.diag[i] - sigma) * x[i];
                if i > 0 {
                    s += t.off[i - 1] * x[i - 1];
                }
                if i + 1 < n {
                    s += t.off[i] * x[i + 1];
                }
                s
            })
            .collect()
    }

    #[test]
    fn pivoted_solve_inverts_the_shifted_matrix() {
        let t = matrix();
        let sigma = 0.07;
        let lu = PivotedLu::new(&t, sigma, 1e-300);
        assert!(lu.swapped.iter().any(|&s| s));
        let rhs = [1.0, -2.0, 0.5, 3.0, -1.0];
        let mut x = rhs.to_vec();
        lu.solve(&mut x);
        for (a, b) in times(&t, sigma, &x).iter().zip(rhs) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }
}
