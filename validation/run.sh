#!/usr/bin/env bash
# The paper validation and the performance study: installs missing Debian
# packages, builds flexbeam (Release), then
#   1. reproduces section 4 of Yang, Hong & Yu (2003)      -> report.md, summary.json
#   2. validates flexible links (Beam::carry()) against a rigid-finite-element
#      chain and runs the flexible slider-crank           -> report.md, summary.json "links"
#      and floating frames (large deflection) against the elastica and the
#      chain at large amplitude                           -> summary.json "floating_frames"
#      and the static solve at the extremes (heavy elastica, tip load, k = 1..16)
#                                                          -> summary.json "statics"
#   3. validates 3-D beams: rotating cantilever frequencies (Wright et al. 1982),
#      hub radius and tip mass, propeller moment, spin-up droop
#                                                          -> report.md, summary.json "beam3d"
#      and the modal analysis: Wright's table from the linearization, the
#      Campbell diagram of Example 4.2 (CCM and TLM), the free hub against the
#      dense paper equations, damping ratios, the arm against RFE chains, cost
#                                                          -> report.md, summary.json "modal_analysis"
#      and non-uniform sections: stepped and tapered beams against a closed
#      form and a shooting solution, the example blade -> report.md, summary.json "nonuniform"
#   4. loads along the beam: root moment and hub reaction of Examples 4.1 and
#      4.2, mesh convergence of both methods, cost       -> report.md, summary.json "loads"
#      and loads on the beam (BeamLoad): closed forms, the follower end moment's
#      circular arc, Beck's column, a drag callback against the built-in drag
#                                                          -> report.md, summary.json "beam_loads"
#   5. measures the cost per right-hand side (Google Benchmark), the
#      speed-accuracy / stability study and sweeps (threads, a local Slurm
#      job array)                                          -> performance.md, performance.json
# all in build/validation/ (figures/, data/ beside), and prints summaries.
# Usage: ./validation/run.sh [--full] [--paper-only] [--timing-only] [--out DIR] [--no-build]
#                            [--build DIR]
#   (default)     the quick set: every step and every check at quick-set
#                 resolution (fewer meshes, variants and periods, reduced
#                 models where they reproduce the FE figures to the printed
#                 digits); under 5 minutes on 2 cores the first time, less
#                 once the references are cached in build/validation/cache
#                 (keyed by their inputs and the build)
#   --full        everything: n = 8 and 32 meshes, the n = 64 reference, all
#                 integrators, 1000-period runs (about an hour)
#   --paper-only  skips the performance study
#   --timing-only the quick set's steps whose figures are measured from times
#                 (the arm's floating frames against the chains, the modal
#                 analysis's cost, the performance study) and the check of the
#                 figures quoted from them: what validation/test_under_load.sh
#                 runs under an artificial load
#   --out DIR     writes the results to DIR (default build/validation)
#   --no-build    neither installs packages nor configures and builds: runs
#                 the programs already built (the load test in ctest)
#   --build DIR   the build directory (default build/; with --no-build, any
#                 Release build of flexbeam with its validation and tests)
# Exit status: non-zero if a program fails, a check of the physics does not
# hold (a CCM number outside its stated tolerance) or a deterministic figure
# quoted in the README or the design notes no longer matches its run. Wall
# times (machine-dependent) are printed beside the quoted ones, never failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
full=()
paper_only=0
timing_only=0
no_build=0
build="$root/build"
out=""
while [ $# -gt 0 ]; do
    case "$1" in
        --full) full=(--full) ;;
        --paper-only) paper_only=1 ;;
        --timing-only) timing_only=1 ;;
        --no-build) no_build=1 ;;
        --out) [ $# -ge 2 ] || { echo "$0: --out needs a directory" >&2; exit 2; }
               out="$2"; shift ;;
        --build) [ $# -ge 2 ] || { echo "$0: --build needs a directory" >&2; exit 2; }
                 build="$2"; shift ;;
        *) echo "usage: $0 [--full] [--paper-only] [--timing-only] [--out DIR] [--no-build]" \
                "[--build DIR]" >&2
           exit 2 ;;
    esac
    shift
done
if [ "$timing_only" -eq 1 ] && { [ "$paper_only" -eq 1 ] || [ "${#full[@]}" -gt 0 ]; }; then
    echo "$0: --timing-only is a part of the quick set (no --full, no --paper-only)" >&2
    exit 2
fi
if [ "$no_build" -eq 0 ]; then
    bash "$root/.ci/install-deps.sh"
    jobs="$(nproc 2>/dev/null || echo 2)"
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
    cmake --build "$build" -j "$jobs" --target paper_validation links_validation \
        floating_frames_validation beam3d_validation nonuniform_validation modal_validation \
        loads_validation beam_loads_validation flexible_slider_crank tapered_blade bench_rhs \
        performance sweep_demo
fi
build="$(cd "$build" && pwd)"
[ -n "$out" ] || out="$build/validation"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
# Debian's interpreter: python3-matplotlib installs for /usr/bin/python3, which may
# not be the first python3 on PATH.
py=/usr/bin/python3

# Progress: each step says what runs and about how long is left, from the
# durations of the previous run of the same set (or typical ones on 2 cores).
set_name=quick
[ "${#full[@]}" -gt 0 ] && set_name=full
timing="$out/step_seconds_$set_name.txt"
if [ "$set_name" = quick ]; then
    estimate=(40 67 50 28 135) # a first run (nothing cached yet), 2 cores
