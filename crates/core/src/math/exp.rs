//! [`exp`]: ARM optimized-routines' algorithm without FMA, and its fast path
//! for callers that bound the argument themselves, one or two at a time.

use super::exp_table::EXP_TAB;

/// 128/ln2.
const EXP_INV_LN2_N: f64 = f64::from_bits(0x4067_1547_652b_82fe);
/// -ln2/128, high part: its 35 bits make `k * EXP_NEG_LN2_HI_N` exact.
const EXP_NEG_LN2_HI_N: f64 = f64::from_bits(0xbf76_2e42_fefa_0000);
/// -ln2/128, low part.
const EXP_NEG_LN2_LO_N: f64 = f64::from_bits(0xbd0c_f79a_bc9e_3b3a);
/// 1.5 * 2^52: adding it rounds to an integer, kept in the low bits.
pub(super) const EXP_SHIFT: f64 = f64::from_bits(0x4338_0000_0000_0000);
/// exp(r) - 1 ~ r + C2 r^2 + ... + C5 r^5 on |r| <= ln2/256 (ARM's coefficients).
const EXP_C2: f64 = f64::from_bits(0x3fdf_ffff_ffff_fdbd);
const EXP_C3: f64 = f64::from_bits(0x3fc5_5555_5555_543c);
const EXP_C4: f64 = f64::from_bits(0x3fa5_5555_cf17_2b91);
const EXP_C5: f64 = f64::from_bits(0x3f81_1111_67a4_d017);
/// The top 12 bits (sign and exponent) of 2^-54 and 512: `exp` takes its fast
/// path for 2^-54 <= |x| < 512.
const EXP_TOP_TINY: u32 = 0x3c9;
const EXP_TOP_512: u32 = 0x408;
const EXP_TOP_1024: u32 = 0x409;

/// [`exp`] is +0 at and below this argument: e^−746 < 2^−1076, under half
/// the least subnormal. A caller that often asks below it (Boltzmann weights
/// at a small temperature) tests it first and skips the call.
pub const EXP_ZERO: f64 = -746.0;

/// e^x, within 0.511 ulp of the exact value (0.507 measured), with the same bits on every target.
///
/// The algorithm is ARM optimized-routines' `exp` (also glibc's and musl's),
/// evaluated without FMA; see the [module documentation](crate::math). Special
/// values: `exp(NaN)` is NaN, `exp(+inf)` = +inf, `exp(-inf)` = +0,
/// `exp(±0)` = 1 exactly; x > 709.782712893384 overflows to +inf; results
/// below 2^-1022 are subnormal (rounded once, not twice), and x below
/// -745.1332191019412 gives +0.
///
/// ```
/// use rec_lambda::math::exp;
/// assert_eq!(exp(0.0), 1.0);
/// assert_eq!(exp(1.0), std::f64::consts::E);
/// assert_eq!(exp(-745.2), 0.0);
/// assert_eq!(exp(710.0), f64::INFINITY);
/// ```
#[inline]
pub fn exp(x: f64) -> f64 {
    let abstop = ((x.to_bits() >> 52) & 0x7ff) as u32;
    // One unsigned comparison sends |x| < 2^-54, |x| >= 512, infinities and NaN
    // to the cold path.
    if abstop.wrapping_sub(EXP_TOP_TINY) >= EXP_TOP_512 - EXP_TOP_TINY {
        // Not to the cold path for x ≤ EXP_ZERO (−∞ too): 0.
        if x <= EXP_ZERO {
            return 0.0;
        }
        return exp_special(x);
    }
    exp_fast(x)
}

/// [`exp_fast`] takes arguments of magnitude below this.
pub(crate) const EXP_FAST_LIMIT: f64 = 512.0;

/// [`exp`] for −512 < x < 512 without its range test, for a caller whose own
/// test already bounds x (a Boltzmann weight, VDBE's Eq. 7): the same bits.
/// It is `exp`'s fast path, which for |x| < 2^-54 (where `exp` answers
/// `1 + x`) gives `1 + x` too: k = 0, r = x, and x²/2 is below half an ulp
/// of x. NaN stays NaN; other x give nonsense, not undefined behaviour.
#[inline(always)]
pub(crate) fn exp_fast(x: f64) -> f64 {
    debug_assert!(x.abs() < EXP_FAST_LIMIT || x.is_nan(), "exp_fast({x})");
    let (tmp, sbits, _) = exp_reduced(x);
    let scale = f64::from_bits(sbits);
    scale + scale * tmp
}

/// [`exp_fast`] of two arguments at once: the same operations in the same
/// order, so the same bits, lane by lane. On x86-64 they are SSE2's packed
/// forms (`mulpd`, `addpd`, ...: the same IEEE 754 operations, two at a
/// time), so one pass computes both (a Boltzmann weight pair, two of VDBE's
/// Eq. 7 novelties); elsewhere, two calls.
#[inline(always)]
pub(crate) fn exp_fast_pair(x: [f64; 2]) -> [f64; 2] {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE2, the one feature `exp_fast_pair_sse2` enables, is
        // part of every x86-64 target.
        unsafe { exp_fast_pair_sse2(x) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        x.map(exp_fast)
    }
}

