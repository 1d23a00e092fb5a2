//! The learner's parameter slots, its step split into `act` and `learn`, and
//! the constructors that refuse inconsistent parts (docs/MODEL.md §1, §3),
//! with hand-computed numbers.
//!
//! The hand-built scenarios use γ = 0.5 and short binary fractions, so the
//! arithmetic in the comments is exact in f64.

mod chain;
use chain::Chain;

use std::cell::RefCell;
use std::rc::Rc;

use proptest::prelude::*;
use rand::Rng;
use rec_lambda::ParameterError;
use rec_lambda::agent::{QLambda, QLambdaParams, Transition};
use rec_lambda::control::{Fixed, ParameterControl, RecGlobal, RecLocal, RecParams};
use rec_lambda::env::{
    CrawlingRobot, Environment, FixedActions, MOUNTAIN_CAR_BINS, MountainCar, Step, Tabular, TwoGoalMountainCar,
};
use rec_lambda::experiment::PolicyKind;
use rec_lambda::policy::{
    EpsilonGreedy, LinearScale, LogScale, MaxBoltzmann, ParameterScale, Policy, Scale, Softmax, VdbeSoftmax,
};
use rec_lambda::run::{Component, Learner, LearnerError, RunRng, StepParameters, run_rng};

fn tr(state: usize, action: usize, reward: f64, next_state: usize, terminal: bool) -> Transition {
    Transition { state, action, reward, next_state, terminal }
}

fn robot_params() -> QLambdaParams {
    QLambdaParams::new(0.5, 0.95, 0.9).unwrap()
}

fn linear_rec(states: usize) -> RecLocal {
    RecLocal::new(states, ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.5))
}

fn log_rec(states: usize) -> RecLocal {
    RecLocal::new(states, ParameterScale::Log, RecParams::defaults(ParameterScale::Log, 0.5))
}

/// What a binding writes to drive a learner from outside: reset, begin the
/// episode, then act, the environment's step, learn. Returns the rewards.
fn drive<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl, E: Environment>(
    learner: &mut Learner<P, C, L, A>,
    env: &mut E,
    steps: u64,
    rng: &mut RunRng,
) -> Vec<f64> {
    let mut state = env.reset(rng);
    learner.begin_episode(rng);
    let mut rewards = Vec::new();
    for _ in 0..steps {
        let action = learner.act(state, rng);
        let step = env.step(action, rng);
        learner.learn(&tr(state, action, step.reward, step.state, step.terminal));
        rewards.push(step.reward);
        state = step.state;
    }
    rewards
}

/// Asserts two learners are in the same state, bit for bit: the Q tables by
/// their bits, everything else (traces, ε(s), μ, σ, ρ̄) by its `Debug` form,
/// which prints every f64 so that it reads back to the same bits.
fn assert_same<P: Policy + std::fmt::Debug, C: ParameterControl + std::fmt::Debug>(
    a: &Learner<P, C>,
    b: &Learner<P, C>,
) {
    let bits = |l: &Learner<P, C>| l.agent.table().iter().map(|q| q.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(a), bits(b), "Q tables differ");
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}

// ---------------------------------------------------------------------------
// act + learn is the step
// ---------------------------------------------------------------------------

/// Chain (one action, so every step is greedy and nothing is drawn), α = 0.5,
/// γ = 0.5, λ = 1 (γλ = 0.5), ε fixed at 0:
///   s0: Δ = 1 + 0.5·0 − 0 = 1, α·Δ = 0.5: Q0 = 0.5; e0 = 1.
///   s1: e0 decays to 0.5; Δ = 2 + 0.5·0 − 0 = 2, α·Δ = 1: Q0 += 1·0.5 → 1, Q1 = 1.
///   s2 (terminal): e0 → 0.25, e1 → 0.5; Δ = 4 − 0 = 4, α·Δ = 2: Q0 += 2·0.25 → 1.5,
///   Q1 += 2·0.5 → 2, Q2 = 2; the list holds 0.25, 0.5, 1 (the next step would
///   decay them first).
/// The same by act/learn as by run_episode.
#[test]
fn act_and_learn_give_the_hand_computed_episode_of_run_episode() {
    let params = QLambdaParams::new(0.5, 0.5, 1.0).unwrap();
    let mut env = Chain::new(1);
    let mut learner = Learner::for_env(&env, params, EpsilonGreedy::new(1), Fixed::new(0.0)).unwrap();
    let mut rng = run_rng(3, 0, 0);
    let mut state = env.reset(&mut rng);
    learner.begin_episode(&mut rng);
    let mut episode_return = 0.0;
    loop {
        let action = learner.act(state, &mut rng);
        assert_eq!(learner.step_parameters(), Some(StepParameters { exploration: 0.0, lambda: 1.0, alpha: 0.5 }));
        let step = env.step(action, &mut rng);
        learner.learn(&tr(state, action, step.reward, step.state, step.terminal));
        assert_eq!(learner.step_parameters(), None, "learn finishes the step");
        episode_return += step.reward;
        if step.terminal {
            break;
        }
        state = step.state;
    }
    learner.end_episode(episode_return);
    assert_eq!(episode_return, 7.0);
    assert_eq!(&learner.agent.table()[..3], &[1.5, 2.0, 2.0]);
    let traces: Vec<f64> = learner.agent.traces().entries().iter().map(|e| e.trace).collect();
    assert_eq!(traces, [0.25, 0.5, 1.0]);

    let mut looped = Learner::for_env(&env, params, EpsilonGreedy::new(1), Fixed::new(0.0)).unwrap();
    let mut rng2 = run_rng(3, 0, 0);
    let episode = looped.run_episode(&mut env, 100, &mut rng2).unwrap();
    assert_eq!((episode.episode_return, episode.length), (7.0, 3));
    assert_same(&learner, &looped);
    assert_eq!(rng.next_u64(), rng2.next_u64(), "the same draws");
}

