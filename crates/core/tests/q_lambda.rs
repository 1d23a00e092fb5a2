//! Q(λ) with replacing traces against MODEL.md §1, with hand-computed numbers.
//!
//! Most scenarios use α = 0.5, γ = 0.5, λ = 0.75, so γλ = 0.375 and every
//! intermediate value is a short binary fraction: the arithmetic in the
//! comments is exact in f64, and a tolerance of 1e-12 is only a safety net.

mod chain;
use chain::Chain;

use proptest::prelude::*;
use rand::RngExt;
use rec_lambda::agent::{QLambda, QLambdaParams, Transition};
use rec_lambda::control::Fixed;
use rec_lambda::env::{CrawlingRobot, Environment};
use rec_lambda::policy::{EpsilonGreedy, Policy};
use rec_lambda::run::{Learner, run_rng};

const TOL: f64 = 1e-12;

fn close(actual: f64, expected: f64, what: &str) {
    assert!((actual - expected).abs() <= TOL, "{what}: expected {expected}, got {actual} (diff {})", actual - expected);
}

fn tr(state: usize, action: usize, reward: f64, next_state: usize, terminal: bool) -> Transition {
    Transition { state, action, reward, next_state, terminal }
}

/// `QLambda::learn` with the agent's own λ and α: what a learner's fixed
/// slots pass it.
fn learn(agent: &mut QLambda, t: &Transition, on_update: impl FnMut(usize, f64)) -> f64 {
    let QLambdaParams { lambda, alpha, .. } = *agent.params();
    agent.learn(t, lambda, alpha, on_update)
}

/// α = 0.5, γ = 0.5, λ = 0.75 (γλ = 0.375), Θ as given.
fn params(trace_threshold: f64, zero_other_traces: bool) -> QLambdaParams {
    let mut p = QLambdaParams::new(0.5, 0.5, 0.75).unwrap();
    p.trace_threshold = trace_threshold;
    p.zero_other_traces = zero_other_traces;
    p
}

const NA: usize = 2; // actions per state in the hand-built scenarios

fn pair(s: usize, a: usize) -> usize {
    s * NA + a
}

/// Builds, through `learn` only, an agent (5 states, 2 actions, Θ = 0.03)
/// with three entries in its trace list.
///
/// Step A: (s0,a0), r = 4, s' = 1. Q ≡ 0, so a0 is greedy (tie).
///   Δ = 4 + 0.5·0 − 0 = 4. Q(0,0) += 0.5·4·1 = 2.
///   e(0,0): 1 → 0.375.
/// Step B: (s1,a1), r = 0, s' = 2. Q(1,·) = [0,0], tie → greedy.
///   e(0,0) decays: 1 → 0.375; e(1,1) = 1.
///   Δ = 0 + 0.5·max Q(2,·) − 0 = 0: no value changes.
/// Step C: (s2,a0), r = 0, s' = 0. Q(2,·) = [0,0], tie → greedy.
///   decay first: e(0,0) = 0.140625, e(1,1) = 0.375.
///   Δ = 0 + 0.5·max Q(0,·) − Q(2,0) = 0.5·2 − 0 = 1; α·Δ = 0.5.
///   Q(0,0) += 0.5·0.140625 = 0.0703125 → 2.0703125
///   Q(1,1) += 0.5·0.375    = 0.1875    → 0.1875
///   Q(2,0) += 0.5·1        = 0.5       → 0.5
///   e(2,0) = 1.
/// Every trace so far is ≥ Θ = 0.03, so all three entries are still listed.
/// The list holds the traces as this last step set them; the next step
/// decays them first (by γλ = 0.375: 0.052734375, 0.140625, 0.375).
fn three_entry_agent(zero_other_traces: bool) -> QLambda {
    let mut agent = QLambda::new(5, NA, params(0.03, zero_other_traces)).unwrap();
    assert_eq!(learn(&mut agent, &tr(0, 0, 4.0, 1, false), |_, _| {}), 4.0);
    assert_eq!(learn(&mut agent, &tr(1, 1, 0.0, 2, false), |_, _| {}), 0.0);
    assert_eq!(learn(&mut agent, &tr(2, 0, 0.0, 0, false), |_, _| {}), 1.0);
    agent
}

