//! What the columns of a results file mean, in words and with units: axis
//! labels and titles for figures of any results directory.
//!
//! ```
//! use rec_lambda_report::labels::column_label;
//! use rec_lambda_report::results::ResultsTable;
//!
//! let crawler = ResultsTable::parse("summary.csv", "env,policy,lambda,runs,mean\ncrawler,mbe,0,5,0.1\n")?;
//! assert_eq!(column_label("mean", &crawler), "average reward per step (encoder ticks)");
//! assert_eq!(column_label("lambda", &crawler), "λ (trace decay)");
//! let car = ResultsTable::parse(
//!     "summary.csv",
//!     "env,lambda,runs,mean,right_goal_rate,timeout_rate\ntwo-goal-mountain-car,0,5,-300,0.5,0.1\n",
//! )?;
//! assert_eq!(column_label("mean", &car), "mean return per episode");
//! assert_eq!(column_label("right_goal_rate", &car), "fraction of episodes ending at the right goal");
//! # Ok::<(), rec_lambda_report::results::ResultsError>(())
//! ```

use rec_lambda::experiment::PolicyKind;
use rec_lambda_sweep::schema::{BIN, CI95_HIGH, CI95_LOW, END, MEAN, RUNS, SEM};

use crate::results::ResultsTable;

/// Columns that only episodic results have.
const EPISODIC: &str = "timeout_rate";

/// `column` of `table` in words, with its unit where it has one. `mean` is
/// the average reward per step of a continuing task and the mean return per
/// episode of an episodic one (whose results have `timeout_rate`); the
/// crawler's reward is in encoder ticks. A column with no description is
/// its own label.
pub fn column_label(column: &str, table: &ResultsTable) -> String {
    let episodic = table.has_column(EPISODIC);
    let unit = if episodic { "episode" } else { "step" };
    let text = match column {
        MEAN if episodic => "mean return per episode",
        MEAN if table.distinct("env").is_ok_and(|envs| envs == ["crawler"]) => {
            "average reward per step (encoder ticks)"
        }
        MEAN => "average reward per step",
        SEM => "standard error of the mean over runs",
        CI95_LOW => "lower end of the 95% confidence interval of the mean",
        CI95_HIGH => "upper end of the 95% confidence interval of the mean",
        RUNS => "runs",
        BIN => "bin (from 0)",
        END => return format!("{unit} (the last of the bin)"),
        "timeout_rate" => "fraction of episodes cut by the step limit",
        "mean_episode_length" => "mean episode length (steps)",
        "goal_rate" => "fraction of episodes reaching the goal",
        "lambda" => "λ (trace decay)",
        "alpha" => "α (step size)",
        "gamma" => "γ (discount)",
        "value" => return fixed_value_label(table),
        "reward_noise_sd" => "s.d. of the reward noise",
        "trace_threshold" => "trace threshold Θ",
        "q_init" => "initial Q(s, a)",
        "boltzmann_temperature" => "Boltzmann temperature",
        "step_size" => "REC step size",
        "sigma_init" => "REC's initial σ",
        "mu_init" => "REC's initial μ (θ space)",
        other => {
            if let Some(measured) = other.strip_suffix("_sem") {
                return format!("standard error over runs: {}", column_label(measured, table));
            }
            // A goal's rate: `right_goal_rate` for the goal named `right_goal`.
            if let Some(goal) = other.strip_suffix("_rate") {
                return format!("fraction of episodes ending at the {}", goal.replace('_', " "));
            }
            other
        }
    };
    text.into()
}

/// The column `value` (`exploration.value`): ε, τ or φ of the policy, or
/// all three when the table has several policies.
fn fixed_value_label(table: &ResultsTable) -> String {
    match table.policies().as_deref() {
        Ok([policy]) => format!("fixed {} of {}", policy.parameter_symbol(), policy.name()),
        _ => {
            let mut symbols: Vec<&str> = Vec::new();
            for symbol in PolicyKind::ALL.map(PolicyKind::parameter_symbol) {
                if !symbols.contains(&symbol) {
                    symbols.push(symbol);
                }
            }
            format!("fixed exploration parameter ({})", symbols.join(", "))
        }
    }
}
