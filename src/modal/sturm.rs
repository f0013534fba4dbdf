//! Sturm-sequence counting and bisection for the eigenvalues `λ = ω²` of the mass-scaled
//! tridiagonal matrix (MODEL.md Section 9).

use super::tridiag::SymTridiag;

/// Relative precision to which bisection pins each eigenvalue `λ`.
const RELATIVE_TOLERANCE: f64 = 1e-13;
/// Safety cap on bisection steps per eigenvalue (the float interval is exhausted long before:
/// halving from 1 down to `2·pivmin` takes about 1022 steps).
const MAX_STEPS: usize = 1100;
/// Eigenvalues bisected in lockstep. The Sturm recurrence is a chain of dependent divisions;
/// running several independent chains side by side lets the CPU overlap them.
const LANES: usize = 4;

/// The LDLᵀ pivot guard: a pivot of magnitude at most `pivmin` becomes `−pivmin`, which keeps
/// the recurrence finite (LAPACK `dlaebz`).
#[inline(always)]
fn guard(d: f64, pivmin: f64) -> f64 {
    if d.abs() <= pivmin {
        -pivmin
    } else {
        d
    }
}

/// Number of eigenvalues of `Â` strictly below `lambda` (scaled units, see `tridiag`): the
/// number of negative pivots of the LDLᵀ factorisation of `Â − λI` (Sylvester's law of inertia).
pub(crate) fn count_below(t: &SymTridiag, lambda: f64) -> usize {
    count_below_lanes(t, [lambda; 1])[0]
}

/// [`count_below`] at several shifts at once.
fn count_below_lanes<const L: usize>(t: &SymTridiag, lambda: [f64; L]) -> [usize; L] {
    let mut d = [0.0; L];
    let mut count = [0usize; L];
    for p in 0..L {
        d[p] = guard(t.diag[0] - lambda[p], t.pivmin);
        count[p] = usize::from(d[p] < 0.0);
    }
    for (a, b2) in t.diag[1..].iter().zip(&t.off_sq) {
        for p in 0..L {
            d[p] = guard((a - lambda[p]) - b2 / d[p], t.pivmin);
            count[p] += usize::from(d[p] < 0.0);
        }
    }
    count
}

/// Brackets of the wanted eigenvalues: `lo[j]` has a count `<= first + j`, `hi[j]` a count
/// `> first + j`; both are non-decreasing in `j`.
struct Brackets {
    first: usize,
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Brackets {
    /// Whether eigenvalue `j`'s bracket is narrow enough (or cannot be split any further).
    fn converged(&self, j: usize, pivmin: f64) -> bool {
        let (l, h) = (self.lo[j], self.hi[j]);
        let tol = (RELATIVE_TOLERANCE * l.abs().max(h.abs())).max(2.0 * pivmin);
        let mid = 0.5 * (l + h);
        h - l <= tol || mid <= l || mid >= h
    }

    /// Narrows every bracket with the fact `count_below(x) == c`.
    fn update(&mut self, x: f64, c: usize) {
        let wanted = self.lo.len();
        // Indices first + j with j < c − first have their eigenvalue below x.
        let split = c.saturating_sub(self.first).min(wanted);
        for h in self.hi[..split].iter_mut().rev() {
            if *h > x {
                *h = x;
            } else {
                break;
            }
        }
        for l in self.lo[split..].iter_mut() {
            if *l < x {
                *l = x;
            } else {
                break;
            }
        }
    }
}

/// The eigenvalues with indices `first..first + wanted` (0-based, ascending), given an interval
/// `[lam_lo, lam_hi]` with `count_below(lam_lo) == first` and
/// `count_below(lam_hi) == first + wanted`. Every count taken narrows the brackets of all the
/// wanted eigenvalues, so each starts from the tightest interval known; eigenvalues whose
/// brackets coincide are split by multisection (equally spaced points) rather than all at
/// the same midpoint.
pub(crate) fn bisect(
    t: &SymTridiag,
    lam_lo: f64,
    lam_hi: f64,
    first: usize,
    wanted: usize,
) -> Vec<f64> {
    let mut b = Brackets {
        first,
        lo: vec![lam_lo; wanted],
        hi: vec![lam_hi; wanted],
    };
    let mut out = vec![0.0; wanted];
    let mut lanes: [Option<(usize, usize)>; LANES] = [None; LANES]; // (eigenvalue, steps)
    let mut next = 0;
    loop {
        // Retire converged eigenvalues and give idle lanes new ones.
        for lane in lanes.iter_mut() {
            loop {
                match *lane {
                    Some((j, steps)) if steps >= MAX_STEPS || b.converged(j, t.pivmin) => {
                        out[j] = 0.5 * (b.lo[j] + b.hi[j]);
                        *lane = None;
                    }
                    Some(_) => break,
                    None if next < wanted => {
                        *lane = Some((next, 0));
                        next += 1;
                    }
                    None => break,
                }
            }
        }
        let mut active: Vec<usize> = lanes.iter().flatten().map(|&(j, _)| j).collect();
        if active.is_empty() {
            break;
        }
        active.sort_unstable();
        // Sample points: lanes sharing one bracket split it into equal parts.
        let mut points = [0.0; LANES];
        let mut i = 0;
        while i < active.len() {
            let (l, h) = (b.lo[active[i]], b.hi[active[i]]);
            let mut g = 1;
            while i + g < active.len() && b.lo[active[i + g]] == l && b.hi[active[i + g]] == h {
                g += 1;
            }
            for r in 0..g {
                let x = l + (h - l) * (r + 1) as f64 / (g + 1) as f64;
                // Stay strictly inside the bracket (it is wider than the tolerance).
                points[i + r] = if x > l && x < h { x } else { 0.5 * (l + h) };
            }
            i += g;
        }
        for p in active.len()..LANES {
            points[p] = points[0];
        }
        let counts = count_below_lanes(t, points);
        for p in 0..active.len() {
            b.update(points[p], counts[p]);
        }
        for (_, steps) in lanes.iter_mut().flatten() {
            *steps += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 3×3 matrix [[2, −1, 0], [−1, 2, −1], [0, −1, 2]] / 4 (Gershgorin norm 1) has the
    /// eigenvalues (2 − √2)/4, 2/4, (2 + √2)/4.
    fn three() -> SymTridiag {
        SymTridiag {
            diag: vec![0.5; 3],
            off: vec![-0.25; 2],
            off_sq: vec![0.0625; 2],
            inv_sqrt_mass: vec![1.0; 3],
            scale: 1.0,
            pivmin: f64::MIN_POSITIVE,
        }
    }

    #[test]
    fn counts_and_bisection_on_a_known_matrix() {
        let t = three();
        let exact = [(2.0 - 2f64.sqrt()) / 4.0, 0.5, (2.0 + 2f64.sqrt()) / 4.0];
        assert_eq!(count_below(&t, 0.0), 0);
        assert_eq!(count_below(&t, 0.3), 1);
        // Exactly at an eigenvalue: a zero pivot, guarded, and counted consistently.
        let at = count_below(&t, 0.5);
        assert!(at == 1 || at == 2);
        assert_eq!(count_below(&t, 1.0), 3);
        let all = bisect(&t, 0.0, 1.0, 0, 3);
        for (a, e) in all.iter().zip(exact) {
            assert!((a - e).abs() < 1e-13 * e, "{a} vs {e}");
        }
        let upper = bisect(&t, 0.3, 1.0, 1, 2);
        assert!((upper[0] - exact[1]).abs() < 1e-13 && (upper[1] - exact[2]).abs() < 1e-13);
    }
}
