//! Downsampling long polylines while keeping their peaks.

/// The most points a chart draws per series; longer series are downsampled.
pub const MAX_DRAWN_POINTS: usize = 4000;

/// Reduce `points` to at most `max_points` (at least 8) while keeping the shape.
///
/// The first and last points are kept; the points in between are split into consecutive
/// buckets (by index), and each bucket keeps the points holding its minimum and maximum `x`
/// and `y`, in their original order. Peaks in either coordinate therefore survive, whether
/// the curve is `y(x)` or `x(y)` (depth profiles). Series already short enough are returned
/// unchanged.
pub fn downsample_min_max(points: &[(f64, f64)], max_points: usize) -> Vec<(f64, f64)> {
    let max_points = max_points.max(8);
    let n = points.len();
    if n <= max_points {
        return points.to_vec();
    }
    let interior = &points[1..n - 1];
    // Each bucket keeps 1 to 4 points; start from the worst case (4) and, when buckets keep
    // fewer, refine so the budget is used (smaller buckets preserve more detail).
    let mut buckets = (max_points - 2) / 4;
    let mut best = reduce(points, interior, buckets);
    for _ in 0..4 {
        if best.len() * 10 >= max_points * 9 {
            break;
        }
        let next = (buckets as f64 * max_points as f64 / best.len() as f64 * 0.97) as usize;
        let next = next.min(interior.len());
        if next <= buckets {
            break;
        }
        let candidate = reduce(points, interior, next);
        if candidate.len() > max_points {
            break;
        }
        best = candidate;
        buckets = next;
    }
    best
}

/// First point, up to four extreme points per bucket of `interior`, last point.
fn reduce(points: &[(f64, f64)], interior: &[(f64, f64)], buckets: usize) -> Vec<(f64, f64)> {
    let len = interior.len();
    let mut out = Vec::with_capacity(4 * buckets + 2);
    out.push(points[0]);
    for b in 0..buckets {
        let lo = b * len / buckets;
        let hi = ((b + 1) * len / buckets).min(len);
        if lo >= hi {
            continue;
        }
        let slice = &interior[lo..hi];
        let mut idx = [
            extreme(slice, |p| p.0, false),
            extreme(slice, |p| p.0, true),
            extreme(slice, |p| p.1, false),
            extreme(slice, |p| p.1, true),
        ];
        idx.sort_unstable();
        let mut last = None;
        for i in idx {
            if last != Some(i) {
                out.push(slice[i]);
                last = Some(i);
            }
        }
    }
    out.push(points[points.len() - 1]);
    out
}

/// Index of the first point with the smallest (or, with `max`, largest) `key`.
fn extreme(slice: &[(f64, f64)], key: fn(&(f64, f64)) -> f64, max: bool) -> usize {
    let mut best = 0;
    for (i, p) in slice.iter().enumerate() {
        let (k, b) = (key(p), key(&slice[best]));
        if (max && k > b) || (!max && k < b) {
            best = i;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_series_unchanged() {
        let p: Vec<(f64, f64)> = (0..100).map(|i| (i as f64, (i * i) as f64)).collect();
        assert_eq!(downsample_min_max(&p, 4000), p);
    }

    #[test]
    fn keeps_peaks_and_ends() {
        let mut p: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (i as f64, (i as f64 * 0.01).sin()))
            .collect();
        p[54_321].1 = 50.0;
        p[7_777].1 = -50.0;
        let d = downsample_min_max(&p, 4000);
        assert!(d.len() <= 4000, "{}", d.len());
        assert!(d.len() > 3000);
        assert_eq!(d[0], p[0]);
        assert_eq!(*d.last().unwrap(), p[99_999]);
        assert!(d.contains(&p[54_321]) && d.contains(&p[7_777]));
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "order kept");
    }
}
