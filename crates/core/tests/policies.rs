//! The four action-selection policies against MODEL.md §2 (Eq. 4-7), with
//! probabilities computed by hand, VDBE's Eq. 7 by hand, property tests and a
//! seeded frequency check.

use proptest::prelude::*;
use rec_lambda::agent::{QLambda, QLambdaParams, Transition};
use rec_lambda::control::Fixed;
use rec_lambda::env::{Environment, Step};
use rec_lambda::policy::{EpsilonGreedy, MaxBoltzmann, ParameterScale, Policy, Softmax, VdbeSoftmax};
use rec_lambda::run::{Learner, run_rng};

const E: f64 = std::f64::consts::E;

fn probs<P: Policy>(p: &P, values: &[f64], state: usize, parameter: f64) -> Vec<f64> {
    let mut out = vec![f64::NAN; values.len()];
    p.probabilities(values, state, parameter, &mut out);
    out
}

fn assert_probs(actual: &[f64], expected: &[f64], tol: f64, what: &str) {
    assert_eq!(actual.len(), expected.len());
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!((a - e).abs() <= tol, "{what}: π[{i}] expected {e}, got {a}; all: {actual:?}");
    }
}

// ---------------------------------------------------------------------------
// Hand-computed probabilities
// ---------------------------------------------------------------------------

/// Eq. 4, ε = 0.2, Q = [1, 3, 3, 0]: A* = {1, 2}.
/// π = ε/|A| = 0.05 everywhere, plus (1 − ε)/|A*| = 0.4 on actions 1 and 2:
/// [0.05, 0.45, 0.45, 0.05].
#[test]
fn epsilon_greedy_eq4_with_ties() {
    let p = EpsilonGreedy::new(4);
    assert_eq!(p.scale(), ParameterScale::Linear);
    assert_probs(&probs(&p, &[1.0, 3.0, 3.0, 0.0], 0, 0.2), &[0.05, 0.45, 0.45, 0.05], 1e-15, "ε-greedy");
    // ε = 1: uniform; ε = 0: all mass on the (single) greedy action.
    assert_probs(&probs(&p, &[1.0, 3.0, 3.0, 0.0], 0, 1.0), &[0.25; 4], 1e-15, "ε = 1");
    assert_probs(&probs(&p, &[1.0, 3.0, 2.0, 0.0], 0, 0.0), &[0.0, 1.0, 0.0, 0.0], 0.0, "ε = 0");
}

/// Eq. 5, τ = 0.5, Q = [0, 1, 2]: weights exp(Q/τ) = [1, e², e⁴]
///   e² = 7.38905610, e⁴ = 54.59815003, sum = 62.98720613
///   π = [0.015876240, 0.117310428, 0.866813332]
/// Shifting all values by +1000 must not change anything (and must not overflow).
#[test]
fn softmax_eq5_by_hand() {
    let p = Softmax::new(3);
    assert_eq!(p.scale(), ParameterScale::Log);
    let want = [0.015876239976466765, 0.11731042782619837, 0.8668133321973348];
    let sum = 1.0 + E.powi(2) + E.powi(4);
    assert_probs(&want, &[1.0 / sum, E.powi(2) / sum, E.powi(4) / sum], 1e-15, "hand numbers");
    assert_probs(&probs(&p, &[0.0, 1.0, 2.0], 0, 0.5), &want, 1e-12, "softmax τ = 0.5");
    assert_probs(&probs(&p, &[1000.0, 1001.0, 1002.0], 0, 0.5), &want, 1e-12, "softmax shifted");
    // τ = 1 on two actions with equal values: 1/2 each.
    assert_probs(&probs(&Softmax::new(2), &[-3.0, -3.0], 0, 1.0), &[0.5, 0.5], 1e-15, "softmax ties");
}

