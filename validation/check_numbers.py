#!/usr/bin/env python3
"""Checks the figures the README and the design notes quote from generated
results against those results.

A quoted figure carries a marker right after it:

    ... ratio **0.04**<!-- check performance.json histories.recorder_over_stepto 25% --> ...
    ... in 21 ms<!-- check performance.json frontier[variant=n4,case=a].wall_s*1000 machine --> ...

The marker names the file in OUT (performance.json, summary.json, ...), the
path of the value in it (dots; list indices as numbers; ``list[field=value]``
for the first element of a list with that field; ``{key.with.dots}``), an
optional factor (``*1000`` for ms from s) and what kind of figure it is:

- a tolerance, relative (``25%``) or absolute (``abs 0.002``): a figure the
  run must reproduce -- an error, an order, a step count, a converged value
  (round-off tolerance), or a ratio of costs measured so that a load on the
  machine cannot move it (bench_rhs's Paired benchmarks: alternating blocks,
  CPU time, the median of the per-round ratios; or the smallest CPU times of
  alternating runs), whose tolerance is that measurement's spread, not the
  machine's. Nothing checked may be chosen by a wall time (a run quoted
  because it was the fastest). A figure outside its tolerance is a problem.
- ``machine``: a property of the machine that measured it -- an absolute
  wall time, or a speed-up over threads, which depends on the cores and on
  what else the machine runs. It is printed beside this run's value, with
  their ratio, and is never a problem: a faster, slower or busier machine is
  information, not a failure.

A marker on a wall time (a key whose last part contains ``wall`` or ends in
``_s``, ``_ms``, ``_us``) must be a ``machine`` marker: a tolerance there
would make the check depend on the machine, and is reported as a problem.

The figure is the last number before the marker (ignoring ``*``, ``~``,
``≈``, ``×``, ``%``). Exits 1 listing every figure that drifted, every marker
whose value is missing and every wall time checked with a tolerance, and 0
otherwise. Usage: check_numbers.py [--only PREFIX]... OUT FILE...

``--only PREFIX`` (repeatable) checks only the markers whose "FILE KEY" (the
file in OUT, a space, the key) starts with one of the prefixes, e.g.
``--only "performance.json "`` or ``--only "summary.json floating_frames."``:
the figures of a part of the run (``run.sh --timing-only``); the others are
counted as skipped.
"""
import json
import os
import re
import sys

MARK = re.compile(r"<!--\s*check\s+(\S+)\s+(\S+?)(\*[0-9.eE+-]+)?\s+"
                  r"(?:(machine)|(abs\s+)?([0-9.eE+-]+)(%?))\s*-->")
NUMBER = re.compile(r"[-−]?\d+(?:[.,]\d+)*(?:\s?[eE][-−+]?\d+)?(?:\s?[×x]\s?10\^?[-−]?\d+)?")
WALL_KEY = re.compile(r"wall|(?<!rad)_s$|_ms$|_us$")  # rad_s: a frequency, not a time


def parse_number(text):
    t = text.replace("−", "-").replace(",", "")
    m = re.match(r"(-?[\d.]+)\s?[×x]\s?10\^?(-?\d+)", t)
    if m:
        return float(m.group(1)) * 10 ** int(m.group(2))
    return float(t.replace(" ", ""))


def lookup(data, path):
    """Path parts are keys, list indices, or key[field=value,...]: the first
    element of the list at key whose fields have those values."""
    v = data
    for part in re.findall(r"\{[^}]*\}|[^.\[{]+(?:\[[^\]]*\])?", path):
        m = re.fullmatch(r"([^\[]+)\[([^\]]*)\]", part)
        if part.startswith("{"):  # a key with dots in it
            v = v[part[1:-1]]
        elif m:
            want = dict(kv.split("=", 1) for kv in m.group(2).split(","))
            v = next(x for x in v[m.group(1)]
                     if all(str(x.get(k)) == w for k, w in want.items()))
        elif isinstance(v, list):
            v = v[int(part)]
        else:
            v = v[part]
    return v


def last_part(key):
    parts = re.findall(r"\{[^}]*\}|[^.\[{]+(?:\[[^\]]*\])?", key)
    return re.sub(r"\[.*\]$", "", parts[-1]) if parts else key


def main():
    args, only = sys.argv[1:], []
    while len(args) >= 2 and args[0] == "--only":
        only.append(args[1])
        args = args[2:]
    if len(args) < 2:
        print(__doc__)
        return 2
    out, files = args[0], args[1:]
    cache, bad, machine, checked, skipped = {}, [], [], 0, 0
    for path in files:
        text = open(path, encoding="utf-8").read()
        for m in MARK.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            where = f"{os.path.basename(path)}:{line}"
            source, key, factor, is_machine, absolute, tol, pct = m.groups()
            if only and not any(f"{source} {key}".startswith(p) for p in only):
                skipped += 1
                continue
            if not is_machine and WALL_KEY.search(last_part(key)):
                bad.append(f"{where}: {source} {key} is a wall time: mark it 'machine', not "
                           f"with a tolerance (a wall time depends on the machine)")
                continue
            before = re.sub(r"<!--.*?-->", "", text[max(0, m.start() - 80):m.start()], flags=re.S)
            numbers = NUMBER.findall(before)
            if not numbers:
                bad.append(f"{where}: no number before the marker for {source} {key}")
                continue
            quoted = parse_number(numbers[-1])
            if source not in cache:
                try:
                    with open(os.path.join(out, source)) as f:
                        cache[source] = json.load(f)
                except OSError as e:
                    bad.append(f"{where}: cannot read {source}: {e}")
                    cache[source] = None
            if cache[source] is None:
                continue
            try:
                value = float(lookup(cache[source], key))
            except (KeyError, IndexError, ValueError, TypeError, StopIteration) as e:
                bad.append(f"{where}: {source} has no number at {key} ({e!r})")
                continue
            if factor:
                value *= float(factor[1:])
            if is_machine:
                ratio = f"{value / quoted:.2f}x the quoted figure" if quoted else "quoted 0"
                machine.append(f"{where}: quoted {quoted:g}, this machine {value:.3g} ({ratio}) "
                             f"for {source} {key}")
                continue
            allowed = float(tol) / 100 * abs(value) if pct else float(tol)
            checked += 1
            if abs(quoted - value) > allowed:
                bad.append(f"{where}: quotes {quoted:g} for {source} {key}, generated "
                           f"{value:.6g} (allowed ±{allowed:.3g})")
    if machine:
        print("check_numbers: machine-dependent figures (wall times, thread speed-ups), quoted "
              "from the machine the README names, beside this machine's (information, never a "
              "failure):")
        for m in machine:
            print("  " + m)
    for b in bad:
        print("check_numbers: " + b)
    print(f"check_numbers: {checked} quoted figures checked, {len(machine)} machine-dependent "
          f"figures reported, {len(bad)} problems"
          + (f" ({skipped} markers outside --only skipped)" if only else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
