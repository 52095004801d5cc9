//! Lanes as pairs of AVX2 registers, the counterpart of avx512.rs for processors without AVX-512:
//! [`Y8`] (eight f64 lanes, as [`F8`], in two 256-bit registers) for the interface root search and
//! [`Y16`] (sixteen f32 lanes, as [`S16`], likewise) for the single-precision formulas of a step.
//! The array forms compiled for AVX2 were split into 128-bit pieces with much of their work in
//! stack traffic (docs/transport.md); these compile into 256-bit code only.
//!
//! Every operation is the IEEE-exact instruction of the corresponding array operation (+, −, ×,
//! ÷, √, fused multiply-add, ordered comparisons, blends, integer bit moves), so the shared
//! formulas give the same bits with either type. Lane flags are vectors of all-ones or zero lanes
//! (AVX2 has no mask registers); a blend reads their sign bits.
//!
//! Safety: every method executes AVX2/FMA instructions. A value of these types is the proof that
//! the processor has them: the only ways to make one from nothing (`load`, `from_flags`, the
//! permutations, `Q8::load`) are `unsafe` functions whose contract is that instruction set, and
//! every safe method takes a value of the types (`Real::splat` and `Real::bits_splat` included,
//! which take `self` as that witness). So no safe call can execute an instruction the processor
//! lacks. The only callers are lanes.rs's register kernel and `draw`, run by the AVX2 tracer after
//! run-time detection.

use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Neg, Not, Shl, Shr, Sub};

use crate::rng::{next, unit, Word};
use crate::simd::{Format, Real, D16, DOUBLE, F8, L, M8, N16, S16, SINGLE, U8, V16, W};

const _: () = assert!(W == 8 && L == 16, "a Y8 holds eight f64 lanes, a Y16 sixteen f32 lanes");

