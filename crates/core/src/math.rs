//! `exp` and `cos` with the same bits on every CPU and operating system.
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
//! order. Nothing here calls `mul_add`, an FMA, the platform's libm or another
//! intrinsic, and Rust never fuses `a * b + c` into an FMA on its own (it does
//! not contract floating-point expressions; only an explicit `mul_add` is
//! fused), so every expression is evaluated exactly as written and the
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
//! * its `cos` (FreeBSD's `k_cos`) is faster than ours (7.8 ns against
//!   29.8 ns; glibc's 8.4 ns) but misrounds 2.9% of the car's arguments. Ours is
//!   correctly rounded, so its bits are the one right answer: any other
//!   correctly rounded `cos` (CORE-MATH's, or a later, faster one of ours)
//!   gives the same, and the mountain car agrees with Gymnasium on glibc
//!   wherever glibc rounds correctly (99.86% of the car's arguments). The
//!   price: the car calls `cos` once a step, and the two-goal car's
//!   ε-greedy steps are about 19% slower than with glibc's `cos` (one core,
//!   best of 12 runs; 6% more instructions a step under callgrind);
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
//! * `cos` reduces `x` to `r = x - n pi/2`, `|r| <= pi/4`, as a double-double:
//!   for `|x| < 2^20` by Cody and Waite's method with pi/2 in four pieces
//!   (those of FreeBSD's `e_rem_pio2.c`), for larger `|x|` by Payne and
//!   Hanek's method ("Radian reduction for trigonometric functions", SIGNUM
//!   Newsletter 18, 1983) with 256 bits of 2/pi, in integer arithmetic. It
//!   then writes `r = k/128 + t`, `|t| <= 1/256`, and combines cos(k/128) and
//!   sin(k/128) from a double-double table with Taylor polynomials in `t`
//!   (Tang's table method). That fast evaluation is returned when Ziv's
//!   rounding test ("Fast evaluation of elementary mathematical functions
//!   with correctly rounded last bit", ACM TOMS 17, 1991), with a relative
//!   error bound of 2^-64, shows that it rounds as the exact value does;
//!   otherwise a double-double evaluation of the same sum decides.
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

/// [`exp`] for −512 < x < 512 without its range test, for a caller whose own
/// test already bounds x (a Boltzmann weight, VDBE's Eq. 7): the same bits.
/// It is `exp`'s fast path, which for |x| < 2^-54 (where `exp` answers
/// `1 + x`) gives `1 + x` too: k = 0, r = x, and x²/2 is below half an ulp
/// of x. NaN stays NaN; other x give nonsense, not undefined behaviour.
#[inline(always)]
pub(crate) fn exp_fast(x: f64) -> f64 {
    debug_assert!(x.abs() < 512.0 || x.is_nan(), "exp_fast({x})");
    let (tmp, sbits, _) = exp_reduced(x);
    let scale = f64::from_bits(sbits);
    scale + scale * tmp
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
    let idx = 2 * (ki % 128) as usize;
    let top = ki << 45;
    let tail = f64::from_bits(EXP_TAB[idx]);
    let sbits = EXP_TAB[idx + 1].wrapping_add(top);
    let r2 = r * r;
    // exp(x) = scale (1 + tail) exp(r) ~ scale + scale * (tail + exp(r) - 1).
    let tmp = tail + r + r2 * (EXP_C2 + r * EXP_C3) + r2 * r2 * (EXP_C4 + r * EXP_C5);
    (tmp, sbits, ki)
}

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

// ---- cos ----------------------------------------------------------------------

/// Below this |x|, cos x rounds to 1.
const COS_TINY: f64 = f64::from_bits(0x3e40_0000_0000_0000); // 2^-27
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
    // r = k/128 + th + rl, |th| <= 1/256 (th is exact). The rounding is in
    // 0.5..102, where `as i64` truncates as `as usize` would, in fewer
    // instructions.
    let k = ((rh * 128.0 + 0.5) as i64 as usize).min(SINCOS.len() - 1);
    let th = rh - k as f64 * (1.0 / 128.0);
    let [ch, cl, sh, sl] = SINCOS[k].map(f64::from_bits);
    let t2 = th * th;
    // 1 - cos th and sin th - th, to a relative 2^-50 or better.
    let pc = t2 * (0.5 + t2 * (-1.0 / 24.0 + t2 * (1.0 / 720.0)));
    let ps = th * t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (-1.0 / 5040.0)));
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

/// cos(k/128) and sin(k/128), k = 0..=101, as double-doubles:
/// `[cos hi, cos lo, sin hi, sin lo]` (bits).
static SINCOS: [[u64; 4]; 102] = [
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

    use super::{exp, exp_fast};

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
