//! `rec-lambda trace`: a mountain car's trajectory, step by step, as CSV,
//! under given actions, a policy file, or the greedy policy a run saved
//! (`--from OUT --cell N`, on the run's own task and grid).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};

use rec_lambda::env::{ContinuousEnvironment, GridEncoder, MountainCar, StateEncoder, TwoGoalMountainCar};
use rec_lambda::experiment::Horizon;
use rec_lambda::run::run_rng;
use rec_lambda_report::manifest::{MANIFEST_FILE, Manifest, ManifestError, TaskSettings};
use rec_lambda_sweep::output::q_tables::{POLICY_DIR, TablesConfig, cell_file_name};

/// The tasks a trajectory can be traced on.
#[derive(Clone, Copy, ValueEnum)]
enum Task {
    /// Gymnasium's MountainCar-v0: actions 0 (left), 1 (none), 2 (right).
    MountainCar,
    /// The two-goal car with default settings: actions 0..4 push −1, −0.5, 0, 0.5, 1.
    TwoGoalMountainCar,
}

#[derive(Args)]
pub struct TraceArgs {
    /// The task (or --from a run's output directory).
    #[arg(long = "env", value_enum, required_unless_present = "from", conflicts_with = "from")]
    task: Option<Task>,
    /// Follow the greedy policy a run saved with `run --save-q`: the task, its settings, its grid and its step
    /// limit are those of the run's cell (--cell), read from DIR/manifest.json; the policy is DIR/policy/cell-NNNNN.csv.
    #[arg(long, value_name = "DIR", requires = "cell")]
    from: Option<PathBuf>,
    /// With --from: the cell, its index in DIR/manifest.json's cells (from 0).
    #[arg(long, requires = "from")]
    cell: Option<usize>,
    /// The run whose policy to follow, with --from or a --policy file with a run column [default: 0].
    #[arg(long)]
    run: Option<u64>,
    /// Start state as position,velocity [default: the task's own start: random for
    /// mountain-car (drawn from --seed), the settings' start for two goals].
    #[arg(long, value_delimiter = ',', num_args = 1, allow_hyphen_values = true, value_name = "X,V")]
    start: Option<Vec<f64>>,
    /// Actions to take, e.g. 2,2,0,1. The trace ends when they run out or at a terminal state.
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["policy", "from"], required_unless_present_any = ["policy", "from"])]
    actions: Option<Vec<usize>>,
    /// A tabular policy: CSV with columns state,action (or run,state,action, as `run --save-q` writes, with
    /// --run) over the --bins position × velocity grid.
    #[arg(long, conflicts_with = "from")]
    policy: Option<PathBuf>,
    /// With --env: the grid's bins of position and velocity, as environment.bins.
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        value_name = "P,V",
        default_value = "20,20",
        conflicts_with = "from"
    )]
    bins: Vec<usize>,
    /// Step limit [default: the task's episode limit: 200 or 1000, or the run's run.max_episode_steps].
    #[arg(long)]
    max_steps: Option<u64>,
    /// Seed of the generator (only the classic car's random start draws from it).
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Where the actions come from, once the task is known.
struct Plan {
    /// The grid's bins.
    bins: Vec<usize>,
    /// The step limit when --max-steps is not given.
    default_limit: u64,
    /// A policy file and the run to follow in it (`None`: a file without runs).
    policy: Option<(PathBuf, Option<u64>)>,
}

/// Prints the trajectory: one row for the start (`t = 0`), then one per step
/// with the state after it, the action taken, the reward and whether the
/// new state is terminal.
pub fn trace(args: &TraceArgs) -> Result<()> {
    if let Some(dir) = &args.from {
        let cell = args.cell.expect("clap requires --cell with --from");
        let (car, plan) = from_run(dir, cell, args.run.unwrap_or(0))?;
        return match car {
            Car::Classic(car) => trace_task(car, &plan, args),
            Car::TwoGoal(car) => trace_task(car, &plan, args),
        };
    }
    let policy = args.policy.clone().map(|path| (path, args.run));
    if args.run.is_some() && policy.is_none() {
        bail!("--run: give --from DIR or a --policy file with a run column");
    }
    let plan = |default_limit| Plan { bins: args.bins.clone(), default_limit, policy: policy.clone() };
    match args.task.expect("clap requires --env without --from") {
        Task::MountainCar => trace_task(MountainCar::new(), &plan(MountainCar::DEFAULT_MAX_STEPS), args),
        Task::TwoGoalMountainCar => {
            trace_task(TwoGoalMountainCar::default(), &plan(TwoGoalMountainCar::DEFAULT_MAX_STEPS), args)
        }
    }
}

