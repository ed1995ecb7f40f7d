#!/usr/bin/env bash
# The paper validation and the performance study: installs missing Debian
# packages, builds flexbeam (Release), then
#   1. reproduces section 4 of Yang, Hong & Yu (2003)      -> report.md, summary.json
#   2. validates flexible links (Beam::carry()) against a rigid-finite-element
#      chain and runs the flexible slider-crank           -> report.md, summary.json "links"
#   3. validates 3-D beams: rotating cantilever frequencies (Wright et al. 1982),
#      hub radius and tip mass, propeller moment, spin-up droop
#                                                          -> report.md, summary.json "beam3d"
#   4. loads along the beam: root moment and hub reaction of Examples 4.1 and
#      4.2, mesh convergence of both methods, cost       -> report.md, summary.json "loads"
#   5. measures the cost per right-hand side (Google Benchmark) and the
#      speed-accuracy / stability study                    -> performance.md, performance.json
# all in build/validation/ (figures/, data/ beside), and prints summaries.
# Usage: ./validation/run.sh [--full] [--paper-only]
#   --full        adds the n = 32 mesh, the n = 64 reference and 1000-period runs (slow)
#   --paper-only  skips the performance study
# Exit status: non-zero if a CCM number is outside its stated tolerance or a
# program fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
full=()
paper_only=0
for arg in "$@"; do
    case "$arg" in
        --full) full=(--full) ;;
        --paper-only) paper_only=1 ;;
        *) echo "usage: $0 [--full] [--paper-only]" >&2; exit 2 ;;
    esac
done
bash "$root/.ci/install-deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$jobs" --target paper_validation links_validation \
    beam3d_validation loads_validation flexible_slider_crank bench_rhs performance
out="$root/build/validation"
mkdir -p "$out"
# Debian's interpreter: python3-matplotlib installs for /usr/bin/python3, which may
# not be the first python3 on PATH.
py=/usr/bin/python3

echo "== 1/5 paper validation"
status=0
"$root/build/validation/paper_validation" --out "$out" "${full[@]}" || status=$?
if [ "$status" -ge 2 ]; then
    echo "validation: paper_validation failed (exit $status)" >&2
    exit "$status"
fi
"$py" "$root/validation/make_figures.py" "$out"

echo "== 2/5 flexible links"
mkdir -p "$out/data"
"$root/build/examples/flexible_slider_crank" --csv "$out/data/slider_crank.csv" > "$out/slider_crank.txt"
tail -n 2 "$out/slider_crank.txt"
"$root/build/validation/links_validation" --out "$out" "${full[@]}"
"$py" "$root/validation/make_links.py" "$out"

echo "== 3/5 3-D beams"
b3=0
"$root/build/validation/beam3d_validation" --out "$out" "${full[@]}" || b3=$?
if [ "$b3" -ge 2 ]; then
    echo "validation: beam3d_validation failed (exit $b3)" >&2
    exit "$b3"
fi
[ "$b3" -ne 0 ] && status=1
"$py" "$root/validation/make_beam3d.py" "$out"

echo "== 4/5 loads along the beam"
ld=0
"$root/build/validation/loads_validation" --out "$out" "${full[@]}" || ld=$?
if [ "$ld" -ge 2 ]; then
    echo "validation: loads_validation failed (exit $ld)" >&2
    exit "$ld"
fi
[ "$ld" -ne 0 ] && status=1
"$py" "$root/validation/make_loads.py" "$out"

if [ "$paper_only" -eq 0 ]; then
    echo "== 5/5 performance study"
    "$root/build/validation/bench_rhs" --benchmark_min_time=0.1 \
        --benchmark_out="$out/bench_rhs.json" --benchmark_out_format=json
    "$root/build/validation/performance" --out "$out" "${full[@]}"
    "$py" "$root/validation/make_performance.py" "$out"
fi
echo "validation: report at $out/report.md, performance at $out/performance.md"
exit "$status"
