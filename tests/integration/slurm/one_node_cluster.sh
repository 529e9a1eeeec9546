#!/usr/bin/env bash
# A private one-node Slurm cluster for the study test (docs/protocols.md):
#   one_node_cluster.sh start DIR   munged on its own socket, slurmctld and slurmd on ports of their
#                                   own, everything (config, state, logs, pids) under DIR; prints
#                                   the SLURM_CONF to use; returns once the node is idle
#   one_node_cluster.sh stop DIR    stops the three daemons started in DIR
# Needs root, Debian's slurm-wlm and munge (scripts/test installs them).
set -euo pipefail

command="${1:-}"
dir="${2:-}"
if [ -z "$command" ] || [ -z "$dir" ]; then
  echo "usage: one_node_cluster.sh start|stop DIR" >&2
  exit 2
fi

stop_pid_file() {
  local file="$1"
  if [ -f "$file" ]; then
    local pid
    pid="$(cat "$file")"
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 1 50); do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
      done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$file"
  fi
}

if [ "$command" = stop ]; then
  stop_pid_file "$dir/slurmd.pid"
  stop_pid_file "$dir/slurmctld.pid"
  stop_pid_file "$dir/munged.pid"
  exit 0
fi
if [ "$command" != start ]; then
  echo "one_node_cluster.sh: unknown command \"$command\" (start or stop)" >&2
  exit 2
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "one_node_cluster.sh: the daemons need root (this is $(id -un))" >&2
  exit 1
fi
for program in munged slurmctld slurmd sbatch sinfo; do
  if ! command -v "$program" >/dev/null 2>&1; then
    echo "one_node_cluster.sh: $program not found: install slurm-wlm and munge" \
      "(scripts/test does)" >&2
    exit 1
  fi
done
if [ ! -r /etc/munge/munge.key ]; then
  echo "one_node_cluster.sh: /etc/munge/munge.key is missing (the munge package creates it)" >&2
  exit 1
fi

mkdir -p "$dir"/{state,spool,log}
chmod 700 "$dir"
host="$(hostname -s)"
# Ports of this cluster's own, away from Slurm's defaults and from another test's cluster.
base=$((20000 + ($$ % 2000) * 2))
socket="$dir/munge.socket"

munged --force --socket="$socket" --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munged.seed" --key-file=/etc/munge/munge.key

cat >"$dir/slurm.conf" <<EOF
# A one-node cluster for handover-studio's study test (tests/integration/slurm).
ClusterName=handover-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmctldPort=$base
SlurmdPort=$((base + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 150); do
  if sinfo -h -o %T 2>/dev/null | grep -q '^idle'; then
    echo "$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
echo "one_node_cluster.sh: the node did not become idle within 30 s; sinfo says:" >&2
sinfo >&2 || true
tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
exit 1
