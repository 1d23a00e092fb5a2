//! REINFORCE exploration control against MODEL.md §3 (Eq. 8-13), by hand.

mod chain;
use chain::Chain;

use proptest::prelude::*;
use rec_lambda::agent::{QLambda, QLambdaParams};
use rec_lambda::control::{
    GaussianReinforce, ParameterControl, RecBounds, RecGlobal, RecLocal, RecParams, SlotControl, StepFeedback,
};
use rec_lambda::env::{Environment, Step};
use rec_lambda::policy::{EpsilonGreedy, ParameterScale, Policy};
use rec_lambda::run::{EpisodeEnd, Learner, run_rng};

const TOL: f64 = 1e-12;

/// Feedback whose ρ is `value` (a terminal step with reward `value`).
fn feedback(value: f64) -> StepFeedback {
    StepFeedback { reward: value, next_value: None, gamma: 1.0 }
}

fn close(actual: f64, expected: f64, what: &str) {
    assert!((actual - expected).abs() <= TOL, "{what}: expected {expected}, got {actual}");
}

const LINEAR: RecBounds = RecBounds { theta_min: 0.0, theta_max: 1.0, sigma_min: 0.001, sigma_max: 5.0 };
const LOG: RecBounds = RecBounds { theta_min: -5.0, theta_max: 5.0, sigma_min: 0.001, sigma_max: 5.0 };

/// MODEL.md §3 written out literally, independent of the crate: α_R = α·σ²,
/// Eq. 9 and 10 with their σ² and σ³ denominators, both from the old μ, σ;
/// then Eq. 12 with the old ρ̄. Returns (μ, σ, ρ̄).
fn spec_update(mu: f64, sigma: f64, rho_bar: f64, theta: f64, rho: f64, alpha: f64, b: RecBounds) -> (f64, f64, f64) {
    let alpha_r = alpha * sigma * sigma;
    let adv = rho - rho_bar;
    let mu_new = (mu + alpha_r * adv * (theta - mu) / (sigma * sigma)).clamp(b.theta_min, b.theta_max);
    let sigma_new = (sigma + alpha_r * adv * ((theta - mu).powi(2) - sigma * sigma) / sigma.powi(3))
        .clamp(b.sigma_min, b.sigma_max);
    (mu_new, sigma_new, rho_bar + alpha * adv)
}

fn state_of(g: &GaussianReinforce) -> (f64, f64, f64) {
    (g.mu(), g.sigma(), g.baseline())
}

fn close3(actual: (f64, f64, f64), expected: (f64, f64, f64), what: &str) {
    close(actual.0, expected.0, &format!("{what}: μ"));
    close(actual.1, expected.1, &format!("{what}: σ"));
    close(actual.2, expected.2, &format!("{what}: ρ̄"));
}

// ---------------------------------------------------------------------------
// One REINFORCE update by hand
// ---------------------------------------------------------------------------

/// α = 0.1, bounds [0,1], σ ∈ [0.001, 5], μ = σ = 0.5, ρ̄ = 0.
/// Update 1: θ = 0.7, ρ = 2. α_R = 0.1·0.25 = 0.025, ρ − ρ̄ = 2, θ − μ = 0.2
///   μ = 0.5 + 0.025·2·0.2/0.25               = 0.54
///   σ = 0.5 + 0.025·2·(0.04 − 0.25)/0.125    = 0.5 − 0.084 = 0.416
///   ρ̄ = 0 + 0.1·2                            = 0.2
///   (σ from the new μ would use θ − μ = 0.16 and give 0.4256.)
/// Update 2: θ = 0.1, ρ = −1. α_R = 0.1·0.416² = 0.0173056, ρ − ρ̄ = −1.2,
///   θ − μ = −0.44
///   μ = 0.54 + 0.0173056·(−1.2)·(−0.44)/0.173056 = 0.54 + 0.0528 = 0.5928
///   σ = 0.416 + 0.0173056·(−1.2)·(0.1936 − 0.173056)/0.416³
///     = 0.416 − 0.12·0.020544/0.416 = 0.416 − 0.0059261538 = 0.4100738462
///   ρ̄ = 0.2 + 0.1·(−1.2) = 0.08
#[test]
fn gaussian_update_by_hand_uses_old_mu_sigma_and_baseline() {
    let mut g = GaussianReinforce::new(0.5, 0.5, LINEAR, 0.1);
    assert_eq!(state_of(&g), (0.5, 0.5, 0.0));
    g.update(0.7, 2.0);
    close3(state_of(&g), (0.54, 0.416, 0.2), "update 1");
    g.update(0.1, -1.0);
    close3(state_of(&g), (0.5928, 0.4100738461538461, 0.08), "update 2");
}

