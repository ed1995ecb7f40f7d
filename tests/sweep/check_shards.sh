#!/usr/bin/env bash
# Shards of the demonstration sweep as separate processes, merged, equal the
# unsharded run bit for bit (N = 1, 3, 7 shards of 11 cases: 11 does not
# divide evenly), and the merge refuses an incomplete set.
# Usage: check_shards.sh SWEEP_DEMO
set -eu
demo=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$demo" run "$work/all.json" --threads 2 --quiet
for N in 1 3 7; do
    pids=()
    for ((i = 0; i < N; i++)); do
        "$demo" run "$work/n$N-$i.json" --shard "$i/$N" --quiet > "$work/n$N-$i.log" 2>&1 &
        pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p"; done
    "$demo" merge "$work/n$N.json" "$work"/n$N-*.json
    "$demo" compare "$work/all.json" "$work/n$N.json"
done
# A missing shard is refused, with its message.
if "$demo" merge "$work/bad.json" "$work/n3-0.json" "$work/n3-2.json" 2> "$work/err.txt"; then
    echo "the merge accepted an incomplete set of shards"
    exit 1
fi
grep -q "shard 1/3 is missing" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
echo "shards in separate processes: merged = unsharded for N = 1, 3, 7"
