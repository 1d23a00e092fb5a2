//! What the meta reproduction runs: its tasks, the experiments of each (the
//! task's shipped experiment file with keys removed and `--set` changes),
//! the fixed grids they sweep, and the record of what ran (`setup.json`).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use rec_lambda::env::TwoGoalSettings;
use rec_lambda::experiment::{MetaParam, StateMetric};

/// A task of the meta reproduction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MetaTask {
    /// The crawling robot, exploration under REC-local (as Figure 2).
    Crawler,
    /// The two-goal mountain car, exploration under REC-global (as Figure 3).
    Car,
}

/// One experiment of a task's meta reproduction, run into `<task>/<name>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MetaExperiment {
    /// λ learned (each applicable REC variant, raw and normalised advantage).
    LambdaRec,
    /// The fixed λ grid, under both advantages of the exploration slot.
    LambdaFixed,
    /// α learned.
    AlphaRec,
    /// The fixed α grid.
    AlphaFixed,
    /// Exploration, λ and α all learned, from untuned priors.
    JointRec,
    /// The fixed grid of (exploration parameter, λ, α), with the uniformly
    /// random policy (ε = 1).
    JointFixed,
}

/// Where the reproduction goes under the output directory.
pub const META_DIR: &str = "meta";

/// The exploration value of the uniformly random policy (ε-greedy, ε = 1)
/// in the joint fixed grid.
pub const RANDOM_VALUE: &str = "1";

/// The joint REC cell the reward-scale check repeats, as (λ control, α
/// control): everything per episode.
pub const SCALE_CELL: (&str, &str) = ("rec-global", "rec-global");

/// The values each fixed grid takes (our choice), as `--set` lists.
struct Grids {
    lambda: &'static str,
    alpha: &'static str,
    exploration: &'static str,
    joint_lambda: &'static str,
    joint_alpha: &'static str,
}

impl MetaTask {
    /// Every task, in the order they run.
    pub const ALL: [MetaTask; 2] = [MetaTask::Crawler, MetaTask::Car];

