#!/bin/bash
# The README guard (tests/docs/check_readme.py) can fail: the README as it
# is passes; a copy without its "Large deflection" section fails, naming the
# header that refers to the section and the option only that section
# documented; a copy without the physics-core section fails, naming the
# public types only it names.
# Usage: check_readme_selftest.sh CHECKER ROOT
set -u
checker="$1"
root="$2"
py=/usr/bin/python3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
args=("$root/source" "$root/examples" "$root/validation" "$root/tests")
if ! "$py" "$checker" "$root/README.md" "${args[@]}" > "$dir/real.log"; then
    echo "FAIL: the README itself does not pass its guard"; cat "$dir/real.log"; fail=1
fi
# without_section TITLE OUT: the README without the section TITLE (its
# heading down to the next heading of the same or a higher level).
without_section() {
    "$py" - "$root/README.md" "$1" "$2" << 'PY'
import re, sys
src, title, out = sys.argv[1:]
lines = open(src, encoding="utf-8").read().split("\n")
kept, skip_level, fence = [], 0, False
for line in lines:
    if line.startswith("```"):
        fence = not fence
    m = None if fence else re.match(r"(#+) (.*)", line)
    if m and skip_level and len(m.group(1)) <= skip_level:
        skip_level = 0
    if m and m.group(2).startswith(title):
        skip_level = len(m.group(1))
    if not skip_level:
        kept.append(line)
open(out, "w", encoding="utf-8").write("\n".join(kept))
PY
}
without_section "Large deflection" "$dir/no_large_deflection.md"
if "$py" "$checker" "$dir/no_large_deflection.md" "${args[@]}" > "$dir/a.log"; then
    echo "FAIL: a README without 'Large deflection' passed"; fail=1
fi
for pattern in "BeamOptions.h: refers to README section \"Large deflection\", which does not exist"; do
    grep -qF "$pattern" "$dir/a.log" || { echo "FAIL: missing '$pattern'"; cat "$dir/a.log"; fail=1; }
done
without_section "The physics core without Simbody" "$dir/no_core.md"
if "$py" "$checker" "$dir/no_core.md" "${args[@]}" > "$dir/b.log"; then
    echo "FAIL: a README without the physics-core section passed"; fail=1
fi
for pattern in "public type FrameMotion is not named" "public type BandCholesky is not named"; do
    grep -qF "$pattern" "$dir/b.log" || { echo "FAIL: missing '$pattern'"; cat "$dir/b.log"; fail=1; }
done
# An option field nobody documents.
sed 's/floatingFrames/floating_frames/g' "$root/README.md" > "$dir/no_field.md"
if "$py" "$checker" "$dir/no_field.md" "${args[@]}" > "$dir/c.log"; then
    echo "FAIL: a README that does not name BeamOptions::floatingFrames passed"; fail=1
fi
grep -qF "BeamOptions::floatingFrames is not named" "$dir/c.log" ||
    { echo "FAIL: missing the field"; cat "$dir/c.log"; fail=1; }
[ "$fail" -eq 0 ] && echo "README guard self-test passed"
exit "$fail"
