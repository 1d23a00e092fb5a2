//! Which of the paper's findings survive the choices it left open: every
//! claim of [`claims`](crate::claims) checked again under one-at-a-time
//! changes of those choices around the shipped defaults (issue 12).
//!
//! A [`Variant`] is data: a name, the open choice it varies, a description,
//! and per figure the `--set`-style overrides applied to that figure's
//! shipped experiment file. The command line runs each variant through the
//! same experiment path as `reproduce` (the same files, the same config
//! reader, the same fixed-parameter sweeps with the variant's non-REC
//! overrides), and [`write_report`] reads the result files back and runs
//! the same claim checkers ([`crate::paper::check_claims_in`]) on each.
//!
//! Layout under the sensitivity directory `ROOT` (see [`Layout`]):
//! `ROOT/<fig>/<variant>/rec` (the REC experiment), `…/fixed-<policy>` (the
//! fixed sweeps; a variant that changes only `rec.*` settings shares the
//! baseline's, which its overrides cannot change), `…/random` (a uniformly
//! random policy, the absolute reference), `ROOT/fig2/baseline/diagnosis.json`
//! (the robot's replayed steps, [`diagnose`]), and `ROOT/report.md` with
//! `ROOT/figures/sensitivity-verdicts.{png,svg}`.
//!
//! ```
//! use rec_lambda_report::paper::Paper;
//! use rec_lambda_report::sensitivity::{Profile, variants};
//!
//! let all = variants(Profile::Full);
//! assert_eq!(all[0].name, "baseline");
//! let short = all.iter().find(|v| v.name == "shorter-runs").unwrap();
//! assert_eq!(short.set(Paper::Figure2).unwrap(), ["run.steps=1000"]);
//! // ρ has two readings on the robot only: the car's REC-global has no ρ.
//! let rho = all.iter().find(|v| v.name == "rho-undiscounted").unwrap();
//! assert!(!rho.applies_to(Paper::Figure3));
//! // REC-only overrides leave the fixed sweeps alone: they share the baseline's.
//! let sigma = all.iter().find(|v| v.name == "sigma-init-0.1").unwrap();
//! assert!(sigma.shares_fixed(Paper::Figure2));
//! ```

// The public items are re-exported here; the files import each other one
// way only: the variants, then where their files are, then the replay, the
// facts, their text and the report.
mod alpha_question; // the report's section on the robot at α = 0.1
mod diagnose; // the robot's steps replayed
mod facts; // what the report computes from the result files
mod layout; // where the files are; the plan
mod matrix; // the verdict matrix figure
mod report; // report.md
mod text; // numbers, verdicts and rows as text
mod variants; // profiles, choices, variants

pub use diagnose::{CellKind, DiagnoseError, Diagnosis, StateTally, diagnose};
pub use layout::{Layout, Plan, random_overrides};
pub use matrix::{MATRIX_STEM, VerdictMatrix, draw_matrix};
pub use report::{SENSITIVITY_DIR, write_report};
pub use variants::{BASELINE, Choice, Overrides, Profile, Variant, variants};