#[test]
fn setup_has_three_traced_entries_with_hand_values() {
    let agent = three_entry_agent(false);
    close(agent.value(0, 0), 2.0703125, "Q(0,0)");
    close(agent.value(1, 1), 0.1875, "Q(1,1)");
    close(agent.value(2, 0), 0.5, "Q(2,0)");
    for (s, a) in [(0, 1), (1, 0), (2, 1), (3, 0), (3, 1), (4, 0), (4, 1)] {
        assert_eq!(agent.value(s, a), 0.0, "Q({s},{a}) untouched");
    }
    let t = agent.traces();
    assert_eq!(t.len(), 3);
    close(t.trace(pair(0, 0)), 0.140625, "e(0,0)");
    close(t.trace(pair(1, 1)), 0.375, "e(1,1)");
    close(t.trace(pair(2, 0)), 1.0, "e(2,0)");
}

/// Step D, greedy, on top of the three-entry list:
/// (s3,a1), r = 3, s' = 2. Q(3,·) = [0,0], tie → greedy.
///   Δ = 3 + 0.5·max Q(2,·) − Q(3,1) = 3 + 0.5·0.5 − 0 = 3.25; α·Δ = 1.625.
///   the list decays by γλ = 0.375 first, then (3,1) joins:
///   (0,0) 0.052734375, (1,1) 0.140625, (2,0) 0.375, (3,1) 1 (all ≥ Θ = 0.03).
///   Q(0,0) += 1.625·0.052734375 = 0.085693359375 → 2.156005859375
///   Q(1,1) += 1.625·0.140625    = 0.228515625    → 0.416015625
///   Q(2,0) += 1.625·0.375       = 0.609375       → 1.109375
///   Q(3,1) += 1.625·1           = 1.625          → 1.625
/// Step E, greedy: (s4,a0), r = 0, s' = 4, Δ = 0 + 0.5·0 − 0 = 0 (no value
/// changes). Its pass decays the list:
///   e(0,0) = 0.019775390625 < Θ = 0.03 → removed
///   e(1,1) = 0.052734375, e(2,0) = 0.140625, e(3,1) = 0.375 → kept; e(4,0) = 1.
#[test]
fn greedy_step_credits_all_traced_pairs_decays_and_drops_below_threshold() {
    let mut agent = three_entry_agent(false);
    let mut changes = Vec::new();
    let delta = learn(&mut agent, &tr(3, 1, 3.0, 2, false), |s, c| changes.push((s, c)));
    close(delta, 3.25, "Δ");

    close(agent.value(0, 0), 2.156005859375, "Q(0,0)");
    close(agent.value(1, 1), 0.416015625, "Q(1,1)");
    close(agent.value(2, 0), 1.109375, "Q(2,0)");
    close(agent.value(3, 1), 1.625, "Q(3,1)");
    for (s, a) in [(0, 1), (1, 0), (2, 1), (3, 0), (4, 0), (4, 1)] {
        assert_eq!(agent.value(s, a), 0.0, "Q({s},{a}) untouched");
    }

    let t = agent.traces();
    assert_eq!(t.len(), 4, "all four are still ≥ Θ: {:?}", t.entries());
    close(t.trace(pair(0, 0)), 0.052734375, "e(0,0)");
    close(t.trace(pair(3, 1)), 1.0, "e(3,1)");

    // on_update: (state, α·Δ·e) for every changed value.
    let mut got = changes.clone();
    got.sort_by(|x, y| x.partial_cmp(y).unwrap());
    let want = [(0, 0.085693359375), (1, 0.228515625), (2, 0.609375), (3, 1.625)];
    assert_eq!(got.len(), want.len(), "one callback per traced pair: {changes:?}");
    for ((gs, gc), (ws, wc)) in got.iter().zip(want) {
        assert_eq!(*gs, ws);
        close(*gc, wc, "α·Δ·e passed to on_update");
    }

    assert_eq!(learn(&mut agent, &tr(4, 0, 0.0, 4, false), |_, _| {}), 0.0, "Δ of step E");
    let t = agent.traces();
    assert_eq!(t.len(), 4, "exactly one entry (0,0) falls under Θ: {:?}", t.entries());
    assert_eq!(t.trace(pair(0, 0)), 0.0, "e(0,0) = 0.0198 < Θ must be removed");
    assert!(t.entries().iter().all(|e| e.pair != pair(0, 0)));
    close(t.trace(pair(1, 1)), 0.052734375, "e(1,1)");
    close(t.trace(pair(2, 0)), 0.140625, "e(2,0)");
    close(t.trace(pair(3, 1)), 0.375, "e(3,1)");
    close(t.trace(pair(4, 0)), 1.0, "e(4,0)");
    let order: Vec<usize> = t.entries().iter().map(|e| e.pair).collect();
    assert_eq!(order, [pair(1, 1), pair(2, 0), pair(3, 1), pair(4, 0)], "entries keep their order");
}