else
    estimate=(600 300 120 200 2400) # rough: the full set was not timed end to end
fi
if [ -f "$timing" ]; then
    read -r -a previous < "$timing" || true
    [ "${#previous[@]}" -eq 5 ] && estimate=("${previous[@]}")
fi
[ "$paper_only" -eq 1 ] && estimate[4]=0
took=(0 0 0 0 0)
start_all=$SECONDS
step_start=$SECONDS
current=-1
begin() { # begin INDEX TITLE
    if [ "$current" -ge 0 ]; then took[$current]=$((SECONDS - step_start)); fi
    current=$1
    step_start=$SECONDS
    local left=0 i
    for ((i = $1; i < 5; i++)); do left=$((left + estimate[i])); done
    printf '== %d/5 %s  (%d s elapsed, about %d s left)\n' $(($1 + 1)) "$2" \
        $((SECONDS - start_all)) "$left"
}

# checked PROGRAM: runs a validation program; exit 1 (a number outside its
# tolerance) marks the run as failed at the end, exit >= 2 (the program
# failed) stops it.
checked() {
    local rc=0
    "$build/validation/$1" --out "$out" "${full[@]}" || rc=$?
    if [ "$rc" -ge 2 ]; then
        echo "validation: $1 failed (exit $rc)" >&2
        exit "$rc"
    fi
    [ "$rc" -ne 0 ] && status=1
    return 0
}

status=0
if [ "$timing_only" -eq 0 ]; then
    begin 0 "paper validation (Examples 4.1 and 4.2)"
    checked paper_validation
    "$py" "$root/validation/make_figures.py" "$out"
fi

begin 1 "flexible links and floating frames (arm vs rigid-finite-element chains, elastica, slider-crank)"
mkdir -p "$out/data"
if [ "$timing_only" -eq 0 ]; then
    "$build/examples/flexible_slider_crank" --csv "$out/data/slider_crank.csv" > "$out/slider_crank.txt"
    tail -n 2 "$out/slider_crank.txt"
fi
"$build/validation/links_validation" --out "$out" "${full[@]}"
[ "$timing_only" -eq 0 ] && "$py" "$root/validation/make_links.py" "$out"
checked floating_frames_validation
"$py" "$root/validation/make_floating_frames.py" "$out"

begin 2 "3-D beams, non-uniform sections, modal analysis (rotating cantilever vs Wright et al., propeller moment, droop; stepped and tapered beams; Campbell diagrams, free hub, arm vs chain)"
if [ "$timing_only" -eq 0 ]; then
    checked beam3d_validation
    "$py" "$root/validation/make_beam3d.py" "$out"
fi
checked modal_validation
"$py" "$root/validation/make_modal.py" "$out"
if [ "$timing_only" -eq 0 ]; then
    checked nonuniform_validation
    "$py" "$root/validation/make_nonuniform.py" "$out"
    "$build/examples/tapered_blade" --csv "$out/data/tapered_blade.csv" > "$out/tapered_blade.txt"
    tail -n 3 "$out/tapered_blade.txt"

    begin 3 "loads along the beam (root moment, hub reaction, convergence, cost; applied loads: closed forms, follower arc, Beck's column, drag callback)"
    checked loads_validation
    "$py" "$root/validation/make_loads.py" "$out"
    checked beam_loads_validation
    "$py" "$root/validation/make_beam_loads.py" "$out"
fi

if [ "$paper_only" -eq 0 ]; then
    begin 4 "performance study (cost per right-hand side, speed-accuracy frontier, extremes)"
    # The ratios the README checks come from bench_rhs's Paired benchmarks
    # (their own blocks, CPU time and rounds: a load cannot move them); the
    # other benchmarks' times are this machine's.
    if [ "$set_name" = quick ]; then min_time=0.05; else min_time=0.2; fi
    "$build/validation/bench_rhs" --benchmark_min_time="$min_time" \
        --benchmark_out="$out/bench_rhs.json" --benchmark_out_format=json
    "$build/validation/performance" --out "$out" "${full[@]}"
    bash "$root/validation/slurm/measure_sweeps.sh" "$root" "$out" "$build"
    "$py" "$root/validation/make_performance.py" "$out"
fi
took[$current]=$((SECONDS - step_start))
# The figures the README and the design notes quote from this run's
# performance.json and summary.json (marked <!-- check ... -->) must still
# hold: they are quick-set figures, so only the quick set checks them.
# --timing-only checks the figures of the steps it ran.
only=()
[ "$timing_only" -eq 1 ] && only=(--only "summary.json floating_frames." --only "summary.json statics."
                                  --only "summary.json modal_analysis." --only "performance.json ")
if [ "$paper_only" -eq 0 ] && [ "$set_name" = quick ]; then
    "$py" "$root/validation/check_numbers.py" "${only[@]}" "$out" "$root/README.md" \
        "$root/source/DESIGN.md" || status=1
fi
# The estimates of the next run: only a run of every step can give them.
[ "$paper_only" -eq 0 ] && [ "$timing_only" -eq 0 ] && echo "${took[*]}" > "$timing"
echo "validation: $set_name set done in $((SECONDS - start_all)) s (steps: ${took[*]} s)"
echo "validation: report at $out/report.md, performance at $out/performance.md"
exit "$status"
