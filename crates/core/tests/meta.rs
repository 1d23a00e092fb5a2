//! Learned λ and α (docs/MODEL.md §7) against hand-computed numbers: the
//! state-dependent λ(s′), the per-pair α, REC-segment's boundaries and the
//! normalised advantage; then their invariants as properties.
//!
//! The hand scenarios use γ = 0.5 and values that are short binary
//! fractions, so the arithmetic in the comments is exact in f64.

use std::num::NonZeroU64;

use proptest::prelude::*;
use rec_lambda::agent::{QLambda, QLambdaParams, Transition};
use rec_lambda::control::{
    Advantage, Fixed, GaussianReinforce, ParameterControl, RecBounds, RecGlobal, RecLocal, RecParams, RecSegment,
    SlotControl, StepFeedback,
};
use rec_lambda::env::{CrawlingRobot, Environment, Step};
use rec_lambda::policy::{EpsilonGreedy, ParameterScale};
use rec_lambda::run::{Learner, run_rng};

const TOL: f64 = 1e-12;

fn close(actual: f64, expected: f64, what: &str) {
    assert!((actual - expected).abs() <= TOL, "{what}: expected {expected}, got {actual}");
}

fn tr(state: usize, action: usize, reward: f64, next_state: usize) -> Transition {
    Transition { state, action, reward, next_state, terminal: false }
}

/// 4 states × 2 actions, γ = 0.5, Θ = 0.001; λ and α come with each step.
fn agent() -> QLambda {
    let mut params = QLambdaParams::new(0.5, 0.5, 0.5).unwrap();
    params.trace_threshold = 0.001;
    QLambda::new(4, 2, params).unwrap()
}

fn no_update(_: usize, _: f64) {}

/// Two traced pairs, then a step into a state with another λ: its λ decays
/// both (the λ of the state being entered, λ(s′) of the earlier steps).
///
/// α = 0.5 throughout; Q ≡ 0, so every action is greedy (ties count).
/// Step A: (0,0), λ(s0) = 0.3 (no earlier traces to decay), r = 4, s′ = 1.
///   Δ = 4 + 0.5·0 − 0 = 4; Q(0,0) += 0.5·4·1 = 2; e(0,0) = 1.
/// Step B: (1,1), λ(s1) = 0.5: e(0,0) decays by γλ = 0.25 → 0.25; e(1,1) = 1.
///   r = 0, s′ = 2: Δ = 0 + 0.5·max Q(2,·) − 0 = 0: nothing changes.
/// Step C: (2,0), λ(s2) = 1: both decay by γλ = 0.5 → e(0,0) = 0.125,
///   e(1,1) = 0.5; e(2,0) = 1. r = 0, s′ = 0: Δ = 0.5·max Q(0,·) − 0 = 1.
///   Q(0,0) += 0.5·1·0.125 = 0.0625 → 2.0625
///   Q(1,1) += 0.5·1·0.5   = 0.25
///   Q(2,0) += 0.5·1·1     = 0.5
/// With λ = 0.5 at step C instead, e(0,0) would be 0.0625 and Q(0,0) 2.03125.
#[test]
fn the_lambda_of_the_entered_state_decays_every_earlier_trace() {
    let mut q = agent();
    assert_eq!(q.learn(&tr(0, 0, 4.0, 1), 0.3, 0.5, no_update), 4.0);
    assert_eq!(q.learn(&tr(1, 1, 0.0, 2), 0.5, 0.5, no_update), 0.0);
    close(q.traces().trace(0), 0.25, "e(0,0), decayed by step B's λ");
    close(q.traces().trace(3), 1.0, "e(1,1) as step B set it (its decay waits for the next step)");
    assert_eq!(q.learn(&tr(2, 0, 0.0, 0), 1.0, 0.5, no_update), 1.0);
    close(q.traces().trace(0), 0.125, "e(0,0) = 1 · 0.25 · 0.5");
    close(q.traces().trace(3), 0.5, "e(1,1) = 1 · 0.5");
    close(q.traces().trace(4), 1.0, "e(2,0)");
    close(q.value(0, 0), 2.0625, "Q(0,0)");
    close(q.value(1, 1), 0.25, "Q(1,1)");
    close(q.value(2, 0), 0.5, "Q(2,0)");

    // The same three steps with λ = 0.5 at step C: another Q(0,0).
    let mut other = agent();
    other.learn(&tr(0, 0, 4.0, 1), 0.3, 0.5, no_update);
    other.learn(&tr(1, 1, 0.0, 2), 0.5, 0.5, no_update);
    other.learn(&tr(2, 0, 0.0, 0), 0.5, 0.5, no_update);
    close(other.value(0, 0), 2.03125, "Q(0,0) with λ(s2) = 0.5: 2 + 0.5·1·0.0625");
}

