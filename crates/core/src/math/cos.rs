//! [`cos`]: a near path without reduction for the mountain car's arguments,
//! the reduction by pi/2 (Cody-Waite, Payne-Hanek) elsewhere, Ziv's rounding
//! test and a double-double fallback.

use super::cos_tables::{
    COS_TAYLOR, INV_PIO2, PIO2_1, PIO2_2, PIO2_3, PIO2_4, PIO2_HI, PIO2_LO, PIO4, SIN_TAYLOR, SINCOS, TWO_OVER_PI,
};
use super::exp::EXP_SHIFT;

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
/// included) are correctly rounded: see the [module documentation](crate::math).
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

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;

    use super::{COS_NEAR, COS_TINY, SINCOS, cos, cos_near, cos_reducing};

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
