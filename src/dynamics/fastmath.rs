//! Branch-free `exp` and `ln` that the compiler can vectorise in the node loops.
//!
//! Both are accurate to a few ulp over the whole f64 range used here, and both the fused
//! stepper and the clear reference stepper call them, so the two agree to round-off. `FMA`
//! picks fused multiply-adds (the AVX2 + FMA kernels) or separate multiplies and adds (the
//! baseline kernels, where a fused multiply-add would be a library call).

const LOG2_E: f64 = std::f64::consts::LOG2_E;
const LN2_HI: f64 = 6.931_471_803_691_238e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
/// 1.5·2^52: adding it rounds to an integer held in the low mantissa bits.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

/// e^r on |r| ≤ ln2/2 as a polynomial of degree 11: Chebyshev-fitted (near-minimax,
/// error 3e-18), two degrees fewer than the Taylor series for the same accuracy.
const EXP_POLY: [f64; 12] = [
    1.0,
    1.0,
    0.500_000_000_000_001_9,
    0.166_666_666_666_666_8,
    0.041_666_666_666_488_1,
    0.008_333_333_333_319_601,
    0.001_388_888_895_231_477_5,
    0.000_198_412_698_900_471_13,
    2.480_148_548_232_849_4e-5,
    2.755_724_091_857_897e-6,
    2.763_263_963_904_103e-7,
    2.511_003_760_596_377_7e-8,
];

/// atanh(s)/s as a polynomial of degree 7 in z = s² on z ≤ (3 − 2√2)² (|s| ≤ 0.1716):
/// Chebyshev-fitted (near-minimax, error 1.2e-18), against fourteen terms of the series.
const ATANH_POLY: [f64; 8] = [
    1.0,
    0.333_333_333_333_338_26,
    0.199_999_999_996_511_7,
    0.142_857_143_803_208_4,
    0.111_110_985_283_630_24,
    0.090_918_158_401_146_64,
    0.076_562_640_741_820_95,
    0.074_048_551_803_276_38,
];

/// `a·b + c`, fused (one rounding) when `FMA`.
#[inline(always)]
fn mul_add<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// `Σ c[i]·x^i` by Estrin's scheme: pairs `c[2i] + c[2i+1]·x`, then pairs of pairs with x²,
/// x⁴, …: a dependency depth of about 2·log2(N) operations instead of Horner's 2N, so the
/// vectorised loops are not latency-bound. `N` is a constant, so the loops unroll fully.
#[inline(always)]
fn estrin<const N: usize, const FMA: bool>(x: f64, c: &[f64; N]) -> f64 {
    let mut level = *c;
    let mut len = N;
    let mut power = x;
    while len > 1 {
        let half = len.div_ceil(2);
        for i in 0..half {
            level[i] = if 2 * i + 1 < len {
                mul_add::<FMA>(level[2 * i + 1], power, level[2 * i])
            } else {
                level[2 * i]
            };
        }
        len = half;
        power *= power;
    }
    level[0]
}

/// `e^x` for `x ≤ 0` (and small positive x), branch-free; `x` below −700 gives ~1e-304.
#[inline(always)]
pub fn exp<const FMA: bool>(x: f64) -> f64 {
    // Plain compares, like `kernel::clamp_symmetric` (NaN passes through as with `clamp`).
    #[allow(clippy::manual_clamp)]
    let x = if x < -700.0 {
        -700.0
    } else if x > 700.0 {
        700.0
    } else {
        x
    };
    let kd = mul_add::<FMA>(x, LOG2_E, ROUND_MAGIC);
    let k_bits = kd.to_bits();
    let k = kd - ROUND_MAGIC;
    let r = mul_add::<FMA>(-k, LN2_LO, mul_add::<FMA>(-k, LN2_HI, x));
    let p = estrin::<12, FMA>(r, &EXP_POLY);
    // 2^k from the integer in the low bits of kd.
    let scale = f64::from_bits((k_bits.wrapping_add(1023)) << 52);
    p * scale
}

/// Natural logarithm for positive, finite, normal `x`, branch-free.
#[inline(always)]
pub fn ln<const FMA: bool>(x: f64) -> f64 {
    let bits = x.to_bits();
    // Split x = m·2^e with m in [√½, √2).
    let offset = 0x3fe6_a09e_667f_3bcd_u64; // bits of √½
    let shifted = bits.wrapping_sub(offset);
    let e = ((shifted as i64) >> 52) as f64;
    let m = f64::from_bits((shifted & 0x000f_ffff_ffff_ffff) + offset);
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    // ln m = 2·atanh(s), |s| ≤ 0.1716.
    let p = estrin::<8, FMA>(s2, &ATANH_POLY);
    let ln_m = 2.0 * s * p;
    mul_add::<FMA>(e, LN2_HI, mul_add::<FMA>(e, LN2_LO, ln_m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs() / f64::EPSILON
    }

    fn exp_worst_ulps<const FMA: bool>() -> f64 {
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let x = -60.0 + 65.0 * (i as f64) / 200_000.0;
            worst = worst.max(ulps(exp::<FMA>(x), x.exp()));
        }
        assert_eq!(exp::<FMA>(0.0), 1.0);
        assert!(exp::<FMA>(-1e6) >= 0.0 && exp::<FMA>(-1e6) < 1e-300);
        worst
    }

    fn ln_worst_ulps<const FMA: bool>() -> f64 {
        let mut worst: f64 = 0.0;
        for i in 1..200_000 {
            let x = 1e-6 * (1.0001f64).powi(i);
            let exact = x.ln();
            let err = if exact.abs() < 1e-3 {
                (ln::<FMA>(x) - exact).abs() / f64::EPSILON
            } else {
                ulps(ln::<FMA>(x), exact)
            };
            worst = worst.max(err);
        }
        assert_eq!(ln::<FMA>(1.0), 0.0);
        worst
    }

    #[test]
    fn exp_matches_std_to_a_few_ulp() {
        for worst in [exp_worst_ulps::<false>(), exp_worst_ulps::<true>()] {
            assert!(worst < 4.0, "worst {worst} ulp");
        }
    }

    #[test]
    fn ln_matches_std_to_a_few_ulp() {
        for worst in [ln_worst_ulps::<false>(), ln_worst_ulps::<true>()] {
            assert!(worst < 4.0, "worst {worst} ulp");
        }
    }
}
