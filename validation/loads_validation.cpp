// Loads along the beam (Beam::calcSectionLoads, calcRootReaction): the root
// bending moment and the hub reaction histories of the paper's Examples 4.1
// (torque pulse, m_t = 0.015 kg) and 4.2 (CCM, damped), a mesh-convergence
// table of both methods (force summation and displacement) against the
// force summation of the finest mesh (n = 16; 32 with --full), the consistency of the root reaction with the
// force summation, and the cost of each output beside a right-hand side,
// measured side by side in one run.
//
// Writes OUT/loads.json and OUT/data/loads_*.csv for make_loads.py.
// Usage: loads_validation [--out DIR] [--full] [--threads N]

#include "PaperExamples.h"

#include "flexbeam/simbody/SimbodyEigen.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>

using namespace flexbeam;
using flexbeam::validation::HubBeamRun;
using flexbeam::validation::jsonNum;
using Json = nlohmann::ordered_json;

namespace {

struct Sample {
    double t, Msum, Mdisp, N, Vsum, Vdisp, hubTorque, hubRadial, hubTangential, stress;
};

struct LoadRun {
    std::string key;
    HubBeamRun run;
    int n = 0;
    std::vector<Sample> samples;
    double consistency = 0; // max |hub torque - (M_z(0) + r_A V_y(0))|, N m
    double wall = 0;
    std::string error;
};

// Example 4.2's strip, 100 mm x 2.5 mm; Example 4.1's section is not given
// as a shape: its stresses are left out.
void withStressData(BeamSection& s) {
    s.stress.area = 2.5e-4;
    s.stress.sectionModulusZ = 1.3021e-10 / 1.25e-3;
}

void runLoads(LoadRun& r, bool stresses) {
    const double rA = r.run.rA;
    // Loads have no rate: the recorder interpolates them linearly between
    // the integrator's steps (HistoryRecorder.h), and linear relations among
    // them, such as the consistency below, hold at every sample.
    r.run.channels = [stresses](HistoryRecorder& rec, const Beam& beam,
                                const SimTK::MobilizedBody& hub) {
        const Beam* b = &beam;
        const SimTK::MobilizedBody h = hub;
        auto add = [&](const char* name, const char* unit,
                       std::function<double(const SimTK::State&)> f) {
            rec.addChannel(name, unit, std::move(f));
        };
        // The recorder evaluates every channel at every step end: the loads of
        // one method are computed once per step (keyed by the step's time)
        // and shared by the channels that read them.
        struct Memo {
            double t = std::numeric_limits<double>::quiet_NaN();
            SectionLoads loads;
        };
        auto shared = [b](SectionLoadMethod method) {
            auto memo = std::make_shared<Memo>();
            return [b, method, memo](const SimTK::State& s) -> const SectionLoads& {
                if (!(s.getTime() == memo->t)) {
                    memo->loads = b->calcSectionLoads(s, 0.0, method);
                    memo->t = s.getTime();
                }
                return memo->loads;
            };
        };
        const auto sum = shared(SectionLoadMethod::ForceSummation);
        const auto disp = shared(SectionLoadMethod::Displacement);
        add("Msum", "N m", [sum](const SimTK::State& s) { return sum(s).Mz; });
        add("Mdisp", "N m", [disp](const SimTK::State& s) { return disp(s).Mz; });
        add("N", "N", [sum](const SimTK::State& s) { return sum(s).N; });
        add("Vsum", "N", [sum](const SimTK::State& s) { return sum(s).Vy; });
        add("Vdisp", "N", [disp](const SimTK::State& s) { return disp(s).Vy; });
        // The reaction in the hub frame: the torque about the axis, the force
        // along the beam's undeformed axis (radial) and across it (tangential).
        add("hubTorque", "N m", [b](const SimTK::State& s) { return b->calcRootReaction(s)[0][2]; });
        add("hubRadial", "N", [b, h](const SimTK::State& s) {
            return (~h.getBodyRotation(s) * b->calcRootReaction(s)[1])[0];
        });
        add("hubTangential", "N", [b, h](const SimTK::State& s) {
            return (~h.getBodyRotation(s) * b->calcRootReaction(s)[1])[1];
        });
        if (stresses)
            add("stress", "Pa",
                [b](const SimTK::State& s) { return b->calcMaxFibreStress(s).stress; });
    };
    const validation::RunResult res = validation::simulate(r.key, r.run);
    const validation::Series& h = res.series;
    for (std::size_t k = 0; k < h.t.size(); ++k) {
        auto at = [&](const char* name) { return h.channel(name)[k]; };
        const Sample x{h.t[k], at("Msum"), at("Mdisp"), at("N"), at("Vsum"), at("Vdisp"),
                       at("hubTorque"), at("hubRadial"), at("hubTangential"),
                       stresses ? at("stress") : 0.0};
        r.consistency =
            std::max(r.consistency, std::abs(x.hubTorque - (x.Msum + rA * x.Vsum)));
        r.samples.push_back(x);
    }
    r.wall = res.wallSeconds;
    if (res.failed || res.diverged)
        r.error = res.message;
}

double rmsDiff(const std::vector<Sample>& a, const std::vector<Sample>& ref,
               double Sample::*f, double Sample::*g) {
    double e = 0, s = 0;
    const std::size_t n = std::min(a.size(), ref.size());
    for (std::size_t i = 0; i < n; ++i) {
        e += std::pow(a[i].*f - ref[i].*g, 2);
        s += std::pow(ref[i].*g, 2);
    }
    return std::sqrt(e / std::max(s, 1e-300));
}

// Cost of each output beside a right-hand side, at one state of Example
// 4.2 (n elements): the minimum over 7 rounds of each item's mean time.
struct Cost {
    double rhs, summation, displacement, rootReaction, maxStress;
};
Cost measureCost(int n) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                  SimTK::Body::Rigid(SimTK::MassProperties(
                                      1.0, SimTK::Vec3(0), SimTK::Inertia(1.16))),
                                  SimTK::Transform());
    HubBeamRun r = validation::example2(true, DeformationModel::CCM, n, 1.0);
    withStressData(r.section);
    Beam beam(beams, hub, SimTK::Transform(SimTK::Vec3(r.rA, 0, 0)), r.section, r.options);
    SimTK::State s = system.realizeTopology();
    hub.setRate(s, r.rate0);
    const Eigen::VectorXd q0 = beam.getModel().staticTipLoadShape(r.tip0);
    beam.setQ(s, toSimTK(q0));
    system.realize(s, SimTK::Stage::Acceleration);
    auto time = [&](auto&& f, int reps) {
        double best = 1e300;
        for (int round = 0; round < 7; ++round) {
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < reps; ++i)
                f();
            best = std::min(best, std::chrono::duration<double>(
                                      std::chrono::steady_clock::now() - t0)
                                          .count() /
                                      reps);
        }
        return best;
    };
    volatile double sink = 0;
    Cost c;
    c.rhs = time(
        [&] {
            s.updQ()[0] += 1e-15; // invalidate positions, as a new stage would
            system.realize(s, SimTK::Stage::Acceleration);
            sink = sink + s.getZDot()[0];
        },
        2000);
    c.summation = time([&] { sink = sink + beam.calcSectionLoads(s, 0.9).Mz; }, 500);
    c.displacement = time(
        [&] { sink = sink + beam.calcSectionLoads(s, 0.9, SectionLoadMethod::Displacement).Mz; },
        500);
    c.rootReaction = time([&] { sink = sink + beam.calcRootReaction(s)[0][2]; }, 2000);
    c.maxStress = time([&] { sink = sink + beam.calcMaxFibreStress(s).stress; }, 50);
    return c;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const validation::CommandLine cl = validation::parseCommandLine(argc, argv);
        if (!cl.ok) {
            std::cerr << "usage: loads_validation [--out DIR] [--full] [--threads N]\n";
            return 2;
        }
        const std::filesystem::path out = cl.out;
        std::filesystem::create_directories(out / "data");
        // The finest mesh is the reference (n = 32 takes 2 minutes in
        // Example 4.1: --full only).
        const std::vector<int> meshes = cl.full ? std::vector<int>{2, 4, 8, 16, 32}
                                                : std::vector<int>{2, 4, 8, 16};
        const int nRef = meshes.back();
        // Quick: the first 3 s of Example 4.2 (three periods of the
        // fundamental) and 0.3 s of Example 4.1 (the pulse and 0.15 s of
        // residual vibration): the loads are evaluated at every step end of
        // an FE beam whose steps are far shorter than the samples, and the
        // maximum fibre stress costs 50 right-hand sides at n = 16 (so the quick
        // set records it at n = 8, below).
        const double duration2 = cl.full ? 20.0 : 3.0;
        // The stress history of Example 4.2 (the figure's last panel): n = 8 in
        // the quick set, whose n = 16 run would spend 20 of its 24 s on it.
        const int stressMesh = cl.full ? 16 : 8;
        std::vector<LoadRun> runs;
        for (int n : meshes) {
            LoadRun a;
            a.key = "ex1_n" + std::to_string(n);
            a.n = n;
            a.run = validation::example1(0.015, DeformationModel::CCM, n);
            if (!cl.full)
                a.run.duration = 0.3; // the pulse ends at 0.15 s
            runs.push_back(a);
            LoadRun b;
            b.key = "ex2_n" + std::to_string(n);
            b.n = n;
            b.run = validation::example2(true, DeformationModel::CCM, n, duration2);
            withStressData(b.run.section);
            runs.push_back(b);
        }
        // Largest first, so that the two threads finish together.
        std::sort(runs.begin(), runs.end(), [](const LoadRun& a, const LoadRun& b) {
            return a.n > b.n || (a.n == b.n && a.key > b.key);
        });
        // Progress with the time left, from a cost of n^2 per simulated
        // second (an explicit step shrinks like 1/n^2), Example 4.1's stiffer
        // beam 20 times Example 4.2's (measured roughly).
        auto cost = [](const LoadRun& r) {
            return double(r.n) * r.n * r.run.duration * (r.key.rfind("ex1", 0) == 0 ? 20 : 1);
        };
        double total = 0, doneCost = 0;
        for (const LoadRun& r : runs) total += cost(r);
        std::size_t done = 0;
        const auto wall0 = std::chrono::steady_clock::now();
        flexbeam::parallelFor(
            runs.size(), cl.threads,
            [&](std::size_t i) {
                runLoads(runs[i], runs[i].key.rfind("ex2", 0) == 0 && runs[i].n == stressMesh);
            },
            [&](std::size_t i) {
                doneCost += cost(runs[i]);
                std::printf("loads: %-7s done in %5.1f s (%zu/%zu, %s)\n", runs[i].key.c_str(),
                            runs[i].wall, ++done, runs.size(),
                            validation::progressNote(doneCost, total,
                                                     std::chrono::duration<double>(
                                                         std::chrono::steady_clock::now() - wall0)
                                                         .count())
                                .c_str());
                std::fflush(stdout);
            });
        for (const LoadRun& r : runs)
            if (!r.error.empty()) {
                std::cerr << "loads_validation: " << r.key << " failed: " << r.error << "\n";
                return 2;
            }
        auto find = [&](const std::string& key) -> const LoadRun& {
            for (const LoadRun& r : runs)
                if (r.key == key)
                    return r;
            throw std::runtime_error("no run " + key);
        };
        for (const LoadRun& r : runs) {
            std::ofstream c(out / "data" / ("loads_" + r.key + ".csv"));
            c << "t,root_moment_sum,root_moment_disp,root_axial,root_shear_sum,root_shear_disp,"
                 "hub_torque,hub_radial,hub_tangential,max_stress\n";
            for (const Sample& x : r.samples)
                c << x.t << "," << x.Msum << "," << x.Mdisp << "," << x.N << "," << x.Vsum << ","
                  << x.Vdisp << "," << x.hubTorque << "," << x.hubRadial << ","
                  << x.hubTangential << "," << x.stress << "\n";
        }

        Json j;
        j["reference_n"] = nRef;
        j["duration_ex2_s"] = jsonNum(duration2);
        j["stress_mesh"] = stressMesh;
        double worstConsistency = 0;
        for (const std::string ex : {"ex1", "ex2"}) {
            const LoadRun& ref = find(ex + "_n" + std::to_string(nRef));
            Json& rows = j[ex] = Json::array();
            std::printf("%s: RMS differences against the n = %d force summation "
                        "(relative)\n   n  moment:summation  displacement   shear:summation  "
                        "displacement   hub torque\n",
                        ex == "ex1" ? "Example 4.1 (m_t = 0.015 kg)" : "Example 4.2 (CCM, damped)",
                        nRef);
            for (int n : meshes) {
                const LoadRun& r = find(ex + "_n" + std::to_string(n));
                const double ms = rmsDiff(r.samples, ref.samples, &Sample::Msum, &Sample::Msum);
                const double md = rmsDiff(r.samples, ref.samples, &Sample::Mdisp, &Sample::Msum);
                const double vs = rmsDiff(r.samples, ref.samples, &Sample::Vsum, &Sample::Vsum);
                const double vd = rmsDiff(r.samples, ref.samples, &Sample::Vdisp, &Sample::Vsum);
                const double ht =
                    rmsDiff(r.samples, ref.samples, &Sample::hubTorque, &Sample::hubTorque);
                const double own = rmsDiff(r.samples, r.samples, &Sample::Mdisp, &Sample::Msum);
                double peakM = 0, peakS = 0;
                for (const Sample& x : r.samples) {
                    peakM = std::max(peakM, std::abs(x.Msum));
                    peakS = std::max(peakS, x.stress);
                }
                worstConsistency = std::max(worstConsistency, r.consistency / peakM);
                std::printf("  %2d  %14.3e  %12.3e  %16.3e  %12.3e  %11.3e\n", n, ms, md, vs, vd,
                            ht);
                rows.push_back({{"n", n},
                                {"moment_summation", jsonNum(ms)},
                                {"moment_displacement", jsonNum(md)},
                                {"shear_summation", jsonNum(vs)},
                                {"shear_displacement", jsonNum(vd)},
                                {"hub_torque", jsonNum(ht)},
                                {"displacement_vs_own_summation", jsonNum(own)},
                                {"peak_root_moment_Nm", jsonNum(peakM)},
                                {"peak_stress_Pa", jsonNum(peakS)},
                                {"root_consistency_Nm", jsonNum(r.consistency)},
                                {"wall_s", jsonNum(r.wall)}});
            }
        }
        std::printf("root reaction vs force summation at the root: max |tau_hub - (M_z + r_A "
                    "V_y)| / max |M_z| = %.1e\n",
                    worstConsistency);
        const int nCost = 16;
        const Cost c = measureCost(nCost);
        std::printf("cost at n = %d (Example 4.2 state; min of 7 rounds): right-hand side %.2f "
                    "us; force summation at one station %.2f us (%.2fx), displacement %.3f us "
                    "(%.3fx), root reaction %.3f us (%.3fx), max fibre stress over the %d nodes "
                    "%.1f us (%.1fx)\n",
                    nCost, 1e6 * c.rhs, 1e6 * c.summation, c.summation / c.rhs,
                    1e6 * c.displacement, c.displacement / c.rhs, 1e6 * c.rootReaction,
                    c.rootReaction / c.rhs, nCost + 1, 1e6 * c.maxStress, c.maxStress / c.rhs);
        j["root_consistency_relative"] = jsonNum(worstConsistency);
        j["cost"] = {{"n", nCost},
                     {"rhs_us", jsonNum(1e6 * c.rhs)},
                     {"summation_us", jsonNum(1e6 * c.summation)},
                     {"displacement_us", jsonNum(1e6 * c.displacement)},
                     {"root_reaction_us", jsonNum(1e6 * c.rootReaction)},
                     {"max_stress_us", jsonNum(1e6 * c.maxStress)}};
        validation::writeJson(out / "loads.json", j);
        return worstConsistency < 1e-9 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "loads_validation: " << e.what() << "\n";
        return 2;
    }
}