    /// The directory name under the reproduction directory.
    pub fn name(self) -> &'static str {
        match self {
            MetaTask::Crawler => "crawler",
            MetaTask::Car => "mountain-car-two-goals",
        }
    }

    /// The title, for the report.
    pub fn title(self) -> &'static str {
        match self {
            MetaTask::Crawler => "Crawling robot",
            MetaTask::Car => "Two-goal mountain car",
        }
    }

    /// The reward factors of the scale check (G4): the car only, whose
    /// rewards are settings.
    pub fn scales(self) -> &'static [f64] {
        match self {
            MetaTask::Crawler => &[],
            MetaTask::Car => &[0.01, 100.0],
        }
    }

    /// The record of the task as run: its shipped file `experiment_toml`
    /// and the `experiments` run from it.
    pub fn setup(self, experiment_toml: &str, experiments: Vec<MetaExperimentSetup>) -> TaskSetup {
        TaskSetup {
            name: self.name().into(),
            title: self.title().into(),
            experiment_toml: experiment_toml.into(),
            experiments,
            random_value: RANDOM_VALUE.into(),
            scales: self.scales().to_vec(),
            scale_cell: (!self.scales().is_empty()).then(|| (SCALE_CELL.0.into(), SCALE_CELL.1.into())),
        }
    }

    /// The REC variants the λ and α slots take alone (rec-global cannot
    /// learn on the continuing robot), and together in the joint experiment.
    fn variants(self) -> (&'static str, &'static str) {
        match self {
            MetaTask::Crawler => ("[rec-local, rec-segment]", "[rec-local, rec-segment]"),
            MetaTask::Car => ("[rec-local, rec-global, rec-segment]", "[rec-global, rec-segment]"),
        }
    }

    /// The REC step size of the experiments where α varies or is learned
    /// (by default it is the Q-learning α): Figure 2's α = 0.1 on the robot,
    /// Figure 3's 0.5 on the car. Also written as `agent.alpha` there, which
    /// the learned-α cells do not read as a step size.
    fn rec_step_size(self) -> &'static str {
        match self {
            MetaTask::Crawler => "0.1",
            MetaTask::Car => "0.5",
        }
    }

    fn grids(self, quick: bool) -> Grids {
        match (self, quick) {
            (_, true) => Grids {
                lambda: "[0, 0.5, 1]",
                alpha: "[0.1, 1]",
                exploration: "[0.1, 1]",
                joint_lambda: "[0, 1]",
                joint_alpha: "[0.1, 1]",
            },
            (MetaTask::Crawler, false) => Grids {
                lambda: "{ from = 0.0, to = 1.0, step = 0.1 }",
                alpha: "[0.01, 0.03, 0.1, 0.3, 1]",
                exploration: "[0.01, 0.05, 0.1, 0.2, 0.4, 1]",
                joint_lambda: "[0, 0.25, 0.5, 0.75, 1]",
                joint_alpha: "[0.01, 0.03, 0.1, 0.3, 1]",
            },
            (MetaTask::Car, false) => Grids {
                lambda: "{ from = 0.0, to = 1.0, step = 0.1 }",
                alpha: "[0.01, 0.03, 0.1, 0.3, 1]",
                exploration: "[0.01, 0.1, 0.3, 1]",
                joint_lambda: "[0, 0.5, 0.9]",
                joint_alpha: "[0.03, 0.1, 0.3, 1]",
            },
        }
    }

    /// The quick profile's run sizes.
    fn quick_sizes(self) -> &'static [&'static str] {
        match self {
            MetaTask::Crawler => &["run.runs=10", "run.steps=1000"],
            MetaTask::Car => &["run.runs=4", "run.episodes=30"],
        }
    }

    /// The car's rewards (its defaults: the shipped file sets none) times
    /// `factor`.
    fn scaled_rewards(factor: f64) -> Vec<String> {
        let rewards = TwoGoalSettings::default();
        vec![
            format!("environment.step_reward={}", rewards.step_reward * factor),
            format!("environment.left_goal_reward={}", rewards.left_goal_reward * factor),
            format!("environment.right_goal_reward={}", rewards.right_goal_reward * factor),
        ]
    }

    /// Keys removed from the file and `--set` changes of `experiment`.
    fn changes(self, experiment: MetaExperiment, grids: &Grids) -> (Vec<&'static str>, Vec<String>) {
        let step = self.rec_step_size();
        let (alone, together) = self.variants();
        match experiment {
            MetaExperiment::LambdaRec => (vec![], vec![]),
            MetaExperiment::LambdaFixed => {
                (vec!["meta.lambda.control"], vec![format!("agent.lambda={}", grids.lambda)])
            }
            MetaExperiment::AlphaRec => (
                vec!["meta.lambda.control"],
                vec![
                    format!("meta.alpha.control={alone}"),
                    format!("rec.step_size={step}"),
                    format!("agent.alpha={step}"),
                ],
            ),
            MetaExperiment::AlphaFixed => (
                vec!["meta.lambda.control"],
                vec![format!("agent.alpha={}", grids.alpha), format!("rec.step_size={step}")],
            ),
            MetaExperiment::JointRec => (
                vec![],
                vec![
                    format!("meta.lambda.control={together}"),
                    format!("meta.alpha.control={together}"),
                    format!("rec.step_size={step}"),
                    format!("agent.alpha={step}"),
                ],
            ),
            MetaExperiment::JointFixed => (
                vec!["meta.lambda.control", "rec.advantage"],
                vec![
                    "exploration.control=fixed".into(),
                    format!("exploration.value={}", grids.exploration),
                    format!("agent.lambda={}", grids.joint_lambda),
                    format!("agent.alpha={}", grids.joint_alpha),
                ],
            ),
        }
    }
}

impl MetaExperiment {
    /// Every experiment, in the order they run.
    pub const ALL: [MetaExperiment; 6] = [
        MetaExperiment::LambdaRec,
        MetaExperiment::LambdaFixed,
        MetaExperiment::AlphaRec,
        MetaExperiment::AlphaFixed,
        MetaExperiment::JointRec,
        MetaExperiment::JointFixed,
    ];

