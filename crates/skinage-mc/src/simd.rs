//! Lane numbers for the photon lanes: plain arrays with element-wise operations, which the
//! compiler turns into single vector instructions (AVX-512, AVX2 or SSE2, whichever the caller is
//! compiled for), and the [`Real`] trait that lets one formula serve `f64`, `F8` and `S16` alike.
//! The tracer runs [`L`] = 16 lanes: single precision in `S16` (one 512-bit vector), double
//! precision in `D16`, two `F8` halves of eight lanes (the 8-wide f64 form compiles well; 16-wide
//! f64 arrays were compiled into much slower code, docs/transport.md).
//!
//! Every operation is IEEE-exact per element (+, −, ×, ÷, √, comparisons, bit moves); min and max
//! are defined by comparison and select, so every instruction set gives the same bits.

// Index loops over the lanes are the form the compiler maps onto single vector instructions.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Neg, Not, Shl, Shr, Sub};

/// f64 lanes per `F8`.
pub const W: usize = 8;
/// Lanes of the photon tracer: f32 lanes per `S16`, two `F8` halves per `D16`.
pub const L: usize = 16;

/// Eight f64 lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct F8(pub [f64; W]);

/// Eight u64 lanes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(align(64))]
pub struct U8(pub [u64; W]);

/// Eight lane flags, each all ones (true) or all zeros (false).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(align(64))]
pub struct M8(pub [u64; W]);

/// Sixteen f32 lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct S16(pub [f32; L]);

/// Sixteen u32 lanes: the bits of an `S16`, or lane counters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(align(64))]
pub struct V16(pub [u32; L]);

/// Sixteen lane flags, each all ones (true) or all zeros (false).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(align(64))]
pub struct N16(pub [u32; L]);

/// Sixteen f64 lanes, operated on as two `F8` halves (lanes 0–7 and 8–15).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct D16(pub [f64; L]);

macro_rules! compare32 {
    ($self:ident, $o:ident, $op:tt) => {{
        let mut r = [0u32; L];
        for i in 0..L {
            r[i] = if $self.0[i] $op $o.0[i] { u32::MAX } else { 0 };
        }
        N16(r)
    }};
}

impl S16 {
    /// Every lane `x` rounded to single precision.
    #[inline(always)]
    pub fn splat(x: f64) -> S16 {
        S16([x as f32; L])
    }

    /// Half `h` (lanes 8h..8h + 8) widened to f64 (exactly).
    #[inline(always)]
    pub fn half(self, h: usize) -> F8 {
        let mut r = [0.0; W];
        for i in 0..W {
            r[i] = f64::from(self.0[W * h + i]);
        }
        F8(r)
    }

    /// Lanes from two f64 halves, each rounded to single precision.
    #[inline(always)]
    pub fn from_halves(lo: F8, hi: F8) -> S16 {
        let mut r = [0.0; L];
        for i in 0..W {
            r[i] = lo.0[i] as f32;
            r[W + i] = hi.0[i] as f32;
        }
        S16(r)
    }
}

impl V16 {
    /// The low (`upper` false) or high 32 bits of each lane's word, lanes 0–7 from `lo` and
    /// 8–15 from `hi`.
    #[inline(always)]
    pub fn from_words(lo: U8, hi: U8, upper: bool) -> V16 {
        let k = if upper { 32 } else { 0 };
        let mut r = [0; L];
        for i in 0..W {
            r[i] = (lo.0[i] >> k) as u32;
            r[W + i] = (hi.0[i] >> k) as u32;
        }
        V16(r)
    }

    #[inline(always)]
    pub fn wrapping_add(self, o: V16) -> V16 {
        let mut r = self.0;
        for i in 0..L {
            r[i] = self.0[i].wrapping_add(o.0[i]);
        }
        V16(r)
    }

    /// Lanes where self < o (unsigned).
    #[inline(always)]
    pub fn lt(self, o: V16) -> N16 {
        compare32!(self, o, <)
    }

    #[inline(always)]
    pub fn eq(self, o: V16) -> N16 {
        compare32!(self, o, ==)
    }
}