/// One register-pair type: lanes `$y` of `$elem` (array form `$arr`, flags `$flags`), their bits
/// `$bits`, flags `$mask`; `$full` is the movemask of one register with every flag set.
macro_rules! pair {
    ($y:ident, $bits:ident, $mask:ident, $vec:ty, $elem:ty, $ielem:ty, $arr:ident, $flags:ident, $format:expr, $full:expr,
     load = $load:ident, store = $store:ident, set1 = $set1:ident, iset1 = $iset1:ident,
     add = $add:ident, sub = $sub:ident, mul = $mul:ident, div = $div:ident, xor = $xor:ident, and = $and:ident, or = $or:ident,
     sqrt = $sqrt:ident, fma = $fma:ident, cmp = $cmp:ident, blendv = $blendv:ident, movemask = $movemask:ident,
     cast_i = $cast_i:ident, cast_f = $cast_f:ident, isub = $isub:ident, icmpeq = $icmpeq:ident, sllv = $sllv:ident, srlv = $srlv:ident) => {
        #[doc = concat!("Lanes of ", stringify!($elem), " in two AVX2 registers (the array form is [`", stringify!($arr), "`]).")]
        #[derive(Clone, Copy, Debug)]
        pub struct $y([$vec; 2]);

        #[doc = concat!("The bits of a [`", stringify!($y), "`].")]
        #[derive(Clone, Copy, Debug)]
        pub struct $bits([__m256i; 2]);

        #[doc = concat!("Lane flags of a [`", stringify!($y), "`]: all-ones or zero lanes.")]
        #[derive(Clone, Copy, Debug)]
        pub struct $mask([$vec; 2]);

        /// Lanes per register.
        const _: () = assert!(std::mem::size_of::<$vec>() / std::mem::size_of::<$elem>() * 2 == std::mem::size_of::<$arr>() / std::mem::size_of::<$elem>());

        impl $y {
            /// The lanes of `x`.
            ///
            /// # Safety
            /// The processor must have AVX2 and FMA.
            #[inline(always)]
            pub unsafe fn load(x: &$arr) -> $y {
                let h = x.0.len() / 2;
                $y([$load(x.0.as_ptr()), $load(x.0[h..].as_ptr())])
            }

            /// Back to the array form.
            #[inline(always)]
            pub fn store(self) -> $arr {
                let mut r = $arr([0.0; std::mem::size_of::<$arr>() / std::mem::size_of::<$elem>()]);
                let h = r.0.len() / 2;
                // SAFETY: these types are used only where AVX2/FMA is available (module docs).
                unsafe {
                    $store(r.0.as_mut_ptr(), self.0[0]);
                    $store(r.0[h..].as_mut_ptr(), self.0[1]);
                }
                r
            }
        }

        impl $mask {
            /// The flags of `m` (all-ones or zero lanes, as stored).
            #[inline(always)]
            pub unsafe fn from_flags(m: $flags) -> $mask {
                let h = m.0.len() / 2;
                // SAFETY: as above; the flags are read as the float lanes' bits.
                unsafe { $mask([$cast_f(_mm256_loadu_si256(m.0.as_ptr().cast())), $cast_f(_mm256_loadu_si256(m.0[h..].as_ptr().cast()))]) }
            }

            /// Back to the array form.
            #[inline(always)]
            pub fn to_flags(self) -> $flags {
                let mut r = $flags([0; std::mem::size_of::<$flags>() / std::mem::size_of::<$ielem>()]);
                let h = r.0.len() / 2;
                // SAFETY: as above.
                unsafe {
                    _mm256_storeu_si256(r.0.as_mut_ptr().cast(), $cast_i(self.0[0]));
                    _mm256_storeu_si256(r.0[h..].as_mut_ptr().cast(), $cast_i(self.0[1]));
                }
                r
            }

        }

        impl Add for $y {
            type Output = $y;
            #[inline(always)]
            fn add(self, o: $y) -> $y {
                // SAFETY: these types are used only where AVX2/FMA is available (module docs).
                unsafe { $y([$add(self.0[0], o.0[0]), $add(self.0[1], o.0[1])]) }
            }
        }

        impl Sub for $y {
            type Output = $y;
            #[inline(always)]
            fn sub(self, o: $y) -> $y {
                // SAFETY: as above.
                unsafe { $y([$sub(self.0[0], o.0[0]), $sub(self.0[1], o.0[1])]) }
            }
        }

        impl Mul for $y {
            type Output = $y;
            #[inline(always)]
            fn mul(self, o: $y) -> $y {
                // SAFETY: as above.
                unsafe { $y([$mul(self.0[0], o.0[0]), $mul(self.0[1], o.0[1])]) }
            }
        }

        impl Div for $y {
            type Output = $y;
            #[inline(always)]
            fn div(self, o: $y) -> $y {
                // SAFETY: as above.
                unsafe { $y([$div(self.0[0], o.0[0]), $div(self.0[1], o.0[1])]) }
            }
        }

        impl Neg for $y {
            type Output = $y;
            #[inline(always)]
            fn neg(self) -> $y {
                // SAFETY: as above (the sign bit flipped).
                unsafe {
                    let s = $set1(-0.0);
                    $y([$xor(self.0[0], s), $xor(self.0[1], s)])
                }
            }
        }

        impl BitAnd for $bits {
            type Output = $bits;
            #[inline(always)]
            fn bitand(self, o: $bits) -> $bits {
                // SAFETY: as above.
                unsafe { $bits([_mm256_and_si256(self.0[0], o.0[0]), _mm256_and_si256(self.0[1], o.0[1])]) }
            }
        }

        impl BitOr for $bits {
            type Output = $bits;
            #[inline(always)]
            fn bitor(self, o: $bits) -> $bits {
                // SAFETY: as above.
                unsafe { $bits([_mm256_or_si256(self.0[0], o.0[0]), _mm256_or_si256(self.0[1], o.0[1])]) }
            }
        }

        impl Shl<u32> for $bits {
            type Output = $bits;
            #[inline(always)]
            fn shl(self, k: u32) -> $bits {
                // SAFETY: as above.
                unsafe {
                    let k = $iset1(k as _);
                    $bits([$sllv(self.0[0], k), $sllv(self.0[1], k)])
                }
            }
        }

        impl Shr<u32> for $bits {
            type Output = $bits;
            #[inline(always)]
            fn shr(self, k: u32) -> $bits {
                // SAFETY: as above.
                unsafe {
                    let k = $iset1(k as _);
                    $bits([$srlv(self.0[0], k), $srlv(self.0[1], k)])
                }
            }
        }

        impl BitAnd for $mask {
            type Output = $mask;
            #[inline(always)]
            fn bitand(self, o: $mask) -> $mask {
                // SAFETY: as above.
                unsafe { $mask([$and(self.0[0], o.0[0]), $and(self.0[1], o.0[1])]) }
            }
        }

        impl BitOr for $mask {
            type Output = $mask;
            #[inline(always)]
            fn bitor(self, o: $mask) -> $mask {
                // SAFETY: as above.
                unsafe { $mask([$or(self.0[0], o.0[0]), $or(self.0[1], o.0[1])]) }
            }
        }

        impl Not for $mask {
            type Output = $mask;
            #[inline(always)]
            fn not(self) -> $mask {
                // SAFETY: as above (xor with all ones).
                unsafe {
                    let ones = $cast_f(_mm256_set1_epi32(-1));
                    $mask([$xor(self.0[0], ones), $xor(self.0[1], ones)])
                }
            }
        }

        impl Real for $y {
            const FORMAT: Format = $format;
            type Mask = $mask;
            type Bits = $bits;
            #[inline(always)]
            fn splat(self, x: f64) -> $y {
                // SAFETY: `self` exists, so the processor has the instruction set (module docs).
                unsafe {
                    let v = $set1(x as $elem);
                    $y([v, v])
                }
            }
            #[inline(always)]
            fn bits_splat(self, x: u64) -> $bits {
                // SAFETY: `self` exists, so the processor has the instruction set (module docs).
                unsafe {
                    let v = $iset1(x as $ielem as _);
                    $bits([v, v])
                }
            }
            #[inline(always)]
            fn to_bits(self) -> $bits {
                // SAFETY: as above.
                unsafe { $bits([$cast_i(self.0[0]), $cast_i(self.0[1])]) }
            }
            #[inline(always)]
            fn from_bits(b: $bits) -> $y {
                // SAFETY: as above.
                unsafe { $y([$cast_f(b.0[0]), $cast_f(b.0[1])]) }
            }
            #[inline(always)]
            fn bits_sub(a: $bits, b: $bits) -> $bits {
                // SAFETY: as above.
                unsafe { $bits([$isub(a.0[0], b.0[0]), $isub(a.0[1], b.0[1])]) }
            }
            #[inline(always)]
            fn bits_eq(a: $bits, b: $bits) -> $mask {
                // SAFETY: as above.
                unsafe { $mask([$cast_f($icmpeq(a.0[0], b.0[0])), $cast_f($icmpeq(a.0[1], b.0[1]))]) }
            }
            #[inline(always)]
            fn lt(self, o: $y) -> $mask {
                // Ordered, quiet: false where either is NaN, as the float `<`. SAFETY: as above.
                unsafe { $mask([$cmp::<_CMP_LT_OQ>(self.0[0], o.0[0]), $cmp::<_CMP_LT_OQ>(self.0[1], o.0[1])]) }
            }
            #[inline(always)]
            fn le(self, o: $y) -> $mask {
                // SAFETY: as above.
                unsafe { $mask([$cmp::<_CMP_LE_OQ>(self.0[0], o.0[0]), $cmp::<_CMP_LE_OQ>(self.0[1], o.0[1])]) }
            }
            #[inline(always)]
            fn eq(self, o: $y) -> $mask {
                // SAFETY: as above.
                unsafe { $mask([$cmp::<_CMP_EQ_OQ>(self.0[0], o.0[0]), $cmp::<_CMP_EQ_OQ>(self.0[1], o.0[1])]) }
            }
            #[inline(always)]
            fn select(m: $mask, a: $y, b: $y) -> $y {
                // The blend takes its second operand where the flag's sign bit is set. SAFETY: as above.
                unsafe { $y([$blendv(b.0[0], a.0[0], m.0[0]), $blendv(b.0[1], a.0[1], m.0[1])]) }
            }
            #[inline(always)]
            fn sqrt(self) -> $y {
                // SAFETY: as above.
                unsafe { $y([$sqrt(self.0[0]), $sqrt(self.0[1])]) }
            }
            #[inline(always)]
            fn mul_add(self, a: $y, b: $y) -> $y {
                // SAFETY: as above.
                unsafe { $y([$fma(self.0[0], a.0[0], b.0[0]), $fma(self.0[1], a.0[1], b.0[1])]) }
            }
            #[inline(always)]
            fn all(m: $mask) -> bool {
                // SAFETY: as above.
                unsafe { $movemask($and(m.0[0], m.0[1])) == $full }
            }
            #[inline(always)]
            fn any(m: $mask) -> bool {
                // SAFETY: as above.
                unsafe { $movemask($or(m.0[0], m.0[1])) != 0 }
            }
        }
    };
}