/// Non-greedy step on top of the three-entry list:
/// (s0,a1), r = 10, s' = 4. Before the update Q(0,·) = [2.0703125, 0], so a1
/// is not greedy (it would be after the update: the test is on old values).
///   Δ = 10 + 0.5·max Q(4,·) − Q(0,1) = 10 + 0 − 0 = 10.
///   Only Q(0,1) += α·Δ = 0.5·10 = 5; the list is cleared.
#[test]
fn non_greedy_step_updates_only_the_taken_pair_and_clears_the_list() {
    let mut agent = three_entry_agent(false);
    let before: Vec<f64> = agent.table().to_vec();
    let mut changes = Vec::new();
    let delta = learn(&mut agent, &tr(0, 1, 10.0, 4, false), |s, c| changes.push((s, c)));
    close(delta, 10.0, "Δ");
    close(agent.value(0, 1), 5.0, "Q(0,1)");
    for (i, (&now, &old)) in agent.table().iter().zip(&before).enumerate() {
        if i != pair(0, 1) {
            assert_eq!(now, old, "value at flat index {i} must not change");
        }
    }
    assert!(agent.traces().is_empty(), "non-greedy step clears the list: {:?}", agent.traces().entries());
    assert_eq!(agent.traces().trace(pair(0, 1)), 0.0);
    assert_eq!(changes, vec![(0, 5.0)], "one callback (s, α·Δ) in the non-greedy branch");
}

