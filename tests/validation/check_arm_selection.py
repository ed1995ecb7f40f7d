#!/usr/bin/env python3
"""The arm's quoted split run (summary.json floating_frames.arm.<case>, whose
error the README checks) is chosen by a deterministic figure, never by a wall
time: make_floating_frames.py on a small links.json picks the most accurate
split run, and picks the same run, with the same error, when the wall times
are changed as a load on the machine changes them (the most accurate run
slowed 1.6x, as the 8-frame run was in the run of issue item 10, and another
run sped up). Fails on the selection by speed-up, which then quotes another
run's error. Usage: check_arm_selection.py VALIDATION_DIR"""
import copy
import json
import os
import subprocess
import sys
import tempfile


def links_json():
    def rfe(m, err, wall):
        return {"model": "rfe", "n": m, "modes": 0, "pieces": 1, "rms_tip1_m": err,
                "wall_s": wall, "steps": 1000 * m}

    def fb(n, modes, pieces, err, wall, steps):
        return {"model": "flexbeam", "n": n, "modes": modes, "pieces": pieces,
                "rms_tip1_m": err, "wall_s": wall, "steps": steps}
    case = {"theta_rad": 2.0, "amplitude": {"tip1_m": 0.2},
            "runs": {"rfe_m4_double": rfe(4, 4e-3, 1.0), "rfe_m8_double": rfe(8, 1e-3, 5.0),
                     "rfe_m16_double": rfe(16, 2.5e-4, 35.0),
                     "flexbeam_n4_double": fb(4, 0, 1, 1.6e-2, 0.5, 5847),
                     "flexbeam_n8_k2_modal2_double": fb(8, 2, 2, 4e-3, 1.0, 2798),
                     "flexbeam_n8_k4_modal2_double": fb(8, 2, 4, 6.8e-4, 2.5, 8787),
                     "flexbeam_n8_k8_modal2_double": fb(8, 2, 8, 1.1e-4, 25.0, 27229)}}
    return {"arm": {"L1_m": 0.6}, "theta2": case, "failed_runs": {}}


def floating_frames_json():
    return {"elastica": [{"load": p, "pieces": k, "exact_deflection": 0.3,
                          "tip_error": 0.1 * k ** -3, "shortening_error": 0.01 * k ** -3}
                         for p in (1.0, 3.0) for k in (1, 2, 4, 8)]}


def arm(validation, links):
    with tempfile.TemporaryDirectory() as out:
        json.dump(links, open(os.path.join(out, "links.json"), "w"))
        json.dump(floating_frames_json(), open(os.path.join(out, "floating_frames.json"), "w"))
        subprocess.run([sys.executable, os.path.join(validation, "make_floating_frames.py"), out],
                       check=True, stdout=subprocess.DEVNULL)
        return json.load(open(os.path.join(out, "summary.json")))["floating_frames"]["arm"]["theta2"]


def main():
    validation = sys.argv[1]
    quiet = links_json()
    loaded = copy.deepcopy(quiet)
    runs = loaded["theta2"]["runs"]
    runs["flexbeam_n8_k8_modal2_double"]["wall_s"] *= 1.6  # 25 s -> 40 s
    runs["flexbeam_n8_k4_modal2_double"]["wall_s"] *= 0.8
    fail = 0
    for name, links in (("quiet", quiet), ("loaded", loaded)):
        a = arm(validation, links)
        if a["run"] != "flexbeam_n8_k8_modal2_double" or abs(a["relative_error"] - 1.1e-4 / 0.2) > 1e-15:
            print(f"FAIL ({name} wall times): the quoted split run is {a['run']} with error "
                  f"{a['relative_error']:.3g}, not the most accurate (k = 8, 5.5e-4)")
            fail = 1
        else:
            print(f"{name} wall times: {a['run']}, error {a['relative_error']:.3g}, "
                  f"speed-up {a['speedup']:.1f}x")
    print("arm selection test " + ("FAILED" if fail else "passed"))
    return fail


if __name__ == "__main__":
    sys.exit(main())
