// Large deflection with floating frames (BeamOptions::floatingFrames) against
// the exact Euler elastica: a cantilever (L = 1 m, EI = 1 N m^2, rho = 1
// kg/m, n = 16 elements) clamped to a welded base under a dead transverse tip
// load P on a carried tip body, PL^2/EI from 0.25 to 5, unsplit and split
// into k = 2, 4, 8 pieces; equilibria by BeamSubsystem::solveStaticEquilibrium.
// The reference is the elastica by shooting (tests/reference/Elastica.h;
// Bisshopp & Drucker 1945 tabulate it: v/L = 0.30172 at PL^2/EI = 1).
//
// Statics at the extremes ("statics"): the heavy elastica (own weight,
// q = rho g L^3 / EI = 3, 10, 30, against tests/reference/HeavyElastica.h)
// and the tip-loaded elastica (PL^2/EI = 0.25 ... 10), k = 1 ... 16 frames,
// by the continuation solve: converged or not, errors, continuation steps,
// Newton iterations, wall times; and the tip load with one element per
// piece, n = k = 24 and 32 ("tip_load_one_element_per_piece").
//
// Writes OUT/floating_frames.json for make_floating_frames.py.
// Usage: floating_frames_validation [--out DIR]
#include "TipLoadedCantilever.h"
#include "harness/Signals.h"
#include "reference/Elastica.h"
#include "reference/HeavyElastica.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>


