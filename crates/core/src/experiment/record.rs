//! What a cell measures: per-run summary metrics and binned learning curves,
//! aggregated over runs online.

use crate::run::{Episode, EpisodeEnd};
use crate::stats::RunningStats;

/// A per-state value recorded at the end of each run. A cell records those
/// its controls and policy have.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateMetric {
    /// The exploration control's learned mean μ(s) under REC-local, in θ space.
    Mu,
    /// VDBE-Softmax's exploration rate ε(s).
    Epsilon,
    /// The λ slot's learned mean μ_λ(s) under REC-local, in θ space.
    /// Recorded by [extended](MetricNames::extended) cells only.
    MuLambda,
    /// The α slot's learned mean μ_α(s) under REC-local, in θ space.
    /// Recorded by extended cells only.
    MuAlpha,
}

impl StateMetric {
    /// All, in column order.
    pub const ALL: [StateMetric; 4] = [Self::Mu, Self::Epsilon, Self::MuLambda, Self::MuAlpha];

    /// The metrics every cell has (the rest are an extended cell's).
    pub const BASE: usize = 2;

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            StateMetric::Mu => "mu",
            StateMetric::Epsilon => "epsilon",
            StateMetric::MuLambda => "mu_lambda",
            StateMetric::MuAlpha => "mu_alpha",
        }
    }

    /// Its statistics among a state's (in [`ALL`](Self::ALL)'s order).
    pub fn of(self, state: &mut [RunningStats]) -> &mut RunningStats {
        &mut state[self as usize]
    }
}

/// A per-run metric of an episodic task, averaged over the run's episodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EpisodicMetric {
    /// `mean`: the return per episode.
    Return,
    /// `<goal>_rate`: the share of episodes ending at goal `i` (in the order
    /// of the task's goal names).
    Goal(usize),
    /// `timeout_rate`: the share cut by the step limit.
    Timeout,
    /// `mean_episode_length` (summary only): steps per episode.
    Length,
}

impl EpisodicMetric {
    /// The metric's column name for a task with goals `goal_names`.
    pub fn name(self, goal_names: &[&str]) -> String {
        match self {
            EpisodicMetric::Return => "mean".into(),
            EpisodicMetric::Goal(i) => format!("{}_rate", goal_names[i]),
            EpisodicMetric::Timeout => "timeout_rate".into(),
            EpisodicMetric::Length => "mean_episode_length".into(),
        }
    }

    /// Its position among the metrics of a task with `goals` goals.
    pub fn index(self, goals: usize) -> usize {
        match self {
            EpisodicMetric::Return => 0,
            EpisodicMetric::Goal(i) => 1 + i,
            EpisodicMetric::Timeout => 1 + goals,
            EpisodicMetric::Length => 2 + goals,
        }
    }

    /// The metrics of a task with `goals` goals, in column order: the
    /// curves have all but [`Length`](Self::Length).
    pub fn all(goals: usize) -> impl Iterator<Item = EpisodicMetric> {
        std::iter::once(Self::Return).chain((0..goals).map(Self::Goal)).chain([Self::Timeout, Self::Length])
    }
}

/// A learned slot's mean μ at the end of each curve bin, in θ space, for a
/// slot under REC-global or REC-segment (one Gaussian). Recorded by
/// [extended](MetricNames::extended) cells only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SlotMean {
    /// The exploration parameter's μ: `mu_exploration`.
    Exploration,
    /// λ's μ: `mu_lambda`.
    Lambda,
    /// α's μ: `mu_alpha`.
    Alpha,
}

impl SlotMean {
    /// All, in column order.
    pub const ALL: [SlotMean; 3] = [Self::Exploration, Self::Lambda, Self::Alpha];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            SlotMean::Exploration => "mu_exploration",
            SlotMean::Lambda => "mu_lambda",
            SlotMean::Alpha => "mu_alpha",
        }
    }
}

