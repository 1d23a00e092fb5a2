//! # rec-lambda
//!
//! Tabular Q(λ) with replacing eligibility traces, four exploration policies,
//! and REINFORCE exploration control (REC), which learns a policy's
//! exploration parameter while the agent learns — after Tokic, Schwenker &
//! Palm, "Meta-Learning of Exploration and Exploitation Parameters with
//! Replacing Eligibility Traces".
//!
//! ## Architecture
//!
//! The crate is built from small traits and the concrete types that implement
//! them, one job each, leaves first:
//!
//! | module | job |
//! |---|---|
//! | [`env`](mod@env) | [`Environment`](env::Environment): a tabular task (states and actions as indices); the crawling robot, the mountain cars (Gymnasium's and the two-goal car) and the grid encoder that makes them tabular; [`TabularModel`](env::TabularModel), a finite MDP as a table, and Gymnasium's toy-text tasks on it (frozen lake, cliff walking, taxi) |
//! | [`agent`] | [`QLambda`](agent::QLambda): action values and the sparse trace list, Algorithm 1 lines 14-31 |
//! | [`policy`] | [`Policy`](policy::Policy): ε-Greedy, Softmax, Max-Boltzmann, VDBE-Softmax |
//! | [`control`] | [`ParameterControl`](control::ParameterControl): who sets a learnable parameter (the exploration parameter, λ or α): fixed, REC-local, REC-global, REC-segment, on the policy-agnostic [`GaussianReinforce`](control::GaussianReinforce); [`SlotControl`](control::SlotControl), any of them chosen at run time |
//! | [`run`] | [`Learner`](run::Learner): one agent-environment loop, or one step at a time (`act`, `learn`); a control per learnable parameter (exploration, λ, α); the per-run generator |
//! | [`experiment`] | every concept declared once with its builder; cells of resolved settings, run in parallel, reproducibly; the registry of a program's own tasks |
//! | [`stats`] | mean, standard error and 95% interval over runs |
//! | [`settings`] | every setting declared once: path, type, default, docs; what experiment files and the reference read, and the errors that name them |
//! | [`math`] | `exp`, `ln` and `cos` with the same bits on every CPU |
//! | [`normal`] | the standard normal draws (the noisy robot, REC) with the same bits on every CPU, from [`math`]'s `exp` and `ln` |
//!
//! This crate knows nothing about files. The front end is in crates of its
//! own, which the `rec-lambda` binary uses (its subcommands live in
//! `src/cli/`, one module each): `rec-lambda-sweep` (experiment files into
//! cells, the result files, and the sweep driver with resume, shards and
//! merge) and `rec-lambda-report` (results read back, figures, the paper's
//! claims checked, `report.md`).
//!
//! ## Reproducibility
//!
//! Every random draw of a run comes from one generator
//! ([`run::run_rng`]) seeded from the experiment seed, the cell's key (a hash
//! of its settings) and the run index, nothing else. Runs are aggregated in a
//! fixed order, so results are bit-identical for any number of threads, any
//! split into shards, and after any resume. `exp`, `cos` and `ln` are our own
//! ([`math`]), not the platform's libm, and so is the normal sampler
//! ([`normal`]: the noisy robot's rewards, REC's draws), so the bits are also
//! the same on every CPU and operating system.
//!
//! ## Example
//!
//! ```
//! use rec_lambda::agent::QLambdaParams;
//! use rec_lambda::control::{RecLocal, RecParams};
//! use rec_lambda::env::{CrawlingRobot, Environment};
//! use rec_lambda::policy::{ParameterScale, VdbeSoftmax};
//! use rec_lambda::run::{run_rng, Learner};
//!
//! let mut rng = run_rng(1, 0, 0);
//! let mut robot = CrawlingRobot::new(1.0);
//! let (states, actions) = (robot.num_states(), robot.num_actions());
//! let policy = VdbeSoftmax::new(states, actions, 1.0)?;
//! let rec = RecLocal::new(states, ParameterScale::Log, RecParams::defaults(ParameterScale::Log, 1.0));
//! // The agent gets the robot's sizes; policy and control are checked against them.
//! let mut learner = Learner::for_env(&robot, QLambdaParams::new(1.0, 0.95, 0.9)?, policy, rec)?;
//! let mut total = 0.0;
//! learner.run_continuing(&mut robot, 5000, &mut rng, |_, r| total += r)?;
//! println!("average reward per step: {}", total / 5000.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! To drive a learner from outside, one step at a time, use
//! [`Learner::act`](run::Learner::act) and [`Learner::learn`](run::Learner::learn).

pub mod agent;
pub mod control;
pub mod env;
mod error;
pub mod experiment;
pub mod math;
pub mod normal;
pub mod policy;
pub mod run;
pub mod settings;
pub mod stats;

pub use error::ParameterError;

/// The `rand` crate this library is built on, version 0.10, so that callers
/// name the same [`Rng`](rand::Rng) the generic functions take. In 0.10
/// `Rng` is the core trait (`next_u64`, …); the conveniences such as
/// `rng.random()` and `rng.random_range(..)` are on [`rand::RngExt`], which
/// must be in scope: `use rec_lambda::rand::RngExt;`.
pub use rand;
