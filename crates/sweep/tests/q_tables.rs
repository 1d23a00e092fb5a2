//! Saved Q tables and greedy policies (`RunOptions::save_q`): what they
//! hold, that they change nothing else, and that resume and shards give the
//! same files. The binary's `run --save-q` and `trace --from` following the
//! saved policies are tested with the command line, in the workspace's
//! `tests/save_q.rs`.

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};

use tempfile::TempDir;

use rec_lambda::control::ParameterControl;
use rec_lambda::env::{CrawlingRobot, Environment, Tabular, TwoGoalMountainCar};
use rec_lambda::experiment::{CellSpec, EnvironmentSpec, Horizon, LearnerVisitor, with_learner};
use rec_lambda::policy::Policy;
use rec_lambda::run::{Learner, run_rng};
use rec_lambda_sweep::config::Experiment;
use rec_lambda_sweep::driver::{self, DriverError, NoProgress, OwnershipError, RunOptions, Shard};
use rec_lambda_sweep::output::q_tables::TablesError;

/// A two-goal car on a 7 × 5 grid (not the default 20 × 20), with optimistic
/// values, a step limit of 300, two cells; 20 runs are three chunks.
const CAR: &str = include_str!("data/q-tables-car.toml");

const CRAWLER: &str = r#"
name = "crawl"
environment.kind = "crawler"
agent = { alpha = 1.0, gamma = 0.95, lambda = 0.9 }
exploration = { policy = ["egreedy", "vdbe-softmax"], control = "rec-local" }
run = { runs = 10, steps = 400 }
"#;

fn experiment(text: &str) -> Experiment {
    Experiment::from_toml(text, &[]).unwrap()
}

fn run(experiment: &Experiment, out: &Path, save_q: bool, shard: Option<Shard>) -> driver::RunReport {
    let mut options = RunOptions::new(out).threads(2).save_q(save_q);
    options.shard = shard;
    driver::run(experiment, &options, &NoProgress).unwrap()
}

/// `(run, state, action) -> q` of a Q file, checking its header and order.
fn read_q(path: &Path) -> Vec<(u64, usize, usize, f64)> {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("run,state,action,q"));
    lines
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            (f[0].parse().unwrap(), f[1].parse().unwrap(), f[2].parse().unwrap(), f[3].parse().unwrap())
        })
        .collect()
}

fn read_policy(path: &Path) -> Vec<(u64, usize, usize)> {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("run,state,action"));
    lines
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            (f[0].parse().unwrap(), f[1].parse().unwrap(), f[2].parse().unwrap())
        })
        .collect()
}

fn cell_file(out: &Path, dir: &str, cell: usize) -> PathBuf {
    out.join(dir).join(format!("cell-{cell:05}.csv"))
}

/// Runs one run of `cell` directly, as the core's run loop does, and returns
/// the agent's table.
struct Direct<'a, E> {
    cell: &'a CellSpec,
    env: E,
    seed: u64,
    run: u64,
}

impl<E: Environment> LearnerVisitor for Direct<'_, E> {
    type Output = Vec<f64>;
    fn visit<P, C, L, A>(mut self, mut learner: Learner<P, C, L, A>) -> Vec<f64>
    where
        P: Policy + Clone + Send + Sync + 'static,
        C: ParameterControl + Clone + Send + Sync + 'static,
        L: ParameterControl + Clone + Send + Sync + 'static,
        A: ParameterControl + Clone + Send + Sync + 'static,
    {
        let mut rng = run_rng(self.seed, self.cell.key(), self.run);
        match self.cell.horizon {
            Horizon::Steps { steps } => learner.run_continuing(&mut self.env, steps, &mut rng, |_, _| {}).unwrap(),
            Horizon::Episodes { episodes, max_steps } => {
                for _ in 0..episodes {
                    learner.run_episode(&mut self.env, max_steps, &mut rng).unwrap();
                }
            }
        }
        learner.agent.table().to_vec()
    }
}

fn direct_table(cell: &CellSpec, seed: u64, run: u64) -> Vec<f64> {
    fn go<E: Environment>(cell: &CellSpec, env: E, seed: u64, run: u64) -> Vec<f64> {
        let (states, actions) = (env.num_states(), env.num_actions());
        with_learner(&cell.learner(), states, actions, Direct { cell, env, seed, run }).unwrap()
    }
    match &cell.environment {
        EnvironmentSpec::Crawler { reward_noise_sd } => go(cell, CrawlingRobot::new(*reward_noise_sd), seed, run),
        EnvironmentSpec::TwoGoalMountainCar { bins, settings } => {
            let car = TwoGoalMountainCar::new(settings.clone()).unwrap();
            go(cell, Tabular::grid(car, bins).unwrap(), seed, run)
        }
        other => panic!("not used here: {other:?}"),
    }
}

