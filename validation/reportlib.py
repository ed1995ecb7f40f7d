"""Helpers shared by the report scripts (make_beam3d.py, make_links.py,
make_loads.py): CSV series, the report section and the summary entry."""
import csv
import json
import os


def load_csv(path):
    """A CSV with a header row as {column: [floats]}."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def publish(out, lines, key, entry):
    """Appends the section `lines` to OUT/report.md and sets `key` of
    OUT/summary.json to `entry`, keeping the other keys."""
    with open(os.path.join(out, "report.md"), "a") as f:
        f.write("\n".join(lines) + "\n")
    spath = os.path.join(out, "summary.json")
    summary = {}
    if os.path.exists(spath):
        with open(spath) as f:
            summary = json.load(f)
    summary[key] = entry
    with open(spath, "w") as f:
        json.dump(summary, f, indent=2)
