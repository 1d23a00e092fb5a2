//! `exp`, `cos` and `ln` with the same bits on every CPU and operating system.
//!
//! The algorithmic core promises bit-identical results everywhere, but
//! `f64::exp` and `f64::cos` call the platform's libm. glibc even chooses, at
//! load time and by the CPU it finds, between an FMA build and a plain SSE2
//! build of each, and the two disagree in the last bit: glibc 2.36's FMA and
//! SSE2 `exp` differ on 680 of 10^6 arguments (q - best)/τ in [-50, 0] and on
//! 718 of 10^6 θ in [-5, 5], its two `cos` on 696 of 10^6 arguments 3x,
//! x in [-1.2, 0.6] (the sample below; `GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA`
//! selects the SSE2 builds). Other libms (musl, Apple's, the `libm` crate below) round
//! differently again.
//!
//! The functions here use only IEEE 754 binary64 additions, subtractions,
//! multiplications and comparisons, rounded to nearest (divisions only of
//! constants, folded at compile time), and integer operations, in a fixed
//! order. Nothing here calls `mul_add`, an FMA or the platform's libm; the
//! only intrinsics are SSE2's packed additions, subtractions and
//! multiplications on x86-64 (two `exp`s at once, for the policies), which
//! are the same IEEE 754 operations two at a time. Rust never fuses
//! `a * b + c` into an FMA on its own (it does not contract floating-point
//! expressions; only an explicit `mul_add` is fused), so every expression
//! is evaluated exactly as written and the
//! results are the same bits on every target whose `f64` arithmetic is
//! IEEE 754: all tier-1 targets, x86-64 with or without FMA, AArch64,
//! WebAssembly. (Not x87-only targets such as `i586`, where Rust's own `f64`
//! arithmetic keeps excess precision.) A NaN result is NaN everywhere, but
//! its sign and payload bits are the hardware's (x86 and ARM differ), as for
//! any Rust float operation.
//!
//! # Accuracy
//!
//! Measured against mpmath (200 bits; 1,300 for |x| >= 2^20), the error in
//! ulps of the exact value, on the sample `tests/math.rs`'s ignored
//! `dump_accuracy_sample` writes and `scripts/math-table.py accuracy` reads
//! (3.1 × 10^6 arguments of `exp`: 10^6 in [-50, 0], 10^6 in [-5, 5],
//! 5 × 10^5 over the normal results' range, 2 × 10^5 with subnormal results,
//! 2 × 10^5 with |x| in [2^-60, 1); 1.3 × 10^6 of `cos`: 10^6 of the mountain
//! car's 3x, 2 × 10^5 with |x| in [2^-30, 2^20), 10^5 up to 2^1023):
//!
//! * [`exp`]: at most 0.507 ulp (ARM's bound for this algorithm without FMA
//!   is 0.511), subnormal results included; 99.92% of the results are
//!   correctly rounded (2,446 of the 3.1 × 10^6 are not, 5 of them among the
//!   200,000 subnormal ones). glibc's FMA `exp` is slightly better (0.507 ulp,
//!   99.94%).
//! * [`cos`]: correctly rounded on every argument of the sample and of the
//!   table of `tests/data/math-bits.csv` (at most 0.5000 ulp). glibc's is not:
//!   its FMA build misrounds 1,393 of the car's 10^6 arguments (0.14%, about
//!   1 in 700; at most 0.515 ulp), so ours differs from glibc's, and from
//!   Gymnasium's `math.cos` on glibc, on exactly those.
//!
//! * [`ln`]: at most 0.760 ulp, not correctly rounded on 7.2% of 10^5
//!   arguments in (0, 1) (the normal sampler's tail takes the logarithm of
//!   such draws); within 1 ulp on all of the table's. It is off every hot
//!   path, so it is the short algorithm, not the most accurate one.
//!
//! # Why not the `libm` crate
//!
//! `libm` 0.2.16 (rust-lang's port of musl, well kept, already in our
//! dependency tree through `num-traits`) is pure Rust and deterministic for
//! `exp` and `cos` on every target where ours is: its `arch` feature swaps in
//! x87 code for `exp` only on x86 without SSE2, and otherwise only the
//! correctly rounded hardware `sqrt` and `fma`. Its errors stay below 1 ulp
//! (at most 0.894 ulp for `exp`, 0.747 for `cos` on a sample like the one
//! above), so it meets the letter of "within 1 ulp". We keep our own because,
//! measured on the same arguments and machine:
//!
//! * its `exp` (FreeBSD's `e_exp`) is not correctly rounded on 7.9% of the
//!   arguments (ours: 0.08%), differs from glibc's on 9.7% of the (q - best)/τ
//!   above (ours: on the 0.07% where glibc's own two builds disagree), and is
//!   twice as slow: 10.8 ns a call against 5.4 ns for ours and 4.9 ns for
//!   glibc's FMA build (criterion, scrambled arguments in [-50, 0], one
//!   core). `exp` is the hot path of Softmax, Max-Boltzmann and VDBE-Softmax,
//!   and even ours, without FMA, costs the robot's steps against glibc's FMA
//!   build: Softmax 11.1 -> 10.2 M steps/s, VDBE-Softmax 9.3 -> 8.1 M
//!   (criterion, `agent_steps`, REC-local, λ = 0.9, idle core; callgrind
//!   counts 6% and 4% fewer instructions a step, glibc's being a call);
//! * its `cos` (FreeBSD's `k_cos`) is faster than ours (7.8 ns a call when
//!   glibc's took 8.4 ns; ours now takes 14.4 ns where glibc's takes 10.0 ns,
//!   criterion, the car's arguments scrambled, one core) but misrounds 2.9% of
//!   the car's arguments. Ours is correctly rounded, so its bits are the one
//!   right answer: any other correctly rounded `cos` (CORE-MATH's, or our own
//!   near path below, which took ours from 23.3 to 14.4 ns without changing a
//!   bit) gives the same, and the mountain car agrees with Gymnasium on glibc
//!   wherever glibc rounds correctly (99.86% of the car's arguments). The
//!   price: the car calls `cos` once a step, about 90 of the 558
//!   instructions of a two-goal car's ε-greedy step (callgrind);
//! * a crate's bits are those of a version: `libm` has been replacing
//!   routines by correctly rounded ports, and a semver-compatible update
//!   could change every golden file unless pinned with `=`.
//!
//! # Sources
//!
//! * `exp` is ARM optimized-routines' `math/exp.c` (Szabolcs Nagy, 2018;
//!   MIT OR Apache-2.0 WITH LLVM-exception), which glibc (since 2.28) and
//!   musl (since 1.1.20) use too: operation for operation it is glibc's SSE2
//!   `exp` (the same bits on all 3.1 × 10^6 arguments above; glibc's FMA
//!   build differs on 1,698 of them).
//!   `x = k ln2/128 + r`, `|r| <= ln2/256`, `e^x = 2^(k/128) e^r`, with
//!   2^(k/128) from a 128-entry table and `e^r - 1` a degree-5 polynomial.
//! * `cos` of `|x| < 4` (the mountain car's arguments) writes `|x| = k/128 + t`,
//!   `|t| <= 1/256`, and combines cos(k/128) and sin(k/128) from a
//!   double-double table with Taylor polynomials in `t` (Tang's table method),
//!   without reducing by pi/2. That sum is returned when Ziv's rounding test
//!   ("Fast evaluation of elementary mathematical functions with correctly
//!   rounded last bit", ACM TOMS 17, 1991), with an absolute error bound of
//!   2^-66, shows that it rounds as the exact value does (on 99.7% of the
//!   arguments of a run of Figure 3's car).
//! * Otherwise `cos` reduces `x` to `r = x - n pi/2`, `|r| <= pi/4`, as a
//!   double-double: for `|x| < 2^20` by Cody and Waite's method with pi/2
//!   in four pieces (those of FreeBSD's `e_rem_pio2.c`), for larger `|x|` by
//!   Payne and Hanek's method ("Radian reduction for trigonometric
//!   functions", SIGNUM Newsletter 18, 1983) with 256 bits of 2/pi, in
//!   integer arithmetic. It then writes `r = k/128 + t` and combines the same
//!   table's entries with the same polynomials. That fast evaluation is
//!   returned when Ziv's test, with a relative error bound of 2^-64, shows
//!   that it rounds as the exact value does; otherwise a double-double
//!   evaluation of the same sum decides.
//!
//! * `ln` is FreeBSD's `e_log.c` (Sun's fdlibm, "freely granted" notice;
//!   the `libm` crate's `log` is the same port): `x = 2^k (1 + f)` with
//!   `sqrt(2)/2 < 1 + f < sqrt(2)`, `ln(1 + f)` from `s = f/(2 + f)` and a
//!   degree-14 polynomial in `s`. Its constants are written as bits here, so
//!   a crate update cannot change them.
//!
//! The tables are generated by `scripts/math-table.py`, which also writes
//! the test data of `tests/math.rs` and checks the tables (`check`).

// ---- exp ----------------------------------------------------------------------

/// 128/ln2.
const EXP_INV_LN2_N: f64 = f64::from_bits(0x4067_1547_652b_82fe);
/// -ln2/128, high part: its 35 bits make `k * EXP_NEG_LN2_HI_N` exact.
const EXP_NEG_LN2_HI_N: f64 = f64::from_bits(0xbf76_2e42_fefa_0000);
/// -ln2/128, low part.
const EXP_NEG_LN2_LO_N: f64 = f64::from_bits(0xbd0c_f79a_bc9e_3b3a);
/// 1.5 * 2^52: adding it rounds to an integer, kept in the low bits.
const EXP_SHIFT: f64 = f64::from_bits(0x4338_0000_0000_0000);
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
/// evaluated without FMA; see the [module documentation](self). Special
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
/// time), which take about half the instructions of two calls (a Boltzmann
/// weight pair, two of VDBE's Eq. 7 novelties); elsewhere, two calls.
#[inline(always)]
pub(crate) fn exp_fast_pair(x: [f64; 2]) -> [f64; 2] {
    #[cfg(target_arch = "x86_64")]
    {
        exp_fast_pair_sse2(x)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        x.map(exp_fast)
    }
}

/// [`exp_reduced`] and [`exp_fast`]'s last line, in SSE2's two lanes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn exp_fast_pair_sse2(x: [f64; 2]) -> [f64; 2] {
    use std::arch::x86_64::{
        __m128d, _mm_add_epi64, _mm_add_pd, _mm_castpd_si128, _mm_castsi128_pd, _mm_cvtsi128_si64, _mm_mul_pd,
        _mm_set_epi64x, _mm_set_pd, _mm_set1_pd, _mm_slli_epi64, _mm_storeu_pd, _mm_sub_pd, _mm_unpackhi_epi64,
    };
    // SAFETY: SSE2 is part of every x86-64 target; `storeu` writes the two
    // lanes into `y`, which has room for them (and needs no alignment).
    unsafe {
        let splat = _mm_set1_pd;
        let poly = |c_even: f64, c_odd: f64, r: __m128d| _mm_add_pd(splat(c_even), _mm_mul_pd(r, splat(c_odd)));
        let x = _mm_set_pd(x[1], x[0]);
        let kd = _mm_add_pd(_mm_mul_pd(splat(EXP_INV_LN2_N), x), splat(EXP_SHIFT));
        let ki = _mm_castpd_si128(kd);
        let kd = _mm_sub_pd(kd, splat(EXP_SHIFT));
        let r =
            _mm_add_pd(_mm_add_pd(x, _mm_mul_pd(kd, splat(EXP_NEG_LN2_HI_N))), _mm_mul_pd(kd, splat(EXP_NEG_LN2_LO_N)));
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
        let mut y = [0.0; 2];
        _mm_storeu_pd(y.as_mut_ptr(), _mm_add_pd(scale, _mm_mul_pd(scale, tmp)));
        y
    }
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

// ---- ln -----------------------------------------------------------------------

/// ln2 in two parts: `k * LN_LN2_HI` is exact for |k| < 2000.
const LN_LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN_LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// The Remez polynomial `R(z) ~ LG1 s^2 + ... + LG7 s^14` of `e_log.c`.
const LN_LG1: f64 = f64::from_bits(0x3fe5_5555_5555_5593);
const LN_LG2: f64 = f64::from_bits(0x3fd9_9999_9997_fa04);
const LN_LG3: f64 = f64::from_bits(0x3fd2_4924_9422_9359);
const LN_LG4: f64 = f64::from_bits(0x3fcc_71c5_1d8e_78af);
const LN_LG5: f64 = f64::from_bits(0x3fc7_4664_96cb_03de);
const LN_LG6: f64 = f64::from_bits(0x3fc3_9a09_d078_c69f);
const LN_LG7: f64 = f64::from_bits(0x3fc2_f112_df3e_5244);

/// The natural logarithm, within 1 ulp of the exact value, with the same
/// bits on every target. It is the normal sampler's tail (see
/// [`normal`](crate::normal)), so it is off the hot path.
///
/// The algorithm is FreeBSD's `e_log.c` (Sun's fdlibm, also the `libm`
/// crate's `log`), operation for operation. Special values: `ln(±0)` = −∞,
/// `ln(x < 0)` and `ln(NaN)` are NaN, `ln(+∞)` = +∞, `ln(1)` = +0.
///
/// ```
/// use rec_lambda::math::ln;
/// assert_eq!(ln(1.0), 0.0);
/// assert_eq!(ln(2.0), std::f64::consts::LN_2);
/// assert_eq!(ln(0.0), f64::NEG_INFINITY);
/// assert!(ln(-1.0).is_nan());
/// ```
pub fn ln(x: f64) -> f64 {
    let mut x = x;
    let mut bits = x.to_bits();
    let mut high = (bits >> 32) as u32;
    let mut k: i32 = 0;
    if high < 0x0010_0000 || high >> 31 != 0 {
        // x < 2^-1022 or negative.
        if bits << 1 == 0 {
            return f64::NEG_INFINITY; // ±0
        }
        if high >> 31 != 0 {
            return f64::NAN; // x < 0
        }
        // Subnormal: scale up by 2^54.
        k -= 54;
        x *= f64::from_bits(0x4350_0000_0000_0000);
        bits = x.to_bits();
        high = (bits >> 32) as u32;
    } else if high >= 0x7ff0_0000 {
        return x; // +∞ or NaN
    } else if high == 0x3ff0_0000 && bits << 32 == 0 {
        return 0.0;
    }
    // x = 2^k (1 + f), sqrt(2)/2 < 1 + f < sqrt(2).
    high += 0x3ff0_0000 - 0x3fe6_a09e;
    k += (high >> 20) as i32 - 0x3ff;
    high = (high & 0x000f_ffff) + 0x3fe6_a09e;
    let x = f64::from_bits((u64::from(high) << 32) | (bits & 0xffff_ffff));
    // ln(1 + f) = f − s (f − R) with s = f/(2 + f), evaluated as e_log.c does.
    let f = x - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LN_LG2 + w * (LN_LG4 + w * LN_LG6));
    let t2 = z * (LN_LG1 + w * (LN_LG3 + w * (LN_LG5 + w * LN_LG7)));
    let r = t2 + t1;
    let dk = f64::from(k);
    s * (hfsq + r) + dk * LN_LN2_LO - hfsq + f + dk * LN_LN2_HI
}

// ---- clip ---------------------------------------------------------------------

/// `x` clipped into `[low, high]`: REC's bound[·] (Eq. 8-10) and the
/// mountain car's clips. Unlike `f64::clamp` it does not re-check
/// `low ≤ high` on every step (the bounds are validated once, when their
/// owner is built; a `debug_assert` keeps the check in tests); like it, it
/// compares in the same order and lets a NaN through, to be detected, not
/// hidden. Two selects, no branch (they compile to `maxsd` and `minsd`): a
/// drawn θ's clip is taken at random.
#[inline(always)]
pub(crate) fn clip(x: f64, low: f64, high: f64) -> f64 {
    debug_assert!(low <= high, "clip to [{low}, {high}]");
    let x = if x < low { low } else { x };
    if x > high { high } else { x }
}

