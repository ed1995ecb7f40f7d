// Non-uniform sections against independent references:
//  A. a stepped beam (two uniform parts, the tip part 5 times softer and 2.5
//     times lighter): the first three frequencies against the closed-form
//     frequency equation (still) and a shooting solution (spinning, lambda
//     = 5 and 10, flap and lag), the mesh convergence with the step on a
//     node, inside an element, and on a mesh that follows the table;
//  B. a depth-tapered cantilever (rho A ~ u, EI ~ u^3, u = 1 - x / (2 L)):
//     the static tip deflection in closed form and the first three
//     frequencies, still and spinning, against the shooting solution;
//  C. the example blade table (examples/data/blade.csv): its frequencies on
//     refined meshes (no reference: the mesh convergence alone).
// The references are in tests/reference/NonUniformCantilever.h, the cases in
// tests/NonUniformCases.h (shared with the tests). Writes OUT/nonuniform.json
// for make_nonuniform.py. Exit 1 if a number is outside its tolerance.
// Usage: nonuniform_validation [--out DIR] [--full] [--threads N]

#include "NonUniformCases.h"
#include "harness/Parallel.h"
#include "harness/Signals.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace flexbeam;
using flexbeam::validation::jsonNum;
using flexbeam::validation::jsonNums;
using Json = nlohmann::ordered_json;

