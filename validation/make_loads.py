#!/usr/bin/env python3
"""Figures and report section for the loads along the beam.

Reads what loads_validation wrote into OUT (loads.json, data/loads_*.csv),
writes OUT/figures/fig_loads_*.png, appends the "Loads along the beam"
section to OUT/report.md and adds "loads" to OUT/summary.json.

Usage: make_loads.py OUT
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from reportlib import load_csv, publish  # noqa: E402


def order(rows, key):
    """Observed orders between successive meshes (the reference excluded)."""
    r = [x for x in rows if x[key] and x[key] > 0]
    return [math.log2(a[key] / b[key]) for a, b in zip(r, r[1:])]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "loads.json")) as f:
        j = json.load(f)
    nref = j["reference_n"]
    titles = {"ex1": "Example 4.1 (torque pulse, $m_t$ = 0.015 kg, CCM)",
              "ex2": "Example 4.2 (CCM, damped)"}

    # Histories.
    for ex in ("ex1", "ex2"):
        fine = load_csv(os.path.join(out, "data", f"loads_{ex}_n{nref}.csv"))
        coarse = load_csv(os.path.join(out, "data", f"loads_{ex}_n4.csv"))
        panels = 4 if ex == "ex2" else 3
        fig, ax = plt.subplots(panels, 1, figsize=(8, 2.4 * panels), sharex=True)
        a = ax[0]
        a.plot(fine["t"], fine["root_moment_sum"], "-", color="tab:blue",
               label=f"force summation, n = {nref}")
        a.plot(fine["t"], fine["root_moment_disp"], "--", color="tab:red",
               label=f"displacement (EI w''), n = {nref}")
        a.plot(coarse["t"], coarse["root_moment_sum"], ":", color="tab:gray",
               label="force summation, n = 4")
        a.set_ylabel("root moment $M_z(0)$ (N m)")
        a.legend(fontsize=7)
        a.grid(alpha=0.3)
        a = ax[1]
        a.plot(fine["t"], fine["hub_torque"], "-", color="tab:green")
        a.set_ylabel("beam torque on hub (N m)")
        a.grid(alpha=0.3)
        a = ax[2]
        a.plot(fine["t"], fine["hub_radial"], "-", color="tab:purple", label="radial (along $x_F$)")
        a.plot(fine["t"], fine["hub_tangential"], "-", color="tab:orange",
               label="tangential (along $y_F$)")
        a.set_ylabel("beam force on hub (N)")
        a.legend(fontsize=7)
        a.grid(alpha=0.3)
        if ex == "ex2":
            ns = j.get("stress_mesh", 16)
            mid = load_csv(os.path.join(out, "data", f"loads_ex2_n{ns}.csv"))
            ax[3].plot(mid["t"], [s / 1e6 for s in mid["max_stress"]], "-", color="black")
            ax[3].set_ylabel(f"max fibre stress, n = {ns} (MPa)")
            ax[3].grid(alpha=0.3)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle(titles[ex])
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, f"fig_loads_{ex}.png"), dpi=110)
        plt.close(fig)

    # Convergence.
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for a, ex in zip(ax, ("ex1", "ex2")):
        rows = [r for r in j[ex] if r["n"] < nref]
        n = [r["n"] for r in rows]
        for key, style, label in (("moment_summation", "o-", "moment, force summation"),
                                  ("moment_displacement", "s--", "moment, displacement"),
                                  ("shear_summation", "^-", "shear, force summation"),
                                  ("shear_displacement", "v--", "shear, displacement")):
            a.loglog(n, [r[key] for r in rows], style, label=label)
        a.set_xlabel("elements n")
        a.set_ylabel(f"RMS difference to n = {nref} force summation (relative)")
        a.set_title(titles[ex], fontsize=9)
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_loads_convergence.png"), dpi=110)
    plt.close(fig)

    c = j["cost"]
    L = ["", "## Loads along the beam (section forces, root reaction, stresses)", "",
         "`Beam::calcSectionLoads(state, x, method)` gives N, V_y, V_z, T, M_y, M_z at any station "
         "in the section frame (outboard part acting on the inboard part; README, \"Loads along "
         "the beam\"). Two methods: **force summation** (the momentum balance of the part beyond "
         "the cut from its second-order kinetic energy, with its gravity, drag and carried loads) "
         "and **displacement** (EI w'', -EI w''' of the Hermite elements). "
         "`Beam::calcRootReaction()` is the load the coupling applies to the hub.", "",
         f"Produced by `validation/loads_validation.cpp`: Examples 4.1 (m_t = 0.015 kg) and 4.2 "
         f"(CCM, damped, {j['duration_ex2_s']:g} s) at n = 2 ... {nref}, the root moment by both "
         f"methods and the hub reaction recorded at every output.", "",
         "![Example 4.1 loads](figures/fig_loads_ex1.png)", "",
         "![Example 4.2 loads](figures/fig_loads_ex2.png)", "",
         f"Mesh convergence: RMS over time of the difference to the force summation at n = "
         f"{nref}, relative to its RMS.", ""]
    summary = {"reference_n": nref, "root_consistency_relative": j["root_consistency_relative"],
               "cost_us": c}
    for ex in ("ex1", "ex2"):
        rows = j[ex]
        L.append(f"**{titles[ex].replace('$', '')}**\n")
        L.append("| n | moment, force summation | moment, displacement | shear, force summation "
                 "| shear, displacement | hub torque | displacement vs own force summation |")
        L.append("|---|---|---|---|---|---|---|")
        for r in rows:
            f = lambda v: f"{v:.2e}" if v is not None else "-"  # noqa: E731
            L.append(f"| {r['n']} | {f(r['moment_summation'])} | {f(r['moment_displacement'])} | "
                     f"{f(r['shear_summation'])} | {f(r['shear_displacement'])} | "
                     f"{f(r['hub_torque'])} | {f(r['displacement_vs_own_summation'])} |")
        conv = [r for r in rows if r["n"] < nref]
        om = order(conv, "moment_summation")
        floor = rows[-1]["displacement_vs_own_summation"]
        L.append("")
        L.append(f"Observed orders of the force-summation moment: "
                 f"{', '.join(f'{o:.2f}' for o in om)}; at n = {nref} the displacement method "
                 f"differs from the force summation by {100 * floor:.2f} % (RMS), peak root "
                 f"moment {rows[-1]['peak_root_moment_Nm']:.3g} N m.")
        L.append("")
        summary[ex] = {"rows": rows, "moment_summation_orders": om,
                       "displacement_floor_relative": floor}
    gaps = [j[ex][-1]["displacement_vs_own_summation"] for ex in ("ex1", "ex2")]
    shear816 = [r["shear_displacement"] for ex in ("ex1", "ex2") for r in j[ex] if r["n"] in (8, 16)]
    L += ["![convergence](figures/fig_loads_convergence.png)", "",
          f"**Root reaction = force summation at the root.** The torque the coupling applies to "
          f"the hub equals M_z(0) + r_A V_y(0) of the force summation to "
          f"{j['root_consistency_relative']:.1e} of the peak moment in every run "
          f"(tests: the same against Simbody's pin reaction and the hub's equation of motion, "
          f"3.7e-15).", "",
          "**Why the methods differ at the finest mesh.** The displacement method is the elastic "
          "moment of the beam equations, which are first order in the deformation (the "
          "derivatives of the second-order energy); the force summation is the momentum balance "
          "of the outboard part with its second-order momentum, the one the hub feels. They "
          "agree to first order and differ by terms of second order in the deformation: in a "
          "unit test with a smooth torque pulse the gap at n = 16 is 1.3e-4 for a tip deflection "
          "of 1.4 mm but 1.9e-3 for 0.14 m, growing with the amplitude, while at small "
          "amplitude the displacement method converges to the force summation at order 2.3-2.5 "
          "(moment) and 1.3-1.5 (shear). Example 4.2 deflects its tip by 0.229 m (13 % of L).", "",
          "**Default: force summation.** It is exact at the root (the hub reaction the "
          "coupling solves), its shear is closer to the reference than the displacement "
          "method's at every mesh in both examples (the displacement shear is constant per "
          f"element; {100 * min(shear816):.0f}-{100 * max(shear816):.0f} % RMS off at n = 8 and "
          "16 here, the force summation's shear converges slowly too: it carries the high "
          "modes the pulse excites), and at coarse meshes both moments are equally far from the "
          "reference, but the displacement moment stalls at its second-order gap "
          f"({100 * gaps[0]:.1f} % in Example 4.1, {100 * gaps[1]:.1f} % in Example 4.2) while "
          "the force summation keeps converging. The displacement method is the cheap choice "
          "for the moment where an O(deflection / L) difference is acceptable.", "",
          f"**Cost** (n = {c['n']}, one Example 4.2 state, minimum of 7 rounds, side by side): "
          f"a right-hand side {c['rhs_us']:.1f} us; force summation at one station "
          f"{c['summation_us']:.1f} us ({c['summation_us'] / c['rhs_us']:.1f}x, it assembles "
          f"the outboard part's operators: O(n) work and allocation); displacement "
          f"{c['displacement_us']:.1f} us ({c['displacement_us'] / c['rhs_us']:.1f}x; its N of "
          f"an inextensible beam is the force summation's); the root reaction "
          f"{c['root_reaction_us']:.2f} us (kept from the coupling); the maximum fibre stress "
          f"over the {c['n'] + 1} nodes {c['max_stress_us']:.0f} us "
          f"({c['max_stress_us'] / c['rhs_us']:.0f}x). Nothing is computed unless asked for: "
          f"a right-hand side does not change.", ""]
    publish(out, L, "loads", summary)
    print(f"loads: report section appended; root reaction = force summation to "
          f"{j['root_consistency_relative']:.1e}; displacement vs force summation at n = {nref}: "
          f"{100 * summary['ex1']['displacement_floor_relative']:.2f} % (Ex. 4.1), "
          f"{100 * summary['ex2']['displacement_floor_relative']:.2f} % (Ex. 4.2); cost "
          f"{c['summation_us'] / c['rhs_us']:.1f}x a right-hand side per station")


if __name__ == "__main__":
    main()