/// Names of the metrics of one cell, in column order.
///
/// A cell that uses any of the settings added beyond the paper's (a learned
/// λ or α, REC-segment, the normalized advantage) is *extended*: it also
/// records the learned slots' means, [`StateMetric::MuLambda`],
/// [`StateMetric::MuAlpha`] and the [`SlotMean`] curves, after the others.
/// Every other cell records exactly what it did before those settings
/// existed, so its output files stay byte-identical.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct MetricNames {
    /// Summary metrics: one value per run. The first is `mean`.
    pub summary: Vec<String>,
    /// Curve metrics: one value per run and bin. The first is `mean`.
    pub curve: Vec<String>,
    /// Per-state metrics at the end of a run: [`StateMetric`]'s names.
    pub state: Vec<String>,
}

impl MetricNames {
    /// A continuing task: `mean` is the average reward per step.
    pub fn continuing() -> Self {
        Self { summary: vec!["mean".into()], curve: vec!["mean".into()], state: state_metrics(StateMetric::BASE) }
    }

    /// An episodic task with the given goals: [`EpisodicMetric`]s.
    pub fn episodic(goal_names: &[&str]) -> Self {
        let summary: Vec<String> = EpisodicMetric::all(goal_names.len()).map(|m| m.name(goal_names)).collect();
        let curve = summary[..summary.len() - 1].to_vec();
        Self { summary, curve, state: state_metrics(StateMetric::BASE) }
    }

    /// These metrics and an extended cell's: the slots' means.
    pub fn extended(mut self) -> Self {
        self.curve.extend(SlotMean::ALL.map(|m| m.name().to_string()));
        self.state = state_metrics(StateMetric::ALL.len());
        self
    }

    /// Whether these are an extended cell's metrics.
    pub fn is_extended(&self) -> bool {
        self.state.len() > StateMetric::BASE
    }

    /// The column of curve metric `mean` among these.
    pub fn slot_mean_column(&self, mean: SlotMean) -> Option<usize> {
        self.curve.iter().position(|name| name == mean.name())
    }

    /// The metrics of an experiment whose cells measure `cells`: the longest,
    /// if every other is the same or a shorter, non-extended form of it (the
    /// columns a cell lacks are left empty); `None` if two cells measure
    /// different things (a continuing and an episodic task).
    pub fn common<'a>(cells: impl IntoIterator<Item = &'a MetricNames>) -> Option<MetricNames> {
        let cells: Vec<&MetricNames> = cells.into_iter().collect();
        let longest = *cells.iter().max_by_key(|n| n.curve.len() + n.state.len())?;
        let fits = |n: &&MetricNames| {
            n.summary == longest.summary && longest.curve.starts_with(&n.curve) && longest.state.starts_with(&n.state)
        };
        cells.iter().all(fits).then(|| longest.clone())
    }
}

fn state_metrics(count: usize) -> Vec<String> {
    StateMetric::ALL[..count].iter().map(|m| m.name().to_string()).collect()
}

/// Summary and curve statistics over a set of runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CellStats {
    /// Per summary metric.
    pub summary: Vec<RunningStats>,
    /// Every run's summary metrics, run after run: run `r`'s value of
    /// metric `m` is `per_run[r * summary.len() + m]`, the values `summary`
    /// holds the mean and variance of (for `runs.csv`, and any statistic a
    /// user computes later).
    pub per_run: Vec<f64>,
    /// Per bin, per curve metric.
    pub curve: Vec<Vec<RunningStats>>,
    /// Per state, per state metric, at the end of the runs.
    pub states: Vec<Vec<RunningStats>>,
    /// Agent steps taken by these runs.
    pub agent_steps: u64,
}

impl CellStats {
    /// Empty statistics for `names`, `bins` curve bins and `states` states.
    pub fn new(names: &MetricNames, bins: usize, states: usize) -> Self {
        Self {
            states: vec![vec![RunningStats::default(); names.state.len()]; states],
            summary: vec![RunningStats::default(); names.summary.len()],
            per_run: Vec::new(),
            curve: vec![vec![RunningStats::default(); names.curve.len()]; bins],
            agent_steps: 0,
        }
    }