/// MBE, ε = 0.4, τ = 1, Q = [−3, 5, 1]:
///   scaled 2·(Q − min)/(max − min) − 1 with min = −3, max = 5, range 8:
///   [−1, 1, 2·4/8 − 1 = 0]
///   Boltzmann: [e⁻¹, e, 1] / (e⁻¹ + e + 1) = [0.090030573, 0.665240956, 0.244728471]
///   π = 0.4·Boltzmann + 0.6·[0, 1, 0] = [0.036012229, 0.866096382, 0.097891388]
#[test]
fn max_boltzmann_scaled_by_hand() {
    let p = MaxBoltzmann::new(3, 1.0).unwrap();
    assert_eq!(p.scale(), ParameterScale::Linear);
    let s = 1.0 / E + E + 1.0;
    let boltz = [1.0 / E / s, E / s, 1.0 / s];
    let want = [0.4 * boltz[0], 0.4 * boltz[1] + 0.6, 0.4 * boltz[2]];
    assert_probs(&want, &[0.03601222926815219, 0.8660963823099288, 0.09789138842191908], 1e-15, "hand");
    assert_probs(&probs(&p, &[-3.0, 5.0, 1.0], 0, 0.4), &want, 1e-12, "MBE");
    // Scaling makes MBE invariant to affine maps of Q with positive slope:
    // Q' = 100·Q + 7 = [−293, 507, 107] gives the same π.
    assert_probs(&probs(&p, &[-293.0, 507.0, 107.0], 0, 0.4), &want, 1e-12, "MBE affine");
}

/// MBE's temperature is configurable: τ = 2, same Q and ε:
///   Boltzmann over scaled/2 = [−0.5, 0.5, 0]:
///   [e^−0.5, e^0.5, 1]/(e^−0.5 + e^0.5 + 1) = [0.186323723, 0.506480391, 0.307195886]
///   π = [0.074529489, 0.802592156, 0.122878354]
#[test]
fn max_boltzmann_temperature_is_used() {
    let p = MaxBoltzmann::new(3, 2.0).unwrap();
    let want = [0.07452948929033903, 0.8025921564222617, 0.12287835428739938];
    assert_probs(&probs(&p, &[-3.0, 5.0, 1.0], 0, 0.4), &want, 1e-12, "MBE τ = 2");
}

/// MBE with tied maxima, ε = 0.5, Q = [2, 2, −2]: scaled [1, 1, −1];
///   Boltzmann [e, e, e⁻¹]/(2e + e⁻¹) = [0.468310531, 0.468310531, 0.063378938]
///   greedy part 0.5·[1/2, 1/2, 0]
///   π = [0.484155265, 0.484155265, 0.031689469]
/// And max == min: Q = [7, 7, 7, 7] → all equally likely (no 0/0).
#[test]
fn max_boltzmann_ties_and_max_equals_min() {
    let p = MaxBoltzmann::new(3, 1.0).unwrap();
    let want = [0.4841552654167406, 0.4841552654167406, 0.03168946916651882];
    assert_probs(&probs(&p, &[2.0, 2.0, -2.0], 0, 0.5), &want, 1e-12, "MBE ties");
    let p4 = MaxBoltzmann::new(4, 1.0).unwrap();
    for eps in [0.0, 0.3, 1.0] {
        assert_probs(&probs(&p4, &[7.0; 4], 0, eps), &[0.25; 4], 1e-15, "MBE max == min");
    }
    let v4 = VdbeSoftmax::new(1, 4, 1.0).unwrap();
    assert_probs(&probs(&v4, &[-1.5; 4], 0, 1.0), &[0.25; 4], 1e-15, "VDBE max == min");
}

