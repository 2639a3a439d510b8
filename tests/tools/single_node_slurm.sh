#!/usr/bin/env bash
# A throw-away single-node Slurm cluster for tests: munged, slurmctld and slurmd (Debian's
# packages, installed by tools/setup), with every file of theirs under DIR and their own ports,
# so nothing of the machine's own configuration is used or changed. Run as root.
#   single_node_slurm.sh start DIR   # prints nothing on success; then SLURM_CONF=DIR/slurm.conf
#   single_node_slurm.sh stop DIR
set -euo pipefail
action=$1
dir=$(realpath -m "$2")

stop() {
  for daemon in slurmd slurmctld munged; do
    if [[ -f $dir/$daemon.pid ]]; then
      kill "$(cat "$dir/$daemon.pid")" 2>/dev/null || true
    fi
  done
  sleep 1
  for daemon in slurmd slurmctld munged; do
    if [[ -f $dir/$daemon.pid ]]; then
      kill -9 "$(cat "$dir/$daemon.pid")" 2>/dev/null || true
      rm -f "$dir/$daemon.pid"
    fi
  done
}

if [[ $action == stop ]]; then
  stop
  exit 0
fi
[[ $action == start ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[[ $(id -u) -eq 0 ]] || { echo "single_node_slurm: must run as root" >&2; exit 1; }
for tool in munged mungekey slurmctld slurmd sinfo sbatch; do
  command -v "$tool" >/dev/null || {
    echo "single_node_slurm: $tool not found: run tools/setup (munge, slurmctld, slurmd, slurm-client)" >&2
    exit 1
  }
done

rm -rf "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
chmod 700 "$dir/munge"
mungekey --create --keyfile="$dir/munge/munge.key" --force
chmod 400 "$dir/munge/munge.key"
munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/seed" \
  --force

node=$(hostname -s)
# What slurmd detects, less a margin for RealMemory (more than it sees drains the node).
read -r cpus boards sockets cores threads memory < <(slurmd -C | awk '
  /^NodeName/ { for (i = 2; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
                print v["CPUs"], v["Boards"], v["SocketsPerBoard"], v["CoresPerSocket"],
                      v["ThreadsPerCore"], int(v["RealMemory"] * 0.9) }')
cat > "$dir/slurm.conf" <<CONF
ClusterName=dvetest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MaxArraySize=10001
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus Boards=$boards SocketsPerBoard=$sockets CoresPerSocket=$cores ThreadsPerCore=$threads RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
# slurmd initialises a cgroup plugin even though nothing here uses cgroups (proctrack/linuxproc,
# task/none). Where /sys/fs/cgroup has nothing mounted (a chroot given /sys without its
# submounts, as a fresh-root check makes) autodetection fails and slurmd exits; the v1 plugin
# initialises without it.
if ! mountpoint -q /sys/fs/cgroup; then
  echo "CgroupPlugin=cgroup/v1" > "$dir/cgroup.conf"
fi
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 120); do
  if [[ $(sinfo -h -o %T 2>/dev/null) == idle ]]; then exit 0; fi
  sleep 0.5
done
echo "single_node_slurm: the node did not come up idle within 60 s; sinfo says: $(sinfo -h 2>&1)" >&2
tail -n 5 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
stop
exit 1
