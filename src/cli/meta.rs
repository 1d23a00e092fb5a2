//! `rec-lambda reproduce meta`: REC learning λ and α (docs/MODEL.md §7)
//! against fixed grids, on the robot and the two-goal car.
//!
//! Each task has one shipped experiment file (REC-λ, both advantages); every
//! other comparison is that file with keys removed and `--set` changes, run
//! through the same config reader and driver as `rec-lambda run`, resuming
//! finished work. The report lists each part's changes, so any part can be
//! rerun by hand.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};

use rec_lambda_report::meta::{self, MetaSetup, Part, PartSetup, TaskSetup, joint_reference, scale_dir};
use rec_lambda_report::results::ResultsTable;

use super::reproduce::{RESUME, experiment};
use super::run::execute;

/// The shipped experiment files, compiled in so `reproduce meta` works from any directory.
const CRAWLER_TOML: &str = include_str!("../../experiments/meta-crawler.toml");
const CAR_TOML: &str = include_str!("../../experiments/meta-mountain-car-two-goals.toml");

/// Where the reproduction goes under `--out`.
pub const META_DIR: &str = "meta";

/// A task of the meta reproduction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Task {
    /// The crawling robot, exploration under REC-local (as Figure 2).
    Crawler,
    /// The two-goal mountain car, exploration under REC-global (as Figure 3).
    Car,
}

/// The values each grid takes (our choice), as `--set` lists.
struct Grids {
    lambda: &'static str,
    alpha: &'static str,
    exploration: &'static str,
    joint_lambda: &'static str,
    joint_alpha: &'static str,
}

impl Task {
    const ALL: [Task; 2] = [Task::Crawler, Task::Car];