/// Each traced pair is updated with the α of its last visit.
///
/// λ = 1 throughout (γλ = 0.5).
/// Step A: (0,0) with α = 0.5, r = 4, s′ = 1: Δ = 4; Q(0,0) = 0.5·4 = 2.
/// Step B: (1,1) with α = 0.25, r = 2, s′ = 2: e(0,0) → 0.5, e(1,1) = 1;
///   Δ = 2 + 0.5·0 − 0 = 2.
///   Q(0,0) += 0.5 (its α) · 2 · 0.5 = 0.5 → 2.5   (0.25 with the step's α)
///   Q(1,1) += 0.25 · 2 · 1         = 0.5
/// VDBE's Eq. 7 sees each change: (s0, 0.5) and (s1, 0.5).
/// Step C: (0,0) again with α = 0.125 (Q(0,·) = [2.5, 0]: greedy), r = 0,
///   s′ = 3: Δ = 0 + 0 − 2.5 = −2.5; e(1,1) → 0.5, e(0,0) = 1, its α now
///   0.125: Q(0,0) += 0.125·(−2.5)·1 = −0.3125 → 2.1875;
///   Q(1,1) += 0.25·(−2.5)·0.5 = −0.3125 → 0.1875.
/// Step D: an exploratory action, in the test body.
#[test]
fn each_traced_pair_learns_with_the_alpha_of_its_last_visit() {
    let mut q = agent();
    q.learn(&tr(0, 0, 4.0, 1), 1.0, 0.5, no_update);
    close(q.value(0, 0), 2.0, "Q(0,0) after A");
    let mut changes = Vec::new();
    assert_eq!(q.learn(&tr(1, 1, 2.0, 2), 1.0, 0.25, |s, c| changes.push((s, c))), 2.0);
    close(q.value(0, 0), 2.5, "Q(0,0) with its own α 0.5");
    close(q.value(1, 1), 0.5, "Q(1,1) with α 0.25");
    changes.sort_by_key(|a| a.0);
    assert_eq!(changes, [(0, 0.5), (1, 0.5)], "Eq. 7 sees each pair's change");
    let alpha_of = |q: &QLambda, pair: usize| q.traces().entries().iter().find(|e| e.pair == pair).map(|e| e.alpha);
    assert_eq!((alpha_of(&q, 0), alpha_of(&q, 3)), (Some(0.5), Some(0.25)));

    assert_eq!(q.learn(&tr(0, 0, 0.0, 3), 1.0, 0.125, no_update), -2.5);
    assert_eq!(alpha_of(&q, 0), Some(0.125), "a revisit tags the pair with the new α");
    close(q.value(0, 0), 2.1875, "Q(0,0) = 2.5 − 0.125·2.5");
    close(q.value(1, 1), 0.1875, "Q(1,1) = 0.5 − 0.25·2.5·0.5");

    // An exploratory step updates only its pair, with the step's α, and cuts
    // the traces: (0,1) has Q = 0 < max Q(0,·) = 2.1875. r = 1, s′ = 3:
    // Δ = 1 + 0.5·0 − 0 = 1; Q(0,1) += 0.75·1 = 0.75.
    q.learn(&tr(0, 1, 1.0, 3), 1.0, 0.75, no_update);
    close(q.value(0, 1), 0.75, "Q(0,1)");
    close(q.value(1, 1), 0.1875, "Q(1,1) untouched");
    assert!(q.traces().is_empty());
}

fn feedback(reward: f64) -> StepFeedback {
    StepFeedback { reward, next_value: None, gamma: 1.0 }
}

fn segment(steps: u64) -> RecSegment {
    let params = RecParams::defaults(ParameterScale::Linear, 0.1);
    RecSegment::new(ParameterScale::Linear, params, NonZeroU64::new(steps).unwrap())
}