pair!(Y8, YBits, YMask, __m256d, f64, u64, F8, M8, DOUBLE, 0xf,
    load = _mm256_loadu_pd, store = _mm256_storeu_pd, set1 = _mm256_set1_pd, iset1 = _mm256_set1_epi64x,
    add = _mm256_add_pd, sub = _mm256_sub_pd, mul = _mm256_mul_pd, div = _mm256_div_pd, xor = _mm256_xor_pd, and = _mm256_and_pd, or = _mm256_or_pd,
    sqrt = _mm256_sqrt_pd, fma = _mm256_fmadd_pd, cmp = _mm256_cmp_pd, blendv = _mm256_blendv_pd, movemask = _mm256_movemask_pd,
    cast_i = _mm256_castpd_si256, cast_f = _mm256_castsi256_pd, isub = _mm256_sub_epi64, icmpeq = _mm256_cmpeq_epi64, sllv = _mm256_sllv_epi64, srlv = _mm256_srlv_epi64);

pair!(Y16, YBits16, YMask16, __m256, f32, u32, S16, N16, SINGLE, 0xff,
    load = _mm256_loadu_ps, store = _mm256_storeu_ps, set1 = _mm256_set1_ps, iset1 = _mm256_set1_epi32,
    add = _mm256_add_ps, sub = _mm256_sub_ps, mul = _mm256_mul_ps, div = _mm256_div_ps, xor = _mm256_xor_ps, and = _mm256_and_ps, or = _mm256_or_ps,
    sqrt = _mm256_sqrt_ps, fma = _mm256_fmadd_ps, cmp = _mm256_cmp_ps, blendv = _mm256_blendv_ps, movemask = _mm256_movemask_ps,
    cast_i = _mm256_castps_si256, cast_f = _mm256_castsi256_ps, isub = _mm256_sub_epi32, icmpeq = _mm256_cmpeq_epi32, sllv = _mm256_sllv_epi32, srlv = _mm256_srlv_epi32);