#[test]
fn the_saved_q_of_a_run_is_the_table_that_run_learned_bit_for_bit() {
    for text in [CAR, CRAWLER] {
        let experiment = experiment(text);
        let out = TempDir::new().unwrap();
        run(&experiment, out.path(), true, None);
        for (c, cell) in experiment.cells.iter().enumerate() {
            let rows = read_q(&cell_file(out.path(), "q", c));
            let pairs = rows.len() / experiment.runs as usize;
            assert_eq!(rows.len(), pairs * experiment.runs as usize);
            for run in [0, 7, experiment.runs - 1] {
                let direct = direct_table(&cell.spec, experiment.seed, run);
                assert_eq!(direct.len(), pairs, "{}: one row per state and action", experiment.name);
                let saved: Vec<&(u64, usize, usize, f64)> = rows.iter().filter(|r| r.0 == run).collect();
                assert_eq!(saved.len(), pairs);
                for (i, (&(_, state, action, q), want)) in saved.iter().copied().zip(&direct).enumerate() {
                    let actions = direct.len() / (saved.last().unwrap().1 + 1);
                    assert_eq!((state, action), (i / actions, i % actions), "rows in state, action order");
                    assert_eq!(
                        q.to_bits(),
                        want.to_bits(),
                        "{} cell {c} run {run} Q({state},{action})",
                        experiment.name
                    );
                }
            }
        }
    }
}

#[test]
fn the_policy_file_is_the_lowest_argmax_of_the_saved_q() {
    let experiment = experiment(CAR);
    let out = TempDir::new().unwrap();
    run(&experiment, out.path(), true, None);
    let mut ties = 0;
    for c in 0..experiment.cells.len() {
        let q = read_q(&cell_file(out.path(), "q", c));
        let policy = read_policy(&cell_file(out.path(), "policy", c));
        assert_eq!(policy.len(), experiment.runs as usize * 35, "7 × 5 states per run");
        let mut rows: HashMap<(u64, usize), Vec<f64>> = HashMap::new();
        for (run, state, _, value) in q {
            rows.entry((run, state)).or_default().push(value);
        }
        for (run, state, action) in policy {
            let values = &rows[&(run, state)];
            let best = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let first = values.iter().position(|&v| v == best).unwrap();
            assert_eq!(action, first, "cell {c} run {run} state {state}: {values:?}");
            ties += usize::from(values.iter().filter(|&&v| v == best).count() > 1);
        }
    }
    assert!(ties > 0, "unvisited states (all q_init) exercise the tie rule");
}

#[test]
fn save_q_changes_no_other_output_byte() {
    let experiment = experiment(CAR);
    let (plain, saving) = (TempDir::new().unwrap(), TempDir::new().unwrap());
    run(&experiment, plain.path(), false, None);
    run(&experiment, saving.path(), true, None);
    for name in ["summary.csv", "curves.csv", "states.csv", "manifest.json", "parts/config.json"] {
        let (a, b) = (fs::read(plain.path().join(name)).unwrap(), fs::read(saving.path().join(name)).unwrap());
        assert!(a == b, "{name} differs with --save-q");
    }
    assert!(!plain.path().join("q").exists() && !plain.path().join("policy").exists());
}

fn assert_same_tables(a: &Path, b: &Path, cells: usize) {
    for dir in ["q", "policy"] {
        for c in 0..cells {
            let (x, y) = (fs::read(cell_file(a, dir, c)).unwrap(), fs::read(cell_file(b, dir, c)).unwrap());
            assert!(x == y, "{dir}/cell-{c:05}.csv differs between {} and {}", a.display(), b.display());
        }
        let (x, y) = (fs::read(a.join(dir).join("config.json")).unwrap(), fs::read(b.join(dir).join("config.json")));
        assert_eq!(x, y.unwrap(), "{dir}/config.json");
    }
}