/// [`exp_reduced`] and [`exp_fast`]'s last line, in SSE2's two lanes. In a
/// function that enables SSE2 the intrinsics are safe to call (none reads
/// or writes through a pointer); Rust does not let such a function be
/// `inline(always)`, but it is inlined all the same.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
#[inline]
fn exp_fast_pair_sse2(x: [f64; 2]) -> [f64; 2] {
    use std::arch::x86_64::{
        __m128d, _mm_add_epi64, _mm_add_pd, _mm_castpd_si128, _mm_castsi128_pd, _mm_cvtsd_f64, _mm_cvtsi128_si64,
        _mm_mul_pd, _mm_set_epi64x, _mm_set_pd, _mm_set1_pd, _mm_slli_epi64, _mm_sub_pd, _mm_unpackhi_epi64,
        _mm_unpackhi_pd,
    };
    let splat = _mm_set1_pd;
    let poly = |c_even: f64, c_odd: f64, r: __m128d| _mm_add_pd(splat(c_even), _mm_mul_pd(r, splat(c_odd)));
    let x = _mm_set_pd(x[1], x[0]);
    let kd = _mm_add_pd(_mm_mul_pd(splat(EXP_INV_LN2_N), x), splat(EXP_SHIFT));
    let ki = _mm_castpd_si128(kd);
    let kd = _mm_sub_pd(kd, splat(EXP_SHIFT));
    let r = _mm_add_pd(_mm_add_pd(x, _mm_mul_pd(kd, splat(EXP_NEG_LN2_HI_N))), _mm_mul_pd(kd, splat(EXP_NEG_LN2_LO_N)));
    let (tail0, base0) = exp_table_row(_mm_cvtsi128_si64(ki) as u64);
    let (tail1, base1) = exp_table_row(_mm_cvtsi128_si64(_mm_unpackhi_epi64(ki, ki)) as u64);
    let tail = _mm_set_pd(f64::from_bits(tail1), f64::from_bits(tail0));
    let top = _mm_slli_epi64::<EXP_SCALE_SHIFT>(ki);
    let sbits = _mm_add_epi64(_mm_set_epi64x(base1 as i64, base0 as i64), top);
    let r2 = _mm_mul_pd(r, r);
    let tmp = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(tail, r), _mm_mul_pd(r2, poly(EXP_C2, EXP_C3, r))),
        _mm_mul_pd(_mm_mul_pd(r2, r2), poly(EXP_C4, EXP_C5, r)),
    );
    let scale = _mm_castsi128_pd(sbits);
    let y = _mm_add_pd(scale, _mm_mul_pd(scale, tmp));
    [_mm_cvtsd_f64(y), _mm_cvtsd_f64(_mm_unpackhi_pd(y, y))]
}

/// The common part of [`exp`]: `x = (k + r/ln2*128) ln2/128` and
/// `2^(k/128) exp(r) = scale (1 + tmp)`; returns `(tmp, bits of scale, k's bits)`.
/// `scale` is a valid double only for -1022*128 < k < 1024*128.
#[inline(always)]
fn exp_reduced(x: f64) -> (f64, u64, u64) {
    let z = EXP_INV_LN2_N * x;
    // k = round(z): the sum is rounded to an integer in its low mantissa bits.
    let kd = z + EXP_SHIFT;
    let ki = kd.to_bits();
    let kd = kd - EXP_SHIFT;
    // r in [-ln2/256, ln2/256]; kd * EXP_NEG_LN2_HI_N is exact.
    let r = x + kd * EXP_NEG_LN2_HI_N + kd * EXP_NEG_LN2_LO_N;
    let (tail, base) = exp_table_row(ki);
    let tail = f64::from_bits(tail);
    let sbits = base.wrapping_add(ki << EXP_SCALE_SHIFT);
    let r2 = r * r;
    // exp(x) = scale (1 + tail) exp(r) ~ scale + scale * (tail + exp(r) - 1).
    let tmp = tail + r + r2 * (EXP_C2 + r * EXP_C3) + r2 * r2 * (EXP_C4 + r * EXP_C5);
    (tmp, sbits, ki)
}

/// Row k mod 128 of `EXP_TAB`, for the bits `ki` of k (in their low bits):
/// the bits of T_k, and those of H_k minus k << [`EXP_SCALE_SHIFT`].
#[inline(always)]
fn exp_table_row(ki: u64) -> (u64, u64) {
    let idx = 2 * (ki % 128) as usize;
    (EXP_TAB[idx], EXP_TAB[idx + 1])
}

/// k << this adds k/128 to the exponent field of 2^(k/128)'s bits (52 − 7).
const EXP_SCALE_SHIFT: i32 = 45;