/// A seeded sequence on the robot with everything that draws or learns
/// per step: VDBE-Softmax (Eq. 7 from each change) under REC-local (Eq. 8,
/// ρ after the update). 2000 steps by act/learn and by run_continuing leave
/// the same bits everywhere and the generator at the same point.
#[test]
fn act_and_learn_equal_run_continuing_for_a_seeded_sequence() {
    let mut robot = CrawlingRobot::new(1.0);
    let build = |robot: &CrawlingRobot| {
        Learner::for_env(robot, robot_params(), VdbeSoftmax::new(25, 4, 1.0).unwrap(), log_rec(25)).unwrap()
    };
    let mut driven = build(&robot);
    let mut rng = run_rng(12, 34, 56);
    let rewards = drive(&mut driven, &mut robot.clone(), 2000, &mut rng);

    let mut looped = build(&robot);
    let mut rng2 = run_rng(12, 34, 56);
    let mut looped_rewards = Vec::new();
    looped.run_continuing(&mut robot, 2000, &mut rng2, |_, r| looped_rewards.push(r)).unwrap();

    assert_eq!(
        rewards.iter().map(|r| r.to_bits()).collect::<Vec<_>>(),
        looped_rewards.iter().map(|r| r.to_bits()).collect::<Vec<_>>()
    );
    assert_same(&driven, &looped);
    assert_eq!(rng.next_u64(), rng2.next_u64(), "the same number of draws");
    assert!(driven.agent.table().iter().any(|&q| q != 0.0), "it learned something");
}

/// Episodes by act/learn with begin_episode after the reset and end_episode
/// with the return equal run_episode: the mountain car's random start and
/// REC-global's θ per episode are drawn in the same order.
#[test]
fn act_and_learn_equal_run_episode_with_rec_global() {
    let mut car = Tabular::grid(MountainCar::new(), &MOUNTAIN_CAR_BINS).unwrap();
    let params = QLambdaParams::new(0.5, 1.0, 0.9).unwrap();
    let rec = RecGlobal::new(ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.5));
    let mut driven = Learner::for_env(&car, params, MaxBoltzmann::new(3, 1.0).unwrap(), rec.clone()).unwrap();
    let mut looped = driven.clone();
    let (mut rng, mut rng2) = (run_rng(7, 7, 7), run_rng(7, 7, 7));
    for _ in 0..4 {
        let mut state = car.reset(&mut rng);
        driven.begin_episode(&mut rng);
        let (mut episode_return, mut length) = (0.0, 0);
        while length < 150 {
            let action = driven.act(state, &mut rng);
            let step = car.step(action, &mut rng);
            driven.learn(&tr(state, action, step.reward, step.state, step.terminal));
            episode_return += step.reward;
            length += 1;
            if step.terminal {
                break;
            }
            state = step.state;
        }
        driven.end_episode(episode_return);
        let episode = looped.run_episode(&mut car, 150, &mut rng2).unwrap();
        assert_eq!((episode.episode_return.to_bits(), episode.length), (episode_return.to_bits(), length));
    }
    assert_same(&driven, &looped);
    assert_eq!(rng.next_u64(), rng2.next_u64());
}

// ---------------------------------------------------------------------------
// The slots
// ---------------------------------------------------------------------------

/// QLambda::learn uses the λ and α it is given, not those of its parameters
/// (α = 0.5, λ = 0.75 here), on two traced pairs. Given λ = 0.5, α = 0.25,
/// γ = 0.5 (γλ = 0.25), 3 states × 2 actions, Q ≡ 0:
///   (s0,a0), r = 4, s' = 1: tie → greedy. Δ = 4 + 0.5·0 − 0 = 4.
///     Q(0,0) += 0.25·4·1 = 1; e(0,0) = 1.
///   (s1,a1), r = 2, s' = 2: tie → greedy. e(0,0) decays to 0.25 first.
///     Δ = 2 + 0.5·0 − 0 = 2, α·Δ = 0.5.
///     Q(0,0) += 0.5·0.25 = 0.125 → 1.125; Q(1,1) += 0.5·1 = 0.5.
///     The list holds e(0,0) = 0.25, e(1,1) = 1, undecayed until the next step.
/// (With the parameters' λ, α the first step alone would give Q(0,0) = 2.)
#[test]
fn learn_uses_the_given_lambda_and_alpha_on_two_traced_pairs() {
    let params = QLambdaParams::new(0.5, 0.5, 0.75).unwrap();
    let mut agent = QLambda::new(3, 2, params).unwrap();
    let mut changes = Vec::new();
    assert_eq!(agent.learn(&tr(0, 0, 4.0, 1, false), 0.5, 0.25, |s, c| changes.push((s, c))), 4.0);
    assert_eq!(agent.value(0, 0), 1.0);
    assert_eq!(agent.learn(&tr(1, 1, 2.0, 2, false), 0.5, 0.25, |s, c| changes.push((s, c))), 2.0);
    assert_eq!(agent.value(0, 0), 1.125);
    assert_eq!(agent.value(1, 1), 0.5);
    assert_eq!(agent.traces().len(), 2);
    assert_eq!(agent.traces().trace(0), 0.25, "e(0,0)");
    assert_eq!(agent.traces().trace(3), 1.0, "e(1,1)");
    assert_eq!(changes, [(0, 1.0), (0, 0.125), (1, 0.5)], "α·Δ·e of every credited pair");
    assert_eq!(agent.params(), &params, "the parameters are untouched");
}