    /// The directory name.
    pub fn name(self) -> &'static str {
        match self {
            MetaExperiment::LambdaRec => "lambda-rec",
            MetaExperiment::LambdaFixed => "lambda-fixed",
            MetaExperiment::AlphaRec => "alpha-rec",
            MetaExperiment::AlphaFixed => "alpha-fixed",
            MetaExperiment::JointRec => "joint-rec",
            MetaExperiment::JointFixed => "joint-fixed",
        }
    }

    /// What it is, for the report.
    pub fn description(self) -> &'static str {
        match self {
            MetaExperiment::LambdaRec => "λ learned by each REC variant",
            MetaExperiment::LambdaFixed => "the fixed λ grid",
            MetaExperiment::AlphaRec => "α learned by each REC variant",
            MetaExperiment::AlphaFixed => "the fixed α grid",
            MetaExperiment::JointRec => "exploration, λ and α all learned",
            MetaExperiment::JointFixed => "the fixed grid of exploration parameter, λ and α",
        }
    }
}

/// The meta reproduction at one profile and seed: per task, the experiments
/// to run, in order.
///
/// ```
/// use rec_lambda_report::meta::{MetaExperiment, MetaPlan, MetaTask};
/// let plan = MetaPlan { quick: true, seed: Some(7) };
/// let experiments = plan.experiments(MetaTask::Crawler);
/// assert_eq!(experiments.len(), MetaExperiment::ALL.len());
/// let fixed = &experiments[1];
/// assert_eq!((fixed.dir.as_str(), fixed.removed.as_slice()), ("lambda-fixed", ["meta.lambda.control".to_string()].as_slice()));
/// assert_eq!(fixed.changes, ["run.runs=10", "run.steps=1000", "run.seed=7", "agent.lambda=[0, 0.5, 1]"]);
/// // The reward-scale check is the car's only.
/// let best = ("0.1".to_string(), "0".to_string(), "1".to_string());
/// assert!(plan.scale_experiments(MetaTask::Crawler, &best).is_empty());
/// assert_eq!(plan.scale_experiments(MetaTask::Car, &best)[1].dir, "scale-0.01/fixed");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MetaPlan {
    /// The quick profile: few runs and coarse grids, through the same code
    /// path.
    pub quick: bool,
    /// The seed every experiment runs with instead of its file's `run.seed`.
    pub seed: Option<u64>,
}

impl MetaPlan {
    /// The changes every experiment of `task` begins with: the quick
    /// profile's run sizes, then the seed.
    fn base(&self, task: MetaTask) -> Vec<String> {
        let mut base: Vec<String> = Vec::new();
        if self.quick {
            base.extend(task.quick_sizes().iter().map(|s| s.to_string()));
        }
        if let Some(seed) = self.seed {
            base.push(format!("run.seed={seed}"));
        }
        base
    }

    /// The experiments of `task`, one per [`MetaExperiment`], in the order
    /// they run.
    pub fn experiments(&self, task: MetaTask) -> Vec<MetaExperimentSetup> {
        let grids = task.grids(self.quick);
        MetaExperiment::ALL
            .into_iter()
            .map(|experiment| {
                let (removed, changes) = task.changes(experiment, &grids);
                MetaExperimentSetup {
                    dir: experiment.name().into(),
                    description: experiment.description().into(),
                    removed: removed.iter().map(|s| s.to_string()).collect(),
                    changes: [self.base(task), changes].concat(),
                }
            })
            .collect()
    }

    /// The reward-scale check (G4) of `task`, run after its experiments: at
    /// each of its [`scales`](MetaTask::scales), the joint REC cell
    /// [`SCALE_CELL`], and the best cell of the joint fixed grid
    /// (`best_cell`: exploration value, λ, α, as
    /// [`JointReference::best_cell`](crate::meta::JointReference::best_cell)) with
    /// the random policy, all with the rewards scaled. Empty for a task
    /// without the check.
    pub fn scale_experiments(&self, task: MetaTask, best_cell: &(String, String, String)) -> Vec<MetaExperimentSetup> {
        let grids = task.grids(self.quick);
        let (value, lambda, alpha) = best_cell;
        let mut experiments = Vec::new();
        for &factor in task.scales() {
            let scale = scale_name(factor);
            let (removed, mut rec_changes) = task.changes(MetaExperiment::JointRec, &grids);
            rec_changes.extend([
                format!("meta.lambda.control={}", SCALE_CELL.0),
                format!("meta.alpha.control={}", SCALE_CELL.1),
            ]);
            rec_changes.extend(MetaTask::scaled_rewards(factor));
            experiments.push(MetaExperimentSetup {
                dir: format!("{scale}/rec"),
                description: format!("the joint cell with rewards × {factor}"),
                removed: removed.iter().map(|s| s.to_string()).collect(),
                changes: [self.base(task), rec_changes].concat(),
            });
            let (removed, _) = task.changes(MetaExperiment::JointFixed, &grids);
            let mut fixed_changes = vec![
                "exploration.control=fixed".to_string(),
                format!("exploration.value=[{value}, {RANDOM_VALUE}]"),
                format!("agent.lambda={lambda}"),
                format!("agent.alpha={alpha}"),
            ];
            fixed_changes.extend(MetaTask::scaled_rewards(factor));
            experiments.push(MetaExperimentSetup {
                dir: format!("{scale}/fixed"),
                description: format!("the best fixed cell and the random policy with rewards × {factor}"),
                removed: removed.iter().map(|s| s.to_string()).collect(),
                changes: [self.base(task), fixed_changes].concat(),
            });
        }
        experiments
    }
}

