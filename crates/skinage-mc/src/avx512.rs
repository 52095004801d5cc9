//! Lanes as AVX-512 registers, for the code the compiler does not turn into whole-register code
//! from the array forms: [`Z8`] (eight f64 lanes, as [`F8`]) for the interface root search
//! (interface.rs), which it otherwise splits into 128- and 256-bit pieces with shuffles between
//! them, and [`Z16`] (sixteen f32 lanes, as [`S16`]) for the single-precision elementary functions
//! and Fresnel formulas of a step, likewise split otherwise.
//!
//! Every operation is the IEEE-exact instruction of the corresponding array operation (+, −, ×,
//! ÷, √, fused multiply-add, ordered comparisons, blends, integer bit moves), so the shared
//! formulas give the same bits with either type.
//!
//! Safety: every method executes AVX-512F/DQ instructions. A value of these types is the proof that
//! the processor has them: the only ways to make one from nothing (`load`, `from_flags`, the
//! permutations) are `unsafe` functions whose contract is that instruction set, and every safe
//! method takes a value of the types (`Real::splat` and `Real::bits_splat` included, which take
//! `self` as that witness). So no safe call can execute an instruction the processor lacks. The
//! only callers are lanes.rs's register kernels, run by the AVX-512 tracer after run-time detection.

use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Shl, Shr, Sub};

use crate::simd::{Format, Real, D16, DOUBLE, F8, L, M8, N16, S16, SINGLE, V16, W};

const _: () = assert!(W == 8 && L == 16, "a Z8 holds eight f64 lanes, a Z16 sixteen f32 lanes");

