#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying and testing `polyform sweep --slurm`.
#
#   scripts/slurm-local.sh          install slurm-wlm and munge (Debian 12), write slurm.conf for
#                                   this host, start munged, slurmctld and slurmd if they are not
#                                   running, wait until the node is idle. Idempotent: when the
#                                   cluster already answers it only says so.
#   scripts/slurm-local.sh status   exit 0 when a node answers (sinfo), 1 otherwise
#   scripts/slurm-local.sh stop     stop the daemons this script started (by their process ids)
#
# Runs as root, or re-runs itself with sudo. No systemd needed: the daemons are started by hand.
# The process ids of what it started are kept in /run/polyform-slurm/; a daemon that was
# already running (started by someone else) is used, and never stopped.
set -euo pipefail

state_dir=/run/polyform-slurm
conf=/etc/slurm/slurm.conf
marker="# written by polyform scripts/slurm-local.sh"
wait_s=${SLURM_LOCAL_WAIT_S:-60}

say() { echo "slurm-local: $*"; }
die() { echo "slurm-local: error: $*" >&2; exit 1; }

cmd=${1:-start}
case "$cmd" in
  start | stop | status) ;;
  -h | --help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) die "unknown command '$cmd' (start, stop, status)" ;;
esac

# The pid in a daemon's pid file, if that process is still the daemon; empty otherwise.
daemon_pid() {  # pidfile name
  local pid
  [ -f "$1" ] || return 0
  pid=$(cat "$1" 2>/dev/null || true)
  if [ -n "$pid" ] && [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$2" ]; then
    echo "$pid"
  fi
}

# A node answers: sinfo lists it in a usable state (idle, mixed or allocated; a trailing '*'
# means "not responding", which does not match).
# (sinfo retries for about 9 s when no controller listens, so when slurm.conf is ours and our
# slurmctld is not running, the answer is known without asking.)
node_answers() {
  command -v sinfo >/dev/null 2>&1 || return 1
  if [ -f "$conf" ] && grep -qxF "$marker" "$conf" && [ -z "$(daemon_pid /run/slurmctld.pid slurmctld)" ]; then
    return 1
  fi
  local states
  states=$(timeout 10 sinfo -h -N -o '%T' 2>/dev/null) || return 1
  grep -Eqx '(idle|mixed|allocated|completing)' <<<"$states"
}

if [ "$cmd" = status ]; then
  if node_answers; then say "a node answers: $(sinfo -h -N -o '%N %T' | tr '\n' ' ')"; exit 0; fi
  say "no Slurm node answers"; exit 1
fi

if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || die "run as root (or install sudo)"
  exec sudo -- "$0" "$@"
fi

# The pid of a daemon we started, if it is still that program; empty otherwise.
live_pid() {  # name
  local f="$state_dir/$1.pid" pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f")
  if [ -n "$pid" ] && [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$1" ]; then
    echo "$pid"
  fi
}

stop_one() {  # name
  local pid
  pid=$(live_pid "$1")
  if [ -z "$pid" ]; then rm -f "$state_dir/$1.pid"; return 0; fi
  say "stopping $1 (pid $pid)"
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do
    [ -d "/proc/$pid" ] || break
    sleep 0.1
  done
  if [ -d "/proc/$pid" ]; then
    say "$1 (pid $pid) did not stop within 10 s: killing it"
    kill -KILL "$pid" 2>/dev/null || true
  fi
  rm -f "$state_dir/$1.pid"
}

if [ "$cmd" = stop ]; then
  stopped=0
  for d in slurmd slurmctld munged; do
    if [ -n "$(live_pid "$d")" ]; then stopped=1; fi
    stop_one "$d"
  done
  [ "$stopped" = 1 ] || say "nothing to stop (no daemon started by this script is running)"
  exit 0
fi

# ---- start ----------------------------------------------------------------------------------
start_time=$SECONDS

munge_works() { timeout 5 munge -n 2>/dev/null | timeout 5 unmunge >/dev/null 2>&1; }
if munge_works && node_answers; then
  say "already running: $(sinfo -h -N -o '%N %T' | tr '\n' ' ')(nothing to do)"
  exit 0
fi

# 1. Packages.
packages=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]} (under a minute)"
  apt-get update -qq
  # The packages' own service start fails without systemd (or is denied by policy-rc.d in
  # containers); that is expected: the daemons are started below.
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >/tmp/slurm-local-apt.log 2>&1 || { cat /tmp/slurm-local-apt.log >&2; die "apt-get install failed"; }
fi

