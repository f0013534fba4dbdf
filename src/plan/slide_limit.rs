//! The slide limit depth (MODEL.md Section 13): the first bit depth where the slide margin
//! reaches 0, interpolated linearly between the plan's depths; and the sliding hook load with
//! the HOT that the margin with the tool is taken from (the optimizer's, whose sensitivity
//! takes the same margin).

pub use crate::optimize::sliding_hook_load_with_hot_n;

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
