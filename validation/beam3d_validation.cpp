// 3-D beams against published numbers and independent solutions:
//  A. a uniform cantilever rotating about an axis normal to it: flapwise (out
//     of the plane of rotation) frequencies against Wright, Smith, Thresher &
//     Wang (1982), Table 1 (also Hodges & Rutkowski 1981), and against a
//     shooting solution of the differential equation (tests/reference/
//     RotatingCantilever.h); lead-lag (in plane) against lambda_flap^2 - T^2;
//     the TLM's flap frequencies, which do not stiffen;
//  B. the same with a hub radius and a tip mass (shooting solution only);
//  C. the propeller moment on the twist of a spinning beam (closed form);
//  D. a blade spun up in Simbody under gravity along the spin axis: its
//     out-of-plane droop at each plateau speed against the static solution of
//     the rotating cantilever's equation (CCM), the TLM's droop that does not
//     change with speed.
// Writes OUT/beam3d.json and OUT/data/beam3d_*.csv for make_beam3d.py.
// Usage: beam3d_validation [--out DIR] [--full] [--threads N]
#include "PaperExamples.h"
#include "TestSupport.h"
#include "reference/RotatingCantilever.h"

#include <Eigen/Dense>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

using namespace flexbeam;
using flexbeam::validation::CommandLine;
using flexbeam::validation::jsonNum;
using flexbeam::validation::jsonNums;
using Json = nlohmann::ordered_json;
using flexbeam::validation::parseCommandLine;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

using Dof = BeamMesh::Dof;

// Wright et al. (1982), Table 1: lambda_k = omega_k sqrt(rho L^4 / EI) of the
// first three flapwise modes of a uniform cantilever, hub radius 0, against
// T = Omega sqrt(rho L^4 / EI).
struct PublishedRow {
    double T, lambda[3];
};
const PublishedRow kWright[] = {
    {0, {3.5160, 22.0345, 61.6972}},  {1, {3.6816, 22.1810, 61.8418}},
    {2, {4.1373, 22.6149, 62.2732}},  {3, {4.7973, 23.3203, 62.9850}},
    {4, {5.5850, 24.2733, 63.9668}},  {5, {6.4495, 25.4461, 65.2050}},
    {6, {7.3604, 26.8091, 66.6840}},  {8, {9.2568, 29.9954, 70.2930}},
    {10, {11.2023, 33.6404, 74.6493}}, {12, {13.1702, 37.6031, 79.6145}},
};

std::vector<int> dofsOf(const BeamModel& m, std::initializer_list<Dof> kinds) {
    std::vector<int> r;
    for (int node = 1; node <= m.numElements(); ++node)
        for (Dof d : kinds)
            r.push_back(m.dofIndex(node, d));
    return r;
}

// lambda of the lowest k modes of a DOF family at spin Omega (hub radius r).
std::vector<double> familyLambdas(const BeamModel& m, const std::vector<int>& dofs,
                                  double Omega, double r, double t, int k) {
    const Eigen::MatrixXd K = test::spinStiffness(m, Omega, r), M = m.mass().toDense();
    Eigen::MatrixXd Kf(dofs.size(), dofs.size()), Mf(dofs.size(), dofs.size());
    for (std::size_t i = 0; i < dofs.size(); ++i)
        for (std::size_t j = 0; j < dofs.size(); ++j) {
            Kf(i, j) = 0.5 * (K(dofs[i], dofs[j]) + K(dofs[j], dofs[i]));
            Mf(i, j) = M(dofs[i], dofs[j]);
        }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kf, Mf);
    std::vector<double> l;
    for (int i = 0; i < k; ++i)
        l.push_back(std::sqrt(std::max(0.0, es.eigenvalues()[i])) * t);
    return l;
}