/// Scenario for replacing traces (3 states, 2 actions, default Θ = 0.001):
/// (The list holds the traces as each step set them; the next step decays
/// them by γλ = 0.375 first.)
/// Step 0: (s1,a0), r = 0, s' = 0: Q ≡ 0 → greedy, Δ = 0. e(1,0) = 1.
/// Step 1: (s0,a0), r = 0, s' = 1: tie → greedy, Δ = 0.
///   e(1,0) = 0.375, e(0,0) = 1.
/// Step 2: (s0,a1), r = 0, s' = 1: tie → greedy, Δ = 0.
///   e(1,0) = 0.140625, e(0,0) = 0.375, e(0,1) = 1.
///   (with zero_other_traces = true the visit of (0,1) removes e(0,0) instead)
/// Step 3: (s0,a0) again, r = 2, s' = 1 (Q(1,·) ≡ 0), tie → greedy. Δ = 2, α·Δ = 1.
///   decay: e(1,0) = 0.052734375, e(0,0) = 0.140625, e(0,1) = 0.375;
///   replacing: e(0,0) ← 1 (accumulating would give 1.140625).
fn replacing_scenario(zero_other_traces: bool) -> QLambda {
    let mut agent = QLambda::new(3, NA, params(0.001, zero_other_traces)).unwrap();
    learn(&mut agent, &tr(1, 0, 0.0, 0, false), |_, _| {});
    learn(&mut agent, &tr(0, 0, 0.0, 1, false), |_, _| {});
    learn(&mut agent, &tr(0, 1, 0.0, 1, false), |_, _| {});
    let t = agent.traces();
    close(t.trace(pair(1, 0)), 0.140625, "e(1,0) before revisit");
    close(t.trace(pair(0, 1)), 1.0, "e(0,1) before revisit");
    if zero_other_traces {
        // step 2 visited (0,1), which zeroed e(0,0)
        assert_eq!(t.len(), 2, "{:?}", t.entries());
        assert_eq!(t.trace(pair(0, 0)), 0.0, "e(0,0) zeroed by the visit of (0,1)");
    } else {
        assert_eq!(t.len(), 3, "{:?}", t.entries());
        close(t.trace(pair(0, 0)), 0.375, "e(0,0) before revisit");
    }
    assert_eq!(learn(&mut agent, &tr(0, 0, 2.0, 1, false), |_, _| {}), 2.0);
    agent
}

/// Default (other actions' traces kept):
///   Q(0,0) += 1·1 = 1 (not 1.140625); Q(0,1) += 1·0.375 = 0.375;
///   Q(1,0) += 1·0.052734375.
///   list: e(1,0) = 0.052734375, e(0,0) = 1 (in place), e(0,1) = 0.375.
#[test]
fn revisit_resets_trace_to_one_and_keeps_other_actions_by_default() {
    let agent = replacing_scenario(false);
    close(agent.value(0, 0), 1.0, "Q(0,0) credited with e = 1");
    close(agent.value(0, 1), 0.375, "Q(0,1) credited with its own kept trace");
    close(agent.value(1, 0), 0.052734375, "Q(1,0)");
    let t = agent.traces();
    assert_eq!(t.len(), 3, "revisit must not add a duplicate entry: {:?}", t.entries());
    close(t.trace(pair(0, 0)), 1.0, "e(0,0) replaced by 1");
    close(t.trace(pair(0, 1)), 0.375, "e(0,1) left alone, decayed");
    close(t.trace(pair(1, 0)), 0.052734375, "e(1,0)");
    let order: Vec<usize> = t.entries().iter().map(|e| e.pair).collect();
    assert_eq!(order, [pair(1, 0), pair(0, 0), pair(0, 1)], "the revisited pair stays in its place");
}

/// zero_other_traces = true: at step 3, e(0,1) is removed before crediting;
/// traces of other states (e(1,0)) stay.
///   Q(0,0) += 1; Q(0,1) stays 0; Q(1,0) += 0.052734375.
///   list: e(1,0) = 0.052734375, e(0,0) = 1.
#[test]
fn zero_other_traces_removes_other_actions_of_the_same_state_only() {
    let agent = replacing_scenario(true);
    close(agent.value(0, 0), 1.0, "Q(0,0)");
    assert_eq!(agent.value(0, 1), 0.0, "Q(0,1): its trace was zeroed before the credit");
    close(agent.value(1, 0), 0.052734375, "Q(1,0): other state's trace kept");
    let t = agent.traces();
    assert_eq!(t.len(), 2, "{:?}", t.entries());
    assert_eq!(t.trace(pair(0, 1)), 0.0);
    close(t.trace(pair(0, 0)), 1.0, "e(0,0)");
    close(t.trace(pair(1, 0)), 0.052734375, "e(1,0)");
}

#[test]
fn zero_other_traces_is_off_by_default() {
    let p = QLambdaParams::new(0.1, 0.9, 0.9).unwrap();
    assert!(!p.zero_other_traces);
    assert_eq!(p.trace_threshold, 0.001, "MODEL.md §1 default Θ = 0.001");
}