/// A mountain car built from a run's settings.
enum Car {
    Classic(MountainCar),
    TwoGoal(TwoGoalMountainCar),
}

/// The task, grid, step limit and policy file of run `run` of cell `cell` of
/// the output directory `dir`, from its `manifest.json` and `policy/`.
fn from_run(dir: &Path, cell: usize, run: u64) -> Result<(Car, Plan)> {
    if !dir.is_dir() {
        bail!("--from {}: no such directory", dir.display());
    }
    let manifest_path = dir.join(MANIFEST_FILE);
    let manifest = match Manifest::read(dir) {
        Err(ManifestError::Read { source, .. }) if source.kind() == std::io::ErrorKind::NotFound => bail!(
            "--from {}: it has no manifest.json, so it is not the output of a finished rec-lambda run (a shard's \
             directory has none: merge the shards first)",
            dir.display()
        ),
        read => read?,
    };
    let Some(entry) = manifest.cells.get(cell) else {
        bail!(
            "--cell {cell}: {} has {} cells, 0..{}",
            manifest_path.display(),
            manifest.cells.len(),
            manifest.cells.len().saturating_sub(1)
        );
    };
    let damaged = || format!("{}: cell {cell}'s environment", manifest_path.display());
    let (car, bins) = match &entry.spec.environment.settings {
        TaskSettings::MountainCar { bins } => (Car::Classic(MountainCar::new()), bins.to_vec()),
        TaskSettings::TwoGoalMountainCar { bins, settings } => {
            (Car::TwoGoal(TwoGoalMountainCar::new(settings.clone()).with_context(damaged)?), bins.to_vec())
        }
        TaskSettings::Other => bail!(
            "--cell {cell}: the cell's environment.kind is {}: trace follows the mountain cars only \
             (mountain-car, two-goal-mountain-car)",
            entry.spec.environment.kind
        ),
    };
    let Horizon::Episodes { max_steps: default_limit, .. } = entry.spec.horizon else {
        bail!("{}: cell {cell} runs on a mountain car without episodes", manifest_path.display());
    };
    if run >= manifest.runs {
        bail!("--run {run}: the cell has {} runs, 0..{}", manifest.runs, manifest.runs - 1);
    }
    let policies = dir.join(POLICY_DIR);
    let saved = TablesConfig::read(&policies)?;
    let Some(saved) = saved else {
        bail!(
            "{} has no saved policies ({}): it was run without --save-q; run the same command again with \
             --save-q (finished cells are read back, only their tables computed)",
            dir.display(),
            policies.display()
        );
    };
    if saved.config_hash != manifest.config_hash {
        bail!(
            "{} belongs to another configuration ({}) than {} ({}): run again with --save-q",
            policies.display(),
            saved.config_hash,
            manifest_path.display(),
            manifest.config_hash
        );
    }
    let file = policies.join(cell_file_name(cell));
    if !file.is_file() {
        bail!(
            "{} is missing: cell {cell} was computed by a run without --save-q; run again with --save-q",
            file.display()
        );
    }
    Ok((car, Plan { bins, default_limit, policy: Some((file, Some(run))) }))
}

