#!/usr/bin/env bash
# The snippet check can fail: a README whose code block differs by one
# character from its program's region, one with a block without a marker,
# and one whose quoted output differs from what the program prints are each
# refused; the README as it is passes.
# Usage: check_snippets_selftest.sh check_snippets.py ROOT
set -euo pipefail
check="$1"; root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$check" "$root/README.md" "$root" > /dev/null
# 1. A drifted block: the first "numElements = 8" in a cpp block becomes 9.
/usr/bin/python3 - "$root/README.md" "$work/drift.md" <<'PY'
import sys
s = open(sys.argv[1]).read()
i = s.index("```cpp")
j = s.index("```", i + 6)
block = s[i:j]
assert "numElements" in block or "length" in block, "no line to change in the first block"
key = "numElements" if "numElements" in block else "length"
k = s.index(key, i)
s = s[:k] + key + "_drifted" + s[k + len(key):]
open(sys.argv[2], "w").write(s)
PY
if /usr/bin/python3 "$check" "$work/drift.md" "$root" 2> "$work/err1"; then
    echo "check_snippets accepted a drifted block" >&2; exit 1
fi
grep -q "differs from" "$work/err1"
# 2. A block without a marker.
printf '\n```cpp\nint x = 1;\n```\n' | cat "$root/README.md" - > "$work/nomarker.md"
if /usr/bin/python3 "$check" "$work/nomarker.md" "$root" 2> "$work/err2"; then
    echo "check_snippets accepted a block without a marker" >&2; exit 1
fi
grep -q "without a" "$work/err2"
# 3. A quoted output that the program does not print.
printf '<!-- output selftest -->\n```\nhello\n```\n' > "$work/out.md"
if /usr/bin/python3 "$check" "$work/out.md" --output selftest /bin/echo hullo 2> "$work/err3"; then
    echo "check_snippets accepted a wrong output" >&2; exit 1
fi
grep -q "prints something else" "$work/err3"
/usr/bin/python3 "$check" "$work/out.md" --output selftest /bin/echo hello > /dev/null
echo "check_snippets self-test: drifted block, missing marker and wrong output refused"
