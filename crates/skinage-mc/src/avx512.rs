//! Eight f64 lanes as one AVX-512 register ([`Z8`]), for the loops where the compiler does not
//! turn the array form [`F8`] into whole-register code: the interface root search (interface.rs),
//! which it otherwise splits into 128- and 256-bit pieces with shuffles between them.
//!
//! Every operation is the IEEE-exact instruction of the corresponding `F8` operation (+, −, ×, ÷,
//! √, ordered comparisons, blends, integer bit moves; no fused multiply-add), so the shared
//! formulas give the same bits with either type.
//!
//! Safety: every method executes AVX-512F/DQ instructions, so these types may only be used where
//! the processor has them. The module is private to the crate and its only user is lanes.rs's
//! `RegisterSearch`, an `unsafe` kernel that only the AVX-512 tracer calls, after run-time
//! detection; [`Z8::load`], the way in from the array form, is `unsafe` to mark that contract.

use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Shl, Shr, Sub};

use crate::simd::{Format, Real, DOUBLE, F8, M8, W};

const _: () = assert!(W == 8, "a Z8 holds eight f64 lanes");

/// Eight f64 lanes in one AVX-512 register.
#[derive(Clone, Copy, Debug)]
pub struct Z8(__m512d);

/// The bits of a [`Z8`].
#[derive(Clone, Copy, Debug)]
pub struct ZBits(__m512i);

/// Eight lane flags in a mask register (lane i is bit i).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ZMask(u8);

impl Z8 {
    /// The lanes of `x`.
    ///
    /// # Safety
    /// The processor must have AVX-512F and AVX-512DQ.
    #[inline(always)]
    pub unsafe fn load(x: &F8) -> Z8 {
        Z8(_mm512_loadu_pd(x.0.as_ptr()))
    }

    /// Back to the array form.
    #[inline(always)]
    pub fn store(self) -> F8 {
        let mut r = F8([0.0; W]);
        // SAFETY: these types are used only where AVX-512F/DQ is available (module docs).
        unsafe { _mm512_storeu_pd(r.0.as_mut_ptr(), self.0) };
        r
    }
}

impl ZMask {
    /// The flags of `m`.
    #[inline(always)]
    pub fn from_m8(m: M8) -> ZMask {
        ZMask(m.bits() as u8)
    }

    /// Back to the array form (all-ones or zero lanes).
    #[inline(always)]
    pub fn to_m8(self) -> M8 {
        M8(std::array::from_fn(|i| if self.0 >> i & 1 == 1 { u64::MAX } else { 0 }))
    }
}

macro_rules! binary {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl $tr for Z8 {
            type Output = Z8;
            #[inline(always)]
            fn $f(self, o: Z8) -> Z8 {
                // SAFETY: these types are used only where AVX-512F/DQ is available (module docs).
                Z8(unsafe { $intr(self.0, o.0) })
            }
        }
    };
}

binary!(Add, add, _mm512_add_pd);
binary!(Sub, sub, _mm512_sub_pd);
binary!(Mul, mul, _mm512_mul_pd);
binary!(Div, div, _mm512_div_pd);

impl Neg for Z8 {
    type Output = Z8;
    #[inline(always)]
    fn neg(self) -> Z8 {
        // SAFETY: as above (AVX-512DQ for the xor).
        Z8(unsafe { _mm512_xor_pd(self.0, _mm512_set1_pd(-0.0)) })
    }
}

impl BitAnd for ZBits {
    type Output = ZBits;
    #[inline(always)]
    fn bitand(self, o: ZBits) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_and_si512(self.0, o.0) })
    }
}

impl BitOr for ZBits {
    type Output = ZBits;
    #[inline(always)]
    fn bitor(self, o: ZBits) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_or_si512(self.0, o.0) })
    }
}

impl Shl<u32> for ZBits {
    type Output = ZBits;
    #[inline(always)]
    fn shl(self, k: u32) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_sllv_epi64(self.0, _mm512_set1_epi64(i64::from(k))) })
    }
}

impl Shr<u32> for ZBits {
    type Output = ZBits;
    #[inline(always)]
    fn shr(self, k: u32) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_srlv_epi64(self.0, _mm512_set1_epi64(i64::from(k))) })
    }
}

impl BitAnd for ZMask {
    type Output = ZMask;
    #[inline(always)]
    fn bitand(self, o: ZMask) -> ZMask {
        ZMask(self.0 & o.0)
    }
}

impl BitOr for ZMask {
    type Output = ZMask;
    #[inline(always)]
    fn bitor(self, o: ZMask) -> ZMask {
        ZMask(self.0 | o.0)
    }
}

impl Not for ZMask {
    type Output = ZMask;
    #[inline(always)]
    fn not(self) -> ZMask {
        ZMask(!self.0)
    }
}

impl Real for Z8 {
    const FORMAT: Format = DOUBLE;
    type Mask = ZMask;
    type Bits = ZBits;
    #[inline(always)]
    fn splat(x: f64) -> Z8 {
        // SAFETY: as above.
        Z8(unsafe { _mm512_set1_pd(x) })
    }
    #[inline(always)]
    fn bits_splat(x: u64) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_set1_epi64(x as i64) })
    }
    #[inline(always)]
    fn to_bits(self) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_castpd_si512(self.0) })
    }
    #[inline(always)]
    fn from_bits(b: ZBits) -> Z8 {
        // SAFETY: as above.
        Z8(unsafe { _mm512_castsi512_pd(b.0) })
    }
    #[inline(always)]
    fn bits_sub(a: ZBits, b: ZBits) -> ZBits {
        // SAFETY: as above.
        ZBits(unsafe { _mm512_sub_epi64(a.0, b.0) })
    }
    #[inline(always)]
    fn bits_eq(a: ZBits, b: ZBits) -> ZMask {
        // SAFETY: as above.
        ZMask(unsafe { _mm512_cmpeq_epi64_mask(a.0, b.0) })
    }
    #[inline(always)]
    fn lt(self, o: Z8) -> ZMask {
        // Ordered, quiet: false where either is NaN, as f64's `<`. SAFETY: as above.
        ZMask(unsafe { _mm512_cmp_pd_mask::<_CMP_LT_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn le(self, o: Z8) -> ZMask {
        // SAFETY: as above.
        ZMask(unsafe { _mm512_cmp_pd_mask::<_CMP_LE_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn eq(self, o: Z8) -> ZMask {
        // SAFETY: as above.
        ZMask(unsafe { _mm512_cmp_pd_mask::<_CMP_EQ_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn select(m: ZMask, a: Z8, b: Z8) -> Z8 {
        // The blend takes its second operand where the flag is set. SAFETY: as above.
        Z8(unsafe { _mm512_mask_blend_pd(m.0, b.0, a.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Z8 {
        // SAFETY: as above.
        Z8(unsafe { _mm512_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn all(m: ZMask) -> bool {
        m.0 == u8::MAX
    }
    #[inline(always)]
    fn any(m: ZMask) -> bool {
        m.0 != 0
    }
}