/// Slots configured to λ = 1, α = 0.25 on a learner whose parameters say
/// λ = 0, α = 0.5; Chain with one action, γ = 0.5 (γλ = 0.5):
///   s0: Δ = 1, α·Δ = 0.25: Q0 = 0.25; e0 → 0.5.
///   s1: Δ = 2 + 0.5·0 − 0 = 2, α·Δ = 0.5: Q0 += 0.5·0.5 → 0.5, Q1 = 0.5;
///   e0 → 0.25, e1 → 0.5.
///   s2 (terminal): Δ = 4, α·Δ = 1: Q0 += 0.25 → 0.75, Q1 += 0.5 → 1, Q2 = 1.
/// (The parameters' λ = 0, α = 0.5 would give Q = 0.5, 1, 2.)
#[test]
fn configured_slots_set_the_step_lambda_and_alpha() {
    let params = QLambdaParams::new(0.5, 0.5, 0.0).unwrap();
    let mut env = Chain::new(1);
    let learner = Learner::for_env(&env, params, EpsilonGreedy::new(1), Fixed::new(0.0)).unwrap();
    let mut learner =
        learner.with_lambda_control(Fixed::new(1.0)).unwrap().with_alpha_control(Fixed::new(0.25)).unwrap();
    let mut rng = run_rng(1, 1, 1);
    learner.run_episode(&mut env, 10, &mut rng).unwrap();
    assert_eq!(&learner.agent.table()[..3], &[0.75, 1.0, 1.0]);

    let mut fixed = Learner::for_env(&env, params, EpsilonGreedy::new(1), Fixed::new(0.0)).unwrap();
    fixed.run_episode(&mut env, 10, &mut rng).unwrap();
    assert_eq!(&fixed.agent.table()[..3], &[0.5, 1.0, 2.0], "the fixed slots: the parameters' λ and α");
}

/// A control, policy or environment that logs when it is asked (and draws
/// one number, as a drawing control would).
#[derive(Debug, Clone)]
struct Logged<T> {
    inner: T,
    name: &'static str,
    log: Rc<RefCell<Vec<&'static str>>>,
}

impl<T> Logged<T> {
    fn note<R: Rng + ?Sized>(&self, rng: &mut R) {
        self.log.borrow_mut().push(self.name);
        rng.next_u64();
    }
}

impl<T: ParameterControl> ParameterControl for Logged<T> {
    fn begin_episode<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        self.log.borrow_mut().push(self.name);
        self.inner.begin_episode(rng);
    }
    fn parameter<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> f64 {
        self.note(rng);
        self.inner.parameter(state, rng)
    }
    fn value_range(&self) -> (f64, f64) {
        self.inner.value_range()
    }
}

impl<T: Policy> Policy for Logged<T> {
    type Scale = T::Scale;
    fn num_actions(&self) -> usize {
        self.inner.num_actions()
    }
    fn select<R: Rng + ?Sized>(&mut self, values: &[f64], state: usize, parameter: f64, rng: &mut R) -> usize {
        self.note(rng);
        self.inner.select(values, state, parameter, rng)
    }
    fn probabilities(&self, values: &[f64], state: usize, parameter: f64, out: &mut [f64]) {
        self.inner.probabilities(values, state, parameter, out)
    }
}

impl<T: Environment> Environment for Logged<T> {
    fn num_states(&self) -> usize {
        self.inner.num_states()
    }
    fn num_actions(&self) -> usize {
        self.inner.num_actions()
    }
    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        self.log.borrow_mut().push("reset");
        self.inner.reset(rng)
    }
    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        self.note(rng);
        self.inner.step(action, rng)
    }
}

/// The documented order: reset, the slots' begin_episode (exploration, λ,
/// α); per step the exploration parameter, λ, α, the policy, the
/// environment.
#[test]
fn a_step_draws_exploration_then_lambda_then_alpha_then_the_policy_then_the_environment() {
    let log = Rc::new(RefCell::new(Vec::new()));
    let logged = |inner, name| Logged { inner, name, log: log.clone() };
    let mut env = Logged { inner: Chain::new(2), name: "environment", log: log.clone() };
    let policy = Logged { inner: EpsilonGreedy::new(2), name: "policy", log: log.clone() };
    let params = QLambdaParams::new(0.5, 0.5, 0.5).unwrap();
    let learner = Learner::for_env(&env, params, policy, logged(Fixed::new(0.2), "exploration")).unwrap();
    let mut learner = learner
        .with_lambda_control(logged(Fixed::new(0.5), "lambda"))
        .unwrap()
        .with_alpha_control(logged(Fixed::new(0.5), "alpha"))
        .unwrap();
    learner.run_episode(&mut env, 2, &mut run_rng(1, 2, 3)).unwrap();
    let step = ["exploration", "lambda", "alpha", "policy", "environment"];
    let mut want = vec!["reset", "exploration", "lambda", "alpha"];
    want.extend(step);
    want.extend(step);
    assert_eq!(*log.borrow(), want);
}

// ---------------------------------------------------------------------------
// Optimistic initial values
// ---------------------------------------------------------------------------

/// q_init = 2 fills the table (A1:1). α = 0.5, γ = 0.5:
///   (s0,a0), r = 1, s' = 1: Δ = 1 + 0.5·2 − 2 = 0: Q(0,0) stays 2.
///   (s0,a1), r = 0, terminal: Q(0,·) = [2, 2], tie → greedy;
///     Δ = 0 − 2 = −2, α·Δ = −1: Q(0,1) = 1, and through e(0,0) = 0.25
///     (γλ = 0.25 after the first step) Q(0,0) = 2 − 0.25 = 1.75.
#[test]
fn q_init_sets_every_initial_value() {
    let params = QLambdaParams { q_init: 2.0, ..QLambdaParams::new(0.5, 0.5, 0.5).unwrap() };
    let mut agent = QLambda::new(3, 2, params).unwrap();
    assert!(agent.table().iter().all(|&q| q == 2.0));
    assert_eq!(agent.learn(&tr(0, 0, 1.0, 1, false), 0.5, 0.5, |_, _| {}), 0.0);
    assert_eq!(agent.value(0, 0), 2.0);
    assert_eq!(agent.learn(&tr(0, 1, 0.0, 1, true), 0.5, 0.5, |_, _| {}), -2.0);
    assert_eq!(agent.values(0), &[1.75, 1.0]);
    assert_eq!(agent.values(1), &[2.0, 2.0]);
}

