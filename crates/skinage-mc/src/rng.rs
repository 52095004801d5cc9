//! Random numbers: independent xoshiro256++ streams, one named draw per use.
//!
//! [BV21] Blackman & Vigna (2021), "Scrambled linear pseudorandom number generators",
//!        ACM Trans. Math. Softw. 47(4):36 (xoshiro256++; seeding its state with SplitMix64).
//! [WJ92] MCML manual (Wang & Jacques), ch. 3: sampling of step sizes, Fresnel choice, roulette.
//!
//! Stream contract: stream `n` of a run with seed `s` starts from the state given by four outputs
//! of SplitMix64 seeded with s ⊕ (n · 0x9E3779B97F4A7C15) (a bijection of n for a given s), as
//! [BV21] recommends for seeding. Lane j of photon batch k uses stream k·16 + j (lanes.rs), so its
//! numbers depend only on (s, k, j), never on the thread that traces it. The generator step is
//! written once ([`next`]) and used both for one lane and, in loops, for all lanes at once.

use std::ops::{BitXor, Shl};

use rand_xoshiro::rand_core::{Rng, SeedableRng};
use rand_xoshiro::SplitMix64;

use crate::simd::{Real, U8};


/// Odd constant (2^64/φ) that spreads stream numbers over the SplitMix64 seed space [BV21].
const STREAM_STRIDE: u64 = 0x9e37_79b9_7f4a_7c15;

/// A generator word: one `u64` (one lane) or a `U8` (eight lanes, one stream each; the tracer's
/// sixteen lanes use two).
pub trait Word: Copy + BitXor<Output = Self> + Shl<u32, Output = Self> {
    fn wrapping_add(self, o: Self) -> Self;
    fn rotate_left(self, k: u32) -> Self;
}

impl Word for u64 {
    #[inline(always)]
    fn wrapping_add(self, o: u64) -> u64 {
        u64::wrapping_add(self, o)
    }
    #[inline(always)]
    fn rotate_left(self, k: u32) -> u64 {
        u64::rotate_left(self, k)
    }
}

impl Word for U8 {
    #[inline(always)]
    fn wrapping_add(self, o: U8) -> U8 {
        U8::wrapping_add(self, o)
    }
    #[inline(always)]
    fn rotate_left(self, k: u32) -> U8 {
        U8::rotate_left(self, k)
    }
}

/// One xoshiro256++ step [BV21 §2]: returns the output and advances `s`.
#[inline(always)]
pub fn next<T: Word>(s: &mut [T; 4]) -> T {
    let out = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
    let t = s[1] << 17;
    s[2] = s[2] ^ s[0];
    s[3] = s[3] ^ s[1];
    s[1] = s[1] ^ s[2];
    s[0] = s[0] ^ s[3];
    s[2] = s[2] ^ t;
    s[3] = s[3].rotate_left(45);
    out
}

/// ξ uniform in [0, 1) on the grid k·2^−p (p = 52 in double, 23 in single precision), from the
/// top p bits of the word `x` placed in the mantissa of a number in [1, 2) (bit operations only,
/// so it vectorises).
#[inline(always)]
pub fn unit<R: Real>(x: R::Bits) -> R {
    let f = &R::FORMAT;
    R::from_bits((x >> (f.exp_mask.count_ones() + 1)) | R::bits_splat(f.one_bits)) - R::splat(1.0)
}

/// The state of stream `stream` of a run seeded with `seed` (see the module docs).
pub fn stream_state(seed: u64, stream: u64) -> [u64; 4] {
    let mut sm = SplitMix64::seed_from_u64(seed ^ stream.wrapping_mul(STREAM_STRIDE));
    [sm.next_u64(), sm.next_u64(), sm.next_u64(), sm.next_u64()]
}

/// The generator of one photon lane.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PhotonRng(pub [u64; 4]);

impl PhotonRng {
    /// Stream number `stream` of a run seeded with `seed`.
    pub fn for_stream(seed: u64, stream: u64) -> Self {
        Self(stream_state(seed, stream))
    }

    /// ξ uniform in [0, 1).
    #[inline]
    pub fn uniform(&mut self) -> f64 {
        unit::<f64>(next(&mut self.0))
    }

    /// Dimensionless free path s = −ln ξ' with ξ' = 1 − ξ in (0, 1]: an Exp(1) draw; the step is
    /// s/μs [WJ92 ch. 3, "step size"]. (One lane at a time the standard library's logarithm is
    /// the faster; the lanes use [`crate::fastmath::ln`], equal to a few ulp.)
    #[inline]
    pub fn free_path(&mut self) -> f64 {
        -(1.0 - self.uniform()).ln()
    }