/// Segments of 3 steps, REC step size β = 0.1, μ₀ = 0.5, σ₀ = 0.5, ρ̄₀ = 0.
/// Segment 1 draws θ₁ at its first step and holds it for three; its mean
/// reward ρ = (1 + 2 + 6)/3 = 3 then moves
///   ρ̄ = 0 + 0.1·(3 − 0) = 0.3 and μ = 0.5 + 0.1·3·(θ₁ − 0.5),
/// before segment 2's first step draws θ₂ from the new Gaussian. The
/// segment runs across an episode boundary: episodes do not cut it.
#[test]
fn a_segment_holds_its_theta_and_learns_from_its_mean_reward_at_its_end() {
    let mut rec = segment(3);
    let mut rng = run_rng(7, 0, 0);
    rec.observe_step(0, &feedback(100.0)); // before any draw: ignored
    let theta1 = rec.parameter(0, &mut rng);
    let after_draw = rng.clone();
    rec.observe_step(0, &feedback(1.0));
    assert_eq!(rec.parameter(1, &mut rng), theta1);
    rec.observe_step(1, &feedback(2.0));
    rec.end_episode(-50.0); // a return does not enter a segment's learning
    rec.begin_episode(&mut rng);
    assert_eq!(rec.parameter(2, &mut rng), theta1);
    assert_eq!(rng, after_draw, "no draw inside a segment");
    assert_eq!(rec.learner().baseline(), 0.0, "no update before the segment ends");
    rec.observe_step(2, &feedback(6.0));
    close(rec.learner().baseline(), 0.3, "ρ̄ = 0.1·3");
    close(rec.learner().mu(), (0.5 + 0.3 * (theta1 - 0.5)).clamp(0.0, 1.0), "μ = 0.5 + 0.1·3·(θ₁ − 0.5)");
    let mut expected = *rec.learner();
    let mut probe = rng.clone();
    let theta2 = rec.parameter(3, &mut rng);
    assert_eq!(theta2, expected.draw(&mut probe), "segment 2 draws from the updated Gaussian");
    assert_ne!(theta2, theta1);
    expected.update(theta2, 0.0);
    for _ in 0..3 {
        rec.observe_step(3, &feedback(0.0));
    }
    assert_eq!(rec.learner(), &expected);
}

fn unit_bounds() -> RecBounds {
    RecBounds { theta_min: 0.0, theta_max: 1.0, sigma_min: 0.001, sigma_max: 5.0 }
}

/// The normalised advantage, β = 0.1, c = 3, from μ = 0.5, σ = 0.5, ρ̄ = 0, v = 0.
/// 1. θ = 0.7, ρ = 2: δ = 2; v = 0 + 0.1·(4 − 0) = 0.4; δ/√v = 3.162… → A = 3
///    (clipped); μ = 0.5 + 0.1·3·0.2 = 0.56; z = 0.2/0.5 = 0.4,
///    σ = 0.5·exp(0.1·3·(0.16 − 1)) = 0.5·exp(−0.252) = 0.388622369034473;
///    ρ̄ = 0.2.
/// 2. θ = 0.3, ρ = 0.2: δ = 0; v = 0.4 + 0.1·(0 − 0.4) = 0.36; A = 0: μ, σ
///    and ρ̄ stay.
/// 3. θ = 0.4, ρ = 1.2: δ = 1; v = 0.36 + 0.1·(1 − 0.36) = 0.424;
///    A = 1/√0.424 = 1.535737792…; μ = 0.56 + 0.1·A·(−0.16) = 0.535428195327;
///    z = −0.16/σ = −0.41171…, σ = σ·exp(0.1·A·(z² − 1)) = 0.342087295425;
///    ρ̄ = 0.2 + 0.1 = 0.3.
#[test]
fn the_normalised_advantage_by_hand() {
    let mut g =
        GaussianReinforce::new(0.5, 0.5, unit_bounds(), 0.1).with_advantage(Advantage::Normalized { clip: 3.0 });
    g.update(0.7, 2.0);
    close(g.variance(), 0.4, "v");
    close(g.mu(), 0.56, "μ");
    close(g.sigma(), 0.5 * (-0.252f64).exp(), "σ");
    close(g.sigma(), 0.388622369034473, "σ, the number");
    close(g.baseline(), 0.2, "ρ̄");
    let before = g;
    g.update(0.3, 0.2);
    close(g.variance(), 0.36, "v");
    assert_eq!((g.mu(), g.sigma(), g.baseline()), (before.mu(), before.sigma(), before.baseline()));
    g.update(0.4, 1.2);
    close(g.variance(), 0.424, "v");
    close(g.mu(), 0.535428195327, "μ");
    assert!((g.sigma() - 0.342087295425).abs() < 1e-11, "σ = {}", g.sigma());
    close(g.baseline(), 0.3, "ρ̄");
}