/// VDBE-Softmax uses its own ε(s), not the parameter (φ).
/// VdbeSoftmax::new(3 states, 3 actions, τ = 1): δ = 1/3, ε ≡ 1.
/// observe_value_change(1, 0, φ): ε(1) = 1 + (1/3)·(1 − e⁰ − 1) = 2/3.
/// State 0 (ε = 1), Q = [−3, 5, 1]: π = Boltzmann = [0.090030573, 0.665240956, 0.244728471].
/// State 1 (ε = 2/3): π = (2/3)·Boltzmann + (1/3)·[0, 1, 0]
///   = [0.060020382, 0.776827304, 0.163152314]
#[test]
fn vdbe_softmax_uses_per_state_epsilon() {
    let mut p = VdbeSoftmax::new(3, 3, 1.0).unwrap();
    assert_eq!(p.scale(), ParameterScale::Log);
    let q = [-3.0, 5.0, 1.0];
    let boltz = [0.09003057317038046, 0.6652409557748219, 0.24472847105479767];
    for phi in [0.01, 1.0, 123.0] {
        assert_probs(&probs(&p, &q, 0, phi), &boltz, 1e-12, "VDBE ε(0) = 1");
    }
    p.observe_value_change(1, 0.0, 1.0);
    assert!((p.epsilon(1) - 2.0 / 3.0).abs() < 1e-15, "ε(1) = {}", p.epsilon(1));
    assert_eq!(p.epsilon(0), 1.0);
    assert_eq!(p.epsilon(2), 1.0);
    let want = [0.06002038211358697, 0.7768273038498812, 0.16315231403653177];
    for phi in [0.01, 1.0, 123.0] {
        assert_probs(&probs(&p, &q, 1, phi), &want, 1e-12, "VDBE ε(1) = 2/3");
        assert_probs(&probs(&p, &q, 0, phi), &boltz, 1e-12, "VDBE ε(0) still 1");
    }
}

// ---------------------------------------------------------------------------
// VDBE update, Eq. 7
// ---------------------------------------------------------------------------

/// Eq. 7 with |A| = 4 (δ = 0.25):
/// First, change −0.6, φ = 0.3: |c|/φ = 2, f = 1 − e⁻² = 0.864664717
///    ε(0) = 1 + 0.25·(0.864664717 − 1) = 0.966166179
/// Then, change 0.15, φ = 0.5: |c|/φ = 0.3, f = 1 − e^−0.3 = 0.259181779
///    ε(0) = 0.966166179 + 0.25·(0.259181779 − 0.966166179) = 0.789420079
/// State 1 is untouched (ε = 1).
#[test]
fn vdbe_eq7_through_observe_value_change() {
    let mut p = VdbeSoftmax::new(2, 4, 1.0).unwrap();
    assert_eq!(p.epsilons(), &[1.0, 1.0]);
    p.observe_value_change(0, -0.6, 0.3);
    assert!((p.epsilon(0) - 0.9661661791908468).abs() < 1e-12, "ε(0) = {}", p.epsilon(0));
    assert!((p.epsilon(0) - (1.0 - 0.25 * (-2.0f64).exp())).abs() < 1e-15);
    p.observe_value_change(0, 0.15, 0.5);
    assert!((p.epsilon(0) - 0.7894200792227056).abs() < 1e-12, "ε(0) = {}", p.epsilon(0));
    assert_eq!(p.epsilon(1), 1.0);
}