/// Per lane of eight, entry `index & 15` of a sixteen-entry f32 table: two in-register
/// permutations (the low three bits) and a blend on bit 3.
#[inline(always)]
unsafe fn permute8(lo: __m256, hi: __m256, index: __m256i) -> __m256 {
    // SAFETY: the caller has AVX2 (module docs).
    unsafe { _mm256_blendv_ps(_mm256_permutevar8x32_ps(lo, index), _mm256_permutevar8x32_ps(hi, index), _mm256_castsi256_ps(_mm256_slli_epi32::<28>(index))) }
}

/// Four f64 lane flags narrowed to four f32 lane flags (the low 128 bits): the low words of each.
#[inline(always)]
unsafe fn narrow_flags(m: __m256d) -> __m128 {
    // SAFETY: as above.
    unsafe { _mm256_castps256_ps128(_mm256_permutevar8x32_ps(_mm256_castpd_ps(m), _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6))) }
}

/// Four f32 lane flags (128 bits) widened to four f64 lane flags (sign extension).
#[inline(always)]
unsafe fn widen_flags(m: __m128) -> __m256d {
    // SAFETY: as above.
    unsafe { _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_castps_si128(m))) }
}

impl Y16 {
    /// Per lane, entry `index` of a sixteen-entry table (the low four bits of each index).
    #[inline(always)]
    pub unsafe fn permute(table: &[f32; L], index: &V16) -> Y16 {
        // SAFETY: as above; the loads read within `table` and `index`.
        unsafe {
            let (lo, hi) = (_mm256_loadu_ps(table.as_ptr()), _mm256_loadu_ps(table[W..].as_ptr()));
            let (i0, i1) = (_mm256_loadu_si256(index.0.as_ptr().cast()), _mm256_loadu_si256(index.0[W..].as_ptr().cast()));
            Y16([permute8(lo, hi, i0), permute8(lo, hi, i1)])
        }
    }

