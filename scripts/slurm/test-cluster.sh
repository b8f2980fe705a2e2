#!/usr/bin/env bash
# A one-machine Slurm cluster for tests: this machine is both the controller and the one
# compute node (issue 14, item 4; the set-up of shared/notes/slurm-single-node.md).
#
#   scripts/slurm/test-cluster.sh start DIR   # MUNGE (unless one runs), slurmctld, slurmd
#   export SLURM_CONF=DIR/slurm.conf          # sbatch, squeue, sinfo talk to this cluster
#   scripts/slurm/test-cluster.sh stop DIR    # cancels its jobs, kills the pids it started
#
# Runs as root, in a container without systemd or cgroups (CI machines, this project's dev
# machine). Everything Slurm writes (slurm.conf, state, spool, pid and log files) is under DIR;
# the daemons are started with `-f DIR/slurm.conf`, so the clients need SLURM_CONF set to it.
# MUNGE is the machine's one: if `munge -n | unmunge` already works it is used and left alone,
# otherwise munged is started as the munge user on its default socket (/run/munge) and its pid
# is recorded in DIR/munged.pid, so `stop` kills it too. `start` on a DIR left by a killed run
# stops what that run's pid files name, then starts afresh (`slurmctld -c`: clean state).
#
# Packages (Debian 12: Slurm 22.05): slurmctld slurmd slurm-client munge.
# Ports: SLURMCTLD_PORT (default 6817) and SLURMD_PORT (default 6818) from the environment.
# This is not how to run a real cluster: there the site's administrators run these daemons,
# and scripts/slurm/submit.sh is all a user needs (docs/sweeps-cluster.md).
set -euo pipefail

die() {
  echo "test-cluster.sh: $*" >&2
  exit 1
}

usage() {
  echo "usage: $0 start|stop DIR" >&2
  exit 2
}

[ $# -eq 2 ] || usage
action=$1
[ -n "$2" ] || usage
[ "$action" = start ] || [ "$action" = stop ] || usage
if [ "$action" = stop ] && [ ! -d "$2" ]; then exit 0; fi # nothing was started there
mkdir -p "$2"
dir=$(cd "$2" && pwd)
node=$(hostname -s)
# The daemons started here, in the order `stop` kills them (reverse of start).
daemons=(slurmd slurmctld munged)

# is_ours NAME PID: PID is alive and is the program NAME (a pid file of a killed run may name
# a pid the kernel has since given to another process: that one is never killed).
is_ours() {
  [ -n "$2" ] && [ -r "/proc/$2/comm" ] && [ "$(cat "/proc/$2/comm" 2>/dev/null)" = "$1" ]
}

# stop_pid NAME: TERM the pid in DIR/NAME.pid if it is NAME, KILL after 10 s, remove the file.
stop_pid() {
  local file="$dir/$1.pid" pid
  [ -f "$file" ] || return 0
  pid=$(tr -dc '0-9' <"$file")
  if is_ours "$1" "$pid"; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do
      is_ours "$1" "$pid" || break
      sleep 0.1
    done
    if is_ours "$1" "$pid"; then
      echo "test-cluster.sh: $1 (pid $pid) ignored TERM for 10 s: KILL" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  rm -f "$file"
}

# Cancel this cluster's jobs (their slurmstepd processes are slurmd's children and would
# outlive it), wait for the queue to empty (at most 10 s), then kill the daemons.
stop_cluster() {
  if [ -f "$dir/slurm.conf" ] && is_ours slurmctld "$(tr -dc '0-9' <"$dir/slurmctld.pid" 2>/dev/null)"; then
    export SLURM_CONF="$dir/slurm.conf"
    scancel --quiet --user=root 2>/dev/null || true
    for _ in $(seq 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  for d in "${daemons[@]}"; do stop_pid "$d"; done
}

# fail_start MESSAGE: a start that failed half-way stops what it started, then exits 1.
fail_start() {
  stop_cluster
  die "$@"
}

need() {
  command -v "$1" >/dev/null || die "$1 not found: install the Debian package $2 (apt-get install -y $2)"
}

start_munge() {
  if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    return 0 # a MUNGE daemon already answers: use it, and leave it running on stop
  fi
  [ -f /etc/munge/munge.key ] ||
    die "no MUNGE key /etc/munge/munge.key (the munge package makes one): runuser -u munge -- mungekey --create"
  install -d -o munge -g munge -m 0755 /run/munge
  runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/munged.pid ||
    fail_start "munged did not start (see /var/log/munge/munged.log)"
  cp /run/munge/munged.pid "$dir/munged.pid"
  for _ in $(seq 50); do
    munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && return 0
    sleep 0.1
  done
  fail_start "munged started but \`munge -n | unmunge\` fails (see /var/log/munge/munged.log)"
}

write_conf() {
  # The keys that make Slurm run without cgroups or systemd (notes: slurm-single-node.md):
  # root daemons, process tracking by /proc, no task plugin, cores as the consumable.
  cat >"$dir/slurm.conf" <<EOF
# Written by scripts/slurm/test-cluster.sh: a one-node test cluster, state under $dir.
ClusterName=quadlab-test
SlurmctldHost=$node
SlurmctldPort=${SLURMCTLD_PORT:-6817}
SlurmdPort=${SLURMD_PORT:-6818}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
SwitchType=switch/none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$node CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

# wait_idle: at most 30 s for sinfo to show the node idle.
wait_idle() {
  local state=""
  for _ in $(seq 150); do
    state=$(sinfo -h -N -n "$node" -o %t 2>/dev/null || true)
    [ "$state" = "idle" ] && return 0
    sleep 0.2
  done
  echo "test-cluster.sh: node $node is '${state:-not listed}' after 30 s, not idle; logs:" >&2
  tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 2>/dev/null || true
  return 1
}

start_cluster() {
  [ "$(id -u)" -eq 0 ] || die "must run as root (the daemons run as SlurmUser=root)"
  need slurmctld slurmctld
  need slurmd slurmd
  need sbatch slurm-client
  need munged munge
  stop_cluster # a DIR left by a killed run: its daemons, if still alive, then its state
  rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/slurm.conf"
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  start_munge
  write_conf
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -c -f "$SLURM_CONF" || fail_start "slurmctld did not start (see $dir/log/slurmctld.log)"
  slurmd -f "$SLURM_CONF" || fail_start "slurmd did not start (see $dir/log/slurmd.log)"
  wait_idle || fail_start "the cluster did not come up: stopped what was started"
  echo "test-cluster.sh: node $node idle; export SLURM_CONF=$SLURM_CONF"
}

case $action in
  start) start_cluster ;;
  stop) stop_cluster ;;
  *) usage ;;
esac
