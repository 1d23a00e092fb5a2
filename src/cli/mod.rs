//! The subcommands of the `rec-lambda` binary, one module each.

pub mod merge;
pub mod reproduce;
pub mod run;
pub mod trace;