#[test]
fn resumed_runs_give_the_same_tables_and_fill_in_those_not_saved() {
    let experiment = experiment(CAR);
    let one = TempDir::new().unwrap();
    run(&experiment, one.path(), true, None);

    // Computed without --save-q, then asked for tables: read back, the tables recomputed.
    let later = TempDir::new().unwrap();
    run(&experiment, later.path(), false, None);
    let report = run(&experiment, later.path(), true, None);
    assert_eq!((report.resumed, report.tables_recomputed, report.timing.agent_steps), (2, 2, 0));
    assert_same_tables(one.path(), later.path(), 2);

    // Killed after one cell (its part and tables saved), resumed.
    let killed = TempDir::new().unwrap();
    run(&experiment, killed.path(), true, None);
    let part = fs::read_dir(killed.path().join("parts"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.file_name().unwrap().to_string_lossy().starts_with("cell-00001"))
        .unwrap();
    fs::remove_file(part).unwrap();
    for dir in ["q", "policy"] {
        fs::remove_file(cell_file(killed.path(), dir, 1)).unwrap();
    }
    let report = run(&experiment, killed.path(), true, None);
    assert_eq!((report.resumed, report.tables_recomputed), (1, 0));
    assert_same_tables(one.path(), killed.path(), 2);

    // A different configuration forced into the directory: the old tables go.
    let other =
        Experiment::from_toml(CAR, &[rec_lambda_sweep::config::Override::parse("run.seed=9").unwrap()]).unwrap();
    let options = RunOptions::new(killed.path()).threads(2).force(true);
    driver::run(&other, &options, &NoProgress).unwrap();
    assert!(!killed.path().join("q").exists() && !killed.path().join("policy").exists());
}

#[test]
fn shards_merged_give_the_same_tables_as_one_run() {
    let experiment = experiment(CAR);
    let one = TempDir::new().unwrap();
    run(&experiment, one.path(), true, None);
    // 2 cells: 2 shards deal out whole cells, 3 shards split each cell's 3 chunks.
    for count in [2, 3] {
        let root = TempDir::new().unwrap();
        let dirs: Vec<PathBuf> = (1..=count).map(|i| root.path().join(i.to_string())).collect();
        for (i, dir) in dirs.iter().enumerate() {
            run(&experiment, dir, true, Shard::new(i + 1, count));
        }
        let merged = root.path().join("merged");
        let report = driver::merge(&dirs, &merged, false).unwrap();
        assert!(report.tables_merged);
        assert_same_tables(one.path(), &merged, 2);
        for name in ["summary.csv", "curves.csv", "states.csv", "manifest.json"] {
            assert_eq!(fs::read(one.path().join(name)).unwrap(), fs::read(merged.join(name)).unwrap(), "{name}");
        }
        assert!(!merged.join("q.merging").exists());
    }
}

#[test]
fn a_merge_refuses_shards_of_which_only_some_saved_tables() {
    let experiment = experiment(CAR);
    let root = TempDir::new().unwrap();
    let dirs: Vec<PathBuf> = (1..=2).map(|i| root.path().join(i.to_string())).collect();
    run(&experiment, &dirs[0], true, Shard::new(1, 2));
    run(&experiment, &dirs[1], false, Shard::new(2, 2));
    let merged = root.path().join("merged");
    let error = driver::merge(&dirs, &merged, false).unwrap_err();
    assert!(matches!(&error, DriverError::Tables(TablesError::NotSaved { dir }) if *dir == dirs[1]), "{error:?}");
    assert!(error.to_string().contains("without --save-q"), "{error}");
    assert!(!merged.exists(), "nothing written");

    // The shard's tables computed now (its part read back): the merge goes through.
    let report = run(&experiment, &dirs[1], true, Shard::new(2, 2));
    assert_eq!(report.tables_recomputed, 1);
    fs::remove_file(dirs[0].join("policy").join("cell-00000.csv")).unwrap();
    let error = driver::merge(&dirs, &merged, false).unwrap_err();
    assert!(error.to_string().contains("cell-00000.csv is missing"), "{error}");
    run(&experiment, &dirs[0], true, Shard::new(1, 2));
    assert!(driver::merge(&dirs, &merged, false).unwrap().tables_merged);

    // No shard saved tables: a merge without them, as before.
    let (a, b) = (root.path().join("a"), root.path().join("b"));
    run(&experiment, &a, false, Shard::new(1, 2));
    run(&experiment, &b, false, Shard::new(2, 2));
    let plain = root.path().join("plain");
    assert!(!driver::merge(&[a, b], &plain, false).unwrap().tables_merged);
    assert!(!plain.join("q").exists());
}

/// `q/` and `policy/` folders rec-lambda did not write, in the output
/// directory of a run without `--save-q`, were deleted with all their files
/// as tables "of unknown origin".
#[test]
fn tables_directories_rec_lambda_did_not_write_are_refused_not_deleted() {
    let experiment = experiment(CAR);
    // In a directory rec-lambda did not mark, nothing is even looked at.
    let out = TempDir::new().unwrap();
    fs::create_dir(out.path().join("q")).unwrap();
    fs::write(out.path().join("q").join("mine.txt"), "the user's").unwrap();
    let error = driver::run(&experiment, &RunOptions::new(out.path()).force(true), &NoProgress).unwrap_err();
    assert!(matches!(error, DriverError::Ownership(OwnershipError::NotOurs { .. })), "{error:?}");
    assert_eq!(fs::read_dir(out.path()).unwrap().count(), 1, "not even a lock file is written");
    // In rec-lambda's own directory, its tables directories are checked.
    for save_q in [false, true] {
        let out = TempDir::new().unwrap();
        run(&experiment, out.path(), false, None);
        for dir in ["q", "policy"] {
            fs::create_dir(out.path().join(dir)).unwrap();
            fs::write(out.path().join(dir).join("mine.txt"), "the user's").unwrap();
        }
        let options = RunOptions::new(out.path()).threads(2).save_q(save_q);
        let error = driver::run(&experiment, &options, &NoProgress).unwrap_err();
        assert!(matches!(error, DriverError::Tables(TablesError::NotWritten(_))), "{error:?}");
        let message = error.to_string();
        for needle in ["was not written by rec-lambda", "has no config.json", "move", "another --out"] {
            assert!(message.contains(needle), "{needle:?} in {message}");
        }
        for dir in ["q", "policy"] {
            assert_eq!(fs::read_to_string(out.path().join(dir).join("mine.txt")).unwrap(), "the user's");
        }
    }

    // rec-lambda's own tables of another configuration, with a user's file
    // among them: nothing of it is deleted, the file is named.
    let out = TempDir::new().unwrap();
    run(&experiment, out.path(), true, None);
    fs::write(out.path().join("q").join("notes.txt"), "mine").unwrap();
    let other =
        Experiment::from_toml(CAR, &[rec_lambda_sweep::config::Override::parse("run.seed=9").unwrap()]).unwrap();
    let options = RunOptions::new(out.path()).threads(2).force(true);
    let error = driver::run(&other, &options, &NoProgress).unwrap_err();
    assert!(error.to_string().contains("it holds notes.txt"), "{error}");
    assert!(out.path().join("q").join("notes.txt").exists() && cell_file(out.path(), "q", 0).exists());

    // A damaged config.json is not taken as rec-lambda's either.
    let out = TempDir::new().unwrap();
    run(&experiment, out.path(), false, None);
    fs::create_dir(out.path().join("q")).unwrap();
    fs::write(out.path().join("q").join("config.json"), "{}").unwrap();
    let error = driver::run(&experiment, &RunOptions::new(out.path()).threads(2), &NoProgress).unwrap_err();
    assert!(matches!(error, DriverError::Tables(TablesError::Damaged { .. })), "{error:?}");
    assert!(error.to_string().contains("does not delete its directory"), "{error}");
    assert!(out.path().join("q").join("config.json").exists());
}

/// `--out /` was accepted, and results and `parts/` written into the root.
#[test]
fn the_root_and_a_project_root_are_refused_as_output_directories() {
    let experiment = experiment(CAR);
    let project = TempDir::new().unwrap();
    fs::write(project.path().join("Cargo.toml"), "[workspace]\n").unwrap();
    fs::create_dir(project.path().join("experiments")).unwrap();
    let tmp = fs::canonicalize(std::env::temp_dir()).unwrap();
    let cases = [
        (PathBuf::from("/"), "the root directory"),
        (tmp.join(".."), "the root directory"),
        (project.path().to_path_buf(), "the root of the rec-lambda project"),
        (project.path().join("experiments/.."), "the root of the rec-lambda project"),
    ];
    for (out, what) in &cases {
        let error = driver::run(&experiment, &RunOptions::new(out).threads(2), &NoProgress).unwrap_err();
        assert!(matches!(&error, DriverError::ProtectedOut { .. }), "{out:?}: {error:?}");
        assert!(error.to_string().contains(what), "{error}");
        let error = driver::merge(&[project.path().join("none")], out, false).unwrap_err();
        assert!(matches!(&error, DriverError::ProtectedOut { .. }), "{out:?}: {error:?}");
    }
    let mut left: Vec<_> = fs::read_dir(project.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    left.sort();
    assert_eq!(left, ["Cargo.toml", "experiments"], "nothing written");
    assert!(!Path::new("/parts").exists() && !Path::new("/rec-lambda.lock").exists());
}