/// Under the raw advantage the same first step moves μ by the advantage
/// itself: μ = 0.5 + 0.1·2·0.2 = 0.54 (the paper's Eq. 9).
#[test]
fn the_raw_advantage_is_the_papers() {
    let mut g = GaussianReinforce::new(0.5, 0.5, unit_bounds(), 0.1);
    g.update(0.7, 2.0);
    close(g.mu(), 0.54, "μ");
    assert_eq!(g.variance(), 0.0, "raw keeps no variance");
}

/// The crawler's rewards times `scale`.
struct Scaled {
    env: CrawlingRobot,
    scale: f64,
}

impl Environment for Scaled {
    fn num_states(&self) -> usize {
        self.env.num_states()
    }
    fn num_actions(&self) -> usize {
        self.env.num_actions()
    }
    fn reset<R: rand::Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        self.env.reset(rng)
    }
    fn step<R: rand::Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        let step = self.env.step(action, rng);
        Step { reward: step.reward * self.scale, ..step }
    }
}

/// Which control a slot gets in the properties.
#[derive(Debug, Clone, Copy)]
enum Kind {
    Fixed,
    Local,
    Global,
    Segment,
}

fn kind() -> impl Strategy<Value = Kind> {
    prop_oneof![Just(Kind::Fixed), Just(Kind::Local), Just(Kind::Global), Just(Kind::Segment)]
}

/// A slot under `kind` for λ (linear, θ ∈ [0, 1]) or α (log, θ ∈ [ln 0.001, 0]).
fn slot(kind: Kind, lambda: bool, advantage: Advantage, sigma_init: f64) -> SlotControl {
    let (scale, bounds, mu_init, fixed) = if lambda {
        (ParameterScale::Linear, unit_bounds(), 0.5, 0.9)
    } else {
        let bounds = RecBounds { theta_min: 0.001f64.ln(), theta_max: 0.0, sigma_min: 0.001, sigma_max: 5.0 };
        (ParameterScale::Log, bounds, 0.1f64.ln(), 0.5)
    };
    let mut params = RecParams::defaults(scale, 0.1);
    params.bounds = bounds;
    params.mu_init = mu_init;
    params.sigma_init = sigma_init;
    params.advantage = advantage;
    let params = params.validated().unwrap();
    match kind {
        Kind::Fixed => SlotControl::Fixed(Fixed::new(fixed)),
        Kind::Local => SlotControl::Local(RecLocal::new(25, scale, params)),
        Kind::Global => SlotControl::Global(RecGlobal::new(scale, params)),
        Kind::Segment => SlotControl::Segment(RecSegment::new(scale, params, NonZeroU64::new(25).unwrap())),
    }
}

type SlotLearner = Learner<EpsilonGreedy, SlotControl, SlotControl, SlotControl>;

/// REC-local ε-greedy on the robot (25 states, 4 actions) with λ and α in
/// the given slots.
fn learner(lambda: Kind, alpha: Kind, advantage: Advantage, sigma_init: f64) -> SlotLearner {
    let agent = QLambda::new(25, 4, QLambdaParams::new(0.5, 0.95, 0.9).unwrap()).unwrap();
    let mut exploration = RecParams::defaults(ParameterScale::Linear, 0.5);
    exploration.advantage = advantage;
    let exploration = SlotControl::Local(RecLocal::new(25, ParameterScale::Linear, exploration));
    Learner::new(agent, EpsilonGreedy::new(4), exploration)
        .unwrap()
        .with_lambda_control(slot(lambda, true, advantage, sigma_init))
        .unwrap()
        .with_alpha_control(slot(alpha, false, advantage, sigma_init))
        .unwrap()
}