/// One register type: lanes `$z` of `$elem` (array form `$arr`, flags `$flags`), their bits
/// `$bits`, flags `$mask` in a mask register of type `$m`; `$sfx`/`$isfx` name the float and
/// integer intrinsics (pd/epi64 or ps/epi32).
macro_rules! register {
    ($z:ident, $bits:ident, $mask:ident, $m:ty, $vec:ty, $ivec:ty, $elem:ty, $ielem:ty, $arr:ident, $flags:ident, $format:expr,
     load = $load:ident, store = $store:ident, set1 = $set1:ident, iset1 = $iset1:ident,
     add = $add:ident, sub = $sub:ident, mul = $mul:ident, div = $div:ident, xor = $xor:ident, sqrt = $sqrt:ident, fma = $fma:ident,
     cmp = $cmp:ident, blend = $blend:ident, cast_i = $cast_i:ident, cast_f = $cast_f:ident,
     isub = $isub:ident, icmpeq = $icmpeq:ident, sllv = $sllv:ident, srlv = $srlv:ident, movepi = $movepi:ident, movm = $movm:ident) => {
        #[doc = concat!("Lanes of ", stringify!($elem), " in one AVX-512 register (the array form is [`", stringify!($arr), "`]).")]
        #[derive(Clone, Copy, Debug)]
        pub struct $z($vec);

        #[doc = concat!("The bits of a [`", stringify!($z), "`].")]
        #[derive(Clone, Copy, Debug)]
        pub struct $bits($ivec);

        #[doc = concat!("Lane flags of a [`", stringify!($z), "`] in a mask register (lane i is bit i).")]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct $mask($m);

        impl $z {
            /// The lanes of `x`.
            ///
            /// # Safety
            /// The processor must have AVX-512F and AVX-512DQ.
            #[inline(always)]
            pub unsafe fn load(x: &$arr) -> $z {
                $z($load(x.0.as_ptr()))
            }

            /// Back to the array form.
            #[inline(always)]
            pub fn store(self) -> $arr {
                let mut r = $arr([0.0; std::mem::size_of::<$vec>() / std::mem::size_of::<$elem>()]);
                // SAFETY: these types are used only where AVX-512F/DQ is available (module docs).
                unsafe { $store(r.0.as_mut_ptr(), self.0) };
                r
            }
        }

        impl $mask {
            /// The flags of `m` (the sign bit of each lane, all ones or zero).
            #[inline(always)]
            pub unsafe fn from_flags(m: $flags) -> $mask {
                // SAFETY: as below.
                $mask(unsafe { $movepi(_mm512_loadu_si512(m.0.as_ptr().cast())) })
            }

            /// Back to the array form (all-ones or zero lanes).
            #[inline(always)]
            pub fn to_flags(self) -> $flags {
                let mut r = $flags([0; std::mem::size_of::<$vec>() / std::mem::size_of::<$elem>()]);
                // SAFETY: these types are used only where AVX-512F/DQ is available (module docs).
                unsafe { _mm512_storeu_si512(r.0.as_mut_ptr().cast(), $movm(self.0)) };
                r
            }
        }

        impl Add for $z {
            type Output = $z;
            #[inline(always)]
            fn add(self, o: $z) -> $z {
                // SAFETY: these types are used only where AVX-512F/DQ is available (module docs).
                $z(unsafe { $add(self.0, o.0) })
            }
        }

        impl Sub for $z {
            type Output = $z;
            #[inline(always)]
            fn sub(self, o: $z) -> $z {
                // SAFETY: as above.
                $z(unsafe { $sub(self.0, o.0) })
            }
        }

        impl Mul for $z {
            type Output = $z;
            #[inline(always)]
            fn mul(self, o: $z) -> $z {
                // SAFETY: as above.
                $z(unsafe { $mul(self.0, o.0) })
            }
        }

        impl Div for $z {
            type Output = $z;
            #[inline(always)]
            fn div(self, o: $z) -> $z {
                // SAFETY: as above.
                $z(unsafe { $div(self.0, o.0) })
            }
        }

        impl Neg for $z {
            type Output = $z;
            #[inline(always)]
            fn neg(self) -> $z {
                // SAFETY: as above (AVX-512DQ for the xor).
                $z(unsafe { $xor(self.0, $set1(-0.0)) })
            }
        }

        impl BitAnd for $bits {
            type Output = $bits;
            #[inline(always)]
            fn bitand(self, o: $bits) -> $bits {
                // SAFETY: as above.
                $bits(unsafe { _mm512_and_si512(self.0, o.0) })
            }
        }

        impl BitOr for $bits {
            type Output = $bits;
            #[inline(always)]
            fn bitor(self, o: $bits) -> $bits {
                // SAFETY: as above.
                $bits(unsafe { _mm512_or_si512(self.0, o.0) })
            }
        }

        impl Shl<u32> for $bits {
            type Output = $bits;
            #[inline(always)]
            fn shl(self, k: u32) -> $bits {
                // SAFETY: as above.
                $bits(unsafe { $sllv(self.0, $iset1(k as _)) })
            }
        }

        impl Shr<u32> for $bits {
            type Output = $bits;
            #[inline(always)]
            fn shr(self, k: u32) -> $bits {
                // SAFETY: as above.
                $bits(unsafe { $srlv(self.0, $iset1(k as _)) })
            }
        }

        impl BitAnd for $mask {
            type Output = $mask;
            #[inline(always)]
            fn bitand(self, o: $mask) -> $mask {
                $mask(self.0 & o.0)
            }
        }

        impl BitOr for $mask {
            type Output = $mask;
            #[inline(always)]
            fn bitor(self, o: $mask) -> $mask {
                $mask(self.0 | o.0)
            }
        }

        impl Not for $mask {
            type Output = $mask;
            #[inline(always)]
            fn not(self) -> $mask {
                $mask(!self.0)
            }
        }

        impl Real for $z {
            const FORMAT: Format = $format;
            type Mask = $mask;
            type Bits = $bits;
            #[inline(always)]
            fn splat(self, x: f64) -> $z {
                // SAFETY: `self` exists, so the processor has the instruction set (module docs).
                $z(unsafe { $set1(x as $elem) })
            }
            #[inline(always)]
            fn bits_splat(self, x: u64) -> $bits {
                // SAFETY: `self` exists, so the processor has the instruction set (module docs).
                $bits(unsafe { $iset1(x as $ielem as _) })
            }
            #[inline(always)]
            fn to_bits(self) -> $bits {
                // SAFETY: as above.
                $bits(unsafe { $cast_i(self.0) })
            }
            #[inline(always)]
            fn from_bits(b: $bits) -> $z {
                // SAFETY: as above.
                $z(unsafe { $cast_f(b.0) })
            }
            #[inline(always)]
            fn bits_sub(a: $bits, b: $bits) -> $bits {
                // SAFETY: as above.
                $bits(unsafe { $isub(a.0, b.0) })
            }
            #[inline(always)]
            fn bits_eq(a: $bits, b: $bits) -> $mask {
                // SAFETY: as above.
                $mask(unsafe { $icmpeq(a.0, b.0) })
            }
            #[inline(always)]
            fn lt(self, o: $z) -> $mask {
                // Ordered, quiet: false where either is NaN, as the float `<`. SAFETY: as above.
                $mask(unsafe { $cmp::<_CMP_LT_OQ>(self.0, o.0) })
            }
            #[inline(always)]
            fn le(self, o: $z) -> $mask {
                // SAFETY: as above.
                $mask(unsafe { $cmp::<_CMP_LE_OQ>(self.0, o.0) })
            }
            #[inline(always)]
            fn eq(self, o: $z) -> $mask {
                // SAFETY: as above.
                $mask(unsafe { $cmp::<_CMP_EQ_OQ>(self.0, o.0) })
            }
            #[inline(always)]
            fn select(m: $mask, a: $z, b: $z) -> $z {
                // The blend takes its second operand where the flag is set. SAFETY: as above.
                $z(unsafe { $blend(m.0, b.0, a.0) })
            }
            #[inline(always)]
            fn sqrt(self) -> $z {
                // SAFETY: as above.
                $z(unsafe { $sqrt(self.0) })
            }
            #[inline(always)]
            fn mul_add(self, a: $z, b: $z) -> $z {
                // SAFETY: as above.
                $z(unsafe { $fma(self.0, a.0, b.0) })
            }
            #[inline(always)]
            fn all(m: $mask) -> bool {
                m.0 == <$m>::MAX
            }
            #[inline(always)]
            fn any(m: $mask) -> bool {
                m.0 != 0
            }
        }
    };
}

