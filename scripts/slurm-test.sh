#!/usr/bin/env bash
# Tests docs/SWEEPS.md's Slurm recipe, scripts/slurm/sweep.sbatch, on a private one-node Slurm
# cluster on localhost: runs a small sweep as a 3-task job array through that file, merges the
# shards, and compares summary.csv, runs.csv, curves.csv and states.csv byte for byte with an unsharded
# run. Installs Slurm and MUNGE from Debian's packages when they are absent (needs root, as the
# daemons do). Everything else (slurm.conf, MUNGE key and socket, state, spool, logs, results)
# lives in one temporary folder; nothing goes to /etc. The daemons it starts are stopped on
# every exit path, by their PIDs.
#
#   scripts/slurm-test.sh [REC_LAMBDA]      default: target/release/rec-lambda
#
# SLURM_TEST_FAIL_TASK=I makes array task I fail (its rec-lambda exits 3): the test must then
# fail. SLURM_TEST_PIDS=FILE appends the daemons' PIDs to FILE, so a caller can check that they
# are gone. SLURM_TEST_KEEP=1 keeps the temporary folder. SLURM_TEST_PORT=P uses ports P and
# P+1 (default 16817) instead of Slurm's 6817 and 6818, to stay clear of a real cluster.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$repo/target/release/rec-lambda}")
[[ -x $bin ]] || { echo "slurm-test: no rec-lambda binary at $bin (cargo build --release)" >&2; exit 1; }
port=${SLURM_TEST_PORT:-16817}
tasks=3
sweep=("$repo/experiments/crawler.toml" --runs 8 --set run.steps=500 --set "agent.lambda=[0, 0.5, 1]")
start=$SECONDS
fail_task=${SLURM_TEST_FAIL_TASK:-}
pid_file=${SLURM_TEST_PIDS:-}
keep=${SLURM_TEST_KEEP:-}
# Slurm's clients read settings from SLURM_* and SBATCH_* variables: none from the caller's
# environment (e.g. when run inside a Slurm job) must reach the private cluster.
for v in $(compgen -v SLURM_; compgen -v SBATCH_; compgen -v SQUEUE_); do unset "$v"; done
unset SHARDS SHARD_DIR # the recipe's settings: its defaults are under test

say() { echo "slurm-test [$((SECONDS - start)) s]: $*"; }

# --- Slurm and MUNGE from Debian's packages, when absent -------------------------------------
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
    ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurmctld slurmd slurm-client munge"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null
fi

# --- cleanup on every exit path ---------------------------------------------------------------
tmp=$(mktemp -d "${TMPDIR:-/tmp}/rec-lambda-slurm.XXXXXX")
chmod 755 "$tmp" # the munge user must reach its folder inside
pids=()          # daemons started here, in start order
ctld_up=false
reference=       # the unsharded run, while it runs

stop_pid() { # PID NAME: TERM, up to 10 s, then KILL
    local pid=$1 name=$2 i
    kill -TERM "$pid" 2>/dev/null || return 0
    for ((i = 0; i < 100; i++)); do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
        echo "slurm-test: $name ($pid) ignored SIGTERM; killing it" >&2
        kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
}

