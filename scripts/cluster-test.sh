#!/usr/bin/env bash
# Tests the job-array workflow of docs/cluster.md on a real, throwaway single-node Slurm cluster:
# starts munged, slurmctld and slurmd from one temporary folder, runs the evaluation as a job
# array of PARTS shards, merges the parts, runs the same evaluation once without Slurm and
# without shards, and checks that the two results.csv agree (scripts/compare-results.sh).
# Needs root; installs Debian's slurm-wlm and munge when they are missing. Everything it starts
# is stopped and the temporary folder removed on exit.
#
# usage: scripts/cluster-test.sh [CMCL_BINARY]      (default: build/bin/cmcl of this tree)
# EVAL_ARGS, SLURMCTLD_PORT and SLURMD_PORT may be set in the environment.
set -euo pipefail

# The evaluation both sides run; the parts add --jobs 1 --shard I/PARTS, the single run --jobs 2.
EVAL_ARGS=${EVAL_ARGS:-"--suite paper --quick --methods mcl,thinning,compresspp --sweep budget=16,64"}
PARTS=3
# Time limits in seconds.
START_TIMEOUT=60  # for each daemon to come up, and for the node to turn idle
ARRAY_TIMEOUT=300 # for the whole job array
RUN_TIMEOUT=300   # for the merge and for the single run
SLURMCTLD_PORT=${SLURMCTLD_PORT:-6817}
SLURMD_PORT=${SLURMD_PORT:-6818}

cd "$(dirname "$0")/.."
repo=$(pwd)
say() { echo "cluster-test: $*"; }
die() {
  echo "cluster-test: error: $*" >&2
  exit 1
}

cmcl=${1:-$repo/build/bin/cmcl}
[[ -x $cmcl ]] || die "no executable cmcl at $cmcl (build it, or pass its path)"
cmcl=$(realpath "$cmcl")
read -r -a eval_args <<<"$EVAL_ARGS"
[[ $(id -u) -eq 0 ]] || die "must run as root (it installs packages and starts slurmd as root)"
started=$SECONDS

# --- packages ---------------------------------------------------------------------------------
missing=0
for c in slurmctld slurmd munged sbatch ss; do
  command -v "$c" >/dev/null || missing=1
done
if ((missing)); then
  say "installing slurm-wlm and munge"
  timeout 300 apt-get update -qq
  DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -qq --no-install-recommends \
    slurm-wlm munge iproute2 >/dev/null
fi

# --- temporary cluster ------------------------------------------------------------------------
# Nothing from a surrounding Slurm job may leak into this cluster's commands.
for v in $(compgen -v SLURM_ || true); do unset "$v"; done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/cmcl-cluster-test.XXXXXX")
# munged wants every folder above its socket searchable by all.
chmod 711 "$tmp"
mkdir -p "$tmp/munge" "$tmp/munge-run" "$tmp/slurm/state" "$tmp/slurm/spool" "$tmp/logs"
chmod 700 "$tmp/munge"
chmod 755 "$tmp/munge-run"
munge_socket=$tmp/munge-run/munge.socket
export SLURM_CONF=$tmp/slurm/slurm.conf

munged_pid=""
slurmctld_pid=""
slurmd_pid=""
job_id=""
step="setting up"
cluster_started=$SECONDS

