//! Helpers shared by the integration tests that drive the binary.

use assert_cmd::Command;

/// The `rec-lambda` binary of this build.
pub fn rec_lambda() -> Command {
    Command::cargo_bin("rec-lambda").expect("the binary is built")
}

#[allow(dead_code)]
pub mod golden;

#[allow(dead_code)]
pub mod tree;