/// Eq. 7 driven by a real Q(λ) greedy step with two traced entries.
/// QLambda(3 states, 2 actions, α = 0.5, γ = 0.5, λ = 0.75 → γλ = 0.375);
/// VdbeSoftmax(3, 2): δ = 0.5; φ = 0.25.
/// Step 1: (s0,a0), r = 1, s' = 1: greedy (tie), Δ = 1, change 0.5·1·1 = 0.5.
///   ε(0) = 1 + 0.5·(1 − e^(−0.5/0.25) − 1) = 1 − 0.5·e⁻² = 0.932332358
///   e(0,0) → 0.375
/// Step 2: (s1,a1), r = 2, s' = 2: greedy (tie), Δ = 2 + 0.5·0 − 0 = 2.
///   entry (0,0), e = 0.375: change 0.5·2·0.375 = 0.375, |c|/φ = 1.5
///     f = 1 − e^−1.5 = 0.776869840
///     ε(0) = 0.932332358 + 0.5·(0.776869840 − 0.932332358) = 0.854601099
///   entry (1,1), e = 1: change 0.5·2·1 = 1, |c|/φ = 4
///     ε(1) = 1 − 0.5·e⁻⁴ = 0.990842181
///   ε(2) stays 1.
#[test]
fn vdbe_eq7_through_a_q_lambda_greedy_step_with_two_traces() {
    let mut agent = QLambda::new(3, 2, QLambdaParams::new(0.5, 0.5, 0.75).unwrap()).unwrap();
    let mut p = VdbeSoftmax::new(3, 2, 1.0).unwrap();
    let phi = 0.25;
    let t1 = Transition { state: 0, action: 0, reward: 1.0, next_state: 1, terminal: false };
    agent.learn(&t1, 0.75, 0.5, |s, c| p.observe_value_change(s, c, phi));
    assert!((p.epsilon(0) - 0.9323323583816936).abs() < 1e-12, "ε(0) = {}", p.epsilon(0));
    let t2 = Transition { state: 1, action: 1, reward: 2.0, next_state: 2, terminal: false };
    agent.learn(&t2, 0.75, 0.5, |s, c| p.observe_value_change(s, c, phi));
    assert!((p.epsilon(0) - 0.854601099116632).abs() < 1e-12, "ε(0) = {}", p.epsilon(0));
    assert!((p.epsilon(1) - 0.9908421805556329).abs() < 1e-12, "ε(1) = {}", p.epsilon(1));
    assert_eq!(p.epsilon(2), 1.0);
}

/// A two-state task: every action pays 1 and leads to state 1; never ends.
struct AlwaysOne {
    state: usize,
}

impl Environment for AlwaysOne {
    fn num_states(&self) -> usize {
        2
    }
    fn num_actions(&self) -> usize {
        2
    }
    fn reset<R: rand::Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
        self.state = 0;
        0
    }
    fn step<R: rand::Rng + ?Sized>(&mut self, _action: usize, _rng: &mut R) -> Step {
        self.state = 1;
        Step { state: 1, reward: 1.0, terminal: false }
    }
}

/// The same Eq. 7 chain through the Learner, which must pass the step's
/// parameter (φ = 0.5 from Fixed) to VDBE. α = 0.5, γ = 0.8, λ = 0.5
/// (γλ = 0.4), |A| = 2 (δ = 0.5). Whatever actions are drawn, both steps are
/// greedy (all values of the visited state are 0 = tie).
/// Step 1 from s0: Δ = 1, change 0.5, |c|/φ = 1:
///   ε(0) = 1 − 0.5·e⁻¹ = 0.816060279
/// Step 2 from s1 (Q(1,·) ≡ 0): Δ = 1 + 0.8·0 − 0 = 1;
///   entry (0,·) e = 0.4: change 0.2, |c|/φ = 0.4, f = 1 − e^−0.4 = 0.329679954
///     ε(0) = 0.816060279 + 0.5·(0.329679954 − 0.816060279) = 0.572870117
///   entry (1,·) e = 1: change 0.5: ε(1) = 1 − 0.5·e⁻¹ = 0.816060279
#[test]
fn vdbe_eq7_through_the_learner_uses_the_step_parameter_as_phi() {
    let agent = QLambda::new(2, 2, QLambdaParams::new(0.5, 0.8, 0.5).unwrap()).unwrap();
    let mut learner = Learner::new(agent, VdbeSoftmax::new(2, 2, 1.0).unwrap(), Fixed::new(0.5)).unwrap();
    let mut env = AlwaysOne { state: 0 };
    let mut rng = run_rng(9, 9, 9);
    learner.run_continuing(&mut env, 1, &mut rng, |_, _| {}).unwrap();
    assert!((learner.policy.epsilon(0) - 0.8160602794142788).abs() < 1e-12, "ε(0) = {}", learner.policy.epsilon(0));
    assert_eq!(learner.policy.epsilon(1), 1.0);
    // Continue from state 1 with one more step, driven from outside.
    let action = learner.act(1, &mut rng);
    assert_eq!(learner.step_parameters().map(|p| p.exploration), Some(0.5), "φ of the step");
    let step = env.step(action, &mut rng);
    learner.learn(&Transition { state: 1, action, reward: step.reward, next_state: step.state, terminal: false });
    assert!((learner.policy.epsilon(0) - 0.5728701166893198).abs() < 1e-12, "ε(0) = {}", learner.policy.epsilon(0));
    assert!((learner.policy.epsilon(1) - 0.8160602794142788).abs() < 1e-12, "ε(1) = {}", learner.policy.epsilon(1));
}

