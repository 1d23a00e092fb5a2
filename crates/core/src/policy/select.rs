//! Sampling helpers shared by the policies. None of them allocates: weights go
//! into a scratch buffer the policy owns.

use rand::distr::uniform::{SampleUniform, UniformSampler};
use rand::{Rng, RngExt};

use crate::math::{EXP_ZERO, exp};

/// A greedy action, ties broken uniformly at random among `A*(s)` (Eq. 4).
/// Draws a random number only when there is a tie.
#[inline(always)]
pub(super) fn greedy<R: Rng + ?Sized>(values: &[f64], rng: &mut R) -> usize {
    let best = crate::agent::max_value(values);
    // Up to 64 actions, one bit per action whose value is the best, set
    // without a branch (a data-dependent branch here mispredicts): a single
    // bit is the greedy action.
    if values.len() <= 64 {
        let ties = values.iter().enumerate().fold(0u64, |ties, (a, &q)| ties | (u64::from(q == best) << a));
        if ties.is_power_of_two() {
            return ties.trailing_zeros() as usize;
        }
    }
    tie_break(values, best, rng)
}

/// [`greedy`] when its bits did not give the action: a tie, more than 64
/// actions, or no value equal to `best` (every one NaN: then action 0, and
/// the run's finiteness check reports the NaN rather than a panic here).
// Inlined: a call would take the generator's address (see `uniform_below`).
#[inline(always)]
fn tie_break<R: Rng + ?Sized>(values: &[f64], best: f64, rng: &mut R) -> usize {
    let mut greedy = values.iter().enumerate().filter(|&(_, &q)| q == best).map(|(a, _)| a);
    let ties = greedy.clone().count();
    let k = if ties > 1 { uniform_below(ties, rng) } else { 0 };
    greedy.nth(k).unwrap_or(0)
}

/// A uniform draw from `0..n`, `n ≥ 1`: the draws of `rng.random_range(0..n)`.
///
/// It calls `random_range`'s own sampler directly, which is inlined, where
/// `random_range` may be a call: a call that takes the generator's address
/// keeps its state out of registers for the whole step loop (about 15
/// instructions a step on the robot).
#[inline(always)]
pub(super) fn uniform_below<R: Rng + ?Sized>(n: usize, rng: &mut R) -> usize {
    <usize as SampleUniform>::Sampler::sample_single(0, n, rng).expect("a policy has at least one action")
}

/// Up to this many actions, Boltzmann weights go into an array on the stack
/// (see [`scratch`]).
pub(super) const SCRATCH: usize = 8;

/// Room for `n` weights: the first `n` of `local` when they fit, else of the
/// policy's own `buffer`. Inlined into the step loop with a constant `n`,
/// the local array lives in registers: no weight is stored and read back
/// (on the robot, about 13 instructions a Softmax step). Max-Boltzmann,
/// which weighs only when it explores, measured worse with it (406 → 419)
/// and keeps its buffer.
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
    let mut sum = 0.0;
    for (w, &q) in weights.iter_mut().zip(values) {
        // exp(0) = 1 exactly: the greedy actions need no call to exp.
        *w = if q == best { 1.0 } else { weight((q - best) / temperature) };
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

/// Boltzmann weights over the values scaled to [−1, 1]:
/// `2·(Q − min)/(max − min) − 1`, all equal when `max == min` (MODEL.md §2).
#[inline(always)]
pub(super) fn scaled_boltzmann_weights(values: &[f64], temperature: f64, weights: &mut [f64]) -> f64 {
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
    let mut sum = 0.0;
    for (w, &q) in weights.iter_mut().zip(values) {
        let half = q / 2.0;
        // Shifted by the scaled maximum, 1, as in `boltzmann_weights`.
        *w = if half == best {
            1.0
        } else {
            let scaled = 2.0 * (half - worst) / range - 1.0;
            weight((scaled - 1.0) / temperature)
        };
        sum += *w;
    }
    sum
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