    /// Number of runs recorded.
    pub fn runs(&self) -> u64 {
        self.summary.first().map_or(0, RunningStats::count)
    }

    /// Records a finished run: its value of every summary metric, in order.
    pub fn push_run(&mut self, values: impl IntoIterator<Item = f64>) {
        let before = self.per_run.len();
        for (stat, value) in self.summary.iter_mut().zip(values) {
            stat.push(value);
            self.per_run.push(value);
        }
        debug_assert_eq!(self.per_run.len() - before, self.summary.len(), "one value per summary metric");
    }

    /// Run `run`'s summary metrics (`run` counted from the first run these
    /// statistics hold).
    pub fn run_values(&self, run: usize) -> &[f64] {
        let width = self.summary.len();
        &self.per_run[run * width..(run + 1) * width]
    }

    /// Adds `other`'s runs after this one's.
    pub fn merge(&mut self, other: &CellStats) {
        merge_all(&mut self.summary, &other.summary);
        self.per_run.extend_from_slice(&other.per_run);
        self.agent_steps += other.agent_steps;
        for (mine, theirs) in self.curve.iter_mut().zip(&other.curve).chain(self.states.iter_mut().zip(&other.states)) {
            merge_all(mine, theirs);
        }
    }
}

fn merge_all(into: &mut [RunningStats], from: &[RunningStats]) {
    for (a, b) in into.iter_mut().zip(from) {
        a.merge(b);
    }
}

/// Number of bins of width `bin` covering `len` steps or episodes; the last
/// bin may be shorter.
pub fn bin_count(len: u64, bin: u64) -> usize {
    len.div_ceil(bin) as usize
}

/// Records one continuing run: the mean reward per step, overall and per bin.
#[derive(Debug)]
pub struct ContinuingRecorder {
    steps: u64,
    bin: u64,
    total: f64,
    bin_total: f64,
    /// Steps until the current bin is full: a countdown, not a `%` per step.
    bin_left: u64,
}

impl ContinuingRecorder {
    /// For a run of `steps` steps and bins of `bin` steps.
    pub fn new(steps: u64, bin: u64) -> Self {
        Self { steps, bin, total: 0.0, bin_total: 0.0, bin_left: bin.min(steps) }
    }

    /// The reward of step `t`; closes a bin into `stats` when it is full, and
    /// returns that bin's index then.
    // Inlined into the step loop; closing a bin is not.
    #[inline(always)]
    pub fn reward(&mut self, t: u64, reward: f64, stats: &mut CellStats) -> Option<usize> {
        self.total += reward;
        self.bin_total += reward;
        self.bin_left -= 1;
        if self.bin_left == 0 { Some(self.close_bin(t, stats)) } else { None }
    }

    /// Closes the bin that step `t` ends into `stats`; returns its index.
    #[inline(never)]
    fn close_bin(&mut self, t: u64, stats: &mut CellStats) -> usize {
        let start = t / self.bin * self.bin;
        let width = t + 1 - start;
        let bin = (t / self.bin) as usize;
        stats.curve[bin][0].push(self.bin_total / width as f64);
        self.bin_total = 0.0;
        self.bin_left = self.bin.min(self.steps - (t + 1));
        bin
    }

    /// Closes the run.
    pub fn finish(self, stats: &mut CellStats) {
        stats.push_run([self.total / self.steps as f64]);
        stats.agent_steps += self.steps;
    }
}

/// Records one episodic run: return, outcome rates and length, overall and
/// per bin of episodes.
#[derive(Debug)]
pub struct EpisodicRecorder {
    episodes: u64,
    bin: u64,
    goals: usize,
    /// Sums over the run, in [`EpisodicMetric`] order.
    run_sums: Vec<f64>,
    /// Sums over the current bin, in [`EpisodicMetric`] order (no length).
    bin_sums: Vec<f64>,
}

