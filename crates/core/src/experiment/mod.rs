//! Experiments: cells of resolved settings, each run many times in parallel.
//!
//! A cell's runs are split into fixed chunks of [`CHUNK_RUNS`] runs. Chunks run
//! in parallel (rayon); each folds its runs into its statistics in run order,
//! and the chunks are merged in chunk order. The grouping never depends on the
//! thread count, so neither do the bits of any result.

mod controls;
mod dispatch;
mod environments;
mod meta;
mod policies;
mod record;
mod spec;

pub use controls::{
    ControlDecl, ControlKind, ControlSpec, DEFAULT_ADVANTAGE_CLIP, DEFAULT_SEGMENT_STEPS, EXPLORATION_CONTROL,
    EXPLORATION_VALUE, REC_ADVANTAGE, REC_ADVANTAGE_CLIP, REC_RHO, REC_SEGMENT_STEPS, REC_SETTINGS,
    REC_SHARED_SETTINGS, SegmentParams,
};
pub use dispatch::{EnvironmentChoice, LearnerSpec, LearnerVisitor, Registry, RegistryError, with_learner};
pub use environments::{
    BINS, CustomEntry, CustomEnvironment, CustomSpec, ENVIRONMENT_KIND, EnvironmentDecl, EnvironmentKind,
    EnvironmentSpec, EnvironmentVisitor, MAX_STATE_ACTION_PAIRS, REWARD_NOISE_SD, TWO_GOAL_SETTINGS,
};
pub use meta::{META_SECTION, MetaDecl, MetaParam, MetaSlot, MetaSpec};
pub use policies::{BOLTZMANN_TEMPERATURE, EXPLORATION_POLICY, PolicyDecl, PolicyKind, PolicySpec};
pub use record::{
    CellStats, ContinuingRecorder, EpisodicMetric, EpisodicRecorder, MetricNames, SlotMean, StateMetric, bin_count,
};
pub use spec::{
    AGENT_ALPHA, AGENT_GAMMA, AGENT_LAMBDA, CURVE_BIN, CellSpec, HORIZON_SETTINGS, Horizon, MAX_CURVE_POINTS,
    MAX_EPISODE_STEPS, MAX_REWARD_SCALE, Q_INIT, RUN_EPISODES, RUN_STEPS, TRACE_THRESHOLD, ZERO_OTHER_TRACES,
    cell_settings,
};

use std::ops::Range;

use rayon::prelude::*;

use crate::agent::QLambda;
use crate::control::ParameterControl;
use crate::env::Environment;
use crate::policy::Policy;
use crate::run::{Learner, run_rng};
use crate::stats::{RunningStats, T_975_MAX};

/// Runs per chunk: the unit of parallel work and of merging.
pub const CHUNK_RUNS: u64 = 8;

/// The statistics of runs `runs` of `cell`, in an experiment seeded `seed`.
///
/// `on_run_done` is called after each run (from any thread), for progress.
///
/// `cell` must be [validated](CellSpec::validated). A run whose learned
/// numbers or rewards stop being finite, or statistics over the runs that
/// overflow, give a [`NumericalError`], never non-finite numbers in `Ok`.
///
/// ```
/// use rec_lambda::agent::QLambdaParams;
/// use rec_lambda::control::RecParams;
/// use rec_lambda::experiment::*;
/// use rec_lambda::policy::ParameterScale;
///
/// let cell = CellSpec {
///     environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
///     agent: QLambdaParams::new(1.0, 0.95, 0.9)?,
///     policy: PolicySpec::new(PolicyKind::Egreedy),
///     control: ControlSpec::RecLocal(RecParams::defaults(ParameterScale::Linear, 1.0)),
///     horizon: Horizon::Steps { steps: 5000 },
///     curve_bin: 100,
///     meta: MetaSpec::default(),
/// };
/// let stats = run_cell(&cell, 1, 0..16, &|_| {})?;
/// assert_eq!(stats.runs(), 16);
/// assert_eq!(stats.curve.len(), 50); // 5000 steps in bins of 100
/// assert!(stats.summary[0].mean() > 0.5); // average reward per step (random: 0)
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run_cell(
    cell: &CellSpec,
    seed: u64,
    runs: Range<u64>,
    on_run_done: &(dyn Fn(u64) + Sync),
) -> Result<CellStats, NumericalError> {
    let chunks: Vec<Range<u64>> =
        runs.clone().step_by(CHUNK_RUNS as usize).map(|start| start..(start + CHUNK_RUNS).min(runs.end)).collect();
    fold(run_ranges(cell, seed, &chunks, on_run_done, None)?, runs)
        .map(|total| total.unwrap_or_else(|| CellStats::new(&metric_names(cell), bins(cell), 0)))
}

