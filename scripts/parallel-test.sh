#!/usr/bin/env bash
# Tests docs/SWEEPS.md's GNU parallel recipe, scripts/parallel-sweep.sh: a small sweep in 3 shards,
# run from outside the repository, must merge into summary.csv, runs.csv, curves.csv and states.csv
# identical byte for byte to an unsharded run's; and with one shard failing, the recipe must
# fail without writing merged results. Installs Debian's parallel when absent.
#
#   scripts/parallel-test.sh [REC_LAMBDA]      default: target/release/rec-lambda
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$repo/target/release/rec-lambda}")
[[ -x $bin ]] || { echo "parallel-test: no rec-lambda binary at $bin (cargo build --release)" >&2; exit 1; }
unset SHARDS JOBS THREADS SHARD_DIR OUT PARALLEL # the recipe's settings: its defaults are under test
sweep=("$repo/experiments/crawler.toml" --runs 8 --set run.steps=500 --set "agent.lambda=[0, 0.5, 1]")

if ! command -v parallel >/dev/null; then
    echo "parallel-test: installing parallel"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends parallel >/dev/null
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/rec-lambda-parallel.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

"$bin" run "${sweep[@]}" --threads 1 --out whole >whole.out 2>&1 || { cat whole.out >&2; exit 1; }

mkdir ok && (cd ok && REC_LAMBDA=$bin SHARDS=3 "$repo/scripts/parallel-sweep.sh" "${sweep[@]}" </dev/null)
for f in summary.csv runs.csv curves.csv states.csv manifest.json; do
    if ! cmp "whole/$f" "ok/results/crawler/$f"; then
        echo "parallel-test: merged $f differs from the unsharded run's" >&2
        exit 1
    fi
done
echo "parallel-test: ok: 3 shards merged into summary.csv, runs.csv, curves.csv, states.csv, manifest.json identical to the unsharded run's"

# One shard fails: the recipe must exit non-zero before merging.
cat >failing <<EOS
#!/bin/sh
case "\$*" in *"--shard 2/3"*) echo "simulated failure of shard 2/3" >&2; exit 3;; esac
exec "$bin" "\$@"
EOS
chmod +x failing
mkdir bad
if (cd bad && REC_LAMBDA=$tmp/failing SHARDS=3 "$repo/scripts/parallel-sweep.sh" "${sweep[@]}" </dev/null) >bad.out 2>&1; then
    echo "parallel-test: the recipe succeeded although shard 2/3 failed:" >&2
    cat bad.out >&2
    exit 1
fi
if [[ -e bad/results ]]; then
    echo "parallel-test: the recipe merged results although shard 2/3 failed" >&2
    exit 1
fi
grep -q "simulated failure of shard 2/3" bad.out
echo "parallel-test: ok: with shard 2/3 failing, the recipe fails and merges nothing"
