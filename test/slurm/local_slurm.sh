#!/usr/bin/env bash
# A private single-node Slurm cluster on localhost, for tests (issue "On a cluster").
#
#   test/slurm/local_slurm.sh start STATE_DIR   # prints SLURM_CONF=STATE_DIR/slurm.conf
#   test/slurm/local_slurm.sh stop STATE_DIR
#
# `start` runs as root without systemd: it creates a MUNGE key and starts its own munged on a
# socket under STATE_DIR, writes a minimal slurm.conf (one node, `hostname -s`, 2 CPUs,
# partition `debug`; proctrack/linuxproc, task/none, no accounting; every state, spool, pid
# and log file under STATE_DIR; free ports from 6817 up), starts `slurmctld -D` and
# `slurmd -D`, records the three PIDs in STATE_DIR/pids/ and waits until sinfo shows the
# node idle (LOCAL_SLURM_TIMEOUT seconds, default 60). Clients reach this cluster, and no
# other, with `export SLURM_CONF=STATE_DIR/slurm.conf`.
# `stop` cancels the jobs of this cluster, then ends exactly the PIDs `start` recorded (each
# checked to still be the daemon started with this STATE_DIR) and nothing else.
#
# Exit status of `start`: 0 up; 77 when it cannot run here (not root, a binary missing);
# 1 when the daemons do not come up (they are stopped again and their log tails printed).
set -uo pipefail

usage() { echo "usage: $0 start|stop STATE_DIR" >&2; exit 2; }
(($# == 2)) || usage
action=$1
mkdir -p "$2" || exit 1
state=$(cd "$2" && pwd)
conf=$state/slurm.conf
pids=$state/pids

log() { echo "local_slurm: $*" >&2; }

# True when something accepts TCP connections on 127.0.0.1:$1.
port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# The PID recorded for daemon $1, if that process is still the one started with this state.
live_pid() {
  local file=$pids/$1 pid
  [[ -s $file ]] || return 1
  pid=$(<"$file")
  [[ -r /proc/$pid/cmdline ]] || return 1
  tr '\0' ' ' <"/proc/$pid/cmdline" | grep -qF -- "$state/" || return 1
  echo "$pid"
}

# True while process $1 exists and is not a zombie (an exited daemon nobody has reaped).
running() { [[ -d /proc/$1 ]] && ! grep -q '^State:.*Z' "/proc/$1/status" 2>/dev/null; }

stop_daemon() {
  local name=$1 pid i
  pid=$(live_pid "$name") || { rm -f "$pids/$name"; return 0; }
  kill -TERM "$pid" 2>/dev/null
  for ((i = 0; i < 100; ++i)); do
    running "$pid" || break
    sleep 0.1
  done
  if running "$pid"; then
    log "$name ($pid) ignored SIGTERM for 10 s, sending SIGKILL"
    kill -KILL "$pid" 2>/dev/null
  fi
  rm -f "$pids/$name"
}

stop() {
  if live_pid slurmctld >/dev/null; then
    # Jobs still running would leave slurmstepd and their processes behind slurmd.
    local jobs i
    jobs=$(SLURM_CONF=$conf squeue -h -o %A 2>/dev/null | sort -u)
    if [[ -n $jobs ]]; then
      # shellcheck disable=SC2086
      SLURM_CONF=$conf scancel $jobs 2>/dev/null
      for ((i = 0; i < 100; ++i)); do
        [[ -z $(SLURM_CONF=$conf squeue -h -o %A 2>/dev/null) ]] && break
        sleep 0.1
      done
    fi
  fi
  stop_daemon slurmd
  stop_daemon slurmctld
  stop_daemon munged
}

print_logs() {
  local f
  for f in "$state"/log/*.log "$state"/log/*.out; do
    [[ -s $f ]] || continue
    echo "--- $f (last 15 lines)" >&2
    tail -n 15 "$f" >&2
  done
}

start() {
  if [[ $(id -u) -ne 0 ]]; then log "not root: a private Slurm needs root"; exit 77; fi
  local b
  for b in munged mungekey slurmctld slurmd sinfo squeue scancel; do
    command -v "$b" >/dev/null 2>&1 || [[ -x /usr/sbin/$b ]] || {
      log "$b not found (Debian packages slurm-wlm, munge)"; exit 77; }
  done
  export PATH=$PATH:/usr/sbin
  if live_pid slurmctld >/dev/null || live_pid slurmd >/dev/null || live_pid munged >/dev/null; then
    log "a cluster is already running with state $state (stop it first)"; exit 1
  fi

  # munged insists on a key readable by its owner only and a socket directory (and every
  # directory above it) searchable by all.
  chmod 755 "$state"
  local dir=$state
  while [[ $dir != / ]]; do
    dir=$(dirname "$dir")
    [[ $(stat -c %A "$dir") == d??x??x??[xt]* ]] || {
      log "$dir is not searchable by all (munged refuses its socket below it): chmod a+x it"
      exit 1; }
  done
  mkdir -p "$state/munge-key" "$state/munge" "$state/log" "$state/ctld" "$state/spool" "$pids"
  chmod 700 "$state/munge-key"
  chmod 755 "$state/munge" "$state/log"
  if [[ ! -s $state/munge-key/munge.key ]]; then
    mungekey --create --keyfile="$state/munge-key/munge.key" || exit 1
  fi
  local socket=$state/munge/munge.socket
  munged --foreground --key-file="$state/munge-key/munge.key" --socket="$socket" \
    --pid-file="$state/munge/munged.pid" --log-file="$state/log/munged.log" \
    --seed-file="$state/munge-key/munged.seed" </dev/null >"$state/log/munged.out" 2>&1 &
  echo $! >"$pids/munged"

  local node ctld_port=6817
  node=$(hostname -s)
  while port_in_use "$ctld_port" || port_in_use $((ctld_port + 1)); do
    ctld_port=$((ctld_port + 2))
    ((ctld_port < 6917)) || { log "no free port pair in 6817-6917"; stop; exit 1; }
  done
  cat >"$conf" <<EOF
# Written by test/slurm/local_slurm.sh: a private single-node cluster for tests.
ClusterName=fraccoltest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
# The node's CPUs as configured here, whatever the machine has.
SlurmdParameters=config_overrides
MailProg=/bin/true
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/log/slurmctld.pid
SlurmdPidFile=$state/log/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$conf

  # The socket must exist before the Slurm daemons authenticate anything.
  local i
  for ((i = 0; i < 100; ++i)); do
    [[ -S $socket ]] && break
    live_pid munged >/dev/null || break
    sleep 0.1
  done
  [[ -S $socket ]] || { log "munged did not create $socket"; print_logs; stop; exit 1; }

  slurmctld -D -f "$conf" </dev/null >"$state/log/slurmctld.out" 2>&1 &
  echo $! >"$pids/slurmctld"
  slurmd -D -f "$conf" -N "$node" </dev/null >"$state/log/slurmd.out" 2>&1 &
  echo $! >"$pids/slurmd"

  local timeout=${LOCAL_SLURM_TIMEOUT:-60} began=$SECONDS status=""
  while ((SECONDS - began < timeout)); do
    status=$(sinfo -h -n "$node" -o %t 2>/dev/null)
    [[ $status == idle ]] && break
    for b in munged slurmctld slurmd; do
      live_pid "$b" >/dev/null || { log "$b exited during start-up"; print_logs; stop; exit 1; }
    done
    sleep 0.2
  done
  if [[ $status != idle ]]; then
    log "node $node not idle after ${timeout} s (state '${status}')"; print_logs; stop; exit 1
  fi
  echo "SLURM_CONF=$conf"
}

case $action in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