/// Terminal successor: no bootstrap.
/// First (s1,a0), r = 10, s' = 2, non-terminal: Δ = 10, Q(1,0) = 0.5·10 = 5.
/// Then (s0,a0), r = 1, s' = 1:
///   terminal:     Δ = 1 − 0 = 1,                Q(0,0) = 0.5
///   non-terminal: Δ = 1 + 0.5·max Q(1,·) = 3.5, Q(0,0) = 1.75
#[test]
fn terminal_successor_does_not_bootstrap() {
    for (terminal, want_delta, want_q) in [(true, 1.0, 0.5), (false, 3.5, 1.75)] {
        let mut agent = QLambda::new(3, NA, params(0.001, false)).unwrap();
        learn(&mut agent, &tr(1, 0, 10.0, 2, false), |_, _| {});
        close(agent.value(1, 0), 5.0, "Q(1,0)");
        agent.begin_episode();
        assert!(agent.traces().is_empty(), "begin_episode clears the list");
        let delta = learn(&mut agent, &tr(0, 0, 1.0, 1, terminal), |_, _| {});
        close(delta, want_delta, &format!("Δ (terminal = {terminal})"));
        close(agent.value(0, 0), want_q, &format!("Q(0,0) (terminal = {terminal})"));
    }
}

/// Ties count as greedy, with nonzero tied values.
/// Build Q(0,·) = [1, 1]:
///   (s0,a0), r = 2, terminal: greedy (tie 0,0), Δ = 2, Q(0,0) = 1.
///   (s0,a1), r = 2, terminal: Q(0,1) = 0 < 1 → non-greedy, Δ = 2, Q(0,1) = 1.
/// begin_episode, then
///   (s1,a0), r = 0, s' = 0: tie → greedy; Δ = 0 + 0.5·1 − 0 = 0.5;
///   Q(1,0) = 0.25; e(1,0) = 1.
///   (s0,a1), r = 3, terminal: Q(0,1) = 1 == max = 1 → greedy (tie).
///   e(1,0) decays to 0.375; Δ = 3 − 1 = 2, α·Δ = 1: Q(0,1) = 2,
///   Q(1,0) = 0.25 + 0.375 = 0.625; list kept: e(1,0) = 0.375, e(0,1) = 1.
/// Treating the tie as non-greedy would leave Q(1,0) = 0.25 and an empty list.
#[test]
fn tied_action_counts_as_greedy() {
    let mut agent = QLambda::new(2, NA, params(0.001, false)).unwrap();
    learn(&mut agent, &tr(0, 0, 2.0, 1, true), |_, _| {});
    learn(&mut agent, &tr(0, 1, 2.0, 1, true), |_, _| {});
    assert_eq!(agent.values(0), &[1.0, 1.0]);
    assert!(agent.traces().is_empty(), "second step was non-greedy");
    agent.begin_episode();
    close(learn(&mut agent, &tr(1, 0, 0.0, 0, false), |_, _| {}), 0.5, "Δ");
    close(agent.value(1, 0), 0.25, "Q(1,0)");
    let mut changes = Vec::new();
    close(learn(&mut agent, &tr(0, 1, 3.0, 1, true), |s, c| changes.push((s, c))), 2.0, "Δ");
    close(agent.value(0, 1), 2.0, "Q(0,1)");
    close(agent.value(1, 0), 0.625, "Q(1,0) credited through its trace");
    assert_eq!(agent.value(0, 0), 1.0);
    let t = agent.traces();
    assert_eq!(t.len(), 2);
    close(t.trace(pair(1, 0)), 0.375, "e(1,0)");
    close(t.trace(pair(0, 1)), 1.0, "e(0,1)");
    changes.sort_by(|x, y| x.partial_cmp(y).unwrap());
    assert_eq!(changes.len(), 2);
    assert_eq!(changes[0].0, 0);
    close(changes[0].1, 1.0, "change of Q(0,1) = α·Δ·1");
    assert_eq!(changes[1].0, 1);
    close(changes[1].1, 0.375, "change of Q(1,0) = α·Δ·0.375");
}

