//! Elementary functions written with arithmetic and bit operations only (no branches, no table
//! look-ups, no library calls), so that loops over photon lanes vectorise. Each is accurate to a
//! few ulp (tests compare with the standard library) and gives the same bits on every instruction
//! set, because it uses only IEEE-exact operations (+, −, ×, ÷, sqrt, fused multiply-add, bit
//! moves): the vector tracers run where the processor has FMA (AVX2 + FMA, AVX-512), and the
//! portable one gets the same single rounding from `mul_add` in software where it has none.
//!
//! [Cody80] Cody & Waite (1980), Software Manual for the Elementary Functions (argument reduction
//!          with a split ln 2, exponent scaling).
//! [Knu97]  Knuth (1997), The Art of Computer Programming 2, 3rd ed., §4.6.4 (Estrin's scheme).
//! [AS64]   Abramowitz & Stegun (1964), 4.1.27 (ln via atanh series), 4.2.1 and 4.3.65/66 (Taylor
//!          series of exp, sin, cos).

use crate::simd::Real;

/// Denominators of (e^r − 1)/r = Σ r^(n−1)/n!, n = 13..1 [AS64 4.2.1].
const EXPM1_SERIES: [f64; 13] = [
    6_227_020_800.0, 479_001_600.0, 39_916_800.0, 3_628_800.0, 362_880.0, 40_320.0, 5_040.0, 720.0, 120.0, 24.0, 6.0, 2.0, 1.0,
];
/// Denominators of atanh(s)/s = Σ s^2k/(2k + 1), from s^20 down [AS64 4.1.27].
const ATANH_SERIES: [f64; 11] = [21.0, 19.0, 17.0, 15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0, 1.0];
/// Signed denominators of (sin θ − θ)/θ³ in powers of θ² (−1/3!, 1/5!, ..., 1/17!) [AS64 4.3.65].
const SIN_SERIES: [f64; 8] = [355_687_428_096_000.0, -1_307_674_368_000.0, 6_227_020_800.0, -39_916_800.0, 362_880.0, -5_040.0, 120.0, -6.0];
/// Signed denominators of (1 − cos θ)/θ² in powers of θ² (1/2!, −1/4!, ..., 1/18!) [AS64 4.3.66].
const COS_SERIES: [f64; 9] = [
    6_402_373_705_728_000.0, -20_922_789_888_000.0, 87_178_291_200.0, -479_001_600.0, 3_628_800.0, -40_320.0, 720.0, -24.0, 2.0,
];

/// The lowest `n` terms of a series listed from its highest power down.
#[inline(always)]
fn lowest(d: &[f64], n: usize) -> &[f64] {
    &d[d.len() - n..]
}

/// Σ x^k / d_k for k = 0..n−1 (n ≤ 16), with `d` listed from the highest power down to x^0, by
/// Estrin's scheme: pairs c_2i + c_2i+1·x (one fused multiply-add each), then pairs of those
/// with x², x⁴, x⁸ [Knu97 §4.6.4], a dependency chain of depth ⌈log2 n⌉ instead of n. The `len`
/// tests are constants once `d` is known, so only the needed operations remain.
#[inline(always)]
fn series<R: Real>(x: R, d: &[f64]) -> R {
    let n = d.len();
    debug_assert!(n <= 16);
    // Ascending coefficients, then pairs level by level; written out without loops (every index
    // and test is a constant), so that no compiler unrolling heuristic decides the code.
    let mut t = [x.splat(0.0); 16];
    macro_rules! level {
        ($len:expr, $xp:expr, $($i:literal)*) => {
            $(
                if 2 * $i + 1 < $len {
                    t[$i] = t[2 * $i + 1].mul_add($xp, t[2 * $i]);
                } else if 2 * $i < $len {
                    t[$i] = t[2 * $i];
                }
            )*
        };
    }
    macro_rules! load {
        ($($k:literal)*) => { $( if $k < n { t[$k] = x.splat(1.0 / d[n - 1 - $k]); } )* };
    }
    load!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    let x2 = x * x;
    let x4 = x2 * x2;
    level!(n, x, 0 1 2 3 4 5 6 7);
    level!(n.div_ceil(2), x2, 0 1 2 3);
    level!(n.div_ceil(4), x4, 0 1);
    level!(n.div_ceil(8), x4 * x4, 0);
    t[0]
}

/// v rounded to the nearest integer q (ties to even) for |v| < 2^(p−2), p the mantissa bits, as a
/// real and as the low p − 1 bits of the bit pattern, which hold q + 2^(p−1) for q < 0 and q
/// otherwise (so q mod 2^k for small k either way).
#[inline(always)]
fn round_split<R: Real>(v: R) -> (R, R::Bits) {
    let f = &R::FORMAT;
    let t = v + v.splat(f.rounder);
    (t - v.splat(f.rounder), t.to_bits() & v.bits_splat((1 << (f.mant_bits - 1)) - 1))
}

