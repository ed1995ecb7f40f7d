#!/usr/bin/env python3
"""The README's code is tested code: every C++ and CMake block in the README
is a copy of a region of a program that ctest compiles and runs.

A block is tied to its program by a marker on the line before it (blank
lines between are allowed):

    <!-- snippet tests/snippets/modal_analysis.cpp -->        the whole file
    <!-- snippet tests/snippets/links.cpp#carry -->           a region

A region of a file lies between the lines ``// [readme NAME]`` and
``// [/readme]`` (``# [readme NAME]`` in CMake files); the marker lines are
not part of it. The block must equal the region line for line, after the
common indentation of both is removed. What a program prints can be quoted
too:

    <!-- output first_program -->
    ```
    ...lines the program prints...
    ```

``check_snippets.py README --output NAME PROGRAM [ARGS...]`` runs PROGRAM
and compares its standard output with that block, line for line.

Checks, naming every problem with the README's line number:
1. every ```cpp and ```cmake block has a snippet marker;
2. the file exists, and the region if one is named;
3. the block equals the file or the region;
4. with --output: the program's output equals the quoted block.

Usage:
  check_snippets.py README ROOT                 checks 1-3 (ROOT: the checkout)
  check_snippets.py README --output NAME PROG [ARGS...]
Exit 0: all hold; 1: problems (listed).
"""
import os
import re
import subprocess
import sys

MARKER = re.compile(r"^\s*<!--\s*snippet\s+(\S+?)(?:#(\S+))?\s*-->\s*$")
OUTPUT = re.compile(r"^\s*<!--\s*output\s+(\S+)\s*-->\s*$")
FENCE = re.compile(r"^(\s*)```(\w*)\s*$")
CHECKED = ("cpp", "cmake")


def blocks(lines):
    """(start line number, language, indent, body lines, marker, output name)
    for every fenced block."""
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, lang, start = m.group(1), m.group(2), i
        j = i + 1
        while j < len(lines) and not re.match(r"^\s*```\s*$", lines[j]):
            j += 1
        body = lines[i + 1:j]
        # The marker: the nearest non-blank line before the fence.
        k = i - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        prev = lines[k] if k >= 0 else ""
        snip, outp = MARKER.match(prev), OUTPUT.match(prev)
        out.append((start + 1, lang, indent, body,
                    (snip.group(1), snip.group(2)) if snip else None,
                    outp.group(1) if outp else None))
        i = j + 1
    return out


def dedent(lines):
    """Lines without their common leading whitespace and without trailing
    whitespace; leading and trailing blank lines dropped."""
    lines = [l.rstrip() for l in lines]
    while lines and not lines[0]:
        lines.pop(0)
    while lines and not lines[-1]:
        lines.pop()
    widths = [len(l) - len(l.lstrip()) for l in lines if l.strip()]
    cut = min(widths) if widths else 0
    return [l[cut:] for l in lines]


def region(path, name):
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    if name is None:
        return lines
    begin = re.compile(r"^\s*(//|#)\s*\[readme\s+" + re.escape(name) + r"\]\s*$")
    end = re.compile(r"^\s*(//|#)\s*\[/readme\]\s*$")
    for i, l in enumerate(lines):
        if begin.match(l):
            for j in range(i + 1, len(lines)):
                if end.match(lines[j]):
                    return lines[i + 1:j]
            raise ValueError(f"region '{name}' in {path} has no '[/readme]' line")
    raise ValueError(f"{path} has no region '[readme {name}]'")


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return i, x, y
    i = min(len(a), len(b))
    return i, a[i] if i < len(a) else "<end>", b[i] if i < len(b) else "<end>"


def check_blocks(readme, root):
    with open(readme, encoding="utf-8") as f:
        lines = f.read().splitlines()
    problems, checked = [], 0
    for start, lang, _, body, snip, _ in blocks(lines):
        if lang not in CHECKED:
            continue
        if snip is None:
            problems.append(f"{readme}:{start}: a ```{lang} block without a "
                            "'<!-- snippet FILE[#REGION] -->' line before it")
            continue
        path, name = snip
        full = os.path.join(root, path)
        if not os.path.isfile(full):
            problems.append(f"{readme}:{start}: snippet file {path} does not exist")
            continue
        try:
            want = dedent(region(full, name))
        except ValueError as e:
            problems.append(f"{readme}:{start}: {e}")
            continue
        got = dedent(body)
        checked += 1
        if got != want:
            i, x, y = first_difference(got, want)
            where = path + (f"#{name}" if name else "")
            problems.append(f"{readme}:{start + 1 + i}: the block differs from {where} at its "
                            f"line {i + 1}:\n    README: {x}\n    file:   {y}")
    return checked, problems


def check_output(readme, name, command):
    with open(readme, encoding="utf-8") as f:
        lines = f.read().splitlines()
    quoted = [b for b in blocks(lines) if b[5] == name]
    if len(quoted) != 1:
        return [f"{readme}: {len(quoted)} blocks marked '<!-- output {name} -->' (expected 1)"]
    start, _, _, body, _, _ = quoted[0]
    run = subprocess.run(command, capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        return [f"{' '.join(command)} exited with {run.returncode}:\n{run.stdout}{run.stderr}"]
    got, want = dedent(run.stdout.splitlines()), dedent(body)
    if got != want:
        i, x, y = first_difference(want, got)
        return [f"{readme}:{start + 1 + i}: the program prints something else at its line "
                f"{i + 1}:\n    README:  {x}\n    printed: {y}"]
    print(f"check_snippets: output '{name}' ({len(want)} lines) as the README quotes it")
    return []


def main(argv):
    if len(argv) >= 4 and argv[2] == "--output":
        problems = check_output(argv[1], argv[3], argv[4:])
    elif len(argv) == 3:
        checked, problems = check_blocks(argv[1], argv[2])
        if not problems:
            print(f"check_snippets: {checked} README code blocks equal their tested programs")
    else:
        print(__doc__, file=sys.stderr)
        return 2
    for p in problems:
        print("check_snippets: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