/// The default q_init leaves the JSON (and so every cell key) as it was;
/// any other value, −0.0 included, is written and read back bit for bit.
#[test]
fn q_init_serialises_only_when_it_is_not_the_default() {
    let params = QLambdaParams::new(0.5, 0.9, 0.8).unwrap();
    let json = serde_json::to_string(&params).unwrap();
    assert_eq!(json, r#"{"alpha":0.5,"gamma":0.9,"lambda":0.8,"trace_threshold":0.001,"zero_other_traces":false}"#);
    let back: QLambdaParams = serde_json::from_str(&json).unwrap();
    assert_eq!(back.q_init.to_bits(), 0.0f64.to_bits());
    for q_init in [-0.0, 1.5, -3.0] {
        let json = serde_json::to_string(&QLambdaParams { q_init, ..params }).unwrap();
        assert!(json.contains("\"q_init\":"), "{json}");
        let back: QLambdaParams = serde_json::from_str(&json).unwrap();
        assert_eq!(back.q_init.to_bits(), q_init.to_bits(), "{json}");
    }
}

#[test]
fn q_init_must_be_finite_and_at_most_the_reward_scale() {
    for q_init in [f64::NAN, f64::INFINITY, -1e101] {
        let params = QLambdaParams { q_init, ..QLambdaParams::new(0.5, 0.9, 0.8).unwrap() };
        let err = params.validated().unwrap_err();
        assert_eq!(err.name, "q_init");
        assert_eq!(err.allowed, "-1e100 ≤ q_init ≤ 1e100 (the bound on rewards)");
        assert_eq!(QLambda::new(2, 2, params).unwrap_err().name, "q_init", "QLambda::new validates too");
    }
    let params = QLambdaParams { q_init: 1e100, ..QLambdaParams::new(0.5, 0.9, 0.8).unwrap() };
    assert!(params.validated().is_ok());
}

// ---------------------------------------------------------------------------
// Constructors refuse what cannot work
// ---------------------------------------------------------------------------

#[test]
fn q_lambda_refuses_empty_or_oversized_tables_and_bad_parameters() {
    let params = QLambdaParams::new(0.5, 0.9, 0.8).unwrap();
    let err = QLambda::new(0, 4, params).unwrap_err();
    assert_eq!(err.to_string(), "num_states = 0 is out of range: allowed is num_states ≥ 1");
    assert_eq!(QLambda::new(25, 0, params).unwrap_err().name, "num_actions");
    // 2^16 · 2^16 = 2^32 pairs: one more than the 2^32 − 2 the list indexes
    // would be refused already; refused before anything is allocated.
    let err = QLambda::new(1 << 16, 1 << 16, params).unwrap_err();
    assert_eq!(err.name, "num_states × num_actions");
    assert!(err.allowed.contains("4294967294"), "{err}");
    assert_eq!(QLambda::new(usize::MAX, 2, params).unwrap_err().name, "num_states × num_actions", "overflow");
    let bad = QLambdaParams { alpha: 0.0, ..params }; // built without validation
    assert_eq!(QLambda::new(2, 2, bad).unwrap_err().name, "alpha");
    let agent = QLambda::new(25, 4, params).unwrap();
    assert_eq!((agent.num_states(), agent.num_actions()), (25, 4));
}

#[test]
fn boltzmann_policies_refuse_bad_temperatures_and_sizes() {
    for temperature in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let err = VdbeSoftmax::new(25, 4, temperature).unwrap_err();
        assert_eq!(err.name, "boltzmann_temperature", "{err}");
        assert_eq!(MaxBoltzmann::new(4, temperature).unwrap_err().name, "boltzmann_temperature");
    }
    assert_eq!(
        VdbeSoftmax::new(25, 4, -1.0).unwrap_err().to_string(),
        "boltzmann_temperature = -1 is out of range: allowed is a finite boltzmann_temperature > 0"
    );
    assert_eq!(VdbeSoftmax::new(0, 4, 1.0).unwrap_err().name, "num_states");
    assert_eq!(VdbeSoftmax::new(25, 0, 1.0).unwrap_err().name, "num_actions");
    assert_eq!(MaxBoltzmann::new(0, 1.0).unwrap_err().name, "num_actions");
    let vdbe = VdbeSoftmax::new(25, 4, 0.5).unwrap();
    assert_eq!((vdbe.num_states(), vdbe.num_actions(), vdbe.temperature()), (Some(25), 4, 0.5));
    let mbe = MaxBoltzmann::new(3, 2.0).unwrap();
    assert_eq!((mbe.num_states(), mbe.num_actions(), mbe.temperature()), (None, 3, 2.0));
    assert_eq!((EpsilonGreedy::new(5).num_actions(), Softmax::new(6).num_actions()), (5, 6));
}

#[test]
fn controls_tell_what_they_were_built_for() {
    let fixed = Fixed::new(0.3);
    assert_eq!((fixed.scale(), fixed.num_states(), fixed.value_range(), fixed.value()), (None, None, (0.3, 0.3), 0.3));
    let local = log_rec(25);
    assert_eq!((local.scale(), local.num_states()), (Some(ParameterScale::Log), Some(25)));
    // θ ∈ [−5, 5] on the log scale: values in [e⁻⁵, e⁵].
    assert_eq!(local.value_range(), ((-5f64).exp(), 5f64.exp()));
    let global = RecGlobal::new(ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.1));
    assert_eq!(
        (global.scale(), global.num_states(), global.value_range()),
        (Some(ParameterScale::Linear), None, (0.0, 1.0))
    );
}