/// μ clips at θ_max: μ = 0.75, σ = 0.25, θ = 1, ρ = 20, α = 0.1.
///   α_R = 0.1·0.0625 = 0.00625; θ − μ = 0.25
///   μ = 0.75 + 0.00625·20·0.25/0.0625 = 1.25 → clipped to 1
///   σ = 0.25 + 0.00625·20·(0.0625 − 0.0625)/0.015625 = 0.25
///   ρ̄ = 2
/// μ clips at θ_min: μ = 0.25, σ = 0.25, θ = 0, ρ = 20:
///   μ = 0.25 + 2·(−0.25) = −0.25 → 0; σ = 0.25; ρ̄ = 2
#[test]
fn gaussian_update_mu_clips_at_its_bounds() {
    let mut g = GaussianReinforce::new(0.75, 0.25, LINEAR, 0.1);
    g.update(1.0, 20.0);
    close3(state_of(&g), (1.0, 0.25, 2.0), "μ at θ_max");
    let mut g = GaussianReinforce::new(0.25, 0.25, LINEAR, 0.1);
    g.update(0.0, 20.0);
    close3(state_of(&g), (0.0, 0.25, 2.0), "μ at θ_min");
}

/// σ clips at σ_max: bounds [−5,5], μ = 0, σ = 1, θ = 5, ρ = 1, α = 0.5.
///   α_R = 0.5; μ = 0 + 0.5·1·5/1 = 2.5; σ = 1 + 0.5·1·(25 − 1)/1 = 13 → 5; ρ̄ = 0.5
/// σ clips at σ_min: bounds [0,1], μ = σ = 0.5, θ = 0.5, ρ = 20, α = 0.1.
///   α_R = 0.025; μ = 0.5; σ = 0.5 + 0.025·20·(0 − 0.25)/0.125 = −0.5 → 0.001; ρ̄ = 2
///   then θ = 0.502, ρ = 3 from the clipped σ: α_R = 0.1·1e−6, ρ − ρ̄ = 1, θ − μ = 0.002
///   μ = 0.5 + 0.1·0.002 = 0.5002
///   σ = 0.001 + 0.1e−6·(4e−6 − 1e−6)/1e−9 = 0.001 + 0.0003 = 0.0013
///   ρ̄ = 2 + 0.1·1 = 2.1
#[test]
fn gaussian_update_sigma_clips_at_its_bounds() {
    let mut g = GaussianReinforce::new(0.0, 1.0, LOG, 0.5);
    g.update(5.0, 1.0);
    close3(state_of(&g), (2.5, 5.0, 0.5), "σ at σ_max");

    let mut g = GaussianReinforce::new(0.5, 0.5, LINEAR, 0.1);
    g.update(0.5, 20.0);
    close3(state_of(&g), (0.5, 0.001, 2.0), "σ at σ_min");
    g.update(0.502, 3.0);
    close3(state_of(&g), (0.5002, 0.0013, 2.1), "after σ_min");
}

/// MODEL.md §3's update, written out literally, agrees with the hand numbers above (a check of
/// the helper used with random θ below).
#[test]
fn spec_helper_reproduces_hand_numbers() {
    close3(spec_update(0.5, 0.5, 0.0, 0.7, 2.0, 0.1, LINEAR), (0.54, 0.416, 0.2), "helper");
    close3(spec_update(0.5, 0.5, 0.0, 0.5, 20.0, 0.1, LINEAR), (0.5, 0.001, 2.0), "helper σ_min");
}