    /// True with probability `r`: the "all or none" Fresnel choice [WJ92 ch. 3].
    #[inline]
    pub fn reflects(&mut self, r: f64) -> bool {
        self.uniform() < r
    }

    /// True with probability `chance`: the packet survives Russian roulette [WJ92 ch. 3].
    #[inline]
    pub fn survives_roulette(&mut self, chance: f64) -> bool {
        self.uniform() < chance
    }

    /// (cos ψ, sin ψ) of an azimuth ψ = 2πξ uniform in [0, 2π).
    #[inline]
    pub fn azimuth(&mut self) -> (f64, f64) {
        let (s, c) = (std::f64::consts::TAU * self.uniform()).sin_cos();
        (c, s)
    }

    /// Distance t (mm) along a segment at which the weight absorbed along it is deposited: a draw
    /// from the truncated exponential density μa e^(−μa t)/(1 − e^(−μa s)) on [0, s], by inversion,
    /// t = −ln(1 − ξ(1 − e^(−μa s)))/μa. `one_minus_att` = 1 − e^(−μa s) (1 for s = ∞).
    #[inline]
    pub fn absorption_distance(&mut self, mu_a: f64, one_minus_att: f64) -> f64 {
        -(-self.uniform() * one_minus_att).ln_1p() / mu_a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_xoshiro::Xoshiro256PlusPlus;

    #[test]
    fn generator_is_xoshiro256plusplus() {
        // The same state in the reference implementation gives the same outputs.
        let state = stream_state(7, 3);
        let mut bytes = [0u8; 32];
        for (k, w) in state.iter().enumerate() {
            bytes[8 * k..8 * k + 8].copy_from_slice(&w.to_le_bytes());
        }
        let mut reference = Xoshiro256PlusPlus::from_seed(bytes);
        let mut ours = PhotonRng(state);
        for _ in 0..1000 {
            assert_eq!(next(&mut ours.0), reference.next_u64());
        }
    }

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let draw = |s, n| { let mut r = PhotonRng::for_stream(s, n); (0..4).map(|_| r.uniform()).collect::<Vec<f64>>() };
        assert_eq!(draw(7, 3), draw(7, 3));
        assert_ne!(draw(7, 3), draw(7, 4));
        assert_ne!(draw(7, 3), draw(8, 3));
    }

    #[test]
    fn unit_spans_zero_to_one() {
        assert_eq!(unit::<f64>(0), 0.0);
        assert_eq!(unit::<f64>(u64::MAX), 1.0 - f64::EPSILON);
    }

    #[test]
    fn free_path_has_unit_mean_and_variance() {
        // Exp(1): mean 1, variance 1. n = 1e6; tolerances 5 s.e.; the sample variance has s.d.
        // sqrt((μ4 − σ⁴)/n) with central μ4 = 9 for Exp(1).
        let mut r = PhotonRng::for_stream(1, 0);
        let n = 1_000_000;
        let (mut s1, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let s = r.free_path();
            assert!(s.is_finite() && s >= 0.0);
            s1 += s;
            s2 += s * s;
        }
        let mean = s1 / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!((mean - 1.0).abs() < 5e-3, "mean {mean}");
        assert!((var - 1.0).abs() < 5.0 * (8.0f64 / n as f64).sqrt(), "var {var}");
    }

    #[test]
    fn absorption_distance_matches_truncated_exponential_mean() {
        // Mean of t/s under x e^{-x f}/(1-e^{-x}) on f in [0,1] is 1/x - e^{-x}/(1-e^{-x}), x = μa s.
        let mut r = PhotonRng::for_stream(3, 0);
        let s = 0.2;
        for x in [1e-9, 0.03, 0.3, 1.0, 8.0] {
            let mu_a = x / s;
            let oma = -(-x as f64).exp_m1();
            let n = 200_000;
            let mean: f64 = (0..n).map(|_| r.absorption_distance(mu_a, oma) / s).sum::<f64>() / n as f64;
            let exact = if x < 1e-6 { 0.5 } else { 1.0 / x - (-x).exp() / oma };
            // t/s lies in [0, 1], so its s.d. is at most 1/2; tolerance 5 s.e.
            assert!((mean - exact).abs() < 5.0 * 0.5 / (n as f64).sqrt(), "x={x}: {mean} vs {exact}");
        }
        // Unbounded segment: plain Exp(μa) distances, mean 1/μa.
        let n = 200_000;
        let mean: f64 = (0..n).map(|_| r.absorption_distance(2.0, 1.0)).sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 5.0 * 0.5 / (n as f64).sqrt());
    }
}
