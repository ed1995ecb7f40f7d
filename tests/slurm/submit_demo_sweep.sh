#!/usr/bin/env bash
# Submits the demonstration sweep (sweep_demo) as a job array of TASKS
# shards and a merge job that depends on it (--dependency=afterok), and
# waits for the merge (sbatch --wait). SLURM_CONF must name the cluster.
# The shards write WORK/shard-i.json, the merge WORK/merged.json.
# Usage: submit_demo_sweep.sh SWEEP_DEMO WORK CASES TASKS
set -euo pipefail
demo=$1
work=$2
cases=$3
tasks=$4
cat > "$work/shard.sbatch" << JOB
#!/bin/bash
#SBATCH --job-name=flexbeam-sweep
#SBATCH --output=$work/shard-%a.out
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
exec "$demo" run "$work/shard-\$SLURM_ARRAY_TASK_ID.json" --cases $cases --quiet
JOB
cat > "$work/merge.sbatch" << JOB
#!/bin/bash
#SBATCH --job-name=flexbeam-merge
#SBATCH --output=$work/merge.out
exec "$demo" merge "$work/merged.json" $work/shard-[0-9]*.json
JOB
array=$(sbatch --parsable --array=0-$((tasks - 1)) "$work/shard.sbatch")
# A bound on the wait, so that a job that never starts ends the run (and the
# caller stops the daemons) instead of hanging.
if ! timeout 240 sbatch --wait --dependency=afterok:"$array" "$work/merge.sbatch" > /dev/null; then
    echo "the job array or its merge did not finish (or failed) within 240 s:"
    squeue 2> /dev/null || true
    cat "$work"/shard-*.out "$work/merge.out" 2> /dev/null || true
    exit 1
fi