impl N16 {
    /// The flag of lane `i`.
    #[inline(always)]
    pub fn get(&self, i: usize) -> bool {
        self.0[i] != 0
    }

    /// The flags as the low 16 bits of an integer (lane i is bit i).
    #[inline(always)]
    pub fn bits(&self) -> u32 {
        (0..L).fold(0, |b, i| b | ((self.0[i] & 1) << i))
    }

    /// Half `h` of the flags as f64 lane flags.
    #[inline(always)]
    pub fn half(self, h: usize) -> M8 {
        let mut r = [0; W];
        for i in 0..W {
            r[i] = if self.0[W * h + i] != 0 { u64::MAX } else { 0 };
        }
        M8(r)
    }

    /// Flags from two f64 halves.
    #[inline(always)]
    pub fn from_halves(lo: M8, hi: M8) -> N16 {
        let mut r = [0; L];
        for i in 0..W {
            r[i] = lo.0[i] as u32;
            r[W + i] = hi.0[i] as u32;
        }
        N16(r)
    }
}

impl D16 {
    #[inline(always)]
    pub fn splat(x: f64) -> D16 {
        D16([x; L])
    }

    /// Half `h` (lanes 8h..8h + 8).
    #[inline(always)]
    pub fn half(&self, h: usize) -> F8 {
        let mut r = [0.0; W];
        r.copy_from_slice(&self.0[W * h..W * h + W]);
        F8(r)
    }

    #[inline(always)]
    pub fn set_half(&mut self, h: usize, v: F8) {
        self.0[W * h..W * h + W].copy_from_slice(&v.0);
    }

    #[inline(always)]
    pub fn from_halves(lo: F8, hi: F8) -> D16 {
        let mut r = D16([0.0; L]);
        r.set_half(0, lo);
        r.set_half(1, hi);
        r
    }

    /// Single-precision lanes widened (exactly).
    #[inline(always)]
    pub fn widen(s: S16) -> D16 {
        D16::from_halves(s.half(0), s.half(1))
    }

    /// Each lane rounded to single precision.
    #[inline(always)]
    pub fn narrow(self) -> S16 {
        S16::from_halves(self.half(0), self.half(1))
    }

    #[inline(always)]
    pub fn select(m: N16, a: D16, b: D16) -> D16 {
        D16::from_halves(F8::select(m.half(0), a.half(0), b.half(0)), F8::select(m.half(1), a.half(1), b.half(1)))
    }

    #[inline(always)]
    pub fn lt(self, o: D16) -> N16 {
        N16::from_halves(self.half(0).lt(o.half(0)), self.half(1).lt(o.half(1)))
    }
}

macro_rules! by_halves {
    ($tr:ident, $f:ident) => {
        impl $tr for D16 {
            type Output = D16;
            #[inline(always)]
            fn $f(self, o: D16) -> D16 {
                D16::from_halves($tr::$f(self.half(0), o.half(0)), $tr::$f(self.half(1), o.half(1)))
            }
        }
    };
}

by_halves!(Add, add);
by_halves!(Sub, sub);
by_halves!(Mul, mul);

macro_rules! lanewise {
    ($t:ident, $tr:ident, $f:ident, |$a:ident, $b:ident| $e:expr) => {
        impl $tr for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: $t) -> $t {
                let mut r = self.0;
                for i in 0..r.len() {
                    let ($a, $b) = (self.0[i], o.0[i]);
                    r[i] = $e;
                }
                $t(r)
            }
        }
    };
}