/// The statistics of chunks `chunks` of a cell with `runs` runs, one
/// [`CellStats`] per chunk (chunk `k` is runs `k·CHUNK_RUNS ..`), unmerged:
/// the unit that shards and resumed sweeps store. [`fold`] merges them.
pub fn run_chunks(
    cell: &CellSpec,
    seed: u64,
    runs: u64,
    chunks: Range<usize>,
    on_run_done: &(dyn Fn(u64) + Sync),
) -> Result<Vec<CellStats>, NumericalError> {
    let ranges: Vec<Range<u64>> =
        chunks.map(|k| (k as u64 * CHUNK_RUNS)..((k as u64 + 1) * CHUNK_RUNS).min(runs)).collect();
    run_ranges(cell, seed, &ranges, on_run_done, None)
}

/// What [`run_chunks_observed`] hands over at the end of every run: the run
/// index and the agent as the run left it (its learned `Q(s,a)`).
pub type RunObserver<'a> = &'a (dyn Fn(u64, &QLambda) + Sync);

/// [`run_chunks`], also calling `on_agent(run, agent)` once at the end of
/// every run that finished with finite numbers, before `on_run_done(run)`,
/// from the thread that ran it (so in no particular order across chunks).
///
/// The observer is called once per run, never inside the step loop, which
/// stays monomorphised; the statistics, and every random draw, are those of
/// [`run_chunks`] bit for bit.
///
/// ```
/// use std::sync::Mutex;
/// use rec_lambda::agent::QLambdaParams;
/// use rec_lambda::control::RecParams;
/// use rec_lambda::experiment::*;
/// use rec_lambda::policy::ParameterScale;
///
/// let cell = CellSpec {
///     environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
///     agent: QLambdaParams::new(1.0, 0.95, 0.9)?,
///     policy: PolicySpec::new(PolicyKind::Egreedy),
///     control: ControlSpec::RecLocal(RecParams::defaults(ParameterScale::Linear, 1.0)),
///     horizon: Horizon::Steps { steps: 500 },
///     curve_bin: 100,
///     meta: MetaSpec::default(),
/// };
/// let tables = Mutex::new(Vec::new());
/// let observed = run_chunks_observed(&cell, 1, 10, 0..2, &|_| {}, &|run, agent| {
///     tables.lock().unwrap().push((run, agent.table().to_vec()));
/// })?;
/// assert_eq!(observed, run_chunks(&cell, 1, 10, 0..2, &|_| {})?);
/// assert_eq!(tables.into_inner().unwrap().len(), 10); // chunks 0 and 1: runs 0..8 and 8..10
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run_chunks_observed(
    cell: &CellSpec,
    seed: u64,
    runs: u64,
    chunks: Range<usize>,
    on_run_done: &(dyn Fn(u64) + Sync),
    on_agent: RunObserver<'_>,
) -> Result<Vec<CellStats>, NumericalError> {
    let ranges: Vec<Range<u64>> =
        chunks.map(|k| (k as u64 * CHUNK_RUNS)..((k as u64 + 1) * CHUNK_RUNS).min(runs)).collect();
    run_ranges(cell, seed, &ranges, on_run_done, Some(on_agent))
}

