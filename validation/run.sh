#!/usr/bin/env bash
# The paper validation: installs missing Debian packages, builds flexbeam
# (Release), reproduces section 4 of Yang, Hong & Yu (2003), writes
# build/validation/{report.md,summary.json,runinfo.json,figures/,data/} and
# prints a summary. Usage: ./validation/run.sh [--full]
#   --full   adds the n = 32 mesh to the convergence study (slower).
# Exit status: non-zero if a CCM number is outside its stated tolerance.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/.ci/install-deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$jobs" --target paper_validation
out="$root/build/validation"
status=0
"$root/build/validation/paper_validation" --out "$out" "$@" || status=$?
if [ "$status" -ge 2 ]; then
    echo "validation: paper_validation failed (exit $status)" >&2
    exit "$status"
fi
# Debian's interpreter: python3-matplotlib installs for /usr/bin/python3, which may
# not be the first python3 on PATH.
/usr/bin/python3 "$root/validation/make_figures.py" "$out"
echo "validation: report at $out/report.md"
exit "$status"