/// The greedy test uses the values before the update: a greedy action whose
/// value drops below another one in this very update still credits the list.
/// Q(0,·) = [0,0]; (s1,a0), r = 0, s' = 0: e(1,0) = 0.375, Δ = 0.
/// (s0,a0), r = −4, s' = 1: tie → greedy, Δ = −4, α·Δ = −2:
///   Q(0,0) = −2 (now below Q(0,1) = 0), Q(1,0) = −2·0.375 = −0.75, list kept.
#[test]
fn greedy_test_uses_values_before_the_update() {
    let mut agent = QLambda::new(2, NA, params(0.001, false)).unwrap();
    learn(&mut agent, &tr(1, 0, 0.0, 0, false), |_, _| {});
    close(learn(&mut agent, &tr(0, 0, -4.0, 1, false), |_, _| {}), -4.0, "Δ");
    close(agent.value(0, 0), -2.0, "Q(0,0)");
    close(agent.value(1, 0), -0.75, "Q(1,0)");
    assert_eq!(agent.traces().len(), 2);
}

// ---------------------------------------------------------------------------
// Property tests
// ---------------------------------------------------------------------------

fn max_of(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

/// One-step Q-learning (Eq. 2-3), written independently of the crate:
/// Q(s,a) += α·(r + γ·max_b Q(s',b) − Q(s,a)), no bootstrap at a terminal s'.
struct OneStepQ {
    q: Vec<f64>,
    na: usize,
    alpha: f64,
    gamma: f64,
}

impl OneStepQ {
    fn new(ns: usize, na: usize, alpha: f64, gamma: f64) -> Self {
        Self { q: vec![0.0; ns * na], na, alpha, gamma }
    }
    fn row(&self, s: usize) -> &[f64] {
        &self.q[s * self.na..(s + 1) * self.na]
    }
    fn learn(&mut self, s: usize, a: usize, r: f64, s2: usize, terminal: bool) {
        let boot = if terminal { 0.0 } else { self.gamma * max_of(self.row(s2)) };
        let target = if terminal { r } else { r + boot };
        let i = s * self.na + a;
        self.q[i] += self.alpha * (target - self.q[i]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// λ = 0 reduces exactly to one-step Q-learning on random transitions
    /// (random states, actions, rewards, terminal flags and episode starts).
    #[test]
    fn lambda_zero_equals_one_step_q_learning_on_random_transitions(
        seed in any::<u64>(),
        alpha in 0.01f64..=1.0,
        gamma in 0.01f64..=1.0,
        zero_other in any::<bool>(),
        steps in 1usize..400,
    ) {
        let (ns, na) = (6, 3);
        let mut p = QLambdaParams::new(alpha, gamma, 0.0).unwrap();
        p.zero_other_traces = zero_other;
        let mut agent = QLambda::new(ns, na, p).unwrap();
        let mut reference = OneStepQ::new(ns, na, alpha, gamma);
        let mut rng = run_rng(seed, 11, 0);
        for _ in 0..steps {
            if rng.random_bool(0.05) {
                agent.begin_episode();
            }
            let s = rng.random_range(0..ns);
            // Prefer greedy actions half of the time so both branches run.
            let a = if rng.random_bool(0.5) {
                let row = agent.values(s);
                let m = max_of(row);
                row.iter().position(|&q| q == m).unwrap()
            } else {
                rng.random_range(0..na)
            };
            let r: f64 = rng.random_range(-10.0..10.0);
            let s2 = rng.random_range(0..ns);
            let terminal = rng.random_bool(0.1);
            learn(&mut agent, &tr(s, a, r, s2, terminal), |_, _| {});
            reference.learn(s, a, r, s2, terminal);
            prop_assert!(agent.traces().len() <= 1, "λ = 0 keeps no old traces");
        }
        // bit-identical tables
        for (i, (&x, &y)) in agent.table().iter().zip(&reference.q).enumerate() {
            prop_assert_eq!(x.to_bits(), y.to_bits(), "index {}: {} vs {}", i, x, y);
        }
    }

    /// λ = 0 through the real loop (Learner, ε-greedy, Fixed ε, crawling robot
    /// with reward noise) equals a one-step Q-learner that draws from the
    /// same random stream in the same order (ε-greedy select, then the
    /// robot's noise).
    #[test]
    fn lambda_zero_learner_on_robot_equals_one_step_q_learning(
        seed in any::<u64>(),
        alpha in 0.01f64..=1.0,
        gamma in 0.01f64..=1.0,
        epsilon in 0.0f64..=1.0,
        steps in 1u64..600,
    ) {
        let p = QLambdaParams::new(alpha, gamma, 0.0).unwrap();
        let mut learner = Learner::new(QLambda::new(25, 4, p).unwrap(), EpsilonGreedy::new(4), Fixed::new(epsilon)).unwrap();
        let mut robot = CrawlingRobot::new(1.0);
        let mut rng = run_rng(seed, 3, 7);
        learner.run_continuing(&mut robot, steps, &mut rng, |_, _| {}).unwrap();

        let mut reference = OneStepQ::new(25, 4, alpha, gamma);
        let mut policy = EpsilonGreedy::new(4);
        let mut robot2 = CrawlingRobot::new(1.0);
        let mut rng2 = run_rng(seed, 3, 7);
        let mut s = robot2.reset(&mut rng2);
        for _ in 0..steps {
            let a = policy.select(reference.row(s), s, epsilon, &mut rng2);
            let step = robot2.step(a, &mut rng2);
            reference.learn(s, a, step.reward, step.state, step.terminal);
            s = step.state;
        }
        for (i, (&x, &y)) in learner.agent.table().iter().zip(&reference.q).enumerate() {
            prop_assert_eq!(x.to_bits(), y.to_bits(), "index {}: {} vs {}", i, x, y);
        }
    }

    /// After any sequence of steps every trace lies in [Θ, 1], the list has no
    /// duplicate pairs, and `trace(pair)` agrees with the list (0 if absent).
    #[test]
    fn traces_stay_in_threshold_one_and_are_unique(
        seed in any::<u64>(),
        alpha in 0.01f64..=1.0,
        gamma in 0.01f64..=1.0,
        lambda in 0.0f64..=1.0,
        theta in 1e-4f64..0.5,
        zero_other in any::<bool>(),
        steps in 1usize..300,
    ) {
        let (ns, na) = (5, 3);
        let mut p = QLambdaParams::new(alpha, gamma, lambda).unwrap();
        p.trace_threshold = theta;
        p.zero_other_traces = zero_other;
        let mut agent = QLambda::new(ns, na, p).unwrap();
        let mut rng = run_rng(seed, 5, 1);
        for _ in 0..steps {
            let s = rng.random_range(0..ns);
            let a = if rng.random_bool(0.7) {
                let row = agent.values(s);
                let m = max_of(row);
                row.iter().position(|&q| q == m).unwrap()
            } else {
                rng.random_range(0..na)
            };
            let r: f64 = rng.random_range(-5.0..5.0);
            let s2 = rng.random_range(0..ns);
            learn(&mut agent, &tr(s, a, r, s2, rng.random_bool(0.05)), |_, _| {});

            let t = agent.traces();
            let mut seen = vec![false; ns * na];
            for e in t.entries() {
                prop_assert!(e.trace >= theta && e.trace <= 1.0, "trace {} outside [{}, 1]", e.trace, theta);
                prop_assert!(!seen[e.pair], "duplicate pair {}", e.pair);
                seen[e.pair] = true;
                prop_assert_eq!(t.trace(e.pair), e.trace);
            }
            for (pair, &listed) in seen.iter().enumerate() {
                if !listed {
                    prop_assert_eq!(t.trace(pair), 0.0);
                }
            }
            prop_assert_eq!(t.len(), t.entries().len());
        }
    }
}

// ---------------------------------------------------------------------------
// Episodes through the Learner (MODEL.md §1.1 truncation, §1.6)
// ---------------------------------------------------------------------------

/// α = 0.5, γ = 0.5, λ = 0 (one action, so every step is greedy).
/// Episode 1 (no limit): Q0 = 0.5·1 = 0.5; Q1 = 0.5·2 = 1; s2 → terminal:
///   Q2 = 0.5·4 = 2.
/// Episode 2, limit 2 steps: s0: Δ = 1 + 0.5·1 − 0.5 = 1 → Q0 = 1;
///   s1: Δ = 2 + 0.5·Q2 − Q1 = 2 + 1 − 1 = 2 → Q1 = 2 (the cut step still
///   bootstraps; treating it as terminal would give Δ = 1, Q1 = 1.5).
#[test]
fn truncated_episode_still_bootstraps() {
    let agent = QLambda::new(4, 1, QLambdaParams::new(0.5, 0.5, 0.0).unwrap()).unwrap();
    let mut learner = Learner::new(agent, EpsilonGreedy::new(1), Fixed::new(0.0)).unwrap();
    let mut env = Chain::new(1);
    let mut rng = run_rng(4, 0, 0);
    let ep = learner.run_episode(&mut env, 100, &mut rng).unwrap();
    assert_eq!((ep.episode_return, ep.length), (7.0, 3));
    assert_eq!(&learner.agent.table()[..3], &[0.5, 1.0, 2.0]);
    let ep = learner.run_episode(&mut env, 2, &mut rng).unwrap();
    assert_eq!(ep.end, rec_lambda::run::EpisodeEnd::StepLimit);
    assert_eq!(ep.length, 2);
    close(learner.agent.value(0, 0), 1.0, "Q0");
    close(learner.agent.value(1, 0), 2.0, "Q1 after the truncated step");
}

/// α = 0.5, γ = 0.5, λ = 1 (γλ = 0.5).
/// Episode 1: s0: Δ = 1, Q0 = 0.5, e0 → 0.5.
///   s1: Δ = 2, α·Δ = 1: Q0 = 1.0, Q1 = 1; e0 → 0.25, e1 → 0.5.
///   s2 (terminal): Δ = 4, α·Δ = 2: Q0 = 1.5, Q1 = 2, Q2 = 2;
///   traces left: 0.125, 0.25, 0.5.
/// Episode 2 (1 step) must start with an empty list:
///   s0: Δ = 1 + 0.5·Q1 − Q0 = 1 + 1 − 1.5 = 0.5 → Q0 = 1.75, Q1 and Q2
///   unchanged (with stale traces they would gain 0.0625 and 0.125).
#[test]
fn episode_start_clears_the_trace_list() {
    let agent = QLambda::new(4, 1, QLambdaParams::new(0.5, 0.5, 1.0).unwrap()).unwrap();
    let mut learner = Learner::new(agent, EpsilonGreedy::new(1), Fixed::new(0.0)).unwrap();
    let mut env = Chain::new(1);
    let mut rng = run_rng(5, 0, 0);
    learner.run_episode(&mut env, 100, &mut rng).unwrap();
    assert_eq!(&learner.agent.table()[..3], &[1.5, 2.0, 2.0]);
    assert_eq!(learner.agent.traces().len(), 3);
    learner.run_episode(&mut env, 1, &mut rng).unwrap();
    close(learner.agent.value(0, 0), 1.75, "Q0");
    assert_eq!(learner.agent.value(1, 0), 2.0, "Q1 must not be credited by a stale trace");
    assert_eq!(learner.agent.value(2, 0), 2.0, "Q2 must not be credited by a stale trace");
    assert_eq!(learner.agent.traces().len(), 1);
    close(learner.agent.traces().trace(0), 1.0, "e0 as the step set it");
}
