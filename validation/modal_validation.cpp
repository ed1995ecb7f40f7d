// Modal analysis validation (README, "Modal analysis"; design notes §13):
//   A. the rotating cantilever's flap and lag frequencies from the
//      linearization against Wright et al. (1982), 3 modes, T = 0..10, n = 16;
//   B. the Campbell diagram of the paper's Example 4.2 beam, CCM and TLM side
//      by side, from rest to past the TLM's critical rate, and that rate
//      against its closed form (the clamped-free beam's first frequency with
//      the tip mass);
//   C. the free hub and beam against an independent dense implementation of
//      the paper's equations (tests/reference/PaperHubBeam.h);
//   D. Rayleigh and drag damping ratios against their closed forms;
//   E. the two-link arm hanging under gravity against the same arm as a
//      pure-Simbody rigid-finite-element chain with m = 4, 8, 16, 32 springs;
//   F. cost: one linearization of Example 4.2's beam (n = 16) in units of
//      its own right-hand side, measured side by side; a frequency from the
//      linearization against the same frequency from a simulation; a 50-point
//      Campbell diagram beside one Example 4.2 simulation at 1 % accuracy.
// Writes OUT/modal.json and OUT/data/campbell_{ccm,tlm}.csv; make_modal.py
// turns them into the report section, figures and summary.json
// "modal_analysis". Exit 1 if a goal is missed, 2 if the program fails.
//
// Usage: modal_validation [--out DIR] [--full]
#include "PaperExamples.h"
#include "TwoLinkArm.h"
#include "harness/HubBeamRun.h"
#include "harness/Parallel.h"
#include "harness/Signals.h"
#include "reference/ClosedForms.h"
#include "reference/PaperHubBeam.h"

#include "flexbeam/flexbeam.h"
#include "flexbeam/simbody/SimbodyEigen.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace flexbeam;
using namespace flexbeam::validation;
using Json = nlohmann::ordered_json;
using Dof = BeamMesh::Dof;