fn robot_agent(states: usize) -> QLambda {
    QLambda::new(states, 4, robot_params()).unwrap()
}

#[test]
fn learner_new_names_the_part_that_does_not_fit_the_agent() {
    let err = Learner::new(robot_agent(25), EpsilonGreedy::new(3), Fixed::new(0.1)).unwrap_err();
    assert_eq!(
        err,
        LearnerError::Actions { part: Component::Policy, found: 3, reference: Component::Agent, expected: 4 }
    );

    let err = Learner::new(robot_agent(25), VdbeSoftmax::new(10, 4, 1.0).unwrap(), Fixed::new(1.0)).unwrap_err();
    assert_eq!(
        err,
        LearnerError::States { part: Component::Policy, found: 10, reference: Component::Agent, expected: 25 }
    );
    assert_eq!(err.to_string(), "the policy is built for 10 states but the agent has 25: build it for 25 states");

    let err = Learner::new(robot_agent(25), Softmax::new(4), log_rec(10)).unwrap_err();
    let want = LearnerError::States {
        part: Component::ExplorationControl,
        found: 10,
        reference: Component::Agent,
        expected: 25,
    };
    assert_eq!(err, want);

    // The issue's case: REC-local on the linear scale for VDBE's log-scale φ.
    let linear = RecLocal::new(25, ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.5));
    let err = Learner::new(robot_agent(25), VdbeSoftmax::new(25, 4, 1.0).unwrap(), linear).unwrap_err();
    assert_eq!(err, LearnerError::Scale { control: ParameterScale::Linear, policy: ParameterScale::Log });
    assert_eq!(
        err.to_string(),
        "the exploration control is built for a linear-scale parameter but the policy's parameter is log-scale: \
         build the control with ParameterScale::Log"
    );
    let global = RecGlobal::new(ParameterScale::Log, RecParams::defaults(ParameterScale::Log, 0.5));
    let err = Learner::new(robot_agent(25), EpsilonGreedy::new(4), global).unwrap_err();
    assert_eq!(err, LearnerError::Scale { control: ParameterScale::Log, policy: ParameterScale::Linear });

    assert!(Learner::new(robot_agent(25), VdbeSoftmax::new(25, 4, 1.0).unwrap(), log_rec(25)).is_ok());
}

#[test]
fn learner_for_env_builds_the_agent_with_the_environments_sizes() {
    let robot = CrawlingRobot::new(1.0);
    let learner = Learner::for_env(&robot, robot_params(), Softmax::new(4), log_rec(25)).unwrap();
    assert_eq!((learner.agent.num_states(), learner.agent.num_actions()), (25, 4));
    assert_eq!(learner.agent.params(), &robot_params());

    let err = Learner::for_env(&robot, robot_params(), Softmax::new(3), Fixed::new(1.0)).unwrap_err();
    assert_eq!(
        err,
        LearnerError::Actions { part: Component::Policy, found: 3, reference: Component::Environment, expected: 4 }
    );
    assert_eq!(err.to_string(), "the policy is built for 3 actions but the environment has 4: build it for 4 actions");
    let err = Learner::for_env(&robot, robot_params(), VdbeSoftmax::new(24, 4, 1.0).unwrap(), Fixed::new(1.0));
    assert!(
        matches!(err, Err(LearnerError::States { part: Component::Policy, found: 24, expected: 25, .. })),
        "{err:?}"
    );

    let bad = QLambdaParams { lambda: 1.5, ..robot_params() };
    let err = Learner::for_env(&robot, bad, EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap_err();
    let LearnerError::Agent(ParameterError { name, .. }) = &err else { panic!("{err:?}") };
    assert_eq!(*name, "lambda");
    assert_eq!(err.to_string(), "the agent cannot be built: lambda = 1.5 is out of range: allowed is 0 ≤ lambda ≤ 1");
}

#[test]
fn the_lambda_and_alpha_slots_refuse_values_out_of_range_and_other_sizes() {
    let learner = || Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    let err = learner().with_lambda_control(Fixed::new(1.5)).unwrap_err();
    assert_eq!(err, LearnerError::Values { part: Component::LambdaControl, low: 1.5, high: 1.5, allowed: "0 ≤ λ ≤ 1" });
    assert_eq!(err.to_string(), "the λ control gives values in [1.5, 1.5], but allowed is 0 ≤ λ ≤ 1");
    let err = learner().with_alpha_control(Fixed::new(0.0)).unwrap_err();
    assert_eq!(err, LearnerError::Values { part: Component::AlphaControl, low: 0.0, high: 0.0, allowed: "0 < α ≤ 1" });
    assert!(learner().with_alpha_control(Fixed::new(f64::NAN)).is_err());
    // REC-local with the default linear bounds gives λ ∈ [0, 1], but for 10 states.
    let rec = RecLocal::new(10, ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.1));
    let err = learner().with_lambda_control(rec).unwrap_err();
    assert_eq!(
        err,
        LearnerError::States { part: Component::LambdaControl, found: 10, reference: Component::Agent, expected: 25 }
    );
    assert!(learner().with_lambda_control(Fixed::new(0.0)).unwrap().with_alpha_control(Fixed::new(1.0)).is_ok());
}

/// A control that says it is `CONSTANT` but gives a range of values.
#[derive(Debug, Clone)]
struct NotConstant;

impl ParameterControl for NotConstant {
    const CONSTANT: bool = true;

    fn parameter<R: Rng + ?Sized>(&mut self, _state: usize, rng: &mut R) -> f64 {
        rng.random_range(0.25..=0.5)
    }

    fn value_range(&self) -> (f64, f64) {
        (0.25, 0.5)
    }
}