    /// Per lane, entry `index` of an eight-entry table (the low three bits of each index).
    #[inline(always)]
    pub unsafe fn permute8(table: &[f32; W], index: &V16) -> Y16 {
        // SAFETY: as above; the loads read within `table` and `index`.
        unsafe {
            let t = _mm256_loadu_ps(table.as_ptr());
            let (i0, i1) = (_mm256_loadu_si256(index.0.as_ptr().cast()), _mm256_loadu_si256(index.0[W..].as_ptr().cast()));
            Y16([_mm256_permutevar8x32_ps(t, i0), _mm256_permutevar8x32_ps(t, i1)])
        }
    }

    /// The lanes widened to f64 (exactly): lanes 0–7 and 8–15.
    #[inline(always)]
    pub fn widen(self) -> [Y8; 2] {
        // SAFETY: as above.
        unsafe {
            let [a, b] = self.0;
            [
                Y8([_mm256_cvtps_pd(_mm256_castps256_ps128(a)), _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(a))]),
                Y8([_mm256_cvtps_pd(_mm256_castps256_ps128(b)), _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(b))]),
            ]
        }
    }

    /// Lanes 0–7 from `lo` and 8–15 from `hi`, rounded to f32.
    #[inline(always)]
    pub fn narrow(lo: Y8, hi: Y8) -> Y16 {
        // SAFETY: as above.
        unsafe {
            Y16([
                _mm256_set_m128(_mm256_cvtpd_ps(lo.0[1]), _mm256_cvtpd_ps(lo.0[0])),
                _mm256_set_m128(_mm256_cvtpd_ps(hi.0[1]), _mm256_cvtpd_ps(hi.0[0])),
            ])
        }
    }
}

impl Y8 {
    /// Per lane of sixteen, entry `index` of a sixteen-entry table (the low four bits of each index;
    /// four gathers, which stay inside the table).
    #[inline(always)]
    pub unsafe fn permute(table: &[f64; L], index: &V16) -> D16 {
        let mut r = D16([0.0; L]);
        // SAFETY: as above; every gathered index is below 16, within `table`.
        unsafe {
            let low4 = _mm_set1_epi32(15);
            for q in 0..4 {
                let i = _mm_and_si128(_mm_loadu_si128(index.0[4 * q..].as_ptr().cast()), low4);
                _mm256_storeu_pd(r.0[4 * q..].as_mut_ptr(), _mm256_i32gather_pd::<8>(table.as_ptr(), i));
            }
        }
        r
    }
}