register!(Z8, ZBits, ZMask, u8, __m512d, __m512i, f64, u64, F8, M8, DOUBLE,
    load = _mm512_loadu_pd, store = _mm512_storeu_pd, set1 = _mm512_set1_pd, iset1 = _mm512_set1_epi64,
    add = _mm512_add_pd, sub = _mm512_sub_pd, mul = _mm512_mul_pd, div = _mm512_div_pd, xor = _mm512_xor_pd, sqrt = _mm512_sqrt_pd, fma = _mm512_fmadd_pd,
    cmp = _mm512_cmp_pd_mask, blend = _mm512_mask_blend_pd, cast_i = _mm512_castpd_si512, cast_f = _mm512_castsi512_pd,
    isub = _mm512_sub_epi64, icmpeq = _mm512_cmpeq_epi64_mask, sllv = _mm512_sllv_epi64, srlv = _mm512_srlv_epi64, movepi = _mm512_movepi64_mask, movm = _mm512_movm_epi64);

register!(Z16, ZBits16, ZMask16, u16, __m512, __m512i, f32, u32, S16, N16, SINGLE,
    load = _mm512_loadu_ps, store = _mm512_storeu_ps, set1 = _mm512_set1_ps, iset1 = _mm512_set1_epi32,
    add = _mm512_add_ps, sub = _mm512_sub_ps, mul = _mm512_mul_ps, div = _mm512_div_ps, xor = _mm512_xor_ps, sqrt = _mm512_sqrt_ps, fma = _mm512_fmadd_ps,
    cmp = _mm512_cmp_ps_mask, blend = _mm512_mask_blend_ps, cast_i = _mm512_castps_si512, cast_f = _mm512_castsi512_ps,
    isub = _mm512_sub_epi32, icmpeq = _mm512_cmpeq_epi32_mask, sllv = _mm512_sllv_epi32, srlv = _mm512_srlv_epi32, movepi = _mm512_movepi32_mask, movm = _mm512_movm_epi32);

