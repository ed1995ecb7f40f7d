// Flexible links (Beam::carry()) against the model a Simbody user would build
// without flexbeam: a two-link flexible arm whose elbow rides on the tip of the
// first link, both links as rigid-finite-element chains (Wittbrodt's RFE,
// RigidFiniteElements.h, pure Simbody) with m = 8, 16, 32 spring-damper
// elements (4, 8, 16 in the quick run), Richardson-extrapolated to m -> infinity
// from the two finest chains.
//
// The arm moves in a horizontal plane (no gravity). Joint 1 (shoulder) is
// prescribed: a rest-to-rest cycloid of Theta in 0.5 s, then held. Joint 2
// (elbow) is passive with a torsion spring. The elbow housing and the payload
// are carried bodies (Planar mobilizers) in the flexbeam model and welded to
// the last rigid piece in the RFE model.
//
// Writes OUT/links.json and OUT/data/links_*.csv for make_links.py.
// Usage: links_validation [--out DIR] [--full] [--threads N]
#include "PaperExamples.h"
#include "RigidFiniteElements.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

using namespace flexbeam::validation;
using flexbeam::Beam;
using flexbeam::BeamOptions;
using flexbeam::BeamSection;
using flexbeam::BeamSubsystem;
using flexbeam::HistoryRecorder;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// The arm: aluminium strips 50 mm x 5 mm bending in their stiff-less
// direction (rho = 0.675 kg/m, EI = 36.5 N m^2), 0.6 m each; first clamped
// frequency of a bare link 72 rad/s.
struct Arm {
    double rho = 0.675, EI = 36.5, L1 = 0.6, L2 = 0.6, rHub = 0.05;
    double hubMass = 1.0, hubInertia = 0.01;
    double elbowMass = 0.5, elbowInertia = 5e-4;
    double forearmMass = 0.1, forearmInertia = 1e-4, forearmOffset = 0.03;
    double payloadMass = 0.1, payloadInertia = 5e-5;
    double elbowSpring = 2.0; // N m/rad
    double Theta = 1.0, moveTime = 0.5, duration = 1.2;
};

// Shoulder angle: cycloidal rest-to-rest move of Theta in T, then held.
class CycloidMotion : public SimTK::Motion::Custom::Implementation {
public:
    CycloidMotion(double Theta, double T) : Theta_(Theta), T_(T) {}
    SimTK::Motion::Level getLevel(const State&) const override {
        return SimTK::Motion::Position;
    }
    void calcPrescribedPosition(const State& s, int, SimTK::Real* q) const override {
        q[0] = value(s.getTime(), 0);
    }
    void calcPrescribedPositionDot(const State& s, int, SimTK::Real* qd) const override {
        qd[0] = value(s.getTime(), 1);
    }
    void calcPrescribedPositionDotDot(const State& s, int,
                                      SimTK::Real* qdd) const override {
        qdd[0] = value(s.getTime(), 2);
    }

private:
    double Theta_, T_;
    double value(double t, int derivative) const {
        if (t >= T_)
            return derivative == 0 ? Theta_ : 0.0;
        const double tau = t / T_, w = 2 * M_PI;
        switch (derivative) {
        case 0:
            return Theta_ * (tau - std::sin(w * tau) / w);
        case 1:
            return Theta_ / T_ * (1 - std::cos(w * tau));
        default:
            return Theta_ / (T_ * T_) * w * std::sin(w * tau);
        }
    }
};

struct ArmRun {
    std::string key, model; // model: "flexbeam" or "rfe"
    int n = 0;              // FE elements per link, or RFE spring-damper elements
    int modes = 0;          // flexbeam modal reduction (0: FE)
    double Theta = 1.0;
    int pieces = 1; // flexbeam floating frames per link (BeamOptions::floatingFrames)
    // Results on the output grid.
    std::vector<double> t, tip1, tip2, elbow;
    double wall = 0, maxAttachment = 0, energyBudget = 0, motionWork = 0;
    long steps = 0;
    std::string error;
};

// Accuracy far below the model differences looked at (>= 1e-4 relative).
const double kAccuracy = 1e-7, kDtOut = 1e-3;

// Lateral displacement of a point (in Ground) in the frame X_GF: its y in F.
double lateralIn(const Transform& X_GF, const Vec3& p_G) {
    return (~X_GF * p_G)[1];
}

