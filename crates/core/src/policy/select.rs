//! Sampling helpers shared by the policies. None of them allocates: weights go
//! into a scratch buffer the policy owns.

use rand::distr::uniform::{SampleUniform, UniformSampler};
use rand::{Rng, RngExt};

use crate::math::{EXP_FAST_LIMIT, EXP_ZERO, exp, exp_fast_pair};

/// A greedy action, ties broken uniformly at random among `A*(s)` (Eq. 4).
/// Draws a random number only when there is a tie.
#[inline(always)]
pub(super) fn greedy<R: Rng + ?Sized>(values: &[f64], rng: &mut R) -> usize {
    // NaN if the first value is: then no bit is set, and `tie_break` skips
    // the NaN (its fast max saves a `maxsd`; see `max_value_fast`).
    let best = crate::agent::max_value_fast(values);
    // Up to 64 actions, one bit per action whose value is the best, set
    // without a branch (a data-dependent branch here mispredicts): a single
    // bit is the greedy action.
    if values.len() <= 64 {
        let ties = best_bits(values, best);
        if ties.is_power_of_two() {
            return ties.trailing_zeros() as usize;
        }
    }
    tie_break(values, best, rng)
}

/// One bit per value equal to `best` (bit `a` for `values[a]`), for rows of
/// at most 64 values.
///
/// On x86-64 it compares two values at a time (SSE2, which every x86-64 CPU
/// has): the same `==` (NaN equals nothing, −0 equals +0), in fewer
/// instructions than one compare and one shift per value. Elsewhere it is
/// [`best_bits_each`].
#[inline(always)]
fn best_bits(values: &[f64], best: f64) -> u64 {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE2, the one feature `best_bits_sse2` enables, is part of
        // every x86-64 target.
        unsafe { best_bits_sse2(values, best) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    best_bits_each(values, best)
}

/// [`best_bits`] in SSE2's two lanes. In a function that enables SSE2 the
/// intrinsics are safe to call (none reads or writes through a pointer);
/// Rust does not let such a function be `inline(always)`, but it is
/// inlined all the same.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
#[inline]
fn best_bits_sse2(values: &[f64], best: f64) -> u64 {
    use std::arch::x86_64::{_mm_cmpeq_pd, _mm_movemask_pd, _mm_set_pd, _mm_set1_pd};
    let best2 = _mm_set1_pd(best);
    let pairs = values.chunks_exact(2);
    let last = pairs.remainder().first().map_or(0, |&q| u64::from(q == best) << (values.len() - 1));
    pairs.enumerate().fold(last, |bits, (i, pair)| {
        let equal = _mm_movemask_pd(_mm_cmpeq_pd(_mm_set_pd(pair[1], pair[0]), best2)) as u64;
        bits | equal << (2 * i)
    })
}

/// [`best_bits`] one value at a time.
#[cfg(any(test, not(target_arch = "x86_64")))]
#[inline(always)]
fn best_bits_each(values: &[f64], best: f64) -> u64 {
    values.iter().enumerate().fold(0u64, |bits, (a, &q)| bits | (u64::from(q == best) << a))
}

/// [`greedy`] when its bits did not give the action: a tie, more than 64
/// actions, or no value equal to `best`. That is a row that starts with NaN,
/// whose `best` is NaN: the best of the other values is taken then, and if
/// every one is NaN, action 0 (the run's finiteness check reports the NaN
/// rather than a panic here).
// Inlined: a call would take the generator's address (see `uniform_below`).
#[inline(always)]
fn tie_break<R: Rng + ?Sized>(values: &[f64], best: f64, rng: &mut R) -> usize {
    let best = if best.is_nan() { crate::agent::max_value(values) } else { best };
    let mut greedy = values.iter().enumerate().filter(|&(_, &q)| q == best).map(|(a, _)| a);
    let ties = greedy.clone().count();
    let k = if ties > 1 { uniform_below(ties, rng) } else { 0 };
    greedy.nth(k).unwrap_or(0)
}

/// A uniform draw from `0..n`, `n ≥ 1`: the draws of `rng.random_range(0..n)`.
///
/// It calls `random_range`'s own sampler directly, which is inlined, where
/// `random_range` may be a call: a call that takes the generator's address
/// keeps its state out of registers for the whole step loop.
#[inline(always)]
pub(super) fn uniform_below<R: Rng + ?Sized>(n: usize, rng: &mut R) -> usize {
    <usize as SampleUniform>::Sampler::sample_single(0, n, rng).expect("a policy has at least one action")
}

/// Up to this many actions, Boltzmann weights go into an array on the stack
/// (see [`scratch`]).
pub(super) const SCRATCH: usize = 8;

/// Room for `n` weights: the first `n` of `local` when they fit, else of the
/// policy's own `buffer`. Inlined into the step loop with a constant `n`,
/// the local array lives in registers: no weight is stored and read back.
/// Max-Boltzmann, which weighs only when it explores, is slower with it and
/// keeps its buffer.
#[inline(always)]
pub(super) fn scratch<'a>(local: &'a mut [f64; SCRATCH], buffer: &'a mut [f64], n: usize) -> &'a mut [f64] {
    if n <= SCRATCH { &mut local[..n] } else { &mut buffer[..n] }
}

/// Boltzmann weights `exp((Q(s,a) − max Q)/τ)` (Eq. 5, shifted by the max so
/// no weight overflows and the greedy one is exactly 1). Returns their sum,
/// which is ≥ 1 and finite for any finite values and τ > 0.
#[inline(always)]
pub(super) fn boltzmann_weights(values: &[f64], temperature: f64, weights: &mut [f64]) -> f64 {
    let best = crate::agent::max_value(values);
    // exp(0) = 1 exactly: the greedy actions need no call to exp (and their
    // weight is 1 also where q − best is ∞ − ∞).
    let weight_of = |q: f64| if q == best { 1.0 } else { weight((q - best) / temperature) };
    let mut sum = 0.0;
    // Two actions at a time: where both arguments are in exp's fast path
    // (x ≤ 0, and above −512; NaN is not), one `exp_fast_pair` gives both
    // weights, a greedy one included. Otherwise, as at a small τ where most
    // weights underflow, each weight on its own.
    let mut weight_pairs = weights.chunks_exact_mut(2);
    let mut value_pairs = values.chunks_exact(2);
    for (w, q) in (&mut weight_pairs).zip(&mut value_pairs) {
        let x = [(q[0] - best) / temperature, (q[1] - best) / temperature];
        if (x[0] > -EXP_FAST_LIMIT) & (x[1] > -EXP_FAST_LIMIT) {
            let exp_x = exp_fast_pair(x);
            w[0] = if q[0] == best { 1.0 } else { exp_x[0] };
            w[1] = if q[1] == best { 1.0 } else { exp_x[1] };
        } else {
            w[0] = weight_of(q[0]);
            w[1] = weight_of(q[1]);
        }
        sum += w[0];
        sum += w[1];
    }
    for (w, &q) in weight_pairs.into_remainder().iter_mut().zip(value_pairs.remainder()) {
        *w = weight_of(q);
        sum += *w;
    }
    sum
}

/// `exp(x)`, `x ≤ 0`, for a Boltzmann weight: at a small temperature most
/// weights underflow, so `x ≤ EXP_ZERO` is tested before the call (in `exp`
/// that test comes after the one for its fast path).
#[inline(always)]
fn weight(x: f64) -> f64 {
    if x <= EXP_ZERO { 0.0 } else { exp(x) }
}

/// From this temperature on, every argument `(scaled − 1)/τ` of a scaled
/// weight is at least −2/τ ≥ −256: inside `exp`'s fast path (|x| < 512), with
/// room for the rounding of the quotient.
const FAST_EXP_TEMPERATURE: f64 = 1.0 / 128.0;

/// Boltzmann weights over the values scaled to [−1, 1]:
/// `2·(Q − min)/(max − min) − 1`, all equal when `max == min` (MODEL.md §2).
/// `worst_weight` is [`scaled_weight`]`(−1, temperature)`, the weight of the
/// least values.
#[inline(always)]
pub(super) fn scaled_boltzmann_weights(
    values: &[f64],
    temperature: f64,
    worst_weight: f64,
    weights: &mut [f64],
) -> f64 {
    // The weights of the other values are exp((scaled − 1)/τ) with scaled in
    // [−1, 1] (or NaN). At the temperatures in use the argument is in exp's
    // fast path, which is then called without exp's range test: the same
    // bits. At smaller ones `scaled_weight` keeps the test and the cut at
    // `EXP_ZERO`, out of the step loop.
    if temperature >= FAST_EXP_TEMPERATURE {
        weights_of_scaled(values, worst_weight, weights, |scaled| crate::math::exp_fast((scaled - 1.0) / temperature))
    } else {
        cold_scaled_boltzmann_weights(values, temperature, worst_weight, weights)
    }
}

/// [`scaled_boltzmann_weights`] below [`FAST_EXP_TEMPERATURE`].
#[cold]
#[inline(never)]
fn cold_scaled_boltzmann_weights(values: &[f64], temperature: f64, worst_weight: f64, weights: &mut [f64]) -> f64 {
    weights_of_scaled(values, worst_weight, weights, |scaled| scaled_weight(scaled, temperature))
}

/// [`scaled_boltzmann_weights`] with `weight(scaled)` the weight of a value
/// that is neither a greatest nor a least one.
#[inline(always)]
fn weights_of_scaled(values: &[f64], worst_weight: f64, weights: &mut [f64], weight: impl Fn(f64) -> f64) -> f64 {
    // Halved before subtracting, so max − min cannot overflow for finite
    // values; halving is exact (but for subnormals), so the ratio has the
    // same bits as the unhalved formula whenever that one is finite.
    let best = crate::agent::max_value(values) / 2.0;
    let worst = values.iter().copied().fold(f64::INFINITY, f64::min) / 2.0;
    let range = best - worst;
    if range == 0.0 {
        weights.fill(1.0);
        return weights.len() as f64;
    }
    // A least value scales to 2·0/range − 1 = −1 exactly, its weight is
    // `worst_weight`; but for worst = −∞, where it is ∞ − ∞ = NaN (NaN
    // equals nothing).
    let worst_key = if worst > f64::NEG_INFINITY { worst } else { f64::NAN };
    let mut sum = 0.0;
    for (w, &q) in weights.iter_mut().zip(values) {
        let half = q / 2.0;
        // Shifted by the scaled maximum, 1, as in `boltzmann_weights`. A
        // value between the least and the greatest scales into [−1, 1]:
        // worst ≤ half < best, so 0 ≤ (half − worst)/range ≤ 1 after rounding.
        *w = if half == best {
            1.0
        } else if half == worst_key {
            worst_weight
        } else {
            weight(2.0 * (half - worst) / range - 1.0)
        };
        sum += *w;
    }
    sum
}

/// The weight of a `scaled` value in [−1, 1], shifted by the scaled maximum.
#[inline(always)]
pub(super) fn scaled_weight(scaled: f64, temperature: f64) -> f64 {
    weight((scaled - 1.0) / temperature)
}

/// Draws an index with probability `weights[i] / sum`.
#[inline(always)]
pub(super) fn sample<R: Rng + ?Sized>(weights: &[f64], sum: f64, rng: &mut R) -> usize {
    let mut u = rng.random::<f64>() * sum;
    for (a, &w) in weights.iter().enumerate() {
        if u < w {
            return a;
        }
        u -= w;
    }
    // Rounding can leave u a hair above the last weight: that mass is the
    // last action's.
    weights.iter().rposition(|&w| w > 0.0).unwrap_or(weights.len() - 1)
}

/// Normalises weights into probabilities.
pub(super) fn normalise(weights: &mut [f64], sum: f64) {
    for w in weights {
        *w /= sum;
    }
}

/// Mixes an exploring distribution already in `out` with the greedy one:
/// `π = ε·explore + (1 − ε)·greedy`.
pub(super) fn mix_with_greedy(values: &[f64], epsilon: f64, out: &mut [f64]) {
    let best = crate::agent::max_value(values);
    let ties = values.iter().filter(|&&q| q == best).count() as f64;
    for (p, &q) in out.iter_mut().zip(values) {
        let greedy = if q == best { 1.0 / ties } else { 0.0 };
        *p = epsilon * *p + (1.0 - epsilon) * greedy;
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::{
        FAST_EXP_TEMPERATURE, best_bits, best_bits_each, boltzmann_weights, scaled_boltzmann_weights, scaled_weight,
    };
    use crate::agent::{max_value, max_value_fast};
    use crate::math::exp;

    /// A value of a row: mostly a few values that tie, and ±0, NaN and ±∞.
    fn value() -> impl Strategy<Value = f64> {
        prop_oneof![
            4 => (0..3u8).prop_map(f64::from),
            1 => prop_oneof![Just(0.0), Just(-0.0), Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
            1 => any::<f64>(),
        ]
    }

    proptest! {
        /// Unless the row starts with NaN, the fast max has `max_value`'s
        /// bits (a zero's sign included); if it does, it is NaN.
        #[test]
        fn the_fast_max_is_max_value_unless_the_row_starts_with_nan(
            values in prop::collection::vec(value(), 1..=9),
        ) {
            let fast = max_value_fast(&values);
            if values[0].is_nan() {
                prop_assert!(fast.is_nan());
            } else {
                prop_assert_eq!(fast.to_bits(), max_value(&values).to_bits());
            }
        }
    }

    /// By hand. Of equal values the first stays: (−0, +0) gives −0. NaN
    /// after the first value is skipped by both; a NaN first value is
    /// skipped by `max_value` only. A row of −∞ gives −∞, and so does
    /// `max_value` of a row of NaN.
    #[test]
    fn the_maxima_by_hand() {
        let nan = f64::NAN;
        assert_eq!(max_value_fast(&[-0.0, 0.0]).to_bits(), (-0.0f64).to_bits());
        assert_eq!(max_value(&[-0.0, 0.0]).to_bits(), (-0.0f64).to_bits());
        assert_eq!(max_value_fast(&[1.0, nan, 3.0, nan]), 3.0);
        assert!(max_value_fast(&[nan, 1.0, 2.0]).is_nan());
        assert_eq!(max_value(&[nan, 1.0, 2.0]), 2.0);
        assert_eq!(max_value_fast(&[f64::NEG_INFINITY; 4]), f64::NEG_INFINITY);
        assert_eq!(max_value(&[nan; 3]), f64::NEG_INFINITY);
    }

    proptest! {
        /// Both ways give the same bits, for every row width up to 64 (odd
        /// widths leave one value after the pairs) and any `best`, also one
        /// that is no value of the row.
        #[test]
        fn best_bits_are_one_compare_per_value(
            values in prop::collection::vec(value(), 1..=64),
            pick in any::<prop::sample::Index>(),
            other in value(),
            from_row in any::<bool>(),
        ) {
            let best = if from_row { values[pick.index(values.len())] } else { other };
            prop_assert_eq!(best_bits(&values, best), best_bits_each(&values, best));
        }
    }

    /// The weights and their sum by MODEL.md §2's formula, each weight with
    /// `exp`'s range test: what `scaled_boltzmann_weights` must give.
    fn formula_weights(values: &[f64], temperature: f64) -> (Vec<f64>, f64) {
        let best = values.iter().copied().fold(f64::NEG_INFINITY, |b, q| if q > b { q } else { b }) / 2.0;
        let worst = values.iter().copied().fold(f64::INFINITY, f64::min) / 2.0;
        let range = best - worst;
        let weights: Vec<f64> = values
            .iter()
            .map(|&q| match q / 2.0 {
                _ if range == 0.0 => 1.0,
                half if half == best => 1.0,
                half => scaled_weight(2.0 * (half - worst) / range - 1.0, temperature),
            })
            .collect();
        let sum = if range == 0.0 { values.len() as f64 } else { weights.iter().sum() };
        (weights, sum)
    }

    /// Whether `scaled_boltzmann_weights` gives the formula's bits.
    fn check_against_formula(values: &[f64], temperature: f64) -> Result<(), TestCaseError> {
        let mut weights = vec![0.0; values.len()];
        let worst_weight = scaled_weight(-1.0, temperature);
        let sum = scaled_boltzmann_weights(values, temperature, worst_weight, &mut weights);
        let (want, want_sum) = formula_weights(values, temperature);
        let bits = |v: &[f64]| v.iter().map(|w| w.to_bits()).collect::<Vec<_>>();
        prop_assert_eq!(bits(&weights), bits(&want), "{:?} at temperature {:e}", values, temperature);
        prop_assert_eq!(sum.to_bits(), want_sum.to_bits());
        Ok(())
    }

    proptest! {
        /// The least values' weight, computed once, has the bits of the
        /// formula that every other weight takes: for ties at the least
        /// value, ±0, ±∞ and NaN, and any temperature.
        #[test]
        fn the_least_weight_is_the_formulas(
            values in prop::collection::vec(value(), 1..=8),
            temperature in prop_oneof![Just(1.0), 1e-3f64..1e3, Just(1e-300)],
        ) {
            check_against_formula(&values, temperature)?;
        }
    }

    /// On both sides of `FAST_EXP_TEMPERATURE` every weight has the
    /// formula's bits: rows whose middle values scale to just above −1 (the
    /// least argument, about −2/τ: −256 at the edge, −2000 at τ = 0.001,
    /// where the weight is 0), to about 0 and to just below 1.
    #[test]
    fn the_weights_are_the_formulas_on_both_sides_of_the_fast_path() {
        let edge = FAST_EXP_TEMPERATURE;
        let temperatures = [edge, f64::from_bits(edge.to_bits() - 1), edge / 2.0, 1.0 / 300.0, 1e-3, 1e-5, 1.0, 50.0];
        let rows = [[0.0, 1e-12, 0.5, 1.0], [-3.0, -3.0 + 1e-9, 1.0 - 1e-15, 1.0], [2.0, 7.0, 7.0 - 1e-13, 2.5]];
        for temperature in temperatures {
            for row in &rows {
                check_against_formula(row, temperature).unwrap();
            }
        }
    }

    proptest! {
        /// Eq. 5's weights two at a time have the bits of the formula, one
        /// weight at a time with `exp`'s range test: exp((Q − max Q)/τ), 1 for
        /// a greatest value, 0 below `EXP_ZERO`. Rows of every width up to 9
        /// (odd ones leave one value after the pairs), with values far apart
        /// (arguments below −512, where one of a pair leaves the fast path),
        /// ties, ±∞ and NaN, at small and large temperatures.
        #[test]
        fn boltzmann_weights_are_the_formulas(
            values in prop::collection::vec(prop_oneof![3 => value(), 1 => -2000.0f64..0.0], 1..=9),
            temperature in prop_oneof![Just(1.0), 1e-3f64..1e3, Just(1e-300), Just(f64::INFINITY)],
        ) {
            let best = values.iter().copied().fold(f64::NEG_INFINITY, |b, q| if q > b { q } else { b });
            let want: Vec<f64> = values
                .iter()
                .map(|&q| match (q - best) / temperature {
                    _ if q == best => 1.0,
                    x if x <= crate::math::EXP_ZERO => 0.0,
                    x => exp(x),
                })
                .collect();
            let mut weights = vec![0.0; values.len()];
            let sum = boltzmann_weights(&values, temperature, &mut weights);
            let bits = |v: &[f64]| v.iter().map(|w| w.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(bits(&weights), bits(&want), "{:?} at temperature {:e}", values, temperature);
            prop_assert_eq!(sum.to_bits(), want.iter().fold(0.0, |s, w| s + w).to_bits());
        }
    }

    /// By hand: row (1, 2, 2, −0, NaN) against 2 is 0b00110; against +0 it
    /// is bit 3 alone (−0 == +0); NaN equals nothing.
    #[test]
    fn best_bits_by_hand() {
        let row = [1.0, 2.0, 2.0, -0.0, f64::NAN];
        assert_eq!(best_bits(&row, 2.0), 0b00110);
        assert_eq!(best_bits(&row, 0.0), 0b01000);
        assert_eq!(best_bits(&row, f64::NAN), 0);
    }
}