/// Runs each range of runs as one chunk, in parallel; results in range order.
fn run_ranges(
    cell: &CellSpec,
    seed: u64,
    ranges: &[Range<u64>],
    on_run_done: &(dyn Fn(u64) + Sync),
    on_agent: Option<RunObserver<'_>>,
) -> Result<Vec<CellStats>, NumericalError> {
    let key = cell.key();
    let names = &metric_names(cell);
    let goals = cell.environment.decl().goal_names.len();
    ranges
        .par_iter()
        .map(|runs| Job { cell, seed, key, runs: runs.clone(), names, goals, on_run_done, on_agent }.run())
        .collect()
}

/// Merges chunk statistics in the order given (always the chunk order, so
/// the sums are the same whichever thread or machine computed a chunk), and
/// checks that the totals over `runs` are finite. `None` for no chunks.
pub fn fold(
    chunks: impl IntoIterator<Item = CellStats>,
    runs: Range<u64>,
) -> Result<Option<CellStats>, NumericalError> {
    let mut chunks = chunks.into_iter();
    let Some(mut total) = chunks.next() else { return Ok(None) };
    for chunk in chunks {
        total.merge(&chunk);
    }
    // Merging can overflow what each chunk kept finite; the 95% interval is
    // what the summary reports besides mean and standard error, and it lies
    // within mean ± T_975_MAX·sem whatever the number of runs.
    let ci_finite = |m: &RunningStats| {
        let half = T_975_MAX * m.sem();
        m.count() < 2 || ((m.mean() - half).is_finite() && (m.mean() + half).is_finite())
    };
    if !(stats_finite(&total) && total.summary.iter().all(ci_finite)) {
        return Err(NumericalError { runs, what: "statistics over runs (a mean, variance or confidence interval)" });
    }
    Ok(Some(total))
}

/// FNV-1a, the stable 64-bit hash behind cell keys and configuration hashes:
/// the same bytes give the same key on every platform and in every version.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Numbers that stopped being finite: what a run learned or earned, or the
/// statistics over runs. No validated cell is known to cause one (its rewards
/// are bounded by [`MAX_REWARD_SCALE`]); a cell that does is stopped, not
/// averaged in.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{} produced non-finite {what}; no results are written", describe_runs(runs))]
pub struct NumericalError {
    /// The runs concerned: one run, or all of them when only the statistics
    /// over them overflowed.
    pub runs: Range<u64>,
    /// What was not finite.
    pub what: &'static str,
}

fn describe_runs(runs: &Range<u64>) -> String {
    if runs.end == runs.start + 1 { format!("run {}", runs.start) } else { format!("runs {runs:?}") }
}

/// Checks that every number `learner` has learned is finite: the action
/// values Q(s,a), every control's μ, σ and ρ̄ (exploration, λ, α), the
/// policy's ε(s). `run` is the run index the error names. [`run_cell`] calls
/// it after every run.
///
/// ```
/// use rec_lambda::agent::{QLambda, QLambdaParams};
/// use rec_lambda::control::Fixed;
/// use rec_lambda::experiment::check_learner;
/// use rec_lambda::policy::EpsilonGreedy;
/// use rec_lambda::run::Learner;
///
/// let learner = Learner::new(QLambda::new(2, 2, QLambdaParams::new(0.5, 0.9, 0.8)?)?, EpsilonGreedy::new(2), Fixed::new(0.1))?;
/// assert_eq!(check_learner(&learner, 3), Ok(()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn check_learner<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl>(
    learner: &Learner<P, C, L, A>,
    run: u64,
) -> Result<(), NumericalError> {
    let fail = |what| Err(NumericalError { runs: run..run + 1, what });
    if !learner.agent.table().iter().all(|q| q.is_finite()) {
        return fail("action values Q(s,a)");
    }
    if !learner.control.is_finite() {
        return fail("REC parameters (μ, σ or ρ̄)");
    }
    if !learner.lambda_control.is_finite() {
        return fail("REC parameters of λ (μ, σ or ρ̄)");
    }
    if !learner.alpha_control.is_finite() {
        return fail("REC parameters of α (μ, σ or ρ̄)");
    }
    if !learner.policy.is_finite() {
        return fail("VDBE exploration rates ε(s)");
    }
    Ok(())
}