/// [`exp`] for |x| < 2^-54, −746 < x <= −512, x >= 512, +inf and NaN
/// ([`exp`] itself answers x <= −746, −inf included).
#[cold]
#[inline(never)]
fn exp_special(x: f64) -> f64 {
    let abstop = ((x.to_bits() >> 52) & 0x7ff) as u32;
    if abstop < EXP_TOP_TINY {
        // |x| < 2^-54, ±0 and subnormals included: e^x rounds to 1 (1 + x keeps
        // the rounding of a tiny x right).
        return 1.0 + x;
    }
    if abstop >= EXP_TOP_1024 {
        // x >= 1024 overflows; NaN stays NaN and +inf is +inf.
        return if abstop == 0x7ff { 1.0 + x } else { f64::INFINITY };
    }
    // 512 <= |x| < 1024: 2^(k/128) may be outside the normal range.
    let (tmp, sbits, ki) = exp_reduced(x);
    if ki & 0x8000_0000 == 0 {
        // k > 0: scale by 2^1009 afterwards; overflow gives +inf.
        let scale = f64::from_bits(sbits.wrapping_sub(1009 << 52));
        return f64::from_bits(0x7f00_0000_0000_0000) * (scale + scale * tmp);
    }
    // k < 0: compute the result times 2^1022 and scale at the end.
    let scale = f64::from_bits(sbits.wrapping_add(1022 << 52));
    let mut y = scale + scale * tmp;
    if y < 1.0 {
        // The result is subnormal: round y to its final precision first, so that
        // the scaling below (exact) does not round a second time.
        let lo = scale - y + scale * tmp;
        let hi = 1.0 + y;
        let lo = 1.0 - hi + y + lo;
        y = (hi + lo) - 1.0;
    }
    f64::MIN_POSITIVE * y
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::{exp, exp_fast, exp_fast_pair};

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// `exp_fast` is `exp` on −512 < x < 512: uniformly over the range,
        /// and by magnitude down to the subnormals, where `exp` answers
        /// `1 + x` on its own path.
        #[test]
        fn exp_fast_is_exp_below_512(
            uniform in -511.999f64..511.999,
            mantissa in 1.0f64..2.0,
            power in -1074i32..9,
            negative in any::<bool>(),
        ) {
            let by_magnitude = mantissa * 2f64.powi(power);
            let by_magnitude = if negative { -by_magnitude } else { by_magnitude };
            for x in [uniform, by_magnitude] {
                prop_assume!(x.abs() < 512.0);
                prop_assert_eq!(exp_fast(x).to_bits(), exp(x).to_bits(), "x = {:e}", x);
            }
        }
    }

    proptest! {
        /// Each lane of the pair is `exp_fast` of its argument, whatever the
        /// other lane holds (a different table row, a NaN).
        #[test]
        fn exp_fast_pair_is_exp_fast_in_each_lane(
            a in -511.999f64..511.999,
            b in prop_oneof![4 => -511.999f64..511.999, 1 => Just(f64::NAN), 1 => Just(0.0), 1 => -1e-17f64..1e-17],
            swap in any::<bool>(),
        ) {
            let x = if swap { [b, a] } else { [a, b] };
            let y = exp_fast_pair(x);
            for lane in 0..2 {
                prop_assert_eq!(y[lane].to_bits(), exp_fast(x[lane]).to_bits(), "x = {:?}", x);
            }
        }
    }

    /// The pair at the edges of the fast path, each against every other.
    #[test]
    fn exp_fast_pair_at_the_edges() {
        let below_512 = f64::from_bits(512f64.to_bits() - 1);
        let tiny = f64::from_bits(0x3c90_0000_0000_0000); // 2^-54
        let edges = [0.0, -0.0, f64::from_bits(1), tiny, -tiny, below_512, -below_512, 1.0, -1.0, -37.5];
        for a in edges {
            for b in edges {
                let y = exp_fast_pair([a, b]);
                assert_eq!(
                    [y[0].to_bits(), y[1].to_bits()],
                    [exp(a).to_bits(), exp(b).to_bits()],
                    "x = [{a:e}, {b:e}]"
                );
            }
        }
        let y = exp_fast_pair([f64::NAN, 1.0]);
        assert!(y[0].is_nan());
        assert_eq!(y[1], std::f64::consts::E);
    }

    /// The edges of `exp`'s fast-path test, and the tiny arguments it sends
    /// elsewhere: ±0, the least subnormal, 2^-54 and its neighbour below,
    /// and the largest argument below 512.
    #[test]
    fn exp_fast_is_exp_at_the_edges() {
        let tiny = f64::from_bits(0x3c90_0000_0000_0000); // 2^-54
        let below_512 = f64::from_bits(512f64.to_bits() - 1);
        for x in [0.0, f64::from_bits(1), tiny, f64::from_bits(tiny.to_bits() - 1), f64::MIN_POSITIVE, below_512] {
            for x in [x, -x] {
                assert_eq!(exp_fast(x).to_bits(), exp(x).to_bits(), "x = {x:e}");
            }
        }
        assert!(exp_fast(f64::NAN).is_nan());
    }
}
