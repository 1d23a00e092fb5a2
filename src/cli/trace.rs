//! `rec-lambda trace`: a mountain car's trajectory, step by step, as CSV.

use std::collections::HashMap;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};

use rec_lambda::env::{
    ContinuousEnvironment, GridEncoder, MOUNTAIN_CAR_BINS, MountainCar, StateEncoder, TwoGoalMountainCar,
};
use rec_lambda::run::run_rng;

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
    /// The task.
    #[arg(long = "env", value_enum)]
    task: Task,
    /// Start state as position,velocity [default: the task's own start: random for
    /// mountain-car (drawn from --seed), (−0.5, 0) for two goals].
    #[arg(long, value_delimiter = ',', num_args = 1, allow_hyphen_values = true, value_name = "X,V")]
    start: Option<Vec<f64>>,
    /// Actions to take, e.g. 2,2,0,1. The trace ends when they run out or at a terminal state.
    #[arg(long, value_delimiter = ',', conflicts_with = "policy", required_unless_present = "policy")]
    actions: Option<Vec<usize>>,
    /// A tabular policy: CSV with columns state,action over the 20 × 20 position × velocity grid.
    #[arg(long)]
    policy: Option<PathBuf>,
    /// Step limit [default: the task's episode limit: 200 or 1000].
    #[arg(long)]
    max_steps: Option<u64>,
    /// Seed of the generator (only the classic car's random start draws from it).
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Prints the trajectory: one row for the start (`t = 0`), then one per step
/// with the state after it, the action taken, the reward and whether the
/// new state is terminal.
pub fn trace(args: &TraceArgs) -> Result<()> {
    match args.task {
        Task::MountainCar => trace_task(MountainCar::new(), MountainCar::DEFAULT_MAX_STEPS, args),
        Task::TwoGoalMountainCar => {
            trace_task(TwoGoalMountainCar::default(), TwoGoalMountainCar::DEFAULT_MAX_STEPS, args)
        }
    }
}

fn trace_task<E: ContinuousEnvironment>(mut env: E, default_limit: u64, args: &TraceArgs) -> Result<()> {
    let mut rng = run_rng(args.seed, 0, 0);
    env.reset(&mut rng);
    if let Some(start) = &args.start {
        env.set_state(start).context("--start")?;
    }
    let encoder = GridEncoder::for_environment(&env, &MOUNTAIN_CAR_BINS)?;
    let policy = args.policy.as_ref().map(|path| read_policy(path, &encoder, env.num_actions())).transpose()?;
    let limit = args.max_steps.unwrap_or(default_limit);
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
            (None, None) => unreachable!("clap requires --actions or --policy"),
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

/// Reads `state,action` rows; every grid state must have exactly one action.
fn read_policy(path: &PathBuf, encoder: &GridEncoder, actions: usize) -> Result<HashMap<usize, usize>> {
    #[derive(serde::Deserialize)]
    struct Row {
        state: usize,
        action: usize,
    }
    let file = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut policy = HashMap::new();
    for (line, row) in csv::Reader::from_reader(file).deserialize().enumerate() {
        let row: Row = row.with_context(|| format!("{}: row {}", path.display(), line + 1))?;
        if row.state >= encoder.num_states() || row.action >= actions {
            bail!(
                "{}: row {}: state {} action {}: states are 0..{}, actions 0..{}",
                path.display(),
                line + 1,
                row.state,
                row.action,
                encoder.num_states() - 1,
                actions - 1
            );
        }
        if policy.insert(row.state, row.action).is_some() {
            bail!("{}: state {} is listed twice", path.display(), row.state);
        }
    }
    if let Some(missing) = (0..encoder.num_states()).find(|s| !policy.contains_key(s)) {
        bail!("{}: state {missing} has no action; a policy needs all {} states", path.display(), encoder.num_states());
    }
    Ok(policy)
}