void runArm(ArmRun& r, const Arm& a) {
    const auto wall0 = std::chrono::steady_clock::now();
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    auto rigid = [](double m, double i) {
        return SimTK::Body::Rigid(
            SimTK::MassProperties(m, Vec3(0), SimTK::Inertia(i, i, i)));
    };
    MobilizedBody::Pin shoulder(matter.Ground(), Transform(),
                                rigid(a.hubMass, a.hubInertia), Transform());
    SimTK::Motion::Custom(shoulder, new CycloidMotion(r.Theta, a.moveTime));
    const Transform X_HF1(Vec3(a.rHub, 0, 0));
    BeamSection section;
    section.massPerLength = a.rho;
    section.bendingStiffness = a.EI;
    std::unique_ptr<Beam> link1, link2;
    RigidFiniteElementChain chain1, chain2;
    MobilizedBody elbowBody, forearm, payload;
    if (r.model == "flexbeam") {
        BeamOptions o;
        o.length = a.L1;
        o.numElements = r.n;
        if (r.modes > 0) {
            o.modal.enabled = true;
            o.modal.numModes = r.modes;
        }
        o.floatingFrames = r.pieces;
        o.rangeLimit = flexbeam::validation::kNoRangeWarning;
        link1 = std::make_unique<Beam>(beams, shoulder, X_HF1, section, o);
        elbowBody = MobilizedBody::Planar(
            shoulder, X_HF1, rigid(a.elbowMass, a.elbowInertia), Transform());
        link1->carry(elbowBody, a.L1);
    } else {
        chain1 =
            addRigidFiniteElementChain(forces, shoulder, X_HF1, a.rho, a.EI, a.L1, r.n);
        elbowBody = MobilizedBody::Weld(chain1.tipPiece(),
                                        Transform(Vec3(chain1.tipOffset, 0, 0)),
                                        rigid(a.elbowMass, a.elbowInertia), Transform());
    }
    MobilizedBody::Pin elbowJoint(elbowBody, Transform(),
                                  rigid(a.forearmMass, a.forearmInertia), Transform());
    SimTK::Force::MobilityLinearSpring(forces, elbowJoint, 0, a.elbowSpring, 0);
    const Transform X_JF2(Vec3(a.forearmOffset, 0, 0));
    if (r.model == "flexbeam") {
        BeamOptions o;
        o.length = a.L2;
        o.numElements = r.n;
        if (r.modes > 0) {
            o.modal.enabled = true;
            o.modal.numModes = r.modes;
        }
        o.floatingFrames = r.pieces;
        o.rangeLimit = flexbeam::validation::kNoRangeWarning;
        link2 = std::make_unique<Beam>(beams, elbowJoint, X_JF2, section, o);
        payload = MobilizedBody::Planar(
            elbowJoint, X_JF2, rigid(a.payloadMass, a.payloadInertia), Transform());
        link2->carry(payload, a.L2);
    } else {
        chain2 =
            addRigidFiniteElementChain(forces, elbowJoint, X_JF2, a.rho, a.EI, a.L2, r.n);
        payload = MobilizedBody::Weld(
            chain2.tipPiece(), Transform(Vec3(chain2.tipOffset, 0, 0)),
            rigid(a.payloadMass, a.payloadInertia), Transform());
    }
    // The histories through flexbeam::HistoryRecorder: each link's tip
    // deflection in its root frame (with its rate), the elbow angle, the
    // energy and the motion power (no rate: linear between steps).
    HistoryRecorder rec(system);
    const int nOut = int(std::lround(a.duration / kDtOut));
    rec.setUniformSampleTimes(0, kDtOut, nOut * kDtOut);
    if (link1) {
        rec.addTipDeflection(*link1, "tip1");
        rec.addTipDeflection(*link2, "tip2");
    } else {
        const Vec3 tip1Station(chain1.tipOffset, 0, 0), tip2Station(chain2.tipOffset, 0, 0);
        rec.addChannel(
            "tip1", "m",
            [&](const State& s) {
                return lateralIn(shoulder.getBodyTransform(s) * X_HF1, chain1.tipInGround(s));
            },
            [&, tip1Station](const State& s) {
                return lateralRateInFrame(s, shoulder, X_HF1.R(), chain1.tipPiece(), tip1Station);
            });
        rec.addChannel(
            "tip2", "m",
            [&](const State& s) {
                return lateralIn(elbowJoint.getBodyTransform(s) * X_JF2, chain2.tipInGround(s));
            },
            [&, tip2Station](const State& s) {
                return lateralRateInFrame(s, elbowJoint, X_JF2.R(), chain2.tipPiece(), tip2Station);
            });
    }
    rec.addMobilizerQ(elbowJoint, 0, "elbow", "rad");
    rec.addTotalEnergy(system, beams, "energy");
    rec.addChannel("motion_power", "W",
                   [&](const State& s) { return matter.calcMotionPower(s); });
    // The attachment error of the carried elbow and payload at every step end.
    rec.setStopCondition([&](const State& st) {
        if (link1)
            for (const Beam* b : {link1.get(), link2.get()})
                r.maxAttachment =
                    std::max(r.maxAttachment, b->calcAttachmentError(st, 0).position.norm());
        return false;
    });

    State s = system.realizeTopology();
    system.realize(s, SimTK::Stage::Position);
    beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(kAccuracy);
    try {
        integ.initialize(s);
        rec.run(integ, nOut * kDtOut);
        r.t = rec.getTimes();
        r.tip1 = rec.getValues(rec.findChannel("tip1"));
        r.tip2 = rec.getValues(rec.findChannel("tip2"));
        r.elbow = rec.getValues(rec.findChannel("elbow"));
        const std::vector<double>& E = rec.getValues(rec.findChannel("energy"));
        const std::vector<double>& P = rec.getValues(rec.findChannel("motion_power"));
        for (std::size_t k = 0; k < E.size(); ++k) {
            if (k > 0) r.motionWork += 0.5 * kDtOut * (P[k] + P[k - 1]);
            r.energyBudget = std::max(r.energyBudget, std::abs(E[k] - E[0] - r.motionWork));
        }
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    r.steps = integ.getNumStepsTaken();
    r.wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t k = 0; k < n; ++k)
        s += (a[k] - b[k]) * (a[k] - b[k]);
    return n ? std::sqrt(s / double(n)) : NAN;
}