impl Y8 {
    /// Per lane of sixteen, entry `index` of an eight-entry table (the low three bits of each
    /// index): per four lanes, the two 32-bit words of entry k & 3 from each half of the table by
    /// one permutation, and a blend on bit 2.
    #[inline(always)]
    pub unsafe fn permute8(table: &[f64; W], index: &V16) -> D16 {
        let mut r = D16([0.0; L]);
        // SAFETY: as above; the loads and stores stay within `table`, `index` and `r`.
        unsafe {
            let (lo, hi) = (_mm256_castpd_ps(_mm256_loadu_pd(table.as_ptr())), _mm256_castpd_ps(_mm256_loadu_pd(table[4..].as_ptr())));
            for q in 0..4 {
                let i = _mm256_cvtepu32_epi64(_mm_loadu_si128(index.0[4 * q..].as_ptr().cast()));
                let low_word = _mm256_slli_epi64::<1>(_mm256_and_si256(i, _mm256_set1_epi64x(3)));
                let words = _mm256_or_si256(low_word, _mm256_slli_epi64::<32>(_mm256_add_epi64(low_word, _mm256_set1_epi64x(1))));
                let (a, b) = (_mm256_permutevar8x32_ps(lo, words), _mm256_permutevar8x32_ps(hi, words));
                let upper = _mm256_castsi256_pd(_mm256_slli_epi64::<61>(i));
                _mm256_storeu_pd(r.0[4 * q..].as_mut_ptr(), _mm256_blendv_pd(_mm256_castps_pd(a), _mm256_castps_pd(b), upper));
            }
        }
        r
    }
}

impl YMask16 {
    /// The flags as the low 16 bits of an integer (lane i is bit i).
    #[inline(always)]
    pub fn bits(self) -> u32 {
        // SAFETY: as above.
        unsafe { (_mm256_movemask_ps(self.0[0]) as u32) | (_mm256_movemask_ps(self.0[1]) as u32) << 8 }
    }

    /// The flags of lanes 0–7 and 8–15.
    #[inline(always)]
    pub fn halves(self) -> [YMask; 2] {
        // SAFETY: as above.
        unsafe {
            let [a, b] = self.0;
            [
                YMask([widen_flags(_mm256_castps256_ps128(a)), widen_flags(_mm256_extractf128_ps::<1>(a))]),
                YMask([widen_flags(_mm256_castps256_ps128(b)), widen_flags(_mm256_extractf128_ps::<1>(b))]),
            ]
        }
    }

    /// Flags from those of lanes 0–7 and 8–15.
    #[inline(always)]
    pub fn join(lo: YMask, hi: YMask) -> YMask16 {
        // SAFETY: as above.
        unsafe {
            YMask16([
                _mm256_set_m128(narrow_flags(lo.0[1]), narrow_flags(lo.0[0])),
                _mm256_set_m128(narrow_flags(hi.0[1]), narrow_flags(hi.0[0])),
            ])
        }
    }
}

/// Eight u64 lanes, a generator word of eight streams (rng.rs), in two AVX2 registers: the array
/// form's rotations were compiled into scalar code (AVX2 has no vector rotation), these into
/// shifts.
#[derive(Clone, Copy, Debug)]
pub struct Q8([__m256i; 2]);

impl Q8 {
    /// # Safety
    /// The processor must have AVX2.
    #[inline(always)]
    unsafe fn load(x: &U8) -> Q8 {
        unsafe { Q8([_mm256_loadu_si256(x.0.as_ptr().cast()), _mm256_loadu_si256(x.0[4..].as_ptr().cast())]) }
    }

    #[inline(always)]
    fn store(self, x: &mut U8) {
        // SAFETY: as above (module docs).
        unsafe {
            _mm256_storeu_si256(x.0.as_mut_ptr().cast(), self.0[0]);
            _mm256_storeu_si256(x.0[4..].as_mut_ptr().cast(), self.0[1]);
        }
    }
}

