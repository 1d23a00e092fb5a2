//! Numerical hardening: no NaN or infinity reaches Q, μ, σ or the results of
//! a valid cell, at the extremes of every setting; beyond the allowed
//! extremes, a run reports a `NumericalError` instead of returning garbage.

use rand::Rng;
use rec_lambda::agent::{QLambda, QLambdaParams};
use rec_lambda::control::{Fixed, ParameterControl, RecGlobal, RecLocal, RecParams};
use rec_lambda::env::{Environment, MOUNTAIN_CAR_BINS, Step, TwoGoalSettings};
use rec_lambda::experiment::{
    CellSpec, CellStats, ControlSpec, EnvironmentSpec, Horizon, MAX_REWARD_SCALE, MetaSpec, NumericalError, PolicyKind,
    PolicySpec, check_learner, run_cell,
};
use rec_lambda::policy::{EpsilonGreedy, MaxBoltzmann, ParameterScale, Policy, Softmax, VdbeSoftmax};
use rec_lambda::run::{Learner, run_rng};

const RUNS: u64 = 3;

fn crawler(noise: f64) -> EnvironmentSpec {
    EnvironmentSpec::Crawler { reward_noise_sd: noise }
}

fn two_goals(settings: TwoGoalSettings) -> EnvironmentSpec {
    EnvironmentSpec::TwoGoalMountainCar { bins: MOUNTAIN_CAR_BINS, settings }
}

/// A start close to the right goal, so that short episodes end at a goal and
/// the goal rewards count.
fn near_the_goal(settings: TwoGoalSettings) -> EnvironmentSpec {
    two_goals(TwoGoalSettings { start_position: 0.4, start_velocity: 0.03, ..settings })
}

fn cell(environment: EnvironmentSpec, agent: QLambdaParams, kind: PolicyKind, control: ControlSpec) -> CellSpec {
    let horizon = match environment {
        EnvironmentSpec::Crawler { .. } => Horizon::Steps { steps: 400 },
        _ => Horizon::Episodes { episodes: 8, max_steps: 150 },
    };
    let curve_bin = if let Horizon::Steps { .. } = horizon { 100 } else { 2 };
    CellSpec {
        environment,
        agent,
        policy: PolicySpec::new(kind),
        control,
        horizon,
        curve_bin,
        meta: MetaSpec::default(),
    }
}

/// Fixed (at a middling value), REC-local and REC-global with the defaults.
fn every_control(kind: PolicyKind, alpha: f64) -> [ControlSpec; 3] {
    let value = match kind.scale() {
        ParameterScale::Linear => 0.2,
        ParameterScale::Log => 1.0,
    };
    let rec = RecParams::defaults(kind.scale(), alpha);
    [ControlSpec::Fixed { value }, ControlSpec::RecLocal(rec), ControlSpec::RecGlobal(rec)]
}

/// Every output statistic of `stats` is finite: means, standard errors (two
/// runs or more) and the summary's confidence intervals.
fn assert_finite(stats: &CellStats, what: &str) {
    let check = |m: &rec_lambda::stats::RunningStats, part: &str| {
        if m.count() == 0 {
            return;
        }
        assert!(m.mean().is_finite(), "{what}: {part} mean {}", m.mean());
        if m.count() >= 2 {
            assert!(m.sem().is_finite(), "{what}: {part} sem {}", m.sem());
        }
    };
    assert!(stats.runs() >= 2, "{what}: {} runs", stats.runs());
    for m in &stats.summary {
        check(m, "summary");
        // Every 95% interval lies within mean ± t(0.975, 1)·sem.
        let half = rec_lambda::stats::T_975_MAX * m.sem();
        let (low, high) = (m.mean() - half, m.mean() + half);
        assert!(low.is_finite() && high.is_finite(), "{what}: summary ci95 bound ({low}, {high})");
    }
    for m in stats.curve.iter().flatten() {
        check(m, "curve");
    }
    for m in stats.states.iter().flatten() {
        check(m, "state");
    }
}

/// Validates `cell` (it must be valid), runs it, and checks every output.
fn run_valid(cell: &CellSpec, what: &str) -> CellStats {
    let cell = cell.clone().validated().unwrap_or_else(|e| panic!("{what}: should be valid: {e}"));
    let stats = run_cell(&cell, 1, 0..RUNS, &|_| {}).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert_finite(&stats, what);
    stats
}

/// Runs a cell that need not be valid: finite results or a `NumericalError`,
/// never non-finite numbers in `Ok`.
fn finite_or_error(cell: &CellSpec, what: &str) -> Result<CellStats, NumericalError> {
    let result = run_cell(cell, 1, 0..RUNS, &|_| {});
    if let Ok(stats) = &result {
        assert_finite(stats, what);
    }
    result
}