namespace {

double seconds(const std::chrono::steady_clock::time_point& t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// This thread's CPU time [s]: what a cost measured on a busy machine should
// be taken from (another process on the core moves the wall time, not this).
double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// A beam on a hub driven at a constant rate about z (Motion::Steady).
struct SpinningBeam {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;
    SpinningBeam(const BeamSection& s, const BeamOptions& o, double Omega, double rA) {
        hub = SimTK::MobilizedBody::Pin(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
            SimTK::Transform());
        SimTK::Motion::Steady(hub, Omega);
        beam = std::make_unique<Beam>(beams, hub, SimTK::Transform(SimTK::Vec3(rA, 0, 0)), s, o);
    }
    ModalAnalysis analyze() {
        const SimTK::State st = system.realizeTopology();
        return analyzeModes(system, st);
    }
};

// Modes whose beam coordinates lie mostly in one DOF family.
std::vector<double> familyModes(const ModalAnalysis& a, const BeamModel& m,
                                std::initializer_list<Dof> kinds) {
    std::vector<double> w;
    const auto& coords = a.linearModel().coordinates();
    for (const Mode& mode : a.modes()) {
        if (mode.isRigidBody || mode.isReal)
            continue;
        double in = 0, all = 0;
        for (std::size_t k = 0; k < coords.size(); ++k) {
            if (coords[k].kind != StateCoordinate::Kind::Beam)
                continue;
            const double v = std::norm(mode.coordinates[Eigen::Index(k)]);
            all += v;
            for (int node = 1; node <= m.numElements(); ++node)
                for (Dof d : kinds)
                    if (m.dofIndex(node, d) == coords[k].index)
                        in += v;
        }
        if (in > 0.5 * all)
            w.push_back(mode.naturalFrequency);
    }
    return w;
}

std::vector<double> flexible(const ModalAnalysis& a) {
    std::vector<double> w;
    for (const Mode& m : a.modes())
        if (!m.isRigidBody)
            w.push_back(m.naturalFrequency);
    return w;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const CommandLine cl = parseCommandLine(argc, argv);
        if (!cl.ok) {
            std::cerr << "usage: modal_validation [--out DIR] [--full]\n";
            return 2;
        }
        const std::filesystem::path out = cl.out;
        std::filesystem::create_directories(out / "data");
        Json doc;
        bool goalsMet = true;

        // ---- A. Wright et al.: flap and lag, n = 16 -------------------------
        {
            BeamSection s = example2(false, DeformationModel::CCM, 16, 1).section;
            s.outOfPlaneBendingStiffness = s.bendingStiffness;
            const double L = 1.8, t = std::sqrt(s.massPerLength * std::pow(L, 4) / s.bendingStiffness);
            BeamOptions o;
            o.length = L;
            o.numElements = 16;
            o.outOfPlaneBending = true;
            double worst = 0;
            Json rows = Json::array();
            std::printf("A. rotating cantilever (n = 16), lambda_k from the linearization\n"
                        "    T   flap lambda_1..3 (Wright et al.)      lag lambda_1..3 (sqrt(flap^2 - T^2))\n");
            for (const auto& row : reference::wrightFlapwiseTable()) {
                if (row.speed > 10)
                    continue;
                SpinningBeam sb(s, o, row.speed / t, 0.0);
                const ModalAnalysis a = sb.analyze();
                const auto flap = familyModes(a, sb.beam->getModel(), {Dof::OutOfPlane, Dof::OutOfPlaneSlope});
                const auto lag = familyModes(a, sb.beam->getModel(), {Dof::Transverse, Dof::Slope});
                Json r;
                r["T"] = row.speed;
                Json jf = Json::array(), jl = Json::array(), ef = Json::array(), el = Json::array();
                for (int k = 0; k < 3; ++k) {
                    const double lf = flap[std::size_t(k)] * t, ll = lag[std::size_t(k)] * t;
                    const double lagRef = std::sqrt(row.lambda[k] * row.lambda[k] - row.speed * row.speed);
                    const double e1 = std::abs(lf / row.lambda[k] - 1), e2 = std::abs(ll / lagRef - 1);
                    worst = std::max({worst, e1, e2});
                    jf.push_back(jsonNum(lf, 8));
                    jl.push_back(jsonNum(ll, 8));
                    ef.push_back(jsonNum(e1));
                    el.push_back(jsonNum(e2));
                }
                r["flap"] = jf;
                r["lag"] = jl;
                r["flap_error"] = ef;
                r["lag_error"] = el;
                r["published"] = {row.lambda[0], row.lambda[1], row.lambda[2]};
                rows.push_back(r);
                std::printf("  %3.0f   %8.4f %8.4f %8.4f  (%7.4f %7.4f %7.4f)   %8.4f %8.4f %8.4f\n",
                            row.speed, flap[0] * t, flap[1] * t, flap[2] * t, row.lambda[0],
                            row.lambda[1], row.lambda[2], lag[0] * t, lag[1] * t, lag[2] * t);
            }
            std::printf("  worst relative error: %.1e (goal <= 1e-4)\n", worst);
            doc["wright"] = {{"n", 16}, {"rows", rows}};
            doc["wright_max_rel_error"] = jsonNum(worst);
            goalsMet = goalsMet && worst <= 1e-4;
        }

        // ---- B. Campbell diagram of Example 4.2's beam, CCM and TLM ----------
        double campbellWall = 0;
        {
            const HubBeamRun ex = example2(false, DeformationModel::CCM, 16, 1);
            BeamOptions o = ex.options;
            const double w1 = BeamModel(ex.section, o).naturalFrequencies()[0];
            const double mu = o.tipMass / (ex.section.massPerLength * o.length);
            const double beta = reference::tipMassFrequencyRoots(mu, 1)[0];
            const double closedForm =
                beta * beta * std::sqrt(ex.section.bendingStiffness /
                                        (ex.section.massPerLength * std::pow(o.length, 4)));
            const int points = 50;
            std::vector<double> spins;
            for (int i = 0; i < points; ++i)
                spins.push_back(1.6 * closedForm * i / (points - 1));
            Json models;
            for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
                o.model = model;
                CampbellOptions co;
                co.numBranches = 4;
                const auto t0 = std::chrono::steady_clock::now();
                const CampbellDiagram d = campbellDiagram(
                    [&](double Omega) {
                        SpinningBeam sb(ex.section, o, Omega, ex.rA);
                        return sb.analyze();
                    },
                    spins, co);
                const double wall = seconds(t0);
                if (model == DeformationModel::CCM)
                    campbellWall = wall;
                const std::string name = model == DeformationModel::CCM ? "ccm" : "tlm";
                d.writeCsv((out / "data" / ("campbell_" + name + ".csv")).string(), "spin [rad/s]");
                Json m;
                m["wall_s"] = jsonNum(wall);
                m["smallest_mac"] = jsonNum(d.smallestMac());
                if (model == DeformationModel::TLM) {
                    // The critical rate: where omega^2 of the first branch (signed:
                    // -sigma^2 for a real eigenvalue) crosses zero, linear
                    // interpolation in Omega^2 (omega^2 = omega1^2 - Omega^2).
                    const auto& pts = d.branches()[0].points;
                    double critical = NAN;
                    auto w2 = [](const CampbellPoint& p) {
                        const double a = std::abs(p.eigenvalue);
                        return p.eigenvalue.imag() != 0 || p.isStable ? a * a : -a * a;
                    };
                    for (std::size_t i = 1; i < pts.size(); ++i)
                        if (w2(pts[i - 1]) > 0 && w2(pts[i]) <= 0) {
                            const double a2 = pts[i - 1].parameter * pts[i - 1].parameter,
                                         b2 = pts[i].parameter * pts[i].parameter;
                            const double f = w2(pts[i - 1]) / (w2(pts[i - 1]) - w2(pts[i]));
                            critical = std::sqrt(a2 + f * (b2 - a2));
                            break;
                        }
                    const double err = std::abs(critical / closedForm - 1);
                    std::printf("B. TLM critical rate from the Campbell diagram %.6f rad/s, closed "
                                "form (beta = %.6f, mu = %.4f) %.6f rad/s: %.1e (goal <= 1e-3); "
                                "FE n = 16 omega_1 %.6f rad/s; onset of instability at the grid "
                                "point %.4f rad/s\n",
                                critical, beta, mu, closedForm, err, w1,
                                d.branches()[0].instabilityOnset());
                    doc["tlm_critical_rate_rad_s"] = jsonNum(critical, 8);
                    doc["tlm_critical_rate_closed_form_rad_s"] = jsonNum(closedForm, 8);
                    doc["tlm_critical_rate_rel_error"] = jsonNum(err);
                    goalsMet = goalsMet && err <= 1e-3;
                    m["instability_onset_rad_s"] = jsonNum(d.branches()[0].instabilityOnset(), 8);
                } else {
                    bool stable = true;
                    for (const auto& b : d.branches())
                        stable = stable && std::isnan(b.instabilityOnset());
                    m["stable_everywhere"] = stable;
                    std::printf("B. CCM: %s at every one of %d spins up to %.3f rad/s (50 points "
                                "in %.2f s wall, smallest MAC %.3f)\n",
                                stable ? "stable" : "UNSTABLE", points, spins.back(), wall,
                                d.smallestMac());
                    goalsMet = goalsMet && stable;
                }
                models[name] = m;
            }
            doc["campbell"] = models;
            doc["campbell"]["points"] = points;
            doc["campbell"]["max_spin_rad_s"] = jsonNum(spins.back());
        }

        // ---- C. Free hub and beam vs the dense paper equations ----------------
        {
            double worst = 0;
            Json rows = Json::array();
            for (double Omega : {0.0, 3.473}) {
                reference::PaperSystem p;
                p.rho = 0.69167;
                p.EA = 0;
                p.EI = 6.8952e10 * 1.3021e-10;
                p.L = 1.8;
                p.JH = 1.16;
                p.rA = 0.121;
                p.mt = 0.09;
                p.b1 = p.b2 = p.beta1 = 0;
                p.ne = 16;
                p.axial = false;
                p.torque = [](double) { return 0.0; };
                p.build();
                const int N = 2 + 2 * p.n;
                Eigen::VectorXd y0 = Eigen::VectorXd::Zero(N);
                y0[1] = Omega;
                Eigen::MatrixXd J(N, N);
                for (int j = 0; j < N; ++j) {
                    Eigen::VectorXd a = y0, b = y0;
                    a[j] += 1e-7;
                    b[j] -= 1e-7;
                    J.col(j) = (p.rhs(0, a) - p.rhs(0, b)) / 2e-7;
                }
                // The dense reference, balanced by the same matrices-only solver.
                const EigenDecomposition es = solveEigenproblem(J);
                std::vector<double> dense;
                for (Eigen::Index k = 0; k < es.values.size(); ++k)
                    if (es.values[k].imag() > 0 && std::abs(es.values[k]) > 1e-3)
                        dense.push_back(std::abs(es.values[k]));
                std::sort(dense.begin(), dense.end());
                const HubBeamRun ex = example2(false, DeformationModel::CCM, 16, 1);
                SimTK::MultibodySystem system;
                SimTK::SimbodyMatterSubsystem matter(system);
                BeamSubsystem beams(system);
                SimTK::MobilizedBody::Pin hub(
                    matter.Ground(), SimTK::Transform(),
                    SimTK::Body::Rigid(SimTK::MassProperties(
                        1, SimTK::Vec3(0), SimTK::Inertia(p.JH / 2 + 1e-3, p.JH / 2 + 1e-3, p.JH))),
                    SimTK::Transform());
                Beam beam(beams, hub, SimTK::Transform(SimTK::Vec3(p.rA, 0, 0)), ex.section, ex.options);
                SimTK::State st = system.realizeTopology();
                hub.setRate(st, Omega);
                const ModalAnalysis a = analyzeModes(system, st);
                const std::vector<double> w = flexible(a);
                double e = 0;
                for (std::size_t k = 0; k < std::min(w.size(), dense.size()); ++k)
                    e = std::max(e, std::abs(w[k] / dense[k] - 1));
                worst = std::max(worst, e);
                rows.push_back({{"spin_rad_s", Omega},
                                {"rigid_body_modes", a.numRigidBodyModes()},
                                {"first_hz", jsonNum(w[0] / (2 * M_PI), 8)},
                                {"dense_first_hz", jsonNum(dense[0] / (2 * M_PI), 8)},
                                {"frequencies", int(w.size())},
                                {"max_rel_error", jsonNum(e)}});
                std::printf("C. free hub + beam (n = 16) at %.3f rad/s: %zu coupled frequencies, "
                            "first %.6f Hz (dense %.6f Hz), worst relative difference %.1e, %d "
                            "rigid-body mode(s)\n",
                            Omega, w.size(), w[0] / (2 * M_PI), dense[0] / (2 * M_PI), e,
                            a.numRigidBodyModes());
            }
            doc["free_hub"] = rows;
            doc["free_hub_max_rel_error"] = jsonNum(worst);
            goalsMet = goalsMet && worst <= 1e-6;
        }

        // ---- D. Damping ratios ------------------------------------------------
        {
            const HubBeamRun ex = example2(true, DeformationModel::CCM, 16, 1);
            BeamOptions o = ex.options;
            o.tipMass = 0; // drag's closed form: C = (beta1 / rho) M of the beam alone
            const Eigen::VectorXd w = BeamModel(ex.section, o).naturalFrequencies();
            double worst = 0;
            for (int variant = 0; variant < 2; ++variant) {
                BeamOptions v = o;
                if (variant == 0) {
                    v.linearDrag = 0;
                    v.rayleighMass = 0.056;
                    v.rayleighStiffness = 1e-4;
                } else {
                    v.rayleighMass = 0;
                    v.linearDrag = 0.3;
                }
                SimTK::MultibodySystem system;
                SimTK::SimbodyMatterSubsystem matter(system);
                BeamSubsystem beams(system);
                SimTK::MobilizedBody::Weld base(
                    matter.Ground(), SimTK::Transform(),
                    SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
                    SimTK::Transform());
                Beam beam(beams, base, SimTK::Transform(), ex.section, v);
                const ModalAnalysis a = analyzeModes(system, system.realizeTopology());
                for (std::size_t k = 0; k < a.modes().size(); ++k) {
                    const double wk = w[Eigen::Index(k)];
                    const double zeta = variant == 0
                                            ? v.rayleighMass / (2 * wk) + v.rayleighStiffness * wk / 2
                                            : v.linearDrag / (2 * ex.section.massPerLength * wk);
                    if (zeta < 1)
                        worst = std::max(worst, std::abs(a.modes()[k].dampingRatio - zeta));
                }
            }
            std::printf("D. damping ratios (Rayleigh b1 = 0.056, b2 = 1e-4; drag beta1 = 0.3; "
                        "n = 16): largest |zeta - closed form| %.1e (goal <= 1e-6)\n",
                        worst);
            doc["damping_ratio_max_abs_error"] = jsonNum(worst);
            goalsMet = goalsMet && worst <= 1e-6;
        }

        // ---- E. Two-link arm vs the RFE chain ---------------------------------
        {
            const SimTK::Vec3 g(0, -9.81, 0);
            test::TwoLinkArm fb(0, 8, -M_PI / 2, g);
            const ModalAnalysis a = analyzeModes(fb.system, fb.state());
            const std::vector<double> w = flexible(a);
            Json rows = Json::array();
            std::printf("E. two-link arm hanging under gravity: flexbeam (n = 8 per link, %d "
                        "states) %.4f %.4f %.4f %.4f rad/s\n",
                        a.linearModel().numStates(), w[0], w[1], w[2], w[3]);
            std::vector<int> ms = {4, 8, 16, 32};
            for (int m : ms) {
                test::TwoLinkArm chain(m, 0, -M_PI / 2, g);
                const ModalAnalysis c = analyzeModes(chain.system, chain.state());
                const std::vector<double> wc = flexible(c);
                Json r;
                r["m"] = m;
                r["states"] = c.linearModel().numStates();
                Json jf = Json::array(), je = Json::array();
                for (int k = 0; k < 4; ++k) {
                    jf.push_back(jsonNum(wc[std::size_t(k)], 8));
                    je.push_back(jsonNum(std::abs(wc[std::size_t(k)] / w[std::size_t(k)] - 1)));
                }
                r["frequencies_rad_s"] = jf;
                r["rel_difference"] = je;
                rows.push_back(r);
                std::printf("   RFE chain m = %2d: %.4f %.4f %.4f %.4f rad/s (relative to flexbeam "
                            "%.1e %.1e %.1e %.1e)\n",
                            m, wc[0], wc[1], wc[2], wc[3], double(je[0]), double(je[1]),
                            double(je[2]), double(je[3]));
            }
            Json jw = Json::array();
            for (int k = 0; k < 4; ++k) jw.push_back(jsonNum(w[std::size_t(k)], 8));
            doc["arm"] = {{"flexbeam_n", 8},
                          {"flexbeam_states", a.linearModel().numStates()},
                          {"flexbeam_frequencies_rad_s", jw},
                          {"chains", rows}};
        }

        // ---- E2. What bounds an explicit integrator's step on the arm ----------
        // The fastest eigenvalue of the links validation's arm (horizontal,
        // no gravity, at rest) for the models that validation runs: with
        // the runs' mean steps (links.json), h |lambda|max says whether a
        // run's step is set by stability (about 2-3 for RKM) or by accuracy.
        {
            struct Model {
                std::string key; // the run's key in links.json
                int chain, elements, frames, modes;
            };
            Json rows = Json::array();
            std::printf("E2. fastest eigenvalue of the links validation's arm at rest:");
            for (const Model& m : {Model{"rfe_m16", 16, 0, 1, 0}, Model{"flexbeam_n4", 0, 4, 1, 0},
                                   Model{"flexbeam_n8_k2_modal2", 0, 8, 2, 2},
                                   Model{"flexbeam_n8_k4_modal2", 0, 8, 4, 2},
                                   Model{"flexbeam_n8_k8_modal2", 0, 8, 8, 2}}) {
                test::TwoLinkArm arm(m.chain, m.elements, 0.0, SimTK::Vec3(0), m.frames, m.modes);
                const ModalAnalysis a = analyzeModes(arm.system, arm.state());
                double fastest = 0;
                for (const Mode& mode : a.modes())
                    fastest = std::max(fastest, std::abs(mode.eigenvalue));
                rows.push_back({{"run", m.key}, {"fastest_rad_s", jsonNum(fastest)},
                                {"states", a.linearModel().numStates()}});
                std::printf(" %s %.4g rad/s;", m.key.c_str(), fastest);
            }
            std::printf("\n");
            doc["arm_step_bound"] = rows;
        }

        // ---- F. Cost -----------------------------------------------------------
        {
            // F1. One linearization of Example 4.2's beam on its free hub (n =
            // 16) against its own right-hand side, side by side: a right-hand
            // side is what the linearization does per evaluation, a realization
            // through Stage::Acceleration after a change of the beam's state.
            const HubBeamRun ex = example2(false, DeformationModel::CCM, 16, 1);
            SimTK::MultibodySystem system;
            SimTK::SimbodyMatterSubsystem matter(system);
            BeamSubsystem beams(system);
            SimTK::MobilizedBody::Pin hub(
                matter.Ground(), SimTK::Transform(),
                SimTK::Body::Rigid(SimTK::MassProperties(
                    1, SimTK::Vec3(0), SimTK::Inertia(0.58 + 1e-3, 0.58 + 1e-3, 1.16))),
                SimTK::Transform());
            Beam beam(beams, hub, SimTK::Transform(SimTK::Vec3(0.121, 0, 0)), ex.section, ex.options);
            SimTK::State st = system.realizeTopology();
            hub.setRate(st, 3.473);
            system.realize(st, SimTK::Stage::Acceleration);
            // The wall times are medians of 7 alternating repetitions (this
            // machine's, as loaded as it was); the cost in right-hand sides is
            // the ratio of the two smallest CPU times (this thread's own),
            // which a load on the machine hardly moves.
            std::vector<double> tLin, tRhs, cLin, cRhs;
            int evaluations = 0;
            SimTK::Vector x = beam.getQ(st);
            for (int rep = 0; rep < 7; ++rep) {
                auto t0 = std::chrono::steady_clock::now();
                double c0 = threadCpuSeconds();
                const LinearModel lm = linearize(system, st);
                cLin.push_back(threadCpuSeconds() - c0);
                tLin.push_back(seconds(t0));
                evaluations = lm.numEvaluations();
                SimTK::State w = st;
                const int R = 400;
                t0 = std::chrono::steady_clock::now();
                c0 = threadCpuSeconds();
                for (int i = 0; i < R; ++i) {
                    x[i % x.size()] += (i % 2 ? -1e-9 : 1e-9);
                    beam.setQ(w, x);
                    system.realize(w, SimTK::Stage::Acceleration);
                }
                cRhs.push_back((threadCpuSeconds() - c0) / R);
                tRhs.push_back(seconds(t0) / R);
            }
            std::sort(tLin.begin(), tLin.end());
            std::sort(tRhs.begin(), tRhs.end());
            const double costInRhs = *std::min_element(cLin.begin(), cLin.end()) /
                                     *std::min_element(cRhs.begin(), cRhs.end());
            std::printf("F. one linearization of Example 4.2's beam (n = 16, free hub): %d "
                        "evaluations, %.2f ms, right-hand sides of %.1f us (wall, medians of 7); "
                        "%.0f right-hand sides (smallest CPU times of 7 alternating "
                        "repetitions; goal <= 300)\n",
                        evaluations, 1e3 * tLin[3], 1e6 * tRhs[3], costInRhs);
            doc["cost"]["linearization_evaluations"] = evaluations;
            doc["cost"]["linearization_wall_s"] = jsonNum(tLin[3]);
            doc["cost"]["rhs_wall_s"] = jsonNum(tRhs[3]);
            doc["cost"]["linearization_cost_in_rhs"] = jsonNum(costInRhs, 4);
            goalsMet = goalsMet && costInRhs <= 300;

            // F2. The first frequency of the same beam driven at 3.473 rad/s
            // from the linearization, and from a simulation to the same
            // accuracy (1e-4): released from the static tip-load shape (the
            // shape an expert without a modal analysis would take), RKM, the
            // frequency from interpolated upward zero crossings of the tip over
            // the first k periods of one run, k = 2, 4, ..., up to the run's
            // length; the simulation's cost is the run's wall time up to the
            // first k whose estimate is within 1e-4 (its whole length if none
            // is). Quick set: n = 4, accuracy 1e-8, 16 periods; full: n = 8,
            // 1e-9, 64 periods.
            BeamOptions oc = ex.options;
            oc.numElements = cl.full ? 8 : 4;
            const double simAccuracy = cl.full ? 1e-9 : 1e-8;
            const int maxPeriods = cl.full ? 64 : 16;
            auto t0 = std::chrono::steady_clock::now();
            const double linCpu0 = threadCpuSeconds();
            double fLin = 0;
            {
                SpinningBeam sb(ex.section, oc, 3.473, 0.121);
                fLin = sb.analyze().modes()[0].dampedFrequency;
            }
            const double linWall = seconds(t0), linCpu = threadCpuSeconds() - linCpu0;
            SpinningBeam sb(ex.section, oc, 3.473, 0.121);
            SimTK::State s0 = sb.system.realizeTopology();
            sb.beam->setQ(s0, toSimTK(sb.beam->getModel().staticTipLoadShape(-0.01)));
            SimTK::RungeKuttaMersonIntegrator integ(sb.system);
            integ.setAccuracy(simAccuracy);
            HistoryRecorder rec(sb.system);
            const double T = 2 * M_PI / fLin, dt = T / 200;
            const double duration = maxPeriods * T + 2 * dt;
            rec.setUniformSampleTimes(0, dt, duration);
            rec.addTipDeflection(*sb.beam);
            rec.addChannel("wall", "s", [w0 = std::chrono::steady_clock::now()](const SimTK::State&) {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
            });
            integ.initialize(s0);
            const auto runStart = std::chrono::steady_clock::now();
            const double runCpu0 = threadCpuSeconds();
            rec.run(integ, duration);
            const double runWall = seconds(runStart), runCpu = threadCpuSeconds() - runCpu0;
            const auto& tt = rec.getTimes();
            const auto& v = rec.getValues(0);
            std::vector<double> up;
            for (std::size_t i = 1; i < v.size(); ++i)
                if (v[i - 1] < 0 && v[i] >= 0)
                    up.push_back(tt[i - 1] + (tt[i] - tt[i - 1]) * (-v[i - 1]) / (v[i] - v[i - 1]));
            double simWall = runWall, simCpu = runCpu, simError = NAN;
            int periodsUsed = maxPeriods;
            for (int k = 2; k <= maxPeriods && k < int(up.size()); k *= 2) {
                const double f = 2 * M_PI * k / (up[std::size_t(k)] - up[0]);
                const double e = std::abs(f / fLin - 1);
                // The wall time at which the run reached crossing k.
                const double atK = runWall * up[std::size_t(k)] / duration;
                std::printf("   simulation, first %2d periods: frequency %.8f rad/s, %.1e from the "
                            "linearization's (%.2f s of the run's wall time)\n",
                            k, f, e, atK);
                simError = e;
                periodsUsed = k;
                simWall = atK;
                simCpu = runCpu * up[std::size_t(k)] / duration;
                if (e <= 1e-4)
                    break;
            }
            if (!(simError <= 1e-4)) {
                simWall = runWall;
                simCpu = runCpu;
            }
            // The speed-up quoted is of wall times (this machine's); the goal
            // is checked on the CPU times, which a load does not move.
            const double speedup = simWall / linWall, cpuSpeedup = simCpu / linCpu;
            std::printf("F. first frequency (n = %d, driven at 3.473 rad/s): linearization %.8f "
                        "rad/s in %.3f s; simulation (RKM %g) to %.1e in %.2f s (%d periods): "
                        "%.0fx%s (in CPU time %.0fx; goal >= 100)\n",
                        oc.numElements, fLin, linWall, simAccuracy, simError, simWall,
                        periodsUsed, speedup, simError <= 1e-4 ? "" : ", a lower bound",
                        cpuSpeedup);
            doc["cost"]["frequency_mesh_n"] = oc.numElements;
            doc["cost"]["frequency_from_linearization_wall_s"] = jsonNum(linWall);
            doc["cost"]["frequency_from_simulation_wall_s"] = jsonNum(simWall);
            doc["cost"]["simulation_periods"] = periodsUsed;
            doc["cost"]["simulation_frequency_rel_error"] = jsonNum(simError);
            doc["cost"]["speedup_over_simulation"] = jsonNum(speedup, 4);
            doc["cost"]["speedup_over_simulation_cpu"] = jsonNum(cpuSpeedup, 4);
            doc["cost"]["speedup_is_lower_bound"] = !(simError <= 1e-4);
            goalsMet = goalsMet && cpuSpeedup >= 100;

            // F3. The 50-point Campbell diagram (B) beside one Example 4.2
            // simulation at 1 % accuracy (the cheapest such row of the
            // frontier: 1 mode, RKM 1e-3).
            HubBeamRun r = example2(true, DeformationModel::CCM, 16, 20.0);
            r.options.modal.enabled = true;
            r.options.modal.numModes = 1;
            r.accuracy = 1e-3;
            const RunResult res = simulate("ex2_1pct", r);
            std::printf("F. 50-point Campbell diagram (CCM, n = 16) %.2f s wall beside one "
                        "Example 4.2 simulation at 1 %% accuracy %.3f s (%.0fx)\n",
                        campbellWall, res.wallSeconds, campbellWall / res.wallSeconds);
            doc["cost"]["campbell_50_points_wall_s"] = jsonNum(campbellWall);
            doc["cost"]["example42_1pct_simulation_wall_s"] = jsonNum(res.wallSeconds);
        }

        doc["goals_met"] = goalsMet;
        writeJson(out / "modal.json", doc);
        std::printf("modal: %s; %s\n", (out / "modal.json").c_str(),
                    goalsMet ? "every goal met" : "a goal is MISSED");
        return goalsMet ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "modal_validation: " << e.what() << "\n";
        return 2;
    }
}