#[test]
fn defaults_follow_spec_table() {
    let lin = RecParams::defaults(ParameterScale::Linear, 0.3);
    assert_eq!(lin.bounds, LINEAR);
    assert_eq!((lin.mu_init, lin.sigma_init, lin.step_size), (0.5, 0.5, 0.3));
    let log = RecParams::defaults(ParameterScale::Log, 0.7);
    assert_eq!(log.bounds, LOG);
    assert_eq!((log.mu_init, log.sigma_init, log.step_size), (0.0, 0.5, 0.7));
    let g = lin.learner();
    assert_eq!(g.baseline(), 0.0, "ρ̄ starts at 0");
}

// ---------------------------------------------------------------------------
// REC-local, through the ParameterControl trait
// ---------------------------------------------------------------------------

/// Per state: parameter(s) draws θ from N(μ(s), σ(s)); observe_step(s, ρ)
/// updates only that state's Gaussian, with that θ.
#[test]
fn rec_local_updates_the_drawn_state_with_its_theta() {
    let alpha = 0.1;
    let params = RecParams::defaults(ParameterScale::Linear, alpha);
    let mut rec = RecLocal::new(3, ParameterScale::Linear, params);
    assert!(rec.wants_step_feedback());
    let mut rng = run_rng(21, 0, 0);
    let mut expected = [(0.5, 0.5, 0.0); 3];

    // state 0, ρ = 2
    let theta0 = rec.parameter(0, &mut rng); // Linear: ε = θ
    rec.observe_step(0, &feedback(2.0));
    let e = expected[0];
    expected[0] = spec_update(e.0, e.1, e.2, theta0, 2.0, alpha, LINEAR);
    // state 2, ρ = −3
    let theta2 = rec.parameter(2, &mut rng);
    rec.observe_step(2, &feedback(-3.0));
    let e = expected[2];
    expected[2] = spec_update(e.0, e.1, e.2, theta2, -3.0, alpha, LINEAR);
    // state 0 again, from its updated Gaussian, ρ = 1.5
    let theta0b = rec.parameter(0, &mut rng);
    rec.observe_step(0, &feedback(1.5));
    let e = expected[0];
    expected[0] = spec_update(e.0, e.1, e.2, theta0b, 1.5, alpha, LINEAR);

    for (s, want) in expected.iter().enumerate() {
        close3(state_of(rec.learner(s)), *want, &format!("state {s}"));
    }
    assert_eq!(state_of(rec.learner(1)), (0.5, 0.5, 0.0), "state 1 never visited");
    assert_ne!(state_of(rec.learner(0)), (0.5, 0.5, 0.0));
    assert_ne!(state_of(rec.learner(2)), (0.5, 0.5, 0.0));
}

/// Log scale: the parameter is τ = exp θ; the update is in θ space.
#[test]
fn rec_local_log_scale_returns_exp_theta_and_learns_theta() {
    let alpha = 0.2;
    let mut rec = RecLocal::new(2, ParameterScale::Log, RecParams::defaults(ParameterScale::Log, alpha));
    let mut rng = run_rng(22, 0, 0);
    let tau = rec.parameter(1, &mut rng);
    assert!(tau >= (-5.0f64).exp() && tau <= 5.0f64.exp());
    let theta = tau.ln();
    rec.observe_step(1, &feedback(4.0));
    let want = spec_update(0.0, 0.5, 0.0, theta, 4.0, alpha, LOG);
    let got = state_of(rec.learner(1));
    for (g, w, what) in [(got.0, want.0, "μ"), (got.1, want.1, "σ"), (got.2, want.2, "ρ̄")] {
        assert!((g - w).abs() <= 1e-9, "{what}: expected {w}, got {g}");
    }
    assert_eq!(state_of(rec.learner(0)), (0.0, 0.5, 0.0));
}