/// The step loop credits every traced pair with a `CONSTANT` α slot's one
/// value, so an α slot that claims it and ranges is refused; in the λ slot,
/// which does not rely on it, it is allowed.
#[test]
fn a_constant_alpha_slot_must_have_one_value() {
    let learner = || Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    let err = learner().with_alpha_control(NotConstant).unwrap_err();
    let allowed = "one value, as the control is CONSTANT";
    assert_eq!(err, LearnerError::Values { part: Component::AlphaControl, low: 0.25, high: 0.5, allowed });
    assert_eq!(err.to_string(), format!("the α control gives values in [0.25, 0.5], but allowed is {allowed}"));
    assert!(learner().with_lambda_control(NotConstant).is_ok());
    assert!(learner().with_alpha_control(Fixed::new(0.5)).is_ok());
}

/// The issue's panic, `range end index 44 out of range for slice of length
/// 40`: an agent for 10 states on the 25-state robot. Now an error, before
/// anything is drawn.
#[test]
fn running_on_an_environment_of_other_sizes_is_an_error_not_a_panic() {
    let mut learner = Learner::new(robot_agent(10), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    let mut robot = CrawlingRobot::new(1.0);
    let mut rng = run_rng(1, 0, 0);
    let untouched = rng.clone();
    let err = learner.run_continuing(&mut robot, 100, &mut rng, |_, _| {}).unwrap_err();
    assert_eq!(
        err,
        LearnerError::States { part: Component::Agent, found: 10, reference: Component::Environment, expected: 25 }
    );
    assert_eq!(err.to_string(), "the agent is built for 10 states but the environment has 25: build it for 25 states");
    assert_eq!(rng, untouched, "nothing drawn");

    // Chain: 4 states, 1 action.
    let mut learner = Learner::new(robot_agent(4), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    let err = learner.run_episode(&mut Chain::new(1), 10, &mut rng).unwrap_err();
    assert_eq!(
        err,
        LearnerError::Actions { part: Component::Agent, found: 4, reference: Component::Environment, expected: 1 }
    );
    assert_eq!(learner.check_env(&Chain::new(4)), Ok(()));

    // A policy swapped in through the public field is caught too.
    let mut learner = Learner::for_env(&robot, robot_params(), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    learner.policy = EpsilonGreedy::new(5);
    let err = learner.run_continuing(&mut robot, 1, &mut rng, |_, _| {}).unwrap_err();
    assert_eq!(
        err,
        LearnerError::Actions { part: Component::Policy, found: 5, reference: Component::Environment, expected: 4 }
    );
}

#[test]
#[should_panic(expected = "learn without act")]
fn learn_without_act_panics() {
    let mut learner = Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    learner.learn(&tr(0, 0, 1.0, 1, false));
}

#[test]
#[should_panic(expected = "the state act was called with")]
fn learn_for_another_state_than_act_panics() {
    let mut learner = Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    let action = learner.act(3, &mut run_rng(1, 0, 0));
    learner.learn(&tr(4, action, 1.0, 5, false));
}

#[test]
#[should_panic(expected = "state 25 of a learner for 25 states")]
fn act_in_a_state_the_agent_does_not_have_panics() {
    let mut learner = Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    learner.act(25, &mut run_rng(1, 0, 0));
}

/// The step reads REC-local's Gaussians unchecked once the learner has
/// checked the tables: a control for fewer states put into the public field
/// must be refused by `act` (and `learn`), not read past its table. State
/// 24 is past the 3-state control's table but one of the agent's.
#[test]
#[should_panic(expected = "the exploration control is built for 3 states but the agent has 25: build it for 25 states")]
fn act_refuses_a_control_swapped_in_for_fewer_states() {
    let mut learner = Learner::new(robot_agent(25), EpsilonGreedy::new(4), linear_rec(25)).unwrap();
    learner.control = linear_rec(3);
    learner.act(24, &mut run_rng(1, 0, 0));
}

#[test]
#[should_panic(expected = "the policy is built for 3 states but the agent has 25: build it for 25 states")]
fn act_refuses_a_policy_swapped_in_for_fewer_states() {
    let policy = |states| VdbeSoftmax::new(states, 4, 1.0).unwrap();
    let mut learner = Learner::new(robot_agent(25), policy(25), Fixed::new(1.0)).unwrap();
    learner.policy = policy(3);
    learner.act(24, &mut run_rng(1, 0, 0));
}

#[test]
#[should_panic(expected = "the λ control is built for 3 states but the agent has 25: build it for 25 states")]
fn learn_refuses_a_control_swapped_in_between_act_and_learn() {
    let mut learner = Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1))
        .unwrap()
        .with_lambda_control(linear_rec(25))
        .unwrap();
    let action = learner.act(24, &mut run_rng(1, 0, 0));
    learner.lambda_control = linear_rec(3);
    learner.learn(&tr(24, action, 1.0, 23, false));
}

#[test]
#[should_panic(expected = "the transition's action is not one of the table's actions")]
fn learn_with_an_action_the_agent_does_not_have_panics() {
    // Action 4 of state 0 would otherwise silently be pair (1, 0).
    let mut agent = robot_agent(25);
    agent.learn(&tr(0, 4, 1.0, 1, false), 0.9, 0.5, |_, _| {});
}

/// An environment that breaks its own contract: it reports 4 states and
/// 2 actions, but its reset or its step can give state 4, and it can
/// report 3 actions from its second call of `num_actions` on. The step
/// loop reads its rows of Q unchecked, trusting each state it checked once:
/// each of these must be a panic there, not a read outside the table.
struct Liar {
    bad_reset: bool,
    bad_step: bool,
    growing_actions: bool,
    calls: std::cell::Cell<u32>,
}

impl Liar {
    fn new() -> Self {
        Self { bad_reset: false, bad_step: false, growing_actions: false, calls: std::cell::Cell::new(0) }
    }
}

impl Environment for Liar {
    fn num_states(&self) -> usize {
        4
    }
    fn num_actions(&self) -> usize {
        self.calls.set(self.calls.get() + 1);
        if self.growing_actions && self.calls.get() > 1 { 3 } else { 2 }
    }
    fn reset<R: Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
        if self.bad_reset { 4 } else { 0 }
    }
    fn step<R: Rng + ?Sized>(&mut self, _action: usize, _rng: &mut R) -> Step {
        Step { state: if self.bad_step { 4 } else { 1 }, reward: 1.0, terminal: false }
    }
}