/// Runs `episodes` episodes of `steps` steps on the robot with rewards ×
/// `scale` (deterministic when `noise` is 0), calling `seen` with every
/// step's λ and α.
fn drive(
    learner: &mut SlotLearner,
    scale: f64,
    noise: f64,
    seed: u64,
    episodes: u64,
    steps: u64,
    mut seen: impl FnMut(&SlotLearner, f64, f64),
) {
    let mut env = Scaled { env: CrawlingRobot::new(noise), scale };
    let mut rng = run_rng(seed, 0, 0);
    for _ in 0..episodes {
        let mut state = env.reset(&mut rng);
        learner.begin_episode(&mut rng);
        let mut episode_return = 0.0;
        for _ in 0..steps {
            let action = learner.act(state, &mut rng);
            let p = learner.step_parameters().expect("act began a step");
            seen(learner, p.lambda, p.alpha);
            let step = env.step(action, &mut rng);
            learner.learn(&Transition {
                state,
                action,
                reward: step.reward,
                next_state: step.state,
                terminal: step.terminal,
            });
            episode_return += step.reward;
            state = step.state;
        }
        learner.end_episode(episode_return);
    }
}

/// μ and σ of every Gaussian a slot holds.
fn gaussians(control: &SlotControl) -> Vec<GaussianReinforce> {
    match control {
        SlotControl::Fixed(_) => Vec::new(),
        SlotControl::Local(c) => c.learners().to_vec(),
        SlotControl::Global(c) => vec![*c.learner()],
        SlotControl::Segment(c) => vec![*c.learner()],
    }
}

fn within(g: &GaussianReinforce, b: RecBounds) -> bool {
    (b.theta_min..=b.theta_max).contains(&g.mu()) && (b.sigma_min..=b.sigma_max).contains(&g.sigma())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Whatever the slots' controls, σ₀ and advantage scaling, and however
    /// large the rewards: every λ drawn is in [0, 1], every α in (0, 1], and
    /// every Gaussian keeps μ and σ within their bounds.
    #[test]
    fn drawn_lambda_and_alpha_stay_in_range(
        lambda in kind(),
        alpha in kind(),
        normalized in any::<bool>(),
        sigma_init in 0.001f64..5.0,
        scale in prop_oneof![Just(1.0), Just(1e4), Just(-1e4)],
        seed in 0u64..1000,
    ) {
        let advantage = if normalized { Advantage::Normalized { clip: 3.0 } } else { Advantage::Raw };
        let mut l = learner(lambda, alpha, advantage, sigma_init);
        let mut bad = None;
        drive(&mut l, scale, 1.0, seed, 4, 150, |_, lambda, alpha| {
            if !((0.0..=1.0).contains(&lambda) && alpha > 0.0 && alpha <= 1.0) && bad.is_none() {
                bad = Some((lambda, alpha));
            }
        });
        prop_assert_eq!(bad, None);
        let alpha_bounds = RecBounds { theta_min: 0.001f64.ln(), theta_max: 0.0, sigma_min: 0.001, sigma_max: 5.0 };
        prop_assert!(gaussians(&l.lambda_control).iter().all(|g| within(g, unit_bounds())));
        prop_assert!(gaussians(&l.alpha_control).iter().all(|g| within(g, alpha_bounds)));
    }

    /// Under the normalised advantage, a deterministic robot whose rewards
    /// are 128 times larger gives the same sequence of λ and α (and so of
    /// actions), bit for bit: REC sees δ/√v, which does not change. A power
    /// of two scales every Q, δ, ρ and v exactly (and √v by 128), so no
    /// rounding differs either; with ×100 a rounding can tip a tie between
    /// two actions, and a few seeds in a thousand part ways.
    #[test]
    fn normalised_advantage_is_invariant_to_the_reward_scale(
        lambda in kind(),
        alpha in kind(),
        seed in 0u64..1000,
    ) {
        let advantage = Advantage::Normalized { clip: 3.0 };
        let trajectory = |scale: f64| {
            let mut l = learner(lambda, alpha, advantage, 0.5);
            let mut thetas = Vec::new();
            drive(&mut l, scale, 0.0, seed, 3, 200, |_, lambda, alpha| thetas.push((lambda, alpha)));
            thetas
        };
        let (one, scaled) = (trajectory(1.0), trajectory(128.0));
        prop_assert_eq!(one.len(), scaled.len());
        for (i, (a, b)) in one.iter().zip(&scaled).enumerate() {
            prop_assert!(a.0.to_bits() == b.0.to_bits() && a.1.to_bits() == b.1.to_bits(),
                "step {}: λ, α = {:?} with rewards ×1, {:?} with ×128", i, a, b);
        }
    }
}