// Part D: the blade. rho = 1 kg/m, L = 2 m, flap EI_y = 500 N m^2 (weak),
// lag EI_z = 2000 N m^2, GJ = 200 N m^2, section inertias (rho I_p, rho I_y,
// rho I_z) = (1e-3, 1e-4, 9e-4) kg m, root at r = 0.2 m, tip mass 0.5 kg;
// first flap frequency at rest 19.6 rad/s.
struct Blade {
    double rho = 1.0, L = 2.0, EIflap = 500, EIlag = 2000, GJ = 200;
    double jx = 1e-3, jy = 1e-4, jz = 9e-4, r = 0.2, tipMass = 0.5, g = 9.81;
    double spinUp = 3.0, hold = 3.0, damping = 4.0; // s, s, 1/s (b1, all families)
    int elements = 6;
};

BeamSection bladeSection(const Blade& b) {
    BeamSection s;
    s.massPerLength = b.rho;
    s.bendingStiffness = b.EIlag;
    s.outOfPlaneBendingStiffness = b.EIflap;
    s.torsionalStiffness = b.GJ;
    s.polarInertiaPerLength = b.jx;
    s.rotaryInertiaY = b.jy;
    s.rotaryInertiaZ = b.jz;
    return s;
}

// Kane's spin-up profile: Omega(t) = Omega_f / T (t - T / 2 pi sin(2 pi t / T))
// for t < T, then Omega_f (smooth acceleration, zero at both ends).
class SpinUp : public SimTK::Motion::Custom::Implementation {
public:
    SpinUp(double Wf, double T) : Wf_(Wf), T_(T) {}
    SimTK::Motion::Level getLevel(const State&) const override { return SimTK::Motion::Position; }
    void calcPrescribedPosition(const State& s, int, SimTK::Real* q) const override {
        q[0] = value(s.getTime(), 0);
    }
    void calcPrescribedPositionDot(const State& s, int, SimTK::Real* qd) const override {
        qd[0] = value(s.getTime(), 1);
    }
    void calcPrescribedPositionDotDot(const State& s, int, SimTK::Real* qdd) const override {
        qdd[0] = value(s.getTime(), 2);
    }
    double value(double t, int d) const {
        const double w = 2 * M_PI / T_;
        if (t >= T_) {
            const double theta = Wf_ * (T_ / 2 + (t - T_));
            return d == 0 ? theta : d == 1 ? Wf_ : 0.0;
        }
        switch (d) {
        case 0: return Wf_ / T_ * (t * t / 2 + (std::cos(w * t) - 1) / (w * w));
        case 1: return Wf_ / T_ * (t - std::sin(w * t) / w);
        default: return Wf_ / T_ * (1 - std::cos(w * t));
        }
    }

private:
    double Wf_, T_;
};

struct DroopRun {
    DeformationModel model;
    double Omega;
    std::string key;
    std::vector<double> t, omega, flap, lag, twist;
    double droop = 0, wall = 0, ode = 0;
    // The steady state at Omega found directly (solveSteadyState), its cost
    // and stability.
    double steadyDroop = 0, steadyWall = 0, steadyLambdaMin = 0;
    bool steadyStable = false;
    std::string error;
    std::string diverged; // the divergence stop's message (the TLM above its critical rate)
};

// The blade on its hub under gravity along the spin axis; the hub follows
// Kane's spin-up to Omega, or Motion::Steady at Omega (@p steady).
struct BladeModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;
    BladeModel(const Blade& b, DeformationModel model, double Omega, bool steady) {
        const Vec3 g(0, 0, -b.g);
        SimTK::Force::Gravity(forces, matter, g);
        beams.setGravity(g);
        hub = MobilizedBody::Pin(matter.Ground(), Transform(),
                                 SimTK::Body::Rigid(SimTK::MassProperties(
                                     5.0, Vec3(0), SimTK::Inertia(0.1))),
                                 Transform());
        if (steady)
            SimTK::Motion::Steady(hub, Omega);
        else
            SimTK::Motion::Custom(hub, new SpinUp(Omega, b.spinUp));
        BeamOptions o;
        o.length = b.L;
        o.numElements = b.elements;
        o.model = model;
        o.outOfPlaneBending = true; // (torsion is checked in C; gravity does not twist)
        o.tipMass = b.tipMass;
        o.rayleighMass = b.damping;
        beam = std::make_unique<Beam>(beams, hub, Transform(Vec3(b.r, 0, 0)), bladeSection(b), o);
    }
};

