#!/usr/bin/env python3
"""Figures and report section for 3-D beams.

Reads what beam3d_validation wrote into OUT (beam3d.json, data/beam3d_*.csv),
writes OUT/figures/fig_3d_*.png, appends the "3-D beams" section to
OUT/report.md and adds "beam3d" to OUT/summary.json.

Usage: make_beam3d.py OUT
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from reportlib import load_csv, publish  # noqa: E402


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "beam3d.json")) as f:
        b = json.load(f)
    fr = b["frequencies"]
    rows = fr["rows"]
    T = [r["T"] for r in rows]

    # Figure 1: frequencies against spin.
    fig, ax = plt.subplots(1, 3, figsize=(12, 4.2))
    for k in range(3):
        a = ax[k]
        a.plot(T, [r["published"][k] for r in rows], "ko", ms=6, mfc="none",
               label="flap, Wright et al. (1982)")
        a.plot(T, [r["flap"][k] for r in rows], "-", color="tab:red",
               label=f"flap, flexbeam CCM (n = {fr['n']})")
        a.plot(T, [r["lag_published"][k] for r in rows], "ks", ms=5, mfc="none",
               label="lag, sqrt(flap$^2$ - T$^2$) of the table")
        a.plot(T, [r["lag"][k] for r in rows], "--", color="tab:blue", label="lag, flexbeam CCM")
        a.plot(T, [r["tlm_flap"][k] for r in rows], ":", color="tab:gray", lw=2,
               label="flap, flexbeam TLM")
        a.set_title(f"mode {k + 1}")
        a.set_xlabel(r"T = $\Omega\sqrt{\rho L^4/EI}$")
        a.grid(alpha=0.3)
    ax[0].set_ylabel(r"$\lambda = \omega\sqrt{\rho L^4/EI}$")
    ax[0].legend(fontsize=7)
    fig.suptitle("Rotating cantilever: flapwise (out of plane) and lead-lag (in plane) frequencies")
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_3d_frequencies.png"), dpi=110)
    plt.close(fig)

    # Figure 2: spin-up droop.
    d = b["droop"]
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    colors = ["tab:gray", "tab:blue", "tab:green", "tab:red"]
    ccm = [r for r in d["runs"] if r["model"] == "CCM"]
    tlm = [r for r in d["runs"] if r["model"] == "TLM"]
    for i, r in enumerate(ccm):
        c = load_csv(os.path.join(out, "data", f"beam3d_droop_{r['key']}.csv"))
        ax[0].plot(c["t"], c["omega"], color=colors[i % 4])
        ax[1].plot(c["t"], [1e3 * v for v in c["flap"]], color=colors[i % 4],
                   label=f"CCM, $\\Omega$ = {r['Omega']:.0f} rad/s")
        ax[1].axhline(1e3 * r["ode"], color=colors[i % 4], ls=":", lw=1)
    for i, r in enumerate(tlm):
        c = load_csv(os.path.join(out, "data", f"beam3d_droop_{r['key']}.csv"))
        ax[1].plot(c["t"], [1e3 * v for v in c["flap"]], "--", color=colors[i % 4], lw=1,
                   label=f"TLM, $\\Omega$ = {r['Omega']:.0f} rad/s" if i == len(tlm) - 1 else None)
    ax[0].set_ylabel(r"hub rate $\Omega$ [rad/s]")
    ax[1].set_ylabel("out-of-plane tip deflection [mm]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend(fontsize=8, loc="lower right")
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].set_title("Blade spun up under gravity along the spin axis")
    ax[1].set_title("dotted: static solution of the rotating cantilever's equation", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_3d_droop.png"), dpi=110)
    plt.close(fig)

    # Report section.
    L = ["", "## 3-D beams: bending in both planes and torsion", ""]
    L.append(
        "A uniform cantilever rotating about an axis normal to it (F's z axis), modelled with "
        "flexbeam's out-of-plane bending on (`BeamOptions::outOfPlaneBending`): its flapwise "
        "frequencies (out of the plane of rotation, w3) against the table of Wright, Smith, "
        "Thresher & Wang, *J. Appl. Mech.* 49 (1982) 197-202 (the same values in Hodges & "
        "Rutkowski, *AIAA J.* 19 (1981)), and against our own shooting solution of the "
        "differential equation EI w'''' - (T w')' = rho omega^2 w "
        "(`tests/reference/RotatingCantilever.h`, no finite elements). The lead-lag (in-plane, "
        "w2) frequencies of the second-order theory are sqrt(lambda_flap^2 - T^2). Frequencies "
        "come from the linearized equations of motion (finite differences of "
        "`BeamModel::evaluate()` at a steady spin).\n")
    L.append(f"| T | published lambda_1..3 | shooting ODE | flexbeam flap (n = {fr['n']}) | "
             "flexbeam lag | TLM flap |")
    L.append("|---|---|---|---|---|---|")
    fmt = lambda v: " / ".join(f"{x:.4f}" for x in v)  # noqa: E731
    for r in rows:
        L.append(f"| {r['T']:g} | {fmt(r['published'])} | {fmt(r['ode'])} | {fmt(r['flap'])} | "
                 f"{fmt(r['lag'])} | {fmt(r['tlm_flap'])} |")
    L.append("")
    L.append(
        f"Worst relative difference to the table over the three modes and ten speeds: flap "
        f"{fr['worst_flap']:.1e}, lag {fr['worst_lag']:.1e} (the FE mesh, third mode); our "
        f"shooting solution agrees with the table to {fr['worst_ode']:.1e} (its 4 decimals). "
        "The TLM's flap frequencies do not change with speed: without the foreshortening it "
        "misses the centrifugal stiffening out of plane entirely (in plane it softens, "
        "section 4.2 of the paper).\n")
    L.append("![3-D frequencies](figures/fig_3d_frequencies.png)\n")
    L.append("With a hub radius delta = r/L and a tip mass mu = m_t/(rho L) at T = 6 (shooting "
             "solution only; no published table used):\n")
    L.append("| delta | mu | shooting ODE | flexbeam flap | max rel. error (flap and lag) |")
    L.append("|---|---|---|---|---|")
    for h in b["hub"]:
        L.append(f"| {h['delta']:g} | {h['mu']:g} | {fmt(h['ode'])} | {fmt(h['flap'])} | "
                 f"{h['error']:.1e} |")
    L.append("")
    tw = b["torsion"]
    L.append(
        "**Torsion and the propeller moment.** A section spinning at Omega about z_F and twisted "
        "by phi has the rotational energy 1/2 Omega^2 (rho I_z cos^2 phi + rho I_y sin^2 phi): "
        "its twist frequencies rise by omega^2 - omega_0^2 = Omega^2 (rho I_z - rho I_y) / "
        "(rho I_p), every mode alike. flexbeam's twist frequencies of the blade below "
        f"(rad/s, n = {fr['n']}):\n")
    L.append("| Omega [rad/s] | flexbeam | closed form |")
    L.append("|---|---|---|")
    for r in tw:
        L.append(f"| {r['Omega']:g} | {' / '.join(f'{x:.3f}' for x in r['flexbeam'])} | "
                 f"{' / '.join(f'{x:.3f}' for x in r['expected'])} |")
    L.append("")
    L.append(
        f"**Spin-up under gravity.** A blade (L = {d['L']} m, rho = 1 kg/m, flap EI_y = 500 N m^2, "
        "lag EI_z = 2000 N m^2, root radius 0.2 m, tip mass 0.5 kg, "
        f"{d['elements']} elements, mass-proportional damping 4/s) on a hub spun up in Simbody "
        f"(Kane's profile, {d['spin_up_s']:g} s, then held {d['hold_s']:g} s) about the vertical, "
        "with gravity along the spin axis: it droops out of its plane of rotation and the "
        "centrifugal tension lifts it. The droop at the end (mean of the last 0.5 s) against "
        "the static solution of EI w'''' - (T w')' = -rho g (shooting):\n")
    L.append("| Omega [rad/s] | CCM droop [m] | static ODE [m] | CCM error | CCM steady solve: error, wall | TLM droop [m] | TLM steady solve |")
    L.append("|---|---|---|---|---|---|---|")
    for c in ccm:
        t_ = next(r for r in tlm if r["Omega"] == c["Omega"])
        tlm_text = (f"{t_['droop']:.6f}" if not t_.get("diverged") else
                    f"diverged at t = {t_['end_time_s']:.2f} s")
        tlm_steady = (f"{t_['steady_droop']:.6f}, "
                      + ("stable" if t_["steady_stable"] else
                         f"**unstable** (lambda_min {t_['steady_lambda_min']:.4g} 1/s^2)"))
        L.append(f"| {c['Omega']:g} | {c['droop']:.6f} | {c['ode']:.6f} | "
                 f"{c['droop'] / c['ode'] - 1:+.1e} | {c['steady_droop'] / c['ode'] - 1:+.1e}, "
                 f"{1000 * c['steady_wall_s']:.0f} ms | {tlm_text} | {tlm_steady} |")
    L.append("")
    spin_wall = [r["wall_s"] for r in ccm]
    steady_wall = [r["steady_wall_s"] for r in ccm]
    L.append(
        "The steady state can also be solved directly (`BeamSubsystem::solveSteadyState`: the "
        "hub held at Omega by `Motion::Steady`, the beam's accelerations driven to zero by the "
        "static solve's continuation): the CCM droop to "
        f"{d['worst_ccm_steady']:.1e} of the ODE (the mesh's own error), in "
        f"{1000 * min(steady_wall):.0f}-{1000 * max(steady_wall):.0f} ms against "
        f"{min(spin_wall):.1f}-{max(spin_wall):.1f} s for a spin-up simulation (wall times of this "
        "run, side by side). Its stability is the TLM's divergence seen without simulating: "
        "above the TLM's critical rate the steady state is reported unstable (the in-plane "
        "mode's omega^2 - Omega^2 < 0), where the simulation diverges.\n")
    gone = [r for r in tlm if r.get("diverged")]
    gone_rates = ", ".join(f"{r['Omega']:g}" for r in gone)
    L.append(
        f"The CCM follows the stiffening to {d['worst_ccm']:.1e}; the TLM droops as much as at "
        "rest wherever it stays bounded"
        + ("" if not gone else
           f", and at {gone_rates} "
           "rad/s it diverges (the divergence stop's message: "
           f"\"{gone[0]['diverged']}\"). Until the histories were taken with the recorder, "
           "this run's divergence stop went unnoticed: the driver kept reading the stopped "
           "state and reported its droop")
        + ".\n")
    L.append("![spin-up droop](figures/fig_3d_droop.png)\n")
    publish(out, L, "beam3d", {
        "worst_flap_vs_wright": fr["worst_flap"],
        "worst_lag_vs_wright": fr["worst_lag"],
        "worst_shooting_vs_wright": fr["worst_ode"],
        "worst_hub_tip_vs_shooting": max(h["error"] for h in b["hub"]),
        "worst_ccm_droop": d["worst_ccm"],
        "worst_ccm_steady_droop": d["worst_ccm_steady"],
        "failures": b["failures"],
    })
    print(f"beam3d: report section appended; flap vs Wright et al. {fr['worst_flap']:.1e}, "
          f"lag {fr['worst_lag']:.1e}, spin-up droop {d['worst_ccm']:.1e}")


if __name__ == "__main__":
    main()