stop_pid() { # PID: TERM, then KILL after 15 s
  local pid=$1 i
  [[ -n $pid ]] || return 0
  kill "$pid" 2>/dev/null || return 0
  for ((i = 0; i < 150; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null || true
}

show_logs() {
  local f
  for f in "$tmp"/logs/part-*.out "$tmp"/logs/merge.out "$tmp"/logs/single.out \
    "$tmp"/munge/munged.log "$tmp"/slurm/slurmctld.log "$tmp"/slurm/slurmd.log; do
    # A daemon that stopped before opening its log file said why on its own output.
    [[ -s $f || $f != *.log ]] || f=$tmp/logs/$(basename "$f" .log).out
    [[ -s $f ]] || continue
    echo "--- last lines of ${f#"$tmp"/}" >&2
    tail -n 10 "$f" >&2
  done
}

# Processes of this cluster that outlived its daemons (a job's slurmstepd, say): they carry its
# SLURM_CONF in their environment. Call with SLURM_CONF unset, so that the scan does not find
# itself.
leftovers() {
  local d
  for d in /proc/[0-9]*; do
    grep -qzxF "SLURM_CONF=$1" "$d/environ" 2>/dev/null && echo "${d#/proc/}"
  done
  return 0
}

cleanup() {
  local rc=$? conf=${SLURM_CONF:-} i rest
  set +e
  trap - EXIT
  trap '' INT TERM
  # The logs do not explain a difference in the results, only a failed step.
  if ((rc != 0)) && [[ $step != comparing* ]]; then
    show_logs
  fi
  if [[ -n $job_id && -n $slurmctld_pid ]] && kill -0 "$slurmctld_pid" 2>/dev/null; then
    timeout 20 scancel "$job_id" 2>/dev/null
    for ((i = 0; i < 75; i++)); do
      [[ -z $(timeout 10 squeue -h -j "$job_id" -o %i 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  stop_pid "$slurmd_pid"
  stop_pid "$slurmctld_pid"
  stop_pid "$munged_pid"
  unset SLURM_CONF
  rest=$(leftovers "$conf")
  if [[ -n $rest ]]; then
    echo "cluster-test: killing what is left of the cluster: $(paste -sd' ' <<<"$rest")" >&2
    # shellcheck disable=SC2086 # one pid per word
    kill -KILL $rest 2>/dev/null
  fi
  rm -rf "$tmp"
  if ((rc == 0)); then
    say "PASS: $PARTS Slurm array parts merged equal one run without shards ($((SECONDS - started)) s)"
  else
    say "FAIL while $step (exit $rc, $((SECONDS - started)) s)"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

alive() { kill -0 "$1" 2>/dev/null || die "$2 exited (see its log)"; }
# wait_for WHAT PID COMMAND...: waits up to START_TIMEOUT seconds for COMMAND to succeed while
# the daemon PID runs.
wait_for() {
  local what=$1 pid=$2 i
  shift 2
  for ((i = 0; i < START_TIMEOUT * 2; i++)); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    alive "$pid" "$what"
    sleep 0.5
  done
  die "$what did not come up within $START_TIMEOUT s"
}
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

step="checking the ports"
for p in "$SLURMCTLD_PORT" "$SLURMD_PORT"; do
  if [[ ! $p =~ ^[0-9]+$ ]] || ((p < 1 || p > 65535)); then die "bad port number: $p"; fi
  port_free "$p" || die "port $p is in use (another Slurm?); set SLURMCTLD_PORT and SLURMD_PORT"
done

# Each daemon runs in its own session: a Ctrl-C or a timeout aimed at this script reaches only the
# script, whose cleanup cancels the jobs before it stops the daemons.
step="starting munged"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
setsid munged --foreground --socket="$munge_socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge-run/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/munge/munged.log" 2>>"$tmp/munge/munged.log" &
munged_pid=$!
munge_works() { munge -n -S "$munge_socket" | unmunge -S "$munge_socket"; }
wait_for munged "$munged_pid" munge_works

step="writing slurm.conf"
host=$(hostname -s)
# The node as slurmd sees it, so that it registers without being drained; nproc and
# /proc/meminfo when slurmd cannot tell.
hw=$(timeout 30 slurmd -C 2>/dev/null | head -n 1 || true)
cpus=$(grep -o 'CPUs=[0-9]*' <<<"$hw" | cut -d= -f2 || true)
mem=$(grep -o 'RealMemory=[0-9]*' <<<"$hw" | cut -d= -f2 || true)
[[ -n $cpus ]] || cpus=$(nproc)
[[ -n $mem ]] || mem=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
topology=$(grep -o -E '(Boards|SocketsPerBoard|CoresPerSocket|ThreadsPerCore)=[0-9]+' <<<"$hw" |
  paste -sd' ' || true)
cat >"$SLURM_CONF" <<EOF
# Single-node test cluster of scripts/cluster-test.sh; no cgroups, no accounting.
ClusterName=cmcltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$SLURMCTLD_PORT
SlurmdPort=$SLURMD_PORT
# Both daemons bind to their own address, 127.0.0.1, not to every interface.
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$tmp/slurm/state
SlurmdSpoolDir=$tmp/slurm/spool
SlurmctldPidFile=$tmp/slurm/slurmctld.pid
SlurmdPidFile=$tmp/slurm/slurmd.pid
SlurmctldLogFile=$tmp/slurm/slurmctld.log
SlurmdLogFile=$tmp/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus $topology RealMemory=$mem State=UNKNOWN
PartitionName=cmcltest Nodes=$host Default=YES MaxTime=30 State=UP
EOF

step="starting slurmctld"
setsid slurmctld -D >"$tmp/logs/slurmctld.out" 2>&1 &
slurmctld_pid=$!
controller_up() { timeout 10 scontrol ping | grep -q UP; }
wait_for slurmctld "$slurmctld_pid" controller_up

step="starting slurmd"
setsid slurmd -D -N "$host" >"$tmp/logs/slurmd.out" 2>&1 &
slurmd_pid=$!
node_idle() { [[ $(timeout 10 sinfo -h -n "$host" -o %t) == idle ]]; }
wait_for "slurmd (node $host idle in sinfo)" "$slurmd_pid" node_idle
say "cluster up in $((SECONDS - cluster_started)) s: node $host, $cpus CPUs, $mem MB"
step="checking the daemons listen on loopback only"
for port in "$SLURMCTLD_PORT" "$SLURMD_PORT"; do
  listening=$(ss -Hltn "sport = :$port" | awk '{ print $4 }')
  [[ -n $listening ]] || die "nothing listens on port $port"
  if grep -v -E '^127\.0\.0\.1:' <<<"$listening" | grep -q .; then
    die "port $port is open beyond loopback: $(paste -sd' ' <<<"$listening")"
  fi
done

# --- the job array ----------------------------------------------------------------------------
step="running the job array"
{
  echo '#!/bin/bash'
  echo 'set -euo pipefail'
  printf 'exec %q eval' "$cmcl"
  printf ' %q' "${eval_args[@]}"
  # shellcheck disable=SC2016 # expanded in the job, not here
  printf ' --jobs 1 --shard "${SLURM_ARRAY_TASK_ID}/%d" -o %q"/part-${SLURM_ARRAY_TASK_ID}"\n' "$PARTS" "$tmp"
} >"$tmp/part.sh"
array_started=$SECONDS
job_id=$(timeout 30 sbatch --parsable --job-name=cmcl-cluster-test --array="1-$PARTS" \
  --cpus-per-task=1 --time=$(((ARRAY_TIMEOUT + 59) / 60)) --chdir="$tmp" \
  --output="$tmp/logs/part-%a.out" "$tmp/part.sh")
job_id=${job_id%%;*}
say "submitted array job $job_id ($PARTS parts): $EVAL_ARGS"
deadline=$((SECONDS + ARRAY_TIMEOUT))
while :; do
  queued=$(timeout 10 squeue -h -j "$job_id" -o %i) || die "squeue failed"
  [[ -z $queued ]] && break
  ((SECONDS < deadline)) || die "job array $job_id not finished after $ARRAY_TIMEOUT s"
  alive "$slurmd_pid" slurmd
  sleep 1
done
array_s=$((SECONDS - array_started))
# Without accounting, scontrol still knows finished jobs for MinJobAge seconds.
states=$(timeout 10 scontrol -o show job "$job_id")
for ((i = 1; i <= PARTS; i++)); do
  line=$(grep -E "(^| )ArrayTaskId=$i( |$)" <<<"$states" || true)
  [[ -n $line ]] || die "scontrol does not know array task $i"
  state=$(grep -o 'JobState=[A-Z_]*' <<<"$line" | cut -d= -f2)
  code=$(grep -o ' ExitCode=[0-9:]*' <<<"$line" | cut -d= -f2)
  [[ $state == COMPLETED && $code == 0:0 ]] || die "array task $i ended $state with exit code $code"
  [[ -s $tmp/logs/part-$i.out ]] || die "array task $i left no job log"
  [[ -s $tmp/part-$i/results.csv ]] || die "array task $i wrote no results.csv"
done
say "job array done in $array_s s, every task COMPLETED with exit code 0"

step="merging the parts"
parts=()
for ((i = 1; i <= PARTS; i++)); do parts+=("$tmp/part-$i"); done
timeout "$RUN_TIMEOUT" "$cmcl" eval merge "${parts[@]}" -o "$tmp/merged" >"$tmp/logs/merge.out" 2>&1 ||
  die "cmcl eval merge failed"

# --- the same evaluation in one run -----------------------------------------------------------
step="running the evaluation without Slurm"
single_started=$SECONDS
timeout "$RUN_TIMEOUT" "$cmcl" eval "${eval_args[@]}" --jobs 2 -o "$tmp/single" \
  >"$tmp/logs/single.out" 2>&1 || die "the single run failed"
say "single run done in $((SECONDS - single_started)) s"

step="comparing merged and single results"
"$repo/scripts/compare-results.sh" "$tmp/merged/results.csv" "$tmp/single/results.csv"
