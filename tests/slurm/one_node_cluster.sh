#!/usr/bin/env bash
# starts a throwaway one-node Slurm cluster on this machine (munged, slurmctld and slurmd, as root,
# without systemd or cgroups), runs COMMAND against it, then cancels its jobs and stops every
# daemon it started, by pid, however COMMAND ends. COMMAND sees SLURM_CONF (so sbatch, squeue,
# scancel ... talk to this cluster) and LANDER_SLURM_PARTITION. the munge key, state and logs live
# in a temporary directory, removed on success and kept (and named) on failure.
#
# usage: one_node_cluster.sh [--time-limit SECONDS] COMMAND [ARG]...
#   --time-limit  stop COMMAND with SIGTERM after SECONDS (then clean up as on any failure)
set -euo pipefail

time_limit=0
if [[ ${1:-} == --time-limit ]]; then
  time_limit=${2:?--time-limit needs SECONDS}
  shift 2
fi
if (($# == 0)); then
  echo "usage: $0 [--time-limit SECONDS] COMMAND [ARG]..." >&2
  exit 2
fi
for tool in munged mungekey slurmctld slurmd sinfo squeue scancel ss; do
  if ! command -v "$tool" >/dev/null; then
    echo "one_node_cluster: $tool not found: run tools/setup.sh (packages slurm-wlm, munge)" >&2
    exit 2
  fi
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lander-slurm.XXXXXX")
# munged refuses a key or socket directory that others may write; 0711 lets clients reach it
chmod 0711 "$tmp"
mkdir -m 0700 "$tmp"/{ctld,spool,log,run}
mkdir -m 0711 "$tmp/munge"
pids=()
names=()

fail() {
  echo "one_node_cluster: $*" >&2
  exit 1
}

log_tails() {
  local f
  for f in "$tmp"/log/*; do
    [[ -s $f ]] || continue
    echo "---- last lines of $f"
    tail -n 30 "$f"
  done >&2
}

cancel_jobs() {
  # jobs outlive slurmd (slurmstepd runs them): end them first, while the cluster still answers
  [[ -n ${SLURM_CONF:-} && -f $SLURM_CONF ]] || return 0
  [[ -n ${pids[1]:-} ]] && kill -0 "${pids[1]}" 2>/dev/null || return 0
  scancel --user="$(id -un)" 2>/dev/null || true
  for _ in $(seq 60); do
    [[ -z $(squeue -h -o %i 2>/dev/null) ]] && return 0
    sleep 0.5
  done
  echo "one_node_cluster: jobs still in the queue after scancel:" >&2
  squeue >&2 || true
}

stop_daemons() {
  # newest first: slurmd, slurmctld, then munged, each by the pid it was started with
  local i pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "one_node_cluster: ${names[i]} (pid $pid) ignored SIGTERM for 10 s: SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
  done
}

on_exit() {
  local status=$?
  trap - EXIT INT TERM
  cancel_jobs
  stop_daemons
  if ((status == 0)); then
    rm -rf "$tmp"
  else
    log_tails
    echo "one_node_cluster: exit $status; munge key, state and logs kept in $tmp" >&2
  fi
  exit "$status"
}
trap on_exit EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# a TCP port nothing listens on; never one of the arguments
free_port() {
  local port used
  used=$(ss -Htan | awk '{print $4}' | sed 's/.*://' | sort -u)
  while true; do
    port=$((20000 + RANDOM % 40000))
    grep -qx "$port" <<<"$used" && continue
    [[ " $* " == *" $port "* ]] && continue
    echo "$port"
    return
  done
}

# starts a daemon in the foreground of a background job, its output in log/NAME.out
start() {
  local name=$1
  shift
  "$@" >"$tmp/log/$name.out" 2>&1 &
  pids+=($!)
  names+=("$name")
}

# munge: a key of its own, with its socket, pid, seed and log in $tmp
mungekey --create --keyfile="$tmp/munge/munge.key" --bits=1024
chmod 0400 "$tmp/munge/munge.key"
munge_socket="$tmp/munge/munge.socket"
start munged munged --foreground --force --socket="$munge_socket" \
  --key-file="$tmp/munge/munge.key" --pid-file="$tmp/run/munged.pid" \
  --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/munged.seed"
for _ in $(seq 100); do
  [[ -S $munge_socket ]] && break
  kill -0 "${pids[0]}" 2>/dev/null || fail "munged exited at start"
  sleep 0.1
done
[[ -S $munge_socket ]] || fail "munged made no socket $munge_socket in 10 s"

# slurm.conf for one node with this machine's CPUs (as slurmd -C finds them): linuxproc process
# tracking and no task, cgroup or accounting plugins (nothing needs systemd or cgroup mounts);
# root runs everything; the controller on 127.0.0.1 at a free port
host=$(hostname -s)
node_line=$(slurmd -C | head -n 1 | sed "s/^NodeName=[^ ]*/NodeName=$host/")
ctld_port=$(free_port)
slurmd_port=$(free_port "$ctld_port")
partition=lander
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=lander-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$munge_socket
CredType=cred/munge
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
# finished jobs stay visible to scontrol for the tests' checks
MinJobAge=3600
KillWait=10
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=$partition Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

start slurmctld slurmctld -D -i -f "$SLURM_CONF"
start slurmd slurmd -D -N "$host" -f "$SLURM_CONF"

# the node takes jobs once sinfo shows it idle
state=""
for _ in $(seq 120); do
  for i in "${!pids[@]}"; do
    kill -0 "${pids[i]}" 2>/dev/null || fail "${names[i]} exited at start"
  done
  state=$(sinfo -h -N -n "$host" -o %t 2>/dev/null || true)
  [[ $state == idle ]] && break
  sleep 0.5
done
[[ $state == idle ]] || fail "node $host not idle after 60 s (state '${state:-unknown}')"
echo "one_node_cluster: node $host idle in partition $partition ($(sinfo -h -N -o %c) CPUs);" \
  "slurmctld on 127.0.0.1:$ctld_port, slurmd on :$slurmd_port; pids ${pids[*]}; in $tmp"

export LANDER_SLURM_PARTITION=$partition
if ((time_limit > 0)); then
  # --foreground: COMMAND keeps the terminal's signals; -k: it gets 30 s to stop after SIGTERM
  timeout --foreground -k 30 "$time_limit" "$@"
else
  "$@"
fi