/// e^(−x) = 2^(−k)·(1 + m) for x ≥ 0 below the underflow limit: k = round(x/ln 2), r = k ln 2 − x
/// in [−ln2/2, ln2/2] with a two-part ln 2 [Cody80], m = e^r − 1 = r·Σ r^(n−1)/n! [AS64 4.2.1].
/// Returns (2^−k, m, k = 0, x beyond the limit).
#[inline(always)]
fn exp_parts<R: Real>(x: R) -> (R, R, R::Mask, R::Mask) {
    let f = &R::FORMAT;
    let limit = x.splat(f.exp_neg_max);
    let xc = x.min(limit);
    let (k, k_bits) = round_split(xc * x.splat(std::f64::consts::LOG2_E));
    let r = (k * x.splat(f.ln2_hi) - xc) + k * x.splat(f.ln2_lo);
    let m = r * series(r, lowest(&EXPM1_SERIES, f.exp_terms));
    let scale = R::from_bits((R::bits_sub(x.bits_splat(f.bias), k_bits) & x.bits_splat(f.exp_mask)) << f.mant_bits);
    (scale, m, k.eq(x.splat(0.0)), limit.lt(x))
}

/// 1 − e^(−x) for x ≥ 0, to a few ulp also for tiny x (where it is −m, no cancellation).
#[inline(always)]
pub fn one_minus_exp_neg<R: Real>(x: R) -> R {
    let (scale, m, k_zero, beyond) = exp_parts(x);
    let one = x.splat(1.0);
    R::select(beyond, one, R::select(k_zero, -m, one - scale * (one + m)))
}

/// ln x for a positive normal x: x = m·2^e with m in [√½, √2), ln m = 2 atanh(s), s = (m−1)/(m+1),
/// by its odd series (|s| ≤ 0.172) [AS64 4.1.27]; e·ln 2 split [Cody80].
#[inline(always)]
pub fn ln<R: Real>(x: R) -> R {
    let f = &R::FORMAT;
    let bits = x.to_bits();
    // The biased exponent as an exact real (bit trick: no integer-to-float conversion).
    let biased = R::from_bits((bits >> f.mant_bits) | x.bits_splat(f.two_pow_mant_bits)) - x.splat(f.two_pow_mant);
    let m1 = R::from_bits((bits & x.bits_splat(f.mant_mask)) | x.bits_splat(f.one_bits)); // [1, 2)
    let big = x.splat(std::f64::consts::SQRT_2).lt(m1);
    let m = R::select(big, x.splat(0.5) * m1, m1);
    let e = biased - x.splat(f.bias as f64) + R::select(big, x.splat(1.0), x.splat(0.0));
    let s = (m - x.splat(1.0)) / (m + x.splat(1.0));
    let p = series(s * s, lowest(&ATANH_SERIES, f.atanh_terms));
    e * x.splat(f.ln2_hi) + (x.splat(2.0) * s * p + e * x.splat(f.ln2_lo))
}

/// Lower end of the range of y where [`ln_1p_near_zero`] applies: 1 + y ≥ √½.
pub const LN_1P_NEAR_ZERO_MIN: f64 = std::f64::consts::FRAC_1_SQRT_2 - 1.0;

/// ln(1 + y) for y in [√½ − 1, √2 − 1]: 2 atanh(s) with s = y/(2 + y) (|s| ≤ 0.172, no
/// cancellation for tiny |y|), by the series of [`ln`] [AS64 4.1.27].
#[inline(always)]
pub fn ln_1p_near_zero<R: Real>(y: R) -> R {
    let s = y / (y.splat(2.0) + y);
    y.splat(2.0) * s * series(s * s, lowest(&ATANH_SERIES, R::FORMAT.atanh_terms))
}

/// ln(1 + y) for y in (−1, 0]: [`ln_1p_near_zero`] where it applies, else ln of 1 + y (which is
/// then far from 1, so forming it loses nothing).
#[inline(always)]
pub fn ln_1p<R: Real>(y: R) -> R {
    R::select(y.splat(LN_1P_NEAR_ZERO_MIN).le(y), ln_1p_near_zero(y), ln(y.splat(1.0) + y))
}

/// (sin θ, cos θ) for any |θ| < 2^50: θ in quarter turns, 2θ/π, by [`cos_sin_quarters`]; the
/// error grows like |θ|·2^−53.
#[inline(always)]
pub fn sin_cos<R: Real>(theta: R) -> (R, R) {
    let f = &R::FORMAT;
    let (c, s) = cos_sin_quarters(theta * theta.splat(std::f64::consts::FRAC_2_PI), f.sin_terms, f.cos_terms);
    (s, c)
}