#[test]
fn alpha_lambda_and_gamma_of_one_stay_finite_for_every_policy_and_control() {
    let agent = QLambdaParams::new(1.0, 1.0, 1.0).unwrap();
    for kind in PolicyKind::ALL {
        for control in every_control(kind, 1.0) {
            for environment in [crawler(1.0), two_goals(TwoGoalSettings::default())] {
                let what = format!("{} {} {}, α = λ = γ = 1", environment.kind(), kind.name(), control.name());
                run_valid(&cell(environment, agent, kind, control), &what);
            }
        }
    }
}

#[test]
fn the_smallest_trace_threshold_and_other_traces_zeroed_stay_finite() {
    let agent = QLambdaParams {
        trace_threshold: f64::MIN_POSITIVE,
        zero_other_traces: true,
        ..QLambdaParams::new(1.0, 1.0, 1.0).unwrap()
    };
    for kind in PolicyKind::ALL {
        let control = every_control(kind, 1.0)[1];
        run_valid(&cell(near_the_goal(TwoGoalSettings::default()), agent, kind, control), kind.name());
    }
}

#[test]
fn fixed_temperature_and_sensitivity_at_e_to_the_plus_minus_5_stay_finite() {
    let agent = QLambdaParams::new(1.0, 1.0, 1.0).unwrap();
    for kind in [PolicyKind::Softmax, PolicyKind::VdbeSoftmax] {
        for value in [(-5f64).exp(), 5f64.exp()] {
            let control = ControlSpec::Fixed { value };
            for environment in [crawler(1.0), near_the_goal(TwoGoalSettings::default())] {
                let what = format!("{} {} fixed {value}", environment.kind(), kind.name());
                run_valid(&cell(environment, agent, kind, control), &what);
            }
        }
    }
}

/// REC with θ held at a bound (a narrow interval there), at the default
/// bounds ±5 and at the widest allowed, ±700 (τ, φ ≈ 1e±304).
#[test]
fn rec_theta_at_its_bounds_stays_finite() {
    let agent = QLambdaParams::new(1.0, 1.0, 1.0).unwrap();
    for kind in [PolicyKind::Softmax, PolicyKind::VdbeSoftmax] {
        for (low, high) in
            [(-5.0, 5.0), (-5.0, -4.999), (4.999, 5.0), (-700.0, 700.0), (-700.0, -699.9), (699.9, 700.0)]
        {
            let mut rec = RecParams::defaults(kind.scale(), 1.0);
            rec.bounds.theta_min = low;
            rec.bounds.theta_max = high;
            rec.mu_init = if low < 0.0 { low } else { high };
            for control in [ControlSpec::RecLocal(rec), ControlSpec::RecGlobal(rec)] {
                for environment in [crawler(1.0), near_the_goal(TwoGoalSettings::default())] {
                    let what = format!("{} {} {} θ ∈ [{low}, {high}]", environment.kind(), kind.name(), control.name());
                    run_valid(&cell(environment, agent, kind, control), &what);
                }
            }
        }
    }
    for kind in [PolicyKind::Egreedy, PolicyKind::Mbe] {
        for (low, high, mu) in [(0.0, 1e-9, 0.0), (1.0 - 1e-9, 1.0, 1.0)] {
            let mut rec = RecParams::defaults(kind.scale(), 1.0);
            (rec.bounds.theta_min, rec.bounds.theta_max, rec.mu_init) = (low, high, mu);
            let what = format!("{} ε ∈ [{low}, {high}]", kind.name());
            run_valid(&cell(crawler(1.0), agent, kind, ControlSpec::RecLocal(rec)), &what);
        }
    }
}

/// σ at the extremes of what validation allows: up to 1e100, down to the
/// smallest normal number.
#[test]
fn rec_sigma_at_its_bounds_stays_finite() {
    let agent = QLambdaParams::new(1.0, 1.0, 1.0).unwrap();
    for kind in PolicyKind::ALL {
        for (sigma_min, sigma_init, sigma_max) in
            [(1e99, 1e100, RecParams::MAX_SIGMA), (f64::MIN_POSITIVE, f64::MIN_POSITIVE, 1e-300)]
        {
            let mut rec = RecParams::defaults(kind.scale(), 1.0);
            (rec.bounds.sigma_min, rec.sigma_init, rec.bounds.sigma_max) = (sigma_min, sigma_init, sigma_max);
            for control in [ControlSpec::RecLocal(rec), ControlSpec::RecGlobal(rec)] {
                for environment in [crawler(MAX_REWARD_SCALE), near_the_goal(TwoGoalSettings::default())] {
                    let what = format!(
                        "{} {} {} σ ∈ [{sigma_min}, {sigma_max}]",
                        environment.kind(),
                        kind.name(),
                        control.name()
                    );
                    run_valid(&cell(environment, agent, kind, control), &what);
                }
            }
        }
    }
}

