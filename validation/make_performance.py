#!/usr/bin/env python3
"""Merges bench_rhs's Google Benchmark JSON and performance's runs into
OUT/performance.json, draws OUT/figures/perf_*.png and writes
OUT/performance.md. Usage: make_performance.py OUT
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def ns(b):
    """A benchmark's time per iteration [ns] (real time: this machine's, as
    loaded as it was)."""
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b["real_time"] * scale


def paired(B, name):
    """A ratio of costs the README checks, from bench_rhs's Paired/<name>: the
    models' right-hand sides in alternating blocks, CPU time, the median over
    the rounds of the ratio per round, which a load on the machine cannot
    move (the ratio of two separate benchmarks' real times, taken at other
    moments of the run, is what a load moves)."""
    b = B.get("Paired/" + name)
    if b is None:
        sys.exit(f"make_performance: bench_rhs.json has no Paired/{name} (bench_rhs of this build "
                 "measures every checked ratio as a Paired benchmark)")
    return b["figure"]


def bench_name(b):
    """A benchmark's name without the settings Google Benchmark appends
    (Paired/x/min_time:0.300/repeats:1 -> Paired/x)."""
    return "/".join(p for p in b["name"].split("/")
                    if not p.startswith(("min_time:", "repeats:", "iterations:")))


def outcome(r):
    msg = " ".join(r["message"].split())
    if r.get("failed"):
        return "FAILED: " + msg[:140]
    if r.get("diverged"):
        return "diverged: " + msg[:140]
    return "ok"


def sweeps_entry(out):
    """performance.json "sweeps" from validation/slurm/measure_sweeps.sh's
    files: thread scaling of a 32-case sweep, the sweep machinery's overhead
    per case, and the same sweep as a local Slurm job array."""
    paths = [os.path.join(out, f"sweep_threads{t}.json") for t in (1, 2)]
    if not all(os.path.exists(p) for p in paths):
        return None
    t1, t2 = (json.load(open(p)) for p in paths)
    n = len(t1["records"])
    case_sum = sum(r["wall_s"] for r in t1["records"])
    same = [r["values"] for r in t1["records"]] == [r["values"] for r in t2["records"]]
    e = {"cases": n, "wall_1_thread_s": t1["wall_s"], "wall_2_threads_s": t2["wall_s"],
         "speedup_2_threads": t1["wall_s"] / t2["wall_s"],
         "mean_case_s": case_sum / n,
         # On one thread the sweep's wall time is the cases' own plus the
         # machinery's (pool, records, progress): the difference per case.
         "overhead_per_case_s": (t1["wall_s"] - case_sum) / n,
         "overhead_fraction_of_case": (t1["wall_s"] - case_sum) / case_sum,
         "results_identical_1_and_2_threads": same,
         "target_overhead_fraction": 0.01}
    sp = os.path.join(out, "sweep_slurm.json")
    if os.path.exists(sp):
        sl = json.load(open(sp))
        if "wall_s" in sl:
            sl["over_2_threads"] = sl["wall_s"] / t2["wall_s"]
            # What the scheduler adds to the slowest shard's own run: the
            # fixed cost of the job array and its dependent merge job.
            sl["scheduler_overhead_s"] = sl["wall_s"] - max(sl["shard_wall_s"])
        e["slurm"] = sl
    return e


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "build/validation"
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    with open(os.path.join(out, "bench_rhs.json")) as f:
        bench = json.load(f)
    with open(os.path.join(out, "performance_runs.json")) as f:
        runs = json.load(f, strict=False)
    B = {bench_name(b): b for b in bench["benchmarks"]
         if b.get("run_type", "iteration") == "iteration"}

    # ---------------------------------------------------------------- 1. RHS
    n_list = sorted(int(k.split("/")[1]) for k in B if k.startswith("RealizeAcceleration/"))
    t_rhs = [ns(B[f"RealizeAcceleration/{n}"]) for n in n_list]
    t_eval = [ns(B[f"BeamEvaluate/{n}"]) for n in n_list]
    calc = ns(B["CalcAcceleration"])
    rigid = ns(B["RigidOnly"])
    big = [(n, t) for n, t in zip(n_list, t_rhs) if n >= 16]
    exponent = float(np.polyfit(np.log([n for n, _ in big]), np.log([t for _, t in big]), 1)[0])
    t16 = t_rhs[n_list.index(16)]
    t512 = t_rhs[n_list.index(512)]
    standalone16 = ns(B["Standalone/16"])
    # Without constraints a realization makes one calcAcceleration call (A0)
    # and forms Phi = J M^-1 J^T; what is neither beam nor bare rigid hub is
    # the coupling and the subsystem's bookkeeping.
    coupling16 = t16 - t_eval[n_list.index(16)] - rigid
    rest16 = rigid
    features = {k.split("/")[1]: ns(v) for k, v in B.items() if k.startswith("Feature/")}
    chain = {int(k.split("/")[1]): ns(v) for k, v in B.items() if k.startswith("Chain/")}
    # Carrying a body: tip mass (0) vs carried body on Planar (1) / Free (2).
    carried = {}
    for k, v in B.items():
        if k.startswith("Carried/"):
            _, c, modes = k.split("/")
            carried[(int(c), int(modes))] = ns(v)
    carried_ratio = {}
    for (c, m) in carried:
        if c > 0 and (0, m) in carried:
            name = f"{'planar' if c == 1 else 'free'}_{'fe_n16' if m == 0 else f'modal_k{m}'}"
            carried_ratio[name] = paired(B, "carried_over_tip_mass_" + name)
    three_links = ns(B["ThreeLinkChain"]) if "ThreeLinkChain" in B else None

    # ------------------------------------------------------------ 2. frontier
    frontier = []
    for r in runs["runs"]:
        if not r["group"].startswith("frontier_ex"):
            continue
        frontier.append({
            "case": "example4.1_mt0.015" if r["group"] == "frontier_ex1" else "example4.2_ccm_damped",
            "model": r.get("model"), "variant": r["key"], "n": int(r["n"]),
            "k": int(r["k"]) if "k" in r else None, "integrator": r["integrator"],
            "accuracy": float(r["accuracy"]), "wall_s": r["wall_s"], "steps": r["steps"],
            "rms_error_m": r.get("rms_error_m"), "failed": r["failed"], "message": r["message"],
        })
    ref = {r["group"]: r for r in runs["runs"] if r["group"].startswith("reference_")}
    # The same flexbeam rows with their histories taken by stepTo per sample
    # (the route before flexbeam::HistoryRecorder), keyed like the frontier.
    before = {("example4.1_mt0.015" if r["group"] == "before_ex1" else "example4.2_ccm_damped",
               r["key"]): r for r in runs["runs"] if r["group"].startswith("before_ex")}

    # ------------------------------------------------------- 2b. histories
    H = runs.get("histories", {})
    side = {h["what"]: h for h in H.get("runs", [])}

    def ratio(h):
        """The recorder's cost over stepTo's: their smallest CPU times of the
        alternating runs (load-proof); the median wall times' ratio where an
        older performance_runs.json has no CPU times."""
        if h and h.get("stepto_cpu_s"):
            return h["recorder_cpu_s"] / h["stepto_cpu_s"]
        return h["recorder_wall_s"] / h["stepto_wall_s"] if h and h.get("stepto_wall_s") else None
    k1 = side.get("modal_k1_acc1e-06")
    k1_loose = side.get("modal_k1_acc0.0001")
    best1 = side.get("best_1pct " + H.get("best_1pct_variant", ""))
    copy_bare = ns(B["StateCopy/0"]) if "StateCopy/0" in B else None
    copy_beam = ns(B["StateCopy/1"]) if "StateCopy/1" in B else None
    copy_empty = ns(B["StateCopy/2"]) if "StateCopy/2" in B else None
    histories = {
        "case": H.get("case"),
        "side_by_side": H.get("runs", []),
        # Example 4.2 modal k = 1 at the frontier row's accuracy (1e-6) and at
        # 1e-4 (the accuracy of the measurement).
        "recorder_over_stepto": ratio(k1),
        "recorder_over_stepto_acc1e-4": ratio(k1_loose),
        "ex42_best_1pct_variant": H.get("best_1pct_variant"),
        "ex42_best_1pct_s": best1["recorder_wall_s"] if best1 else None,
        "ex42_best_1pct_before_s": best1["stepto_wall_s"] if best1 else None,
        "state_copy_ns": {"bare_hub": copy_bare, "hub_beam_n16": copy_beam,
                          "hub_empty_beam_subsystem": copy_empty},
        "state_copy_ratio": paired(B, "state_copy_ratio")
        if copy_bare and copy_beam else None,
        "targets": {"recorder_over_stepto": 0.2, "ex42_best_1pct_s": 0.030,
                    "state_copy_ratio": 1.25},
    }

    # ------------------------------------------------------------- 3. spin
    spin = [r for r in runs["runs"] if r["group"] == "spin"]
    w1 = runs["omega1_rad_s"]
    tlm = sorted((float(r["rate_over_omega1"]), r) for r in spin if r["model"] == "TLM")
    ccm = sorted((float(r["rate_over_omega1"]), r) for r in spin if r["model"] == "CCM")
    unstable = [x for x, r in tlm if r["diverged"] or r["failed"]]
    stable = [x for x, r in tlm if not (r["diverged"] or r["failed"])]
    crit_hi = min(unstable) if unstable else None
    crit_lo = max([x for x in stable if crit_hi is None or x < crit_hi], default=None)
    tlm_critical = (0.5 * (crit_lo + crit_hi) * w1) if (crit_lo and crit_hi) else None
    ccm_bounded = all(not (r["diverged"] or r["failed"]) for _, r in ccm)

    drift = [{"integrator": r["integrator"], "accuracy": float(r["accuracy"]),
              "rel_drift": r.get("rel_drift"), "max_rel_drift": r.get("max_rel_drift"),
              "wall_s": r["wall_s"], "steps": r["steps"], "failed": r["failed"],
              "diverged": r["diverged"], "message": r["message"], "periods": int(r["periods"])}
             for r in runs["runs"] if r["group"] == "drift"]
    stiff = [{"EA_over_EI": float(r["EA_over_EI"]), "integrator": r["integrator"],
              "wall_s": r["wall_s"], "steps": r["steps"], "failed": r["failed"],
              "diverged": r["diverged"], "message": r["message"], "duration_s": r["duration_s"],
              "end_time_s": r["end_time_s"]}
             for r in runs["runs"] if r["group"] == "stiff"]
    slender = [{"variant": r["key"], "wall_s": r["wall_s"], "steps": r["steps"],
                "omega_max_rad_s": float(r["omega_max_rad_s"]) if "omega_max_rad_s" in r else None,
                "duration_s": r["duration_s"], "end_time_s": r["end_time_s"],
                "failed": r["failed"], "diverged": r["diverged"], "message": r["message"],
                "rel_drift": r.get("rel_drift"), "max_rel_drift": r.get("max_rel_drift")}
               for r in runs["runs"] if r["group"] == "slender"]

    perf = {
        # How the checked ratios were measured (bench_rhs Paired/<figure>).
        "paired": {k.split("/", 1)[1]: {"figure": v["figure"], "rounds": int(v["rounds"])}
                   for k, v in B.items() if k.startswith("Paired/")},
        "rhs": {"n": n_list, "ns_per_rhs": t_rhs, "beam_eval_ns": t_eval, "exponent": exponent,
                "t512_over_t16": paired(B, "t512_over_t16"),
                "embedded_over_standalone_n16": t16 / standalone16,
                # Issue targets: flexbeam's added cost (embedded realization
                # minus the rigid system's alone) over the beam evaluation,
                # target <= 1.3; a 3-mode beam over the bare hub, target <= 1.6.
                # Measurements (their targets are retired: the extra
                # forward-dynamics pass for A0 is inherent in a force
                # subsystem whose reaction depends on the hub's acceleration).
                "added_over_beam_n16": paired(B, "added_over_beam_n16"),
                "modal_k3_over_bare_hub": paired(B, "modal_k3_over_bare_hub")
                if "modal_k3" in features else None,
                "split_n16_ns": {"beam_evaluation": t_eval[n_list.index(16)],
                                 "coupling_and_bookkeeping": coupling16,
                                 "rigid_hub_realization": rest16},
                "calcAcceleration_ns": calc, "rigid_hub_only_ns": rigid,
                "features_n16_ns": features, "chain_ns": chain,
                "carried_ns": {f"carrier{c}_modes{m}": v for (c, m), v in carried.items()},
                "carried_over_tip_mass": carried_ratio,
                "three_flexible_links_ns": three_links,
                # side by side in one run: the ratio holds when the machine's
                # speed does not (the absolute time moved 74 -> 117 us).
                "three_flexible_links_over_one_beam_n16":
                    paired(B, "three_flexible_links_over_one_beam_n16")
                    if three_links and "ccm_base" in features else None},
        # Large deflection: the n = 16 beam in k floating frames over the
        # same beam unsplit, side by side (target <= 2 for k = 4).
        # Non-uniform sections: the n = 16 beam with a tapered table over the
        # uniform one, side by side (target <= 1.05): the variation is paid
        # when the operators are assembled, not per right-hand side.
        "nonuniform": {
            "nonuniform_over_uniform_n16": paired(B, "nonuniform_over_uniform_n16")
            if "NonUniform/1" in B else None,
            "evaluate_nonuniform_over_uniform_n16": paired(B, "evaluate_nonuniform_over_uniform_n16")
            if "NonUniformEvaluate/1" in B else None,
            "ns": {k: ns(B[k]) for k in ("NonUniform/0", "NonUniform/1", "NonUniformEvaluate/0",
                                         "NonUniformEvaluate/1") if k in B},
            "target": 1.05},
        "sweeps": sweeps_entry(out),
        "floating_frames": {f"{k}_over_unsplit_n16": features[f"floating_frames_{k}"] /
                            features["ccm_base"]
                            for k in ("k2", "k4", "k4_modal2")
                            if f"floating_frames_{k}" in features and "ccm_base" in features},
        "frontier": frontier,
        "frontier_before_recorder": [
            {"case": c, "variant": v, "wall_s": r["wall_s"], "steps": r["steps"],
             "rms_error_m": r.get("rms_error_m"), "failed": r["failed"]}
            for (c, v), r in sorted(before.items())],
        "histories": histories,
        "reference": runs["reference"],
        "spin_sweep": {"tlm_critical_rad_s": tlm_critical,
                       "tlm_critical_bracket_rad_s": [crit_lo * w1 if crit_lo else None,
                                                      crit_hi * w1 if crit_hi else None],
                       "tlm_critical_theory_rad_s": w1, "ccm_bounded_all": ccm_bounded,
                       "runs": [{"model": r["model"], "rate_over_omega1": x,
                                 "max_abs_tip_m": r["max_abs_tip_m"],
                                 "diverged": r["diverged"] or r["failed"],
                                 "message": r["message"]} for x, r in tlm + ccm]},
        "energy_drift": drift, "stiff": stiff, "slender": slender,
    }
    # The modal analysis's cost, measured side by side by modal_validation
    # (an earlier step of run.sh): linearization against its own right-hand
    # side, a frequency against a simulation, a Campbell diagram.
    modal_path = os.path.join(out, "modal.json")
    if os.path.exists(modal_path):
        with open(modal_path) as f:
            perf["modal_analysis"] = json.load(f)["cost"]
    with open(os.path.join(out, "performance.json"), "w") as f:
        json.dump(perf, f, indent=1)

    # ---------------------------------------------------------------- figures
    plt.figure(figsize=(6.5, 4.2))
    plt.loglog(n_list, [t / 1e3 for t in t_rhs], "o-", label="realize to Acceleration (Simbody, 1 beam)")
    plt.loglog(n_list, [t / 1e3 for t in t_eval], "s--", label="beam evaluation alone")
    plt.loglog(n_list, [t_rhs[0] / 1e3 * n / n_list[0] for n in n_list], "k:", lw=0.8, label="linear")
    plt.xlabel("elements n")
    plt.ylabel("time per right-hand side [us]")
    plt.title(f"Cost per right-hand side (exponent {exponent:.2f} for n >= 16)")
    plt.legend(fontsize=8)
    plt.grid(alpha=0.3, which="both")
    plt.tight_layout()
    plt.savefig(os.path.join(figdir, "perf_rhs_scaling.png"), dpi=120)
    plt.close()

    colors = {"mesh": "C0", "accuracy": "C1", "integrator": "C2", "axial": "C3",
              "modal": "C4", "chain": "C5", "rfe": "C6"}
    labels = {"chain": "first-order rigid chain (hinge at each segment start; no flexbeam)",
              "rfe": "rigid-finite-element chain (Wittbrodt; no flexbeam)"}

    def family(v):
        if v.startswith("chain"):
            return "chain"
        if v.startswith("rfe"):
            return "rfe"
        if v.startswith("modal"):
            return "modal"
        if "axial" in v:
            return "axial"
        if "_acc" in v:
            return "accuracy"
        if v.startswith("n4_"):
            return "integrator"
        return "mesh"

    for case, title in (("example4.2_ccm_damped", "Example 4.2 (CCM, damped, 20 s)"),
                        ("example4.1_mt0.015", "Example 4.1 (m_t = 0.015 kg, 1 s)")):
        plt.figure(figsize=(7.5, 5))
        pts = [r for r in frontier if r["case"] == case and r["rms_error_m"] is not None]
        for fam in colors:
            sel = [r for r in pts if family(r["variant"]) == fam]
            if sel:
                plt.loglog([r["wall_s"] for r in sel], [r["rms_error_m"] for r in sel], "o",
                           color=colors[fam], label=labels.get(fam, fam))
                for r in sel:
                    plt.annotate(r["variant"], (r["wall_s"], r["rms_error_m"]), fontsize=6,
                                 textcoords="offset points", xytext=(3, 3))
        plt.xlabel("wall time [s]")
        plt.ylabel("RMS tip-deflection error vs reference [m]")
        plt.title(f"Speed-accuracy frontier: {title}")
        plt.legend(fontsize=7)
        plt.grid(alpha=0.3, which="both")
        plt.tight_layout()
        plt.savefig(os.path.join(figdir, f"perf_frontier_{case.split('_')[0].replace('.', '')}.png"), dpi=120)
        plt.close()

    plt.figure(figsize=(6.5, 4.2))
    for integ in sorted({d["integrator"] for d in drift}):
        sel = sorted((d for d in drift if d["integrator"] == integ and d["max_rel_drift"] is not None),
                     key=lambda d: d["accuracy"])
        if sel:
            plt.loglog([d["accuracy"] for d in sel], [max(d["max_rel_drift"], 1e-17) for d in sel],
                       "o-", label=integ)
    plt.xlabel("integrator accuracy setting")
    plt.ylabel("max relative energy drift")
    plt.title(f"Undamped free hub, {drift[0]['periods'] if drift else 0} periods")
    plt.legend(fontsize=7)
    plt.grid(alpha=0.3, which="both")
    plt.tight_layout()
    plt.savefig(os.path.join(figdir, "perf_energy_drift.png"), dpi=120)
    plt.close()

    plt.figure(figsize=(6.5, 4.2))
    for label, data, style in (("CCM", ccm, "o-"), ("TLM", tlm, "s--")):
        plt.semilogy([x for x, _ in data], [max(r["max_abs_tip_m"], 1e-6) for _, r in data], style,
                     label=label)
    plt.axvline(1.0, color="k", lw=0.8)
    plt.xlabel("prescribed spin rate / first clamped frequency")
    plt.ylabel("max |tip deflection| over 10 periods [m]")
    plt.title("Spin sweep (Example 4.2 beam, n = 4)")
    plt.legend()
    plt.grid(alpha=0.3, which="both")
    plt.tight_layout()
    plt.savefig(os.path.join(figdir, "perf_spin_sweep.png"), dpi=120)
    plt.close()

    # ----------------------------------------------------------------- report
    L = ["# flexbeam performance: cost, speed-accuracy trade-off, stability\n",
         "Produced by `./validation/run.sh` (`validation/bench_rhs.cpp` with Google Benchmark, "
         "`validation/performance.cpp`, this script). All times were measured side by side in one "
         "run on a shared 2-core machine: compare ratios, not absolute values. The ratios the "
         "README checks are measured so that a load on the machine cannot move them: the costs' "
         "ratios by bench_rhs's Paired benchmarks (the models in alternating blocks of ~0.3 ms, "
         "CPU time, the median over the rounds of the ratio per round), the history routes' "
         "ratios from the smallest CPU times of alternating runs. Every wall time is this "
         "machine's, as loaded as it was.\n",
         "## 1. Cost per right-hand side\n",
         "| n | realize to Acceleration [us] | beam evaluation [us] |", "|---|---|---|"]
    for n, a, b in zip(n_list, t_rhs, t_eval):
        L.append(f"| {n} | {a / 1e3:.1f} | {b / 1e3:.1f} |")
    L.append("")
    L.append(f"- Scaling exponent (n >= 16): **{exponent:.2f}** (target: linear); "
             f"t(512)/t(16) = **{perf['rhs']['t512_over_t16']:.1f}** (paired; target <= 40).")
    L.append(f"- Embedded in Simbody / standalone physics core with the hub equation at n = 16: "
             f"**{t16 / standalone16:.2f}** (target <= 2). Split of the embedded cost at n = 16: beam "
             f"evaluation {t_eval[n_list.index(16)] / 1e3:.1f} us; Simbody's own realization of the "
             f"bare hub (no beam) {rest16 / 1e3:.1f} us; the coupling (one calcAcceleration of "
             f"{calc / 1e3:.2f} us for A0, the frame Jacobian and M^-1 for Phi, the 6x6 solve) and the "
             f"subsystem's bookkeeping {coupling16 / 1e3:.1f} us.")
    if t16 / standalone16 > 2:
        s64 = ns(B["Standalone/64"]) if "Standalone/64" in B else None
        s256 = ns(B["Standalone/256"]) if "Standalone/256" in B else None
        tail = ""
        if s64 and s256:
            tail = (f" Measured: {t_rhs[n_list.index(64)] / s64:.2f} at n = 64 and "
                    f"{t_rhs[n_list.index(256)] / s256:.2f} at n = 256.")
        L.append(f"  The ratio misses the target at n = 16: the beam itself costs only "
                 f"{t_eval[n_list.index(16)] / 1e3:.1f} us there, less than Simbody's realization "
                 f"of the bare one-body system. The overhead does not grow with n, so the ratio "
                 f"falls as n grows.{tail}")
    added = perf["rhs"]["added_over_beam_n16"]
    pa = B["Paired/added_over_beam_n16"]
    added_us = (pa["t0_ns"] - pa["t1_ns"]) / 1e3
    k3 = perf["rhs"]["modal_k3_over_bare_hub"] or float("nan")
    L.append(f"- flexbeam's added cost over the beam evaluation at n = 16 (embedded minus the "
             f"bare hub's realization, over BeamModel::evaluate): **{added:.2f}**; a 3-mode beam "
             f"on a pinned hub over the bare hub: **{k3:.2f}** (measurements; their former "
             f"targets 1.3 and 1.6 are retired: the extra forward-dynamics pass for A0 is "
             f"inherent in a force subsystem whose reaction depends on the hub's acceleration). One "
             f"SimbodyMatterSubsystem::calcAcceleration (A0, a second forward-dynamics pass of the "
             f"rigid system) costs {calc / 1e3:.2f} us of the added {added_us:.2f} us (paired); "
             f"the README (Choosing speed or accuracy) has the profile.")
    L.append("\n![rhs scaling](figures/perf_rhs_scaling.png)\n")
    L.append("Per-feature cost at n = 16 (realize to Acceleration):\n")
    L.append("| feature | us | vs CCM base |")
    L.append("|---|---|---|")
    base = features.get("ccm_base", float("nan"))
    for k, v in sorted(features.items(), key=lambda kv: kv[1]):
        L.append(f"| {k} | {v / 1e3:.1f} | {v / base:.2f} |")
    nu = perf["nonuniform"]
    if nu["nonuniform_over_uniform_n16"] is not None:
        r_ = nu["nonuniform_over_uniform_n16"]
        L.append(f"\nA non-uniform section (a tapered table with a step, every station inside an "
                 f"element) at n = 16 over the uniform one, side by side: realize to Acceleration "
                 f"**{r_:.3f}** (target <= 1.05: {'met' if r_ <= 1.05 else 'MISSED'}), the beam "
                 f"evaluation alone {nu['evaluate_nonuniform_over_uniform_n16']:.3f}: the "
                 "operators keep their band, the variation is paid once at assembly.")
    sw = perf["sweeps"]
    if sw:
        L.append(f"\nA sweep of {sw['cases']} cases (`flexbeam::Sweep`, the demonstration cases of "
                 f"tests/SweepDemo.h): 1 thread {sw['wall_1_thread_s']:.2f} s, 2 threads "
                 f"{sw['wall_2_threads_s']:.2f} s (speed-up {sw['speedup_2_threads']:.2f}, results "
                 f"{'identical' if sw['results_identical_1_and_2_threads'] else 'DIFFERENT'}); the "
                 f"machinery costs {1e3 * sw['overhead_per_case_s']:.2f} ms per case, "
                 f"{100 * sw['overhead_fraction_of_case']:.2f} % of a case's "
                 f"{1e3 * sw['mean_case_s']:.0f} ms (target <= 1 %: "
                 f"{'met' if sw['overhead_fraction_of_case'] <= 0.01 else 'MISSED'}).")
        sl = sw.get("slurm")
        if sl and "wall_s" in sl:
            L.append(f"The same sweep as a job array of {sl['tasks']} shards and a merge job on a "
                     f"single-node Slurm cluster started here: {sl['wall_s']:.1f} s "
                     f"({sl['over_2_threads']:.1f}x the 2 threads; the scheduler adds "
                     f"{sl['scheduler_overhead_s']:.1f} s to the slowest shard's own run), "
                     f"merged results {'equal to' if sl['merged_equals_threads'] else 'DIFFERENT from'} "
                     "the threads' bit for bit.")
        elif sl:
            L.append(f"The Slurm measurement was skipped: {sl.get('skipped')}.")
    L.append("\nk beams on the k bodies of a pinned chain (one coupled solve of 6k unknowns):\n")
    L.append("| k | us | per beam |")
    L.append("|---|---|---|")
    for k in sorted(chain):
        L.append(f"| {k} | {chain[k] / 1e3:.1f} | {chain[k] / 1e3 / k:.1f} |")
    L.append("")
    if carried:
        L.append("Carrying a Simbody body (`Beam::carry()`) at the tip of the n = 16 beam, against "
                 "the same beam with the same mass as its built-in tip mass (issue target: at most "
                 "1.5x):\n")
        L.append("| beam | tip mass [us] | carried, Planar [us] | ratio | carried, Free [us] | ratio |")
        L.append("|---|---|---|---|---|---|")
        for m in sorted({m for _, m in carried}):
            name = "FE, n = 16" if m == 0 else f"{m} modes"
            t0, t1, t2 = carried[(0, m)], carried.get((1, m)), carried.get((2, m))
            L.append(f"| {name} | {t0 / 1e3:.1f} | {t1 / 1e3:.1f} | {t1 / t0:.2f} | "
                     f"{t2 / 1e3:.1f} | {t2 / t0:.2f} |")
        if three_links:
            L.append(f"\nThree flexible links (n = 8 each) joined by carried elbows: "
                     f"{three_links / 1e3:.1f} us per right-hand side.")
        L.append("")

    L.append("## 2. Speed-accuracy frontier\n")
    rr = runs["reference"]
    ref_model = (f"flexbeam, the n = {rr['n']} FE beam reduced to its {rr['modes']} lowest "
                 f"clamped modes (quick set: it differs from the FE n = {rr['n']} run by "
                 f"1.8e-8 m RMS in Example 4.2 and 2.5e-9 m in 4.1, 30x and 80x below the "
                 f"smallest errors resolved here; the full set's reference is the FE beam)"
                 if rr.get("modes") else f"flexbeam FE, n = {rr['n']}")
    L.append(f"Error = RMS over time of the tip deflection against a reference run ({ref_model}, "
             f"{rr['integrator']}, accuracy {rr['accuracy']:g}). Runs that crawl stop at their "
             f"budget (quick set: a number of integrator steps, the same on every machine; "
             f"full set: 600 s wall) and are reported as such. The rigid-segment "
             f"chain is the model a Simbody user would build without flexbeam: N rigid segments, "
             f"pins with rotational springs EI/l, lumped masses, drag and mass-proportional "
             f"damping lumped at the segment centres. This common calibration (hinge at the start "
             f"of each segment) is only first-order accurate in 1/N: its static compliance is "
             f"(1 + 3/(2N) + ...) PL^3/3EI, so its frequencies, and over many cycles its phase, "
             f"converge slowly; nothing was tuned to make it better or worse.\n")
    speedups = {}
    for case in ("example4.2_ccm_damped", "example4.1_mt0.015"):
        refkey = "reference_ex2" if case.startswith("example4.2") else "reference_ex1"
        amp = ref[refkey]["max_abs_tip_m"]
        L.append(f"### {case} (reference: max |tip| {amp:.4g} m, {ref[refkey]['wall_s']:.1f} s wall)\n")
        L.append("| variant | model | n / N | k | integrator | accuracy | wall [s] | steps | RMS error [m] | error / max tip |")
        L.append("|---|---|---|---|---|---|---|---|---|---|")
        sel = sorted((r for r in frontier if r["case"] == case), key=lambda r: r["wall_s"])
        for r in sel:
            err = r["rms_error_m"]
            L.append(f"| {r['variant']} | {r['model']} | {r['n']} | {r['k'] or '-'} | {r['integrator']} | "
                     f"{r['accuracy']:g} | {r['wall_s']:.2f} | {r['steps']} | "
                     + (f"{err:.2e} | {100 * err / amp:.3g} % |" if err is not None else
                        f"failed | {r['message'][:80]} |"))
        L.append("")
        # Recommendations: cheapest run within 1 % and 0.01 % of the amplitude.
        for tol in (1e-2, 1e-4):
            ok = [r for r in sel if r["rms_error_m"] is not None and r["rms_error_m"] <= tol * amp]
            if ok:
                best = min(ok, key=lambda r: r["wall_s"])
                L.append(f"- For {100 * tol:g} %: **{best['variant']}** ({best['model']}, "
                         f"{best['integrator']}, accuracy {best['accuracy']:g}) in {best['wall_s']:.2f} s.")
            else:
                L.append(f"- For {100 * tol:g} %: no run of this sweep reaches it.")
        fl = [r for r in sel if r["model"] == "flexbeam" and r["rms_error_m"] is not None]
        for chain_model, chain_name in (("rfe_chain", "Rigid-finite-element chain (Wittbrodt, "
                                         "second order; the fair peer)"),
                                        ("rigid_chain", "First-order rigid chain")):
            ch = [r for r in sel if r["model"] == chain_model and r["rms_error_m"] is not None]
            if not (fl and ch):
                continue
            # Equal accuracy: for each chain run, the fastest flexbeam run at
            # least as accurate.
            pairs = []
            for c in sorted(ch, key=lambda r: r["n"]):
                better = [r for r in fl if r["rms_error_m"] <= c["rms_error_m"]]
                if better:
                    f = min(better, key=lambda r: r["wall_s"])
                    pairs.append(f"m = {c['n']}: {c['rms_error_m']:.2e} m in {c['wall_s']:.2f} s; "
                                 f"flexbeam {f['variant']} {f['rms_error_m']:.2e} m in "
                                 f"{f['wall_s']:.2f} s ({c['wall_s'] / f['wall_s']:.1f}x)")
                else:
                    pairs.append(f"m = {c['n']}: {c['rms_error_m']:.2e} m in {c['wall_s']:.2f} s; "
                                 f"no flexbeam run of this sweep is as accurate")
                speedups.setdefault(case, {}).setdefault(chain_model, []).append(
                    {"m": c["n"], "chain_error_m": c["rms_error_m"], "chain_wall_s": c["wall_s"],
                     "flexbeam_variant": f["variant"] if better else None,
                     "flexbeam_wall_s": f["wall_s"] if better else None})
            L.append(f"- {chain_name} at equal accuracy: " + "; ".join(pairs) + ".")
        L.append(f"\n![frontier](figures/perf_frontier_{case.split('_')[0].replace('.', '')}.png)\n")

    # ---- histories: before/after the recorder
    L.append("## 2b. Histories at the cost of the steps\n")
    L.append("Every history here is taken with flexbeam::HistoryRecorder: the integrator takes its "
             "own steps and the samples are interpolated between them (cubic Hermite of each "
             "channel's value and rate), without a State copy. Before it, every sample ended a "
             "step (TimeStepper::stepTo per sample). Measured side by side in this run:\n")
    h = histories
    for what, label in (("modal_k1_acc1e-06", "the frontier row modal_k1 (RKM 1e-6)"),
                        ("modal_k1_acc0.0001", "modal_k1 at RKM 1e-4 (the issue's setting)")):
        x = side.get(what)
        if x:
            r_ = ratio(x)
            L.append(f"- Example 4.2, 1 mode, 20 s, 2000 samples, {label}: recorder "
                     f"**{x['recorder_wall_s'] * 1e3:.1f} ms** ({x['recorder_steps']} steps) against "
                     f"stepTo per sample {x['stepto_wall_s'] * 1e3:.1f} ms ({x['stepto_steps']} "
                     f"steps): ratio of their smallest CPU times **{r_:.3f}** (target <= 0.2: {'met' if r_ <= 0.2 else 'MISSED'}).")
    if best1:
        L.append(f"- Cheapest run of Example 4.2's frontier within 1 % RMS of the amplitude: "
                 f"**{h['ex42_best_1pct_variant']}**, alone: **{best1['recorder_wall_s'] * 1e3:.1f} ms** "
                 f"(target <= 30 ms: {'met' if best1['recorder_wall_s'] <= 0.030 else 'MISSED'}); the "
                 f"same run with stepTo per sample {best1['stepto_wall_s'] * 1e3:.1f} ms.")
    L.append(f"  ({h['case']}; the frontier's own wall times are taken two runs at a time.)")
    if h.get("state_copy_ratio") is not None:
        sc = h["state_copy_ns"]
        L.append(f"- Copy of a State realized through Acceleration (bench_rhs StateCopy): bare hub "
                 f"{sc['bare_hub'] / 1e3:.1f} us, hub + n = 16 beam {sc['hub_beam_n16'] / 1e3:.1f} us "
                 f"(ratio **{h['state_copy_ratio']:.2f}**, target <= 1.25: "
                 f"{'met' if h['state_copy_ratio'] <= 1.25 else 'MISSED'}); hub + an empty "
                 f"BeamSubsystem {sc['hub_empty_beam_subsystem'] / 1e3:.1f} us: the rest is "
                 f"Simbody's copy of one more subsystem.")
    L.append("")
    L.append("Every flexbeam row of the frontier, before (stepTo per sample) and after (recorder):\n")
    L.append("| case | variant | steps before | steps after | wall before [s] | wall after [s] | "
             "after / before | RMS error before [m] | RMS error after [m] |")
    L.append("|---|---|---|---|---|---|---|---|---|")

    def fmt(e):
        return f"{e:.2e}" if e is not None else "failed"
    for r in sorted((r for r in frontier if r["model"] == "flexbeam"),
                    key=lambda r: (r["case"], r["variant"])):
        b = before.get((r["case"], r["variant"]))
        if not b:
            continue
        L.append(f"| {r['case']} | {r['variant']} | {b['steps']} | {r['steps']} | "
                 f"{b['wall_s']:.3f} | {r['wall_s']:.3f} | "
                 f"{r['wall_s'] / max(b['wall_s'], 1e-9):.2f} | "
                 f"{fmt(b.get('rms_error_m'))} | {fmt(r['rms_error_m'])} |")
    L.append("")
    L.append("## 3. Stability at the extremes\n")
    L.append(f"### Spin sweep\nHub driven at a constant rate (Motion::Steady) for 10 periods of the "
             f"first clamped frequency omega_1 = {w1:.4f} rad/s, from a 0.01 m static tip "
             f"deflection, n = 4.\n")
    L.append("| rate / omega_1 | CCM max abs tip [m] | TLM max abs tip [m] | TLM |")
    L.append("|---|---|---|---|")
    tl = dict(tlm)
    for x, r in ccm:
        t_ = tl.get(x)
        L.append(f"| {x:g} | {r['max_abs_tip_m']:.4g}{' (diverged)' if r['diverged'] or r['failed'] else ''} | "
                 f"{t_['max_abs_tip_m']:.4g} | {'diverged' if (t_['diverged'] or t_['failed']) else 'bounded'} |")
    L.append("")
    L.append(f"- CCM bounded at every rate up to {max(x for x, _ in ccm):g} omega_1: **{ccm_bounded}**.")
    if tlm_critical:
        L.append(f"- TLM critical rate found between {crit_lo * w1:.4f} and {crit_hi * w1:.4f} rad/s "
                 f"(midpoint {tlm_critical:.4f}); theory: the TLM stiffness K - Omega^2 M is "
                 f"singular at Omega = omega_1 = {w1:.4f} rad/s.")
    L.append("\n![spin sweep](figures/perf_spin_sweep.png)\n")
    L.append("### Stiff extreme: axial DOFs, EA/EI up to 1e8 m^-2 (0.5 s, n = 4)\n")
    L.append("| EA/EI [1/m^2] | integrator | steps | wall [s] | outcome |")
    L.append("|---|---|---|---|---|")
    for r in sorted(stiff, key=lambda r: (r["EA_over_EI"], r["integrator"])):
        L.append(f"| {r['EA_over_EI']:g} | {r['integrator']} | {r['steps']} | {r['wall_s']:.2f} | "
                 f"{outcome(r)} |")
    L.append("\n### Slender/flexible extreme\n")
    L.append("| variant | simulated [s] | steps | wall [s] | max rel. energy drift | outcome |")
    L.append("|---|---|---|---|---|---|")
    for r in slender:
        d = r["max_rel_drift"]
        ds = "-" if d is None else f"{d:.2e}"
        L.append(f"| {r['variant']} | {r['end_time_s']:g} of {r['duration_s']:g} | {r['steps']} | "
                 f"{r['wall_s']:.2f} | {ds} | {outcome(r)} |")
    L.append("\nTip-mass ratios m_t/(rho L) = 1e-3, 1, 1e3 (n = 8, 2 s); graded meshes whose "
             "elements shrink by 1e3 from root to tip (n = 64, 256): the smallest element sets the "
             "highest frequency and explicit steps shrink with its square; the same meshes reduced "
             "to 5 modes run at the cost of the modes kept. The m_t/(rho L) = 1e3 case leaves the "
             "small-deformation range (a 1.2 t tip mass on this beam, light hub) and is stopped by "
             "the divergence event, as it should be.\n")
    for r in slender:
        if r["omega_max_rad_s"]:
            L.append(f"- {r['variant']}: highest FE frequency {r['omega_max_rad_s']:.3g} rad/s, so an "
                     f"explicit step of about {3 / r['omega_max_rad_s']:.2g} s "
                     f"({r['omega_max_rad_s'] / 3:.2g} steps per simulated second) for the "
                     f"full FE model; the 5-mode model took {r['steps']} steps for {r['end_time_s']:g} s.")
    L.append("")
    L.append(f"### Long runs: energy drift ({drift[0]['periods'] if drift else 0} periods, "
             f"undamped free hub, Example 4.2 beam reduced to 3 modes)\n")
    L.append("| integrator | accuracy | max rel. drift | final rel. drift | steps | wall [s] | outcome |")
    L.append("|---|---|---|---|---|---|---|")
    for d in sorted(drift, key=lambda d: (d["integrator"], -d["accuracy"])):
        md = "-" if d["max_rel_drift"] is None else f"{d['max_rel_drift']:.2e}"
        fd = "-" if d["rel_drift"] is None else f"{d['rel_drift']:.2e}"
        L.append(f"| {d['integrator']} | {d['accuracy']:g} | {md} | {fd} | {d['steps']} | "
                 f"{d['wall_s']:.2f} | {outcome(d)} |")
    L.append("\n![energy drift](figures/perf_energy_drift.png)\n")
    # ------------------------------------------ 4. stiffness-proportional damping
    sd = [r for r in runs["runs"] if r["group"] == "stiffdamp"]
    if sd:
        L.append("## 4. Integrator guidance: stiffness-proportional damping (b2 > 0)\n")
        L.append("The Example 4.2 beam with b2 = 1e-3 s (mass damping off) on a free hub slewed by a "
                 "smooth 1 s torque pulse and left spinning, 3 s, reports every 0.01 s. The high FE "
                 "modes are overdamped (zeta_k = b2 omega_k / 2 > 1 above 2000 rad/s): real, "
                 "strongly negative eigenvalues (about -b2 omega_max^2) that bound an explicit "
                 "integrator's step but not an implicit one's. Error: RMS tip difference to the same "
                 "model at RungeKuttaMerson 1e-10 (quick set, FE n = 16: CPodes at 1e-12, which "
                 "agrees with RungeKuttaMerson 1e-10 to 1.2e-12 m RMS and takes 3 000 steps where "
                 "RungeKuttaMerson takes 170 000).\n")
        names = sorted({r["model_name"] for r in sd}, key=lambda n: (int(n.split("_")[0][1:]), n))
        integs = sorted({r["integrator"] for r in sd})
        L.append("| model | integrator | accuracy | wall [s] | steps | RMS error [m] |")
        L.append("|---|---|---|---|---|---|")
        for name in names:
            for integ in integs:
                for r in sorted((r for r in sd if r["model_name"] == name and r["integrator"] == integ),
                                key=lambda r: -float(r["accuracy"])):
                    err = r.get("rms_error_m")
                    L.append(f"| {name} | {integ} | {float(r['accuracy']):g} | {r['wall_s']:.2f} | "
                             f"{r['steps']} | "
                             + (f"{err:.2e} |" if err is not None and not r["failed"] else
                                f"{outcome(r)} |"))
        L.append("")
        fig, axs = plt.subplots(1, len(names), figsize=(4.2 * len(names), 4), squeeze=False)
        for a, name in zip(axs[0], names):
            for integ in integs:
                sel = sorted((r for r in sd if r["model_name"] == name and r["integrator"] == integ
                              and r.get("rms_error_m") is not None and not r["failed"]),
                             key=lambda r: r["wall_s"])
                if sel:
                    a.loglog([r["wall_s"] for r in sel], [max(r["rms_error_m"], 1e-14) for r in sel],
                             "o-", label=integ)
            a.set_title(name.replace("_k", ", modal k = ").replace("n", "n = ", 1), fontsize=9)
            a.set_xlabel("wall time [s]")
            a.grid(alpha=0.3, which="both")
        axs[0][0].set_ylabel("RMS tip error [m]")
        axs[0][0].legend(fontsize=7)
        fig.suptitle("Stiffness-proportional damping b2 = 1e-3 s: work-precision")
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, "perf_stiff_damping.png"), dpi=110)
        plt.close(fig)
        L.append("![stiff damping](figures/perf_stiff_damping.png)\n")
        # Which integrator is fastest at each accuracy level, per model.
        best = {}
        for name in names:
            for tol in (1e-4, 1e-6):
                ok = [r for r in sd if r["model_name"] == name and r.get("rms_error_m") is not None
                      and not r["failed"] and r["rms_error_m"] <= tol]
                if ok:
                    b = min(ok, key=lambda r: r["wall_s"])
                    best[f"{name}_{tol:g}"] = {"integrator": b["integrator"],
                                              "accuracy": float(b["accuracy"]), "wall_s": b["wall_s"]}
                    L.append(f"- {name}, RMS error <= {tol:g} m: fastest **{b['integrator']}** at "
                             f"{float(b['accuracy']):g} ({b['wall_s']:.2f} s, {b['steps']} steps).")
        L.append("")
        perf["stiff_damping"] = {"runs": [{k: r.get(k) for k in ("model_name", "integrator", "accuracy",
                                                                  "wall_s", "steps", "rms_error_m",
                                                                  "failed", "message")} for r in sd],
                                 "fastest": best}

    with open(os.path.join(out, "performance.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    perf["equal_accuracy_vs_chains"] = speedups
    with open(os.path.join(out, "performance.json"), "w") as f:
        json.dump(perf, f, indent=1)
    print(f"performance: {os.path.join(out, 'performance.json')}, {os.path.join(out, 'performance.md')}")


if __name__ == "__main__":
    main()