/// The raw advantage is not scale invariant: the same run with rewards ×100
/// gives other λ draws (which is why the normalised one exists).
#[test]
fn raw_advantage_depends_on_the_reward_scale() {
    let trajectory = |scale: f64| {
        let mut l = learner(Kind::Global, Kind::Fixed, Advantage::Raw, 0.5);
        let mut lambdas = Vec::new();
        drive(&mut l, scale, 0.0, 3, 3, 200, |_, lambda, _| lambdas.push(lambda));
        lambdas
    };
    assert_ne!(trajectory(1.0), trajectory(100.0));
}

/// Fixed λ and α held in run-time slots (as when the other slot learns)
/// give the fixed learner's Q table to the bit.
#[test]
fn fixed_values_in_run_time_slots_give_the_same_bits() {
    let run = |mut learner: Learner<EpsilonGreedy, RecLocal, SlotControl, SlotControl>| {
        let mut robot = CrawlingRobot::new(1.0);
        let mut rng = run_rng(5, 1, 2);
        learner.run_continuing(&mut robot, 3000, &mut rng, |_, _| {}).unwrap();
        learner.agent.table().to_vec()
    };
    let agent = QLambda::new(25, 4, QLambdaParams::new(0.5, 0.95, 0.9).unwrap()).unwrap();
    let rec = RecLocal::new(25, ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.5));
    let fixed = Learner::new(agent.clone(), EpsilonGreedy::new(4), rec.clone()).unwrap();
    let mut robot = CrawlingRobot::new(1.0);
    let mut rng = run_rng(5, 1, 2);
    let mut reference = fixed.clone();
    reference.run_continuing(&mut robot, 3000, &mut rng, |_, _| {}).unwrap();
    let slots = fixed
        .with_lambda_control(SlotControl::Fixed(Fixed::new(0.9)))
        .unwrap()
        .with_alpha_control(SlotControl::Fixed(Fixed::new(0.5)))
        .unwrap();
    assert_eq!(run(slots), reference.agent.table());
}

/// A learned α slot lists each pair with the α drawn at its visit, so the
/// traced pairs carry different α (per-pair α, docs/MODEL.md §7). The step
/// loop credits each with its own (only a `Fixed` α slot lets it multiply
/// by one α·Δ), as `act`/`learn` do: 2000 steps of REC-local α by both leave
/// the same bits, with lists of several α along the way.
#[test]
fn the_loop_credits_each_traced_pair_with_its_own_alpha() {
    let mut looped = learner(Kind::Fixed, Kind::Local, Advantage::Raw, 0.5);
    let mut driven = looped.clone();
    let mut robot = CrawlingRobot::new(1.0);
    let mut rng = run_rng(9, 0, 0);
    let mut mixed_lists = 0;
    looped
        .run_continuing_observed(&mut robot.clone(), 2000, &mut rng, |_, _, l| {
            let entries = l.agent.traces().entries();
            mixed_lists += usize::from(entries.iter().any(|e| e.alpha != entries[0].alpha));
        })
        .unwrap();
    assert!(mixed_lists > 100, "only {mixed_lists} steps had pairs of several α");

    let mut rng2 = run_rng(9, 0, 0);
    let mut state = robot.reset(&mut rng2);
    driven.begin_episode(&mut rng2);
    for _ in 0..2000 {
        let action = driven.act(state, &mut rng2);
        let step = robot.step(action, &mut rng2);
        driven.learn(&tr(state, action, step.reward, step.state));
        state = step.state;
    }
    let bits = |l: &SlotLearner| l.agent.table().iter().map(|q| q.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&looped), bits(&driven));
    assert_eq!(format!("{looped:?}"), format!("{driven:?}"));
}
