#!/usr/bin/env bash
# Instructions per agent step, counted by callgrind (repeatable on a noisy machine):
#
#   scripts/callgrind-steps.sh [BINARY]
#
# BINARY defaults to target/release/rec-lambda (build it with
# `cargo build --release --bin rec-lambda`). For each policy it runs one run of
# docs/PERFORMANCE.md's workloads twice under callgrind, on one thread, with a
# short and a long horizon, and divides the difference of the instruction
# counts by the difference of the agent steps: start-up, parsing and writing
# the results cancel out. The curve bin is as wide as the run, so the figure is
# the step loop with its per-step recording. The workloads:
#   crawler   REC-local, alpha = 1, gamma = 0.95, lambda = 0.9 (Figure 2's cells)
#   two-goal  the two-goal mountain car, REC-global, alpha = 0.5, gamma = 1, lambda = 0.9
#   learned   the crawler workload with lambda and alpha learned too (all three slots REC-local)
#   fig2-cell Figure 2's alpha = 1, lambda = 0.9 cell: experiments/crawler.toml itself (reward
#             noise 1, runs of 5000 steps) with --set, from 2 and 6 runs, so each run's start is
#             counted: the workload of the C version that set the goals
#   fig2-cells all of Figure 2's cells of the policy (42: alpha = 0.1 and 1, every lambda), from 2
#             and 6 runs a cell: the average step of the whole experiment
# Environment: TASKS (default "crawler two-goal"; add learned, fig2-cell, fig2-cells), POLICIES (default all
# four).
set -euo pipefail

BINARY=${1:-target/release/rec-lambda}
TASKS=${TASKS:-crawler two-goal}
POLICIES=${POLICIES:-egreedy softmax mbe vdbe-softmax}
command -v valgrind >/dev/null || { echo "valgrind is needed (apt-get install valgrind)" >&2; exit 1; }
figure2=$(dirname "$0")/../experiments/crawler.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# experiment TASK POLICY LENGTH: the experiment file of one run.
experiment() {
    case $1 in
    crawler)
        printf 'name = "callgrind"\nenvironment.kind = "crawler"\n'
        printf 'agent = { alpha = 1.0, gamma = 0.95, lambda = 0.9 }\n'
        printf 'exploration = { policy = "%s", control = "rec-local" }\n' "$2"
        printf 'run = { runs = 1, steps = %s, curve_bin = %s }\n' "$3" "$3" ;;
    learned)
        experiment crawler "$2" "$3"
        printf '[meta.lambda]\ncontrol = "rec-local"\n[meta.alpha]\ncontrol = "rec-local"\n' ;;
    two-goal)
        printf 'name = "callgrind"\nenvironment.kind = "two-goal-mountain-car"\n'
        printf 'agent = { alpha = 0.5, gamma = 1.0, lambda = 0.9 }\n'
        printf 'exploration = { policy = "%s", control = "rec-global" }\n' "$2"
        printf 'run = { runs = 1, episodes = %s, curve_bin = %s }\n' "$3" "$3" ;;
    *) echo "unknown task $1" >&2; exit 2 ;;
    esac
}

# count TASK POLICY LENGTH: prints "instructions agent_steps" (fig2-cell, fig2-cells: LENGTH runs).
count() {
    local dir=$work/$1-$2-$3
    mkdir -p "$dir"
    local args
    if [[ $1 == fig2-cell ]]; then
        args=("$figure2" --runs "$3" --set agent.alpha=1.0 --set agent.lambda=0.9 --set "exploration.policy=$2")
    elif [[ $1 == fig2-cells ]]; then
        args=("$figure2" --runs "$3" --set "exploration.policy=$2")
    else
        experiment "$1" "$2" "$3" >"$dir/x.toml"
        args=("$dir/x.toml")
    fi
    valgrind --tool=callgrind --callgrind-out-file="$dir/out.cg" \
        "$BINARY" run "${args[@]}" --threads 1 --out "$dir/out" >/dev/null 2>"$dir/valgrind.log"
    local instructions steps
    instructions=$(awk '/^summary:/ { print $2; exit }' "$dir/out.cg")
    steps=$(awk -F': ' '/"agent_steps"/ { gsub(/,/, "", $2); print $2; exit }' "$dir/out/timing.json")
    echo "$instructions $steps"
}

printf '%-10s %-13s %s\n' task policy "instructions per step"
for task in $TASKS; do
    case $task in
    crawler | learned) short=100000 long=300000 ;;
    fig2-cell | fig2-cells) short=2 long=6 ;;
    *) short=100 long=300 ;;
    esac
    for policy in $POLICIES; do
        read -r i1 s1 < <(count "$task" "$policy" "$short")
        read -r i2 s2 < <(count "$task" "$policy" "$long")
        printf '%-10s %-13s %d\n' "$task" "$policy" $(((i2 - i1) / (s2 - s1)))
    done
done