fn liar_learner() -> Learner<EpsilonGreedy, Fixed> {
    Learner::new(QLambda::new(4, 2, robot_params()).unwrap(), EpsilonGreedy::new(2), Fixed::new(0.1)).unwrap()
}

#[test]
fn a_well_behaved_liar_runs() {
    // The control of the panics below: the same environment, honest.
    let mut env = Liar::new();
    liar_learner().run_continuing(&mut env, 10, &mut run_rng(1, 0, 0), |_, _| {}).unwrap();
    assert_eq!(liar_learner().run_episode(&mut Liar::new(), 10, &mut run_rng(1, 0, 0)).unwrap().length, 10);
}

#[test]
#[should_panic(expected = "the environment gave a state outside its num_states()")]
fn a_reset_outside_the_states_panics() {
    let mut env = Liar { bad_reset: true, ..Liar::new() };
    liar_learner().run_episode(&mut env, 10, &mut run_rng(1, 0, 0)).unwrap();
}

#[test]
#[should_panic(expected = "the environment gave a state outside its num_states()")]
fn a_successor_outside_the_states_panics() {
    let mut env = Liar { bad_step: true, ..Liar::new() };
    liar_learner().run_continuing(&mut env, 10, &mut run_rng(1, 0, 0), |_, _| {}).unwrap();
}

#[test]
#[should_panic(expected = "the environment's num_actions() changed during the run")]
fn an_action_count_that_changes_after_the_check_panics() {
    // `check_env` reads 2 and agrees; the row width read next is 3.
    let mut env = Liar { growing_actions: true, ..Liar::new() };
    liar_learner().run_continuing(&mut env, 10, &mut run_rng(1, 0, 0), |_, _| {}).unwrap();
}

/// A policy that answers an action the table does not have.
#[derive(Debug, Clone)]
struct Beyond;

impl Policy for Beyond {
    type Scale = LinearScale;
    fn num_actions(&self) -> usize {
        2
    }
    fn select<R: Rng + ?Sized>(&mut self, _values: &[f64], _state: usize, _parameter: f64, _rng: &mut R) -> usize {
        2
    }
    fn probabilities(&self, _values: &[f64], _state: usize, _parameter: f64, out: &mut [f64]) {
        out.fill(0.5);
    }
}

#[test]
#[should_panic(expected = "the transition's action is not one of the table's actions")]
fn a_policy_action_outside_the_row_panics() {
    let agent = QLambda::new(4, 2, robot_params()).unwrap();
    let mut learner = Learner::new(agent, Beyond, Fixed::new(0.1)).unwrap();
    learner.run_continuing(&mut Liar::new(), 10, &mut run_rng(1, 0, 0), |_, _| {}).unwrap();
}

#[test]
#[should_panic(expected = "state 20 of a learner for 10 states")]
fn learn_after_a_smaller_agent_was_put_in_panics() {
    // `agent` is a public field: act's state is checked again by learn.
    let mut learner = Learner::new(robot_agent(25), EpsilonGreedy::new(4), Fixed::new(0.1)).unwrap();
    let action = learner.act(20, &mut run_rng(1, 0, 0));
    learner.agent = robot_agent(10);
    learner.learn(&tr(20, action, 1.0, 3, false));
}

#[test]
#[should_panic(expected = "the transition's states are not the table's")]
fn learning_a_successor_outside_the_table_panics() {
    // Successor 25 of a 25-state table: its row would be past the table.
    robot_agent(25).learn(&tr(0, 1, 1.0, 25, false), 0.9, 0.5, |_, _| {});
}

#[test]
#[should_panic(expected = "state 25 of a table of 25 states")]
fn a_target_from_outside_the_table_panics() {
    robot_agent(25).target(1.0, 25, false);
}

// ---------------------------------------------------------------------------
// Property: act/learn is run_continuing, bit for bit
// ---------------------------------------------------------------------------