/// Eq. 8 draws N(μ, σ) and clips (mass piles up on the bounds, it is not
/// re-drawn): μ = 0.9, σ = 0.5 in [0, 1]:
///   P(θ = 1) = P(z ≥ 0.2) = Φ(−0.2) = 0.420740
///   P(θ = 0) = P(z ≤ −1.8) = Φ(−1.8) = 0.035930
/// Unclipped: μ = 0.5, σ = 0.05: sample mean ≈ 0.5, sd ≈ 0.05.
#[test]
fn draws_are_clipped_gaussian() {
    const N: usize = 100_000;
    let mut rng = run_rng(23, 0, 0);
    let g = GaussianReinforce::new(0.9, 0.5, LINEAR, 0.1);
    let (mut at_max, mut at_min) = (0usize, 0usize);
    for _ in 0..N {
        let t = g.draw(&mut rng);
        assert!((0.0..=1.0).contains(&t));
        at_max += usize::from(t == 1.0);
        at_min += usize::from(t == 0.0);
    }
    for (count, p, what) in [(at_max, 0.420740290560897, "P(θ = 1)"), (at_min, 0.035930319112925824, "P(θ = 0)")] {
        let freq = count as f64 / N as f64;
        let se = (p * (1.0 - p) / N as f64).sqrt();
        assert!((freq - p).abs() <= 5.0 * se, "{what}: {freq} vs {p}");
    }

    let g = GaussianReinforce::new(0.5, 0.05, LINEAR, 0.1);
    let xs: Vec<f64> = (0..N).map(|_| g.draw(&mut rng)).collect();
    let mean = xs.iter().sum::<f64>() / N as f64;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (N - 1) as f64;
    assert!((mean - 0.5).abs() <= 5.0 * 0.05 / (N as f64).sqrt(), "mean {mean}");
    assert!((var.sqrt() - 0.05).abs() <= 0.05 * 0.02, "sd {}", var.sqrt());
}

// ---------------------------------------------------------------------------
// REC-global
// ---------------------------------------------------------------------------

/// θ is drawn at begin_episode and held; observe_step does not learn; the
/// end-of-episode update with the return matches MODEL.md §3.2, computed by hand.
#[test]
fn rec_global_holds_theta_for_the_episode_and_learns_from_the_return() {
    let alpha = 0.5;
    let mut rec = RecGlobal::new(ParameterScale::Log, RecParams::defaults(ParameterScale::Log, alpha));
    assert!(!rec.wants_step_feedback());
    let mut rng = run_rng(31, 0, 0);
    let mut expected = (0.0, 0.5, 0.0);
    let mut previous_theta = f64::NAN;
    for (episode, ret) in [-12.0, 3.5, -1.0].into_iter().enumerate() {
        rec.begin_episode(&mut rng);
        let theta = rec.theta();
        assert!((-5.0..=5.0).contains(&theta));
        assert_ne!(theta, previous_theta, "a fresh θ every episode");
        previous_theta = theta;
        let tau = rec.parameter(0, &mut rng);
        close(tau, theta.exp(), "parameter = exp θ");
        for s in [0, 4, 9, 0, 2] {
            assert_eq!(rec.parameter(s, &mut rng), tau, "θ held within episode {episode}");
            rec.observe_step(s, &feedback(100.0)); // ignored by REC-global
        }
        close3(state_of(rec.learner()), expected, "no learning inside an episode");
        rec.end_episode(ret);
        expected = spec_update(expected.0, expected.1, expected.2, theta, ret, alpha, LOG);
        close3(state_of(rec.learner()), expected, &format!("after episode {episode}"));
    }
}

/// Hand numbers for one REC-global update with a chosen θ: the Gaussian of
/// RecGlobal's defaults (Linear: μ = σ = 0.5, α = 0.1) after an episode
/// that drew θ = 0.7 and returned 2 is the "update 1" of
/// gaussian_update_by_hand_uses_old_mu_sigma_and_baseline: (0.54, 0.416, 0.2).
/// Here θ is random, so check the formula with it:
///   μ = 0.5 + 0.1·G·(θ − 0.5), σ = 0.5 + 0.1·G·((θ − 0.5)² − 0.25)/0.5, ρ̄ = 0.1·G
#[test]
fn rec_global_end_of_episode_formula_linear() {
    let mut rec = RecGlobal::new(ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.1));
    let mut rng = run_rng(32, 0, 0);
    rec.begin_episode(&mut rng);
    let theta = rec.parameter(3, &mut rng);
    assert_eq!(theta, rec.theta(), "Linear: ε = θ");
    let g = 2.0;
    rec.end_episode(g);
    let d = theta - 0.5;
    let want_mu = (0.5 + 0.1 * g * d).clamp(0.0, 1.0);
    let want_sigma = (0.5 + 0.1 * g * (d * d - 0.25) / 0.5).clamp(0.001, 5.0);
    close3(state_of(rec.learner()), (want_mu, want_sigma, 0.2), "REC-global");
}

