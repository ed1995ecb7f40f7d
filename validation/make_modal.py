#!/usr/bin/env python3
"""Figures and report section for the modal analysis (flexbeam::analyzeModes).

Reads what modal_validation wrote into OUT (modal.json,
data/campbell_{ccm,tlm}.csv), writes OUT/figures/fig_modal_campbell.png,
appends the "Modal analysis" section to OUT/report.md and adds
"modal_analysis" to OUT/summary.json.

Usage: make_modal.py OUT
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from reportlib import publish  # noqa: E402


def load_campbell(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    spin = [k for k in rows[0] if k.startswith("spin")][0]
    branches = {}
    for r in rows:
        b = int(r["branch"])
        d = branches.setdefault(b, {"spin": [], "f": [], "re": [], "stable": []})
        d["spin"].append(float(r[spin]))
        d["f"].append(float(r["damped_frequency [Hz]"]))
        d["re"].append(float(r["eigenvalue_re [1/s]"]))
        d["stable"].append(r["stable"] == "yes")
    return branches


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "modal.json")) as f:
        m = json.load(f)
    ccm = load_campbell(os.path.join(out, "data", "campbell_ccm.csv"))
    tlm = load_campbell(os.path.join(out, "data", "campbell_tlm.csv"))
    crit = m["tlm_critical_rate_rad_s"]

    # Figure: the Campbell diagram, CCM and TLM side by side.
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.4))
    for b, d in sorted(ccm.items()):
        ax[0].plot(d["spin"], d["f"], "-", color="tab:blue", lw=1.8,
                   label="CCM" if b == 0 else None)
    for b, d in sorted(tlm.items()):
        ax[0].plot(d["spin"], d["f"], "--", color="tab:red", lw=1.5,
                   label="TLM" if b == 0 else None)
    ax[0].axvline(crit, color="k", lw=0.8, ls=":")
    ax[0].text(crit, ax[0].get_ylim()[1] * 0.92, "  TLM critical rate", fontsize=8)
    ax[0].set_yscale("log")
    ax[0].set_xlabel("hub spin [rad/s]")
    ax[0].set_ylabel("damped frequency [Hz]")
    ax[0].set_title("Example 4.2 beam: modes against the spin")
    ax[0].grid(alpha=0.3, which="both")
    ax[0].legend(fontsize=8)
    d0 = ccm[0]
    t0 = tlm[0]
    ax[1].plot(d0["spin"], d0["f"], "-", color="tab:blue", label="CCM, first mode")
    ax[1].plot(t0["spin"], t0["f"], "--", color="tab:red", label="TLM, first mode: Im(lambda)/2pi")
    ax[1].plot(t0["spin"], [max(r, 0) / (2 * math.pi) for r in t0["re"]], ":", color="tab:red",
               label="TLM, growth rate Re(lambda)/2pi")
    ax[1].axvline(crit, color="k", lw=0.8, ls=":")
    ax[1].set_xlabel("hub spin [rad/s]")
    ax[1].set_ylabel("[Hz]")
    ax[1].set_title("stiffening (CCM) and divergence (TLM)")
    ax[1].grid(alpha=0.3)
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_modal_campbell.png"), dpi=120)
    plt.close(fig)

    L = []
    L.append("## Modal analysis\n")
    L.append(
        "`flexbeam::analyzeModes` linearizes the whole Simbody model about an operating "
        "point (central differences of the exact coupled right-hand side in independent "
        "coordinates) and solves the dense eigenproblem (`validation/modal_validation.cpp`; "
        "README, \"Modal analysis\").\n")
    w = m["wright"]
    L.append(f"**Rotating cantilever** (hub radius 0, CCM, n = {w['n']}, driven at a constant "
             f"rate): lambda_k = omega_k sqrt(rho L^4 / EI) of the first three flapwise modes "
             f"against Wright et al. (1982), and the lead-lag modes against sqrt(lambda_flap^2 "
             f"- T^2) of the same table. Worst relative error "
             f"{m['wright_max_rel_error']:.1e} (goal <= 1e-4; the mesh's own error, the "
             f"same as the 3-D beams' static eigen-solve).\n")
    L.append("| T | flap (linearization) | Wright et al. | lag (linearization) |")
    L.append("|---|---|---|---|")
    for r in w["rows"]:
        L.append(f"| {r['T']:g} | " + " ".join(f"{v:.4f}" for v in r["flap"]) + " | "
                 + " ".join(f"{v:.4f}" for v in r["published"]) + " | "
                 + " ".join(f"{v:.4f}" for v in r["lag"]) + " |")
    L.append("")
    c = m["campbell"]
    L.append(
        f"**Campbell diagram** of the paper's Example 4.2 beam (n = 16, tip mass, r_A = "
        f"0.121 m) driven at {c['points']} spins from rest to {c['max_spin_rad_s']:.2f} rad/s, "
        f"four branches tracked by their shapes (smallest MAC between neighbours: "
        f"CCM {c['ccm']['smallest_mac']:.3f}, TLM {c['tlm']['smallest_mac']:.3f}). The CCM "
        f"stiffens and is stable at every spin; the TLM softens, its first frequency reaches "
        f"zero at {crit:.6f} rad/s and its eigenvalue is real and positive beyond "
        f"(a divergence). The closed form of the model's critical rate is the clamped beam's "
        f"first frequency with the tip mass, beta^2 sqrt(EI / rho L^4) with beta the first "
        f"root of 1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0: "
        f"{m['tlm_critical_rate_closed_form_rad_s']:.6f} rad/s, a relative difference of "
        f"{m['tlm_critical_rate_rel_error']:.1e} (goal <= 1e-3). Example 4.2's hub starts at "
        f"3.473 rad/s, 0.9 % above that rate (the paper's Example 4.2 notes).\n")
    L.append("![Campbell diagram](figures/fig_modal_campbell.png)\n")
    L.append("**Free hub and beam** (Example 4.2, no damping, n = 16) against an independent "
             "dense implementation of the paper's matrix equations (18)-(46) linearized by its "
             "own central differences (`tests/reference/PaperHubBeam.h`):\n")
    L.append("| hub spin [rad/s] | coupled frequencies | first [Hz] | dense [Hz] | worst relative difference | rigid-body modes |")
    L.append("|---|---|---|---|---|---|")
    for r in m["free_hub"]:
        L.append(f"| {r['spin_rad_s']:g} | {r['frequencies']} | {r['first_hz']:.6f} | "
                 f"{r['dense_first_hz']:.6f} | {r['max_rel_error']:.1e} | {r['rigid_body_modes']} |")
    L.append("")
    L.append(f"(goal <= 1e-6: {m['free_hub_max_rel_error']:.1e}). The free hub's angle is "
             f"the rigid-body mode; spinning at 3.473 rad/s the coupled fundamental is "
             f"{m['free_hub'][1]['first_hz']:.4f} Hz, the paper's undamped CCM 0.988 Hz.\n")
    L.append(f"**Damping**: Rayleigh (b1 = 0.056 1/s, b2 = 1e-4 s) and linear drag "
             f"(beta1 = 0.3 N s/m^2) on the clamped beam: largest |zeta_k - closed form| "
             f"{m['damping_ratio_max_abs_error']:.1e} (goal <= 1e-6), zeta_k = b1/(2 omega_k) + "
             f"b2 omega_k / 2 and beta1 / (2 rho omega_k).\n")
    a = m["arm"]
    L.append(f"**Two-link arm** (links section's arm, hanging under gravity: the elbow housing "
             f"and the payload carried, link 2 on the elbow pin) against the same arm built as "
             f"a pure-Simbody rigid-finite-element chain with m springs per link, analysed by "
             f"the same code. flexbeam (n = {a['flexbeam_n']} per link) has "
             f"{a['flexbeam_states']} states: the elbow pin and both beams, no drift-control "
             f"mode. Relative differences of the first four frequencies; the chain converges at "
             f"second order:\n")
    L.append("| model | states | omega_1..4 [rad/s] | relative difference |")
    L.append("|---|---|---|---|")
    L.append(f"| flexbeam | {a['flexbeam_states']} | "
             + " ".join(f"{v:.4f}" for v in a["flexbeam_frequencies_rad_s"]) + " | - |")
    for r in a["chains"]:
        L.append(f"| RFE chain m = {r['m']} | {r['states']} | "
                 + " ".join(f"{v:.4f}" for v in r["frequencies_rad_s"]) + " | "
                 + " ".join(f"{v:.1e}" for v in r["rel_difference"]) + " |")
    L.append("")
    # What bounds an explicit step on the links validation's arm: its fastest
    # eigenvalue beside the runs' mean steps (links.json, if that step ran).
    step_bound = []
    links_path = os.path.join(out, "links.json")
    if "arm_step_bound" in m and os.path.exists(links_path):
        with open(links_path) as f:
            links = json.load(f)
        duration = links["arm"]["duration_s"]
        for r in m["arm_step_bound"]:
            row = {"run": r["run"], "fastest_rad_s": r["fastest_rad_s"]}
            for case, sfx in (("theta1", ""), ("theta2", "_double")):
                run = links.get(case, {}).get("runs", {}).get(r["run"] + sfx)
                if run and run.get("steps"):
                    h = duration / run["steps"]
                    row[case] = {"steps": run["steps"], "mean_step_s": h,
                                 "h_lambda": h * r["fastest_rad_s"]}
            step_bound.append(row)
        L.append(
            "**What bounds the explicit step of the arm** (the links section's arm, horizontal, "
            "at rest): the fastest eigenvalue of each model beside the mean step of its "
            f"Runge-Kutta-Merson run over {duration:g} s (links section, accuracy "
            f"{links['arm']['accuracy']:g}). RKM's stability boundary on the imaginary axis "
            "is near h |lambda| = 2-3: a run near it is bounded by stability on that "
            "eigenvalue, one well below by accuracy.\n")
        L.append("| model | fastest abs(lambda) [rad/s] | Theta = 1: steps, h abs(lambda) | "
                 "Theta = 2: steps, h abs(lambda) |")
        L.append("|---|---|---|---|")
        for row in step_bound:
            cells = []
            for case in ("theta1", "theta2"):
                cell = row.get(case)
                cells.append(f"{cell['steps']}, {cell['h_lambda']:.2f}" if cell else "-")
            L.append(f"| {row['run']} | {row['fastest_rad_s']:.4g} | {cells[0]} | {cells[1]} |")
        L.append("")
    k = m["cost"]
    L.append(
        f"**Cost** (this run, side by side): one linearization of Example 4.2's beam on its "
        f"free hub (n = 16) takes {k['linearization_evaluations']} evaluations, "
        f"{1e3 * k['linearization_wall_s']:.2f} ms, {k['linearization_cost_in_rhs']:.0f} of its "
        f"own right-hand sides (goal <= 300). The first frequency of the beam driven at "
        f"3.473 rad/s (n = {k['frequency_mesh_n']}) from the linearization takes "
        f"{k['frequency_from_linearization_wall_s']:.3f} s; a simulation released from the "
        f"static tip-load shape, with the frequency from zero crossings, reaches "
        f"{k['simulation_frequency_rel_error']:.1e} after {k['simulation_periods']} periods in "
        f"{k['frequency_from_simulation_wall_s']:.1f} s "
        + ("(it never reaches the linearization's 1e-4: the higher modes the initial shape "
           "excites bias the crossings)" if k["speedup_is_lower_bound"] else "")
        + f": {k['speedup_over_simulation']:.0f}x (goal >= 100"
        + (", a lower bound" if k["speedup_is_lower_bound"] else "") + "). The 50-point "
        f"Campbell diagram above takes {k['campbell_50_points_wall_s']:.2f} s, beside "
        f"{k['example42_1pct_simulation_wall_s']:.3f} s for one Example 4.2 simulation at 1 % "
        f"accuracy (1 mode, RKM 1e-3).\n")

    summary = {
        "wright_max_rel_error": m["wright_max_rel_error"],
        "tlm_critical_rate_rad_s": m["tlm_critical_rate_rad_s"],
        "tlm_critical_rate_closed_form_rad_s": m["tlm_critical_rate_closed_form_rad_s"],
        "tlm_critical_rate_rel_error": m["tlm_critical_rate_rel_error"],
        "free_hub_max_rel_error": m["free_hub_max_rel_error"],
        "damping_ratio_max_abs_error": m["damping_ratio_max_abs_error"],
        "arm": a,
        "arm_step_bound": step_bound,
        "campbell_smallest_mac": min(c["ccm"]["smallest_mac"], c["tlm"]["smallest_mac"]),
        "cost": k,
        "goals_met": m["goals_met"],
    }
    publish(out, L, "modal_analysis", summary)
    print(f"modal: report section appended; Wright {m['wright_max_rel_error']:.1e}, TLM critical "
          f"rate {m['tlm_critical_rate_rel_error']:.1e}, free hub {m['free_hub_max_rel_error']:.1e},"
          f" damping {m['damping_ratio_max_abs_error']:.1e}, linearization "
          f"{k['linearization_cost_in_rhs']:.0f} RHS, speed-up {k['speedup_over_simulation']:.0f}x")


if __name__ == "__main__":
    main()