/// A policy of a user's own that listens to the value changes: by the
/// trait's default (`OBSERVES_VALUE_CHANGES`) the learner tells it of them.
/// One action, so every step is greedy.
#[derive(Default)]
struct Listening {
    changes: Vec<(usize, f64)>,
}

impl Policy for Listening {
    type Scale = rec_lambda::policy::LinearScale;
    fn num_actions(&self) -> usize {
        1
    }
    fn select<R: rand::Rng + ?Sized>(
        &mut self,
        _values: &[f64],
        _state: usize,
        _parameter: f64,
        _rng: &mut R,
    ) -> usize {
        0
    }
    fn probabilities(&self, _values: &[f64], _state: usize, _parameter: f64, out: &mut [f64]) {
        out.fill(1.0);
    }
    fn observe_value_change(&mut self, state: usize, value_change: f64, _parameter: f64) {
        self.changes.push((state, value_change));
    }
}

/// Through the learner, a listening policy sees the changes one by one and
/// in their order, as `QLambda::learn` reports them: over the chain
/// 0 → 1 → 2 → 3 → 0 with reward 1, α = 0.5, γ = 1, λ = 0.5 (γλ = 0.5),
/// the steps hand over 1, 2, 3 and 4 changes (pairs, and one alone).
///   Step 1: Δ = 1, e(0) = 1: change 0.5.
///   Step 2: Δ = 1 + 0 − 0 = 1, e(0) = 0.5, e(1) = 1: changes 0.25, 0.5.
///   Step 3: Δ = 1, e = 0.25, 0.5, 1: changes 0.125, 0.25, 0.5.
///   Step 4 from 3 to 0: Δ = 1 + Q(0) − Q(3) = 1 + (0.5 + 0.25 + 0.125) − 0
///     = 1.875; e = 0.125, 0.25, 0.5, 1: changes 0.5·1.875·e = 0.1171875,
///     0.234375, 0.46875, 0.9375.
#[test]
fn a_listening_policy_hears_every_change_in_order() {
    let params = QLambdaParams::new(0.5, 1.0, 0.5).unwrap();
    let mut learner = Learner::new(QLambda::new(4, 1, params).unwrap(), Listening::default(), Fixed::new(0.5)).unwrap();
    let mut agent = QLambda::new(4, 1, params).unwrap();
    let mut reported = Vec::new();
    let mut rng = run_rng(1, 2, 3);
    for state in 0..4 {
        let action = learner.act(state, &mut rng);
        let t = Transition { state, action, reward: 1.0, next_state: (state + 1) % 4, terminal: false };
        learner.learn(&t);
        agent.learn(&t, 0.5, 0.5, |s, c| reported.push((s, c)));
    }
    let want = [
        (0, 0.5),
        (0, 0.25),
        (1, 0.5),
        (0, 0.125),
        (1, 0.25),
        (2, 0.5),
        (0, 0.1171875),
        (1, 0.234375),
        (2, 0.46875),
        (3, 0.9375),
    ];
    assert_eq!(reported, want);
    assert_eq!(learner.policy.changes, want);
}

// ---------------------------------------------------------------------------
// Property tests
// ---------------------------------------------------------------------------

fn q_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0f64..10.0,
        2 => (-3i32..=3).prop_map(f64::from), // many ties
        1 => -1e300f64..1e300,
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(0.0),
    ]
}

fn q_vector() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(q_value(), 1..12)
}