/// ε-greedy that records every parameter it is asked to act with.
struct Recording {
    inner: EpsilonGreedy,
    seen: Vec<f64>,
}

impl Policy for Recording {
    type Scale = <EpsilonGreedy as Policy>::Scale;
    fn num_actions(&self) -> usize {
        self.inner.num_actions()
    }
    fn select<R: rand::Rng + ?Sized>(&mut self, values: &[f64], state: usize, parameter: f64, rng: &mut R) -> usize {
        self.seen.push(parameter);
        self.inner.select(values, state, parameter, rng)
    }
    fn probabilities(&self, values: &[f64], state: usize, parameter: f64, out: &mut [f64]) {
        self.inner.probabilities(values, state, parameter, out)
    }
}

/// Through the Learner: the return fed to REC-global is undiscounted
/// (1 + 2 + 4 = 7 even with γ = 0.5, whose discounted return would be
/// 1 + 0.5·2 + 0.25·4 = 3), and the same ε is used on every step.
///   μ = 0.5 + 0.1·7·(θ − 0.5), σ = 0.5 + 0.1·7·((θ − 0.5)² − 0.25)/0.5, ρ̄ = 0.7
#[test]
fn rec_global_in_the_learner_uses_undiscounted_return() {
    let agent = QLambda::new(4, 2, QLambdaParams::new(0.5, 0.5, 0.9).unwrap()).unwrap();
    let rec = RecGlobal::new(ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.1));
    let policy = Recording { inner: EpsilonGreedy::new(2), seen: Vec::new() };
    let mut learner = Learner::new(agent, policy, rec).unwrap();
    let mut env = Chain::new(2);
    let mut rng = run_rng(33, 0, 0);
    let ep = learner.run_episode(&mut env, 100, &mut rng).unwrap();
    assert_eq!(ep.episode_return, 7.0);
    assert_eq!(ep.length, 3);
    assert_eq!(ep.end, EpisodeEnd::Goal(0));
    let theta = learner.control.theta();
    assert_eq!(learner.policy.seen, vec![theta; 3], "θ held for the whole episode");
    let want = spec_update(0.5, 0.5, 0.0, theta, 7.0, 0.1, LINEAR);
    close3(state_of(learner.control.learner()), want, "after one episode");
}

// ---------------------------------------------------------------------------
// Property tests
// ---------------------------------------------------------------------------

fn rho_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -100.0f64..100.0,
        1 => -1e300f64..1e300,
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(0.0),
    ]
}

