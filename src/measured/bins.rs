//! Hook loads binned by bit depth: the median and count of the samples in each bin, so a fit
//! solves the model once per bin depth instead of once per sample (issue 14 item 6).

/// One bin of samples (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DepthBin {
    /// Median bit depth of the samples in the bin (m MD): where the model is evaluated.
    pub md_m: f64,
    /// Median measured hook load (N).
    pub hook_load_n: f64,
    /// Samples in the bin.
    pub count: usize,
    /// 1-based line of the bin's first sample in its file (for messages).
    pub line: u64,
}

/// Bins `(md_m, hook_load_n, line)` samples by bit depth into bins of `width_m` (aligned on
/// multiples of the width); returns the bins in increasing depth. A width of 0 gives one bin
/// per distinct depth.
pub fn bin_by_depth(samples: &[(f64, f64, u64)], width_m: f64) -> Vec<DepthBin> {
    let key = |md: f64| -> i64 {
        if width_m > 0.0 {
            (md / width_m).floor() as i64
        } else {
            0
        }
    };
    let mut sorted: Vec<(f64, f64, u64)> = samples.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.2.cmp(&b.2)));
    let mut bins = Vec::new();
    let mut start = 0;
    while start < sorted.len() {
        let k = key(sorted[start].0);
        let first_md = sorted[start].0;
        let mut end = start + 1;
        while end < sorted.len()
            && if width_m > 0.0 {
                key(sorted[end].0) == k
            } else {
                sorted[end].0 == first_md
            }
        {
            end += 1;
        }
        let group = &sorted[start..end];
        let mut md: Vec<f64> = group.iter().map(|s| s.0).collect();
        let mut hook: Vec<f64> = group.iter().map(|s| s.1).collect();
        bins.push(DepthBin {
            md_m: median(&mut md),
            hook_load_n: median(&mut hook),
            count: group.len(),
            line: group.iter().map(|s| s.2).min().unwrap_or(0),
        });
        start = end;
    }
    bins
}

/// Median of a non-empty slice (mean of the two middle values for an even count); NaN if empty.
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(|a, b| a.total_cmp(b));
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_take_median_and_count() {
        let samples = [
            (101.0, 5.0, 3),
            (109.0, 7.0, 4),
            (105.0, 100.0, 5),
            (250.0, 1.0, 6),
        ];
        let bins = bin_by_depth(&samples, 20.0);
        assert_eq!(bins.len(), 2);
        assert_eq!(
            (bins[0].md_m, bins[0].hook_load_n, bins[0].count),
            (105.0, 7.0, 3)
        );
        assert_eq!((bins[1].md_m, bins[1].count, bins[1].line), (250.0, 1, 6));
        let exact = bin_by_depth(&[(1.0, 2.0, 1), (1.0, 4.0, 2), (2.0, 1.0, 3)], 0.0);
        assert_eq!(exact.len(), 2);
        assert_eq!(exact[0].hook_load_n, 3.0);
    }
}
