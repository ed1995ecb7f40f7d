#!/usr/bin/env python3
"""Figure and report section for non-uniform sections.

Reads OUT/nonuniform.json (nonuniform_validation), writes
OUT/figures/fig_nonuniform_convergence.png, appends the "Non-uniform sections"
section to OUT/report.md and adds "nonuniform" to OUT/summary.json.

Usage: make_nonuniform.py OUT
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from reportlib import publish  # noqa: E402


def order(rows, key, k=0):
    """Observed order between the last two meshes (error ~ h^p)."""
    a, b = rows[-2], rows[-1]
    ea, eb = a[key][k] if isinstance(a[key], list) else a[key], \
        b[key][k] if isinstance(b[key], list) else b[key]
    return math.log(ea / eb) / math.log(b["n"] / a["n"])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "nonuniform.json")) as f:
        d = json.load(f)
    st, tp, bl = d["stepped"], d["tapered"], d["blade"]
    inside = st["inside"]["meshes"]
    still = [r for r in tp["frequencies"] if r["lambda"] == 0 and r["family"] == "flap"]
    spin10 = [r for r in tp["frequencies"] if r["lambda"] == 10 and r["family"] == "flap"]

    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
    n = [r["n"] for r in st["meshes"]]
    for k, c in enumerate(["tab:blue", "tab:green", "tab:red"]):
        ax[0].loglog(n, [r["error"][k] for r in st["meshes"]], "o-", color=c,
                     label=f"mode {k + 1}, step on a node")
    ni = [r["n"] for r in inside]
    ax[0].loglog(ni, [r["error_inside"][0] for r in inside], "s--", color="tab:gray",
                 label="mode 1, step inside an element")
    ax[0].loglog(ni, [r["error_graded"][0] for r in inside], "^:", color="k",
                 label="mode 1, mesh follows the table")
    ax[0].set_title("stepped beam vs closed form")
    ax[1].set_title("tapered beam vs shooting (flap)")
    for k, c in enumerate(["tab:blue", "tab:green", "tab:red"]):
        ax[1].loglog([r["n"] for r in still], [r["error"][k] for r in still], "o-", color=c,
                     label=f"mode {k + 1}, still")
        ax[1].loglog([r["n"] for r in spin10], [r["error"][k] for r in spin10], "x--", color=c,
                     label=f"mode {k + 1}, " + r"$\lambda$ = 10")
    ss = tp["static"]["meshes"]
    ax[1].loglog([r["n"] for r in ss], [r["error"] for r in ss], "k^:", label="static tip deflection")
    for a in ax[:2]:
        a.set_xlabel("elements n")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    ax[0].set_ylabel("relative error")
    # The example blade's table.
    x, rho, EIy, EIz = [], [], [], []
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples",
                           "data", "blade.csv")) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if not line or line.startswith("x"):
                continue
            v = [float(c) for c in line.split(",")]
            x.append(v[0])
            rho.append(v[1])
            EIz.append(v[2])
            EIy.append(v[3])
    a = ax[2]
    a.semilogy(x, EIy, "-", color="tab:red", label="flap EI$_y$ [N m$^2$]")
    a.semilogy(x, EIz, "-", color="tab:blue", label="lag EI$_z$ [N m$^2$]")
    a.set_xlabel("x [m]")
    a2 = a.twinx()
    a2.plot(x, rho, "k--", label=r"$\rho$ [kg/m]")
    a2.set_ylabel(r"$\rho$ [kg/m]")
    a.set_title("example blade table (examples/data/blade.csv)")
    a.legend(fontsize=7, loc="upper right")
    a2.legend(fontsize=7, loc="center right")
    a.grid(alpha=0.3)
    fig.suptitle("Non-uniform sections: mesh convergence and the example table")
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fig_nonuniform_convergence.png"), dpi=110)
    plt.close(fig)

    def e3(v):
        return " / ".join(f"{x:.1e}" for x in v)

    L = ["", "## Non-uniform sections", ""]
    L.append(
        "Section properties may vary along the beam (`flexbeam::SectionProfile`: a table read "
        "from CSV, steps, or a function of x). Every element integral is cut at the table's "
        "stations as well as at the nodes and integrated with 5-point Gauss on each piece: "
        "exact for the linear interpolation of a table (and for a cubic EI). References are "
        "independent of the finite elements: the closed-form frequency equation of a beam of "
        "two uniform parts (Krylov-Duncan transfer matrices) and a shooting solution of "
        "(EI w'')'' - (N w')' - c rho Omega^2 w = rho omega^2 w, with N(x) the centrifugal "
        "tension of rho(x) (tests/reference/NonUniformCantilever.h).\n")
    L.append(
        "**Stepped beam** (two uniform parts on [0, L/2] and [L/2, L], the tip part 5 times "
        "softer and 2.5 times lighter): relative errors of the first three frequencies against "
        "the closed form.\n")
    L.append("| n | mode 1 | mode 2 | mode 3 |")
    L.append("|---|---|---|---|")
    for r in st["meshes"]:
        L.append(f"| {r['n']} | " + " | ".join(f"{x:.2e}" for x in r["error"]) + " |")
    L.append("")
    orders = " / ".join(f"{order(st['meshes'], 'error', k):.2f}" for k in range(3))
    L.append(
        f"Observed order between the two finest meshes: {orders}, the fourth "
        "order of a uniform beam, because the step falls on a node. Spinning (hub radius 0.1 L, "
        "n = 16) against the shooting solution:\n")
    L.append("| lambda | family | errors modes 1 / 2 / 3 |")
    L.append("|---|---|---|")
    for r in st["spinning"]:
        L.append(f"| {r['lambda']:g} | {r['family']} | {e3(r['error'])} |")
    L.append("")
    L.append(
        "**A step inside an element** (at 0.53 L) is integrated exactly, but the element's "
        "cubic cannot follow the jump of the curvature there (the moment is continuous, EI "
        "jumps): the frequencies then converge at first order only. A mesh with a node at "
        "every station (`SectionProfile::meshFollowingBreaks`) restores the fourth order:\n")
    L.append("| n | mode 1, step inside an element | mode 1, mesh follows the table |")
    L.append("|---|---|---|")
    for r in inside:
        L.append(f"| {r['n']} | {r['error_inside'][0]:.2e} | {r['error_graded'][0]:.2e} |")
    L.append("")
    p_inside = math.log(inside[0]["error_inside"][0] / inside[-1]["error_inside"][0]) / \
        math.log(inside[-1]["n"] / inside[0]["n"])
    L.append(
        f"Over the whole refinement the step inside an element converges at order "
        f"{p_inside:.2f} (single ratios scatter with the step's place in its element), the "
        f"graded mesh at {order(inside, 'error_graded'):.2f}.\n")
    L.append(
        f"**Depth-tapered cantilever** (rho A ~ u, EA ~ u, EI ~ u^3, u = 1 - {tp['c']:g} x/L; "
        "a cubic EI, which the quadrature integrates exactly). Static tip deflection under a "
        "tip force against P int (L - x)^2 / EI dx in closed form:\n")
    L.append("| n | " + " | ".join(str(r["n"]) for r in ss) + " |")
    L.append("|---|" + "---|" * len(ss))
    L.append("| rel. error | " + " | ".join(f"{r['error']:.2e}" for r in ss) + " |")
    L.append("")
    L.append(
        "First three frequencies at n = 16 against the shooting solution, still and spinning "
        "(lambda = Omega L^2 sqrt(rho0 / EI0) with the root's values, hub radius 0.1 L), beside "
        "the uniform beam's own error on the same mesh and at the same lambda:\n")
    L.append("| lambda | family | tapered: errors modes 1 / 2 / 3 | uniform beam |")
    L.append("|---|---|---|---|")
    for r in tp["frequencies"]:
        if r["n"] == 16:
            L.append(f"| {r['lambda']:g} | {r['family']} | {e3(r['error'])} | "
                     f"{e3(r['uniform_error_n16'])} |")
    L.append("")
    L.append(
        f"Worst relative error at n = 16 over the three modes, still and spinning: stepped "
        f"{st['max_rel_error_n16']:.1e}, tapered {tp['max_rel_error_n16']:.1e} (tolerance "
        f"{d['tolerance']:.0e}): the non-uniform beams are converged as far as the uniform one "
        "on the same mesh.\n")
    bm = bl["meshes"]
    L.append(
        "**The example blade** (`examples/data/blade.csv`: a root fitting, a step, then a "
        "linear taper; `examples/tapered_blade`), on meshes that follow its table: first three "
        "flap / lag frequencies at rest, rad/s:\n")
    L.append("| n | flap | lag |")
    L.append("|---|---|---|")
    for r in bm:
        L.append(f"| {r['n']} | {' / '.join(f'{x:.4f}' for x in r['flap'])} | "
                 f"{' / '.join(f'{x:.4f}' for x in r['lag'])} |")
    L.append("")
    L.append("![non-uniform convergence](figures/fig_nonuniform_convergence.png)\n")
    publish(out, L, "nonuniform", {
        "stepped_max_rel_error": st["max_rel_error_n16"],
        "tapered_max_rel_error": tp["max_rel_error_n16"],
        "stepped_order": min(order(st["meshes"], "error", k) for k in range(3)),
        "step_inside_element_order": p_inside,
        "graded_mesh_order": order(inside, "error_graded"),
        "tapered_static_error_n16": next(r["error"] for r in ss if r["n"] == 16),
        "tolerance": d["tolerance"],
        "failures": d["failures"],
    })
    print(f"nonuniform: report section appended; stepped {st['max_rel_error_n16']:.1e}, "
          f"tapered {tp['max_rel_error_n16']:.1e} at n = 16")


if __name__ == "__main__":
    main()
