#!/bin/bash
# The merge job of the performance study on a cluster (after every shard,
# --dependency=afterok): the cost per right-hand side (Google Benchmark, on
# this node), the merge of the shards with the side-by-side history
# timings, and performance.json / performance.md, as the single-machine run
# writes them. Arguments: ROOT OUT [--full]
#SBATCH --job-name=flexbeam-perf-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
set -euo pipefail
root=$1
out=$2
shift 2
min_time=0.05
[ "${1:-}" = --full ] && min_time=0.2
"$root/build/validation/bench_rhs" --benchmark_min_time="$min_time" \
    --benchmark_out="$out/bench_rhs.json" --benchmark_out_format=json
"$root/build/validation/performance" --out "$out" "$@" --merge "$out"/performance_shard-*-of-*.json
/usr/bin/python3 "$root/validation/make_performance.py" "$out"