# 2. munge: a key and folders owned by munge.
install -d -o munge -g munge -m 0700 /etc/munge /var/log/munge
install -d -o munge -g munge -m 0711 /var/lib/munge
install -d -o munge -g munge -m 0755 /run/munge
if [ ! -s /etc/munge/munge.key ]; then
  say "creating /etc/munge/munge.key"
  dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown munge:munge /etc/munge/munge.key
chmod 0400 /etc/munge/munge.key

# 3. slurm.conf for this host. An existing slurm.conf that this script did not write is left
#    alone (it belongs to a real installation): then we stop and say so.
host=$(hostname -s)
cpus=$(nproc)
install -d -m 0755 "$state_dir" /etc/slurm /var/log/slurm
install -d -m 0700 /var/spool/slurmctld /var/spool/slurmd
new_conf="$marker
# A one-node cluster on $host for polyform's tests: see docs/sweeps.md.
ClusterName=polyform
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=10
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
"
conf_changed=0
if [ -f "$conf" ] && ! grep -qxF "$marker" "$conf"; then
  die "$conf exists and was not written by this script: a real Slurm installation? Not touching it."
fi
if [ ! -f "$conf" ] || [ "$(cat "$conf")" != "$(printf '%s' "$new_conf")" ]; then
  say "writing $conf (node $host, $cpus CPUs, partition 'local')"
  printf '%s' "$new_conf" >"$conf"
  conf_changed=1
fi

# 4. Daemons. A daemon we started earlier is restarted when slurm.conf changed.
if [ "$conf_changed" = 1 ]; then
  for d in slurmd slurmctld; do stop_one "$d"; done
fi

wait_for() {  # seconds command...
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

start_daemon() {  # name pidfile command...
  local name=$1 pidfile=$2 pid; shift 2
  pid=$(daemon_pid "$pidfile" "$name")
  if [ -n "$pid" ]; then say "$name already running (pid $pid)"; return 0; fi
  rm -f "$pidfile"
  say "starting $name"
  "$@" || die "$name did not start (see its log under /var/log)"
  wait_for 10 test -s "$pidfile" \
    || die "$name wrote no pid file $pidfile within 10 s (see its log under /var/log)"
  pid=$(daemon_pid "$pidfile" "$name")
  [ -n "$pid" ] || die "$name exited right after starting (see its log under /var/log)"
  echo "$pid" >"$state_dir/$name.pid"
  say "$name running (pid $pid)"
}

start_daemon munged /run/munge/munged.pid runuser -u munge -- /usr/sbin/munged
munge_works || die "munged runs but 'munge -n | unmunge' fails (see /var/log/munge/munged.log)"

start_daemon slurmctld /run/slurmctld.pid /usr/sbin/slurmctld
start_daemon slurmd /run/slurmd.pid /usr/sbin/slurmd

# 5. Wait until the node is idle (ReturnToService=2 brings a node back that was down).
if ! wait_for "$wait_s" node_answers; then
  sinfo -N -l >&2 || true
  tail -n 20 /var/log/slurm/slurmctld.log /var/log/slurm/slurmd.log >&2 || true
  die "no Slurm node answers after ${wait_s} s"
fi
say "ready in $((SECONDS - start_time)) s: $(sinfo -h -N -o '%N %T %c CPUs, partition %P' | tr '\n' ' ')"
say "stop it with: $0 stop"