/// Runs `learner` on the robot by act/learn and by run_continuing from the
/// same seed, and checks that both end bit-identical.
fn driven_equals_looped<P, C>(learner: Learner<P, C>, seed: u64, steps: u64) -> Result<(), TestCaseError>
where
    P: Policy + Clone + std::fmt::Debug,
    C: ParameterControl + Clone + std::fmt::Debug,
{
    let mut robot = CrawlingRobot::new(1.0);
    let (mut driven, mut looped) = (learner.clone(), learner);
    let (mut rng, mut rng2) = (run_rng(seed, 1, 2), run_rng(seed, 1, 2));
    let rewards = drive(&mut driven, &mut robot.clone(), steps, &mut rng);
    let mut looped_rewards = Vec::new();
    looped.run_continuing(&mut robot, steps, &mut rng2, |_, r| looped_rewards.push(r)).unwrap();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    prop_assert_eq!(bits(driven.agent.table()), bits(looped.agent.table()));
    prop_assert_eq!(bits(&rewards), bits(&looped_rewards));
    prop_assert_eq!(format!("{driven:?}"), format!("{looped:?}"));
    prop_assert_eq!(rng.next_u64(), rng2.next_u64());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Every policy, under a fixed parameter and under REC (local or
    /// global), with random α, γ, λ, Θ and q_init: act/learn gives the Q
    /// table of run_continuing, bit for bit.
    #[test]
    fn act_and_learn_give_the_q_table_of_run_continuing_on_the_robot(
        seed in any::<u64>(),
        alpha in 0.01f64..=1.0,
        gamma in 0.01f64..=1.0,
        lambda in 0.0f64..=1.0,
        zero_other_traces in any::<bool>(),
        q_init in prop_oneof![Just(0.0), -5.0f64..5.0],
        policy in 0usize..4,
        rec in 0usize..3,
        steps in 1u64..400,
    ) {
        let params = QLambdaParams { zero_other_traces, q_init, ..QLambdaParams::new(alpha, gamma, lambda).unwrap() };
        let robot = CrawlingRobot::new(1.0);
        let scale = [ParameterScale::Linear, ParameterScale::Log, ParameterScale::Linear, ParameterScale::Log][policy];
        let rec_params = RecParams::defaults(scale, alpha);
        let fixed = Fixed::new(if scale == ParameterScale::Linear { 0.2 } else { 0.5 });
        macro_rules! check {
            ($policy:expr) => {
                match rec {
                    0 => driven_equals_looped(Learner::for_env(&robot, params, $policy, fixed).unwrap(), seed, steps),
                    1 => {
                        let c = RecLocal::new(25, scale, rec_params);
                        driven_equals_looped(Learner::for_env(&robot, params, $policy, c).unwrap(), seed, steps)
                    }
                    _ => {
                        let c = RecGlobal::new(scale, rec_params);
                        driven_equals_looped(Learner::for_env(&robot, params, $policy, c).unwrap(), seed, steps)
                    }
                }
            };
        }
        match policy {
            0 => check!(EpsilonGreedy::new(4))?,
            1 => check!(Softmax::new(4))?,
            2 => check!(MaxBoltzmann::new(4, 1.0).unwrap())?,
            _ => check!(VdbeSoftmax::new(25, 4, 1.0).unwrap())?,
        }
    }
}

/// ε-greedy draws through RngExt, re-exported with rand: a caller needs
/// no rand dependency of its own.
#[test]
fn rand_is_re_exported() {
    use rec_lambda::rand::RngExt as _;
    let x: f64 = run_rng(1, 0, 0).random();
    assert!((0.0..1.0).contains(&x));
}

// ---------------------------------------------------------------------------
// What the dispatch point fixes at compile time changes no number
// ---------------------------------------------------------------------------

/// The Q table, the return and the length of the first `episodes` episodes.
fn episodes_of<E: Environment, C: ParameterControl>(env: &mut E, control: C, episodes: usize) -> (Vec<f64>, Vec<f64>) {
    let params = QLambdaParams::new(0.5, 1.0, 0.9).unwrap();
    let mut learner = Learner::for_env(env, params, EpsilonGreedy::new(env.num_actions()), control).unwrap();
    let mut rng = run_rng(3, 7, 0);
    let mut returns = Vec::new();
    for _ in 0..episodes {
        let episode = learner.run_episode(env, 300, &mut rng).unwrap();
        returns.extend([episode.episode_return, episode.length as f64]);
    }
    (learner.agent.table().to_vec(), returns)
}

/// The two-goal car runs as `FixedActions<_, 5>` (rows of width 5 compiled
/// in) when it has its default accelerations: the loop must give the same
/// bits as the general one, which reads the width at run time.
#[test]
fn a_compiled_row_width_gives_the_bits_of_the_run_time_width() {
    let car = || Tabular::grid(TwoGoalMountainCar::default(), &MOUNTAIN_CAR_BINS).unwrap();
    let rec = || RecLocal::new(400, ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.5));
    let (general_q, general) = episodes_of(&mut car(), rec(), 20);
    let mut fixed = FixedActions::<_, 5>::new(car()).expect("the default car has 5 actions");
    let (fixed_q, compiled) = episodes_of(&mut fixed, rec(), 20);
    assert_eq!(general, compiled);
    assert!(general_q.iter().zip(&fixed_q).all(|(a, b)| a.to_bits() == b.to_bits()), "Q tables differ");
    assert!(general_q.iter().any(|&q| q != 0.0), "the runs learned nothing: the comparison would be empty");
    // A wrong width cannot be built: the car is handed back.
    assert!(FixedActions::<_, 3>::new(car()).is_err());
}

/// `LinearScale` and `LogScale` (the scale as a type, as the dispatch point
/// builds REC for a policy) draw and map exactly as the run-time
/// `ParameterScale`: θ itself on the linear scale, exp θ on the log one.
#[test]
fn compile_time_scales_give_the_values_of_the_run_time_scale() {
    fn values<S: Scale>(scale: S, params: RecParams) -> Vec<u64> {
        let mut rec = RecLocal::new(3, scale, params);
        let mut rng = run_rng(1, 2, 3);
        (0..200).map(|t| rec.parameter(t % 3, &mut rng).to_bits()).collect()
    }
    let linear = RecParams::defaults(ParameterScale::Linear, 0.5);
    let log = RecParams::defaults(ParameterScale::Log, 0.5);
    assert_eq!(values(LinearScale, linear), values(ParameterScale::Linear, linear));
    assert_eq!(values(LogScale, log), values(ParameterScale::Log, log));
    // The two scales differ (so the comparisons above can fail): e^θ ≠ θ.
    assert_ne!(values(LinearScale, log), values(LogScale, log));
    // Each policy's scale type is the scale its declaration names.
    for kind in PolicyKind::ALL {
        let scale = match kind {
            PolicyKind::Egreedy => EpsilonGreedy::new(2).scale(),
            PolicyKind::Softmax => Softmax::new(2).scale(),
            PolicyKind::Mbe => MaxBoltzmann::new(2, 1.0).unwrap().scale(),
            PolicyKind::VdbeSoftmax => VdbeSoftmax::new(2, 2, 1.0).unwrap().scale(),
        };
        assert_eq!(scale, kind.scale(), "{}", kind.name());
    }
}