cleanup() {
    local rc=$? i pid
    set +e
    trap - INT TERM
    if $ctld_up && [[ -n $(squeue -h -o %i 2>/dev/null) ]]; then
        say "cancelling the jobs still in the queue"
        scancel --quiet --user=root
        for ((i = 0; i < 100; i++)); do # their slurmstepd must end before slurmd does
            [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
            sleep 0.1
        done
    fi
    [[ -z ${reference:-} ]] || stop_pid "$reference" "the unsharded run"
    # Each job step's slurmstepd keeps a socket in the spool folder until it has ended.
    for ((i = 0; i < 100; i++)); do
        compgen -G "$tmp/slurmd/localhost_*" >/dev/null || break
        sleep 0.1
    done
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
        pid=${pids[i]}
        stop_pid "${pid%:*}" "${pid#*:}"
    done
    if ((rc != 0)); then
        for f in "$tmp"/*.out "$tmp"/work/logs/*; do # daemons log to stdout as well
            [[ -s $f ]] || continue
            echo "----- ${f#"$tmp"/} (last lines)" >&2
            tail -n 15 "$f" >&2
        done
    fi
    if [[ $keep == 1 ]]; then
        echo "slurm-test: kept $tmp" >&2
    else
        rm -rf "$tmp"
    fi
    ((${#pids[@]} == 0)) || say "stopped ${#pids[@]} daemons"
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

started() { # PID NAME
    pids+=("$1:$2")
    local i
    for ((i = 0; i < 50; i++)); do # until setsid (and setpriv) have exec'd the daemon
        [[ $(cat "/proc/$1/comm" 2>/dev/null) == "$2" ]] && break
        sleep 0.02
    done
    if [[ $(cat "/proc/$1/comm" 2>/dev/null) != "$2" ]]; then
        echo "slurm-test: process $1 is not $2: did it fail to start?" >&2
        exit 1
    fi
    [[ -z $pid_file ]] || echo "$1 $2" >>"$pid_file"
}

wait_for() { # SECONDS WHAT COMMAND...: run COMMAND every 0.2 s until it succeeds
    local limit=$1 what=$2 deadline=$((SECONDS + $1))
    shift 2
    until "$@" >/dev/null 2>&1; do
        if ((SECONDS >= deadline)); then
            echo "slurm-test: timed out after $limit s waiting for $what" >&2
            return 1
        fi
        sleep 0.2
    done
}

# --- MUNGE: a private key and socket, the daemon as the munge user ----------------------------
install -d -o munge -g munge -m 755 "$tmp/munge" # clients need x on the socket folder
sock=$tmp/munge/munge.socket
setpriv --reuid=munge --regid=munge --clear-groups \
    mungekey --create --keyfile="$tmp/munge/munge.key"
setsid setpriv --reuid=munge --regid=munge --clear-groups \
    munged -F --socket="$sock" --key-file="$tmp/munge/munge.key" \
    --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
    --log-file="$tmp/munge/munged.log" >"$tmp/munged.out" 2>&1 &
started $! munged
munge_ok() { munge -n -S "$sock" | unmunge -S "$sock"; }
wait_for 10 munged munge_ok

# --- slurm.conf: one node, localhost, the topology slurmd -C reports --------------------------
# RealMemory is left out (memory is not a consumable resource here, CR_Core).
node=$(env -u SLURM_CONF slurmd -C | head -n 1 |
    sed -E 's/^NodeName=[^ ]+//; s/ RealMemory=[^ ]+//')
mkdir -p "$tmp/ctld" "$tmp/slurmd" "$tmp/work/logs"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=reclambdatest
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/slurmd
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
# Schedule within a fraction of a second, not every 2 s: a test on a tiny sweep.
SchedulerParameters=batch_sched_delay=0,sched_min_interval=200000
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost$node
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

# --- the daemons, each in the foreground of a background job ----------------------------------
# Each in a session of its own (setsid execs it, the PID stays the daemon's), so that a Ctrl-C
# reaches this script, which cancels the jobs first, and not the daemons.
setsid slurmctld -D >"$tmp/slurmctld.out" 2>&1 &
started $! slurmctld
ctld_up=true
ctld_ping() { scontrol ping | grep -q UP; }
wait_for 20 slurmctld ctld_ping
setsid slurmd -D -N localhost >"$tmp/slurmd.out" 2>&1 &
started $! slurmd
node_idle() { [[ $(sinfo -h -n localhost -o %t) == idle ]]; }
wait_for 30 "the node to be idle" node_idle
say "cluster up:$node"

# --- the sweep: docs/SWEEPS.md's sbatch file as a job array, and an unsharded reference --------
rec=$bin
if [[ -n $fail_task ]]; then
    rec=$tmp/rec-lambda-failing
    cat >"$rec" <<EOF
#!/bin/sh
if [ "\$SLURM_ARRAY_TASK_ID" = "$fail_task" ]; then
    echo "simulated failure of array task \$SLURM_ARRAY_TASK_ID" >&2
    exit 3
fi
exec "$bin" "\$@"
EOF
    chmod +x "$rec"
    say "simulating a failure of array task $fail_task"
fi

"$bin" run "${sweep[@]}" --threads 1 --out "$tmp/whole" >"$tmp/whole.out" 2>&1 &
reference=$!

# Submitted from outside the repository, as the recipe allows: --chdir is where shards/ and
# logs/ go; the experiment file is given by its full path. sbatch --wait would poll every few
# seconds (and returns 0 even when tasks were cancelled): poll the queue instead.
say "sbatch --array=1-$tasks scripts/slurm/sweep.sbatch"
job=$(REC_LAMBDA=$rec sbatch --parsable --array=1-$tasks --chdir="$tmp/work" \
    "$repo/scripts/slurm/sweep.sbatch" "${sweep[@]}")
job=${job%%;*}
job_gone() { [[ -z $(squeue -h -j "$job" -o %i) ]]; }
if ! wait_for 120 "job $job to leave the queue" job_gone; then
    squeue >&2
    exit 1
fi
say "job $job done"

reference_ok=true
wait "$reference" || reference_ok=false
reference=
if ! $reference_ok; then
    echo "slurm-test: the unsharded reference run failed" >&2
    cat "$tmp/whole.out" >&2
    exit 1
fi

# The queue tells nothing of the tasks' exit codes (accounting is off): each one's log ends
# with its status.
failed=0
for ((i = 1; i <= tasks; i++)); do
    log=$(compgen -G "$tmp/work/logs/rec-lambda-*_$i.out" || true)
    status=
    [[ -z $log ]] || status=$(sed -n 's/^rec-lambda shard .*: exit status //p' "$log")
    if [[ -z $log ]]; then
        echo "slurm-test: array task $i left no log" >&2
        failed=1
    elif [[ $status != 0 ]]; then
        echo "slurm-test: array task $i: exit status ${status:-missing} (${log#"$tmp"/})" >&2
        failed=1
    fi
done

merged=0
if "$bin" merge "$tmp"/work/shards/* --out "$tmp/merged" >"$tmp/merge.out" 2>&1; then
    merged=1
else
    echo "slurm-test: merge refused the shards:" >&2
    cat "$tmp/merge.out" >&2
fi
if ((failed || !merged)); then
    exit 1
fi

for f in summary.csv runs.csv curves.csv states.csv manifest.json; do
    if ! cmp "$tmp/whole/$f" "$tmp/merged/$f"; then
        echo "slurm-test: merged $f differs from the unsharded run's" >&2
        exit 1
    fi
done
say "ok: $tasks array tasks merged into summary.csv, runs.csv, curves.csv, states.csv, manifest.json identical to the unsharded run's"