// ---- cos ----------------------------------------------------------------------

/// Below this |x|, cos x rounds to 1.
const COS_TINY: f64 = f64::from_bits(0x3e40_0000_0000_0000); // 2^-27
/// Below this |x|, cos takes its near path, without the reduction by pi/2
/// (the mountain car's 3x is within 3.6 of 0).
const COS_NEAR: f64 = 4.0;
/// The bound on the near path's absolute error, used by Ziv's rounding test
/// (see [`cos_near`]).
const COS_NEAR_ERROR: f64 = f64::from_bits(0x3bd0_0000_0000_0000); // 2^-66
/// Up to this |x| the Cody-Waite reduction is exact (n < 2^20).
const COS_MEDIUM: f64 = 1_048_576.0; // 2^20
/// The bound on the fast path's relative error, used by Ziv's rounding test.
const COS_FAST_ERROR: f64 = f64::from_bits(0x3bf0_0000_0000_0000); // 2^-64
/// 2^27 + 1, Veltkamp's splitting constant.
const SPLITTER: f64 = 134_217_729.0;

/// cos x, correctly rounded on every argument checked, with the same bits on
/// every target.
///
/// The result is a fast evaluation where Ziv's rounding test shows that it
/// rounds as the exact value does, and a double-double one otherwise; no
/// proof covers every double, but all 1.3 × 10^6 sampled arguments and every
/// row of `tests/data/math-bits.csv` (hard cases next to multiples of pi/2
/// included) are correctly rounded: see the [module documentation](self).
/// `cos(NaN)` and `cos(±inf)` are NaN.
///
/// ```
/// use rec_lambda::math::cos;
/// assert_eq!(cos(0.0), 1.0);
/// assert_eq!(cos(std::f64::consts::PI), -1.0);
/// assert_eq!(cos(1e22), 0.523214785395139); // correctly rounded; 0.52321478539513894549…
/// assert!(cos(f64::INFINITY).is_nan());
/// ```
#[inline]
pub fn cos(x: f64) -> f64 {
    let ax = x.abs();
    // NaN is in no range: it skips the near path.
    if (COS_TINY..COS_NEAR).contains(&ax)
        && let Some(y) = cos_near(ax)
    {
        return y;
    }
    cos_reducing(ax)
}

/// cos x for 2^-27 <= x < 4, correctly rounded, or `None` where Ziv's
/// rounding test cannot tell: the sum `hi + lo` is within 2^-66 of the exact
/// value.
///
/// With `x = k/128 + t` ([`table_point`]), C = cos(k/128), S = sin(k/128)
/// from the table:
///   cos x = C - S t - C (1 - cos t) - S (sin t - t).
/// `S t` is exact (Dekker's product) and its sum with C too (Knuth's, which
/// holds when C is smaller than `S t`, next to pi/2). The error, in units of
/// 2^-70, with 1 - cos t < 2^-17 and `lo` below 2^-16.9:
/// * `1 - cos t`: three roundings in its polynomial, 3 (the truncation after
///   t^6, under 0.01);
/// * its product with C, 0.5, and the three sums after it in `lo`, 1 each;
/// * `S (sin t - t)`, `S`'s and C's low parts, and `sl t`: under 0.01.
///
/// That is 6.6; with the rounding of `lo ± 2^-66` in the test (under 1),
/// below 16, so the bound 2^-66 holds. The worst of 2 × 10^5 arguments in
/// [0, 3.6] is 2^-68.5 (mpmath); there the test fails, and the reducing path
/// decides, on about 1 in 1,000.
#[inline(always)]
fn cos_near(x: f64) -> Option<f64> {
    debug_assert!((COS_TINY..COS_NEAR).contains(&x), "cos_near({x:e})");
    let (k, t) = table_point(x);
    let [ch, cl, sh, sl] = SINCOS[k].map(f64::from_bits);
    let (pc, ps) = taylor_tails(t);
    let (p, pe) = two_prod(sh, t);
    let (hi, e) = two_sum(ch, -p);
    let lo = e + (cl - pe - sl * t - ch * pc - sh * ps);
    // Ziv's test, with an absolute bound: if both ends of the error interval
    // round alike, so does the exact value.
    let up = hi + (lo + COS_NEAR_ERROR);
    (up == hi + (lo - COS_NEAR_ERROR)).then_some(up)
}

/// The table point nearest to `x`, 0 <= x < 4: `x = k/128 + t` with
/// k = round(128 x) and |t| <= 1/256, `t` exact (x and k/128 are within a
/// factor of 2 of each other, or k = 0). A tie goes to the even k: |t| =
/// 1/256 either way.
#[inline(always)]
fn table_point(x: f64) -> (usize, f64) {
    // k is in the low bits of the sum (as in `exp`), without a
    // float-to-integer conversion and its saturation; k <= 512, the table's
    // last entry.
    let shifted = x * 128.0 + EXP_SHIFT;
    let k = ((shifted.to_bits() & 0x3ff) as usize).min(SINCOS.len() - 1);
    (k, x - (shifted - EXP_SHIFT) * (1.0 / 128.0))
}

/// `1 - cos t` and `sin t - t` for |t| <= 1/256 (a little more after a
/// rounding), to a relative 2^-50 or better: Taylor polynomials to t^6 and t^7.
#[inline(always)]
fn taylor_tails(t: f64) -> (f64, f64) {
    let t2 = t * t;
    let pc = t2 * (0.5 + t2 * (-1.0 / 24.0 + t2 * (1.0 / 720.0)));
    let ps = t * t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (-1.0 / 5040.0)));
    (pc, ps)
}

/// cos x for x = |x| outside the near path (and where its rounding test
/// failed): reduced by pi/2 first.
#[cold]
#[inline(never)]
fn cos_reducing(ax: f64) -> f64 {
    let (n, rh, rl) = if ax <= PIO4 {
        if ax < COS_TINY {
            return 1.0;
        }
        (0, ax, 0.0)
    } else if ax < COS_MEDIUM {
        reduce_medium(ax)
    } else if ax.is_finite() {
        reduce_large(ax)
    } else {
        return f64::NAN; // for NaN and ±inf
    };
    cos_reduced(n, rh, rl)
}

