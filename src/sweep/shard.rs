//! `--shard K/N`: the share of a sweep one machine runs. Point `i` belongs to shard
//! `(i mod N) + 1`, so shards are balanced, interleaved across the grid (each sees every part
//! of it) and deterministic. N must divide the point count, so every shard has the same size.

use super::{SweepError, SweepInput};

/// Shard K of N (1-based K).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard (1 ≤ k ≤ n).
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl Shard {
    /// Parse `K/N`.
    pub fn parse(text: &str) -> Result<Shard, SweepError> {
        let bad = || {
            SweepError::usage(
                SweepInput::Shard,
                format!("expected K/N with 1 ≤ K ≤ N (e.g. 2/4), found `{text}`"),
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let k: usize = k.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if k == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }

    /// Refuse a shard count that does not divide `points`, listing the divisors.
    pub fn check_divides(&self, points: usize) -> Result<(), SweepError> {
        if self.n <= points && points % self.n == 0 {
            return Ok(());
        }
        let divisors: Vec<String> = (1..=points)
            .filter(|d| points % d == 0)
            .map(|d| d.to_string())
            .collect();
        let shown = if divisors.len() > 12 {
            format!("{}, ...", divisors[..12].join(", "))
        } else {
            divisors.join(", ")
        };
        Err(SweepError::usage(
            SweepInput::Shard,
            format!("{self}: the grid has {points} points, which {} shards do not divide; use a divisor of {points} ({shown})", self.n),
        ))
    }

    /// Whether point `index` belongs to this shard.
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_membership() {
        let s = Shard::parse("2/3").unwrap();
        assert_eq!(s, Shard { k: 2, n: 3 });
        assert_eq!(
            (0..9).filter(|&i| s.contains(i)).collect::<Vec<_>>(),
            vec![1, 4, 7]
        );
        for bad in ["0/3", "4/3", "3", "a/b", "1/0", ""] {
            assert!(Shard::parse(bad).unwrap_err().is_usage(), "{bad}");
        }
    }

    #[test]
    fn shards_partition_the_grid() {
        for n in [1, 2, 3, 4, 6, 12] {
            let mut count = [0; 12];
            for k in 1..=n {
                (0..12)
                    .filter(|&i| Shard { k, n }.contains(i))
                    .for_each(|i| count[i] += 1);
            }
            assert!(count.iter().all(|&c| c == 1), "n = {n}");
        }
    }

    #[test]
    fn non_divisors_are_refused_with_the_divisors() {
        let e = Shard::parse("3/7")
            .unwrap()
            .check_divides(96)
            .unwrap_err()
            .to_string();
        assert_eq!(e, "the shard: 3/7: the grid has 96 points, which 7 shards do not divide; use a divisor of 96 (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 96)");
        assert!(Shard::parse("1/5").unwrap().check_divides(4).is_err());
        assert!(Shard::parse("4/4").unwrap().check_divides(8).is_ok());
    }
}
