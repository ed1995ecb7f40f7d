#!/usr/bin/env bash
# The performance study (the speed-accuracy frontier and the stability runs)
# on a Slurm cluster: a job array of N shards and a merge job that depends
# on it (--dependency=afterok), writing the same performance.json and
# performance.md as ./validation/run.sh on one machine. Slurm schedules,
# places and retries (requeue); this only partitions and merges.
#
# Usage: validation/slurm/submit_performance.sh [--full] [--shards N] [--out DIR]
#            [--wait] [-- SBATCH_OPTIONS...]
#   build first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake
#   --build build), on a file system every node sees; SBATCH_OPTIONS (a
#   partition, an account, a time limit) go to both submissions.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
here="$root/validation/slurm"
full=()
shards=8
out="$root/build/validation"
wait=()
extra=()
while [ $# -gt 0 ]; do
    case "$1" in
        --full) full=(--full) ;;
        --shards) shards=$2; shift ;;
        --out) out=$2; shift ;;
        --wait) wait=(--wait) ;;
        --) shift; extra=("$@"); break ;;
        *) echo "usage: $0 [--full] [--shards N] [--out DIR] [--wait] [-- SBATCH_OPTIONS...]" >&2
           exit 2 ;;
    esac
    shift
done
[ -x "$root/build/validation/performance" ] ||
    { echo "$0: build first: $root/build/validation/performance is missing" >&2; exit 2; }
command -v sbatch > /dev/null || { echo "$0: sbatch not found: not a Slurm submit host" >&2; exit 2; }
mkdir -p "$out/slurm"
rm -f "$out"/performance_shard-*-of-*.json
array=$(sbatch --parsable --array=0-$((shards - 1)) --output="$out/slurm/shard-%a.out" \
    "${extra[@]}" "$here/performance_shard.sbatch" "$root" "$out" "${full[@]}")
echo "submitted the shards: job array $array (${shards} tasks)"
merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" --output="$out/slurm/merge.out" \
    "${wait[@]}" "${extra[@]}" "$here/performance_merge.sbatch" "$root" "$out" "${full[@]}")
echo "submitted the merge: job $merge (after every shard succeeded)"
[ ${#wait[@]} -gt 0 ] && echo "done: $out/performance.md"
exit 0
