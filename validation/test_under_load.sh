#!/usr/bin/env bash
# The validation's checked figures do not depend on what else the machine
# runs: ./validation/run.sh under an artificial load must still exit 0.
#
# Starts one load generator per core: each alternates busy phases (a shell
# busy loop, 0.3-3 s) and idle ones (0.1-1.5 s) of random lengths, so that the
# load comes and goes during the run as another user's builds do (a load that
# never changes would slow every measurement alike and hide a figure taken
# from one wall time against another taken later). The generators stop by
# themselves after --load-seconds (default 3600) and are killed, by their
# process ids, when this script exits. Then runs ./validation/run.sh into a
# fresh directory (removed at the end unless --keep) with the options given
# after the script's own, and exits with its status: 0 when every figure the
# README and the design notes check still holds.
#
# Usage: validation/test_under_load.sh [--keep] [--load-seconds S] [run.sh options]
#   validation/test_under_load.sh                 the whole quick set under
#       the load, nothing cached (slower than the quick set by the load's share
#       of the cores)
#   validation/test_under_load.sh --timing-only --no-build
#       the steps whose figures are measured from times (the arm's floating
#       frames, the modal analysis's cost, the performance study) and the
#       check of their figures, with the programs built in build/ (or
#       --build DIR; ctest's Validation.CheckedFiguresHoldUnderLoad); the
#       references of the performance study are taken from the build's
#       validation/cache when it holds them (deterministic results keyed by
#       their inputs and the build). 2026-12-22, the 2-core machine of the
#       README also building for two others (load average 7-8 before the
#       generators): 880 s, exit 0.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep=0
load_seconds=3600
while [ $# -gt 0 ]; do
    case "$1" in
        --keep) keep=1; shift ;;
        --load-seconds) load_seconds="$2"; shift 2 ;;
        *) break ;;
    esac
done
out="$(mktemp -d /tmp/flexbeam_under_load.XXXXXX)"
timing_only=0
build="$root/build"
prev=""
for a in "$@"; do
    [ "$a" = --timing-only ] && timing_only=1
    [ "$prev" = --build ] && build="$a"
    prev="$a"
done
if [ "$timing_only" -eq 1 ] && [ -d "$build/validation/cache" ]; then
    mkdir -p "$out/cache"
    cp -p "$build/validation/cache/"* "$out/cache/" 2> /dev/null || true
fi

pids=()
cleanup() {
    local p
    for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
    for p in "${pids[@]}"; do wait "$p" 2> /dev/null; done
    if [ "$keep" -eq 0 ]; then rm -rf "$out"; else echo "test_under_load: outputs kept in $out"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# One core's load until the epoch second $1: busy and idle phases of random
# lengths. EPOCHREALTIME (bash 5) reads the clock without starting a process.
generate_load() {
    local end_s=$1 now busy_until
    RANDOM=$2
    while :; do
        now=${EPOCHREALTIME/./}
        [ "$((now / 1000000))" -ge "$end_s" ] && return
        busy_until=$((now + 300000 + (RANDOM % 2700) * 1000))
        while [ "${EPOCHREALTIME/./}" -lt "$busy_until" ]; do :; done
        sleep "$((1 + RANDOM % 15))e-1"
    done
}
cores="$(nproc 2> /dev/null || echo 2)"
end_s=$(($(date +%s) + load_seconds))
for ((c = 0; c < cores; c++)); do
    generate_load "$end_s" "$((c * 7919 + 17))" &
    pids+=($!)
done
echo "test_under_load: $cores load generators (pids ${pids[*]}, busy 0.3-3 s / idle 0.1-1.5 s," \
     "at most $load_seconds s); ./validation/run.sh --out $out $*"
start=$SECONDS
rc=0
"$root/validation/run.sh" --out "$out" "$@" || rc=$?
load=$(cut -d' ' -f1-3 /proc/loadavg 2> /dev/null)
if [ "$rc" -eq 0 ]; then
    echo "test_under_load: passed: run.sh exited 0 under the load in $((SECONDS - start)) s (load average $load)"
else
    echo "test_under_load: FAILED: run.sh exited $rc under the load after $((SECONDS - start)) s (load average $load)"
fi
exit "$rc"
