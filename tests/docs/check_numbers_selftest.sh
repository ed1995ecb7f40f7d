#!/bin/bash
# The check of quoted figures (validation/check_numbers.py) can fail: a
# figure within its tolerance passes, a drifted one, a missing key and a
# missing file are each reported and make it exit 1. A wall time ('machine'
# marker) that differs from the quoted one, by 2x or by 0.5x, passes and is
# printed beside the quoted figure; a wall time checked with a tolerance is
# refused (a frequency in rad/s, key ending in rad_s, is not a wall time).
set -u
checker="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/performance.json" <<'JSON'
{"histories": {"recorder_over_stepto": 0.041, "ex42_best_1pct_s": 0.0123},
 "rhs": {"n": [4, 8, 16], "fastest_rad_s": 6.175e4},
 "frontier": [{"variant": "n4", "case": "a", "wall_s": 3.5, "steps": 1200},
              {"variant": "n4", "case": "b", "wall_s": 1.25, "steps": 800}]}
JSON
cat > "$dir/good.md" <<'MD'
ratio **0.04**<!-- check performance.json histories.recorder_over_stepto 25% -->,
n = 16<!-- check performance.json rhs.n.2 0% -->, case b in 800 steps<!-- check performance.json frontier[variant=n4,case=b].steps 1% -->,
fastest 6.18e4 rad/s<!-- check performance.json rhs.fastest_rad_s 2% -->.
MD
# The same figures with wall times quoted from a machine twice as slow and
# one twice as fast as this "run".
cat > "$dir/times.md" <<'MD'
ratio **0.04**<!-- check performance.json histories.recorder_over_stepto 25% -->,
in 24.6 ms<!-- check performance.json histories.ex42_best_1pct_s*1000 machine -->,
case a in 1.75 s<!-- check performance.json frontier[variant=n4,case=a].wall_s machine -->.
MD
cat > "$dir/bad.md" <<'MD'
ratio **0.06**<!-- check performance.json histories.recorder_over_stepto 25% -->
gone 3<!-- check performance.json histories.nothing 1% -->
other 3<!-- check summary.json x 1% -->
case b in 900 steps<!-- check performance.json frontier[variant=n4,case=b].steps 1% -->
case b in 1.25 s<!-- check performance.json frontier[variant=n4,case=b].wall_s 60% -->
MD
fail=0
if ! /usr/bin/python3 "$checker" "$dir" "$dir/good.md" > "$dir/good.log"; then
    echo "FAIL: figures within their tolerance were rejected"; cat "$dir/good.log"; fail=1
fi
grep -q "4 quoted figures checked, 0 machine-dependent figures reported, 0 problems" "$dir/good.log" ||
    { echo "FAIL: good.log"; cat "$dir/good.log"; fail=1; }
if ! /usr/bin/python3 "$checker" "$dir" "$dir/times.md" > "$dir/times.log"; then
    echo "FAIL: wall times that differ from the quoted ones made the check fail"
    cat "$dir/times.log"; fail=1
fi
for pattern in "1 quoted figures checked, 2 machine-dependent figures reported, 0 problems" \
               "times.md:2: quoted 24.6, this machine 12.3 (0.50x the quoted figure)" \
               "times.md:3: quoted 1.75, this machine 3.5 (2.00x the quoted figure)"; do
    grep -qF "$pattern" "$dir/times.log" || { echo "FAIL: missing '$pattern'"; cat "$dir/times.log"; fail=1; }
done
if /usr/bin/python3 "$checker" "$dir" "$dir/bad.md" > "$dir/bad.log"; then
    echo "FAIL: drifted figures passed"; fail=1
fi
for pattern in "bad.md:1: quotes 0.06 for performance.json histories.recorder_over_stepto, generated 0.041" \
               "bad.md:2: performance.json has no number at histories.nothing" \
               "bad.md:3: cannot read summary.json" \
               "bad.md:4: quotes 900 for performance.json frontier[variant=n4,case=b].steps, generated 800" \
               "bad.md:5: performance.json frontier[variant=n4,case=b].wall_s is a wall time: mark it 'machine'"; do
    grep -qF "$pattern" "$dir/bad.log" || { echo "FAIL: missing '$pattern'"; cat "$dir/bad.log"; fail=1; }
done
# --only checks the markers of a part of the run: the drifted figure under
# the prefix fails, the ones outside it (a missing file among them) are skipped.
if /usr/bin/python3 "$checker" --only "performance.json histories." "$dir" "$dir/bad.md" \
        > "$dir/only.log"; then
    echo "FAIL: --only passed a drifted figure under its prefix"; cat "$dir/only.log"; fail=1
fi
grep -qF "1 quoted figures checked, 0 machine-dependent figures reported, 2 problems (3 markers outside --only skipped)" \
    "$dir/only.log" || { echo "FAIL: only.log"; cat "$dir/only.log"; fail=1; }
if ! /usr/bin/python3 "$checker" --only "performance.json frontier" --only "performance.json rhs." \
        "$dir" "$dir/good.md" > "$dir/only_good.log"; then
    echo "FAIL: --only rejected figures within their tolerance"; cat "$dir/only_good.log"; fail=1
fi
grep -qF "3 quoted figures checked, 0 machine-dependent figures reported, 0 problems (1 markers outside --only skipped)" \
    "$dir/only_good.log" || { echo "FAIL: only_good.log"; cat "$dir/only_good.log"; fail=1; }
[ "$fail" -eq 0 ] && echo "check_numbers self-test passed"
exit "$fail"
