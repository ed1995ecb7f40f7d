#!/usr/bin/env python3
"""Report section, figure and summary entry "floating_frames" for large
deflection: the elastica table (floating_frames_validation ->
floating_frames.json) and the two-link arm split into floating frames against
the extrapolated rigid-finite-element chain (links_validation -> links.json).

Usage: make_floating_frames.py OUT"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from reportlib import publish  # noqa: E402


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "floating_frames.json")) as f:
        ff = json.load(f)
    with open(os.path.join(out, "links.json")) as f:
        links = json.load(f)
    el = ff["elastica"]
    loads = sorted({r["load"] for r in el})
    ks = sorted({r["pieces"] for r in el})
    by = {(r["load"], r["pieces"]): r for r in el}

    L = ["", "## Large deflection: floating frames", ""]
    L.append(
        "A beam split into k pieces (`BeamOptions::floatingFrames`), each clamped to the "
        "previous piece's tip section in its own frame (exact kinematics, no added body), "
        "against exact references. **Statics:** a cantilever (L = 1 m, EI = 1 N m^2, n = 16 "
        "elements in all) under a dead transverse tip load on a carried tip body, equilibria "
        "by `BeamSubsystem::solveStaticEquilibrium`, against the Euler elastica (shooting; "
        "Bisshopp & Drucker 1945 give v/L = 0.30172 at PL^2/EI = 1). Errors of the tip "
        "displacement along the load:\n")
    L.append("| PL^2/EI | elastica v/L | " + " | ".join(f"k = {k}" for k in ks) +
             " | observed order (k = 4 -> 8) |")
    L.append("|---" * (len(ks) + 3) + "|")
    orders = {}
    for p in loads:
        row = [f"{p:g}", f"{by[(p, ks[0])]['exact_deflection']:.5f}"]
        row += [f"{100 * by[(p, k)]['tip_error']:.3g} %" for k in ks]
        o = math.log2(by[(p, 4)]["tip_error"] / by[(p, 8)]["tip_error"])
        orders[p] = o
        row.append(f"{o:.2f}")
        L.append("| " + " | ".join(row) + " |")
    L.append("")
    L.append(
        "Unsplit, the second-order (CCM) beam deflects exactly as the linear one (PL^3/3EI): "
        "more elements do not help, the error is in the kinematics. Split, the error falls "
        "like k^-3 at every load (the table's last column): each piece only carries the "
        "deformation relative to its own frame, whose truncation is third order in the "
        "piece's rotation. The shortening of the tip follows (in floating_frames.json).\n")

    def runs_steps(runs, m):
        return next(r["steps"] for r in runs.values() if r["model"] == "rfe" and r["n"] == m)

    # The arm at large amplitude.
    arm_rows = []
    speedups = {}
    for case in ("theta1", "theta2"):
        if case not in links:
            continue
        c = links[case]
        amp = c["amplitude"]["tip1_m"]
        runs = c["runs"]
        rfe = sorted((r["n"], r["rms_tip1_m"], r["wall_s"]) for r in runs.values()
                     if r["model"] == "rfe")
        (ma, ea, wa), (mb, eb, wb) = rfe[-2], rfe[-1]
        k_cost = math.log(wb / wa) / math.log(mb / ma)
        best = None
        for key, r in runs.items():
            if r["model"] != "flexbeam" or r.get("modes") == 3:
                continue
            err = r["rms_tip1_m"]
            # The chain that reaches the same error (second order in 1/m) and
            # its cost from the two finest chains' wall times.
            m_needed = mb * math.sqrt(eb / err)
            wall_needed = wb * (m_needed / mb) ** k_cost
            sp = wall_needed / r["wall_s"]
            arm_rows.append((case, key, r.get("pieces", 1), r["modes"], err / amp, r["wall_s"],
                             m_needed, sp, r["steps"]))
            # The split run quoted is the most accurate one (its error, a
            # deterministic figure), never the fastest: a speed-up is a wall
            # time's property, and a busy machine would change which run is
            # quoted (and its error with it).
            if r.get("pieces", 1) > 1 and (best is None or err / amp < best[2]):
                best = (key, sp, err / amp, r["steps"], m_needed, wall_needed)
        if best:
            speedups[case] = {"run": best[0], "speedup": best[1], "relative_error": best[2],
                              "steps": best[3], "rfe_m_equal_accuracy": best[4],
                              "rfe_wall_equal_accuracy_s": best[5],
                              "rfe_finest": {"m": mb, "steps": runs_steps(runs, mb),
                                             "wall_s": wb},
                              "rfe_cost_exponent": k_cost,
                              "tip1_amplitude_over_L": amp / links["arm"]["L1_m"]}
    if arm_rows:
        L.append(
            "**Dynamics:** the two-link arm of the flexible-links section with each link split "
            "into k floating frames, against the RFE chain extrapolated to m -> infinity, at "
            "the links section's large amplitude (Theta = 1 rad) and at twice it "
            "(Theta = 2 rad). The equal-accuracy speed-up compares with the RFE chain that "
            "reaches the same error (its second-order law, its wall time extrapolated from "
            "the two finest chains); wall times measured side by side in one run, so the "
            "speed-ups (and the chain's cost exponent fitted to two of them) are this "
            "machine's, as loaded as it was: information, not checked figures. The split run "
            "quoted below is chosen by its error, not by its speed-up.\n")
        L.append("| case | run | pieces | modes | RMS link 1 tip / amplitude | wall [s] | steps | "
                 "RFE m for equal accuracy | speed-up |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for case, key, k, modes, rel, wall, m_needed, sp, steps in arm_rows:
            L.append(f"| {links[case]['theta_rad']:g} rad ({100 * links[case]['amplitude']['tip1_m'] / links['arm']['L1_m']:.0f} % of L) "
                     f"| {key} | {k} | {modes or 'FE'} | {100 * rel:.3f} % | {wall:.2f} | "
                     f"{steps} | {m_needed:.0f} | {sp:.1f}x |")
        L.append("")
        for case, v in speedups.items():
            f = v["rfe_finest"]
            L.append(
                f"Theta = {links[case]['theta_rad']:g} rad: the most accurate split run is `{v['run']}` "
                f"({v['steps']} steps), {v['speedup']:.1f}x faster than the RFE chain of the "
                f"same error (m = {v['rfe_m_equal_accuracy']:.0f} per link, "
                f"{v['rfe_wall_equal_accuracy_s']:.0f} s from the finest chain's "
                f"{f['wall_s']:.1f} s and {f['steps']} steps at m = {f['m']}, cost going like "
                f"m^{v['rfe_cost_exponent']:.2f}).\n")
    failed = links.get("failed_runs", {})
    if failed:
        L.append("**Runs that failed** (reported, not hidden): " + "; ".join(
            f"`{k}`: {v.strip()[:160]}" for k, v in failed.items()) + "\n")

    # Figure: elastica error against k, and the arm's error and cost.
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for p in loads:
        ax[0].loglog(ks, [by[(p, k)]["tip_error"] for k in ks], "o-", label=f"PL²/EI = {p:g}")
    ax[0].loglog(ks, [0.1 * (k / ks[0]) ** -3 for k in ks], "k:", label="k⁻³")
    ax[0].set_xticks(ks)
    ax[0].set_xticklabels([str(k) for k in ks])
    ax[0].minorticks_off()
    ax[0].set_xlabel("floating frames k")
    ax[0].set_ylabel("tip error along the load (relative)")
    ax[0].set_title("Elastica: cantilever under a dead tip load")
    ax[0].grid(alpha=0.3, which="both")
    ax[0].legend(fontsize=7)
    for case, mk in (("theta1", "o"), ("theta2", "s")):
        if case not in links:
            continue
        for modal, style in ((False, "-"), (True, "-.")):
            rows = sorted((r for r in arm_rows if r[0] == case and bool(r[3]) == modal),
                          key=lambda r: (r[2], r[3]))
            if rows:
                ax[1].loglog([r[5] for r in rows], [r[4] for r in rows], mk + style,
                             label=f"flexbeam {'modal' if modal else 'FE'}, k = "
                                   f"{', '.join(str(r[2]) for r in rows)} "
                                   f"(Theta = {links[case]['theta_rad']:g})")
        rfe = sorted((r["n"], r["rms_tip1_m"], r["wall_s"]) for r in links[case]["runs"].values()
                     if r["model"] == "rfe")
        amp = links[case]["amplitude"]["tip1_m"]
        ax[1].loglog([w for _, _, w in rfe], [e / amp for _, e, _ in rfe], mk + "--",
                     color="gray", label=f"RFE chain m = {', '.join(str(m) for m, _, _ in rfe)}")
    ax[1].set_xlabel("wall time [s]")
    ax[1].set_ylabel("RMS link 1 tip error / amplitude")
    ax[1].set_title("Two-link arm: error against cost")
    ax[1].grid(alpha=0.3, which="both")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_floating_frames.png"), dpi=120)
    plt.close(fig)
    L.append("![floating frames](figures/fig_floating_frames.png)\n")

    entry = {"elastica": [{"load": r["load"], "pieces": r["pieces"], "tip_error": r["tip_error"],
                           "shortening_error": r["shortening_error"]} for r in el],
             "elastica_observed_order_k4_k8": {f"{p:g}": o for p, o in orders.items()},
             "arm": speedups,
             "arm_runs": [{"case": c, "run": key, "pieces": k, "modes": modes,
                           "relative_error": rel, "wall_s": wall, "steps": steps,
                           "rfe_m_equal_accuracy": m_needed, "speedup": sp}
                          for c, key, k, modes, rel, wall, m_needed, sp, steps in arm_rows],
             "failed_runs": failed}
    if speedups:
        entry["arm_speedup_large_amplitude"] = min(v["speedup"] for v in speedups.values())
    publish(out, L, "floating_frames", entry)

    # Statics at the extremes: every solve of the heavy-elastica and
    # tip-load tables, k up to 16, by the continuation solve.
    st = ff.get("statics")
    if st:
        S = ["", "## Statics at the extremes: the continuation solve", ""]
        S.append(
            "`BeamSubsystem::solveStaticEquilibrium` follows the load path from the unloaded "
            "beam (pseudo-arclength continuation of H(x, lambda) = a(x) - (1 - lambda) a(x0), "
            "passing limit points, Newton at the full load; converged on the step or on the "
            "residual relative to the load scale). Cantilever L = 1 m, EI = 1 N m^2, "
            "rho = 1 kg/m, n = 16 elements, k floating frames. **Heavy elastica** (own "
            "weight, q = rho g L^3 / EI, `Force::Gravity`) against a shooting solution of "
            "EI theta'' = q (L - s) cos theta, and **tip load** (PL^2/EI) against the "
            "elastica: relative error of the tip deflection, continuation steps / Newton "
            "iterations.\n")
        failed = 0
        for name, key, unit in (("heavy elastica", "heavy_elastica", "q"),
                                ("tip load", "tip_load", "PL^2/EI")):
            rows = st[key]
            ks_s = sorted({r["pieces"] for r in rows})
            loads_s = sorted({r["load"] for r in rows})
            by_s = {(r["load"], r["pieces"]): r for r in rows}
            S.append(f"| {name}, {unit} | " + " | ".join(f"k = {k}" for k in ks_s) + " |")
            S.append("|---" * (len(ks_s) + 1) + "|")
            for p in loads_s:
                cells = []
                for k in ks_s:
                    r = by_s[(p, k)]
                    if not r["converged"]:
                        failed += 1
                        cells.append("FAILED")
                    else:
                        cells.append(f"{r['relative_error']:.2e} ({r['continuation_steps']}/"
                                     f"{r['newton_iterations']})")
                S.append(f"| {p:g} | " + " | ".join(cells) + " |")
            S.append("")
        heavy16 = [r["relative_error"] for r in st["heavy_elastica"]
                   if r["pieces"] == 16 and r["load"] <= 30 and r["converged"]]
        tip16 = [r["relative_error"] for r in st["tip_load"] if r["pieces"] == 16 and r["converged"]]
        walls = [r["wall_s"] for key in ("heavy_elastica", "tip_load") for r in st[key]]
        S.append(
            f"Failed solves: {failed} of {len(walls)}. Largest error at k = 16: "
            f"{max(heavy16):.2e} (heavy elastica, q <= 30; goal <= 1e-3), {max(tip16):.2e} "
            f"(tip load, PL^2/EI <= 10). Every solve took {min(walls):.3f}-{max(walls):.2f} s "
            "on this machine. Unsplit (k = 1) the second-order beam answers the linear "
            "deflection (3.75 L below the root at q = 30: far outside its range, README "
            "'Limits'); the errors fall like k^-3 from k = 2.\n")
        publish(out, S, "statics", {
            "failed_solves": failed,
            "solves": len(walls),
            "heavy_max_rel_error_k16": max(heavy16),
            "tip_load_max_rel_error_k16": max(tip16),
            "heavy_elastica": [{k: r[k] for k in ("load", "pieces", "converged", "relative_error",
                                                  "continuation_steps", "newton_iterations")}
                               for r in st["heavy_elastica"]],
            "tip_load": [{k: r[k] for k in ("load", "pieces", "converged", "relative_error",
                                            "continuation_steps", "newton_iterations")}
                         for r in st["tip_load"]],
        })
        print(f"statics: {failed} failed solves of {len(walls)}; heavy elastica error at k = 16 "
              f"{max(heavy16):.2e} (goal <= 1e-3)")
    print("floating frames: elastica error at k = 8: " + ", ".join(
        f"{100 * by[(p, 8)]['tip_error']:.3f} % (PL2/EI {p:g})" for p in loads) +
        (f"; arm equal-accuracy speed-up (smaller of the two amplitudes): "
         f"{entry['arm_speedup_large_amplitude']:.1f}x" if speedups else ""))


if __name__ == "__main__":
    main()