fn check_distribution(p: &[f64], what: &str) -> Result<(), TestCaseError> {
    let mut sum = 0.0;
    for &x in p {
        prop_assert!(x.is_finite() && x >= 0.0, "{}: bad probability {} in {:?}", what, x, p);
        sum += x;
    }
    prop_assert!((sum - 1.0).abs() <= 1e-12, "{}: sum {} of {:?}", what, sum, p);
    Ok(())
}

fn is_greedy(values: &[f64], a: usize) -> bool {
    let m = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    values[a] == m
}

/// A row with no value to compare (every one NaN, which the run's
/// finiteness check then reports) gives action 0 and draws no tie-break;
/// so does a NaN beside a best value, which it cannot tie.
#[test]
fn greedy_ignores_nan_values() {
    use rand::RngExt;
    let mut policy = EpsilonGreedy::new(70);
    for (values, want) in [
        (vec![f64::NAN; 3], 0),
        (vec![f64::NAN, 2.0, f64::NAN], 1),
        (vec![f64::NAN, 2.0, f64::NAN, 1.0], 1),
        ((0..70).map(|a| if a == 67 { 1.0 } else { f64::NAN }).collect(), 67),
    ] {
        let (mut rng, mut reference) = (run_rng(7, 0, 0), run_rng(7, 0, 0));
        assert_eq!(policy.select(&values, 0, 0.0, &mut rng), want, "{values:?}");
        let _xi: f64 = reference.random();
        assert_eq!(rng, reference, "only ξ is drawn");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Eq. 7 has the bits of its formula, `ε + δ·(1 − exp(−|c|/φ) − ε)`,
    /// for changes and φ of any size: also where the exp is skipped, as its
    /// result cannot matter (|c|/φ ≥ 37.5), and at |c|/φ = ∞.
    #[test]
    fn vdbe_eq7_has_the_bits_of_its_formula(
        changes in prop::collection::vec(
            prop_oneof![
                3 => -50.0f64..50.0,
                1 => Just(0.0),
                1 => Just(-0.0),
                1 => proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL,
            ],
            1..40,
        ),
        log_phi in -40.0f64..10.0,
    ) {
        let phi = log_phi.exp();
        let mut p = VdbeSoftmax::new(1, 4, 1.0).unwrap();
        let mut want = 1.0f64;
        for &c in &changes {
            p.observe_value_change(0, c, phi);
            want += 0.25 * (1.0 - rec_lambda::math::exp(-c.abs() / phi) - want);
            prop_assert_eq!(p.epsilon(0).to_bits(), want.to_bits(), "change {:e}, φ {:e}", c, phi);
        }
    }

    /// Softmax's action is the walk of Eq. 5's weights with one uniform
    /// draw, whether its weights fit the stack array (≤ 8 actions) or go
    /// to its buffer.
    #[test]
    fn softmax_select_walks_the_weights(values in prop::collection::vec(q_value(), 1..20), log_tau in -3.0f64..=3.0, seed in any::<u64>()) {
        use rand::RngExt;
        let tau = log_tau.exp();
        let best = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let weights: Vec<f64> = values.iter().map(|&q| if q == best { 1.0 } else { rec_lambda::math::exp((q - best) / tau) }).collect();
        let sum: f64 = weights.iter().sum();
        let mut reference = run_rng(seed, 0, 0);
        let mut u = reference.random::<f64>() * sum;
        let mut want = weights.iter().rposition(|&w| w > 0.0).unwrap();
        for (a, &w) in weights.iter().enumerate() {
            if u < w {
                want = a;
                break;
            }
            u -= w;
        }
        let mut rng = run_rng(seed, 0, 0);
        prop_assert_eq!(Softmax::new(values.len()).select(&values, 0, tau, &mut rng), want);
        prop_assert_eq!(rng, reference);
    }

    /// ε-Greedy's draws are `random_range`'s, as they were before it called
    /// the sampler directly: ξ, then `random_range(0..n)` when exploring
    /// (ε = 1), or `random_range(0..ties)` among the greedy actions (ε = 0).
    #[test]
    fn epsilon_greedy_draws_are_random_ranges(n in 1usize..100, ties in 1usize..100, seed in any::<u64>()) {
        use rand::RngExt;
        let ties = ties.min(n);
        // The last `ties` actions share the best value.
        let values: Vec<f64> = (0..n).map(|a| if a + ties >= n { 1.0 } else { 0.0 }).collect();
        let mut policy = EpsilonGreedy::new(n);

        let (mut rng, mut reference) = (run_rng(seed, 0, 0), run_rng(seed, 0, 0));
        let explored = policy.select(&values, 0, 1.0, &mut rng);
        let _xi: f64 = reference.random();
        prop_assert_eq!(explored, reference.random_range(0..n));
        prop_assert_eq!(rng.clone(), reference.clone(), "the same draws when exploring");

        let greedy = policy.select(&values, 0, 0.0, &mut rng);
        let _xi: f64 = reference.random();
        let k = if ties > 1 { reference.random_range(0..ties) } else { 0 };
        prop_assert_eq!(greedy, n - ties + k);
        prop_assert_eq!(rng, reference, "the same draws when greedy");
    }

    #[test]
    fn probabilities_are_a_distribution_and_select_is_in_range(
        values in q_vector(),
        epsilon in 0.0f64..=1.0,
        log_tau in -5.0f64..=5.0,
        vdbe_changes in prop::collection::vec((-1e3f64..1e3, -5.0f64..=5.0), 0..4),
        seed in any::<u64>(),
    ) {
        let n = values.len();
        let tau = log_tau.exp();
        let mut rng = run_rng(seed, 0, 0);
        let mut out = vec![f64::NAN; n];

        let mut eg = EpsilonGreedy::new(n);
        eg.probabilities(&values, 0, epsilon, &mut out);
        check_distribution(&out, "ε-greedy")?;
        prop_assert!(eg.select(&values, 0, epsilon, &mut rng) < n);

        let mut sm = Softmax::new(n);
        sm.probabilities(&values, 0, tau, &mut out);
        check_distribution(&out, "softmax")?;
        prop_assert!(sm.select(&values, 0, tau, &mut rng) < n);

        let mut mbe = MaxBoltzmann::new(n, tau).unwrap();
        mbe.probabilities(&values, 0, epsilon, &mut out);
        check_distribution(&out, "MBE")?;
        prop_assert!(mbe.select(&values, 0, epsilon, &mut rng) < n);

        let mut vdbe = VdbeSoftmax::new(2, n, 1.0).unwrap();
        for &(change, log_phi) in &vdbe_changes {
            vdbe.observe_value_change(1, change, log_phi.exp());
        }
        prop_assert!((0.0..=1.0).contains(&vdbe.epsilon(1)), "ε(1) = {}", vdbe.epsilon(1));
        for s in 0..2 {
            vdbe.probabilities(&values, s, tau, &mut out);
            check_distribution(&out, "VDBE-Softmax")?;
            prop_assert!(vdbe.select(&values, s, tau, &mut rng) < n);
        }
    }

    /// ε = 0: ε-greedy and MBE always pick a greedy action, and their
    /// probabilities put all mass on A*(s), spread evenly.
    #[test]
    fn epsilon_zero_is_greedy(values in q_vector(), seed in any::<u64>()) {
        let n = values.len();
        let mut rng = run_rng(seed, 1, 0);
        let mut eg = EpsilonGreedy::new(n);
        let mut mbe = MaxBoltzmann::new(n, 1.0).unwrap();
        for _ in 0..20 {
            let a = eg.select(&values, 0, 0.0, &mut rng);
            prop_assert!(is_greedy(&values, a), "ε-greedy picked {} in {:?}", a, values);
            let a = mbe.select(&values, 0, 0.0, &mut rng);
            prop_assert!(is_greedy(&values, a), "MBE picked {} in {:?}", a, values);
        }
        let ties = (0..n).filter(|&a| is_greedy(&values, a)).count() as f64;
        let mut out = vec![f64::NAN; n];
        for which in 0..2 {
            if which == 0 { eg.probabilities(&values, 0, 0.0, &mut out) } else { mbe.probabilities(&values, 0, 0.0, &mut out) }
            for (a, &p) in out.iter().enumerate() {
                let want = if is_greedy(&values, a) { 1.0 / ties } else { 0.0 };
                prop_assert!((p - want).abs() <= 1e-15, "π[{}] = {} want {} for {:?}", a, p, want, values);
            }
        }
    }
}

/// Extreme but finite values: Q = [f64::MAX, −f64::MAX] (max − min overflows
/// to +∞ in the [−1,1] scaling of MODEL.md §2). Probabilities must still be a
/// distribution for every policy.
#[test]
fn probabilities_finite_for_extreme_finite_values() {
    let values = [f64::MAX, -f64::MAX, 0.0];
    let mut failures = Vec::new();
    let mut check = |out: &[f64], what: &str| {
        let sum: f64 = out.iter().sum();
        if !(out.iter().all(|p| p.is_finite() && *p >= 0.0) && (sum - 1.0).abs() <= 1e-12) {
            failures.push(format!("{what}: {out:?}"));
        }
    };
    let mut out = [f64::NAN; 3];
    EpsilonGreedy::new(3).probabilities(&values, 0, 0.5, &mut out);
    check(&out, "ε-greedy");
    Softmax::new(3).probabilities(&values, 0, 1.0, &mut out);
    check(&out, "softmax");
    MaxBoltzmann::new(3, 1.0).unwrap().probabilities(&values, 0, 0.5, &mut out);
    check(&out, "MBE");
    VdbeSoftmax::new(1, 3, 1.0).unwrap().probabilities(&values, 0, 1.0, &mut out);
    check(&out, "VDBE-Softmax");
    assert!(failures.is_empty(), "Q = {values:?}: {failures:?}");
}

// ---------------------------------------------------------------------------
// Seeded frequency check
// ---------------------------------------------------------------------------

fn frequencies_match<P: Policy>(mut policy: P, values: &[f64], state: usize, parameter: f64, seed: u64, what: &str) {
    const DRAWS: usize = 200_000;
    let n = values.len();
    let mut rng = run_rng(seed, 77, 0);
    let mut counts = vec![0usize; n];
    for _ in 0..DRAWS {
        counts[policy.select(values, state, parameter, &mut rng)] += 1;
    }
    let p = probs(&policy, values, state, parameter);
    for a in 0..n {
        let freq = counts[a] as f64 / DRAWS as f64;
        // 5 standard errors of a binomial proportion; p = 0 must never be drawn.
        let se = (p[a] * (1.0 - p[a]) / DRAWS as f64).sqrt();
        assert!(
            (freq - p[a]).abs() <= 5.0 * se + 1e-12,
            "{what}: action {a}: freq {freq} vs π {} (5 SE = {})",
            p[a],
            5.0 * se
        );
    }
}

#[test]
fn select_frequencies_match_probabilities() {
    let values = [0.5, 2.0, 2.0, -1.0];
    frequencies_match(EpsilonGreedy::new(4), &values, 0, 0.3, 1, "ε-greedy ε = 0.3");
    frequencies_match(EpsilonGreedy::new(4), &values, 0, 0.0, 2, "ε-greedy ε = 0 (tie break)");
    frequencies_match(Softmax::new(4), &values, 0, 0.7, 3, "softmax τ = 0.7");
    frequencies_match(MaxBoltzmann::new(4, 1.0).unwrap(), &values, 0, 0.6, 4, "MBE ε = 0.6");
    let mut vdbe = VdbeSoftmax::new(2, 4, 1.0).unwrap();
    vdbe.observe_value_change(1, 0.1, 1.0); // ε(1) = 1 + ¼·(1 − e^−0.1 − 1) ≈ 0.7738
    frequencies_match(vdbe.clone(), &values, 1, 1.0, 5, "VDBE-Softmax ε(1) ≈ 0.77");
    frequencies_match(vdbe, &values, 0, 1.0, 6, "VDBE-Softmax ε(0) = 1");
}