impl BitXor for Q8 {
    type Output = Q8;
    #[inline(always)]
    fn bitxor(self, o: Q8) -> Q8 {
        // SAFETY: as above.
        unsafe { Q8([_mm256_xor_si256(self.0[0], o.0[0]), _mm256_xor_si256(self.0[1], o.0[1])]) }
    }
}

impl Shl<u32> for Q8 {
    type Output = Q8;
    #[inline(always)]
    fn shl(self, k: u32) -> Q8 {
        // SAFETY: as above.
        unsafe {
            let k = _mm_cvtsi32_si128(k as i32);
            Q8([_mm256_sll_epi64(self.0[0], k), _mm256_sll_epi64(self.0[1], k)])
        }
    }
}

impl Word for Q8 {
    #[inline(always)]
    fn wrapping_add(self, o: Q8) -> Q8 {
        // SAFETY: as above.
        unsafe { Q8([_mm256_add_epi64(self.0[0], o.0[0]), _mm256_add_epi64(self.0[1], o.0[1])]) }
    }
    #[inline(always)]
    fn rotate_left(self, k: u32) -> Q8 {
        // (x << k) | (x >> (64 − k)) for 0 < k < 64. SAFETY: as above.
        unsafe {
            let (l, r) = (_mm_cvtsi32_si128(k as i32), _mm_cvtsi32_si128(64 - k as i32));
            let [a, b] = self.0;
            Q8([_mm256_or_si256(_mm256_sll_epi64(a, l), _mm256_srl_epi64(a, r)), _mm256_or_si256(_mm256_sll_epi64(b, l), _mm256_srl_epi64(b, r))])
        }
    }
}

/// Three generator steps of eight streams (state `s`, written back).
#[inline(always)]
unsafe fn three_draws(s: &mut [U8; 4]) -> [Q8; 3] {
    // SAFETY: the caller has AVX2.
    let mut q = unsafe { [Q8::load(&s[0]), Q8::load(&s[1]), Q8::load(&s[2]), Q8::load(&s[3])] };
    let out = [next(&mut q), next(&mut q), next(&mut q)];
    for k in 0..4 {
        q[k].store(&mut s[k]);
    }
    out
}

/// The low (`upper` false) or high 32-bit halves of the words of streams 0–7 (`lo`) and 8–15
/// (`hi`), as sixteen lanes: [`V16::from_words`] in registers.
#[inline(always)]
unsafe fn halves_of_words(lo: Q8, hi: Q8, upper: bool) -> YBits16 {
    // SAFETY: the caller has AVX2.
    unsafe {
        let split = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7); // low halves to the low 128 bits
        let p = [
            _mm256_permutevar8x32_epi32(lo.0[0], split),
            _mm256_permutevar8x32_epi32(lo.0[1], split),
            _mm256_permutevar8x32_epi32(hi.0[0], split),
            _mm256_permutevar8x32_epi32(hi.0[1], split),
        ];
        if upper {
            YBits16([_mm256_permute2x128_si256::<0x31>(p[0], p[1]), _mm256_permute2x128_si256::<0x31>(p[2], p[3])])
        } else {
            YBits16([_mm256_permute2x128_si256::<0x20>(p[0], p[1]), _mm256_permute2x128_si256::<0x20>(p[2], p[3])])
        }
    }
}