namespace {

struct Settled {
    double deflection = 0, shortening = 0, angle = 0, wall = 0;
    int iterations = 0;
};

Settled solve(double load, int pieces) {
    const auto t0 = std::chrono::steady_clock::now();
    const flexbeam::test::TipLoadedEquilibrium e =
        flexbeam::test::solveTipLoadedCantilever(load, pieces, 16);
    Settled r;
    r.deflection = e.deflection;
    r.shortening = e.shortening;
    r.angle = e.angle;
    r.iterations = e.solution.iterations;
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

} // namespace

int main(int argc, char** argv) {
    try {
        std::string out = "build/validation";
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--out" && i + 1 < argc) {
                out = argv[++i];
            } else if (a != "--full") {
                std::cerr << "usage: floating_frames_validation [--out DIR]\n";
                return 2;
            }
        }
        std::filesystem::create_directories(out);
        using flexbeam::validation::jsonNum;
        using Json = nlohmann::ordered_json;
        // Numbers to 10 significant digits.
        auto num10 = [](double v) { return jsonNum(v, 10); };
        Json j;
        j["cantilever"] = {{"L_m", 1}, {"EI_N_m2", 1}, {"rho_kg_m", 1}, {"elements", 16}};
        Json& elastica = j["elastica"] = Json::array();
        std::printf("Elastica: cantilever under a dead tip load, n = 16, static solve\n");
        std::printf("  %7s %3s %10s %10s %11s %11s %11s %6s\n", "PL2/EI", "k", "v/L",
                    "exact", "err v", "err short.", "tip angle", "iter");
        for (double load : {0.25, 0.5, 1.0, 2.0, 3.0, 5.0}) {
            const flexbeam::reference::ElasticaTip exact = flexbeam::reference::elasticaTip(load);
            for (int k : {1, 2, 4, 8}) {
                const Settled r = solve(load, k);
                const double ev = std::abs(r.deflection - exact.deflection) / exact.deflection;
                const double es = std::abs(r.shortening - exact.shortening) / exact.shortening;
                std::printf("  %7.2f %3d %10.6f %10.6f %11.3e %11.3e %11.4f %6d\n", load, k,
                            r.deflection, exact.deflection, ev, es, r.angle, r.iterations);
                elastica.push_back({{"load", num10(load)},
                                    {"pieces", k},
                                    {"tip_error", num10(ev)},
                                    {"shortening_error", num10(es)},
                                    {"deflection", num10(r.deflection)},
                                    {"shortening", num10(r.shortening)},
                                    {"tip_angle", num10(r.angle)},
                                    {"exact_deflection", num10(exact.deflection)},
                                    {"exact_shortening", num10(exact.shortening)},
                                    {"exact_angle", num10(exact.angle)},
                                    {"newton_iterations", r.iterations},
                                    {"wall_s", num10(r.wall)}});
            }
        }
        // Statics at the extremes: every solve of both tables, k up to 16.
        // (Separate arrays: inserting into an ordered_json moves its members.)
        Json heavy = Json::array(), tipLoad = Json::array();
        std::printf("Statics: heavy elastica (q = rho g L^3/EI) and tip load, n = 16, "
                    "continuation solve\n");
        std::printf("  %8s %7s %3s %10s %10s %11s %6s %6s %9s\n", "case", "load", "k", "tip y/L",
                    "exact", "rel. err", "steps", "iter", "wall [s]");
        auto record = [&](Json& table, const char* name, double load, int k, bool ok,
                          double value, double exact, const flexbeam::BeamSubsystem::StaticSolution& sol,
                          double wall, const std::string& error) {
            const double err = ok ? std::abs(value - exact) / std::abs(exact) : NAN;
            std::printf("  %8s %7.2f %3d %10.6f %10.6f %11.3e %6d %6d %9.4f%s\n", name, load, k,
                        value, exact, err, sol.continuationSteps, sol.iterations, wall,
                        ok ? "" : ("  FAILED: " + error).c_str());
            Json row = {{"load", num10(load)},         {"pieces", k},
                        {"converged", ok},              {"value", num10(value)},
                        {"exact", num10(exact)},        {"relative_error", num10(err)},
                        {"continuation_steps", sol.continuationSteps},
                        {"newton_iterations", sol.iterations},
                        {"stable", sol.stable},         {"wall_s", num10(wall)}};
            if (!ok)
                row["error"] = error;
            table.push_back(row);
        };
        // Runs one solve: its wall time and, if it threw, the message.
        auto attempt = [](const std::function<void()>& solve, double& wall) {
            const auto t0 = std::chrono::steady_clock::now();
            std::string error;
            try {
                solve();
            } catch (const std::exception& e) {
                error = e.what();
            }
            wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return error;
        };
        for (double q : {3.0, 10.0, 30.0}) {
            const flexbeam::reference::HeavyElasticaSolution exact =
                flexbeam::reference::heavyElastica(1, q, 1);
            for (int k : {1, 2, 4, 8, 16}) {
                flexbeam::test::HeavyEquilibrium h;
                double wall = 0;
                const std::string error =
                    attempt([&] { h = flexbeam::test::solveHeavyCantilever(q, k, 16); }, wall);
                record(heavy, "heavy", q, k, error.empty(), error.empty() ? h.tip[1] : NAN,
                       exact.tipY, h.solution, wall, error);
            }
        }
        for (double load : {0.25, 1.0, 3.0, 5.0, 10.0}) {
            const flexbeam::reference::ElasticaTip exact = flexbeam::reference::elasticaTip(load);
            for (int k : {1, 2, 4, 8, 16}) {
                flexbeam::test::TipLoadedEquilibrium e;
                double wall = 0;
                const std::string error = attempt(
                    [&] { e = flexbeam::test::solveTipLoadedCantilever(load, k, 16); }, wall);
                record(tipLoad, "tip load", load, k, error.empty(), e.deflection, exact.deflection,
                       e.solution, wall, error);
            }
        }
        // One element per piece (n = k; DESIGN.md, "The coupled solve's
        // scaling"): 1-2.5 s a solve at k = 32.
        Json oneElement = Json::array();
        int oneElementFailed = 0;
        for (double load : {1.0, 3.0}) {
            const flexbeam::reference::ElasticaTip exact = flexbeam::reference::elasticaTip(load);
            for (int k : {24, 32}) {
                flexbeam::test::TipLoadedEquilibrium e;
                double wall = 0;
                const std::string error = attempt(
                    [&] { e = flexbeam::test::solveTipLoadedCantilever(load, k, k); }, wall);
                record(oneElement, "n = k", load, k, error.empty(), e.deflection,
                       exact.deflection, e.solution, wall, error);
                oneElementFailed += error.empty() ? 0 : 1;
            }
        }
        std::printf("  one element per piece (n = k): %d of %d solves failed\n",
                    oneElementFailed, int(oneElement.size()));
        j["statics"] = {{"heavy_elastica", heavy},
                        {"tip_load", tipLoad},
                        {"tip_load_one_element_per_piece", oneElement}};
        flexbeam::validation::writeJson(std::filesystem::path(out) / "floating_frames.json", j);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "floating_frames_validation: " << e.what() << "\n";
        return 2;
    }
}
