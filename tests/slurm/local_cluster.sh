#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the tests: munged and
# slurmctld/slurmd with a generated slurm.conf, all under one work folder,
# on ports of their own. Needs root and the Debian packages slurm-wlm and
# munge.
#   local_cluster.sh start DIR   start the daemons; prints "export SLURM_CONF=..."
#   local_cluster.sh stop DIR    stop them
# start exits 77 (with the reason on stdout) where the cluster cannot start.
set -u
cmd=$1
dir=$2
skip() { echo "SKIPPED: $*"; exit 77; }
case "$cmd" in
start)
    [ "$(id -u)" -eq 0 ] || skip "a local Slurm cluster needs root"
    for b in munged slurmctld slurmd sbatch; do
        command -v "$b" > /dev/null || skip "$b is not installed (Debian packages slurm-wlm, munge)"
    done
    mkdir -p "$dir"/{state,spool,log,munge}
    chmod 700 "$dir/munge"
    host=$(hostname -s)
    cpus=$(nproc)
    mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
    # Ports of our own: not the defaults, in case a real Slurm runs here.
    base=$((17000 + RANDOM % 2000))
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1 count=1024 status=none
    chmod 400 "$dir/munge/munge.key"
    munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
        --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
        --seed-file="$dir/munge/munge.seed" > "$dir/log/munged.out" 2>&1 ||
        skip "munged did not start: $(tail -n 1 "$dir/log/munged.log" 2> /dev/null)"
    cat > "$dir/slurm.conf" << CONF
ClusterName=flexbeamtest
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SwitchType=switch/none
LaunchParameters=enable_nss_slurm
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=flexbeam Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -f "$SLURM_CONF" > "$dir/log/slurmctld.out" 2>&1 ||
        skip "slurmctld did not start: $(tail -n 2 "$dir/log/slurmctld.log" 2> /dev/null | tr '\n' ' ')"
    slurmd -f "$SLURM_CONF" > "$dir/log/slurmd.out" 2>&1 ||
        skip "slurmd did not start: $(tail -n 2 "$dir/log/slurmd.log" 2> /dev/null | tr '\n' ' ')"
    for _ in $(seq 60); do
        state=$(sinfo -h -o %T 2> /dev/null | head -n 1)
        [ "$state" = idle ] && break
        sleep 0.5
    done
    [ "${state:-}" = idle ] ||
        skip "the Slurm node did not become idle (state '${state:-none}'): $(tail -n 2 "$dir/log/slurmd.log" | tr '\n' ' ')"
    echo "export SLURM_CONF=$SLURM_CONF"
    ;;
stop)
    for p in slurmd slurmctld; do
        [ -f "$dir/$p.pid" ] && kill "$(cat "$dir/$p.pid")" 2> /dev/null
    done
    [ -f "$dir/munge/munged.pid" ] && kill "$(cat "$dir/munge/munged.pid")" 2> /dev/null
    sleep 1
    exit 0
    ;;
*)
    echo "usage: local_cluster.sh start|stop DIR" >&2
    exit 2
    ;;
esac
