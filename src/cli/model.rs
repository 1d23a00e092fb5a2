//! `rec-lambda model`: a tabular task's full transition model as CSV.

use anyhow::{Context, Result, bail};
use clap::Args;

use rec_lambda::env::Environment;
use rec_lambda::experiment::{EnvironmentVisitor, Registry};
use rec_lambda_sweep::config::{Experiment, Override};

#[derive(Args)]
pub struct ModelArgs {
    /// The task, an `environment.kind` with a finite model: frozen-lake, cliff-walking, taxi.
    #[arg(long = "env", value_name = "NAME")]
    task: String,
    /// A task setting, as in `rec-lambda run` (e.g. environment.map_name=8x8); repeatable.
    #[arg(long = "set", value_name = "environment.KEY=VALUE")]
    set: Vec<String>,
}

/// Prints `state,action,probability,next_state,reward,terminal`, one row per
/// outcome of every state-action pair, sorted by those columns.
pub fn model(args: &ModelArgs) -> Result<()> {
    print!("{}", model_csv(args)?);
    Ok(())
}

fn model_csv(args: &ModelArgs) -> Result<String> {
    let registry = Registry::new();
    let Some(choice) = registry.environment(&args.task) else {
        bail!("--env {:?}: no such task; the tasks are {}", args.task, registry.environment_names().join(", "));
    };
    let overrides: Vec<Override> = args.set.iter().map(|s| Override::parse(s)).collect::<Result<_, _>>()?;
    if let Some(o) = overrides.iter().find(|o| !o.key.starts_with("environment.") || o.key == "environment.kind") {
        bail!("--set {}: only the task's own settings (environment.KEY, not environment.kind) shape its model", o.key);
    }
    // A one-cell experiment on the task, so that its settings are read and
    // checked exactly as in an experiment file; the learner's parts are
    // placeholders that the model does not depend on.
    let length = if choice.decl().is_episodic() { "episodes = 1" } else { "steps = 1" };
    let text = format!(
        "name = \"model\"\n[environment]\nkind = {:?}\n[exploration]\npolicy = \"egreedy\"\ncontrol = \"fixed\"\n\
         value = 0\n[agent]\nalpha = 1\ngamma = 1\nlambda = 0\n[run]\nruns = 1\n{length}\n",
        args.task
    );
    let experiment = Experiment::from_toml(&text, &overrides).context("the task's settings")?;
    let [cell] = &experiment.cells[..] else {
        bail!("--set: give one value per setting (a list or range would make {} tasks)", experiment.cells.len());
    };
    cell.spec.environment.with_env(ModelCsv).with_context(|| {
        format!("{} has no finite transition model; the tasks with one are frozen-lake, cliff-walking, taxi", args.task)
    })
}

/// The CSV of a task's model, `None` when it has none.
struct ModelCsv;

impl EnvironmentVisitor for ModelCsv {
    type Output = Option<String>;
    fn visit<E: Environment + Clone + Send + Sync>(self, env: E) -> Option<String> {
        let mut csv = String::new();
        env.model()?.write_csv(&mut csv).expect("writing to a String cannot fail");
        Some(csv)
    }
}