/// Rewards at the largest allowed scale, 1e100, in every policy and control,
/// with VDBE's sensitivity at its smallest, e^−700 (so |α·Δ·e|/φ overflows
/// to ∞ and ε(s) moves by the exact limit, exp(−∞) = 0).
#[test]
fn rewards_at_the_allowed_scale_stay_finite() {
    let agent = QLambdaParams::new(1.0, 1.0, 1.0).unwrap();
    let big = TwoGoalSettings {
        step_reward: -MAX_REWARD_SCALE,
        right_goal_reward: MAX_REWARD_SCALE,
        left_goal_reward: -MAX_REWARD_SCALE,
        ..Default::default()
    };
    for kind in PolicyKind::ALL {
        let mut controls = every_control(kind, 1.0).to_vec();
        if kind == PolicyKind::VdbeSoftmax {
            controls.push(ControlSpec::Fixed { value: (-700f64).exp() });
            let mut rec = RecParams::defaults(kind.scale(), 1.0);
            (rec.bounds.theta_min, rec.bounds.theta_max, rec.mu_init) = (-700.0, -699.0, -700.0);
            controls.push(ControlSpec::RecLocal(rec));
        }
        for control in controls {
            for environment in [crawler(MAX_REWARD_SCALE), near_the_goal(big.clone()), two_goals(big.clone())] {
                let what = format!("{} {} {} at rewards of 1e100", environment.kind(), kind.name(), control.name());
                run_valid(&cell(environment, agent, kind, control), &what);
            }
        }
    }
}

/// Past 1e100 validation refuses the rewards, naming the setting; run anyway,
/// a cell gives finite results or a `NumericalError`, and it does give the
/// error once the arithmetic really overflows f64 (variances of returns
/// near 1e300, Q values near f64::MAX).
#[test]
fn rewards_beyond_the_scale_are_refused_and_never_give_garbage() {
    let agent = QLambdaParams::new(1.0, 1.0, 1.0).unwrap();
    let right = TwoGoalSettings { right_goal_reward: 1e300, ..Default::default() };
    // Both goals a short way off, worth ±1e300: returns across runs differ by
    // about 1e300, and their variance overflows.
    let both = TwoGoalSettings {
        right_goal_reward: 1e300,
        left_goal_reward: -1e300,
        left_goal_position: 0.45,
        start_position: 0.47,
        ..Default::default()
    };
    let step = TwoGoalSettings { step_reward: -1e300, ..Default::default() };
    let max = TwoGoalSettings { step_reward: f64::MAX, right_goal_reward: f64::MAX, ..Default::default() };
    // (environment, the key validation names, how many of the 12 policy ×
    // control cells must overflow)
    let cases = [
        (near_the_goal(right), "right_goal_reward", 0),
        (near_the_goal(step), "step_reward", 0),
        (two_goals(both), "left_goal_reward", 6),
        (two_goals(max), "step_reward", 12),
        (crawler(1e150), "reward_noise_sd", 0),
        (crawler(1e160), "reward_noise_sd", 12),
    ];
    for (environment, key, must_overflow) in cases {
        let mut errors = 0;
        for kind in PolicyKind::ALL {
            for control in every_control(kind, 1.0) {
                let cell = cell(environment.clone(), agent, kind, control);
                let what = format!("{} {} {} with {key} too large", environment.kind(), kind.name(), control.name());
                let err = cell.clone().validated().expect_err(&what);
                assert_eq!(err.setting().path, format!("environment.{key}"), "{what}: {err}");
                assert!(err.to_string().contains("1e100"), "{what}: {err}");
                if let Err(e) = finite_or_error(&cell, &what) {
                    assert!(e.runs.end <= RUNS && e.runs.start < e.runs.end && !e.what.is_empty(), "{what}: {e}");
                    errors += 1;
                }
            }
        }
        assert!(errors >= must_overflow, "{} with {key}: {errors} of 12 cells overflowed", environment.kind());
    }
}

#[test]
fn a_numerical_error_names_the_run_and_what_overflowed() {
    let agent = QLambdaParams::new(1.0, 0.95, 1.0).unwrap();
    let control = every_control(PolicyKind::Egreedy, 1.0)[0];
    let err = run_cell(&cell(crawler(1e160), agent, PolicyKind::Egreedy, control), 1, 0..RUNS, &|_| {}).unwrap_err();
    let message = err.to_string();
    assert!(message.contains("run") && message.contains("non-finite"), "{message}");
    let max = TwoGoalSettings { step_reward: f64::MAX, ..Default::default() };
    let err = run_cell(&cell(two_goals(max), agent, PolicyKind::Egreedy, control), 1, 0..RUNS, &|_| {}).unwrap_err();
    assert_eq!(err.runs, 0..1, "{err}");
    assert!(err.to_string().starts_with("run 0 produced non-finite"), "{err}");
}

