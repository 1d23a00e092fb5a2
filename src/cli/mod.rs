//! The subcommands of the `rec-lambda` binary, one module each.

pub mod merge;
pub mod model;
pub mod plot;
pub mod reproduce;
pub mod run;
pub mod trace;

/// `1 cell`, `2 cells`: `n` and `noun`, plural unless `n` is 1.
pub fn plural(n: impl std::fmt::Display, noun: &str) -> String {
    let n = n.to_string();
    if n == "1" { format!("1 {noun}") } else { format!("{n} {noun}s") }
}
