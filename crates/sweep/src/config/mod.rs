//! Experiment files: TOML in, [`Experiment`] (a list of resolved cells) out.
//!
//! Every setting may be one value, a list, or an inclusive range
//! `{ from = 0.0, to = 1.0, step = 0.05 }`. Lists and ranges are sweep axes;
//! the cells are their Cartesian product, in the order of [`KEYS`] with the
//! last axis varying fastest. Unknown keys, wrong types, out-of-range values
//! and keys no cell uses are errors that name the key: nothing is guessed.
//!
//! ```
//! use rec_lambda_sweep::config::Experiment;
//! let text = r#"
//!     name = "demo"
//!     [environment]
//!     kind = "crawler"
//!     [agent]
//!     gamma = 0.95
//!     alpha = [0.1, 1.0]
//!     lambda = { from = 0.0, to = 1.0, step = 0.5 }
//!     [exploration]
//!     policy = "egreedy"
//!     control = "rec-local"
//!     [run]
//!     runs = 10
//!     steps = 1000
//! "#;
//! let experiment = Experiment::from_toml(text, &[])?;
//! assert_eq!(experiment.cells.len(), 6); // 2 α × 3 λ
//! assert_eq!(experiment.cells[1].labels, ["crawler", "egreedy", "rec-local", "0.1", "0.5", "0.95"]);
//!
//! let err = Experiment::from_toml(&text.replace("lambda =", "lamda ="), &[]).unwrap_err();
//! assert!(err.to_string().contains("agent.lamda"));
//! # Ok::<(), rec_lambda_sweep::config::ConfigError>(())
//! ```

mod error;
mod experiment;
mod keys;
mod overrides;
mod sweep;
mod values;

pub use error::ConfigError;
pub use experiment::{Cell, Experiment};
pub use keys::{KEYS, MAX_RUNS, NAME, RUNS, SEED, keys, reference_markdown, reference_markdown_with};
pub use overrides::Override;
pub use sweep::Axis;