lanewise!(F8, Add, add, |a, b| a + b);
lanewise!(F8, Sub, sub, |a, b| a - b);
lanewise!(F8, Mul, mul, |a, b| a * b);
lanewise!(F8, Div, div, |a, b| a / b);
lanewise!(U8, BitAnd, bitand, |a, b| a & b);
lanewise!(U8, BitOr, bitor, |a, b| a | b);
lanewise!(U8, BitXor, bitxor, |a, b| a ^ b);
lanewise!(M8, BitAnd, bitand, |a, b| a & b);
lanewise!(M8, BitOr, bitor, |a, b| a | b);
lanewise!(S16, Add, add, |a, b| a + b);
lanewise!(S16, Sub, sub, |a, b| a - b);
lanewise!(S16, Mul, mul, |a, b| a * b);
lanewise!(S16, Div, div, |a, b| a / b);
lanewise!(V16, BitAnd, bitand, |a, b| a & b);
lanewise!(V16, BitOr, bitor, |a, b| a | b);
lanewise!(N16, BitAnd, bitand, |a, b| a & b);
lanewise!(N16, BitOr, bitor, |a, b| a | b);

impl Neg for F8 {
    type Output = F8;
    #[inline(always)]
    fn neg(self) -> F8 {
        F8(self.0.map(|a| -a))
    }
}

impl Not for M8 {
    type Output = M8;
    #[inline(always)]
    fn not(self) -> M8 {
        M8(self.0.map(|a| !a))
    }
}

impl Neg for S16 {
    type Output = S16;
    #[inline(always)]
    fn neg(self) -> S16 {
        S16(self.0.map(|a| -a))
    }
}

impl Not for N16 {
    type Output = N16;
    #[inline(always)]
    fn not(self) -> N16 {
        N16(self.0.map(|a| !a))
    }
}

impl Shl<u32> for V16 {
    type Output = V16;
    #[inline(always)]
    fn shl(self, k: u32) -> V16 {
        V16(self.0.map(|a| a << k))
    }
}

impl Shr<u32> for V16 {
    type Output = V16;
    #[inline(always)]
    fn shr(self, k: u32) -> V16 {
        V16(self.0.map(|a| a >> k))
    }
}

impl Shl<u32> for U8 {
    type Output = U8;
    #[inline(always)]
    fn shl(self, k: u32) -> U8 {
        U8(self.0.map(|a| a << k))
    }
}

impl Shr<u32> for U8 {
    type Output = U8;
    #[inline(always)]
    fn shr(self, k: u32) -> U8 {
        U8(self.0.map(|a| a >> k))
    }
}

impl U8 {
    #[inline(always)]
    pub fn wrapping_add(self, o: U8) -> U8 {
        let mut r = self.0;
        for i in 0..W {
            r[i] = self.0[i].wrapping_add(o.0[i]);
        }
        U8(r)
    }

    #[inline(always)]
    pub fn rotate_left(self, k: u32) -> U8 {
        U8(self.0.map(|a| a.rotate_left(k)))
    }
}

impl F8 {
    #[inline(always)]
    pub fn splat(x: f64) -> F8 {
        F8([x; W])
    }
}

impl M8 {
    /// The flag of lane `i`.
    #[inline(always)]
    pub fn get(&self, i: usize) -> bool {
        self.0[i] != 0
    }

    /// The flags as the low W bits of an integer (lane i is bit i).
    #[inline(always)]
    pub fn bits(&self) -> u32 {
        (0..W).fold(0, |b, i| b | (((self.0[i] & 1) as u32) << i))
    }
}

/// The binary layout of a floating-point format and how many series terms its precision needs
/// in fastmath.rs (truncation below half an ulp on the reduced ranges used there).
pub struct Format {
    pub mant_bits: u32,
    pub exp_mask: u64,
    pub bias: u64,
    pub one_bits: u64,
    pub mant_mask: u64,
    /// Bits of 2^mant_bits, and its value.
    pub two_pow_mant_bits: u64,
    pub two_pow_mant: f64,
    /// 1.5·2^mant_bits: adding it rounds |v| < 2^(mant_bits − 1) to an integer in the low bits.
    pub rounder: f64,
    /// ln 2 split so that k·LN2_HI is exact for the k that occur [Cody80 in fastmath.rs].
    pub ln2_hi: f64,
    pub ln2_lo: f64,
    /// e^−x underflows to subnormals beyond this.
    pub exp_neg_max: f64,
    pub exp_terms: usize,
    pub atanh_terms: usize,
    pub sin_terms: usize,
    pub cos_terms: usize,
}

