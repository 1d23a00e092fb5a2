//! A chunk of a cell's runs on concrete types: the step loop, compiled once
//! per task × policy × control, and what it records.

use std::ops::Range;

use super::dispatch::{LearnerSpec, LearnerVisitor, with_learner};
use super::horizon::Horizon;
use super::numerical::{NumericalError, check_learner, stats_finite};
use super::record::{CellStats, ContinuingRecorder, EpisodicRecorder, MetricNames, SlotMean, StateMetric};
use crate::agent::QLambda;
use crate::control::ParameterControl;
use crate::env::Environment;
use crate::policy::Policy;
use crate::run::{Learner, run_rng};
use crate::settings::Values;
use crate::stats::RunningStats;

/// What [`run_chunk`](super::run_chunk) hands over at
/// the end of every run: the run index and the agent as the run left it (its
/// learned `Q(s,a)`).
pub type RunObserver<'a> = &'a (dyn Fn(u64, &QLambda) + Sync);

/// Runs one chunk of a cell on a custom task: monomorphised per task when
/// it is registered ([`Registry::register`](super::Registry::register)).
pub(crate) type ChunkRunner = fn(&Job<'_>, &Values) -> Result<CellStats, NumericalError>;

/// A chunk of runs of one cell, to be run on a concrete environment (the
/// cell's task, which [`EnvironmentSpec::with_env`](super::EnvironmentSpec::with_env)
/// or a registered runner builds) with a concrete learner, which
/// [`with_learner`] builds, so that [`Job::simulate`] is compiled once per
/// combination and its loop has no dynamic dispatch.
pub(crate) struct Job<'a> {
    /// The cell's learner.
    pub(super) learner: LearnerSpec,
    /// The cell's run length.
    pub(super) horizon: Horizon,
    /// The cell's learning-curve bin width.
    pub(super) curve_bin: u64,
    /// The experiment's seed.
    pub(super) seed: u64,
    /// The cell's key, which seeds its runs with `seed`.
    pub(super) key: u64,
    /// The runs of the chunk.
    pub(super) runs: Range<u64>,
    /// The metrics the cell records.
    pub(super) names: &'a MetricNames,
    /// The task's number of goals, from its declaration (as `names`).
    pub(super) goals: usize,
    /// Called after each run.
    pub(super) on_run_done: &'a (dyn Fn(u64) + Sync),
    /// Handed each finished run's agent ([`run_chunk`](super::run_chunk)).
    pub(super) on_agent: Option<RunObserver<'a>>,
}

impl Job<'_> {
    /// Runs the chunk on `env`: the built-in tasks' visitor and a custom
    /// task's runner both call this.
    pub(crate) fn on_env<E: Environment + Clone + Send + Sync>(&self, env: E) -> Result<CellStats, NumericalError> {
        with_learner(&self.learner, env.num_states(), env.num_actions(), Simulate { job: self, env })
            .expect("a validated cell builds a learner for its own task")
    }

    fn simulate<E, P, C, L, A>(&self, env: E, learner: Learner<P, C, L, A>) -> Result<CellStats, NumericalError>
    where
        E: Environment + Clone,
        P: Policy + Clone,
        C: ParameterControl + Clone,
        L: ParameterControl + Clone,
        A: ParameterControl + Clone,
    {
        let names = self.names;
        let mut stats = CellStats::new(names, self.horizon.bins(self.curve_bin), env.num_states());
        for run in self.runs.clone() {
            let mut rng = run_rng(self.seed, self.key, run);
            let mut env = env.clone();
            let mut learner = learner.clone();
            match self.horizon {
                Horizon::Steps { steps } => {
                    let mut recorder = ContinuingRecorder::new(steps, self.curve_bin);
                    learner
                        .run_continuing_observed(&mut env, steps, &mut rng, |t, r, learner| {
                            if let Some(bin) = recorder.reward(t, r, &mut stats) {
                                record_slot_means(learner, names, &mut stats.curve[bin]);
                            }
                        })
                        .expect("the learner is built for this task");
                    recorder.finish(&mut stats);
                }
                Horizon::Episodes { episodes, max_steps } => {
                    let mut recorder = EpisodicRecorder::new(episodes, self.curve_bin, self.goals);
                    for i in 0..episodes {
                        let episode = learner
                            .run_episode(&mut env, max_steps, &mut rng)
                            .expect("the learner is built for this task");
                        if let Some(bin) = recorder.episode(i, &episode, &mut stats) {
                            record_slot_means(&learner, names, &mut stats.curve[bin]);
                        }
                    }
                    recorder.finish(&mut stats);
                }
            }
            check_learner(&learner, run)?;
            if !stats_finite(&stats) {
                return Err(NumericalError { runs: run..run + 1, what: "rewards or statistics over runs" });
            }
            record_states(&learner, &mut stats);
            if let Some(on_agent) = self.on_agent {
                on_agent(run, &learner.agent);
            }
            (self.on_run_done)(run);
        }
        Ok(stats)
    }
}

struct Simulate<'a, E> {
    job: &'a Job<'a>,
    env: E,
}

impl<E: Environment + Clone> LearnerVisitor for Simulate<'_, E> {
    type Output = Result<CellStats, NumericalError>;
    fn visit<P, C, L, A>(self, learner: Learner<P, C, L, A>) -> Self::Output
    where
        P: Policy + Clone + Send + Sync + 'static,
        C: ParameterControl + Clone + Send + Sync + 'static,
        L: ParameterControl + Clone + Send + Sync + 'static,
        A: ParameterControl + Clone + Send + Sync + 'static,
    {
        self.job.simulate(self.env, learner)
    }
}

/// Adds the end-of-run per-state values of `learner` (see [`StateMetric`]):
/// those the cell's metrics have.
fn record_states<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl>(
    learner: &Learner<P, C, L, A>,
    stats: &mut CellStats,
) {
    for (state, metrics) in stats.states.iter_mut().enumerate() {
        let values = [
            (StateMetric::Mu, learner.control.learned_mean(state)),
            (StateMetric::Epsilon, learner.policy.exploration_rate(state)),
            (StateMetric::MuLambda, learner.lambda_control.learned_mean(state)),
            (StateMetric::MuAlpha, learner.alpha_control.learned_mean(state)),
        ];
        for (metric, value) in values {
            if let (Some(value), Some(stat)) = (value, metrics.get_mut(metric as usize)) {
                stat.push(value);
            }
        }
    }
}

/// Adds the slots' global means μ at the end of a curve bin, for an
/// extended cell ([`SlotMean`]); a slot without one (fixed, REC-local) adds
/// nothing.
fn record_slot_means<P, C: ParameterControl, L: ParameterControl, A: ParameterControl>(
    learner: &Learner<P, C, L, A>,
    names: &MetricNames,
    bin: &mut [RunningStats],
) {
    let means = [
        (SlotMean::Exploration, learner.control.global_mean()),
        (SlotMean::Lambda, learner.lambda_control.global_mean()),
        (SlotMean::Alpha, learner.alpha_control.global_mean()),
    ];
    for (slot, mean) in means {
        if let (Some(mean), Some(column)) = (mean, names.slot_mean_column(slot)) {
            bin[column].push(mean);
        }
    }
}
