//! A user's own task through the sweep machinery: a small gridworld,
//! registered under a name, run from a TOML sweep with resume, and written
//! to the same result files as the built-in tasks.
//!
//! ```sh
//! cargo run --release --example gridworld -- /tmp/gridworld
//! ```
//!
//! Adding a task takes its own code (the [`Environment`] and its
//! [`CustomEnvironment`] declaration, below) and one registration:
//! `registry.register::<Gridworld>()`.

use std::path::Path;

use rec_lambda::ParameterError;
use rec_lambda::env::{Environment, Step};
use rec_lambda::experiment::{CustomEnvironment, EnvironmentDecl, Registry};
use rec_lambda::rand::{Rng, RngExt};
use rec_lambda::settings::{Lookup, Setting, SettingError, SettingType};
use rec_lambda_sweep::config::Experiment;
use rec_lambda_sweep::driver::{self, NoProgress, RunOptions, RunReport};

/// `environment.size`: the grid's side.
const SIZE: Setting = Setting {
    path: "environment.size",
    ty: SettingType::Count,
    sweepable: true,
    default: "5 (ours)",
    doc: "gridworld: side of the square grid.",
    read_by: "the environment kind does not have this setting",
};

/// `environment.slip`: the chance that a move goes in a random direction.
const SLIP: Setting = Setting {
    path: "environment.slip",
    ty: SettingType::Number,
    sweepable: true,
    default: "0 (ours)",
    doc: "gridworld: probability that a move goes in a uniformly random direction.",
    read_by: "the environment kind does not have this setting",
};

/// A square grid: start in the top-left corner, the goal in the bottom-right
/// one; every step pays −1; actions up, right, down, left; walls stop moves.
#[derive(Debug, Clone)]
pub struct Gridworld {
    size: usize,
    slip: f64,
    position: usize,
}

impl Environment for Gridworld {
    fn num_states(&self) -> usize {
        self.size * self.size
    }

    fn num_actions(&self) -> usize {
        4
    }

    fn reset<R: Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
        self.position = 0;
        0
    }

    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        // The slip draw comes first, always, so the stream does not depend
        // on the slip probability.
        let slipped = rng.random::<f64>() < self.slip;
        let direction = if slipped { rng.random_range(0..4) } else { action };
        let (row, column) = (self.position / self.size, self.position % self.size);
        let (row, column) = match direction {
            0 => (row.saturating_sub(1), column),
            1 => (row, (column + 1).min(self.size - 1)),
            2 => ((row + 1).min(self.size - 1), column),
            _ => (row, column.saturating_sub(1)),
        };
        self.position = row * self.size + column;
        Step { state: self.position, reward: -1.0, terminal: self.position == self.num_states() - 1 }
    }
}

impl CustomEnvironment for Gridworld {
    const DECL: EnvironmentDecl = EnvironmentDecl {
        name: "gridworld",
        settings: &[&SIZE, &SLIP],
        default_max_episode_steps: Some(200),
        goal_names: &["goal"],
    };

    fn build(lookup: &dyn Lookup) -> Result<Self, SettingError> {
        let size = lookup.integer(&SIZE).unwrap_or(5);
        if !(2..=1000).contains(&size) {
            let error = ParameterError { name: "size", value: size as f64, allowed: "2 ≤ size ≤ 1000".into() };
            return Err(SettingError::invalid(&SIZE, error));
        }
        let slip = lookup.number_or(&SLIP, 0.0);
        if !(0.0..=1.0).contains(&slip) {
            return Err(SettingError::invalid(
                &SLIP,
                ParameterError { name: "slip", value: slip, allowed: "0 ≤ slip ≤ 1".into() },
            ));
        }
        Ok(Self { size: size as usize, slip, position: 0 })
    }
}

/// The sweep: Q(λ) with ε-greedy under REC-global, λ ∈ {0, 0.9}.
pub const EXPERIMENT: &str = r#"
name = "gridworld"

[environment]
kind = "gridworld"
size = 6
slip = 0.1

[agent]
alpha = 0.5
gamma = 1.0
lambda = [0.0, 0.9]

[exploration]
policy = "egreedy"
control = "rec-global"

[run]
runs = 16
episodes = 100
"#;

/// Registers the gridworld, reads the sweep and runs it into `out` (a
/// rerun resumes: finished cells are read back, not computed again).
///
/// # Errors
/// A bad experiment or a failed run, with the message to show.
pub fn run(out: &Path) -> Result<RunReport, Box<dyn std::error::Error>> {
    let mut registry = Registry::new();
    registry.register::<Gridworld>()?;
    let experiment = Experiment::from_toml_with(EXPERIMENT, &[], &registry)?;
    Ok(driver::run(&experiment, &RunOptions::new(out), &NoProgress)?)
}

#[allow(dead_code)] // run by `cargo run --example`; the test calls `run`
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "results/gridworld".into());
    let report = run(Path::new(&out))?;
    println!("{} cells ({} resumed) -> {out}", report.items, report.resumed);
    print!("{}", std::fs::read_to_string(Path::new(&out).join("summary.csv"))?);
    Ok(())
}