/// IEEE binary64.
pub const DOUBLE: Format = Format {
    mant_bits: 52,
    exp_mask: 0x7ff,
    bias: 1023,
    one_bits: 0x3ff0_0000_0000_0000,
    mant_mask: 0x000f_ffff_ffff_ffff,
    two_pow_mant_bits: 0x4330_0000_0000_0000,
    two_pow_mant: 4_503_599_627_370_496.0,
    rounder: 6_755_399_441_055_744.0,
    ln2_hi: 0.693_147_180_369_123_8,
    ln2_lo: 1.908_214_929_270_587_7e-10,
    exp_neg_max: 708.0,
    exp_terms: 13,
    atanh_terms: 11,
    sin_terms: 8,
    cos_terms: 9,
};

/// IEEE binary32.
pub const SINGLE: Format = Format {
    mant_bits: 23,
    exp_mask: 0xff,
    bias: 127,
    one_bits: 0x3f80_0000,
    mant_mask: 0x007f_ffff,
    two_pow_mant_bits: 0x4b00_0000,
    two_pow_mant: 8_388_608.0,
    rounder: 12_582_912.0,
    ln2_hi: 0.693_145_751_953_125,
    ln2_lo: 1.428_606_765_330_187e-6,
    exp_neg_max: 87.0,
    exp_terms: 8,
    atanh_terms: 6,
    sin_terms: 5,
    cos_terms: 6,
};

/// What the shared formulas (fastmath.rs, fresnel.rs) need of a number: `f64`/`f32` are one
/// lane, `F8`/`S16` eight. Comparisons give a `Mask`, chosen between with [`Real::select`].
pub trait Real: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self> {
    const FORMAT: Format;
    type Mask: Copy + BitAnd<Output = Self::Mask> + BitOr<Output = Self::Mask> + Not<Output = Self::Mask>;
    type Bits: Copy + BitAnd<Output = Self::Bits> + BitOr<Output = Self::Bits> + Shl<u32, Output = Self::Bits> + Shr<u32, Output = Self::Bits>;
    /// Every lane `x`, a value of `self`'s type (`self` itself is not read). The value in hand is
    /// the witness that the type's operations can run: the register types (avx512.rs, avx2.rs)
    /// can only be made by an `unsafe` constructor that requires their instruction set, so no safe
    /// call can execute an instruction the processor lacks.
    fn splat(self, x: f64) -> Self;
    /// The bits `x` in every lane (as [`Real::splat`]).
    fn bits_splat(self, x: u64) -> Self::Bits;
    fn to_bits(self) -> Self::Bits;
    fn from_bits(b: Self::Bits) -> Self;
    fn bits_sub(a: Self::Bits, b: Self::Bits) -> Self::Bits;
    fn bits_eq(a: Self::Bits, b: Self::Bits) -> Self::Mask;
    fn lt(self, o: Self) -> Self::Mask;
    fn le(self, o: Self) -> Self::Mask;
    fn eq(self, o: Self) -> Self::Mask;
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    fn sqrt(self) -> Self;
    /// self·a + b with one rounding (fused multiply-add; exact in every type, so the same bits).
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// Whether the flag is set in every lane.
    fn all(m: Self::Mask) -> bool;
    /// Whether the flag is set in any lane.
    fn any(m: Self::Mask) -> bool;
    #[inline(always)]
    fn abs(self) -> Self {
        Self::select(self.lt(self.splat(0.0)), -self, self)
    }
    /// The smaller of the two; `o` when either is NaN.
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Self::select(self.lt(o), self, o)
    }
    /// The larger of the two; `o` when either is NaN.
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Self::select(o.lt(self), self, o)
    }
}