/// Whether every recorded mean and variance is finite (a variance needs two
/// runs; the standard error then is finite too).
fn stats_finite(stats: &CellStats) -> bool {
    let finite = |m: &RunningStats| m.mean().is_finite() && (m.count() < 2 || m.variance().is_finite());
    let curve = stats.curve.iter().chain(&stats.states).flatten();
    stats.summary.iter().chain(curve).filter(|m| m.count() > 0).all(finite)
}

/// The metrics `cell` records ([extended](MetricNames::extended) if it
/// uses a setting added beyond the paper's: [`CellSpec::is_extended`]).
pub fn metric_names(cell: &CellSpec) -> MetricNames {
    let names = match cell.horizon {
        Horizon::Steps { .. } => MetricNames::continuing(),
        Horizon::Episodes { .. } => MetricNames::episodic(cell.environment.decl().goal_names),
    };
    if cell.is_extended() { names.extended() } else { names }
}

fn bins(cell: &CellSpec) -> usize {
    match cell.horizon {
        Horizon::Steps { steps } => bin_count(steps, cell.curve_bin),
        Horizon::Episodes { episodes, .. } => bin_count(episodes, cell.curve_bin),
    }
}

/// A chunk of runs of one cell: built into a concrete environment and
/// learner by [`EnvironmentSpec::with_env`] and [`with_learner`], so that
/// [`Job::simulate`] is compiled once per combination and its loop has no
/// dynamic dispatch.
pub(crate) struct Job<'a> {
    cell: &'a CellSpec,
    seed: u64,
    key: u64,
    runs: Range<u64>,
    names: &'a MetricNames,
    /// The task's number of goals, from its declaration (as `names`).
    goals: usize,
    on_run_done: &'a (dyn Fn(u64) + Sync),
    /// Handed each finished run's agent ([`run_chunks_observed`]).
    on_agent: Option<RunObserver<'a>>,
}

impl Job<'_> {
    fn run(&self) -> Result<CellStats, NumericalError> {
        match &self.cell.environment {
            EnvironmentSpec::Custom(custom) => (custom.entry.run)(self, &custom.values),
            builtin => builtin.with_env(OnEnvironment(self)),
        }
    }

    /// Runs the chunk on `env` (a custom task's runner calls this too).
    pub(crate) fn on_env<E: Environment + Clone + Send + Sync>(&self, env: E) -> Result<CellStats, NumericalError> {
        let learner = self.cell.learner();
        with_learner(&learner, env.num_states(), env.num_actions(), Simulate { job: self, env })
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
        let cell = self.cell;
        let names = self.names;
        let mut stats = CellStats::new(names, bins(cell), env.num_states());
        for run in self.runs.clone() {
            let mut rng = run_rng(self.seed, self.key, run);
            let mut env = env.clone();
            let mut learner = learner.clone();
            match cell.horizon {
                Horizon::Steps { steps } => {
                    let mut recorder = ContinuingRecorder::new(steps, cell.curve_bin);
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
                    let mut recorder = EpisodicRecorder::new(episodes, cell.curve_bin, self.goals);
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

struct OnEnvironment<'a>(&'a Job<'a>);

impl EnvironmentVisitor for OnEnvironment<'_> {
    type Output = Result<CellStats, NumericalError>;
    fn visit<E: Environment + Clone + Send + Sync>(self, env: E) -> Self::Output {
        self.0.on_env(env)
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