/// Terms of the sine and cosine series in [`sin_cos_coarse`]: truncation below 2e-14 and 4e-13
/// on |θ| ≤ π/4 [AS64 4.3.65–66, next term].
const COARSE_TERMS: (usize, usize) = (6, 6);

/// [`sin_cos`] with six terms of each series instead of the precision's full count (in double
/// precision): absolute error below 1e-12 plus the argument's rounding, for the interface root
/// search, whose clearance tolerance is 1e-10 mm on amplitudes below 1 mm (interface.rs).
#[inline(always)]
pub fn sin_cos_coarse<R: Real>(theta: R) -> (R, R) {
    let f = &R::FORMAT;
    let (c, s) = cos_sin_quarters(theta * theta.splat(std::f64::consts::FRAC_2_PI), COARSE_TERMS.0.min(f.sin_terms), COARSE_TERMS.1.min(f.cos_terms));
    (s, c)
}

/// (cos 2πξ, sin 2πξ) for ξ in [0, 1), by [`cos_sin_quarters`] of 4ξ.
#[inline(always)]
pub fn cos_sin_turn<R: Real>(xi: R) -> (R, R) {
    let f = &R::FORMAT;
    cos_sin_quarters(xi.splat(4.0) * xi, f.sin_terms, f.cos_terms)
}

