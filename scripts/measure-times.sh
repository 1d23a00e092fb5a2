#!/usr/bin/env bash
# The wall and CPU times of the documented commands, as the Markdown table that docs/PERFORMANCE.md
# shows and the README and the docs quote:
#
#   scripts/measure-times.sh [--slow] [--sensitivity] [--cargo-test] [--repeat N] > times.md
#
# Builds the release binary (`cargo build --release`), then times, from the repository and
# into a temporary directory, the worked example of the README, `plot` of its results,
# `run` of every experiments/*.toml and the quick `reproduce` commands. Options add:
#   --slow         the full `reproduce fig2`, `reproduce fig3` and `reproduce meta` (minutes)
#   --sensitivity  the full `reproduce sensitivity` (tens of minutes on 2 cores)
#   --cargo-test   `cargo test`: running the suite, after an untimed `cargo test --no-run`
#                  has compiled it (compiling depends on what changed since the last build)
#   --build        the builds from scratch, in a fresh target directory: `cargo build --release`
#                  and `cargo test --no-run` (minutes each; the repository's target/ is not touched)
#   --repeat N     each command N times: the table gives the range (default 1)
# CPU time is the user and system time of all threads: on an idle machine about the wall time
# times the threads, and less sensitive than the wall time to other work on the machine. The
# table's header names the date, the machine, its cores and its load average: the times depend
# on all of them, on a shared machine from one minute to the next.
set -euo pipefail
cd "$(dirname "$0")/.."

slow=false sensitivity=false cargo_test=false build=false repeat=1 options=${*:+ $*}
while (($# > 0)); do
    case $1 in
    --slow) slow=true ;;
    --sensitivity) sensitivity=true ;;
    --cargo-test) cargo_test=true ;;
    --build) build=true ;;
    --repeat) repeat=${2:?--repeat needs a count}; shift ;;
    *) echo "measure-times: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
    esac
    shift
done

cargo build --release --quiet --bin rec-lambda
binary=$PWD/target/release/rec-lambda
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# seconds COMMAND...: runs COMMAND (its output into $work/log) and prints its wall time and
# its CPU time (user + system, of all its threads), in seconds: two decimals below 10 s.
seconds() {
    local TIMEFORMAT='%R %U %S' times
    times=$({ time "$@" >"$work/log" 2>&1; } 2>&1) ||
        { cat "$work/log" >&2; echo "measure-times: failed: $*" >&2; exit 1; }
    awk '{ printf "%s %s", round($1), round($2 + $3) }
        function round(x) { return sprintf(x < 10 ? "%.2f" : "%.1f", x) }' <<<"$times"
}

# range VALUES...: the range of the numbers VALUES, "low–high", or one number if all are equal.
range() {
    local low high
    low=$(printf '%s\n' "$@" | sort -g | head -1)
    high=$(printf '%s\n' "$@" | sort -g | tail -1)
    if [[ $low == "$high" ]]; then echo "$low"; else echo "$low–$high"; fi
}

# row SHOWN COMMAND...: times COMMAND $repeat times and prints a table row for SHOWN, the
# command as the docs write it. Each repetition starts from an empty output directory and an
# empty target directory of its own (for --build).
row() {
    local shown=$1 walls=() cpus=() wall cpu
    shift
    for ((i = 0; i < repeat; i++)); do
        rm -rf "$work/out" "$work/target"
        read -r wall cpu <<<"$(seconds "$@")"
        walls+=("$wall") cpus+=("$cpu")
    done
    echo "| \`$shown\` | $(range "${walls[@]}") s | $(range "${cpus[@]}") s |"
}

cpu=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null || true)
echo "Measured by \`scripts/measure-times.sh$options\` on $(date -u +%Y-%m-%d) at" \
    "rec-lambda $(git describe --always --dirty 2>/dev/null || echo '(not a git checkout)'):" \
    "${cpu:-an unknown CPU}, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) at the start;" \
    "each command run $repeat time(s), from an empty output directory."
echo
echo "| command | wall time | CPU time |"
echo "|---|---|---|"
# The README's worked example, as it writes it (with --out /tmp/r), and the figures of its results.
example=(run experiments/crawler.toml --runs 50 --set agent.lambda=0.9 --set exploration.policy=egreedy)
row "rec-lambda ${example[*]} --out /tmp/r" "$binary" "${example[@]}" --out "$work/out"
"$binary" "${example[@]}" --out "$work/example" >/dev/null
row "rec-lambda plot /tmp/r" "$binary" plot "$work/example"
for file in experiments/*.toml; do
    row "rec-lambda run $file" "$binary" run "$file" --out "$work/out"
done
for what in "all --quick" "sensitivity --quick" "meta --quick"; do
    # shellcheck disable=SC2086 # $what is two words
    row "rec-lambda reproduce $what" "$binary" reproduce $what --out "$work/out"
done
if $slow; then
    for what in fig2 fig3 meta; do
        row "rec-lambda reproduce $what" "$binary" reproduce "$what" --out "$work/out"
    done
fi
if $sensitivity; then
    row "rec-lambda reproduce sensitivity" "$binary" reproduce sensitivity --out "$work/out"
fi
if $build; then
    # $work/target, emptied before each repetition (as $work/out is): nothing is reused.
    row "cargo build --release (from scratch)" env CARGO_TARGET_DIR="$work/target" cargo build --release
    row "cargo test --no-run (from scratch)" env CARGO_TARGET_DIR="$work/target" cargo test --no-run
fi
if $cargo_test; then
    cargo test --quiet --no-run 2>/dev/null
    row "cargo test" cargo test
fi
echo
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