/// The six uniforms per lane of a step, as lanes.rs's `k_draw` (the same bits), in registers.
///
/// # Safety
/// The processor must have AVX2 and FMA.
#[inline(always)]
pub unsafe fn draw(rng: &mut [[U8; 4]; 2]) -> [S16; 6] {
    let mut xi = [S16([0.0; L]); 6];
    // SAFETY: the caller has AVX2.
    let (lo, hi) = unsafe { (three_draws(&mut rng[0]), three_draws(&mut rng[1])) };
    for k in 0..3 {
        // SAFETY: as above.
        unsafe {
            xi[2 * k] = unit::<Y16>(halves_of_words(lo[k], hi[k], false)).store();
            xi[2 * k + 1] = unit::<Y16>(halves_of_words(lo[k], hi[k], true)).store();
        }
    }
    xi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[cfg_attr(not(host_avx2), ignore = "skipped: no AVX2 with FMA on this CPU")]
    fn pairs_give_the_array_forms_bits() {
        let avx2 = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
        assert!(avx2, "this CPU has no AVX2 with FMA (the tests were built on another): rebuild them here");
        let a = S16(std::array::from_fn(|i| [1.5, -2.0, 0.0, -0.0, f32::INFINITY, f32::NAN, 3.25e-7, 7.0][i % 8] * (i as f32 + 1.0)));
        let b = S16(std::array::from_fn(|i| 0.75 - i as f32 * 0.3));
        let index = V16(std::array::from_fn(|i| ((i * 7 + 3) % 16) as u32));
        let table: [f32; L] = std::array::from_fn(|i| i as f32 * 1.25 - 4.0);
        let wide: [f64; L] = std::array::from_fn(|i| i as f64 * -0.1 + 1e-17);
        // SAFETY: AVX2 and FMA were detected above.
        let (ya, yb) = unsafe { (Y16::load(&a), Y16::load(&b)) };
        let bits = |s: S16| s.0.map(f32::to_bits);
        let wide_bits = |d: D16| d.0.map(f64::to_bits);
        assert_eq!(bits((ya + yb).store()), bits(a + b));
        assert_eq!(bits((ya / yb).store()), bits(a / b));
        assert_eq!(bits(ya.mul_add(yb, ya).store()), bits(a.mul_add(b, a)));
        assert_eq!(bits(ya.abs().sqrt().store()), bits(a.abs().sqrt()));
        assert_eq!(bits(ya.min(yb).store()), bits(a.min(b)));
        assert_eq!(bits((-ya).store()), bits(-a));
        assert_eq!(ya.lt(yb).to_flags(), a.lt(b));
        assert_eq!((!ya.le(yb) | ya.eq(yb)).to_flags(), !a.le(b) | a.eq(b));
        assert_eq!(ya.lt(yb).bits(), a.lt(b).bits());
        assert_eq!(bits(unsafe { Y16::permute(&table, &index) }.store()), bits(S16(index.0.map(|i| table[i as usize]))));
        let [lo, hi] = ya.widen();
        assert_eq!(wide_bits(D16::from_halves(lo.store(), hi.store())), wide_bits(D16::widen(a)));
        assert_eq!(bits(Y16::narrow(lo, hi).store()), bits(D16::widen(a).narrow()));
        let m = ya.lt(yb);
        let [mlo, mhi] = m.halves();
        assert_eq!([mlo.to_flags(), mhi.to_flags()], [a.lt(b).half(0), a.lt(b).half(1)]);
        assert_eq!(YMask16::join(mlo, mhi).to_flags(), a.lt(b));
        assert_eq!(wide_bits(unsafe { Y8::permute(&wide, &index) }), wide_bits(D16(index.0.map(|i| wide[i as usize]))));
        let index8 = V16(index.0.map(|i| i % 8));
        let (table8, wide8): ([f32; W], [f64; W]) = (std::array::from_fn(|i| table[i]), std::array::from_fn(|i| wide[i]));
        assert_eq!(bits(unsafe { Y16::permute8(&table8, &index8) }.store()), bits(S16(index8.0.map(|i| table8[i as usize]))));
        assert_eq!(wide_bits(unsafe { Y8::permute8(&wide8, &index8) }), wide_bits(D16(index8.0.map(|i| wide8[i as usize]))));
        let r = Y16::from_bits((ya.to_bits() << 3) | (yb.to_bits() >> 5) & ya.bits_splat(0xffff));
        assert_eq!(bits(r.store()), bits(S16::from_bits((a.to_bits() << 3) | (b.to_bits() >> 5) & a.bits_splat(0xffff))));
    }
}
