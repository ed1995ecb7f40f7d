#!/bin/bash
# One shard of the performance study: a task of the job array that
# submit_performance.sh submits. The shard (i of N) comes from Slurm's
# environment (SLURM_ARRAY_TASK_ID, _MIN, _MAX); the runs of this shard go to
# OUT/performance_shard-i-of-N.json. Arguments: ROOT OUT [--full]
#SBATCH --job-name=flexbeam-perf
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
root=$1
out=$2
shift 2
exec "$root/build/validation/performance" --out "$out" --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
