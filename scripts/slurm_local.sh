#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for trying and testing `--backend slurm`:
# munged, slurmctld and slurmd (Debian's slurm-wlm and munge) with every file of theirs in
# one scratch folder, listening on loopback only, run as root.
#
#   scripts/slurm_local.sh start DIR   # writes DIR/slurm.conf, starts the daemons, waits
#                                      # until the node is idle; then: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm_local.sh stop DIR    # stops them (also after a failed start)
#
# Ports: LGT_SLURM_PORT (slurmctld, default 16817) and the next one (slurmd).
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
dir=$(mkdir -p "$2" && cd "$2" && pwd)

stop() {
  local pid f
  for f in slurmd slurmctld munged; do
    [ -f "$dir/$f.pid" ] || continue
    pid=$(cat "$dir/$f.pid")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$f.pid"
  done
}

start() {
  for cmd in munged slurmctld slurmd sinfo; do
    command -v "$cmd" >/dev/null || [ -x "/usr/sbin/$cmd" ] || {
      echo "slurm_local: $cmd not found (install Debian's slurm-wlm and munge)" >&2; exit 77; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "slurm_local: the daemons run as root here" >&2; exit 2; }
  stop
  local port=${LGT_SLURM_PORT:-16817} host
  host=$(hostname -s)
  mem_mb=$(( $(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 - 512 ))
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  rm -rf "${dir:?}/state/"* "${dir:?}/spool/"*
  head -c 1024 /dev/urandom > "$dir/munge.key"
  chmod 600 "$dir/munge.key"
  PATH=$PATH:/usr/sbin munged --force --key-file="$dir/munge.key" --socket="$dir/munge.sock" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed"
  cat > "$dir/slurm.conf" <<EOF
# Written by scripts/slurm_local.sh: one node ($host), loopback only, state in $dir.
ClusterName=lgtlocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=300
SchedulerType=sched/backfill
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/slurm.conf
  PATH=$PATH:/usr/sbin slurmctld -c
  PATH=$PATH:/usr/sbin slurmd
  for _ in $(seq 100); do
    if sinfo -h -o %T 2>/dev/null | grep -q idle; then
      echo "slurm_local: node $host idle; export SLURM_CONF=$dir/slurm.conf"
      return 0
    fi
    sleep 0.2
  done
  echo "slurm_local: the node did not come up in 20 s; logs in $dir/log:" >&2
  tail -n 5 "$dir"/log/*.log >&2 || true
  stop
  exit 1
}

case "$action" in
  start) start ;;
  stop) stop; echo "slurm_local: stopped ($dir)" ;;
  *) usage ;;
esac