void runDroop(DroopRun& run, const Blade& b) {
    try {
        {
            const auto t0 = std::chrono::steady_clock::now();
            BladeModel steady(b, run.model, run.Omega, true);
            State s = steady.system.realizeTopology();
            const BeamSubsystem::StaticSolution sol = steady.beams.solveSteadyState(s);
            run.steadyDroop = steady.beam->getTipOutOfPlaneDeflection(s);
            run.steadyStable = sol.stable;
            run.steadyLambdaMin = sol.smallestStiffnessEigenvalue;
            run.steadyWall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        const auto t0 = std::chrono::steady_clock::now();
        BladeModel spin(b, run.model, run.Omega, false);
        SimTK::MultibodySystem& system = spin.system;
        BeamSubsystem& beams = spin.beams;
        MobilizedBody::Pin& hub = spin.hub;
        Beam& beam = *spin.beam;
        const Vec3 g(0, 0, -b.g);
        State s = system.realizeTopology();
        // Start at the static droop at rest (K q = F_gravity).
        const BeamModel& m = beam.getModel();
        const Eigen::VectorXd q0 =
            BandCholesky(m.stiffness()).solve(Eigen::VectorXd(m.inertia().u03 * g[2]));
        beam.setQ(s, toSimTK(q0));
        // The history through flexbeam::HistoryRecorder, every 20 ms.
        const double end = b.spinUp + b.hold;
        const int nOut = int(std::lround(end * 50));
        flexbeam::HistoryRecorder rec(system);
        std::vector<double> times;
        for (int k = 1; k <= nOut; ++k) times.push_back(k / 50.0);
        rec.setSampleTimes(times);
        rec.addMobilizerU(hub, 0, "omega", "rad/s");
        rec.addTipOutOfPlaneDeflection(beam, "flap");
        rec.addTipDeflection(beam, "lag");
        rec.addTipTwist(beam, "twist");
        SimTK::RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-6);
        integ.initialize(s);
        const flexbeam::HistoryRunResult res = rec.run(integ, end);
        // A run the divergence stop ends is a result (the TLM spun above its
        // critical lag rate diverges in plane), reported as such.
        if (res.end != flexbeam::HistoryRunResult::End::ReachedFinalTime) {
            run.diverged = beams.getDivergenceMessage();
            if (run.diverged.empty())
                run.error = "stopped at t = " + std::to_string(res.time) + " s";
        }
        run.t = rec.getTimes();
        run.omega = rec.getValues(0);
        run.flap = rec.getValues(1);
        run.lag = rec.getValues(2);
        run.twist = rec.getValues(3);
        double sum = 0;
        int count = 0;
        for (std::size_t k = 0; k < run.t.size(); ++k)
            if (run.t[k] > end - 0.5) {
                sum += run.flap[k];
                ++count;
            }
        run.droop = count ? sum / count : NAN;
        run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } catch (const std::exception& e) {
        run.error = e.what();
    }
}

} // namespace

