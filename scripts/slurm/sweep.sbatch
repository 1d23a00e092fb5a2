#!/bin/bash
# A rec-lambda sweep as a Slurm job array: array task I runs shard I/N of the sweep.
#
#   mkdir -p logs && sbatch --chdir="$PWD" scripts/slurm/sweep.sbatch [FILE [RUN OPTIONS...]]
#   rec-lambda merge shards/* --out results/crawler     # once every task has finished
#
# FILE (default experiments/crawler.toml), shards/ and logs/ are relative to --chdir, the
# job's working directory; logs/ must exist before the job starts. Options after FILE go to
# `rec-lambda run` (e.g. --runs 100). Set in the environment of sbatch, which passes it on:
#   REC_LAMBDA  the rec-lambda binary (default: rec-lambda found on the nodes' PATH)
#   SHARDS      N (default: the array's task count, so 8 with --array=1-8); set it when
#               re-submitting only some tasks, e.g. SHARDS=8 sbatch --array=3,5 ...
#   SHARD_DIR   shard I is written to SHARD_DIR/I (default shards)
# The one line to adapt is --cpus-per-task: the cores per shard, at most one node's CPUs
# (a task asking for more than any node has stays pending forever).
#SBATCH --job-name=rec-lambda
#SBATCH --array=1-8
#SBATCH --cpus-per-task=1
#SBATCH --output=logs/%x-%A_%a.out

REC_LAMBDA=${REC_LAMBDA:-rec-lambda}
SHARDS=${SHARDS:-$SLURM_ARRAY_TASK_COUNT}
SHARD_DIR=${SHARD_DIR:-shards}
FILE=${1:-experiments/crawler.toml}
shift $(($# > 0))

"$REC_LAMBDA" run "$FILE" --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --out "$SHARD_DIR/$SLURM_ARRAY_TASK_ID" "$@"
status=$?
echo "rec-lambda shard $SLURM_ARRAY_TASK_ID/$SHARDS: exit status $status"
exit "$status"
