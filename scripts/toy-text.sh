#!/usr/bin/env bash
# The toy-text numbers and figure of docs/REPRODUCING.md: each toy-text
# experiment file (REC-local) and the same file under the fixed-ε grid, then
# docs/figures/toy-text.png.
#
#   scripts/toy-text.sh [RESULTS]     # default results/; needs a release build
set -euo pipefail
cd "$(dirname "$0")/.."
RESULTS=${1:-results}
cargo build --release --bin rec-lambda -p rec-lambda-report --example toy_text_figure
for task in frozen-lake cliff-walking taxi; do
    target/release/rec-lambda run "experiments/$task.toml" --out "$RESULTS/$task" --force
    target/release/rec-lambda run "experiments/$task.toml" --set exploration.control=fixed \
        --set "exploration.value=[0.01, 0.05, 0.1, 0.2, 0.5]" --out "$RESULTS/$task-fixed" --force
done
target/release/examples/toy_text_figure "$RESULTS" docs/figures/toy-text