fn trace_task<E: ContinuousEnvironment>(mut env: E, plan: &Plan, args: &TraceArgs) -> Result<()> {
    let mut rng = run_rng(args.seed, 0, 0);
    env.reset(&mut rng);
    if let Some(start) = &args.start {
        env.set_state(start).context("--start")?;
    }
    let encoder = GridEncoder::for_environment(&env, &plan.bins).context("--bins")?;
    let policy =
        plan.policy.as_ref().map(|(path, run)| read_policy(path, *run, &encoder, env.num_actions())).transpose()?;
    let limit = args.max_steps.unwrap_or(plan.default_limit);
    if let Some((t, &a)) = args.actions.iter().flatten().enumerate().find(|&(_, &a)| a >= env.num_actions()) {
        bail!("--actions: action {a} at step {} does not exist: use 0..{}", t + 1, env.num_actions() - 1);
    }

    let mut csv = csv::Writer::from_writer(std::io::stdout().lock());
    csv.write_record(["t", "position", "velocity", "action", "reward", "terminal"])?;
    let observation = |env: &E| env.observation().iter().map(f64::to_string).collect::<Vec<_>>();
    let start = observation(&env);
    csv.write_record(["0", &start[0], &start[1], "", "", "false"])?;
    for t in 1..=limit {
        let action = match (&args.actions, &policy) {
            (Some(actions), _) => match actions.get(t as usize - 1) {
                Some(&a) => a,
                None => break,
            },
            (None, Some(policy)) => policy[&encoder.encode(env.observation())],
            (None, None) => unreachable!("clap requires --actions, --policy or --from"),
        };
        let outcome = env.step(action, &mut rng);
        let state = observation(&env);
        let row = [t.to_string(), state[0].clone(), state[1].clone(), action.to_string()];
        csv.write_record(
            row.iter()
                .map(String::as_str)
                .chain([outcome.reward.to_string().as_str(), if outcome.terminal { "true" } else { "false" }]),
        )?;
        if outcome.terminal {
            break;
        }
    }
    csv.flush()?;
    Ok(())
}

/// Reads `state,action` rows, or the rows of run `run` (0 if `None`) of a
/// file with a `run` column; every grid state must have exactly one action.
fn read_policy(path: &Path, run: Option<u64>, encoder: &GridEncoder, actions: usize) -> Result<HashMap<usize, usize>> {
    #[derive(serde::Deserialize)]
    struct Row {
        #[serde(default)]
        run: Option<u64>,
        state: usize,
        action: usize,
    }
    let file = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut reader = csv::Reader::from_reader(std::io::BufReader::new(file));
    let has_runs =
        reader.headers().with_context(|| format!("cannot read {}", path.display()))?.iter().any(|h| h == "run");
    if run.is_some() && !has_runs {
        bail!("--run: {} has no run column (columns state,action: one policy)", path.display());
    }
    let wanted = run.unwrap_or(0);
    let mut policy = HashMap::new();
    for (line, row) in reader.deserialize().enumerate() {
        let row: Row = row.with_context(|| format!("{}: row {}", path.display(), line + 1))?;
        if row.run.is_some_and(|r| r != wanted) {
            continue;
        }
        if row.state >= encoder.num_states() || row.action >= actions {
            bail!(
                "{}: row {}: state {} action {}: states are 0..{} (a grid of {} bins), actions 0..{}",
                path.display(),
                line + 1,
                row.state,
                row.action,
                encoder.num_states() - 1,
                bins_text(encoder),
                actions - 1
            );
        }
        if policy.insert(row.state, row.action).is_some() {
            bail!("{}: state {} is listed twice{}", path.display(), row.state, of_run(has_runs, wanted));
        }
    }
    if policy.is_empty() && has_runs {
        bail!("{}: no rows of run {wanted}", path.display());
    }
    if let Some(missing) = (0..encoder.num_states()).find(|s| !policy.contains_key(s)) {
        bail!(
            "{}: state {missing} has no action{}; a policy needs all {} states",
            path.display(),
            of_run(has_runs, wanted),
            encoder.num_states()
        );
    }
    Ok(policy)
}

fn of_run(has_runs: bool, run: u64) -> String {
    if has_runs { format!(" in run {run}") } else { String::new() }
}

/// `20 × 20`: the grid's bins per dimension.
fn bins_text(encoder: &GridEncoder) -> String {
    encoder.bins().iter().map(usize::to_string).collect::<Vec<_>>().join(" × ")
}