// ---------------------------------------------------------------------------
// A NaN injected into a run
// ---------------------------------------------------------------------------

/// A ring of 5 states, 3 actions (stay, forward, back), reward 1 per step,
/// then `poison` from step `after` on.
#[derive(Clone)]
struct Poisoned {
    state: usize,
    t: u64,
    after: u64,
    poison: f64,
}

impl Environment for Poisoned {
    fn num_states(&self) -> usize {
        5
    }
    fn num_actions(&self) -> usize {
        3
    }
    fn reset<R: Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
        self.state = 0;
        0
    }
    fn step<R: Rng + ?Sized>(&mut self, action: usize, _rng: &mut R) -> Step {
        self.state = (self.state + [0, 1, 4][action]) % 5;
        self.t += 1;
        Step { state: self.state, reward: if self.t > self.after { self.poison } else { 1.0 }, terminal: false }
    }
}

/// Runs `steps` steps on the poisoned ring, then checks the learner.
fn poisoned_run<P: Policy, C: ParameterControl>(
    policy: P,
    control: C,
    poison: f64,
    steps: u64,
) -> Result<(), NumericalError> {
    let mut env = Poisoned { state: 0, t: 0, after: 50, poison };
    let agent = QLambda::new(5, 3, QLambdaParams::new(0.5, 0.9, 0.9).unwrap()).unwrap();
    let mut learner = Learner::new(agent, policy, control).unwrap();
    let mut rng = run_rng(1, 2, 3);
    learner.run_continuing(&mut env, steps, &mut rng, |_, _| {}).unwrap();
    check_learner(&learner, 7)
}

fn every_policy_and_control(poison: f64, steps: u64) -> Vec<(String, Result<(), NumericalError>)> {
    let linear = RecParams::defaults(ParameterScale::Linear, 0.5);
    let log = RecParams::defaults(ParameterScale::Log, 0.5);
    vec![
        ("egreedy fixed".into(), poisoned_run(EpsilonGreedy::new(3), Fixed::new(0.1), poison, steps)),
        (
            "egreedy rec-local".into(),
            poisoned_run(EpsilonGreedy::new(3), RecLocal::new(5, ParameterScale::Linear, linear), poison, steps),
        ),
        (
            "softmax rec-local".into(),
            poisoned_run(Softmax::new(3), RecLocal::new(5, ParameterScale::Log, log), poison, steps),
        ),
        (
            "softmax rec-global".into(),
            poisoned_run(Softmax::new(3), RecGlobal::new(ParameterScale::Log, log), poison, steps),
        ),
        (
            "mbe rec-global".into(),
            poisoned_run(
                MaxBoltzmann::new(3, 1.0).unwrap(),
                RecGlobal::new(ParameterScale::Linear, linear),
                poison,
                steps,
            ),
        ),
        ("vdbe fixed".into(), poisoned_run(VdbeSoftmax::new(5, 3, 1.0).unwrap(), Fixed::new(1.0), poison, steps)),
        (
            "vdbe rec-local".into(),
            poisoned_run(
                VdbeSoftmax::new(5, 3, 1.0).unwrap(),
                RecLocal::new(5, ParameterScale::Log, log),
                poison,
                steps,
            ),
        ),
    ]
}

#[test]
fn a_clean_run_passes_the_check() {
    for (what, result) in every_policy_and_control(f64::NAN, 50) {
        assert_eq!(result, Ok(()), "{what}: no NaN yet");
    }
}

/// A NaN reward poisons Q (and μ, σ, ρ̄ or ε(s) after it): the run goes on
/// without a panic, even where every value of a state is NaN, and the check
/// reports it.
#[test]
fn a_nan_reward_is_reported_not_hidden() {
    for (what, result) in every_policy_and_control(f64::NAN, 2000) {
        let err = result.expect_err(&what);
        assert_eq!(err.runs, 7..8, "{what}");
        assert_eq!(err.what, "action values Q(s,a)", "{what}");
        assert!(err.to_string().starts_with("run 7 produced non-finite action values"), "{what}: {err}");
    }
}

#[test]
fn an_infinite_reward_is_reported_not_hidden() {
    for poison in [f64::INFINITY, f64::NEG_INFINITY] {
        for (what, result) in every_policy_and_control(poison, 2000) {
            assert!(result.is_err(), "{what}: reward {poison}");
        }
    }
}