    fn name(self) -> &'static str {
        match self {
            Task::Crawler => "crawler",
            Task::Car => "mountain-car-two-goals",
        }
    }

    fn title(self) -> &'static str {
        match self {
            Task::Crawler => "Crawling robot",
            Task::Car => "Two-goal mountain car",
        }
    }

    fn toml(self) -> &'static str {
        match self {
            Task::Crawler => CRAWLER_TOML,
            Task::Car => CAR_TOML,
        }
    }

    /// The REC variants the λ and α slots take alone (rec-global cannot
    /// learn on the continuing robot), and together in the joint part.
    fn variants(self) -> (&'static str, &'static str) {
        match self {
            Task::Crawler => ("[rec-local, rec-segment]", "[rec-local, rec-segment]"),
            Task::Car => ("[rec-local, rec-global, rec-segment]", "[rec-global, rec-segment]"),
        }
    }

    /// The REC step size of the parts where α varies or is learned (by
    /// default it is the Q-learning α): Figure 2's α = 0.1 on the robot,
    /// Figure 3's 0.5 on the car. Also written as `agent.alpha` there, which
    /// the learned-α cells do not read as a step size.
    fn rec_step_size(self) -> &'static str {
        match self {
            Task::Crawler => "0.1",
            Task::Car => "0.5",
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
            (Task::Crawler, false) => Grids {
                lambda: "{ from = 0.0, to = 1.0, step = 0.1 }",
                alpha: "[0.01, 0.03, 0.1, 0.3, 1]",
                exploration: "[0.01, 0.05, 0.1, 0.2, 0.4, 1]",
                joint_lambda: "[0, 0.25, 0.5, 0.75, 1]",
                joint_alpha: "[0.01, 0.03, 0.1, 0.3, 1]",
            },
            (Task::Car, false) => Grids {
                lambda: "{ from = 0.0, to = 1.0, step = 0.1 }",
                alpha: "[0.01, 0.03, 0.1, 0.3, 1]",
                exploration: "[0.01, 0.1, 0.3, 1]",
                joint_lambda: "[0, 0.5, 0.9]",
                joint_alpha: "[0.03, 0.1, 0.3, 1]",
            },
        }
    }

    /// The quick profile's run sizes.
    fn quick(self) -> &'static [&'static str] {
        match self {
            Task::Crawler => &["run.runs=10", "run.steps=1000"],
            Task::Car => &["run.runs=4", "run.episodes=30"],
        }
    }

    /// Reward factors of the scale check (G4): the car only, whose rewards
    /// are settings.
    fn scales(self) -> &'static [f64] {
        match self {
            Task::Crawler => &[],
            Task::Car => &[0.01, 100.0],
        }
    }

    /// The car's rewards times `factor`.
    fn scaled_rewards(factor: f64) -> Vec<String> {
        vec![
            format!("environment.step_reward={}", -factor),
            format!("environment.left_goal_reward={}", 50.0 * factor),
            format!("environment.right_goal_reward={}", 100.0 * factor),
        ]
    }

    /// Keys removed from the file and `--set` changes of `part`.
    fn part(self, part: Part, grids: &Grids) -> (Vec<&'static str>, Vec<String>) {
        let step = self.rec_step_size();
        let (alone, together) = self.variants();
        match part {
            Part::LambdaRec => (vec![], vec![]),
            Part::LambdaFixed => (vec!["meta.lambda.control"], vec![format!("agent.lambda={}", grids.lambda)]),
            Part::AlphaRec => (
                vec!["meta.lambda.control"],
                vec![
                    format!("meta.alpha.control={alone}"),
                    format!("rec.step_size={step}"),
                    format!("agent.alpha={step}"),
                ],
            ),
            Part::AlphaFixed => (
                vec!["meta.lambda.control"],
                vec![format!("agent.alpha={}", grids.alpha), format!("rec.step_size={step}")],
            ),
            Part::JointRec => (
                vec![],
                vec![
                    format!("meta.lambda.control={together}"),
                    format!("meta.alpha.control={together}"),
                    format!("rec.step_size={step}"),
                    format!("agent.alpha={step}"),
                ],
            ),
            Part::JointFixed => (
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

/// The exploration value of the uniformly random policy (ε-greedy, ε = 1).
const RANDOM_VALUE: &str = "1";

/// The joint REC cell the scale check repeats: everything per episode.
const SCALE_CELL: (&str, &str) = ("rec-global", "rec-global");

/// `text` without the dotted `keys`.
fn without(text: &str, keys: &[&str]) -> Result<String> {
    if keys.is_empty() {
        return Ok(text.to_string());
    }
    let mut table: toml::Table = text.parse().context("a shipped experiment file")?;
    for key in keys {
        let (sections, leaf) = key.rsplit_once('.').map_or((None, *key), |(s, l)| (Some(s), l));
        let mut at = &mut table;
        for section in sections.into_iter().flat_map(|s| s.split('.')) {
            at = at.get_mut(section).and_then(|v| v.as_table_mut()).with_context(|| format!("no [{section}]"))?;
        }
        at.remove(leaf).with_context(|| format!("no {key}"))?;
    }
    Ok(toml::to_string(&table)?)
}

/// Runs one part: the task's file without `removed`, with `changes`, into `dir`.
fn run_part(task: Task, dir: &Path, removed: &[&str], changes: &[String], threads: usize) -> Result<()> {
    let text = without(task.toml(), removed)?;
    let experiment = experiment(&text, changes).with_context(|| format!("{}", dir.display()))?;
    execute(&experiment, dir, threads, RESUME)?;
    Ok(())
}

/// Runs every part of both tasks into `<out>/meta` and writes the report.
pub fn reproduce(out: &Path, quick: bool, seed: Option<u64>, threads: usize) -> Result<()> {
    let start = Instant::now();
    let root = out.join(META_DIR);
    let mut tasks = Vec::new();
    for task in Task::ALL {
        let task_dir = root.join(task.name());
        let grids = task.grids(quick);
        let mut base: Vec<String> = Vec::new();
        if quick {
            base.extend(task.quick().iter().map(|s| s.to_string()));
        }
        if let Some(seed) = seed {
            base.push(format!("run.seed={seed}"));
        }
        let mut parts = Vec::new();
        for part in Part::ALL {
            let (removed, changes) = task.part(part, &grids);
            let changes = [base.clone(), changes].concat();
            run_part(task, &task_dir.join(part.name()), &removed, &changes, threads)?;
            parts.push(PartSetup {
                dir: part.name().into(),
                description: part.description().into(),
                removed: removed.iter().map(|s| s.to_string()).collect(),
                changes,
            });
        }
        if !task.scales().is_empty() {
            let fixed = ResultsTable::summary(task_dir.join(Part::JointFixed.name()))?;
            let (value, lambda, alpha) = joint_reference(&fixed, RANDOM_VALUE)?.best_cell;
            for &factor in task.scales() {
                let dir = scale_dir(&task_dir, factor);
                let (removed, mut rec_changes) = task.part(Part::JointRec, &grids);
                rec_changes.extend([
                    format!("meta.lambda.control={}", SCALE_CELL.0),
                    format!("meta.alpha.control={}", SCALE_CELL.1),
                ]);
                rec_changes.extend(Task::scaled_rewards(factor));
                let rec_changes = [base.clone(), rec_changes].concat();
                run_part(task, &dir.join("rec"), &removed, &rec_changes, threads)?;
                let (removed_fixed, _) = task.part(Part::JointFixed, &grids);
                let mut fixed_changes = base.clone();
                fixed_changes.extend([
                    "exploration.control=fixed".to_string(),
                    format!("exploration.value=[{value}, {RANDOM_VALUE}]"),
                    format!("agent.lambda={lambda}"),
                    format!("agent.alpha={alpha}"),
                ]);
                fixed_changes.extend(Task::scaled_rewards(factor));
                run_part(task, &dir.join("fixed"), &removed_fixed, &fixed_changes, threads)?;
                let scale = dir.file_name().expect("a directory").to_string_lossy().into_owned();
                parts.push(PartSetup {
                    dir: format!("{scale}/rec"),
                    description: format!("the joint cell with rewards × {factor}"),
                    removed: removed.iter().map(|s| s.to_string()).collect(),
                    changes: rec_changes,
                });
                parts.push(PartSetup {
                    dir: format!("{scale}/fixed"),
                    description: format!("the best fixed cell and the random policy with rewards × {factor}"),
                    removed: removed_fixed.iter().map(|s| s.to_string()).collect(),
                    changes: fixed_changes,
                });
            }
        }
        tasks.push(TaskSetup {
            name: task.name().into(),
            title: task.title().into(),
            experiment_toml: task.toml().into(),
            parts,
            random_value: RANDOM_VALUE.into(),
            scales: task.scales().to_vec(),
            scale_cell: (!task.scales().is_empty()).then(|| (SCALE_CELL.0.into(), SCALE_CELL.1.into())),
        });
    }
    let mut command = "rec-lambda reproduce meta".to_string();
    if quick {
        command += " --quick";
    }
    if let Some(seed) = seed {
        command += &format!(" --seed {seed}");
    }
    let setup = MetaSetup { command, tasks, wall_time_seconds: start.elapsed().as_secs_f64(), threads };
    let report = meta::write_report(&root, &setup)?;
    std::fs::write(root.join("setup.json"), serde_json::to_string_pretty(&setup)? + "\n")
        .with_context(|| format!("cannot write {}", root.join("setup.json").display()))?;
    println!("meta: done in {:.1} s -> {}", start.elapsed().as_secs_f64(), report.display());
    Ok(())
}
