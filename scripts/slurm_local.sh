#!/bin/bash
# slurm_local.sh -- a private single-node Slurm cluster on this machine, for
# trying `make <sweep> RUNNER=slurm` without a real cluster, and for the test
# that runs a sweep on it (tests/test_slurm.sh).
#
#   scripts/slurm_local.sh start [DIR]   munge key, slurm.conf for this host,
#                                        munged, slurmctld and slurmd, one
#                                        partition "wetad" with this machine's
#                                        cores and memory; prints the
#                                        SLURM_CONF line to export
#   scripts/slurm_local.sh stop [DIR]    stops the daemons (and removes nothing)
#   scripts/slurm_local.sh status [DIR]  sinfo of the cluster
#
# DIR (default ${WETAD_SLURM_DIR:-/tmp/wetad-slurm}) holds everything: the
# key, the configuration, the daemons' state, logs and sockets.  The ports
# are WETAD_SLURM_PORT and the next one (default 6817, 6818).  Slurm and
# munge come from Debian (slurm-wlm, munge: `make deps` installs them).  The
# daemons run as the calling user (root on a CI machine); the jobs run as
# that user too.
set -u
cmd=${1:-status}
D=$(realpath -m "${2:-${WETAD_SLURM_DIR:-/tmp/wetad-slurm}}")
PORT=${WETAD_SLURM_PORT:-6817}
export SLURM_CONF=$D/slurm.conf

die() { echo "slurm_local.sh: $*" >&2; exit 1; }

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

stop() {
  for p in slurmd slurmctld munged; do
    if pid_alive "$D/$p.pid"; then
      kill "$(cat "$D/$p.pid")" 2>/dev/null
      for _ in $(seq 50); do pid_alive "$D/$p.pid" || break; sleep 0.1; done
      pid_alive "$D/$p.pid" && kill -9 "$(cat "$D/$p.pid")" 2>/dev/null
    fi
    rm -f "$D/$p.pid"
  done
  # the job steps a killed slurmd leaves behind
  pkill -f "slurmstepd.*$D" 2>/dev/null || true
  return 0
}

start() {
  for t in munged slurmctld slurmd sbatch; do
    command -v $t >/dev/null 2>&1 || [ -x /usr/sbin/$t ] || die "$t not found (make deps installs slurm-wlm and munge)"
  done
  stop
  mkdir -p "$D/state" "$D/spool" "$D/munge"
  chmod 700 "$D/munge"
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  user=$(id -un)
  if [ ! -s "$D/munge/munge.key" ]; then
    dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 status=none || die "cannot write the munge key"
  fi
  chmod 400 "$D/munge/munge.key"
  cat > "$D/slurm.conf" <<EOF
# a private single-node cluster (scripts/slurm_local.sh)
ClusterName=wetad
SlurmctldHost=$host
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge/munge.socket
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# the backfill pass every 2 s (default 30): a requeued task released to start
# 3 s later (slurm_sweep.py wait) starts at a following pass (measured: 1 s
# after its begin time in one test_slurm run, 32 s in another)
SchedulerParameters=bf_interval=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
JobRequeue=1
KillWait=30
MinJobAge=600
SlurmdTimeout=60
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=wetad Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  /usr/sbin/munged --socket="$D/munge/munge.socket" --key-file="$D/munge/munge.key" \
    --pid-file="$D/munged.pid" --log-file="$D/munged.log" --seed-file="$D/munge/munge.seed" --force \
    || die "munged did not start (see $D/munged.log)"
  /usr/sbin/slurmctld -f "$D/slurm.conf" || die "slurmctld did not start (see $D/slurmctld.log)"
  /usr/sbin/slurmd -f "$D/slurm.conf" || die "slurmd did not start (see $D/slurmd.log)"
  for _ in $(seq 100); do
    state=$(sinfo -h -N -o %t 2>/dev/null | head -1)
    case "$state" in idle*|mix*|alloc*) break ;; esac
    sleep 0.2
  done
  case "$state" in
    idle*|mix*|alloc*) ;;
    *) stop; die "the node did not come up (state '$state'; see $D/slurmctld.log and $D/slurmd.log)" ;;
  esac
  echo "slurm_local.sh: cluster up in $D (node $host, $cpus cores, $mem MB, partition wetad)"
  echo "export SLURM_CONF=$D/slurm.conf"
}

case "$cmd" in
  start) start ;;
  stop) stop; echo "slurm_local.sh: stopped ($D)" ;;
  status) sinfo ;;
  *) die "usage: slurm_local.sh start|stop|status [DIR]" ;;
esac