impl Z16 {
    /// Per lane, entry `index` of a sixteen-entry table.
    #[inline(always)]
    pub unsafe fn permute(table: &[f32; L], index: &V16) -> Z16 {
        // SAFETY: as above.
        unsafe { Z16(_mm512_permutexvar_ps(_mm512_loadu_si512(index.0.as_ptr().cast()), _mm512_loadu_ps(table.as_ptr()))) }
    }

    /// Per lane, entry `index` of an eight-entry table (indices below 8).
    #[inline(always)]
    pub unsafe fn permute8(table: &[f32; W], index: &V16) -> Z16 {
        // SAFETY: as above (the table zero-extended to sixteen entries).
        unsafe { Z16(_mm512_permutexvar_ps(_mm512_loadu_si512(index.0.as_ptr().cast()), _mm512_zextps256_ps512(_mm256_loadu_ps(table.as_ptr())))) }
    }

    /// The lanes widened to f64 (exactly): lanes 0–7 and 8–15.
    #[inline(always)]
    pub fn widen(self) -> [Z8; 2] {
        // SAFETY: as above.
        unsafe { [Z8(_mm512_cvtps_pd(_mm512_castps512_ps256(self.0))), Z8(_mm512_cvtps_pd(_mm512_extractf32x8_ps::<1>(self.0)))] }
    }

    /// Lanes 0–7 from `lo` and 8–15 from `hi`, rounded to f32.
    #[inline(always)]
    pub fn narrow(lo: Z8, hi: Z8) -> Z16 {
        // SAFETY: as above.
        unsafe { Z16(_mm512_insertf32x8::<1>(_mm512_castps256_ps512(_mm512_cvtpd_ps(lo.0)), _mm512_cvtpd_ps(hi.0))) }
    }
}

impl Z8 {
    /// Per lane of sixteen, entry `index` of a sixteen-entry table.
    #[inline(always)]
    pub unsafe fn permute(table: &[f64; L], index: &V16) -> D16 {
        // SAFETY: as above. The low four bits of each index pick one of the two halves' entries.
        unsafe {
            let (lo, hi) = (_mm512_loadu_pd(table.as_ptr()), _mm512_loadu_pd(table[W..].as_ptr()));
            let i = _mm512_loadu_si512(index.0.as_ptr().cast());
            let half = |k: __m256i| Z8(_mm512_permutex2var_pd(lo, _mm512_cvtepu32_epi64(k), hi)).store();
            D16::from_halves(half(_mm512_castsi512_si256(i)), half(_mm512_extracti64x4_epi64::<1>(i)))
        }
    }

    /// Per lane of sixteen, entry `index` of an eight-entry table (the low three bits of each index).
    #[inline(always)]
    pub unsafe fn permute8(table: &[f64; W], index: &V16) -> D16 {
        // SAFETY: as above.
        unsafe {
            let t = _mm512_loadu_pd(table.as_ptr());
            let i = _mm512_loadu_si512(index.0.as_ptr().cast());
            let lo = Z8(_mm512_permutexvar_pd(_mm512_cvtepu32_epi64(_mm512_castsi512_si256(i)), t)).store();
            let hi = Z8(_mm512_permutexvar_pd(_mm512_cvtepu32_epi64(_mm512_extracti64x4_epi64::<1>(i)), t)).store();
            D16::from_halves(lo, hi)
        }
    }
}

impl ZMask16 {
    /// The flags as the low 16 bits of an integer (lane i is bit i).
    #[inline(always)]
    pub fn bits(self) -> u32 {
        u32::from(self.0)
    }

    /// The flags of lanes 0–7 and 8–15.
    #[inline(always)]
    pub fn halves(self) -> [ZMask; 2] {
        [ZMask(self.0 as u8), ZMask((self.0 >> 8) as u8)]
    }

    /// Flags from those of lanes 0–7 and 8–15.
    #[inline(always)]
    pub fn join(lo: ZMask, hi: ZMask) -> ZMask16 {
        ZMask16(u16::from(lo.0) | u16::from(hi.0) << 8)
    }
}