/// `s + e = a + b` exactly, `s = fl(a + b)`, for |a| >= |b| or a = 0 (Dekker).
#[inline(always)]
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// `s + e = a + b` exactly, `s = fl(a + b)` (Knuth).
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a = hi + lo` with 26 bits in `hi` and 26 in `lo` (Veltkamp), |a| < 2^995.
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    let c = SPLITTER * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `p + e = a * b` exactly, `p = fl(a * b)`, without FMA (Dekker).
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// `x - n pi/2` for pi/4 < x < 2^20, as `(n mod 4, hi, lo)`, with an absolute
/// error of a few 2^-132 (the fourth piece of pi/2 and its product's rounding).
#[inline(always)]
fn reduce_medium(x: f64) -> (u32, f64, f64) {
    let fnn = (x * INV_PIO2 + EXP_SHIFT) - EXP_SHIFT; // round(x 2/pi), < 2^20
    let a = x - fnn * PIO2_1; // exact: fnn * PIO2_1 is, and so is the difference
    let b = fnn * PIO2_2; // exact
    let c = fnn * PIO2_3; // exact
    let d = fnn * PIO2_4;
    let (s1, e1) = two_sum(a, -b);
    let (s2, e2) = two_sum(s1, -c);
    let (hi, lo) = fast_two_sum(s2, (e1 + e2) - d);
    ((fnn as u32) & 3, hi, lo)
}

/// `x - n pi/2` for finite x >= 2^20, as `(n mod 4, hi, lo)` (Payne-Hanek):
/// `x 2/pi mod 4` from 256 bits of 2/pi, in 320-bit integer arithmetic.
#[cold]
#[inline(never)]
fn reduce_large(x: f64) -> (u32, f64, f64) {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32 - 1075; // x = m 2^e, e in -32..=971
    let m = (bits & ((1 << 52) - 1)) | (1 << 52);
    // The bits of 2/pi before bit s+1 contribute multiples of 4 to x 2/pi
    // (or nothing, for s = 0): take the 256 after them, W.
    let s = (e - 2).max(0) as u32;
    let (word, shift) = ((s / 64) as usize, s % 64);
    let mut w = [0u64; 4]; // W, least significant word first
    for (j, wj) in w.iter_mut().enumerate() {
        let i = word + 3 - j;
        let next = TWO_OVER_PI.get(i + 1).copied().unwrap_or(0);
        *wj = if shift == 0 { TWO_OVER_PI[i] } else { (TWO_OVER_PI[i] << shift) | (next >> (64 - shift)) };
    }
    // P = m W; x 2/pi = P 2^-point (mod 4), up to an error below 2^-197.
    let mut p = [0u64; 5];
    let mut carry = 0u128;
    for j in 0..4 {
        let prod = u128::from(m) * u128::from(w[j]) + carry;
        p[j] = prod as u64;
        carry = prod >> 64;
    }
    p[4] = carry as u64;
    let point = (256 + s as i32 - e) as u32; // 254..=288
    let mut n = (bits_at(&p, point) & 3) as u32;
    if bits_at(&p, point - 128) >> 127 == 1 {
        // Fraction >= 1/2: round n up, and take 1 - fraction (negating P
        // negates the fraction modulo 1).
        n = n.wrapping_add(1);
        let mut borrow = true;
        for limb in p.iter_mut() {
            *limb = !*limb;
            if borrow {
                (*limb, borrow) = limb.overflowing_add(1);
            }
        }
        // The reduced argument is -(1 - fraction) pi/2.
        let (hi, lo) = fraction_times_pio2(&p, point);
        return (n & 3, -hi, -lo);
    }
    let (hi, lo) = fraction_times_pio2(&p, point);
    (n & 3, hi, lo)
}

/// The fraction below bit `point` of `p` (at most 1/2) times pi/2, as a
/// double-double.
fn fraction_times_pio2(p: &[u64; 5], point: u32) -> (f64, f64) {
    let top = bits_at(p, point - 128);
    if top == 0 {
        return (0.0, 0.0); // no double is that close to a multiple of pi/2
    }
    let lz = top.leading_zeros().min(point - 128);
    let f = bits_at(p, point - 128 - lz); // leading bit set (for lz < point - 128)
    // f 2^-(128 + lz): 53 + 53 bits of it, exactly as two doubles.
    let hi = (f >> 75) as f64 * pow2(75 - 128 - lz as i32);
    let lo = ((f >> 22) & ((1 << 53) - 1)) as f64 * pow2(22 - 128 - lz as i32);
    let (ph, pl) = two_prod(hi, PIO2_HI);
    fast_two_sum(ph, pl + (hi * PIO2_LO + lo * PIO2_HI))
}

/// Bits `lo .. lo + 128` of the 320-bit number `p` (least significant word first).
fn bits_at(p: &[u64; 5], lo: u32) -> u128 {
    let word = (lo / 64) as usize;
    let shift = lo % 64;
    let limb = |i: usize| u128::from(p.get(i).copied().unwrap_or(0));
    let low = limb(word) | (limb(word + 1) << 64);
    if shift == 0 { low } else { (low >> shift) | (limb(word + 2) << (128 - shift)) }
}

/// 2^e for -1022 <= e <= 1023.
fn pow2(e: i32) -> f64 {
    f64::from_bits(((1023 + e) as u64) << 52)
}

/// cos x from its reduction `x = n pi/2 + r`, `r = rh + rl`, |r| <= pi/4 (+2^-50).
#[inline(always)]
fn cos_reduced(n: u32, rh: f64, rl: f64) -> f64 {
    // cos x = cos r, -sin r, -cos r, sin r for n = 0, 1, 2, 3 (mod 4); work with
    // |r| and set the sign at the end.
    let odd = n & 1 == 1;
    let r_negative = rh < 0.0;
    let negate = (n == 1 || n == 2) != (odd && r_negative);
    let (rh, rl) = if r_negative { (-rh, -rl) } else { (rh, rl) };
    // r = k/128 + th + rl, k <= 101.
    let (k, th) = table_point(rh);
    let [ch, cl, sh, sl] = SINCOS[k].map(f64::from_bits);
    let (pc, ps) = taylor_tails(th);
    // With C = cos(k/128), S = sin(k/128), t = th + rl:
    //   cos(k/128 + t) = C - S t - C (1 - cos t) - S (sin t - t),
    //   sin(k/128 + t) = S + C t - S (1 - cos t) + C (sin t - t),
    // the leading products exact, rl only to first order.
    let (hi, lo) = if odd {
        let (p, pe) = two_prod(ch, th);
        let (hi, e) = fast_two_sum(sh, p);
        (hi, e + (sl + pe + cl * th + ch * rl - sh * (pc + th * rl) + ch * ps))
    } else {
        let (p, pe) = two_prod(sh, th);
        let (hi, e) = fast_two_sum(ch, -p);
        (hi, e + (cl - pe - sl * th - sh * rl - ch * (pc + th * rl) - sh * ps))
    };
    // Ziv's test: if both ends of the error interval round alike, so does the
    // exact value.
    let err = COS_FAST_ERROR * hi;
    let up = hi + (lo + err);
    let y = if up == hi + (lo - err) { up } else { cos_accurate(odd, k, th, rl) };
    if negate { -y } else { y }
}

/// cos(k/128 + th + rl) (even) or sin(k/128 + th + rl) (odd), in double-double
/// arithmetic (its own relative error about 2^-100, to which the reduction's
/// adds), rounded to a double.
#[cold]
#[inline(never)]
fn cos_accurate(odd: bool, k: usize, th: f64, rl: f64) -> f64 {
    let [ch, cl, sh, sl] = SINCOS[k].map(f64::from_bits);
    let t = fast_two_sum(th, rl);
    let t2 = dd_mul(t, t);
    let horner = |coefficients: &[[u64; 2]; 7]| {
        let mut acc = (f64::from_bits(coefficients[6][0]), f64::from_bits(coefficients[6][1]));
        for c in coefficients[..6].iter().rev() {
            acc = dd_add(dd_mul(acc, t2), (f64::from_bits(c[0]), f64::from_bits(c[1])));
        }
        acc
    };
    let cos_t = horner(&COS_TAYLOR);
    let sin_t = dd_mul(horner(&SIN_TAYLOR), t);
    let (c, s) = ((ch, cl), (sh, sl));
    let (hi, lo) = if odd {
        dd_add(dd_mul(s, cos_t), dd_mul(c, sin_t))
    } else {
        let (nh, nl) = dd_mul(s, sin_t);
        dd_add(dd_mul(c, cos_t), (-nh, -nl))
    };
    hi + lo
}

/// Double-double product, relative error below 2^-104.
fn dd_mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p, e) = two_prod(a.0, b.0);
    fast_two_sum(p, e + (a.0 * b.1 + a.1 * b.0))
}

/// Double-double sum (no cancellation in its uses here).
fn dd_add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (s, e) = two_sum(a.0, b.0);
    fast_two_sum(s, e + (a.1 + b.1))
}

// BEGIN GENERATED TABLES (python3 scripts/math-table.py tables)
/// 2^(k/128) = H_k (1 + T_k): `EXP_TAB[2k]` = bits of T_k, `EXP_TAB[2k+1]` =
/// bits of H_k minus k << 45 (ARM optimized-routines' `__exp_data.tab` layout).
static EXP_TAB: [u64; 256] = [
    0x0000000000000000,
    0x3ff0000000000000,
    0x3c9b3b4f1a88bf6e,
    0x3feff63da9fb3335,
    0xbc7160139cd8dc5d,
    0x3fefec9a3e778061,
    0xbc905e7a108766d1,
    0x3fefe315e86e7f85,
    0x3c8cd2523567f613,
    0x3fefd9b0d3158574,
    0xbc8bce8023f98efa,
    0x3fefd06b29ddf6de,
    0x3c60f74e61e6c861,
    0x3fefc74518759bc8,
    0x3c90a3e45b33d399,
    0x3fefbe3ecac6f383,
    0x3c979aa65d837b6d,
    0x3fefb5586cf9890f,
    0x3c8eb51a92fdeffc,
    0x3fefac922b7247f7,
    0x3c3ebe3d702f9cd1,
    0x3fefa3ec32d3d1a2,
    0xbc6a033489906e0b,
    0x3fef9b66affed31b,
    0xbc9556522a2fbd0e,
    0x3fef9301d0125b51,
    0xbc5080ef8c4eea55,
    0x3fef8abdc06c31cc,
    0xbc91c923b9d5f416,
    0x3fef829aaea92de0,
    0x3c80d3e3e95c55af,
    0x3fef7a98c8a58e51,
    0xbc801b15eaa59348,
    0x3fef72b83c7d517b,
    0xbc8f1ff055de323d,
    0x3fef6af9388c8dea,
    0x3c8b898c3f1353bf,
    0x3fef635beb6fcb75,
    0xbc96d99c7611eb26,
    0x3fef5be084045cd4,
    0x3c9aecf73e3a2f60,
    0x3fef54873168b9aa,
    0xbc8fe782cb86389d,
    0x3fef4d5022fcd91d,
    0x3c8a6f4144a6c38d,
    0x3fef463b88628cd6,
    0x3c807a05b0e4047d,
    0x3fef3f49917ddc96,
    0x3c968efde3a8a894,
    0x3fef387a6e756238,
    0x3c875e18f274487d,
    0x3fef31ce4fb2a63f,
    0x3c80472b981fe7f2,
    0x3fef2b4565e27cdd,
    0xbc96b87b3f71085e,
    0x3fef24dfe1f56381,
    0x3c82f7e16d09ab31,
    0x3fef1e9df51fdee1,
    0xbc3d219b1a6fbffa,
    0x3fef187fd0dad990,
    0x3c8b3782720c0ab4,
    0x3fef1285a6e4030b,
    0x3c6e149289cecb8f,
    0x3fef0cafa93e2f56,
    0x3c834d754db0abb6,
    0x3fef06fe0a31b715,
    0x3c864201e2ac744c,
    0x3fef0170fc4cd831,
    0x3c8fdd395dd3f84a,
    0x3feefc08b26416ff,
    0xbc86a3803b8e5b04,
    0x3feef6c55f929ff1,
    0xbc924aedcc4b5068,
    0x3feef1a7373aa9cb,
    0xbc9907f81b512d8e,
    0x3feeecae6d05d866,
    0xbc71d1e83e9436d2,
    0x3feee7db34e59ff7,
    0xbc991919b3ce1b15,
    0x3feee32dc313a8e5,
    0x3c859f48a72a4c6d,
    0x3feedea64c123422,
    0xbc9312607a28698a,
    0x3feeda4504ac801c,
    0xbc58a78f4817895b,
    0x3feed60a21f72e2a,
    0xbc7c2c9b67499a1b,
    0x3feed1f5d950a897,
    0x3c4363ed60c2ac11,
    0x3feece086061892d,
    0x3c9666093b0664ef,
    0x3feeca41ed1d0057,
    0x3c6ecce1daa10379,
    0x3feec6a2b5c13cd0,
    0x3c93ff8e3f0f1230,
    0x3feec32af0d7d3de,
    0x3c7690cebb7aafb0,
    0x3feebfdad5362a27,
    0x3c931dbdeb54e077,
    0x3feebcb299fddd0d,
    0xbc8f94340071a38e,
    0x3feeb9b2769d2ca7,
    0xbc87deccdc93a349,
    0x3feeb6daa2cf6642,
    0xbc78dec6bd0f385f,
    0x3feeb42b569d4f82,
    0xbc861246ec7b5cf6,
    0x3feeb1a4ca5d920f,
    0x3c93350518fdd78e,
    0x3feeaf4736b527da,
    0x3c7b98b72f8a9b05,
    0x3feead12d497c7fd,
    0x3c9063e1e21c5409,
    0x3feeab07dd485429,
    0x3c34c7855019c6ea,
    0x3feea9268a5946b7,
    0x3c9432e62b64c035,
    0x3feea76f15ad2148,
    0xbc8ce44a6199769f,
    0x3feea5e1b976dc09,
    0xbc8c33c53bef4da8,
    0x3feea47eb03a5585,
    0xbc845378892be9ae,
    0x3feea34634ccc320,
    0xbc93cedd78565858,
    0x3feea23882552225,
    0x3c5710aa807e1964,
    0x3feea155d44ca973,
    0xbc93b3efbf5e2228,
    0x3feea09e667f3bcd,
    0xbc6a12ad8734b982,
    0x3feea012750bdabf,
    0xbc6367efb86da9ee,
    0x3fee9fb23c651a2f,
    0xbc80dc3d54e08851,
    0x3fee9f7df9519484,
    0xbc781f647e5a3ecf,
    0x3fee9f75e8ec5f74,
    0xbc86ee4ac08b7db0,
    0x3fee9f9a48a58174,
    0xbc8619321e55e68a,
    0x3fee9feb564267c9,
    0x3c909ccb5e09d4d3,
    0x3feea0694fde5d3f,
    0xbc7b32dcb94da51d,
    0x3feea11473eb0187,
    0x3c94ecfd5467c06b,
    0x3feea1ed0130c132,
    0x3c65ebe1abd66c55,
    0x3feea2f336cf4e62,
    0xbc88a1c52fb3cf42,
    0x3feea427543e1a12,
    0xbc9369b6f13b3734,
    0x3feea589994cce13,
    0xbc805e843a19ff1e,
    0x3feea71a4623c7ad,
    0xbc94d450d872576e,
    0x3feea8d99b4492ed,
    0x3c90ad675b0e8a00,
    0x3feeaac7d98a6699,
    0x3c8db72fc1f0eab4,
    0x3feeace5422aa0db,
    0xbc65b6609cc5e7ff,
    0x3feeaf3216b5448c,
    0x3c7bf68359f35f44,
    0x3feeb1ae99157736,
    0xbc93091fa71e3d83,
    0x3feeb45b0b91ffc6,
    0xbc5da9b88b6c1e29,
    0x3feeb737b0cdc5e5,
    0xbc6c23f97c90b959,
    0x3feeba44cbc8520f,
    0xbc92434322f4f9aa,
    0x3feebd829fde4e50,
    0xbc85ca6cd7668e4b,
    0x3feec0f170ca07ba,
    0x3c71affc2b91ce27,
    0x3feec49182a3f090,
    0x3c6dd235e10a73bb,
    0x3feec86319e32323,
    0xbc87c50422622263,
    0x3feecc667b5de565,
    0x3c8b1c86e3e231d5,
    0x3feed09bec4a2d33,
    0xbc91bbd1d3bcbb15,
    0x3feed503b23e255d,
    0x3c90cc319cee31d2,
    0x3feed99e1330b358,
    0x3c8469846e735ab3,
    0x3feede6b5579fdbf,
    0xbc82dfcd978e9db4,
    0x3feee36bbfd3f37a,
    0x3c8c1a7792cb3387,
    0x3feee89f995ad3ad,
    0xbc907b8f4ad1d9fa,
    0x3feeee07298db666,
    0xbc55c3d956dcaeba,
    0x3feef3a2b84f15fb,
    0xbc90a40e3da6f640,
    0x3feef9728de5593a,
    0xbc68d6f438ad9334,
    0x3feeff76f2fb5e47,
    0xbc91eee26b588a35,
    0x3fef05b030a1064a,
    0x3c74ffd70a5fddcd,
    0x3fef0c1e904bc1d2,
    0xbc91bdfbfa9298ac,
    0x3fef12c25bd71e09,
    0x3c736eae30af0cb3,
    0x3fef199bdd85529c,
    0x3c8ee3325c9ffd94,
    0x3fef20ab5fffd07a,
    0x3c84e08fd10959ac,
    0x3fef27f12e57d14b,
    0x3c63cdaf384e1a67,
    0x3fef2f6d9406e7b5,
    0x3c676b2c6c921968,
    0x3fef3720dcef9069,
    0xbc808a1883ccb5d2,
    0x3fef3f0b555dc3fa,
    0xbc8fad5d3ffffa6f,
    0x3fef472d4a07897c,
    0xbc900dae3875a949,
    0x3fef4f87080d89f2,
    0x3c74a385a63d07a7,
    0x3fef5818dcfba487,
    0xbc82919e2040220f,
    0x3fef60e316c98398,
    0x3c8e5a50d5c192ac,
    0x3fef69e603db3285,
    0x3c843a59ac016b4b,
    0x3fef7321f301b460,
    0xbc82d52107b43e1f,
    0x3fef7c97337b9b5f,
    0xbc892ab93b470dc9,
    0x3fef864614f5a129,
    0x3c74b604603a88d3,
    0x3fef902ee78b3ff6,
    0x3c83c5ec519d7271,
    0x3fef9a51fbc74c83,
    0xbc8ff7128fd391f0,
    0x3fefa4afa2a490da,
    0xbc8dae98e223747d,
    0x3fefaf482d8e67f1,
    0x3c8ec3bc41aa2008,
    0x3fefba1bee615a27,
    0x3c842b94c3a9eb32,
    0x3fefc52b376bba97,
    0x3c8a64a931d185ee,
    0x3fefd0765b6e4540,
    0xbc8e37bae43be3ed,
    0x3fefdbfdad9cbe14,
    0x3c77893b4d91cd9d,
    0x3fefe7c1819e90d8,
    0x3c5305c14160cc89,
    0x3feff3c22b8f71f1,
];

/// cos(k/128) and sin(k/128), k = 0..=512, as double-doubles:
/// `[cos hi, cos lo, sin hi, sin lo]` (bits).
static SINCOS: [[u64; 4]; 513] = [
    [0x3ff0000000000000, 0x0000000000000000, 0x0000000000000000, 0x0000000000000000],
    [0x3fefffc000155552, 0x3c8f4a01a0196dae, 0x3f7fffeaaaaeeeef, 0xbc1e45e2ec67b77c],
    [0x3fefff000155549f, 0x3c828a28a03a5ef3, 0x3f8fffaaaaeeeed5, 0xbc02ab639a9f0776],
    [0x3feffdc006bff7e6, 0x3c8ae6dae86977bd, 0x3f97ff7001033255, 0x3bfefe2b51527336],
    [0x3feffc00155527d3, 0xbc83b54492d89b5b, 0x3f9ffeaaaeeee86f, 0xbc3cd406fb224ae2],
    [0x3feff9c03414a7ba, 0x3c6991f4be6c59bf, 0x3fa3feb2b12d45d5, 0x3c34ec54203d1c11],
    [0x3feff7006bfdf99f, 0xbc78b3b560648d5f, 0x3fa7fdc01032fba9, 0xbc4599bdf46e997a],
    [0x3feff3c0c8103a31, 0x3c74856dbddc0e66, 0x3fabfc6d78586dac, 0x3c18e4fd03dbf236],
    [0x3feff0015549f4d3, 0x3c8328387b99426f, 0x3faffaaaeeed4edb, 0xbc42d16d32684b69],
    [0x3fefebc222a8ef9f, 0x3c57934934f54c77, 0x3fb1fc343d808bef, 0xbc5f3d32e6f3be4f],
    [0x3fefe7034129ef6f, 0xbc6cbf4337c96f97, 0x3fb3facb12d1755b, 0xbc5921915299468b],
    [0x3fefe1c4c3c873eb, 0xbc35a9c9057c4a02, 0x3fb5f911fd10b737, 0xbc50184f02be9102],
    [0x3fefdc06bf7e6b9b, 0x3c831902b535f8db, 0x3fb7f701032550e4, 0x3c3afc2d1800501a],
    [0x3fefd5c94b43e000, 0xbc62e768cb4f92f9, 0x3fb9f4902d55d1f9, 0x3c52696d7eac1dc1],
    [0x3fefcf0c800e99b1, 0x3c6ea3d786d186ac, 0x3fbbf1b78568391d, 0x3c5e91841dea4cc8],
    [0x3fefc7d078d1bc88, 0x3c8075d2447db685, 0x3fbdee6f16c1cce6, 0xbc450f8e2fb71673],
    [0x3fefc015527d5bd3, 0x3c8b68f35094efb8, 0x3fbfeaaeee86ee36, 0xbc4afcb2bcc6f03b],
    [0x3fefb7db2bfe0695, 0x3c821dadf4f65ab1, 0x3fc0f3378ddd71d1, 0x3c6d8468724f0f9e],
    [0x3fefaf22263c4bd3, 0xbc552ace133a2769, 0x3fc1f0d3d7afceaf, 0xbc66ef95099769a5],
    [0x3fefa5ea641c36f2, 0x3c404da6ed17cc7c, 0x3fc2ee285e4ab88f, 0xbc6e4d0f05dee058],
    [0x3fef9c340a7cc428, 0x3c8c5b6b063b7462, 0x3fc3eb312c5d66cb, 0x3c647d666b66cb91],
    [0x3fef91ff40374d01, 0xbc67d03f4d3a9e4c, 0x3fc4e7ea4dc5f27b, 0x3c5949db2ac072fc],
    [0x3fef874c2e1eecf6, 0xbc8c6514e1332b16, 0x3fc5e44fcfa126f3, 0xbc66f443063f89b6],
    [0x3fef7c1afeffde24, 0xbc78f55bc47540b1, 0x3fc6e05dc05a4d4c, 0xbbd32c5c8b81c919],
    [0x3fef706bdf9ece1c, 0xbc8698c80c36dcb4, 0x3fc7dc102fbaf2b5, 0x3c45ab50e23c97c3],
    [0x3fef643efeb82acd, 0x3c76b00ac1fe28ac, 0x3fc8d7632efaa944, 0xbc620fa262cbb953],
    [0x3fef57948cff6797, 0x3c6e3a0d3e03b1d4, 0x3fc9d252d0cec312, 0x3c59c43d80b1137d],
    [0x3fef4a6cbd1e3a79, 0x3c813df0edaebb57, 0x3fcaccdb297a0765, 0xbc59883b57d6cdea],
    [0x3fef3cc7c3b3d16e, 0xbc621a3ad28a3494, 0x3fcbc6f84edc6199, 0x3c69c1a56a7b0cab],
    [0x3fef2ea5d753ffed, 0x3c8cc4215f56d583, 0x3fccc0a6588289a3, 0xbc6868d09bc87c6b],
    [0x3fef20073086649f, 0x3c7b940416c1984b, 0x3fcdb9e15fb5a5d0, 0xbc632e20d6cc6fc2],
    [0x3fef10ec09c5873b, 0x3c8d9072762c1283, 0x3fceb2a57f8ae5a3, 0xbc60be06af572ceb],
    [0x3fef01549f7deea1, 0x3c8d3c1e99e5cafd, 0x3fcfaaeed4f31577, 0xbc615d88508e32b8],
    [0x3feef141300d2f26, 0xbc82aa1b08ded372, 0x3fd0515cbf65155c, 0xbc79b8c29dfd8ec7],
    [0x3feee0b1fbc0f11c, 0xbc4bfd2380bbc3b1, 0x3fd0cd00cef36436, 0xbc79fb0a0c93e2b4],
    [0x3feecfa744d5efa1, 0xbc556d0a4af541d0, 0x3fd14861aa94ddeb, 0xbc6be881b5b615a4],
    [0x3feebe214f76efa8, 0xbc802f9f12ba543e, 0x3fd1c37d64c6b876, 0x3c746076fe0dcff4],
    [0x3feeac2061bbaf4f, 0x3c62c1d53e94658d, 0x3fd23e52111aaf36, 0xbc74f080334eff18],
    [0x3fee99a4c3a7cd83, 0xbc82264b1bc53ce8, 0x3fd2b8ddc43eb49f, 0x3c61553899f2d807],
    [0x3fee86aebf29a9ed, 0x3c89397afdbb58a7, 0x3fd3331e94049f87, 0x3c7e0cb6b40c302c],
    [0x3fee733ea0193d40, 0xbc86428b3546ce13, 0x3fd3ad129769d3d8, 0x3c003d550487839a],
    [0x3fee5f54b436e9d0, 0x3c87eb0fd02fc8bc, 0x3fd426b7e69ee697, 0xbc7f09c75705c59f],
    [0x3fee4af14b2a449c, 0xbc868ca02e8a6833, 0x3fd4a00c9b0f3d20, 0x3c7823ba6bb08ead],
    [0x3fee3614b680d6a5, 0xbc727793aa015237, 0x3fd5190ecf68a77a, 0x3c7b357155eef0f3],
    [0x3fee20bf49acd6c1, 0xbc5660aec7ef636b, 0x3fd591bc9fa2f597, 0x3c67c74bac3fe0cb],
    [0x3fee0af15a03dbce, 0x3c5fe8e702771ae6, 0x3fd60a1429078775, 0x3c5b1fd80ba89133],
    [0x3fedf4ab3ebd875e, 0xbc8e2d8a7e6736c4, 0x3fd682138a38d7f7, 0xbc7d889202444aad],
    [0x3feddded50f228d6, 0xbc6e80c8d42ba2bf, 0x3fd6f9b8e33a0255, 0x3c742bc14ee9da0d],
    [0x3fedc6b7eb995912, 0x3c54b364776dcd35, 0x3fd7710255764214, 0xbc66ead7314bb6ce],
    [0x3fedaf0b6b888e83, 0x3c8a249e2b5e5cea, 0x3fd7e7ee03c86d4e, 0xbc7b63bcdabf5af2],
    [0x3fed96e82f71a9dc, 0x3c8ff61bd5d2039d, 0x3fd85e7a12826949, 0x3c78a40e9b5face0],
    [0x3fed7e4e97e17b4a, 0xbc63b770352bed94, 0x3fd8d4a4a774992f, 0x3c744a02ea766326],
    [0x3fed653f073e4040, 0xbc876236434bec37, 0x3fd94a6be9f546c5, 0xbc769ce13e683f58],
    [0x3fed4bb9e1c619e0, 0x3c8f34bb77858f61, 0x3fd9bfce02e80510, 0x3c709e39a320b0a4],
    [0x3fed31bf8d8d7c06, 0x3c7e60dd3089cbdd, 0x3fda34c91cc50cca, 0xbc5a310e3b50cecd],
    [0x3fed1750727d94f0, 0x3c80d52b1ec1a48e, 0x3fdaa95b63a09277, 0xbc66293eb13c0381],
    [0x3fecfc6cfa52ad9f, 0x3c88b5b5508f2a0d, 0x3fdb1d8305321617, 0xbc7ae242cb99f519],
    [0x3fece115909a82e5, 0x3c81f139bb31109a, 0x3fdb913e30dbac43, 0xbc7e38ad2f6c3ff1],
    [0x3fecc54aa2b2972e, 0x3c64ee162ba83a98, 0x3fdc048b17b140a3, 0x3c619fe6757e9fa7],
    [0x3feca90c9fc67d0b, 0xbc646a81485e3462, 0x3fdc7767ec7fd19e, 0xbc5eb14d1a3d5826],
    [0x3fec8c5bf8ce1a84, 0x3c7ab3d1a1590123, 0x3fdce9d2e3d4a51f, 0xbc62fc8a12dae298],
    [0x3fec6f39208be53b, 0xbc8741dbfbaadb42, 0x3fdd5bca34047661, 0x3c728a44a75fc29c],
    [0x3fec51a48b8b175e, 0xbc61bbb43b9aa880, 0x3fddcd4c15329c9a, 0x3c70d4c6e171fd9a],
    [0x3fec339eb01ddd81, 0xbc8caaf5ee82c5c0, 0x3fde3e56c1582a69, 0xbc50a4821099f88f],
    [0x3fec1528065b7d50, 0xbc8892111312e828, 0x3fdeaee8744b05f0, 0xbc5789b43c9b027d],
    [0x3febf641081e7536, 0x3c8b7bd71628a9a1, 0x3fdf1eff6bc4f97b, 0x3c717212f8a7525c],
    [0x3febd6ea310294f5, 0x3c731bbcc88c109d, 0x3fdf8e99e76abc97, 0x3c59d950af2d00a3],
    [0x3febb723fe630f32, 0x3c772bd2452d0a39, 0x3fdffdb628d2f57a, 0x3c6f4a992e905b6a],
    [0x3feb96eeef58840e, 0x3c545a3cc78fade0, 0x3fe0362939c69955, 0xbc82d8cd78397b01],
    [0x3feb764b84b704c2, 0xbc8f5848c21b389b, 0x3fe06d3686946e5b, 0x3c83f5ae4538ff1b],
    [0x3feb553a410c104e, 0x3c58ff7947027a15, 0x3fe0a4021e9e1001, 0xbc86f643a13914f6],
    [0x3feb33bba89c8948, 0x3c8ea6a51d1f6ca9, 0x3fe0da8b26b5672e, 0xbc8a58def0bee909],
    [0x3feb11d04162a4c6, 0x3c71dd561efbc0c2, 0x3fe110d0c4b69c3b, 0x3c8d918998809981],
    [0x3feaef78930bd275, 0xbc7f836279746f94, 0x3fe146d21f8b7f82, 0x3c7bf9535e2739a8],
    [0x3feaccb526f69de5, 0x3c88fb6a8dd6b6cc, 0x3fe17c8e5f2eedb0, 0x3c635e57102e2488],
    [0x3feaa98688308913, 0xbc0b83d607cd5072, 0x3fe1b204acb02fdd, 0xbc5f190c70cbb5fe],
    [0x3fea85ed4373e02d, 0x3c69be06385ec792, 0x3fe1e7343236574c, 0x3c722a3fa4f41d5a],
    [0x3fea61e9e72586af, 0x3c858330e2fd453f, 0x3fe21c1c1b0394cf, 0x3c5e5b324b23aa31],
    [0x3fea3d7d0352bdcf, 0xbc868dbaeca19669, 0x3fe250bb93788bbb, 0x3c7ea3d02457bcce],
    [0x3fea18a729aee445, 0x3c395e25736c0357, 0x3fe28511c917a067, 0xbc801df1d9a16b70],
    [0x3fe9f368ed912f85, 0xbc81d200c5791606, 0x3fe2b91dea88421e, 0xbc8fa371db216ab0],
    [0x3fe9cdc2e3f25e5c, 0x3c83f99112993f62, 0x3fe2ecdf279a3082, 0x3c8d3557e0e7e37e],
    [0x3fe9a7b5a36a6514, 0x3c8722cfcc9fa7a9, 0x3fe32054b148bc4f, 0x3c8f6b42095a135b],
    [0x3fe98141c42e1310, 0x3c8d1ff80488f08d, 0x3fe3537db9be0367, 0x3c6b327e7af040f0],
    [0x3fe95a67e00cb1fd, 0xbc80befda21f862d, 0x3fe386597456282b, 0xbc710fada93b07a8],
    [0x3fe93328926d9e92, 0xbc8bb77003600cda, 0x3fe3b8e715a2840a, 0xbc797653a7d2f07a],
    [0x3fe90b84784ddaf7, 0xbc70feb10ab93b87, 0x3fe3eb25d36cd53a, 0xbc5be570e1570fc0],
    [0x3fe8e37c303d9ad1, 0xbc6463a4b53d4bf8, 0x3fe41d14e4ba6790, 0x3c84608fd287ecf5],
    [0x3fe8bb105a5dc900, 0x3c8863e03e9474c1, 0x3fe44eb381cf386b, 0xbc83ed6c1e6a5505],
    [0x3fe89241985d871f, 0x3c8c48d9c413ed84, 0x3fe48000e431159f, 0xbc8b194a7463ed10],
    [0x3fe869108d77a6c6, 0x3c7338ffe2bfe9dd, 0x3fe4b0fc46aab761, 0x3c20da05738cc59c],
    [0x3fe83f7dde701ca0, 0xbc4152cf609bc6e8, 0x3fe4e1a4e54ed51b, 0xbc8a492f89b7c76a],
    [0x3fe8158a31916d5d, 0xbc6de8b90b8228de, 0x3fe511f9fd7b351c, 0xbc85c0e861c48831],
    [0x3fe7eb362eaa1488, 0x3c5a1d65a4a5959f, 0x3fe541facddbb724, 0x3c7232c28520d391],
    [0x3fe7c0827f09e54f, 0xbc6c73d6d72aee68, 0x3fe571a6966d59b3, 0x3c5c843b4d0fb197],
    [0x3fe7956fcd7f6543, 0xbc8ab276e9d45ae4, 0x3fe5a0fc98813a12, 0xbc8d82e2b7d4227b],
    [0x3fe769fec655211f, 0xbc6827d5cf8c68c5, 0x3fe5cffc16bf8f0d, 0x3c896cb370eb578a],
    [0x3fe73e30174efba1, 0xbc65d3ae3d94ad5f, 0x3fe5fea4552a9e57, 0x3c80b6cef7ee20b7],
    [0x3fe712046fa77678, 0x3c8425b0a5029c81, 0x3fe62cf49921ac79, 0xbc8edd9855b6241a],
    [0x3fe6e57c800cf55e, 0x3c860286dedbd0a6, 0x3fe65aec2963e755, 0x3c8126f96b71053c],
    [0x3fe6b898fa9efb5d, 0x3c715ac786ccf4b2, 0x3fe6888a4e134b2f, 0xbc86b7d37644d5e6],
    [0x3fe68b5a92eb6253, 0xbc89a91ad985f89c, 0x3fe6b5ce50b7821a, 0xbc65d5158f702e0f],
    [0x3fe65dc1fdeb8cba, 0xbc597c1b47337c77, 0x3fe6e2b77c40bde1, 0xbc70e729857fad53],
    [0x3fe62fcff20191c7, 0x3c6d9143895756ef, 0x3fe70f451d0a8c40, 0x3c697ede3885770d],
    [0x3fe6018526f563df, 0x3c846ca5e0e432d0, 0x3fe73b7680dea578, 0xbc72248306dc12a2],
    [0x3fe5d2e255f1f17a, 0x3c80314104c8892b, 0x3fe7674af6f7b524, 0x3c7e9d3f94ac84a8],
    [0x3fe5a3e839824077, 0x3c8428aa2759be62, 0x3fe792c1d0041d52, 0xbc8abf05eeb354eb],
    [0x3fe574978d8e83f2, 0x3c8f4714af282d23, 0x3fe7bdda5e28b3c2, 0x3c4ad1197ccd0392],
    [0x3fe544f10f592ca5, 0xbc8e7ae8e6c7a62f, 0x3fe7e893f5037959, 0x3c80eefbaa650c4c],
    [0x3fe514f57d7bf3da, 0x3c747a108073c259, 0x3fe812ede9ae4ba4, 0xbc87830adf402dda],
    [0x3fe4e4a597e4e10e, 0x3c7ccd992849f6c8, 0x3fe83ce792c1906e, 0xbc7f3899682b4a7d],
    [0x3fe4b4021fd34a33, 0xbc8ee903cecc18cb, 0x3fe866804856db62, 0x3c6407b4e7476623],
    [0x3fe4830bd7d4ceb3, 0x3c8df77ff20d5448, 0x3fe88fb7640b8da2, 0xbc849987c11efaa3],
    [0x3fe451c383c24d43, 0xbc854b060ea42ade, 0x3fe8b88c41036f4e, 0xbc6d1be754db84c3],
    [0x3fe42029e8bcd474, 0x3c8995705e2a2526, 0x3fe8e0fe3beb42f8, 0x3c8324c55de9ed0b],
    [0x3fe3ee3fcd2a8e3c, 0x3c8c99ab27a9e083, 0x3fe9090cb2fb52ef, 0xbc6ca9146d0ee90b],
    [0x3fe3bc05f8b3a656, 0x3c8dab7124aa8c6d, 0x3fe930b705f9f85a, 0xbc209ae60f413f40],
    [0x3fe3897d343f2ba6, 0x3c856f3b760fd493, 0x3fe957fc963e1c22, 0x3c6c0b2a452022bc],
    [0x3fe356a649efec9d, 0xbc3500caf33eb802, 0x3fe97edcc6b1b193, 0x3c893523ce2c8213],
    [0x3fe3238205214eae, 0x3c7d2e14ce85b602, 0x3fe9a556fbd42ab5, 0x3c6293888df1395a],
    [0x3fe2f011326420e4, 0x3c78e30efe9e96c2, 0x3fe9cb6a9bbce64b, 0xbc74f3e7a32f8d0c],
    [0x3fe2bc549f7b699d, 0x3c7accb96b8461ba, 0x3fe9f1170e1d9777, 0xbc8c20c7e8cbc686],
    [0x3fe2884d1b592f81, 0xbc8099bbe3a4f76b, 0x3fea165bbc44a6f1, 0xbc825d120e45579a],
    [0x3fe253fb761b3db8, 0x3c88279ca90e0f2a, 0x3fea3b38111f8dce, 0xbc610fef1d4aac33],
    [0x3fe21f608107e37a, 0xbc80a3f22ad63580, 0x3fea5fab793d29c8, 0x3c87482b1e8e6d85],
    [0x3fe1ea7d0e8aaeee, 0x3c853cf9f0da2529, 0x3fea83b562d00b03, 0x3c8ab8188d35cf69],
    [0x3fe1b551f2312386, 0x3c8a85cdf15867a6, 0x3feaa7553db0bb41, 0xbc7ddb562ca148f2],
    [0x3fe17fe000a76bc4, 0x3c5c41b20d1c6724, 0x3feaca8a7b5ffe7d, 0x3c8c246df8245942],
    [0x3fe14a280fb5068c, 0xbc8b71edcc9344bc, 0x3feaed548f090cee, 0x3c406374f484e288],
    [0x3fe1142af6397007, 0xbc85c867074a3aaa, 0x3feb0fb2ed83c651, 0x3c3e74899d302ab4],
    [0x3fe0dde98c28c628, 0xbc8b0e8e5bebb55b, 0x3feb31a50d56de8f, 0xbc84d46c15ba8ea7],
    [0x3fe0a764aa8868da, 0xbc7a031c4f221acf, 0x3feb532a66ba039d, 0x3c8b34807f7101ee],
    [0x3fe0709d2b6b95ee, 0xbc871cc4ee678c32, 0x3feb74427397fca2, 0x3c8da351af253ee4],
    [0x3fe03993e9f000cc, 0x3c8c46f37b5a69b2, 0x3feb94ecaf90c246, 0xbc5ddc6cac9b5615],
    [0x3fe00249c23a6603, 0xbc69b0cfbef87821, 0x3febb52897fb9032, 0x3c8953ad2e7b7f06],
    [0x3fdf957f22e6355f, 0xbc7e684d51f8c8dd, 0x3febd4f5abe8efb7, 0x3c70882439f62e39],
    [0x3fdf25ec6b852fc2, 0x3c7445cbca9a80a8, 0x3febf4536c24bb85, 0x3c897632053703f0],
    [0x3fdeb5dd1c9c03f2, 0xbc7207753e5ca7c1, 0x3fec13415b381c80, 0x3c85202b6ee5f0cb],
    [0x3fde4552f6675828, 0xbc7027885c508dc9, 0x3fec31befd6b7f98, 0xbc8767b85f1a5287],
    [0x3fddd44fbb0f2f2a, 0xbc776190894417b8, 0x3fec4fcbd8c884a5, 0x3c802819c2479980],
    [0x3fdd62d52e9fdfa9, 0x3c5f6eae4ae67d35, 0x3fec6d67751be646, 0x3c7d163b7b4fe389],
    [0x3fdcf0e517030415, 0x3c7df6b6d5f04989, 0x3fec8a915bf75aa7, 0x3c74813713bc3048],
    [0x3fdc7e813bf862f7, 0x3c7909f60366377f, 0x3feca74918b36d3d, 0xbc801b062b75945e],
    [0x3fdc0bab670ecff4, 0x3c7645729acd588a, 0x3fecc38e38715161, 0xbc12b5b7581d373f],
    [0x3fdb9865639d0596, 0xbc7931bd06786cb9, 0x3fecdf604a1cadce, 0xbc76b50757f2fa40],
    [0x3fdb24b0feba77f0, 0xbc71ade5cb863719, 0x3fecfabede6d60ee, 0xbc72ffc3a095d6f0],
    [0x3fdab09007382047, 0x3c614a41d3d11354, 0x3fed15a987e93dfc, 0x3c87d89c8d349c80],
    [0x3fda3c044d9941cf, 0xbc753ce634d601b8, 0x3fed301fdae5c2ed, 0x3c8d977b6405c5da],
    [0x3fd9c70fa40c279d, 0xbc56346cef9b5fa7, 0x3fed4a216d89c717, 0x3c8d4810b29c8736],
    [0x3fd951b3de62dbf5, 0x3c7e9496d9aff337, 0x3fed63add7cf2297, 0x3c53ce8111055821],
    [0x3fd8dbf2d20bd903, 0x3c70ce77f57be8cb, 0x3fed7cc4b3844e67, 0x3c83f6e971be3f02],
    [0x3fd865ce560ab321, 0xbc01e7ebcf783872, 0x3fed95659c4dfd27, 0x3c88b8af81ab5dab],
    [0x3fd7ef4842f0bccd, 0x3c783529407722f1, 0x3fedad902fa8ac87, 0x3c5ea5e370875907],
    [0x3fd7786272d5a468, 0x3c6e271c29b41be3, 0x3fedc5440cea2f54, 0x3c85f6a8d4193ecd],
    [0x3fd7011ec1500bd6, 0x3c721c45557ddc22, 0x3feddc80d5433024, 0xbc85a6ac4bf29104],
    [0x3fd6897f0b6e1a29, 0x3c5006c482bad1cb, 0x3fedf3462bc0ac8d, 0xbc8367f811f38239],
    [0x3fd611852fae0769, 0xbc671272938d7ae8, 0x3fee0993b54d68f6, 0xbc5f26cc0d6a7cec],
    [0x3fd599330df6a29e, 0x3c5e9889a89b5593, 0x3fee1f6918b35ce9, 0x3c72aa8769b854d8],
    [0x3fd5208a878fd239, 0x3c5c83eff91c5e12, 0x3fee34c5fe9d17eb, 0x3c2f2ef95683b7d1],
    [0x3fd4a78d7f1b0ef4, 0x3c7bdc37c97734c9, 0x3fee49aa11971ed0, 0x3c8cea8b9ba5d799],
    [0x3fd42e3dd88bd952, 0xbc6353a9f74bf255, 0x3fee5e14fe11418c, 0x3c6f26492c1c25a0],
    [0x3fd3b49d792029cf, 0xbc709a10dc59eb75, 0x3fee7206725fe96f, 0xbc83b6c955a5bfa6],
    [0x3fd33aae4758dbef, 0xbc6d058881847909, 0x3fee857e1ebd5fd5, 0xbc79d8e945823d2a],
    [0x3fd2c0722af2143b, 0xbc260c9fae68afb8, 0x3fee987bb54b0d3d, 0x3c8e5972f64ee59a],
    [0x3fd245eb0cdba154, 0xbc6c4555428fdfb4, 0x3feeaafeea12b0c4, 0x3c6d7af5fa4a5c74],
    [0x3fd1cb1ad7315834, 0x3c699b2407e27fac, 0x3feebd0773078ff9, 0x3c6832c493f96cdb],
    [0x3fd1500375336bc5, 0x3c69a39da062c982, 0x3feece9508079f14, 0x3c82b2c513ff0cf6],
    [0x3fd0d4a6d33ebfdf, 0x3c787ce8ac3ca544, 0x3feedfa762dca17d, 0xbc68f2576985043f],
    [0x3fd05906dec537da, 0x3c212c3f77448473, 0x3feef03e3f3d42a2, 0x3c40572b0573c404],
    [0x3fcfba4b0c8c018c, 0x3c2faab193d39767, 0x3fef00595ace2720, 0xbc8a9e1dbb927954],
    [0x3fcec209728baee8, 0xbc5c4601d778aa03, 0x3fef0ff87522f62c, 0xbc8fd676d1225f8c],
    [0x3fcdc94cd08e94c7, 0xbc6a442bdfda9409, 0x3fef1f1b4fbf5b47, 0xbc859a50daf183af],
    [0x3fccd0190985ef77, 0xbc511be2ffbeed45, 0x3fef2dc1ae18002e, 0xbc5be7521dc7c740],
    [0x3fcbd672023f8ed6, 0x3c650a8da416fbd9, 0x3fef3beb55937f07, 0x3c8066a751243567],
    [0x3fcadc5ba1564320, 0xbc36c8ed88c3e7a8, 0x3fef49980d8b4cc7, 0xbc7881ca7411b5f8],
    [0x3fc9e1d9cf224286, 0xbc41764ba2ecb2c6, 0x3fef56c79f4c9bc9, 0x3c1748799a828965],
    [0x3fc8e6f075a987d6, 0x3c1a57e7fd1918d8, 0x3fef6379d619369d, 0x3c86b296ac1928ab],
    [0x3fc7eba380902a67, 0xbc5688a9c5c87ee8, 0x3fef6fae7f2852ff, 0x3c5bff352db569cf],
    [0x3fc6eff6dd08af8d, 0xbc61bb80ce3b15c7, 0x3fef7b6569a75cf8, 0xbc714cbbb7799b36],
    [0x3fc5f3ee79c455d5, 0xbc385d57f4bc220f, 0x3fef869e66baba2a, 0x3c7682bd8ff6b69c],
    [0x3fc4f78e46e35a46, 0xbc482bbe6c49f2b0, 0x3fef9159497e853f, 0x3c766c77a4219a37],
    [0x3fc3fada35e537e3, 0x3c6b178d16f7aa74, 0x3fef9b95e7074176, 0x3c792a24bea52d3f],
    [0x3fc2fdd63998e1b6, 0x3c509edc7d2bed7d, 0x3fefa55416628652, 0x3c8c8aa2f23a4669],
    [0x3fc20086460cf795, 0xbc49981fcf48c206, 0x3fefae93b097a364, 0x3c8aea3fbd887df7],
    [0x3fc102ee507ff5f0, 0xbc677ec7eee89a9b, 0x3fefb75490a83c2c, 0x3c8d9fbeed39ae46],
    [0x3fc005124f5060db, 0xbc6a948f21154792, 0x3fefbf969390dc14, 0x3c3b4b638645dd7e],
    [0x3fbe0dec73d9d533, 0x3c4698b2d527d376, 0x3fefc7599849827b, 0x3c7feee53c5da7cf],
    [0x3fbc113c11892bd5, 0x3c3ce3b4b28148b9, 0x3fefce9d7fc626d9, 0xbc63813d774b4301],
    [0x3fba141b6a6da89d, 0x3c5dd0de04944ab6, 0x3fefd5622cf734ea, 0x3c8576f5c33de713],
    [0x3fb8169273074124, 0x3c5be361b0616c12, 0x3fefdba784ca00f1, 0x3c8faf30ad6c4264],
    [0x3fb618a921772ba3, 0xbc52e89936f086fa, 0x3fefe16d6e293400, 0xbc853fdcb5496323],
    [0x3fb41a676d600677, 0x3c4a25e5f3bf0f23, 0x3fefe6b3d1fd304b, 0xbc8986524e28cd62],
    [0x3fb21bd54fc5f9a7, 0x3c50fcb936b1ce7e, 0x3fefeb7a9b2c6d8b, 0xbc70c8f40129a886],
    [0x3fb01cfac2eed2d9, 0xbc5832dd93337c0d, 0x3fefefc1b69bcd62, 0xbc6baf71ed388c85],
    [0x3fac3bbf8484388a, 0xbc452bb3d8120de5, 0x3feff389132ee7c6, 0x3c8400f472356ae9],
    [0x3fa83d1894525e4c, 0xbc4ce039a47ee16f, 0x3feff6d0a1c84f76, 0xbc8dfc688907e8c7],
    [0x3fa43e10afde8436, 0xbc3fc499d21a9320, 0x3feff9985549ce69, 0x3c857aa6cfbfc93d],
    [0x3fa03eb7d342e80e, 0xbc30408deb737640, 0x3feffbe022949a51, 0xbc84d777f5797695],
    [0x3f987e3bf7bb4f99, 0x3c24aa5c3ca7c944, 0x3feffda80089810b, 0xbc7e60e93f33d826],
    [0x3f907ea650219875, 0xbc10744179624824, 0x3feffeefe8090d24, 0xbc776f61ed9ac801],
    [0x3f80fd9d5c093df5, 0xbbf50076d7383a18, 0x3fefffb7d3f3a253, 0xbc72d4934e6c1f3d],
    [0x3f3fb5442e104a91, 0x3bc879e86615772d, 0x3fefffffc12991f8, 0x3c69e2c755f587f3],
    [0xbf7e049a1f9ed9ac, 0x3c03baca337c3df0, 0x3fefffc7ae8b279c, 0xbc81fa8b32bcbba5],
    [0xbf8f020837ef1fd1, 0xbc2b844330843145, 0x3fefff0f9cf8ad6d, 0xbc894499c0ea1419],
    [0xbf9780a3ac0ba58b, 0x3c0d5e43e408abb2, 0x3feffdd78f5268bf, 0x3c7f41fc70ae37dd],
    [0xbf9f7fe539b0612a, 0x3c004559a1d20271, 0x3feffc1f8a788e8d, 0xbc871b49f44a9977],
    [0xbfa3bf5463f51aef, 0xbc268c52354db1f8, 0x3feff9e7954b2ff2, 0xbc8f7be6f7dd590c],
    [0xbfa7be672ddac9e2, 0x3c3c027dfb874729, 0x3feff72fb8aa1eae, 0x3c5bcde49aa90ec3],
    [0xbfabbd1afe4369ef, 0x3c450fbc01ce6562, 0x3feff3f7ff74c9a7, 0xbc810dae3aca52fe],
    [0xbfafbb5fda650d0d, 0x3c11de67d56531c9, 0x3feff040768a1167, 0xbc8af800251db492],
    [0xbfb1dc92e498cade, 0x3c2d73fca65fcbf7, 0x3fefec092cc814a4, 0xbc7efcb3d6b8a0c5],
    [0xbfb3db2e69cb4d93, 0x3c35e473f5c35b93, 0x3fefe752330bf4c7, 0x3c7622c9b15594e8],
    [0xbfb5d97a825ea2aa, 0xbc572c8c2a1b0d92, 0x3fefe21b9c319278, 0x3c48ac14da77e504],
    [0xbfb7d76f3525103c, 0xbc300dc0904b749b, 0x3fefdc657d13422c, 0x3c8984bc1887fe6a],
    [0xbfb9d5048a4e731f, 0x3c3e634c167d09d4, 0x3fefd62fec8978c0, 0x3c5eb95c7f30ae82],
    [0xbfbbd2328b881e1f, 0x3c537883ffb7931d, 0x3fefcf7b036a7013, 0xbc80a38c5dff70ce],
    [0xbfbdcef1441cb33c, 0xbc5f2bc7445c5208, 0x3fefc846dc89c3af, 0x3c875931f07e378a],
    [0xbfbfcb38c113f679, 0xbc4996d3460915ca, 0x3fefc09394b8057e, 0xbc7e3af93491fd9b],
    [0xbfc0e38088a94cd6, 0xbc34e962c086eb87, 0x3fefb8614ac24a81, 0xbc8d6ef61a51c077],
    [0xbfc1e12122dd0073, 0x3c65f0c27a69cb69, 0x3fefafb01f71afa1, 0xbc68f54c72d04061],
    [0xbfc2de7a38a3ff6f, 0x3c4054bfdacd158e, 0x3fefa680358ad68a, 0x3c889f16c1748c9a],
    [0xbfc3db87d49b447b, 0x3c55992e7d7b0fa3, 0x3fef9cd1b1cd5a99, 0xbc8ffcf4c8b2eb42],
    [0xbfc4d846028db121, 0x3c6bba49b9aa9e48, 0x3fef92a4baf33dd9, 0xbc8f9b3f511adfcc],
    [0xbfc5d4b0cf83de94, 0x3c54330b6240d926, 0x3fef87f979b04e22, 0xbc8b50b7f2816cd2],
    [0xbfc6d0c449d3e98a, 0xbc5623c28c417034, 0x3fef7cd018b18246, 0xbc7c06b85582fc39],
    [0xbfc7cc7c813138dd, 0xbc5770699a34847f, 0x3fef7128c49c4f5e, 0x3c8efd5972f19ced],
    [0xbfc8c7d586bc3eb8, 0x3c60351f98860f00, 0x3fef6503ac0df637, 0xbc823f19cce4f093],
    [0xbfc9c2cb6d12340f, 0x3c3470dbde8f64e1, 0x3fef5860ff9ac8d6, 0x3c8a7475354ef5fa],
    [0xbfcabd5a485cce28, 0xbc1ebfb11995e71e, 0x3fef4b40f1cd6831, 0x3c898c5d3c1c9353],
    [0xbfcbb77e2e61edec, 0xbc51bdb770e7b483, 0x3fef3da3b725f9fd, 0x3c6ea4b3b7b2200e],
    [0xbfccb133369348cc, 0x3c521294243d4610, 0x3fef2f89861956b0, 0x3c8562428f40371e],
    [0xbfcdaa757a1e0af3, 0x3c3556a4d3d0dc13, 0x3fef20f297102fb0, 0x3c3ebf417c3a5111],
    [0xbfcea34113fa728f, 0x3c6abd498353e0e9, 0x3fef11df24662dad, 0xbc709b7c1ab8f94b],
    [0xbfcf9b9220fb63e7, 0xbc42cf226501925f, 0x3fef024f6a690735, 0x3c36f8d1675f9426],
    [0xbfd049b25feefb08, 0x3c78dc8aaa7afd48, 0x3feef243a7578f7d, 0x3c8a85ba2a25daa0],
    [0xbfd0c55a88ac7bf5, 0xbc778de8991c517b, 0x3feee1bc1b60bd67, 0xbc5bdc5ea01871c8],
    [0xbfd140bf9c1636a7, 0x3c54fbce747bfd47, 0x3feed0b908a2aac3, 0xbc74ece5211b2c6a],
    [0xbfd1bbdfac9881fc, 0xbc3b29d0990c9a6c, 0x3feebf3ab3298bdb, 0xbc87ef55564329f7],
    [0xbfd236b8cdb3c016, 0xbc678012a53d1d1d, 0x3feead4160ee9f40, 0xbc835f5475b34ef5],
    [0xbfd2b14914041055, 0x3c7f9d7f14d69d5c, 0x3fee9acd59d715e7, 0xbc8572a5a1b65e8f],
    [0xbfd32b8e9548fce1, 0x3c73fc0930cc38b6, 0x3fee87dee7b2f393, 0xbc406241f0ee8310],
    [0xbfd3a587686d23ae, 0xbc726ab379b5ec32, 0x3fee7476563be797, 0x3c81afe3530279ec],
    [0xbfd41f31a58ddace, 0x3c72414526a710bb, 0x3fee6093f3141def, 0xbc3ea15dc328832d],
    [0xbfd4988b6602cff4, 0xbc75d8960f95b361, 0x3fee4c380dc508b6, 0x3c6776ac288eea84],
    [0xbfd51192c465a31b, 0xbc7053ee416dfe5a, 0x3fee3762f7be2204, 0xbc80272412ab7375],
    [0xbfd58a45dc997c16, 0xbc6d93821d270aaf, 0x3fee22150453a62d, 0xbc7accccfab96e4a],
    [0xbfd602a2cbd29b05, 0x3c7a624307d847ba, 0x3fee0c4e88bd4673, 0x3c7e362a8ab5cb05],
    [0xbfd67aa7b09de37e, 0x3c750f9003bfa293, 0x3fedf60fdc14d428, 0xbc591c0c8644869c],
    [0xbfd6f252aae8625b, 0x3c6ae75f52c15a19, 0x3feddf595754e444, 0xbc74ce8990cb150e],
    [0xbfd769a1dc06ce01, 0x3c7ef9ce5fe0925e, 0x3fedc82b55576b7e, 0xbc504d2dcbbc582e],
    [0xbfd7e09366bd0109, 0xbc75ca59e31b748c, 0x3fedb08632d452e4, 0x3c7e3245f0df08db],
    [0xbfd857256f456f34, 0x3c6d23e6adeee8fe, 0x3fed986a4e6004fc, 0x3c78f84a14263dba],
    [0xbfd8cd561b589476, 0xbc4acf78510604da, 0x3fed7fd80869f372, 0xbc6c342d6d256f85],
    [0xbfd9432392345e1a, 0x3c7043f78edf88c0, 0x3fed66cfc33b155b, 0xbc8add3f5567799c],
    [0xbfd9b88bfca38dc2, 0x3c7b57bf56b8c1cd, 0x3fed4d51e2f45e11, 0x3c893008cb0963e1],
    [0xbfda2d8d8505163c, 0x3c52700bd1a573d9, 0x3fed335ecd8d2cb4, 0x3c561e4cdc7e3c56],
    [0xbfdaa22657537205, 0x3c76f3341d4d1235, 0x3fed18f6ead1b446, 0xbc702a3dbf3bffb2],
    [0xbfdb1654a12bf359, 0x3c77e5326a5a69ca, 0x3fecfe1aa4615c80, 0xbc8953e7ad9b746d],
    [0xbfdb8a1691d60dbe, 0xbc655b4b2c2c830f, 0x3fece2ca65ad1b52, 0x3c808488e52e3a3a],
    [0xbfdbfd6a5a4a98e5, 0x3c73e1e84a03f33b, 0x3fecc7069bf5c724, 0xbc6ee46de33681fe],
    [0xbfdc704e2d3b0cbf, 0x3c30908c2140ecf5, 0x3fecaacfb64a61cd, 0xbc7fbf52442206c4],
    [0xbfdce2c03f18b6bb, 0x3c53099b07df17ac, 0x3fec8e2625865c5c, 0xbc59d63c076cc0fd],
    [0xbfdd54bec61be7fa, 0x3c60570febee5e12, 0x3fec710a5c4fd3aa, 0x3c7400e4401e60c2],
    [0xbfddc647fa4b1c6d, 0xbc2840e25e7d6def, 0x3fec537ccf15c5c2, 0xbc77dbb17628b6b8],
    [0xbfde375a15821ab9, 0xbc4a0e030d758208, 0x3fec357df40e4024, 0xbc7f162bd32468fe],
    [0xbfdea7f353790cc5, 0x3c7041e49b910fa7, 0x3fec170e433486f0, 0xbc883bc5f38b24be],
    [0xbfdf1811f1cb90d6, 0x3c5b62f5511819b0, 0x3febf82e364734f7, 0x3c899b483567bcca],
    [0xbfdf87b42fffc321, 0x3c7f7419ba8d0f78, 0x3febd8de48c654c6, 0xbc85a82e59be0580],
    [0xbfdff6d84f8d3fac, 0xbc4b3aa6bb754ef4, 0x3febb91ef7f1729e, 0x3c4ba36b4a8034e5],
    [0xbfe032be49f20e39, 0xbc8560fc1bf5f893, 0x3feb98f0c2c5a780, 0xbc879e502fc60738],
    [0xbfe069cfa139edcf, 0xbc8083a630b6a799, 0x3feb785429fb9d31, 0x3c8921830b39e23a],
    [0xbfe0a09f51592ae5, 0x3c81d4daeb8cb544, 0x3feb5749b0058b60, 0x3c51125d643be33b],
    [0xbfe0d72c7f114e12, 0x3c86788abb417645, 0x3feb35d1d90d2dd6, 0xbc6d3d716afba31d],
    [0xbfe10d76502de932, 0x3c83c3a22732d15f, 0x3feb13ed2af1b3d5, 0xbc867f4e3deabb83],
    [0xbfe1437beb880035, 0x3c786ca2237fa71e, 0x3feaf19c2d45a899, 0x3c860c2b52b9c0ae],
    [0xbfe1793c79096dba, 0xbc64e4052d02af6a, 0x3feacedf694cd513, 0xbc72f3bd5e2ad1a1],
    [0xbfe1aeb721b04367, 0xbc74ee940f7119e4, 0x3feaabb769fa1ad3, 0x3c8ead5c74acefc3],
    [0xbfe1e3eb0f9225ef, 0x3c6bf04c2e9a3c43, 0x3fea8824bbed4846, 0x3c7515fbcf5d676b],
    [0xbfe218d76ddfa4ba, 0x3c8a102e501f4a94, 0x3fea6427ed70e630, 0xbc41887a640bb982],
    [0xbfe24d7b68e78d22, 0x3c807ab759c751fa, 0x3fea3fc18e77fe87, 0xbc800c5bdce972c3],
    [0xbfe281d62e1a3938, 0x3c86a2cae7608016, 0x3fea1af2309bdca6, 0xbc88b169e843eaf8],
    [0xbfe2b5e6ec0cd9ff, 0x3c5f08cf25fae607, 0x3fe9f5ba6719c6e9, 0xbc86cd1ef9ab9f9b],
    [0xbfe2e9acd27cbd19, 0x3c8151c7b81e0595, 0x3fe9d01ac6d0b1b8, 0x3c8f2eeb0bef7324],
    [0xbfe31d2712528dcd, 0xbc831ef2a5af61d3, 0x3fe9aa13e63eec0f, 0x3c855be78a2b999a],
    [0xbfe35054dda59168, 0xbc8664c0a672acb8, 0x3fe983a65d7fc580, 0x3c8d8dba65860c90],
    [0xbfe3833567bededb, 0x3c7336c2d02a42bf, 0x3fe95cd2c6492dcc, 0xbc7b1921b77e6684],
    [0xbfe3b5c7e51c9196, 0x3c89390d314ba7d8, 0x3fe93599bbe94e07, 0xbc63b04d8ad394fb],
    [0xbfe3e80b8b74f790, 0x3c7c9e5d9481576e, 0x3fe90dfbdb441b65, 0x3c857d0a52287452],
    [0xbfe419ff91b9ba6d, 0x3c89a10a4b5cbe7e, 0x3fe8e5f9c2d0e3a9, 0x3c85dc0da4ffdf4e],
    [0xbfe44ba3301b03b4, 0x3c838237480074cb, 0x3fe8bd941297d348, 0xbc82723ea6b150c9],
    [0xbfe47cf5a00a9c0f, 0xbc88072c8e7868e8, 0x3fe894cb6c2f7548, 0xbc77fc9054f34dd9],
    [0xbfe4adf61c3f0584, 0xbc8e68ce8d1136df, 0x3fe86ba072ba2cea, 0x3c818fbf38b49c19],
    [0xbfe4dea3e0b69097, 0xbc82bc301ec35804, 0x3fe84213cae3a920, 0x3c8298047b6629ba],
    [0xbfe50efe2aba6c51, 0xbc83ec7deb5a9abf, 0x3fe818261ade51de, 0xbc808a40679235d1],
    [0xbfe53f0438e1b11b, 0xbc8cc581d55534ab, 0x3fe7edd80a60af50, 0x3c8bf16d63b1e42e],
    [0xbfe56eb54b146661, 0x3c84ed8ccf0dd6a4, 0x3fe7c32a42a2cb07, 0xbc720b08a4144958],
    [0xbfe59e10a28e82ed, 0x3c6f53d598593a6c, 0x3fe7981d6e5b8b11, 0xbc69fcdb3acf5b70],
    [0xbfe5cd1581e2e7fc, 0xbc5487ba97f704ee, 0x3fe76cb239be0725, 0x3c7298b8811c16c4],
    [0xbfe5fbc32cfe56ee, 0x3c827071ec2ab553, 0x3fe740e95276d7d5, 0x3c8aad213ce02d9e],
    [0xbfe62a18e92a6191, 0xbc42b2f5757ebd04, 0x3fe714c367a95fdd, 0x3c81cd447940a9c4],
    [0xbfe65815fd1054fd, 0xbc8a156030f696b6, 0x3fe6e84129ed0f95, 0x3c8a56bab25774af],
    [0xbfe685b9b0bc1eec, 0xbc8ecdcecb1ffbc4, 0x3fe6bb634b4aa297, 0xbc7c109fff5ea795],
    [0xbfe6b3034d9f2d89, 0xbc84976528b6de57, 0x3fe68e2a7f395799, 0xbc87de384322eb53],
    [0xbfe6dff21e9349aa, 0x3c7719e8cb9aa094, 0x3fe660977a9c2294, 0x3c8b2540ffcdd35f],
    [0xbfe70c856fdd6b67, 0x3c8a18459c4d6abd, 0x3fe632aaf3bed93b, 0x3c30637f900540a7],
    [0xbfe738bc8f308906, 0xbc7601c1f72a301e, 0x3fe60465a25359c6, 0x3c78005b92b35170],
    [0xbfe76496cbb06030, 0xbc7d31c5172470c2, 0x3fe5d5c83f6eac32, 0x3c7d4d266b5f1f4d],
    [0xbfe7901375f4395e, 0x3c8442a3b9fc1945, 0x3fe5a6d385861deb, 0xbc8384ee4467f7b3],
    [0xbfe7bb31e009a57b, 0x3c8541fc31d208bd, 0x3fe57788306c57f6, 0x3c7a7131e3be9006],
    [0xbfe7e5f15d7735af, 0xbc86451358937dda, 0x3fe547e6fd4e6fad, 0xbc7c35ae17b0c2e0],
    [0xbfe81051433f2d45, 0x3c7e9d51e1b37489, 0x3fe517f0aab0f204, 0x3c8e88ccffd8facc],
    [0xbfe83a50e7e22d9b, 0x3c70642770241088, 0x3fe4e7a5f86ce980, 0x3c79720e5c9d6386],
    [0xbfe863efa361dc25, 0xbc75e50f57769cba, 0x3fe4b707a7acdecd, 0xbc8ef71ae7061d34],
    [0xbfe88d2ccf438263, 0xbc7b2117951c367c, 0x3fe486167ae9d417, 0xbc8d40182470bca7],
    [0xbfe8b607c692a7cb, 0x3c89caba1946aa6b, 0x3fe454d335e83b29, 0xbc660083d3cc57a6],
    [0xbfe8de7fe5e3a598, 0xbc0832e65dc4ddac, 0x3fe4233e9db4e65b, 0x3c4bbb8bea257baf],
    [0xbfe906948b56347d, 0x3c626b777679a478, 0x3fe3f15978a1f45f, 0xbc7be1f86c7149ad],
    [0xbfe92e451697f420, 0x3c46ab1312dafe9a, 0x3fe3bf248e43b6f9, 0x3c714ec01c60ca44],
    [0xbfe95590e8e6ec66, 0x3c8ea7fd9264db9a, 0x3fe38ca0a76d94b2, 0xbc71f3725a47b143],
    [0xbfe97c7765140877, 0x3c803d159432b1f0, 0x3fe359ce8e2ee587, 0xbc32b440304bf7d6],
    [0xbfe9a2f7ef858b7d, 0xbc7587cfaa17e973, 0x3fe326af0dcfcab1, 0xbc8fd42734161659],
    [0xbfe9c911ee397f09, 0x3c7dccae2cd25b04, 0x3fe2f342f2ce0181, 0xbc7371a9c48bea41],
    [0xbfe9eec4c8c81b17, 0xbc536dc15e9706a8, 0x3fe2bf8b0ad9b16f, 0x3c60d1d8efec1985],
    [0xbfea140fe86627b1, 0xbc8489c1d4a84383, 0x3fe28b8824d23557, 0x3c7e0105ee22a1f4],
    [0xbfea38f2b7e75819, 0x3c6bd5e7c6d218f8, 0x3fe2573b10c2dffe, 0x3c70cb85186507c5],
    [0xbfea5d6ca3c09f77, 0xbc88652a38405fa0, 0x3fe222a49fdfbbe5, 0x3c4609a13794ac9a],
    [0xbfea817d1a0a7f0a, 0xbc7b1e8809618e03, 0x3fe1edc5a482467b, 0xbc8a95e73d87132a],
    [0xbfeaa5238a834dc0, 0x3c77c216f0164fbe, 0x3fe1b89ef22626b6, 0x3c5938a9475c822d],
    [0xbfeac85f6691793e, 0x3c8eb962bc7b74a0, 0x3fe183315d65df2a, 0xbc841089cbc8c0af],
    [0xbfeaeb302145c045, 0xbc6a9c2e52c19690, 0x3fe14d7dbbf77b9a, 0xbc6f97c0742af558],
    [0xbfeb0d952f5d6671, 0xbc624d3580cdeb25, 0x3fe11784e4a93a26, 0x3c53a73806f9a38e],
    [0xbfeb2f8e0744613f, 0x3c6fd578ad7d59b2, 0x3fe0e147af5e3011, 0xbc7c805dd0450b23],
    [0xbfeb511a21177e5e, 0xbc875f0809e1e829, 0x3fe0aac6f50aea35, 0xbc849fd3bc15c939],
    [0xbfeb7238f6a6833e, 0x3c718c9f5970e852, 0x3fe074038fb20933, 0x3c7daf8883fc0bb1],
    [0xbfeb92ea037645ca, 0xbc8871f160fb76d5, 0x3fe03cfe5a60d96b, 0x3c8dced598e82886],
    [0xbfebb32cc4c2be5c, 0x3c8a08c34057163d, 0x3fe005b8312be6c6, 0xbc6d1a4fe6798fbf],
    [0xbfebd300b98112c3, 0xbc80e2cbb26ca4ed, 0x3fdf9c63e25718c7, 0xbc5da7d3b28b8de6],
    [0xbfebf26562619a78, 0x3c276f6150a2ddb4, 0x3fdf2cd8f0f1007b, 0xbc7fef4265df2f4d],
    [0xbfec115a41d1dbd3, 0xbc782272e3cff5e9, 0x3fdebcd14c50b586, 0xbc66a5e08f0f3d1e],
    [0xbfec2fdedbfe825a, 0xbc83445d4d357dc1, 0x3fde4c4eb494350b, 0xbc7b306e69cc0cca],
    [0xbfec4df2b6d54e0c, 0x3c8f42713219f479, 0x3fdddb52ebc547f7, 0x3c78b4ca4f49f731],
    [0xbfec6b955a06fba6, 0xbc66f3e897e09d41, 0x3fdd69dfb5d27ae3, 0xbc1e8e811f615422],
    [0xbfec88c64f0925e7, 0x3c773128dfd71710, 0x3fdcf7f6d8880e54, 0x3c79661e7be18f19],
    [0xbfeca58521181fb1, 0x3c53cf58aa86bdf0, 0x3fdc859a1b88df94, 0x3c6c61f886c1543d],
    [0xbfecc1d15d38c71c, 0xbc86b76b64db6c33, 0x3fdc12cb48474a24, 0xbc77eea8e847d17d],
    [0xbfecddaa923a5161, 0xbc8603a028a2d245, 0x3fdb9f8c29fe01f5, 0x3c707c2ce67fe5cc],
    [0xbfecf91050b80f9b, 0xbc86e95eff8e86b2, 0x3fdb2bde8da8e685, 0xbc655d4e4dcf3d44],
    [0xbfed14022b1b2c5b, 0xbc608356a76925d2, 0x3fdab7c441fdceea, 0x3c48488eb6cb6e05],
    [0xbfed2e7fb59c6201, 0xbc7106e2c45a122e, 0x3fda433f17654f04, 0xbc78273ee47f959d],
    [0xbfed48888645a9db, 0x3c7e83bde5e26cfb, 0x3fd9ce50dff375d7, 0x3c7aa1bb5d2ff4f4],
    [0xbfed621c34f3e3f9, 0xbc7d6449fe59baf0, 0x3fd958fb6f608545, 0xbc78b8aa6ddd3724],
    [0xbfed7b3a5b5877be, 0x3c72a527c2174c8e, 0x3fd8e3409b01a325, 0x3c616f6d1d996a48],
    [0xbfed93e294faed14, 0x3c7421d74d654ed8, 0x3fd86d2239c183fb, 0x3c7f838db9ee6256],
    [0xbfedac147f3a7e52, 0x3c86c1433ffeef37, 0x3fd7f6a224190f4a, 0x3c7a5462b207fcaa],
    [0xbfedc3cfb94fa2bc, 0x3c8e4a2b15c6cc7c, 0x3fd77fc23407fdb4, 0xbc741897d78a2857],
    [0xbfeddb13e44d91a1, 0xbc7a71b3e54a7b8e, 0x3fd70884450d70fc, 0xbc6f28f7dcf0d301],
    [0xbfedf1e0a323be10, 0xbc8f8360382131ee, 0x3fd690ea34208610, 0xbc75c3804d08d097],
    [0xbfee08359a9f4b17, 0xbc04c441873bdef5, 0x3fd618f5dfa8e12b, 0x3c4f9795327de713],
    [0xbfee1e12716c788d, 0xbc71788e4f8016f1, 0x3fd5a0a92777343c, 0x3c6740c939349151],
    [0xbfee3376d0180865, 0x3c8805ea1171e95f, 0x3fd52805ecbdbfa4, 0xbc7f2ec4eb9276c5],
    [0xbfee486261109c75, 0xbc4e72962145517b, 0x3fd4af0e1208cd6d, 0x3c74923b3ae7090a],
    [0xbfee5cd4d0a80cc1, 0x3c7c502119eaad9b, 0x3fd435c37b372723, 0x3c0ecf252de331a0],
    [0xbfee70cdcd14b62d, 0xbc8675299ded7ca8, 0x3fd3bc280d728652, 0x3c7d3bd9cde30145],
    [0xbfee844d0672c1a9, 0xbc89933f8c5ae01a, 0x3fd3423daf27ffea, 0xbc72d1c861457b52],
    [0xbfee97522ec563bc, 0x3c835dac6006c32a, 0x3fd2c80648006a85, 0x3c5c9458401665b5],
    [0xbfeea9dcf9f81476, 0x3c675db751f61a7a, 0x3fd24d83c0d8bfcf, 0xbc7c6eed205c9fd4],
    [0xbfeebbed1ddfbfc6, 0xbc84545d6c401d2e, 0x3fd1d2b803ba790c, 0x3c56359bc8b30a84],
    [0xbfeecd82523bee24, 0x3c7f55fd286316e4, 0x3fd157a4fbd3e6fd, 0xbc7b0dbe1f71a846],
    [0xbfeede9c50b7e58f, 0xbc6739952d0f281f, 0x3fd0dc4c95708521, 0x3c34fefad09e5717],
    [0xbfeeef3ad4ebc2e6, 0x3c7d32c702836b1a, 0x3fd060b0bdf14891, 0x3c650ddb979d4507],
    [0xbfeeff5d9c5d8b81, 0xbc41b2b893536e48, 0x3fcfc9a6c789d4f5, 0xbc6fb486893c8aed],
    [0xbfef0f046682371d, 0xbc88bf2a187ebda7, 0x3fced16cecc05ccd, 0x3c6a163dc04f214a],
    [0xbfef1e2ef4beb207, 0x3c8b44f6d483c9bc, 0x3fcdd8b7cc6c48db, 0x3c620505b9f3773b],
    [0xbfef2cdd0a68d783, 0xbc88e28851e1ae32, 0x3fccdf8b4960ced2, 0x3c6c50fcb94a7c99],
    [0xbfef3b0e6cc8647e, 0xbc3ea644e18db8d5, 0x3fcbe5eb484eaea6, 0xbc684324664ac3ba],
    [0xbfef48c2e317e265, 0x3c7fbd222ea72718, 0x3fcaebdbafb49fc8, 0x3c53b9d8173524d4],
    [0xbfef55fa36858a40, 0x3c8b5642982a1298, 0x3fc9f16067cfb738, 0x3c64786db3b8ead4],
    [0xbfef62b432341ff7, 0x3c5b498474c32e8b, 0x3fc8f67d5a8bc690, 0x3c5be9a88788f10d],
    [0xbfef6ef0a33bc5c9, 0x3c8fd000031aacf7, 0x3fc7fb367373b45c, 0xbc624b38c4fec5f4],
    [0xbfef7aaf58aac7e6, 0xbc7d8b7f783c687e, 0x3fc6ff8f9fa1cdf2, 0x3c403ee7c0c6e96c],
    [0xbfef85f02386603d, 0xbc5178460cf1ed29, 0x3fc6038ccdb01312, 0xbc3fe5f02cef39ab],
    [0xbfef90b2d6cb7260, 0x3c8acc7375bc5ef9, 0x3fc50731eda87b7f, 0xbc650316ed6aaf99],
    [0xbfef9af7476f3f93, 0x3c8f07fe9b2ae611, 0x3fc40a82f0f536de, 0xbc66e602d92ac7ad],
    [0xbfefa4bd4c6012f7, 0xbc7ac12b14db2b3d, 0x3fc30d83ca50e713, 0xbc5c0a84d6e45fe6],
    [0xbfefae04be85e5d2, 0xbc883effc17efb54, 0x3fc210386db6d55b, 0x3c63c7205d08d063],
    [0xbfefb6cd78c2fbec, 0x3c3f470d5530ddfd, 0x3fc112a4d0532266, 0xbc5175a0c031e16d],
    [0xbfefbf1757f47806, 0x3c45eed8b0de29ce, 0x3fc014cce872f1a7, 0x3c60e399b58b27fd],
    [0xbfefc6e23af2e868, 0x3c8b01982d28dff1, 0x3fbe2d695ae92056, 0x3c5ebcd1b854fedc],
    [0xbfefce2e0292cb7b, 0x3c708f56002d0a5e, 0x3fbc30c02f6f2e41, 0x3c227df80431e208],
    [0xbfefd4fa91a50c7b, 0x3c84b77db8c79917, 0x3fba33a6411a14bf, 0x3c5c083358d741e3],
    [0xbfefdb47ccf7782f, 0x3c81ed79ee50a248, 0x3fb83623844ee659, 0x3c492d08293959bb],
    [0xbfefe1159b5529b4, 0xbc828b70cfbdebef, 0x3fb6383fef15eee2, 0x3c5a17a204dec551],
    [0xbfefe663e586ef52, 0x3c844a72b25b459c, 0x3fb43a0378fadb65, 0x3c47317f6e0fc189],
    [0xbfefeb329653a753, 0x3c71c5f5c19ab5b6, 0x3fb23b761aecdbfe, 0xbc5c19ebb7551b4d],
    [0xbfefef819a8094ee, 0x3c710e3fb6d7e666, 0x3fb03c9fcf1ec027, 0x3c59be303564eddc],
    [0xbfeff350e0d1ad2e, 0x3c84f3ef0fa9f5ab, 0x3fac7b1121ce1bfc, 0xbc4ddd3bd0dc0438],
    [0xbfeff6a05a09dbe2, 0xbc80dbce2e0658e1, 0x3fa87c70b94029d7, 0xbc1fcdc8b319b851],
    [0xbfeff96ff8eb4095, 0x3c706989aa8e2efa, 0x3fa47d6e5f0ff899, 0xbc10da2ddd45f706],
    [0xbfeffbbfb237637f, 0xbc8aa8376237bc84, 0x3fa07e1a0f419d00, 0xbc1238aa9c006ba4],
    [0xbfeffd8f7caf6286, 0xbc8431f6856c96f4, 0x3f98fd078e4203ab, 0x3c33f9db911d37a0],
    [0xbfeffedf51141634, 0x3c4e060226d9f29e, 0x3f90fd770a03e5aa, 0xbc396353881cf537],
    [0xbfefffaf2a262eb5, 0xbc862b8545832647, 0x3f81fb4520008dbd, 0x3c25e551dae049f4],
    [0xbfefffff04a648d7, 0xbc784cce6b98624a, 0x3f4fb543efcc9d39, 0x3bbe9aa88fc8843e],
    [0xbfefffcedf54fb04, 0x3c8bea6b6a761880, 0xbf7c09491eaaa333, 0x3c0cd0c13c6e11a8],
    [0xbfefff1ebaf2da3f, 0xbc8f5e622c0e6966, 0xbf8e04654b27e08a, 0x3bda30a09ec6a024],
    [0xbfeffdee9a407729, 0x3c87fea950a98210, 0xbf9701d6fac6a459, 0xbc111a683927d2e5],
    [0xbfeffc3e81fe52f3, 0xbc3cebb03acb8705, 0xbf9f011f48bc1a6d, 0xbc1f123fc4997df6],
    [0xbfeffa0e78eccc67, 0xbc690cecfda64a23, 0xbfa37ff5c92ee230, 0x3c37ae9c9a68b26d],
    [0xbfeff75e87cc04e0, 0xbc81093c3d953238, 0xbfa77f0dee42925c, 0xbc4cc6e70c125987],
    [0xbfeff42eb95bbd4c, 0xbc887e861fe81202, 0xbfab7dc8173ddd8d, 0xbc38e74801b94340],
    [0xbfeff07f1a5b2b2d, 0x3c763f0acf3dbaa2, 0xbfaf7c14493d7377, 0xbc16eca0029ffeb1],
    [0xbfefec4fb988c59a, 0x3c81dced9ea9b87c, 0xbfb1bcf1458aef96, 0x3c595508e06c77d1],
    [0xbfefe7a0a7a20a48, 0xbc7385c8f10b6ed5, 0xbfb3bb9172c9b5d8, 0x3c474e861f4eff6c],
    [0xbfefe271f7633a94, 0xbc82a48eaa9f5c55, 0xbfb5b9e2b1dd005c, 0xbc51ee5f5133e152],
    [0xbfefdcc3bd871090, 0xbc8df7499fb17bb8, 0xbfb7b7dd09827b42, 0x3c4980deb6da2fab],
    [0xbfefd69610c66c1a, 0xbc880b7be3324e90, 0xbfb9b57881d36feb, 0x3c5c0c74104d202a],
    [0xbfefcfe909d7f7f8, 0x3c83f803163b7460, 0xbfbbb2ad2464a48c, 0xbc562baeb29e6797],
    [0xbfefc8bcc36fc6fc, 0x3c8e9eb50c1c376b, 0xbfbdaf72fc6635d3, 0x3c46561090133a56],
    [0xbfefc1115a3ee936, 0xbc81ed1cfd222b26, 0xbfbfabc216c36a15, 0x3c5ff3408a1bf733],
    [0xbfefb8e6ecf2f932, 0x3c8c9dab31037983, 0xbfc0d3c941213ece, 0x3c6fc8d5ebe38136],
    [0xbfefb03d9c35a13a, 0x3c71ed7613b89931, 0xbfc1d16e27d233c0, 0x3c5af43a26adac33],
    [0xbfefa7158aac18b8, 0xbc74a4c5e37b5aa1, 0xbfc2cecbc8e24b4e, 0xbc63a000b4a66a19],
    [0xbfef9d6edcf6999d, 0xbc75f36f6a0df24e, 0xbfc3cbde2edc530b, 0x3c64466032e2cac0],
    [0xbfef9349b9afcde1, 0x3c86b47043f75861, 0xbfc4c8a16578047a, 0xbc6f2a5348626873],
    [0xbfef88a6496c3517, 0x3c63d43cd3a4b0f7, 0xbfc5c51179a9d633, 0xbc3bd29dae986182],
    [0xbfef7d84b6b9821f, 0xbc72c82c8cec0ac6, 0xbfc6c12a79b2c802, 0xbc67c97d777dc915],
    [0xbfef71e52e1df0ed, 0x3c83c379c3056d0a, 0xbfc7bce8753029e6, 0x3c5726fddaa5fb2a],
    [0xbfef65c7de17946e, 0xbc8d17192879d3ca, 0xbfc8b8477d2b5d90, 0x3c653136a7e3b1db],
    [0xbfef592cf71b9c97, 0x3c78b7251336dee6, 0xbfc9b343a429923c, 0xbc6418d85d629245],
    [0xbfef4c14ab959487, 0xbc67de5a65aba62b, 0xbfcaadd8fe3b7a98, 0xbc62cb1f49d2bc0d],
    [0xbfef3e7f2fe698e2, 0x3c81ccb9cab45af8, 0xbfcba803a10cfc78, 0xbc616c872cc3410f],
    [0xbfef306cba648646, 0x3c345d5138a829b7, 0xbfcca1bfa3f4da24, 0xbc5d33d56a1eff9d],
    [0xbfef21dd83591ff9, 0x3c6494aa3fd99a7a, 0xbfcd9b09200454f7, 0xbc5a6111f33eb61c],
    [0xbfef12d1c5012ebe, 0xbc8ff0c81d75a68b, 0xbfce93dc3016c915, 0xbc47e39b76e105a6],
    [0xbfef0349bb8b97e7, 0x3c73318e0c4f9fc9, 0xbfcf8c34f0e141f8, 0x3c1bce767ba9a576],
    [0xbfeef345a5186c93, 0x3c55b0183b3f55d5, 0xbfd04207c08103cb, 0xbc7a80b870f95b23],
    [0xbfeee2c5c1b7f135, 0x3c81833162040694, 0xbfd0bdb4008811f4, 0x3c7c7fadfa47ac74],
    [0xbfeed1ca53699d4e, 0xbc7f484a254dfb83, 0xbfd1391d49d5703e, 0x3c6cd5568f9d7d0a],
    [0xbfeec0539e1b1374, 0xbc80a2ed2385a70c, 0xbfd1b441aec49e01, 0x3c5a5df575b99582],
    [0xbfeeae61e7a71198, 0x3c256b71f6809234, 0xbfd22f1f42c4abb1, 0x3c769d4970398cf6],
    [0xbfee9bf577d4599d, 0x3c8d6e9391acc89a, 0xbfd2a9b41a5fed1f, 0x3c65ee1f3a1c3d2c],
    [0xbfee890e9854923c, 0xbc79be22b1800c8e, 0xbfd323fe4b43a74f, 0xbc7d58b8cbbbebd7],
    [0xbfee75ad94c32042, 0xbc81a00f85fc0ddb, 0xbfd39dfbec47b9c1, 0xbc60a694389d3b49],
    [0xbfee61d2baa3f81e, 0x3c7060a9967ece46, 0xbfd417ab1576430b, 0x3c38e5229332dd75],
    [0xbfee4d7e596267d2, 0xbc8fbf25c49fbb5a, 0xbfd49109e01340b2, 0x3c76999aa9e231c6],
    [0xbfee38b0c24fd94b, 0xbc7f16a5d51a357d, 0xbfd50a1666a42a15, 0x3c674ba5b1301af6],
    [0xbfee236a48a28d16, 0x3c8bb360114b1070, 0xbfd582cec4f78657, 0x3c6a8e39caa780eb],
    [0xbfee0dab41744d89, 0x3c82b9a438d656f2, 0xbfd5fb31182c7d20, 0x3c60ad09b87053bd],
    [0xbfedf77403c11a5f, 0x3c5094dd04296f85, 0xbfd6733b7eba621f, 0xbc6ae055844cf8c8],
    [0xbfede0c4e865ccc6, 0xbc7658fef5f93010, 0xbfd6eaec18783b2b, 0xbc33c713bc1dd984],
    [0xbfedc99e4a1eb3ed, 0x3c802a89da17c314, 0xbfd7624106a440e2, 0x3c45d5841274cede],
    [0xbfedb20085862a11, 0x3c613a562ab50b66, 0xbfd7d9386beb59b0, 0x3c6ed67132395077],
    [0xbfed99ebf9132218, 0x3c6f7d3698e47bea, 0xbfd84fd06c708f17, 0xbc6301034b191101],
    [0xbfed81610517adb2, 0xbc84b2a98cd8babb, 0xbfd8c6072dd47d23, 0xbc6b105964b63816],
    [0xbfed68600bbf7c15, 0x3c74df6b7291ca16, 0xbfd93bdad73cbbe2, 0xbc7f2aafeabb8501],
    [0xbfed4ee9710e514a, 0x3c8aff2d5bd8d726, 0xbfd9b149915b42ce, 0xbc607327e6d85832],
    [0xbfed34fd9ade7622, 0x3c7e93a474b00113, 0xbfda26518675c600, 0x3c7aba1272dd6db8],
    [0xbfed1a9cf0df20cd, 0xbc577930dfeab8ca, 0xbfda9af0e26d0d17, 0xbc74f3918e7cb84a],
    [0xbfecffc7dc92d61d, 0xbc7daee917c1f811, 0xbfdb0f25d2c443b7, 0xbc744e470305266b],
    [0xbfece47ec94dc37d, 0x3c811e8f5613e2a8, 0xbfdb82ee86a84374, 0x3c60ae137a035d20],
    [0xbfecc8c22434119e, 0xbc8b225bfa32bdaa, 0xbfdbf6492ef6d71e, 0x3c63cf40fc46e3b1],
    [0xbfecac925c382fee, 0x3c8aff20584028f5, 0xbfdc6933fe45f749, 0xbc51065aae996ae8],
    [0xbfec8fefe21918c5, 0x3c833ac38b4c5c27, 0xbfdcdbad28eafff2, 0xbc3f842d91cf0adb],
    [0xbfec72db28608e72, 0xbc79a785693ee098, 0xbfdd4db2e501df26, 0xbc54254862686a4d],
    [0xbfec5554a3615112, 0x3c539d87639a31a8, 0xbfddbf436a743c91, 0xbc728c5b433b8062],
    [0xbfec375cc9354d43, 0x3c602d702ea7e5d7, 0xbfde305cf30099d5, 0xbc7f302b1d2470b0],
    [0xbfec18f411bbc3c0, 0xbc61dda690d0df8a, 0xbfdea0fdba416b8e, 0x3c63a448a95e123b],
    [0xbfebfa1af69769e4, 0x3c6786cc40748fde, 0xbfdf1123fdb42ae3, 0x3c721ec861d5410d],
    [0xbfebdad1f32c831e, 0xbc89c2ff5dd5723b, 0xbfdf80cdfcc05f91, 0xbc7874f2a047d009],
    [0xbfebbb19849ef364, 0xbc8fc0aa1b81444c, 0xbfdfeff9f8bea24c, 0x3c7962b37a9d4e8b],
    [0xbfeb9af229d04aa1, 0xbc7b6b30a51b4e93, 0xbfe02f531a7fcba9, 0xbc8d01f547443b8a],
    [0xbfeb7a5c635dc930, 0xbc638d6c14279545, 0xbfe066687b69709a, 0x3c73340f631f3365],
    [0xbfeb5958b39e5d69, 0x3c7e9b5878af2346, 0xbfe09d3c42c705c2, 0xbc7b758d2b662c18],
    [0xbfeb37e79ea09a44, 0xbc5e62859e7573fa, 0xbfe0d3cd9549b6c7, 0x3c8ccdf09f9c401a],
    [0xbfeb1609aa28a722, 0xbc812897b21cc0a9, 0xbfe10a1b98ac825e, 0x3c779e47b2443c74],
    [0xbfeaf3bf5dae28bb, 0xbc81424c4e23fdf2, 0xbfe1402573b7a365, 0x3c78520cc524735d],
    [0xbfead109425a2341, 0x3c85779694d7752a, 0xbfe175ea4e43f5bc, 0xbc6ee921ee02c7fd],
    [0xbfeaade7e304d5ba, 0xbc8ae47826d55f50, 0xbfe1ab69513e56e4, 0x3c8c06db4b004772],
    [0xbfea8a5bcc338ea7, 0x3c890558f5fe65d6, 0xbfe1e0a1a6ab0246, 0x3c89f66cf01dff57],
    [0xbfea66658c1679e5, 0x3c65f4d2734d2725, 0xbfe2159279a8e925, 0xbc81fae89ce84cd2],
    [0xbfea4205b28667f7, 0x3c8431eff5650152, 0xbfe24a3af6750621, 0xbc8a3d145c0f88ea],
    [0xbfea1d3cd1028e9c, 0xbc8b3885e41fd64e, 0xbfe27e9a4a6dac3f, 0xbc8e6b87c5cda6a3],
    [0xbfe9f80b7aae42da, 0x3c8217a77313614b, 0xbfe2b2afa415d171, 0xbc8211dd664f6256],
    [0xbfe9d272444eac69, 0x3c862a05c6064547, 0xbfe2e67a33185488, 0xbc3cb769e55843bd],
    [0xbfe9ac71c44872a6, 0x3c25bb621991534f, 0xbfe319f9284b3e88, 0x3c857c0837231309],
    [0xbfe9860a929d62ff, 0xbc857d41faa34da0, 0xbfe34d2bb5b2ff4e, 0x3c7742b1d45447f3],
    [0xbfe95f3d48ea10ed, 0x3c83e03815b43546, 0xbfe380110e85a57f, 0x3c75934273642481],
    [0xbfe9380a82636f7f, 0x3c434570096267d4, 0xbfe3b2a8672e11ad, 0x3c8dcd6ca3e7f12d],
    [0xbfe91072dbd4648d, 0xbc5ea865c0f57ea9, 0xbfe3e4f0f54f24aa, 0x3c858c931643b365],
    [0xbfe8e876f39b5589, 0x3c63a803f9c9b287, 0xbfe416e9efc6e8fd, 0xbc82cab3d688e5ed],
    [0xbfe8c01769a7ae07, 0x3c55cba34c5a120f, 0xbfe448928eb1b76a, 0x3c87d68b4b18393d],
    [0xbfe89754df776001, 0xbc66e08a2855c238, 0xbfe479ea0b6d567a, 0x3c8bc3625eccc4b1],
    [0xbfe86e2ff8145de0, 0x3c739f6c59fb1358, 0xbfe4aaefa09c1509, 0x3c8b53f2c50903e0],
    [0xbfe844a958120e53, 0xbc8ad8b518db6908, 0xbfe4dba28a27dfb8, 0xbc8a753f1432b269],
    [0xbfe81ac1a58aba07, 0x3c665495767647a9, 0xbfe50c0205455148, 0xbc8becdf530844b1],
    [0xbfe7f079881cf338, 0xbc638ba51b2e03c1, 0xbfe53c0d5076bdc2, 0xbc722205e3a3c11b],
    [0xbfe7c5d1a8e8f73e, 0x3c6b79e386300bd8, 0xbfe56bc3ab8f386f, 0x3c71ff11e3bc3a75],
    [0xbfe79acab28e0a08, 0xbc8ff4e2ee579dd8, 0xbfe59b2457b5948a, 0xbc8ca27b65dc45af],
    [0xbfe76f655127cba5, 0xbc4084aaa14b9875, 0xbfe5ca2e976760a7, 0x3c19653088d48651],
    [0xbfe743a2324b87d0, 0x3c5e538183ab3e10, 0xbfe5f8e1ae7bdcb6, 0x3c8877d8c9b8cf38],
    [0xbfe7178205057fa1, 0x3c70b622467e57cd, 0xbfe6273ce226eaa8, 0xbc8d62d9b9afe29c],
    [0xbfe6eb0579d62d5a, 0xbc890ed9ef2b9b63, 0xbfe6553f78fbf9a2, 0xbc7a7d6da4bac452],
    [0xbfe6be2d42af8269, 0xbc693b607f8c8e39, 0xbfe682e8baf0eba7, 0xbc885d86088ff262],
    [0xbfe690fa12f21f9d, 0x3c80b8740439a9f2, 0xbfe6b037f160f5c6, 0x3c73f7897d7d38a0],
    [0xbfe6636c9f6a87a7, 0x3c872233bab9ac71, 0xbfe6dd2c670f7aa7, 0xbc48b88cd0857fac],
    [0xbfe635859e4e4be9, 0x3c89748c1799b1c7, 0xbfe709c5682adf81, 0xbc8b4cf04bda9780],
    [0xbfe60745c73933a0, 0x3c8a45ee3a8dd7c0, 0xbfe73602424f5b5e, 0xbc6def015c850231],
    [0xbfe5d8add32a5d76, 0x3c8c462809f92137, 0xbfe761e24489c0a7, 0x3c616a32c090077e],
    [0xbfe5a9be7c815b86, 0x3c59f010f4932d68, 0xbfe78d64bf5a40f2, 0xbc814c27294a56bb],
    [0xbfe57a787efb49e0, 0xbc87f52275b5f723, 0xbfe7b88904b72b01, 0xbc89d04fb4b5417e],
    [0xbfe54adc97afdf95, 0xbc73cc0bea1a3cdf, 0xbfe7e34e680fa2e6, 0xbc85ac3dc6e081a9],
    [0xbfe51aeb850e7a57, 0xbc8c8f16f3648c10, 0xbfe80db43e4e5446, 0xbc86dc8655873c10],
    [0xbfe4eaa606db24c1, 0x3c7dcc92f1e91c23, 0xbfe837b9dddc1eae, 0xbc8c33a601568391],
];

/// pi/2 = P1 + P2 + P3 + P4 + O(2^-152); P1..P3 have 33 bits, so n * Pi is
/// exact for n < 2^20.
const PIO2_1: f64 = f64::from_bits(0x3ff921fb54400000); // 1.5707963267341256
const PIO2_2: f64 = f64::from_bits(0x3dd0b4611a600000); // 6.077100506303966e-11
const PIO2_3: f64 = f64::from_bits(0x3ba3198a2e000000); // 2.0222662487111665e-21
const PIO2_4: f64 = f64::from_bits(0x397b839a252049c1); // 8.4784276603689e-32
/// pi/2 as a double-double.
const PIO2_HI: f64 = f64::from_bits(0x3ff921fb54442d18);
const PIO2_LO: f64 = f64::from_bits(0x3c91a62633145c07);
/// 2/pi rounded to nearest.
const INV_PIO2: f64 = f64::from_bits(0x3fe45f306dc9c883);
/// pi/4 rounded down: |x| <= PIO4 needs no reduction.
const PIO4: f64 = f64::from_bits(0x3fe921fb54442d18);

/// The first 1,280 bits of 2/pi after the binary point, most significant
/// first: word j holds bits 64j+1 ..= 64j+64.
static TWO_OVER_PI: [u64; 20] = [
    0xa2f9836e4e441529,
    0xfc2757d1f534ddc0,
    0xdb6295993c439041,
    0xfe5163abdebbc561,
    0xb7246e3a424dd2e0,
    0x06492eea09d1921c,
    0xfe1deb1cb129a73e,
    0xe88235f52ebb4484,
    0xe99c7026b45f7e41,
    0x3991d639835339f4,
    0x9c845f8bbdf9283b,
    0x1ff897ffde05980f,
    0xef2f118b5a0a6d1f,
    0x6d367ecf27cb09b7,
    0x4f463f669e5fea2d,
    0x7527bac7ebe5f17b,
    0x3d0739f78a5292ea,
    0x6bfb5fb11f8d5d08,
    0x56033046fc7b6bab,
    0xf0cfbc209af4361d,
];

/// (-1)^i / (2i)! as double-doubles, i = 0..=6: cos t = sum COS_TAYLOR[i] t^(2i).
static COS_TAYLOR: [[u64; 2]; 7] = [
    [0x3ff0000000000000, 0x0000000000000000],
    [0xbfe0000000000000, 0x0000000000000000],
    [0x3fa5555555555555, 0x3c45555555555555],
    [0xbf56c16c16c16c17, 0x3bef49f49f49f49f],
    [0x3efa01a01a01a01a, 0x3b3a01a01a01a01a],
    [0xbe927e4fb7789f5c, 0xbb3cbbc05b4fa99a],
    [0x3e21eed8eff8d898, 0xbac2aec959e14c06],
];
/// (-1)^i / (2i+1)! as double-doubles, i = 0..=6: sin t = t sum SIN_TAYLOR[i] t^(2i).
static SIN_TAYLOR: [[u64; 2]; 7] = [
    [0x3ff0000000000000, 0x0000000000000000],
    [0xbfc5555555555555, 0xbc65555555555555],
    [0x3f81111111111111, 0x3c01111111111111],
    [0xbf2a01a01a01a01a, 0xbb6a01a01a01a01a],
    [0x3ec71de3a556c734, 0xbb6c154f8ddc6c00],
    [0xbe5ae64567f544e4, 0x3afc062e06d1f209],
    [0x3de6124613a86d09, 0x3a8f28e0cc748ebe],
];
// END GENERATED TABLES

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    use super::{COS_NEAR, COS_TINY, SINCOS, cos, cos_near, cos_reducing, exp, exp_fast, exp_fast_pair};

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

    /// Where the near path answers, it is the reducing path's correctly
    /// rounded result, bit for bit, and it answers on nearly all of the
    /// mountain car's arguments. The arguments: 2 × 10^5 uniform in [0, 3.6];
    /// the three doubles around each point halfway between two table points
    /// (the largest |t|); the 4,001 doubles around pi/2, where the result
    /// cancels to almost nothing; and the path's edges.
    #[test]
    fn the_near_path_is_the_reducing_path() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(20261218);
        let uniform: Vec<f64> = (0..200_000).map(|_| rng.random_range(0.0..3.6)).collect();
        let step = |x: f64, by: i64| f64::from_bits((x.to_bits() as i64 + by) as u64);
        let halfway = (0..SINCOS.len() - 1).flat_map(|k| {
            let x = (k as f64 + 0.5) / 128.0;
            [step(x, -1), x, step(x, 1)]
        });
        let cancelling = (-2000..=2000).map(|by| step(std::f64::consts::FRAC_PI_2, by));
        let edges = [COS_TINY, step(COS_TINY, 1), step(COS_NEAR, -1), 1.0 / 256.0, 1.0 / 128.0];
        let mut answered = 0;
        for (i, x) in uniform.iter().copied().chain(halfway).chain(cancelling).chain(edges).enumerate() {
            if let Some(y) = cos_near(x) {
                assert_eq!(y.to_bits(), cos_reducing(x).to_bits(), "x = {x:e}");
                assert_eq!(y.to_bits(), cos(-x).to_bits(), "x = {x:e}");
                answered += usize::from(i < uniform.len());
            }
        }
        // 1 in 1,000 is the rate measured with mpmath; 1 in 100 leaves room.
        assert!(answered > uniform.len() * 99 / 100, "the near path answered {answered} of {}", uniform.len());
    }
}