/// The directory name of the reward-scale check at `factor`.
fn scale_name(factor: f64) -> String {
    format!("scale-{factor}")
}

/// The directory of the reward-scale check at factor `scale`: the joint REC
/// cells in `rec`, the best fixed cell and the random policy in `fixed`.
pub fn scale_dir(task_dir: &Path, scale: f64) -> PathBuf {
    task_dir.join(scale_name(scale))
}

/// How one task was run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskSetup {
    /// Directory name under the reproduction directory.
    pub name: String,
    /// Title, e.g. "Crawling robot".
    pub title: String,
    /// The shipped experiment file as run, with its comments.
    pub experiment_toml: String,
    /// Every experiment run from the file (`parts` in `setup.json`, as
    /// written before the rename).
    #[serde(rename = "parts")]
    pub experiments: Vec<MetaExperimentSetup>,
    /// The exploration value of the uniformly random policy in the joint grid.
    pub random_value: String,
    /// The reward factors of the scale check (empty: none on this task).
    pub scales: Vec<f64>,
    /// The joint REC cell the scale check repeats, as (λ control, α control).
    pub scale_cell: Option<(String, String)>,
}

/// One experiment run from a task's file: a [`MetaExperiment`] or one half
/// of the reward-scale check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetaExperimentSetup {
    /// Its directory under the task's.
    pub dir: String,
    /// What it is.
    pub description: String,
    /// Keys removed from the file (settings the experiment's cells do not
    /// read).
    pub removed: Vec<String>,
    /// The `--set` changes applied to it.
    pub changes: Vec<String>,
}

/// How the meta reproduction was run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetaSetup {
    /// The command that made the directory.
    pub command: String,
    /// The tasks.
    pub tasks: Vec<TaskSetup>,
    /// Wall time of all the runs, seconds.
    pub wall_time_seconds: f64,
    /// Threads used.
    pub threads: usize,
}

/// What the report reads of a learnable parameter's experiments, beyond its
/// declaration (name, symbol).
pub(super) trait Compared {
    /// Its REC experiment and its fixed-grid experiment.
    fn experiments(self) -> (MetaExperiment, MetaExperiment);
    /// The summary column of the fixed grid, and of the slot's control.
    fn columns(self) -> (&'static str, &'static str);
    /// Its symbol, λ or α.
    fn symbol(self) -> &'static str;
    /// The column of the slot's mean (curves and states).
    fn mu_column(self) -> &'static str;
}

impl Compared for MetaParam {
    fn experiments(self) -> (MetaExperiment, MetaExperiment) {
        match self {
            MetaParam::Lambda => (MetaExperiment::LambdaRec, MetaExperiment::LambdaFixed),
            MetaParam::Alpha => (MetaExperiment::AlphaRec, MetaExperiment::AlphaFixed),
        }
    }
    fn columns(self) -> (&'static str, &'static str) {
        let control = match self {
            MetaParam::Lambda => "lambda_control",
            MetaParam::Alpha => "alpha_control",
        };
        (self.decl().name, control)
    }
    fn symbol(self) -> &'static str {
        self.decl().symbol
    }
    fn mu_column(self) -> &'static str {
        match self {
            MetaParam::Lambda => StateMetric::MuLambda.name(),
            MetaParam::Alpha => StateMetric::MuAlpha.name(),
        }
    }
}