/// (cos vπ/2, sin vπ/2) for |v| < 2^(p−2) (p the mantissa bits): v = q + r with integer q and
/// |r| ≤ ½, θ = rπ/2, Taylor series of sin θ and cos θ (|θ| ≤ π/4) [AS64 4.3.65–66], then a
/// rotation by q quarter turns (q mod 4 from the low bits of the rounded v, also for v < 0);
/// `sin_terms` and `cos_terms` terms of the two series.
#[inline(always)]
fn cos_sin_quarters<R: Real>(v: R, sin_terms: usize, cos_terms: usize) -> (R, R) {
    let (q, q_bits) = round_split(v);
    let theta = (v - q) * v.splat(std::f64::consts::FRAC_PI_2);
    let t2 = theta * theta;
    let s = (theta * t2).mul_add(series(t2, lowest(&SIN_SERIES, sin_terms)), theta);
    let c = (-t2).mul_add(series(t2, lowest(&COS_SERIES, cos_terms)), v.splat(1.0));
    // Quarter turns: q odd maps (c, s) to (−s, c); q = 2 or 3 (mod 4) negates both.
    let odd = R::bits_eq(q_bits & v.bits_splat(1), v.bits_splat(1));
    let half = R::bits_eq(q_bits & v.bits_splat(2), v.bits_splat(2));
    let (a, b) = (R::select(odd, -s, c), R::select(odd, c, s));
    (R::select(half, -a, a), R::select(half, -b, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::{F8, W};

    #[test]
    fn eight_lanes_give_the_bits_of_one() {
        let xs = [0.0, 1e-9, 0.3, 1.0, 5.5, 40.0, 700.0, 800.0];
        let e = one_minus_exp_neg(F8(xs));
        let l = ln(F8(xs.map(|x| x + 1e-3)));
        let c = cos_sin_turn(F8(xs.map(|x| (x / 1000.0f64).min(0.999))));
        for i in 0..W {
            assert_eq!(e.0[i].to_bits(), one_minus_exp_neg(xs[i]).to_bits());
            assert_eq!(l.0[i].to_bits(), ln(xs[i] + 1e-3).to_bits());
            let (c1, s1) = cos_sin_turn((xs[i] / 1000.0f64).min(0.999));
            assert_eq!((c.0 .0[i].to_bits(), c.1 .0[i].to_bits()), (c1.to_bits(), s1.to_bits()));
        }
    }

    fn ulps(a: f64, b: f64) -> f64 {
        ((a - b) / (b.abs() * f64::EPSILON).max(f64::MIN_POSITIVE)).abs()
    }

    #[test]
    fn ln_matches_std_to_a_few_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = 2.0f64.powi(-60);
        while x < 1e6 {
            for y in [x, x * 1.0001, x * 1.41421, x * 1.41422, x * 1.9999] {
                let want = y.ln();
                let err = if want.abs() < 1e-3 { (ln(y) - want).abs() / f64::EPSILON } else { ulps(ln(y), want) };
                worst = worst.max(err);
            }
            x *= 1.37;
        }
        assert!(worst < 4.0, "worst {worst} ulp");
        assert_eq!(ln(1.0), 0.0);
    }

    #[test]
    fn ln_1p_is_accurate_for_small_arguments() {
        for y in [-1e-300, -1e-17, -1e-12, -3e-7, -0.01, -0.29, -0.2929, -0.293, -0.3, -0.9, -0.999_999, 0.0] {
            let want = f64::ln_1p(y);
            assert!(ulps(ln_1p(y), want) < 4.0 || y == 0.0, "y = {y}: {} vs {want}", ln_1p(y));
        }
        assert_eq!(ln_1p(0.0), 0.0);
    }

    #[test]
    fn one_minus_exp_neg_is_accurate_down_to_tiny_arguments() {
        let mut worst: f64 = 0.0;
        for x in [1e-300, 1e-15, 1e-9, 1e-4, 0.01, 0.3, 0.35, 0.5, 1.0, 3.0, 30.0, 700.0] {
            worst = worst.max(ulps(one_minus_exp_neg(x), -(-x).exp_m1()));
        }
        for i in 0..200_000 {
            let x = i as f64 * 3.7e-3 + (i % 7) as f64 * 1e-9;
            worst = worst.max(ulps(one_minus_exp_neg(x), -(-x).exp_m1()));
        }
        assert!(worst < 4.0, "worst {worst} ulp");
        assert_eq!(one_minus_exp_neg(0.0), 0.0);
        assert_eq!(one_minus_exp_neg(1e4), 1.0);
    }

    #[test]
    fn single_precision_versions_are_accurate_to_a_few_float_ulp() {
        // Errors relative to the f64 standard library, in units of f32 epsilon.
        let rel = |a: f32, b: f64| ((a as f64 - b) / b.abs().max(1e-300)).abs() / f32::EPSILON as f64;
        let mut worst: f64 = 0.0;
        for i in 1..20_000 {
            let x = i as f64 * 4.3e-3;
            let xf = x as f32;
            let xd = xf as f64; // compare on the same (rounded) argument
            worst = worst.max(rel(one_minus_exp_neg(xf), -(-xd).exp_m1()));
            let u = (i as f64 / 20_000.0) as f32;
            worst = worst.max(rel(ln(u), (u as f64).ln()));
            let y = -(0.29 * i as f64 / 20_000.0) as f32;
            worst = worst.max(rel(ln_1p_near_zero(y), (y as f64).ln_1p()));
        }
        for x in [1e-30f32, 1e-8, 1e-5] {
            worst = worst.max(rel(one_minus_exp_neg(x), -(-(x as f64)).exp_m1()));
        }
        assert!(worst < 4.0, "worst {worst} f32 eps");
        let mut worst_trig: f64 = 0.0;
        for i in 0..20_000 {
            let xi = (i as f64 / 20_000.0) as f32;
            let (c, s) = cos_sin_turn(xi);
            let (s0, c0) = (std::f64::consts::TAU * xi as f64).sin_cos();
            worst_trig = worst_trig.max((c as f64 - c0).abs().max((s as f64 - s0).abs()) / f32::EPSILON as f64);
        }
        assert!(worst_trig < 4.0, "worst trig {worst_trig} f32 eps");
    }

    #[test]
    fn sin_cos_of_any_angle_matches_std() {
        for i in -2000..2000 {
            let theta = i as f64 * 0.377 + 1e-3;
            let (s, c) = sin_cos(theta);
            let (s0, c0) = theta.sin_cos();
            // error bound ~ (1 + |θ|)·4 eps
            let tol = 8.0 * f64::EPSILON * (1.0 + theta.abs());
            assert!((s - s0).abs() < tol && (c - c0).abs() < tol, "θ = {theta}");
        }
    }

    #[test]
    fn coarse_sin_cos_is_within_its_stated_error() {
        // 1e-12 absolute plus the argument's rounding (as for sin_cos), against the library.
        let mut worst: f64 = 0.0;
        for i in -20_000..20_000 {
            let theta = i as f64 * 0.0377 + 1e-3;
            let (s, c) = sin_cos_coarse(theta);
            let (s0, c0) = theta.sin_cos();
            let excess = (s - s0).abs().max((c - c0).abs()) - 8.0 * f64::EPSILON * (1.0 + theta.abs());
            worst = worst.max(excess);
        }
        assert!(worst < 1e-12, "worst excess {worst}");
    }

    #[test]
    fn cos_sin_turn_matches_std_and_is_a_unit_vector() {
        let mut worst: f64 = 0.0;
        for i in 0..100_000 {
            let xi = i as f64 / 100_000.0 + 3.3e-7;
            if xi >= 1.0 {
                continue;
            }
            let (c, s) = cos_sin_turn(xi);
            let (s0, c0) = (std::f64::consts::TAU * xi).sin_cos();
            worst = worst.max((c - c0).abs().max((s - s0).abs()) / f64::EPSILON);
            assert!((c * c + s * s - 1.0).abs() < 4.0 * f64::EPSILON);
        }
        assert!(worst < 8.0, "worst {worst} eps");
        assert_eq!(cos_sin_turn(0.0), (1.0, 0.0));
    }
}