impl EpisodicRecorder {
    /// For a run of `episodes` episodes, bins of `bin` episodes, `goals` goals.
    pub fn new(episodes: u64, bin: u64, goals: usize) -> Self {
        let length = EpisodicMetric::Length.index(goals);
        Self { episodes, bin, goals, run_sums: vec![0.0; length + 1], bin_sums: vec![0.0; length] }
    }

    /// Episode `i` ended; closes a bin into `stats` when it is full, and
    /// returns that bin's index then.
    pub fn episode(&mut self, i: u64, episode: &Episode, stats: &mut CellStats) -> Option<usize> {
        let outcome = match episode.end {
            EpisodeEnd::Goal(g) => EpisodicMetric::Goal(g),
            EpisodeEnd::StepLimit => EpisodicMetric::Timeout,
        };
        for sums in [&mut self.run_sums, &mut self.bin_sums] {
            sums[EpisodicMetric::Return.index(self.goals)] += episode.episode_return;
            sums[outcome.index(self.goals)] += 1.0;
        }
        self.run_sums[EpisodicMetric::Length.index(self.goals)] += episode.length as f64;
        stats.agent_steps += episode.length;
        let end = i + 1;
        if end.is_multiple_of(self.bin) || end == self.episodes {
            let width = ((end - 1) % self.bin + 1) as f64;
            let bin = (i / self.bin) as usize;
            for (stat, sum) in stats.curve[bin].iter_mut().zip(&mut self.bin_sums) {
                stat.push(*sum / width);
                *sum = 0.0;
            }
            return Some(bin);
        }
        None
    }

    /// Closes the run.
    pub fn finish(self, stats: &mut CellStats) {
        stats.push_run(self.run_sums.iter().map(|sum| sum / self.episodes as f64));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_continuing_run_keeps_its_mean_reward_per_step() {
        let names = MetricNames::continuing();
        let mut stats = CellStats::new(&names, 1, 0);
        for rewards in [[1.0, 2.0, 6.0], [0.0, 0.0, 3.0]] {
            let mut run = ContinuingRecorder::new(3, 3);
            for (t, r) in rewards.into_iter().enumerate() {
                run.reward(t as u64, r, &mut stats);
            }
            run.finish(&mut stats);
        }
        // (1 + 2 + 6) / 3 = 3 and (0 + 0 + 3) / 3 = 1: their mean is 2.
        assert_eq!(stats.per_run, [3.0, 1.0]);
        assert_eq!((stats.run_values(1), stats.summary[0].mean()), (&[1.0][..], 2.0));
    }

    #[test]
    fn an_episodic_run_keeps_every_metric_and_merging_keeps_run_order() {
        let names = MetricNames::episodic(&["left", "right"]);
        let episode = |episode_return, length, end| Episode { episode_return, length, end };
        let run = |episodes: &[Episode]| {
            let mut stats = CellStats::new(&names, 1, 0);
            let mut recorder = EpisodicRecorder::new(episodes.len() as u64, 10, 2);
            for (i, e) in episodes.iter().enumerate() {
                recorder.episode(i as u64, e, &mut stats);
            }
            recorder.finish(&mut stats);
            stats
        };
        let mut first = run(&[episode(-10.0, 10, EpisodeEnd::Goal(1)), episode(-30.0, 30, EpisodeEnd::StepLimit)]);
        let second = run(&[episode(-4.0, 4, EpisodeEnd::Goal(0))]);
        // Columns: mean (return), rate of left, rate of right, timeout
        // rate, length. Run 0: return (−10 − 30) / 2 = −20, right 1/2,
        // timeout 1/2, length (10 + 30) / 2 = 20. Run 1: one left in 4.
        assert_eq!(first.per_run, [-20.0, 0.0, 0.5, 0.5, 20.0]);
        first.merge(&second);
        assert_eq!(first.run_values(0), [-20.0, 0.0, 0.5, 0.5, 20.0]);
        assert_eq!(first.run_values(1), [-4.0, 1.0, 0.0, 0.0, 4.0]);
        // The summary is the mean of the kept values: (−20 − 4) / 2.
        assert_eq!(first.summary[0].mean(), -12.0);
    }
}