impl Real for f64 {
    const FORMAT: Format = DOUBLE;
    type Mask = bool;
    type Bits = u64;
    #[inline(always)]
    fn splat(self, x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn bits_splat(self, x: u64) -> u64 {
        x
    }
    #[inline(always)]
    fn to_bits(self) -> u64 {
        f64::to_bits(self)
    }
    #[inline(always)]
    fn from_bits(b: u64) -> f64 {
        f64::from_bits(b)
    }
    #[inline(always)]
    fn bits_sub(a: u64, b: u64) -> u64 {
        a.wrapping_sub(b)
    }
    #[inline(always)]
    fn bits_eq(a: u64, b: u64) -> bool {
        a == b
    }
    #[inline(always)]
    fn lt(self, o: f64) -> bool {
        self < o
    }
    #[inline(always)]
    fn le(self, o: f64) -> bool {
        self <= o
    }
    #[inline(always)]
    fn eq(self, o: f64) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: f64, b: f64) -> f64 {
        if m { a } else { b }
    }
    #[inline(always)]
    fn mul_add(self, a: f64, b: f64) -> f64 {
        f64::mul_add(self, a, b)
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn all(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
}

macro_rules! compare {
    ($self:ident, $o:ident, $op:tt) => {{
        let mut r = [0u64; W];
        for i in 0..W {
            r[i] = if $self.0[i] $op $o.0[i] { u64::MAX } else { 0 };
        }
        M8(r)
    }};
}

impl Real for F8 {
    const FORMAT: Format = DOUBLE;
    type Mask = M8;
    type Bits = U8;
    #[inline(always)]
    fn splat(self, x: f64) -> F8 {
        F8::splat(x)
    }
    #[inline(always)]
    fn bits_splat(self, x: u64) -> U8 {
        U8([x; W])
    }
    #[inline(always)]
    fn to_bits(self) -> U8 {
        U8(self.0.map(f64::to_bits))
    }
    #[inline(always)]
    fn from_bits(b: U8) -> F8 {
        F8(b.0.map(f64::from_bits))
    }
    #[inline(always)]
    fn bits_sub(a: U8, b: U8) -> U8 {
        let mut r = a.0;
        for i in 0..W {
            r[i] = a.0[i].wrapping_sub(b.0[i]);
        }
        U8(r)
    }
    #[inline(always)]
    fn bits_eq(a: U8, b: U8) -> M8 {
        compare!(a, b, ==)
    }
    #[inline(always)]
    fn lt(self, o: F8) -> M8 {
        compare!(self, o, <)
    }
    #[inline(always)]
    fn le(self, o: F8) -> M8 {
        compare!(self, o, <=)
    }
    #[inline(always)]
    fn eq(self, o: F8) -> M8 {
        compare!(self, o, ==)
    }
    #[inline(always)]
    fn select(m: M8, a: F8, b: F8) -> F8 {
        let mut r = a.0;
        for i in 0..W {
            r[i] = f64::from_bits((a.0[i].to_bits() & m.0[i]) | (b.0[i].to_bits() & !m.0[i]));
        }
        F8(r)
    }
    #[inline(always)]
    fn mul_add(self, a: F8, b: F8) -> F8 {
        let mut r = self.0;
        for i in 0..r.len() {
            r[i] = f64::mul_add(self.0[i], a.0[i], b.0[i]);
        }
        F8(r)
    }
    #[inline(always)]
    fn sqrt(self) -> F8 {
        F8(self.0.map(f64::sqrt))
    }
    #[inline(always)]
    fn all(m: M8) -> bool {
        m.0.iter().fold(u64::MAX, |a, &b| a & b) != 0
    }
    #[inline(always)]
    fn any(m: M8) -> bool {
        m.0.iter().fold(0, |a, &b| a | b) != 0
    }
}

impl Real for f32 {
    const FORMAT: Format = SINGLE;
    type Mask = bool;
    type Bits = u32;
    #[inline(always)]
    fn splat(self, x: f64) -> f32 {
        x as f32
    }
    #[inline(always)]
    fn bits_splat(self, x: u64) -> u32 {
        x as u32
    }
    #[inline(always)]
    fn to_bits(self) -> u32 {
        f32::to_bits(self)
    }
    #[inline(always)]
    fn from_bits(b: u32) -> f32 {
        f32::from_bits(b)
    }
    #[inline(always)]
    fn bits_sub(a: u32, b: u32) -> u32 {
        a.wrapping_sub(b)
    }
    #[inline(always)]
    fn bits_eq(a: u32, b: u32) -> bool {
        a == b
    }
    #[inline(always)]
    fn lt(self, o: f32) -> bool {
        self < o
    }
    #[inline(always)]
    fn le(self, o: f32) -> bool {
        self <= o
    }
    #[inline(always)]
    fn eq(self, o: f32) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: f32, b: f32) -> f32 {
        if m { a } else { b }
    }
    #[inline(always)]
    fn mul_add(self, a: f32, b: f32) -> f32 {
        f32::mul_add(self, a, b)
    }
    #[inline(always)]
    fn sqrt(self) -> f32 {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn all(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
}

impl Real for S16 {
    const FORMAT: Format = SINGLE;
    type Mask = N16;
    type Bits = V16;
    #[inline(always)]
    fn splat(self, x: f64) -> S16 {
        S16::splat(x)
    }
    #[inline(always)]
    fn bits_splat(self, x: u64) -> V16 {
        V16([x as u32; L])
    }
    #[inline(always)]
    fn to_bits(self) -> V16 {
        V16(self.0.map(f32::to_bits))
    }
    #[inline(always)]
    fn from_bits(b: V16) -> S16 {
        S16(b.0.map(f32::from_bits))
    }
    #[inline(always)]
    fn bits_sub(a: V16, b: V16) -> V16 {
        let mut r = a.0;
        for i in 0..L {
            r[i] = a.0[i].wrapping_sub(b.0[i]);
        }
        V16(r)
    }
    #[inline(always)]
    fn bits_eq(a: V16, b: V16) -> N16 {
        compare32!(a, b, ==)
    }
    #[inline(always)]
    fn lt(self, o: S16) -> N16 {
        compare32!(self, o, <)
    }
    #[inline(always)]
    fn le(self, o: S16) -> N16 {
        compare32!(self, o, <=)
    }
    #[inline(always)]
    fn eq(self, o: S16) -> N16 {
        compare32!(self, o, ==)
    }
    #[inline(always)]
    fn select(m: N16, a: S16, b: S16) -> S16 {
        let mut r = a.0;
        for i in 0..L {
            r[i] = f32::from_bits((a.0[i].to_bits() & m.0[i]) | (b.0[i].to_bits() & !m.0[i]));
        }
        S16(r)
    }
    #[inline(always)]
    fn mul_add(self, a: S16, b: S16) -> S16 {
        let mut r = self.0;
        for i in 0..r.len() {
            r[i] = f32::mul_add(self.0[i], a.0[i], b.0[i]);
        }
        S16(r)
    }
    #[inline(always)]
    fn sqrt(self) -> S16 {
        S16(self.0.map(f32::sqrt))
    }
    #[inline(always)]
    fn all(m: N16) -> bool {
        m.0.iter().fold(u32::MAX, |a, &b| a & b) != 0
    }
    #[inline(always)]
    fn any(m: N16) -> bool {
        m.0.iter().fold(0, |a, &b| a | b) != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_follow_scalar_semantics() {
        let a = F8([1.0, -2.0, 0.5, f64::INFINITY, -0.0, 3.0, f64::NAN, 7.0]);
        let b = F8::splat(0.75);
        for i in 0..W {
            let (x, y) = (a.0[i], b.0[i]);
            assert_eq!((a + b).0[i].to_bits(), (x + y).to_bits());
            assert_eq!((a / b).0[i].to_bits(), (x / y).to_bits());
            assert_eq!(a.min(b).0[i].to_bits(), Real::min(x, y).to_bits());
            assert_eq!(a.max(b).0[i].to_bits(), Real::max(x, y).to_bits());
            assert_eq!(a.abs().0[i].to_bits(), Real::abs(x).to_bits());
            assert_eq!(a.lt(b).get(i), x < y);
            let s = F8::select(a.lt(b), a, b).0[i];
            assert_eq!(s.to_bits(), if x < y { x } else { y }.to_bits());
        }
    }
}
