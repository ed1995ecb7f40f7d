#!/usr/bin/env bash
# A real Slurm run: a single-node cluster on localhost (local_cluster.sh),
# the demonstration sweep submitted as a job array of 3 shards with
# `sbatch --wait`, a merge job that depends on it (--dependency=afterok),
# the merged results compared with the unsharded run bit for bit, then the
# daemons shut down. Exit 77 (skipped, the reason printed) where Slurm
# cannot start here.
# Usage: check_slurm.sh SWEEP_DEMO [CASES]
set -u
demo=$1
cases=${2:-11}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work=$(mktemp -d /tmp/flexbeam_slurm.XXXXXX)
chmod 755 "$work"
cleanup() { bash "$here/local_cluster.sh" stop "$work/cluster" > /dev/null 2>&1; rm -rf "$work"; }
trap cleanup EXIT
out=$(bash "$here/local_cluster.sh" start "$work/cluster")
rc=$?
if [ "$rc" -ne 0 ]; then
    echo "$out"
    exit "$rc"
fi
eval "$out" # export SLURM_CONF=...
set -e
t0=$(date +%s.%N)
"$demo" run "$work/all.json" --cases "$cases" --threads 1 --quiet
t1=$(date +%s.%N)
bash "$here/submit_demo_sweep.sh" "$demo" "$work" "$cases" 3
t2=$(date +%s.%N)
cat "$work/merge.out"
"$demo" compare "$work/all.json" "$work/merged.json"
awk -v a="$t0" -v b="$t1" -v c="$t2" -v n="$cases" 'BEGIN {
    printf "slurm: %d cases, one process %.2f s; job array of 3 shards + merge job %.2f s\n", n, b - a, c - b }'