namespace {

std::vector<double> firstThree(const Eigen::VectorXd& w) {
    return {w[0], w[1], w[2]};
}

std::vector<double> relativeErrors(const std::vector<double>& w,
                                   const std::vector<double>& ref) {
    std::vector<double> e;
    for (std::size_t k = 0; k < ref.size(); ++k)
        e.push_back(std::abs(w[k] - ref[k]) / ref[k]);
    return e;
}

double maxOf(const std::vector<double>& v) {
    double m = 0;
    for (double x : v)
        m = std::max(m, x);
    return m;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const validation::CommandLine cl = validation::parseCommandLine(argc, argv);
        if (!cl.ok) {
            std::cerr
                << "usage: nonuniform_validation [--out DIR] [--full] [--threads N]\n";
            return 2;
        }
        const std::filesystem::path out = cl.out;
        std::filesystem::create_directories(out);
        Json j;
        int failures = 0;
        const std::vector<int> meshes =
            cl.full ? std::vector<int>{4, 8, 16, 32, 64} : std::vector<int>{4, 8, 16, 32};
        const double lambdas[3] = {0.0, 5.0, 10.0};
        const std::array<double, 3> yard = test::uniformBeamErrors(16);

        // A. Stepped beam.
        const test::SteppedCase stepped;
        const std::vector<double> closed = stepped.reference();
        std::printf("A. stepped beam (step at L/2): rel. errors of modes 1-3 against the "
                    "closed-form frequency equation\n");
        Json& st = j["stepped"];
        st["reference"] = jsonNums(closed);
        Json& stMeshes = st["meshes"] = Json::array();
        double steppedWorst16 = 0;
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            const int n = meshes[i];
            const std::vector<double> w =
                firstThree(BeamModel(stepped.profile(), test::beamOptions(stepped.L, n))
                               .naturalFrequencies());
            const std::vector<double> e = relativeErrors(w, closed);
            std::printf("   n = %2d: %.2e %.2e %.2e\n", n, e[0], e[1], e[2]);
            stMeshes.push_back(
                {{"n", n}, {"omega", jsonNums(w)}, {"error", jsonNums(e)}});
            if (n == 16)
                steppedWorst16 = std::max(steppedWorst16, maxOf(e));
        }
        Json& spinning = st["spinning"] = Json::array();
        // Spinning: flap and lag at lambda = 5, 10 against shooting, n = 16.
        for (double lambda : {5.0, 10.0})
            for (bool flap : {true, false}) {
                const reference::NonUniformCantilever r = stepped.shooting(flap, lambda);
                const std::vector<double> ref = r.frequencies(3);
                BeamOptions o = test::beamOptions(stepped.L, 16);
                o.outOfPlaneBending = true; // EI_y: as EI_z (NaN in the section)
                const std::vector<double> w = firstThree(test::spinningFrequencies(
                    BeamModel(stepped.profile(), o), r.spin, r.hubRadius, flap));
                const std::vector<double> e = relativeErrors(w, ref);
                steppedWorst16 = std::max(steppedWorst16, maxOf(e));
                std::printf("   spinning lambda = %4.1f %s, n = 16: %.2e %.2e %.2e\n",
                            lambda, flap ? "flap" : "lag ", e[0], e[1], e[2]);
                spinning.push_back({{"lambda", jsonNum(lambda)},
                                    {"family", flap ? "flap" : "lag"},
                                    {"n", 16},
                                    {"reference", jsonNums(ref)},
                                    {"omega", jsonNums(w)},
                                    {"error", jsonNums(e)}});
            }
        // The step inside an element, and a mesh that follows the table.
        test::SteppedCase inside = stepped;
        inside.a = 0.53;
        const std::vector<double> refInside = inside.reference();
        Json& in = st["inside"];
        in["a"] = jsonNum(inside.a);
        in["reference"] = jsonNums(refInside);
        Json& inMeshes = in["meshes"] = Json::array();
        std::printf(
            "   the step at 0.53 L, mode 1: inside an element / on a graded mesh\n");
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            const int n =
                meshes[i] + 1; // 5, 9, 17, 33 (, 65): the step inside an element
            BeamOptions o = test::beamOptions(inside.L, n);
            const std::vector<double> a = relativeErrors(
                firstThree(BeamModel(inside.profile(), o).naturalFrequencies()),
                refInside);
            o.elementLengths = inside.profile().meshFollowingBreaks(inside.L, n);
            const std::vector<double> g = relativeErrors(
                firstThree(BeamModel(inside.profile(), o).naturalFrequencies()),
                refInside);
            std::printf("   n = %2d: %.2e / %.2e\n", n, a[0], g[0]);
            inMeshes.push_back({{"n", n},
                                {"error_inside", jsonNums(a)},
                                {"error_graded", jsonNums(g)}});
        }
        st["max_rel_error_n16"] = jsonNum(steppedWorst16);
        std::printf("   worst at n = 16 (modes 1-3, still and spinning): %.2e\n",
                    steppedWorst16);

        // B. Tapered beam.
        const test::TaperCase taper;
        std::printf("B. depth-tapered cantilever (c = %.1f): static tip deflection and "
                    "modes 1-3\n",
                    taper.c);
        const double P = 1.0, exactTip = taper.tipDeflection(P);
        Json& tp = j["tapered"];
        tp["c"] = jsonNum(taper.c);
        tp["static"]["exact"] = jsonNum(exactTip);
        Json& tpMeshes = tp["static"]["meshes"] = Json::array();
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            const int n = meshes[i];
            const BeamModel m(taper.profile(), test::beamOptions(taper.L, n));
            Eigen::VectorXd f = Eigen::VectorXd::Zero(m.numDofs());
            const int tip = m.dofIndex(n, BeamMesh::Dof::Transverse);
            f[tip] = P;
            const double w = BandCholesky(m.stiffness()).solve(f)[tip];
            std::printf("   static n = %2d: rel. error %.2e\n", n,
                        std::abs(w / exactTip - 1));
            tpMeshes.push_back({{"n", n}, {"tip", jsonNum(w)},
                                {"error", jsonNum(std::abs(w / exactTip - 1))}});
        }
        Json& tpFreq = tp["frequencies"] = Json::array();
        double taperWorst16 = 0;
        for (double lambda : lambdas)
            for (bool flap : {true, false}) {
                const reference::NonUniformCantilever r = taper.shooting(flap, lambda);
                const std::vector<double> ref = r.frequencies(3);
                const std::array<double, 3> yardstick =
                    test::uniformSpinningBeamErrors(16, lambda, flap);
                for (int n : meshes) {
                    BeamOptions o = test::beamOptions(taper.L, n);
                    o.outOfPlaneBending = true;
                    const std::vector<double> w = firstThree(test::spinningFrequencies(
                        BeamModel(taper.profile(), o), r.spin, r.hubRadius, flap));
                    const std::vector<double> e = relativeErrors(w, ref);
                    if (n == 16) {
                        taperWorst16 = std::max(taperWorst16, maxOf(e));
                        std::printf(
                            "   lambda = %4.1f %s, n = 16: %.2e %.2e %.2e (uniform beam "
                            "%.2e %.2e %.2e)\n",
                            lambda, flap ? "flap" : "lag ", e[0], e[1], e[2],
                            yardstick[0], yardstick[1], yardstick[2]);
                    }
                    tpFreq.push_back(
                        {{"lambda", jsonNum(lambda)},
                         {"family", flap ? "flap" : "lag"},
                         {"n", n},
                         {"reference", jsonNums(ref)},
                         {"omega", jsonNums(w)},
                         {"error", jsonNums(e)},
                         {"uniform_error_n16",
                          jsonNums({yardstick[0], yardstick[1], yardstick[2]})}});
                }
            }
        tp["max_rel_error_n16"] = jsonNum(taperWorst16);
        std::printf("   worst at n = 16 (modes 1-3, still and spinning): %.2e\n",
                    taperWorst16);

        // C. The example blade, as read from its table: mesh convergence of
        // its first three flap and lag frequencies at rest.
        const SectionProfile blade =
            SectionProfile::fromCsv(FLEXBEAM_SOURCE_DIR "/examples/data/blade.csv");
        Json& bl = j["blade"];
        bl["file"] = "examples/data/blade.csv";
        Json& blMeshes = bl["meshes"] = Json::array();
        std::printf(
            "C. example blade (examples/data/blade.csv): flap / lag modes 1-3, rad/s\n");
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            const int n = std::max(meshes[i], 2);
            BeamOptions o = test::beamOptions(blade.span(), n);
            o.outOfPlaneBending = true;
            o.elementLengths = blade.meshFollowingBreaks(blade.span(), n);
            const BeamModel m(blade, o);
            const std::vector<double> flap = firstThree(
                                          test::spinningFrequencies(m, 0, 0, true)),
                                      lag = firstThree(
                                          test::spinningFrequencies(m, 0, 0, false));
            std::printf("   n = %2d: %.4f %.4f %.4f / %.4f %.4f %.4f\n", n, flap[0],
                        flap[1], flap[2], lag[0], lag[1], lag[2]);
            blMeshes.push_back(
                {{"n", n}, {"flap", jsonNums(flap)}, {"lag", jsonNums(lag)}});
        }

        // Tolerances: at n = 16 the uniform beam's own error is
        // yard = (1.3e-7, 5.1e-6, 4.0e-5) for modes 1-3; a non-uniform beam
        // within a few times that, and no worse than 1e-4, is converged as
        // well as the element allows.
        const double limit = std::max(1e-4, 2.5 * yard[2]);
        if (steppedWorst16 > limit || taperWorst16 > limit) {
            std::printf(
                "   CHECK FAILED: a frequency at n = 16 is off by more than %.1e\n",
                limit);
            ++failures;
        }
        j["tolerance"] = jsonNum(limit);
        j["failures"] = failures;
        validation::writeJson(out / "nonuniform.json", j);
        std::printf("nonuniform: %d check(s) failed\n", failures);
        return failures ? 1 : 0;
    } catch (const std::exception& e) {
        std::cerr << "nonuniform_validation: " << e.what() << "\n";
        return 2;
    }
}
