//! Branch-free `exp` and `ln` that the compiler can vectorise in the node loops.
//!
//! Both are accurate to a few ulp over the whole f64 range used here, and both the fused
//! stepper and the clear reference stepper call them, so the two agree to round-off.

const LOG2_E: f64 = std::f64::consts::LOG2_E;
const LN2_HI: f64 = 6.931_471_803_691_238_2e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
/// 1.5·2^52: adding it rounds to an integer held in the low mantissa bits.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

/// Taylor coefficients of e^r, 1/i! for i = 0..=13.
const EXP_TAYLOR: [f64; 14] = [
    1.0,
    1.0,
    0.5,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5_040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
];

/// atanh(s)/s as a series in s²: 1/(2i+1) for i = 0..=13.
const ATANH_SERIES: [f64; 14] = [
    1.0,
    1.0 / 3.0,
    1.0 / 5.0,
    1.0 / 7.0,
    1.0 / 9.0,
    1.0 / 11.0,
    1.0 / 13.0,
    1.0 / 15.0,
    1.0 / 17.0,
    1.0 / 19.0,
    1.0 / 21.0,
    1.0 / 23.0,
    1.0 / 25.0,
    1.0 / 27.0,
];

/// `Σ c[i]·x^i` for 14 coefficients by Estrin's scheme (pairs, then pairs of pairs).
#[inline(always)]
fn estrin14(x: f64, c: &[f64; 14]) -> f64 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let q0 = c[0] + c[1] * x;
    let q1 = c[2] + c[3] * x;
    let q2 = c[4] + c[5] * x;
    let q3 = c[6] + c[7] * x;
    let q4 = c[8] + c[9] * x;
    let q5 = c[10] + c[11] * x;
    let q6 = c[12] + c[13] * x;
    let s0 = q0 + q1 * x2;
    let s1 = q2 + q3 * x2;
    let s2 = q4 + q5 * x2;
    let t0 = s0 + s1 * x4;
    let t1 = s2 + q6 * x4;
    t0 + t1 * x8
}

/// `e^x` for `x ≤ 0` (and small positive x), branch-free; `x` below −700 gives ~1e-304.
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    let x = if x < -700.0 {
        -700.0
    } else if x > 700.0 {
        700.0
    } else {
        x
    };
    let kd = x * LOG2_E + ROUND_MAGIC;
    let k_bits = kd.to_bits();
    let k = kd - ROUND_MAGIC;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    // Taylor series to r^13 on |r| ≤ ln2/2 (truncation below 1e-17), evaluated with
    // Estrin's scheme: a dependency depth of ~8 operations instead of Horner's 26, so the
    // vectorised loop is not latency-bound.
    let p = estrin14(r, &EXP_TAYLOR);
    // 2^k from the integer in the low bits of kd.
    let scale = f64::from_bits((k_bits.wrapping_add(1023)) << 52);
    p * scale
}

/// Natural logarithm for positive, finite, normal `x`, branch-free.
#[inline(always)]
pub fn ln(x: f64) -> f64 {
    let bits = x.to_bits();
    // Split x = m·2^e with m in [√½, √2).
    let offset = 0x3fe6_a09e_667f_3bcd_u64; // bits of √½
    let shifted = bits.wrapping_sub(offset);
    let e = ((shifted as i64) >> 52) as f64;
    let m = f64::from_bits((shifted & 0x000f_ffff_ffff_ffff) + offset);
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    // ln m = 2·atanh(s) = 2(s + s³/3 + s⁵/5 + …), |s| ≤ 0.1716: terms to s^25, as a
    // polynomial in s² (Estrin's scheme).
    let p = estrin14(s2, &ATANH_SERIES);
    let ln_m = 2.0 * s * p;
    e * LN2_HI + (ln_m + e * LN2_LO)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs() / f64::EPSILON
    }

    #[test]
    fn exp_matches_std_to_a_few_ulp() {
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let x = -60.0 + 65.0 * (i as f64) / 200_000.0;
            worst = worst.max(ulps(exp(x), x.exp()));
        }
        assert!(worst < 4.0, "worst {worst} ulp");
        assert_eq!(exp(0.0), 1.0);
        assert!(exp(-1e6) >= 0.0 && exp(-1e6) < 1e-300);
    }

    #[test]
    fn ln_matches_std_to_a_few_ulp() {
        let mut worst: f64 = 0.0;
        for i in 1..200_000 {
            let x = 1e-6 * (1.0001f64).powi(i);
            let exact = x.ln();
            let err = if exact.abs() < 1e-3 {
                (ln(x) - exact).abs() / f64::EPSILON
            } else {
                ulps(ln(x), exact)
            };
            worst = worst.max(err);
        }
        assert!(worst < 4.0, "worst {worst} ulp");
        assert_eq!(ln(1.0), 0.0);
    }
}