void writeCsv(const std::filesystem::path& path, const ArmRun& r) {
    std::ofstream f(path);
    f << "t,tip1,tip2,elbow\n";
    f.precision(10);
    for (std::size_t k = 0; k < r.t.size(); ++k)
        f << r.t[k] << "," << r.tip1[k] << "," << r.tip2[k] << "," << r.elbow[k] << "\n";
}

} // namespace

int main(int argc, char** argv) {
    try {
        const CommandLine cl = parseCommandLine(argc, argv);
        if (!cl.ok) {
            std::cerr << "usage: links_validation [--out DIR] [--full] [--threads N]\n";
            return 2;
        }
        const std::filesystem::path out = cl.out;
        std::filesystem::create_directories(out / "data");
        const Arm arm;
        std::vector<ArmRun> runs;
        // Quick: RFE m = 4, 8, 16; --full: 8, 16, 32 (an m = 32 run takes
        // minutes: the chain's springs EI/l make it stiff as m grows).
        const std::vector<int> ms =
            cl.full ? std::vector<int>{8, 16, 32} : std::vector<int>{4, 8, 16};
        // flexbeam's meshes: the quick set runs n = 4 (n = 4 and 8 differ from
        // the chain by the same amount to the printed digits, 1.665e-2 m at
        // Theta = 2: the mesh is converged); the full set shows the mesh
        // convergence with n = 4, 8, 16.
        auto meshesAt = [&](double) {
            return cl.full ? std::vector<int>{4, 8, 16} : std::vector<int>{4};
        };
        // Theta = 0.5 rad (the moderate amplitude: the second-order theory's
        // truncation shrinks faster than the motion) runs in the full set only:
        // its m = 16 chain takes 30 s, the slowest run of the quick set's step.
        const std::vector<double> amplitudes =
            cl.full ? std::vector<double>{1.0, 0.5, 2.0} : std::vector<double>{1.0, 2.0};
        for (double Theta : amplitudes) {
            const std::string sfx = Theta == 1.0 ? "" : Theta == 0.5 ? "_half" : "_double";
            for (int m : ms)
                runs.push_back({"rfe_m" + std::to_string(m) + sfx, "rfe", m, 0, Theta});
            for (int n : meshesAt(Theta))
                runs.push_back(
                    {"flexbeam_n" + std::to_string(n) + sfx, "flexbeam", n, 0, Theta});
            if (Theta == 0.5)
                continue;
            // Floating frames (large deflection): k pieces per link, modal
            // pieces (modes per piece) and FE pieces. At Theta = 2 the quick
            // set adds k = 8 (one element per piece): the error of k = 4 is
            // the pieces' second-order truncation (it falls like k^-3: 6.8e-4
            // -> 8.3e-5 m against the m = 16/32 chain), so the cheapest way
            // to the accuracy of a fine chain is more frames (the run takes
            // about 25 s). --full adds the slow ones: FE pieces (k = 4 takes
            // 15 s and agrees with the modal pieces to the printed digits;
            // k = 2's junction is stiff at the large swing), 1-mode pieces
            // (short pieces' modes are fast) and k = 8 at Theta = 1.
            std::vector<std::pair<int, int>> splits{{2, 2}, {4, 2}};
            if (Theta == 2.0 || cl.full)
                splits.push_back({8, 2});
            if (cl.full)
                splits.insert(splits.end(), {{4, 0}, {2, 0}, {4, 1}, {8, 1}});
            for (const auto& [k, modes] : splits)
                runs.push_back({"flexbeam_n8_k" + std::to_string(k) +
                                    (modes ? "_modal" + std::to_string(modes) : "") + sfx,
                                "flexbeam", 8, modes, Theta, k});
        }
        runs.push_back({"flexbeam_n8_modal3", "flexbeam", 8, 3, 1.0});
        if (const char* only = std::getenv("FLEXBEAM_LINKS_ONLY")) { // debugging one run
            std::vector<ArmRun> kept;
            for (const ArmRun& r : runs)
                if (r.key == only)
                    kept.push_back(r);
            runs = kept;
        }
        // Worker threads, one independent Simbody system per run, the slow
        // runs started first (the finest chains, m^3 in cost, and the k = 8
        // arms) so that no thread is left with one of them at the end.
        std::vector<std::size_t> order(runs.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        auto slow = [&](std::size_t i) {
            return runs[i].model == "rfe" ? runs[i].n >= ms[2] : runs[i].pieces >= 8;
        };
        std::stable_partition(order.begin(), order.end(), slow);
        std::size_t done = 0;
        flexbeam::parallelFor(
            runs.size(), cl.threads, [&](std::size_t i) { runArm(runs[order[i]], arm); },
            [&](std::size_t i) {
                std::printf("links: %s done (%zu/%zu)\n", runs[order[i]].key.c_str(), ++done,
                            runs.size());
                std::fflush(stdout);
            });
        std::map<std::string, const ArmRun*> byKey;
        std::vector<std::pair<std::string, std::string>> failedSplits;
        for (const ArmRun& r : runs) {
            if (!r.error.empty() && r.pieces > 1) { // reported, not fatal
                std::cerr << "links_validation: " << r.key << " FAILED: " << r.error << "\n";
                failedSplits.emplace_back(r.key, r.error);
                continue;
            }
            if (!r.error.empty()) {
                std::cerr << "links_validation: " << r.key << " failed: " << r.error
                          << "\n";
                return 2;
            }
            byKey[r.key] = &r;
            writeCsv(out / "data" / ("links_" + r.key + ".csv"), r);
        }

        // Richardson extrapolation of the RFE chain (second order in 1/m).
        using Json = nlohmann::ordered_json;
        Json j;
        Json& armJson = j["arm"];
        armJson["L1_m"] = jsonNum(arm.L1);
        armJson["L2_m"] = jsonNum(arm.L2);
        armJson["rho_kg_m"] = jsonNum(arm.rho);
        armJson["EI_N_m2"] = jsonNum(arm.EI);
        armJson["elbow_kg"] = jsonNum(arm.elbowMass);
        armJson["payload_kg"] = jsonNum(arm.payloadMass);
        armJson["elbow_spring_N_m_rad"] = jsonNum(arm.elbowSpring);
        armJson["move_s"] = jsonNum(arm.moveTime);
        armJson["duration_s"] = jsonNum(arm.duration);
        armJson["accuracy"] = jsonNum(kAccuracy);
        armJson["rfe_m"] = {ms[0], ms[1], ms[2]};
        armJson["extrapolated_from"] = {ms[1], ms[2]};
        for (double Theta : amplitudes) {
            const std::string sfx = Theta == 1.0 ? "" : Theta == 0.5 ? "_half" : "_double";
            const std::string m0 = std::to_string(ms[0]), m1 = std::to_string(ms[1]),
                              m2 = std::to_string(ms[2]);
            const ArmRun &coarse = *byKey.at("rfe_m" + m0 + sfx),
                         &mid = *byKey.at("rfe_m" + m1 + sfx),
                         &fine = *byKey.at("rfe_m" + m2 + sfx);
            ArmRun ext = fine;
            ext.key = "rfe_extrapolated" + sfx;
            for (std::size_t k = 0; k < ext.t.size(); ++k) {
                ext.tip1[k] += (fine.tip1[k] - mid.tip1[k]) / 3;
                ext.tip2[k] += (fine.tip2[k] - mid.tip2[k]) / 3;
                ext.elbow[k] += (fine.elbow[k] - mid.elbow[k]) / 3;
            }
            writeCsv(out / "data" / ("links_" + ext.key + ".csv"), ext);
            auto order = [](const std::vector<double>& a, const std::vector<double>& b,
                            const std::vector<double>& c) {
                return std::log2(rms(a, b) / rms(b, c));
            };
            Json& c = j[sfx.empty() ? "theta1" : sfx == "_half" ? "theta0.5" : "theta2"];
            c["theta_rad"] = jsonNum(coarse.Theta);
            c["rfe_observed_order"] = {
                {"tip1", jsonNum(order(coarse.tip1, mid.tip1, fine.tip1))},
                {"tip2", jsonNum(order(coarse.tip2, mid.tip2, fine.tip2))},
                {"elbow", jsonNum(order(coarse.elbow, mid.elbow, fine.elbow))}};
            c["amplitude"] = {{"tip1_m", jsonNum(maxAbs(ext.tip1))},
                              {"tip2_m", jsonNum(maxAbs(ext.tip2))},
                              {"elbow_rad", jsonNum(maxAbs(ext.elbow))}};
            Json& caseRuns = c["runs"] = Json::object();
            for (const ArmRun& r : runs) {
                if (r.Theta != coarse.Theta || !r.error.empty())
                    continue;
                caseRuns[r.key] = {{"model", r.model},
                                   {"n", r.n},
                                   {"modes", r.modes},
                                   {"pieces", r.pieces},
                                   {"rms_tip1_m", jsonNum(rms(r.tip1, ext.tip1))},
                                   {"rms_tip2_m", jsonNum(rms(r.tip2, ext.tip2))},
                                   {"rms_elbow_rad", jsonNum(rms(r.elbow, ext.elbow))},
                                   {"wall_s", jsonNum(r.wall)},
                                   {"steps", r.steps},
                                   {"max_attachment_error_m", jsonNum(r.maxAttachment)},
                                   {"energy_budget_J", jsonNum(r.energyBudget)},
                                   {"motion_work_J", jsonNum(r.motionWork)}};
            }
            const int nFinest = meshesAt(coarse.Theta).back();
            const ArmRun& fb = *byKey.at("flexbeam_n" + std::to_string(nFinest) + sfx);
            std::printf("\nTwo-link flexible arm, Theta = %.1f rad (RFE observed order: "
                        "tip1 %.2f, "
                        "tip2 %.2f, elbow %.2f)\n",
                        coarse.Theta, order(coarse.tip1, mid.tip1, fine.tip1),
                        order(coarse.tip2, mid.tip2, fine.tip2),
                        order(coarse.elbow, mid.elbow, fine.elbow));
            std::printf("  amplitudes: tip1 %.4f m, tip2 %.4f m, elbow %.4f rad\n",
                        maxAbs(ext.tip1), maxAbs(ext.tip2), maxAbs(ext.elbow));
            std::printf("  %-22s %12s %12s %12s %8s\n", "model", "rms tip1 [m]",
                        "rms tip2 [m]", "rms elbow", "wall [s]");
            for (const ArmRun& r : runs)
                if (r.Theta == coarse.Theta && r.error.empty())
                    std::printf("  %-22s %12.3e %12.3e %12.3e %8.2f\n", r.key.c_str(),
                                rms(r.tip1, ext.tip1), rms(r.tip2, ext.tip2),
                                rms(r.elbow, ext.elbow), r.wall);
            std::printf(
                "  flexbeam n = %d: energy budget error %.2e J of motion work %.3f J, "
                "max attachment error %.2e m\n",
                nFinest, fb.energyBudget, fb.motionWork, fb.maxAttachment);
        }
        Json& failed = j["failed_runs"] = Json::object();
        for (auto [key, msg] : failedSplits) {
            for (char& c : msg) // as links.json has always carried the message
                if (c == '"' || c == '\n' || c == '\\')
                    c = ' ';
            failed[key] = msg;
        }
        writeJson(out / "links.json", j);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "links_validation: " << e.what() << "\n";
        return 2;
    }
}
