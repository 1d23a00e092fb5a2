#!/usr/bin/env bash
# A rec-lambda sweep split into N shards that GNU parallel runs, on this machine or over ssh,
# then merged into the files one `rec-lambda run` writes:
#
#   scripts/parallel-sweep.sh [FILE [RUN OPTIONS...]]
#
# FILE defaults to experiments/crawler.toml; options after it go to `rec-lambda run` (e.g.
# --runs 100). Paths are relative to the current directory. Environment:
#   REC_LAMBDA  the rec-lambda binary (default: rec-lambda found on PATH)
#   SHARDS      N, the number of shards (default 4); JOBS of them run at once (default N)
#   THREADS     worker threads per shard (default 1)
#   SHARD_DIR   shard I is written to SHARD_DIR/I (default shards)
#   OUT         the merged results (default results/NAME for FILE NAME.toml)
#   PARALLEL    options for parallel, e.g. PARALLEL="-S host1,host2 --workdir ." to run the
#               shards over ssh on hosts that see the same paths (a shared file system)
# A shard that failed or was killed resumes: run the same command again.
set -euo pipefail

REC_LAMBDA=${REC_LAMBDA:-rec-lambda}
SHARDS=${SHARDS:-4}
JOBS=${JOBS:-$SHARDS}
THREADS=${THREADS:-1}
SHARD_DIR=${SHARD_DIR:-shards}
FILE=${1:-experiments/crawler.toml}
shift $(($# > 0))
OUT=${OUT:-results/$(basename "$FILE" .toml)}

# -q: the arguments reach rec-lambda as they are, spaces and brackets included.
parallel -q -j "$JOBS" "$REC_LAMBDA" run "$FILE" --threads "$THREADS" \
    --shard "{}/$SHARDS" --out "$SHARD_DIR/{}" "$@" ::: $(seq "$SHARDS")
shards=()
for ((i = 1; i <= SHARDS; i++)); do shards+=("$SHARD_DIR/$i"); done
"$REC_LAMBDA" merge "${shards[@]}" --out "$OUT"
