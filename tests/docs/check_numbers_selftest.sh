#!/bin/bash
# The check of quoted figures (validation/check_numbers.py) can fail: a
# figure within its tolerance passes, a drifted one, a missing key and a
# missing file are each reported and make it exit 1.
set -u
checker="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/performance.json" <<'JSON'
{"histories": {"recorder_over_stepto": 0.041, "ex42_best_1pct_s": 0.0123},
 "rhs": {"n": [4, 8, 16]},
 "frontier": [{"variant": "n4", "case": "a", "wall_s": 3.5}, {"variant": "n4", "case": "b", "wall_s": 1.25}]}
JSON
cat > "$dir/good.md" <<'MD'
ratio **0.04**<!-- check performance.json histories.recorder_over_stepto 25% -->,
in 12 ms<!-- check performance.json histories.ex42_best_1pct_s*1000 abs 1 -->, n = 16<!-- check performance.json rhs.n.2 0% -->,
case b in 1.25 s<!-- check performance.json frontier[variant=n4,case=b].wall_s 1% -->.
MD
cat > "$dir/bad.md" <<'MD'
ratio **0.06**<!-- check performance.json histories.recorder_over_stepto 25% -->
gone 3<!-- check performance.json histories.nothing 1% -->
other 3<!-- check summary.json x 1% -->
MD
fail=0
if ! /usr/bin/python3 "$checker" "$dir" "$dir/good.md" > "$dir/good.log"; then
    echo "FAIL: figures within their tolerance were rejected"; cat "$dir/good.log"; fail=1
fi
grep -q "4 quoted figures checked, 0 problems" "$dir/good.log" || { echo "FAIL: good.log"; cat "$dir/good.log"; fail=1; }
if /usr/bin/python3 "$checker" "$dir" "$dir/bad.md" > "$dir/bad.log"; then
    echo "FAIL: drifted figures passed"; fail=1
fi
for pattern in "bad.md:1: quotes 0.06 for performance.json histories.recorder_over_stepto, generated 0.041" \
               "bad.md:2: performance.json has no number at histories.nothing" \
               "bad.md:3: cannot read summary.json"; do
    grep -qF "$pattern" "$dir/bad.log" || { echo "FAIL: missing '$pattern'"; cat "$dir/bad.log"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "check_numbers self-test passed"
exit "$fail"
