#!/usr/bin/env bash
# The sweep measurement of performance.json "sweeps": a 32-case sweep of
# the demonstration cases (tests/SweepDemo.h) on 1 and 2 threads, side by
# side, and the same sweep as a job array of 2 shards plus a merge job on a
# single-node Slurm cluster started here (skipped, with the reason, where
# Slurm cannot start). Writes OUT/sweep_threads1.json, sweep_threads2.json,
# sweep_slurm.json. Usage: measure_sweeps.sh ROOT OUT [BUILD] (BUILD: the
# build directory, default ROOT/build)
set -u
root=$1
out=$2
demo="${3:-$root/build}/tests/sweep_demo"
[ -x "$demo" ] || { echo "measure_sweeps: $demo is missing (built with the tests)"; exit 0; }
cases=32
# Alternate the two thread counts; keep the faster of two runs of each.
for rep in 1 2; do
    for t in 1 2; do
        "$demo" run "$out/sweep_threads${t}_rep$rep.json" --cases $cases --threads $t --quiet \
            > /dev/null
    done
done
/usr/bin/python3 - "$out" << 'PY'
import json, shutil, sys
out = sys.argv[1]
for t in (1, 2):
    runs = [json.load(open(f"{out}/sweep_threads{t}_rep{r}.json")) for r in (1, 2)]
    best = min((1, 2), key=lambda r: runs[r - 1]["wall_s"])
    shutil.copy(f"{out}/sweep_threads{t}_rep{best}.json", f"{out}/sweep_threads{t}.json")
PY
work=$(mktemp -d /tmp/flexbeam_sweeps.XXXXXX)
chmod 755 "$work"
cleanup() { bash "$root/tests/slurm/local_cluster.sh" stop "$work/cluster" > /dev/null 2>&1; rm -rf "$work"; }
trap cleanup EXIT
started=$(bash "$root/tests/slurm/local_cluster.sh" start "$work/cluster")
if [ $? -ne 0 ]; then
    reason=${started#SKIPPED: }
    printf '{"skipped": "%s"}\n' "$reason" > "$out/sweep_slurm.json"
    echo "measure_sweeps: Slurm part skipped: $reason"
    exit 0
fi
eval "$started"
t0=$(date +%s.%N)
bash "$root/tests/slurm/submit_demo_sweep.sh" "$demo" "$work" "$cases" 2
t1=$(date +%s.%N)
same=false
"$demo" compare "$out/sweep_threads1.json" "$work/merged.json" > /dev/null && same=true
/usr/bin/python3 - "$work" "$out" "$t0" "$t1" "$same" << 'PY'
import json, sys
work, out, t0, t1, same = sys.argv[1:]
shards = [json.load(open(f"{work}/shard-{i}.json")) for i in (0, 1)]
json.dump({"tasks": 2, "wall_s": float(t1) - float(t0),
           "shard_wall_s": [s["wall_s"] for s in shards],
           "merged_equals_threads": same == "true"}, open(f"{out}/sweep_slurm.json", "w"), indent=2)
PY
echo "measure_sweeps: job array of 2 shards + merge: $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}') s"
