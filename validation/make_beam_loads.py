#!/usr/bin/env python3
"""Figures and report section for the loads on the beam (BeamLoad).

Reads what beam_loads_validation wrote into OUT (beam_loads.json,
data/beam_loads_*.csv), writes OUT/figures/fig_beam_loads_*.png, appends the
"Loads on the beam" section to OUT/report.md and adds "beam_loads" to
OUT/summary.json.

Usage: make_beam_loads.py OUT
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from reportlib import load_csv, publish  # noqa: E402

THETA_NAMES = {1.5708: "π/2", 3.14159: "π", 4.71239: "3π/2", 6.28319: "2π"}


def theta_name(t):
    for k, v in THETA_NAMES.items():
        if abs(k - t) < 1e-4:
            return v
    return f"{t:.3f}"


def arc_figure(out, j, figdir):
    with open(os.path.join(out, "data", "beam_loads_arc_shapes.csv")) as f:
        rows = list(csv.DictReader(f))
    arcs = {}
    for r in rows:
        arcs.setdefault(float(r["theta"]), []).append((float(r["x"]), float(r["y"])))
    k = int(rows[0]["k"])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.6))
    a = ax[0]
    colors = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for c, (theta, pts) in zip(colors, sorted(arcs.items())):
        n = 200
        R = 1 / theta
        a.plot([R * math.sin(s * theta) for s in (i / n for i in range(n + 1))],
               [R * (1 - math.cos(s * theta)) for s in (i / n for i in range(n + 1))],
               "-", color=c, lw=3, alpha=0.3)
        a.plot([p[0] for p in pts], [p[1] for p in pts], "o", color=c, ms=2.5,
               label=f"θ = {theta_name(theta)}")
    a.plot([0, 1], [0, 0], ":", color="gray", lw=1)
    a.set_aspect("equal")
    a.set_xlabel("x (m)")
    a.set_ylabel("y (m)")
    a.set_title(f"follower end moment M = θ EI/L, k = n = {k} (dots); circle R = EI/M (band)",
                fontsize=9)
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    a = ax[1]
    for c, case in zip(colors, j["circular_arc"]["cases"]):
        ks = [r["k"] for r in case["k"]]
        a.loglog(ks, [r["max_rel_error"] for r in case["k"]], "o-", color=c,
                 label=f"θ = {theta_name(case['theta_rad'])}")
    ks = [r["k"] for r in j["circular_arc"]["cases"][-1]["k"]]
    e0 = j["circular_arc"]["cases"][-1]["k"][0]["max_rel_error"]
    a.loglog(ks, [e0 * (ks[0] / x) ** 3 for x in ks], "k:", label="slope 3")
    a.set_xticks(ks)
    a.set_xticklabels([str(x) for x in ks])
    a.minorticks_off()
    a.set_xlabel("pieces k (one element each)")
    a.set_ylabel("largest distance from the circle / L")
    a.grid(alpha=0.3, which="both")
    a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_beam_loads_arc.png"), dpi=110)
    plt.close(fig)


def beck_figure(out, j, figdir):
    d = load_csv(os.path.join(out, "data", "beam_loads_beck.csv"))
    b = j["beck"]
    fig, ax = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    a = ax[0]
    a.plot(d["P"], d["im1"], "o", ms=3, color="tab:blue", label="flexbeam, mode 1 (n = 8)")
    a.plot(d["P"], d["im2"], "s", ms=3, color="tab:orange", label="flexbeam, mode 2")
    ex = [(p, e1, e2) for p, e1, e2 in zip(d["P"], d["exact1"], d["exact2"])
          if not math.isnan(e1)]
    a.plot([x[0] for x in ex], [x[1] for x in ex], "-", color="black", lw=1,
           label="exact frequency equation")
    a.plot([x[0] for x in ex], [x[2] for x in ex], "-", color="black", lw=1)
    for x in ax:
        x.axvline(b["boundary"], color="tab:red", ls="--", lw=1)
        x.axvline(b["euler"], color="gray", ls=":", lw=1)
    a.text(b["boundary"], a.get_ylim()[1] * 0.95,
           f" flutter {b['boundary']:.4f}\n (Beck: {b['published']:g})", color="tab:red",
           fontsize=8, va="top")
    a.text(b["euler"], a.get_ylim()[1] * 0.55,
           f" a dead force\n diverges here\n ({b['dead_divergence']:.4f})", color="gray",
           fontsize=8, va="top")
    a.set_ylabel("Im λ  (ω √(ρL⁴/EI))")
    a.legend(fontsize=7, loc="lower left")
    a.grid(alpha=0.3)
    a.set_title("Beck's column: follower tangential tip force, modes about the straight column",
                fontsize=9)
    a = ax[1]
    a.plot(d["P"], [max(r1, r2) for r1, r2 in zip(d["re1"], d["re2"])], "o-", ms=3,
           color="tab:red", label="largest Re λ")
    a.plot(d["P"], [min(r1, r2) for r1, r2 in zip(d["re1"], d["re2"])], "o-", ms=3,
           color="tab:purple", label="its partner")
    a.set_ylabel("Re λ (1/s, EI = ρ = L = 1)")
    a.set_xlabel("P L²/EI")
    a.legend(fontsize=7)
    a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_beam_loads_beck.png"), dpi=110)
    plt.close(fig)


def drag_figure(out, j, figdir):
    with open(os.path.join(out, "data", "beam_loads_drag.csv")) as f:
        rows = list(csv.DictReader(f))
    fig, ax = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for model, c in (("TLM", "tab:blue"), ("CCM", "tab:green")):
        r = [x for x in rows if x["model"] == model]
        t = [float(x["t"]) for x in r]
        ax[0].plot(t, [float(x["tip_builtin"]) for x in r], "-", color=c,
                   label=f"{model}, built-in drag")
        ax[0].plot(t, [float(x["tip_callback"]) for x in r], "--", color="black", lw=0.8,
                   label=f"{model}, LoadFunction" if model == "CCM" else None)
        ax[1].semilogy(t, [max(abs(float(x["tip_builtin"]) - float(x["tip_callback"])), 1e-17)
                           for x in r], "-", color=c, label=model)
    ax[0].set_ylabel("tip deflection (m)")
    ax[0].legend(fontsize=7)
    ax[0].grid(alpha=0.3)
    ax[0].set_title("Example 4.2's beam spun up from rest, β1 = 0.3 N s/m², fixed-step RK3",
                    fontsize=9)
    ax[1].set_ylabel("|built-in − callback| (m)")
    ax[1].set_xlabel("t (s)")
    ax[1].legend(fontsize=7)
    ax[1].grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_beam_loads_drag.png"), dpi=110)
    plt.close(fig)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "beam_loads.json")) as f:
        j = json.load(f)
    arc_figure(out, j, figdir)
    beck_figure(out, j, figdir)
    drag_figure(out, j, figdir)

    cf, arc, b, dr = j["closed_forms"], j["circular_arc"], j["beck"], j["drag"]
    runs = {r["model"]: r for r in dr["runs"]}
    L = ["", "## Loads on the beam", "",
         "`BeamLoad` (point, distributed, table, per-section `LoadFunction`) applies forces and "
         "moments along a beam in Ground (dead), in the root frame or in the deformed section "
         "(a follower). Produced by `validation/beam_loads_validation.cpp` (the follower cases "
         "are shared with `tests/test_beam_load_stability.cpp` through "
         "`tests/FollowerLoadCases.h`).", "",
         f"**Closed forms.** A 3-D TLM cantilever (n = {cf['elements']}) under a tip force, a "
         "tip moment and a uniform load in both planes, a tip torque and a uniform torque, "
         "solved by `solveStaticEquilibrium`: the deflections, slopes and twists at the nodes "
         "against beam theory (Hermite cubics and the linear twist elements are exact at the "
         "nodes for these loads; the quadrature is exact for a constant load).", "",
         "| load | max relative error at the nodes |", "|---|---|"]
    for c in cf["cases"]:
        L.append(f"| {c['load']} | {c['max_rel_error']:.1e} |")
    L += ["", f"Largest: {cf['max_rel_error']:.1e} (target ≤ 1e-9).", "",
          "**A follower end moment bends the cantilever into a circular arc** of radius EI/M, "
          "tip at (R sin θ, R(1 − cos θ)), θ = ML/EI, at any angle up to a full circle. The unit "
          "cantilever split into k floating frames of one element each, the moment in the tip "
          "section's frame (`LoadFrame::Section`), the amplitude ramped with "
          "`BeamLoad::setAmplitude` (1, 2 and 8 steps for θ ≤ π/2, π, beyond), each equilibrium "
          "polished by Newton's method to round-off (see below).", "",
          "![arc](figures/fig_beam_loads_arc.png)", "",
          "| θ | " + " | ".join(f"k = {r['k']}" for r in arc["cases"][0]["k"]) +
          " | observed orders |",
          "|---|" + "---|" * (len(arc["cases"][0]["k"]) + 1)]
    for c in arc["cases"]:
        L.append(f"| {theta_name(c['theta_rad'])} | " +
                 " | ".join(f"{r['max_rel_error']:.2e}" for r in c["k"]) + " | " +
                 ", ".join(f"{o:.2f}" for o in c["observed_orders"]) + " |")
    offsets = [r["solver_offset_m"] for c in arc["cases"] for r in c["k"]]
    tips = [r["tip_angle_error_rad"] for c in arc["cases"] for r in c["k"]]
    L += ["", f"The largest distance from the circle at 16 stations, over L. The error falls as "
          f"k⁻³ (each piece's second-order field is off by O(φ³) of its length at its turn "
          f"φ = θ/k); at k = {arc['finest_k']} it is at most {arc['max_rel_error']:.1e} L. The "
          f"tip section turns by exactly θ (to {max(tips):.0e} rad: the cubic holds a constant "
          "curvature), "
          "and at θ = 2π the tip returns to the root to round-off (k equal chords close a "
          "polygon): the error is in the shape between. "
          f"`solveStaticEquilibrium`'s own answer was up to {max(offsets):.1e} m away from the "
          "polished equilibrium: it stops when the accelerations are below 1e-9 of its load "
          "scale, the accelerations the load gives the undeformed beam, which the stiff "
          "rotations of short pieces under an end moment make large (with k = 32 in the full "
          "set it can exceed the field's error).", "",
          "**Beck's column.** The cantilever under a follower tangential compressive tip force "
          "(`LoadFrame::Section`, −P along the section's x): the modal analysis about the "
          "straight column (`analyzeModes`), the boundary by bisection on stability.", "",
          "![Beck](figures/fig_beam_loads_beck.png)", "",
          "| n | flutter boundary P L²/EI | vs Beck's 20.05 | vs the exact frequency equation |",
          "|---|---|---|---|"]
    for m in b["meshes"]:
        L.append(f"| {m['n']} | {m['boundary']:.6f} | {m['rel_error_vs_published']:.1e} | "
                 f"{m['rel_error_vs_exact']:.1e} |")
    L += ["", f"Beck (Z. angew. Math. Phys. 3 (1952) 225-228) gives P_cr L²/EI = "
          f"{b['published']:g}, the value quoted since (e.g. in the survey of Langthjem & Sugiyama, "
          f"J. Sound Vib. 238 (2000) 809-851); the exact frequency equation, solved here "
          f"(tests/reference/BeckColumn.h), gives {b['exact_equation']:.6f} with the two "
          f"frequencies merging at Ω = {b['exact_frequency']:.4f}. At n = {b['elements']} the "
          f"boundary is {b['boundary']:.6f}: {b['rel_error_vs_published']:.1e} from Beck's "
          f"figure, {b['rel_error_vs_exact']:.1e} from the exact one, falling at h⁴ with the "
          "mesh. Below it the first two frequencies approach each other as the exact ones do; "
          "beyond it they are one complex pair, one of them growing (flutter). The same force "
          f"dead loses stability by divergence at {b['dead_divergence']:.6f} (Euler π²/4 = "
          f"{b['euler']:.6f}): a follower whose turning were lost would be found there. "
          "(test_beam_load_stability also simulates the column: at 1.05 P_cr a perturbation "
          "grows by the factor per period the modal analysis gives, at 0.95 P_cr it does not.)",
          "",
          "**A LoadFunction against the built-in drag.** Example 4.2's hub and beam "
          f"(n = {dr['elements']}) spun up from rest, once with `BeamOptions::linearDrag` = "
          f"β1 = {dr['beta1']:g} N s/m², once with a distributed `LoadFunction` returning "
          f"−β1 v_abs in Ground ({dr['quadrature_points']} Gauss points per element: exact for "
          f"the cubic velocity field's virtual work), RK3 at a fixed step of {dr['fixed_step']:g} "
          "s so that step selection cannot differ.", "",
          "![drag](figures/fig_beam_loads_drag.png)", "",
          f"TLM: the tip deflections differ by at most {runs['TLM']['tip_max_abs_diff_m']:.1e} m "
          f"(peak {runs['TLM']['peak_tip_deflection_m']:.3g} m): round-off. CCM: "
          f"{runs['CCM']['tip_max_abs_diff_m']:.1e} m (peak "
          f"{runs['CCM']['peak_tip_deflection_m']:.3g} m, "
          f"{100 * runs['CCM']['peak_tip_deflection_m'] / 1.8:.0f} % of L). The built-in drag is the "
          "momentum of the paper's second-order kinetic energy (the velocity field expanded to "
          "second order in the deformation); the callback sees the exact velocity of the "
          "section and works through the field's exact virtual displacement. They differ at "
          "third order in the deflection: at a quarter of the torque (peak "
          f"{dr['ccm_quarter_torque_peak_tip_deflection_m']:.3g} m) the difference is "
          f"{dr['ccm_quarter_torque_tip_max_abs_diff_m']:.1e} m, growing as the amplitude to the "
          f"power {dr['ccm_difference_power_of_amplitude']:.2f}. The TLM's field is linear in "
          "the deformation and its momentum exact for it: there the two are one expression, "
          "evaluated in a different order.", ""]
    summary = {
        "closed_form_max_rel_error": cf["max_rel_error"],
        "follower_stability_rel_error": b["rel_error_vs_published"],
        "follower_stability_rel_error_vs_exact": b["rel_error_vs_exact"],
        "beck_boundary": b["boundary"],
        "beck_exact_equation": b["exact_equation"],
        "beck_published": b["published"],
        "dead_force_divergence": b["dead_divergence"],
        "circular_arc_max_rel_error": arc["max_rel_error"],
        "circular_arc_finest_k": arc["finest_k"],
        "circular_arc_smallest_order": arc["smallest_observed_order"],
        "callback_vs_builtin_drag_max_abs_diff": runs["TLM"]["tip_max_abs_diff_m"],
        "callback_vs_builtin_drag_ccm_max_abs_diff": runs["CCM"]["tip_max_abs_diff_m"],
        "callback_vs_builtin_drag_ccm_power_of_amplitude":
            dr["ccm_difference_power_of_amplitude"],
        "wall_s": j["wall_s"],
    }
    publish(out, L, "beam_loads", summary)
    print(f"beam loads: report section appended; closed forms {cf['max_rel_error']:.1e}, "
          f"Beck {b['boundary']:.6f} ({b['rel_error_vs_published']:.1e} from 20.05), arc "
          f"{arc['max_rel_error']:.1e} L at k = {arc['finest_k']}, drag callback TLM "
          f"{runs['TLM']['tip_max_abs_diff_m']:.1e} m, CCM {runs['CCM']['tip_max_abs_diff_m']:.1e} m")


if __name__ == "__main__":
    main()