fn bounds() -> impl Strategy<Value = RecBounds> {
    (-10.0f64..10.0, 0.01f64..10.0, 1e-3f64..1.0, 0.01f64..5.0).prop_map(|(lo, w, smin, sw)| RecBounds {
        theta_min: lo,
        theta_max: lo + w,
        sigma_min: smin,
        sigma_max: smin + sw,
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Drawn θ always within [θ_min, θ_max]; after arbitrary updates μ stays
    /// within [θ_min, θ_max] and σ within [σ_min, σ_max].
    #[test]
    fn mu_sigma_and_draws_stay_in_bounds(
        b in bounds(),
        u_mu in 0.0f64..=1.0,
        u_sigma in 0.0f64..=1.0,
        alpha in 0.001f64..=1.0,
        updates in prop::collection::vec((0.0f64..=1.0, rho_value()), 1..40),
        seed in any::<u64>(),
    ) {
        let width = b.theta_max - b.theta_min;
        let mu0 = (b.theta_min + u_mu * width).min(b.theta_max);
        let sigma0 = (b.sigma_min + u_sigma * (b.sigma_max - b.sigma_min)).min(b.sigma_max);
        let mut g = GaussianReinforce::new(mu0, sigma0, b, alpha);
        let mut rng = run_rng(seed, 0, 0);
        for (u, rho) in updates {
            for _ in 0..3 {
                let t = g.draw(&mut rng);
                prop_assert!(t >= b.theta_min && t <= b.theta_max, "θ = {} outside {:?}", t, b);
            }
            let theta = (b.theta_min + u * width).min(b.theta_max);
            g.update(theta, rho);
            prop_assert!(g.mu() >= b.theta_min && g.mu() <= b.theta_max, "μ = {} outside {:?}", g.mu(), b);
            prop_assert!(g.sigma() >= b.sigma_min && g.sigma() <= b.sigma_max, "σ = {} outside {:?}", g.sigma(), b);
        }
    }

    /// The same through REC-local (θ from its own draws) and REC-global.
    #[test]
    fn rec_controls_stay_in_bounds(
        rhos in prop::collection::vec((0usize..3, rho_value()), 1..40),
        log in any::<bool>(),
        alpha in 0.001f64..=1.0,
        seed in any::<u64>(),
    ) {
        let scale = if log { ParameterScale::Log } else { ParameterScale::Linear };
        let params = RecParams::defaults(scale, alpha);
        let b = params.bounds;
        let (lo, hi) = (scale.value(b.theta_min), scale.value(b.theta_max));
        let mut local = RecLocal::new(3, scale, params);
        let mut global = RecGlobal::new(scale, params);
        let mut rng = run_rng(seed, 1, 0);
        for (s, rho) in rhos {
            let v = local.parameter(s, &mut rng);
            prop_assert!(v >= lo && v <= hi, "REC-local parameter {} outside [{}, {}]", v, lo, hi);
            local.observe_step(s, &feedback(rho));
            global.begin_episode(&mut rng);
            let v = global.parameter(s, &mut rng);
            prop_assert!(v >= lo && v <= hi, "REC-global parameter {} outside [{}, {}]", v, lo, hi);
            global.end_episode(rho);
            for g in local.learners().iter().chain(std::iter::once(global.learner())) {
                prop_assert!(g.mu() >= b.theta_min && g.mu() <= b.theta_max, "μ = {}", g.mu());
                prop_assert!(g.sigma() >= b.sigma_min && g.sigma() <= b.sigma_max, "σ = {}", g.sigma());
            }
        }
    }
}

/// One state, one action, reward 1, s' = s. REC-local's ρ uses the values
/// after the Q update (A1:33): α = 0.5, γ = 0.5:
///   Δ = 1 + 0.5·0 − 0 = 1, Q(0,0) = 0.5
///   ρ = 1 + 0.5·Q(0,0) = 1.25 (with the values before the update: 1)
///   μ, σ, ρ̄ = spec_update(0.5, 0.5, 0, θ, 1.25, α_REC = 0.1)
#[test]
fn rec_local_in_the_learner_uses_rho_after_the_q_update() {
    struct Loop;
    impl Environment for Loop {
        fn num_states(&self) -> usize {
            1
        }
        fn num_actions(&self) -> usize {
            1
        }
        fn reset<R: rand::Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
            0
        }
        fn step<R: rand::Rng + ?Sized>(&mut self, _action: usize, _rng: &mut R) -> Step {
            Step { state: 0, reward: 1.0, terminal: false }
        }
    }
    let agent = QLambda::new(1, 1, QLambdaParams::new(0.5, 0.5, 0.9).unwrap()).unwrap();
    let rec = RecLocal::new(1, ParameterScale::Linear, RecParams::defaults(ParameterScale::Linear, 0.1));
    let policy = Recording { inner: EpsilonGreedy::new(1), seen: Vec::new() };
    let mut learner = Learner::new(agent, policy, rec).unwrap();
    let mut rng = run_rng(34, 0, 0);
    learner.run_continuing(&mut Loop, 1, &mut rng, |_, _| {}).unwrap();
    assert_eq!(learner.agent.value(0, 0), 0.5);
    let theta = learner.policy.seen[0];
    let want = spec_update(0.5, 0.5, 0.0, theta, 1.25, 0.1, LINEAR);
    close3(state_of(learner.control.learner(0)), want, "REC-local after one step");
    close(learner.control.learner(0).baseline(), 0.125, "ρ̄ = 0.1·1.25");
}

proptest! {
    /// The step loop's unchecked reads of REC-local's table pick the right
    /// Gaussian: against one Gaussian per state kept by hand, every
    /// `parameter_unchecked` is exp(θ) of that state's draw from the same
    /// stream, and every `observe_step_unchecked` is that state's update with
    /// θ and ρ; the same through a `SlotControl`, and through the checked
    /// `parameter` and `observe_step`.
    #[test]
    fn the_unchecked_reads_are_the_state_s_gaussian(
        states in 1usize..30,
        steps in prop::collection::vec((any::<prop::sample::Index>(), -10.0f64..10.0), 1..40),
        seed in any::<u64>(),
    ) {
        let params = RecParams::defaults(ParameterScale::Log, 0.5);
        let mut by_hand = vec![params.learner(); states];
        let mut checked = RecLocal::new(states, ParameterScale::Log, params);
        let mut unchecked = checked.clone();
        let mut slot = SlotControl::Local(checked.clone());
        let mut rngs = [0, 1, 2, 3].map(|_| run_rng(seed, 0, 0));
        for (pick, rho) in steps {
            let state = pick.index(states);
            let theta = by_hand[state].draw(&mut rngs[0]);
            let expected = ParameterScale::Log.value(theta);
            // SAFETY: `state < states`, the tables' size.
            let (value, via_slot) = unsafe {
                (unchecked.parameter_unchecked(state, &mut rngs[1]), slot.parameter_unchecked(state, &mut rngs[2]))
            };
            let via_checked = checked.parameter(state, &mut rngs[3]);
            for got in [value, via_slot, via_checked] {
                prop_assert_eq!(got.to_bits(), expected.to_bits());
            }
            by_hand[state].update(theta, rho);
            // SAFETY: as above.
            unsafe {
                unchecked.observe_step_unchecked(state, &feedback(rho));
                slot.observe_step_unchecked(state, &feedback(rho));
            }
            checked.observe_step(state, &feedback(rho));
        }
        let SlotControl::Local(slot) = slot else { unreachable!("built as Local") };
        for control in [&unchecked, &slot, &checked] {
            prop_assert_eq!(control.learners(), &by_hand[..]);
        }
        prop_assert!(rngs.iter().all(|rng| *rng == rngs[0]), "one stream's draws each");
    }
}

proptest! {
    /// A log-scale REC-local parameter is exp(θ) of the clipped draw, bit for
    /// bit, whatever the θ bounds: inside ±512, where it skips `exp`'s range
    /// test, and past them (θ up to ±800: e^θ overflows to ∞ or is subnormal
    /// or 0), where it must not. μ₀ is anywhere in the bounds, σ₀ up to 5.
    #[test]
    fn a_log_parameter_is_exp_of_the_draw_within_any_bounds(
        (theta_min, theta_max, mu_init) in prop_oneof![
            (-800.0f64..800.0, -800.0f64..800.0),
            (-511.0f64..511.0, -511.0f64..511.0),
            (-1e-15f64..1e-15, -1e-15f64..1e-15),
        ].prop_flat_map(|(a, b)| { let (low, high) = (a.min(b), a.max(b)); (Just(low), Just(high), low..=high) }),
        sigma_init in 0.001f64..5.0,
        seed in any::<u64>(),
    ) {
        let mut params = RecParams::defaults(ParameterScale::Log, 0.5);
        params.bounds.theta_min = theta_min;
        params.bounds.theta_max = theta_max;
        params.mu_init = mu_init;
        params.sigma_init = sigma_init;
        let learner = params.learner();
        let mut control = RecLocal::new(1, ParameterScale::Log, params);
        let (mut by_hand, mut rng) = (run_rng(seed, 0, 0), run_rng(seed, 0, 0));
        for _ in 0..20 {
            let theta = learner.draw(&mut by_hand);
            let expected = rec_lambda::math::exp(theta);
            prop_assert_eq!(control.parameter(0, &mut rng).to_bits(), expected.to_bits(), "θ = {}", theta);
        }
    }
}

#[test]
#[should_panic(expected = "state 5 of a REC-local control for 5 states")]
fn rec_local_refuses_a_state_past_its_table() {
    let mut control = RecLocal::new(5, ParameterScale::Log, RecParams::defaults(ParameterScale::Log, 0.5));
    control.parameter(5, &mut run_rng(1, 0, 0));
}

#[test]
#[should_panic(expected = "state 7 of a REC-local control for 5 states")]
fn rec_local_refuses_feedback_for_a_state_past_its_table() {
    let mut control = RecLocal::new(5, ParameterScale::Log, RecParams::defaults(ParameterScale::Log, 0.5));
    control.observe_step(7, &feedback(1.0));
}
