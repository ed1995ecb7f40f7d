// Large deflection with floating frames (BeamOptions::floatingFrames) against
// the exact Euler elastica: a cantilever (L = 1 m, EI = 1 N m^2, rho = 1
// kg/m, n = 16 elements) clamped to a welded base under a dead transverse tip
// load P on a carried tip body, PL^2/EI from 0.25 to 5, unsplit and split
// into k = 2, 4, 8 pieces; equilibria by BeamSubsystem::solveStaticEquilibrium.
// The reference is the elastica by shooting (tests/reference/Elastica.h;
// Bisshopp & Drucker 1945 tabulate it: v/L = 0.30172 at PL^2/EI = 1).
//
// Writes OUT/floating_frames.json for make_floating_frames.py.
// Usage: floating_frames_validation [--out DIR]
#include "TipLoadedCantilever.h"
#include "reference/Elastica.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
        std::ofstream j(std::filesystem::path(out) / "floating_frames.json");
        j.precision(10);
        j << "{\n  \"cantilever\": {\"L_m\": 1, \"EI_N_m2\": 1, \"rho_kg_m\": 1, "
             "\"elements\": 16},\n  \"elastica\": [";
        std::printf("Elastica: cantilever under a dead tip load, n = 16, static solve\n");
        std::printf("  %7s %3s %10s %10s %11s %11s %11s %6s\n", "PL2/EI", "k", "v/L",
                    "exact", "err v", "err short.", "tip angle", "iter");
        bool first = true;
        for (double load : {0.25, 0.5, 1.0, 2.0, 3.0, 5.0}) {
            const flexbeam::reference::ElasticaTip exact = flexbeam::reference::elasticaTip(load);
            for (int k : {1, 2, 4, 8}) {
                const Settled r = solve(load, k);
                const double ev = std::abs(r.deflection - exact.deflection) / exact.deflection;
                const double es = std::abs(r.shortening - exact.shortening) / exact.shortening;
                std::printf("  %7.2f %3d %10.6f %10.6f %11.3e %11.3e %11.4f %6d\n", load, k,
                            r.deflection, exact.deflection, ev, es, r.angle, r.iterations);
                j << (first ? "" : ",") << "\n    {\"load\": " << load << ", \"pieces\": " << k
                  << ", \"tip_error\": " << ev << ", \"shortening_error\": " << es
                  << ", \"deflection\": " << r.deflection << ", \"shortening\": " << r.shortening
                  << ", \"tip_angle\": " << r.angle << ", \"exact_deflection\": "
                  << exact.deflection << ", \"exact_shortening\": " << exact.shortening
                  << ", \"exact_angle\": " << exact.angle << ", \"newton_iterations\": "
                  << r.iterations << ", \"wall_s\": " << r.wall << "}";
                first = false;
            }
        }
        j << "\n  ]\n}\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "floating_frames_validation: " << e.what() << "\n";
        return 2;
    }
}