int main(int argc, char** argv) {
    try {
        const CommandLine cl = parseCommandLine(argc, argv);
        if (!cl.ok) {
            std::cerr << "usage: beam3d_validation [--out DIR] [--full] [--threads N]\n";
            return 2;
        }
        const std::filesystem::path out = cl.out;
        std::filesystem::create_directories(out / "data");
        Json j;
        int failures = 0;

        // A. Wright et al.'s cantilever: EI_y = EI_z, no hub radius, no tip.
        const int n = cl.full ? 32 : 16;
        BeamSection s;
        s.massPerLength = 0.7;
        s.bendingStiffness = 9.0;
        BeamOptions o;
        o.length = 1.8;
        o.numElements = n;
        o.outOfPlaneBending = true;
        const double t = std::sqrt(s.massPerLength * std::pow(o.length, 4) / s.bendingStiffness);
        const BeamModel ccm(s, o);
        o.model = DeformationModel::TLM;
        const BeamModel tlm(s, o);
        const auto flap = dofsOf(ccm, {Dof::OutOfPlane, Dof::OutOfPlaneSlope});
        const auto lag = dofsOf(ccm, {Dof::Transverse, Dof::Slope});
        std::printf("A. rotating cantilever, flapwise lambda_1..3 (n = %d)\n", n);
        std::printf("   T   published (Wright et al.)     shooting ODE             flexbeam "
                    "CCM              max rel. error\n");
        Json& freq = j["frequencies"];
        freq["n"] = n;
        Json& rows = freq["rows"] = Json::array();
        double worstFlap = 0, worstLag = 0, worstOde = 0;
        for (const PublishedRow& row : kWright) {
            reference::RotatingCantilever rc;
            rc.speed = row.T;
            rc.steps = 2000;
            const std::vector<double> ode = rc.flapwise(3);
            const double Omega = row.T / t;
            const std::vector<double> f = familyLambdas(ccm, flap, Omega, 0, t, 3);
            const std::vector<double> l = familyLambdas(ccm, lag, Omega, 0, t, 3);
            const std::vector<double> ft = familyLambdas(tlm, flap, Omega, 0, t, 3);
            std::vector<double> pub(row.lambda, row.lambda + 3), lagPub;
            double ef = 0, el = 0, eo = 0;
            for (int k = 0; k < 3; ++k) {
                lagPub.push_back(std::sqrt(pub[k] * pub[k] - row.T * row.T));
                ef = std::max(ef, std::abs(f[k] / pub[k] - 1));
                el = std::max(el, std::abs(l[k] / lagPub[k] - 1));
                eo = std::max(eo, std::abs(ode[k] / pub[k] - 1));
            }
            worstFlap = std::max(worstFlap, ef);
            worstLag = std::max(worstLag, el);
            worstOde = std::max(worstOde, eo);
            std::printf("  %3.0f  %8.4f %8.4f %8.4f  %8.4f %8.4f %8.4f  %8.4f %8.4f %8.4f  "
                        "%.1e\n",
                        row.T, pub[0], pub[1], pub[2], ode[0], ode[1], ode[2], f[0], f[1], f[2],
                        ef);
            rows.push_back({{"T", jsonNum(row.T)}, {"published", jsonNums(pub)},
                            {"ode", jsonNums(ode)}, {"flap", jsonNums(f)}, {"lag", jsonNums(l)},
                            {"lag_published", jsonNums(lagPub)}, {"tlm_flap", jsonNums(ft)}});
        }
        freq["worst_flap"] = jsonNum(worstFlap);
        freq["worst_lag"] = jsonNum(worstLag);
        freq["worst_ode"] = jsonNum(worstOde);
        std::printf("   worst relative error: flap %.1e, lag %.1e, shooting ODE vs table %.1e\n",
                    worstFlap, worstLag, worstOde);
        // The table has 4 decimals; the FE (n = 16) is converged to < 1e-5.
        if (worstFlap > 1.5e-4 || worstLag > 1.5e-4 || worstOde > 2e-5) {
            std::printf("   CHECK FAILED: rotating cantilever frequencies\n");
            ++failures;
        }

        // B. Hub radius and tip mass, against the shooting solution.
        std::printf("B. hub radius delta = r/L and tip mass mu = m_t/(rho L), T = 6\n");
        Json& hub = j["hub"] = Json::array();
        double worstHub = 0;
        for (double delta : {0.0, 0.5, 1.0})
            for (double mu : {0.0, 0.5}) {
                BeamOptions oh = o;
                oh.model = DeformationModel::CCM;
                oh.tipMass = mu * s.massPerLength * o.length;
                const BeamModel mh(s, oh);
                reference::RotatingCantilever rc;
                rc.speed = 6;
                rc.hubRadius = delta;
                rc.tipMass = mu;
                rc.steps = 2000;
                const std::vector<double> ode = rc.flapwise(3);
                const std::vector<double> f =
                    familyLambdas(mh, flap, rc.speed / t, delta * o.length, t, 3);
                const std::vector<double> l =
                    familyLambdas(mh, lag, rc.speed / t, delta * o.length, t, 3);
                double e = 0;
                for (int k = 0; k < 3; ++k)
                    e = std::max({e, std::abs(f[k] / ode[k] - 1),
                                  std::abs(l[k] / std::sqrt(ode[k] * ode[k] - 36) - 1)});
                worstHub = std::max(worstHub, e);
                std::printf("   delta %.1f mu %.1f: ODE %8.4f %8.4f %8.4f  flexbeam %8.4f "
                            "%8.4f %8.4f  (max rel. error %.1e, lag included)\n",
                            delta, mu, ode[0], ode[1], ode[2], f[0], f[1], f[2], e);
                hub.push_back({{"delta", jsonNum(delta)}, {"mu", jsonNum(mu)}, {"T", 6},
                               {"ode", jsonNums(ode)}, {"flap", jsonNums(f)},
                               {"lag", jsonNums(l)}, {"error", jsonNum(e)}});
            }
        if (worstHub > 1e-4) {
            std::printf("   CHECK FAILED: hub radius / tip mass\n");
            ++failures;
        }

        // C. Propeller moment: omega^2 - omega_0^2 = Omega^2 (j_z - j_y) / j_x.
        Blade blade;
        blade.elements = cl.full ? 12 : 6;
        BeamOptions ot;
        ot.length = blade.L;
        ot.numElements = n;
        ot.torsion = true;
        const BeamModel mt(bladeSection(blade), ot);
        const auto twist = dofsOf(mt, {Dof::Twist});
        const std::vector<double> w0 = familyLambdas(mt, twist, 0.0, 0.0, 1.0, 3);
        std::printf("C. twist frequencies of the blade (rad/s) against Omega\n");
        Json& torsion = j["torsion"] = Json::array();
        double worstTwist = 0;
        for (double Omega : {0.0, 10.0, 20.0, 30.0, 40.0}) {
            const std::vector<double> w = familyLambdas(mt, twist, Omega, blade.r, 1.0, 3);
            std::vector<double> expected;
            double e = 0;
            for (int k = 0; k < 3; ++k) {
                expected.push_back(std::sqrt(w0[k] * w0[k] + Omega * Omega *
                                                                  (blade.jz - blade.jy) /
                                                                  blade.jx));
                e = std::max(e, std::abs(w[k] / expected[k] - 1));
            }
            worstTwist = std::max(worstTwist, e);
            std::printf("   Omega %4.0f: %8.3f %8.3f %8.3f (closed form %8.3f %8.3f %8.3f)\n",
                        Omega, w[0], w[1], w[2], expected[0], expected[1], expected[2]);
            torsion.push_back({{"Omega", jsonNum(Omega)}, {"flexbeam", jsonNums(w)},
                               {"expected", jsonNums(expected)}});
        }
        if (worstTwist > 1e-9) {
            std::printf("   CHECK FAILED: propeller moment\n");
            ++failures;
        }

        // D. Spin-up under gravity along the spin axis.
        std::vector<DroopRun> runs;
        for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM})
            for (double Omega : {0.0, 10.0, 20.0, 30.0}) {
                DroopRun r;
                r.model = model;
                r.Omega = Omega;
                r.key = std::string(model == DeformationModel::CCM ? "ccm" : "tlm") + "_W" +
                        std::to_string(int(Omega));
                r.ode = reference::staticFlapDroop(blade.EIflap, blade.rho, blade.L, Omega,
                                                   blade.r, blade.tipMass, blade.g);
                runs.push_back(std::move(r));
            }
        std::size_t done = 0;
        flexbeam::parallelFor(
            runs.size(), cl.threads, [&](std::size_t i) { runDroop(runs[i], blade); },
            [&](std::size_t i) {
                std::printf("D. spin-up %s done (%zu/%zu)\n", runs[i].key.c_str(), ++done,
                            runs.size());
                std::fflush(stdout);
            });
        const double rest = reference::staticFlapDroop(blade.EIflap, blade.rho, blade.L, 0,
                                                       blade.r, blade.tipMass, blade.g);
        std::printf("D. tip droop at the end of each spin-up (m); static ODE solution\n");
        Json& droop = j["droop"];
        droop["rest_ode"] = jsonNum(rest);
        droop["L"] = jsonNum(blade.L);
        droop["elements"] = blade.elements;
        droop["spin_up_s"] = jsonNum(blade.spinUp);
        droop["hold_s"] = jsonNum(blade.hold);
        Json& droopRuns = droop["runs"] = Json::array();
        double worstDroop = 0, worstSteady = 0;
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const DroopRun& r = runs[i];
            if (!r.error.empty()) {
                std::cerr << "beam3d_validation: " << r.key << " failed: " << r.error << "\n";
                return 2;
            }
            std::ofstream c(out / "data" / ("beam3d_droop_" + r.key + ".csv"));
            c << "t,omega,flap,lag,twist\n";
            c.precision(10);
            for (std::size_t k = 0; k < r.t.size(); ++k)
                c << r.t[k] << "," << r.omega[k] << "," << r.flap[k] << "," << r.lag[k] << ","
                  << r.twist[k] << "\n";
            const double err = r.droop / r.ode - 1;
            if (r.model == DeformationModel::CCM)
                worstDroop = std::max(worstDroop, r.diverged.empty() ? std::abs(err) : INFINITY);
            if (r.diverged.empty())
                std::printf("   %-8s Omega %4.0f rad/s (T = %.2f): droop %.6f, ODE %.6f (%+.2e); "
                            "wall %.1f s\n",
                            r.key.c_str(), r.Omega,
                            r.Omega * std::sqrt(blade.rho * std::pow(blade.L, 4) / blade.EIflap),
                            r.droop, r.ode, err, r.wall);
            else
                std::printf("   %-8s Omega %4.0f rad/s: DIVERGED (%s); wall %.1f s\n",
                            r.key.c_str(), r.Omega, r.diverged.c_str(), r.wall);
            std::printf("            steady state solved directly: droop %.6f (%+.2e from the "
                        "ODE), %s (lambda_min %.4g 1/s^2), %.3f s\n",
                        r.steadyDroop, r.steadyDroop / r.ode - 1,
                        r.steadyStable ? "stable" : "UNSTABLE", r.steadyLambdaMin, r.steadyWall);
            droopRuns.push_back({{"key", r.key},
                                 {"model", r.model == DeformationModel::CCM ? "CCM" : "TLM"},
                                 {"Omega", jsonNum(r.Omega)}, {"droop", jsonNum(r.droop)},
                                 {"ode", jsonNum(r.ode)}, {"wall_s", jsonNum(r.wall)},
                                 {"end_time_s", jsonNum(r.t.empty() ? NAN : r.t.back())},
                                 {"diverged", r.diverged},
                                 {"steady_droop", jsonNum(r.steadyDroop)},
                                 {"steady_stable", r.steadyStable},
                                 {"steady_lambda_min", jsonNum(r.steadyLambdaMin)},
                                 {"steady_wall_s", jsonNum(r.steadyWall)}});
            if (r.model == DeformationModel::CCM)
                worstSteady = std::max(worstSteady, std::abs(r.steadyDroop / r.ode - 1));
        }
        droop["worst_ccm"] = jsonNum(worstDroop);
        droop["worst_ccm_steady"] = jsonNum(worstSteady);
        if (worstSteady > 1e-3) {
            std::printf("   CHECK FAILED: CCM steady-state droop\n");
            ++failures;
        }
        if (worstDroop > 1e-3) {
            std::printf("   CHECK FAILED: CCM droop\n");
            ++failures;
        }
        j["failures"] = failures;
        flexbeam::validation::writeJson(out / "beam3d.json", j);
        std::printf("beam3d: %s\n", failures ? "CHECKS FAILED" : "all checks ok");
        return failures ? 1 : 0;
    } catch (const std::exception& e) {
        std::cerr << "beam3d_validation: " << e.what() << "\n";
        return 2;
    }
}
