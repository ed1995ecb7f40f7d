// Loads on the beam (BeamLoad.h): the applied loads against closed forms and
// the literature.
//  - closed forms: a 3-D TLM cantilever (the strip of test_beam_loads, n = 6)
//    under a tip force in both planes, a tip moment in both planes, a uniform
//    load in both planes, a tip torque and a uniform torque: the deflections,
//    slopes and twists at every node against the beam-theory closed forms
//    (Hermite cubics and linear twist elements are exact at the nodes);
//  - a follower end moment bends the unit cantilever split into k floating
//    frames (one element per piece) into a circular arc of radius EI/M, at
//    theta = pi/2 ... 2 pi, k = 8, 16, 32 (tests/FollowerLoadCases.h);
//  - Beck's column: a follower tangential compressive tip force; the flutter
//    boundary of the modal analysis by bisection against Beck's 20.05 and
//    the exact frequency equation (tests/reference/BeckColumn.h), the first
//    two eigenvalues against the load, and the dead force's divergence;
//  - a per-section LoadFunction that reimplements the built-in linear air
//    drag (BeamOptions::linearDrag): two simulations of a spin-up of
//    Example 4.2's hub and beam with a fixed-step integrator, TLM and CCM.
//
// Writes OUT/beam_loads.json and OUT/data/beam_loads_*.csv for
// make_beam_loads.py. Exit 1 if a figure misses its target.
// Usage: beam_loads_validation [--out DIR] [--full]

#include "FollowerLoadCases.h"
#include "PaperExamples.h"
#include "harness/Signals.h"
#include "reference/BeckColumn.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace flexbeam;
using flexbeam::validation::jsonNum;
using Json = nlohmann::ordered_json;
using SimTK::MobilizedBody;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------
// Closed forms.

struct ClosedFormCase {
    std::string name;
    double error = 0;        // max over the nodes of |value - exact|, over max |exact|
    double polished = 0;     // the same after Newton to round-off
    int iterations = 0;
};

// The strip of test_beam_loads: L = 1.5 m, EI_z = 150, EI_y = 90, GJ = 40.
BeamSection strip() {
    BeamSection s;
    s.massPerLength = 2.0;
    s.axialStiffness = 2e7;
    s.bendingStiffness = 150.0;
    s.outOfPlaneBendingStiffness = 90.0;
    s.torsionalStiffness = 40.0;
    s.polarInertiaPerLength = 1e-4;
    return s;
}

std::vector<ClosedFormCase> closedForms(int n) {
    const BeamSection sec = strip();
    const double L = 1.5, EIz = sec.bendingStiffness, EIy = sec.outOfPlaneBendingStiffness,
                 GJ = sec.torsionalStiffness;
    const double P = 2.0, Q = -3.0, Mz = 1.5, My = 0.7, T = 0.8, w = 4.0, wz = -2.5, t = 0.6;
    struct Load {
        const char* name;
        bool point;
        Vec3 force, moment;
    };
    const std::vector<Load> loads = {
        {"tip force y", true, Vec3(0, P, 0), Vec3(0)},
        {"tip force z", true, Vec3(0, 0, Q), Vec3(0)},
        {"tip moment z", true, Vec3(0), Vec3(0, 0, Mz)},
        {"tip moment y", true, Vec3(0), Vec3(0, My, 0)},
        {"uniform load y", false, Vec3(0, w, 0), Vec3(0)},
        {"uniform load z", false, Vec3(0, 0, wz), Vec3(0)},
        {"tip torque", true, Vec3(0), Vec3(T, 0, 0)},
        {"uniform torque", false, Vec3(0), Vec3(t, 0, 0)}};
    // Exact (v, v', w, w', phi) at x.
    auto exact = [&](const Load& l, double x) {
        std::array<double, 5> e{0, 0, 0, 0, 0};
        const Vec3 f = l.force, m = l.moment;
        if (l.point) {
            // Tip force: v = F x^2 (3L - x) / 6EI; tip moment about z:
            // v = M x^2 / 2EI; about y: w = -M x^2 / 2EI_y; torque: T x / GJ.
            e[0] = f[1] * x * x * (3 * L - x) / (6 * EIz) + m[2] * x * x / (2 * EIz);
            e[1] = f[1] * x * (2 * L - x) / (2 * EIz) + m[2] * x / EIz;
            e[2] = f[2] * x * x * (3 * L - x) / (6 * EIy) - m[1] * x * x / (2 * EIy);
            e[3] = f[2] * x * (2 * L - x) / (2 * EIy) - m[1] * x / EIy;
            e[4] = m[0] * x / GJ;
        } else {
            // Uniform q: v = q x^2 (6L^2 - 4Lx + x^2) / 24EI; torque t:
            // phi = t (L x - x^2/2) / GJ.
            auto v = [&](double q, double EI) {
                return q * x * x * (6 * L * L - 4 * L * x + x * x) / (24 * EI);
            };
            auto dv = [&](double q, double EI) {
                return q * x * (3 * L * L - 3 * L * x + x * x) / (6 * EI);
            };
            e[0] = v(f[1], EIz);
            e[1] = dv(f[1], EIz);
            e[2] = v(f[2], EIy);
            e[3] = dv(f[2], EIy);
            e[4] = m[0] * (L * x - 0.5 * x * x) / GJ;
        }
        return e;
    };
    std::vector<ClosedFormCase> out;
    for (const Load& l : loads) {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        BeamSubsystem beams(system);
        MobilizedBody::Weld base(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))),
            Transform());
        BeamOptions o;
        o.length = L;
        o.numElements = n;
        o.model = DeformationModel::TLM; // linear: the closed forms hold exactly
        o.outOfPlaneBending = true;
        o.torsion = true;
        Beam beam(beams, base, Transform(), sec, o);
        if (l.point)
            BeamLoad::point(beams, beam, L, l.force, l.moment);
        else
            BeamLoad::distributed(beams, beam, l.force, l.moment);
        State s = system.realizeTopology();
        ClosedFormCase c;
        c.name = l.name;
        c.iterations = beams.solveStaticEquilibrium(s).iterations;
        auto measure = [&] {
            system.realize(s, Stage::Position);
            std::array<double, 5> err{0, 0, 0, 0, 0}, scale{0, 0, 0, 0, 0};
            for (int j = 0; j <= n; ++j) {
                const double x = L * j / n;
                const Vec3 p = beam.findPointLocationInGround(s, x);
                const SimTK::Rotation R = beam.findSectionTransformInGround(s, x).R();
                // R = Rz(psi) Ry(-chi) Rx(phi): x_S = (cos psi cos chi, sin psi
                // cos chi, sin chi); phi from y_S, z_S.
                const double psi = std::atan2(R[1][0], R[0][0]);
                const double chi = std::asin(R[2][0]);
                const double phi = std::atan2(R[2][1], R[2][2]);
                const std::array<double, 5> got{p[1], psi, p[2], chi, phi};
                const std::array<double, 5> ex = exact(l, x);
                for (int i = 0; i < 5; ++i) {
                    err[i] = std::max(err[i], std::abs(got[i] - ex[i]));
                    scale[i] = std::max(scale[i], std::abs(ex[i]));
                }
            }
            double e = 0;
            for (int i = 0; i < 5; ++i)
                e = std::max(e, scale[i] > 0 ? err[i] / scale[i] : err[i]);
            return e;
        };
        c.error = measure();
        test::polishEquilibrium(system, beam, s);
        c.polished = measure();
        out.push_back(c);
    }
    return out;
}

// ---------------------------------------------------------------------------
// Beck's column.

struct BeckPoint {
    double P;
    std::complex<double> l1, l2; // the first two eigenvalues (Im > 0)
    bool stable;
    std::complex<double> growing() const { return l1.real() > l2.real() ? l1 : l2; }
};

BeckPoint beckPoint(double P, int n, LoadFrame frame) {
    const ModalAnalysis a = test::beckModes(P, n, frame);
    return {P, a.modes()[0].eigenvalue, a.modes()[1].eigenvalue, a.isStable()};
}

// ---------------------------------------------------------------------------
// Drag: the built-in linear drag against a LoadFunction that reimplements it.

// A smooth spin-up torque tau0 (1 - cos(2 pi t / T)) on [0, T], then 0.
class SpinUpTorque : public SimTK::Force::Custom::Implementation {
public:
    SpinUpTorque(const MobilizedBody::Pin& hub, double tau0, double T)
        : hub_(hub), tau0_(tau0), T_(T) {}
    void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<Vec3>&,
                   SimTK::Vector& mobilityForces) const override {
        const double t = s.getTime();
        const double tau = t < T_ ? tau0_ * (1 - std::cos(2 * M_PI * t / T_)) : 0.0;
        hub_.applyOneMobilityForce(s, 0, tau, mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    MobilizedBody::Pin hub_;
    double tau0_, T_;
};

struct DragHistory {
    std::vector<double> t, tip, hub;
    double wall = 0;
};

// Example 4.2's hub and beam (n elements, beta1 = 0.3 N s/m^2, no Rayleigh
// damping) spun up from rest by tau0 (1 - cos) over 1 s (tau0 = 2 N m: a peak
// tip deflection of 0.4 m, 22 % of L), 2 s simulated with
// RungeKutta3 at a fixed step h; the drag built in (callback false) or as a
// distributed LoadFunction -beta1 v_abs in Ground with 4 Gauss points per
// element (exact for the cubic velocity field's virtual work).
DragHistory spinUp(DeformationModel model, int n, bool callback, double h, double tau0 = 2.0) {
    const auto t0 = std::chrono::steady_clock::now();
    const validation::HubBeamRun ex = validation::example2(false, model, n, 2.0);
    const double beta1 = 0.3;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    MobilizedBody::Pin hub(matter.Ground(), Transform(),
                           SimTK::Body::Rigid(SimTK::MassProperties(
                               1.0, Vec3(0), SimTK::Inertia(0.6, 0.6, ex.hubInertia))),
                           Transform());
    BeamOptions o = ex.options;
    if (!callback)
        o.linearDrag = beta1;
    Beam beam(beams, hub, Transform(Vec3(ex.rA, 0, 0)), ex.section, o);
    if (callback) {
        LoadQuadrature q;
        q.points = 4;
        BeamLoad::distributed(
            beams, beam,
            [beta1](const State&, const SectionKinematics& k) {
                return LoadValue{-beta1 * k.velocity, Vec3(0)};
            },
            LoadFrame::Ground, 0, std::numeric_limits<double>::quiet_NaN(), q);
    }
    SimTK::Force::Custom(forces, new SpinUpTorque(hub, tau0, 1.0));
    State s = system.realizeTopology();
    SimTK::RungeKutta3Integrator integ(system);
    integ.setFixedStepSize(h);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    DragHistory r;
    for (int k = 0; k <= 200; ++k) {
        if (k > 0)
            ts.stepTo(0.01 * k);
        const State& x = ts.getState();
        r.t.push_back(x.getTime());
        r.tip.push_back(beam.getTipDeflection(x));
        r.hub.push_back(hub.getAngle(x));
    }
    r.wall = seconds(t0);
    return r;
}

double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

} // namespace

int main(int argc, char** argv) {
    try {
        std::string outDir = "build/validation";
        bool full = false;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--out" && i + 1 < argc)
                outDir = argv[++i];
            else if (a == "--full")
                full = true;
            else {
                std::cerr << "usage: beam_loads_validation [--out DIR] [--full]\n";
                return 2;
            }
        }
        const std::filesystem::path out = outDir;
        std::filesystem::create_directories(out / "data");
        bool ok = true;
        Json j;
        const auto wall0 = std::chrono::steady_clock::now();

        // Closed forms.
        {
            const auto t0 = std::chrono::steady_clock::now();
            const int n = 6;
            const std::vector<ClosedFormCase> cases = closedForms(n);
            double worst = 0, worstPolished = 0;
            Json rows = Json::array();
            std::printf("Closed forms: 3-D TLM cantilever, n = %d, at the %d nodes (max relative "
                        "error of deflection, slope, twist)\n",
                        n, n + 1);
            for (const ClosedFormCase& c : cases) {
                std::printf("  %-15s %.2e (polished to round-off: %.2e), %d Newton iterations\n",
                            c.name.c_str(), c.error, c.polished, c.iterations);
                worst = std::max(worst, c.error);
                worstPolished = std::max(worstPolished, c.polished);
                rows.push_back({{"load", c.name},
                                {"max_rel_error", jsonNum(c.error, 3)},
                                {"max_rel_error_polished", jsonNum(c.polished, 3)},
                                {"newton_iterations", c.iterations}});
            }
            std::printf("  largest %.2e (target <= 1e-9), %.1f s\n", worst, seconds(t0));
            ok = ok && worst <= 1e-9;
            j["closed_forms"] = {{"elements", n},
                                 {"max_rel_error", jsonNum(worst, 3)},
                                 {"max_rel_error_polished", jsonNum(worstPolished, 3)},
                                 {"cases", rows},
                                 {"wall_s", jsonNum(seconds(t0), 3)}};
        }

        // Circular arc.
        {
            const auto t0 = std::chrono::steady_clock::now();
            // k = 32 costs 12 of the quick set's seconds: --full only.
            const std::vector<int> ks = full ? std::vector<int>{8, 16, 32}
                                             : std::vector<int>{8, 16};
            Json rows = Json::array();
            double worstFinest = 0, worstOrder = 1e300;
            std::printf("Follower end moment: circular arc, k pieces of one element (largest "
                        "distance from the circle at 16 stations / L)\n");
            std::ofstream shapes(out / "data" / "beam_loads_arc_shapes.csv");
            shapes << "theta,k,s,x,y\n";
            for (double theta : {M_PI / 2, M_PI, 1.5 * M_PI, 2 * M_PI}) {
                const int ramps = theta > 4 ? 8 : (theta > 2 ? 2 : 1);
                std::vector<double> err;
                Json ek = Json::array();
                for (int k : ks) {
                    const test::ArcSolution a = test::solveArc(theta, k, k, ramps);
                    err.push_back(a.shapeError);
                    std::printf("  theta = %.4f  k = %2d: %.3e (tip angle %.1e rad; the "
                                "solver's equilibrium was %.1e m off)\n",
                                theta, k, a.shapeError, a.tipAngleError, a.polishMoved);
                    ek.push_back({{"k", k},
                                  {"max_rel_error", jsonNum(a.shapeError, 3)},
                                  {"tip_angle_error_rad", jsonNum(a.tipAngleError, 2)},
                                  {"solver_offset_m", jsonNum(a.polishMoved, 2)}});
                    if (k == ks.front())
                        for (std::size_t i = 0; i < a.shape.size(); ++i)
                            shapes << theta << "," << k << "," << i / 64.0 << ","
                                   << a.shape[i][0] << "," << a.shape[i][1] << "\n";
                }
                std::vector<double> orders;
                for (std::size_t i = 1; i < err.size(); ++i) {
                    orders.push_back(std::log(err[i - 1] / err[i]) /
                                     std::log(double(ks[i]) / ks[i - 1]));
                    worstOrder = std::min(worstOrder, orders.back());
                }
                std::printf("    observed orders:");
                for (double o : orders)
                    std::printf(" %.2f", o);
                std::printf("\n");
                worstFinest = std::max(worstFinest, err.back());
                rows.push_back({{"theta_rad", jsonNum(theta)},
                                {"ramps", ramps},
                                {"k", ek},
                                {"observed_orders", validation::jsonNums(orders, 3)}});
            }
            std::printf("  largest error at k = %d: %.2e L; smallest observed order %.2f "
                        "(target > 2.5), %.1f s\n",
                        ks.back(), worstFinest, worstOrder, seconds(t0));
            ok = ok && worstOrder > 2.5;
            j["circular_arc"] = {{"finest_k", ks.back()},
                                 {"max_rel_error", jsonNum(worstFinest, 3)},
                                 {"smallest_observed_order", jsonNum(worstOrder, 3)},
                                 {"cases", rows},
                                 {"wall_s", jsonNum(seconds(t0), 3)}};
        }

        // Beck's column.
        {
            const auto t0 = std::chrono::steady_clock::now();
            const reference::BeckFlutter exact = reference::beckFlutter();
            const double published = 20.05;
            Json meshes = Json::array();
            double Pcr8 = 0;
            std::printf("Beck's column: exact frequency equation P_cr L^2/EI = %.6f (Beck 1952: "
                        "%.2f), merging at Omega = %.5f\n",
                        exact.load, published, exact.frequency);
            for (int n : {4, 8, 16}) {
                const double Pcr = test::stabilityBoundary(15, 25, n, LoadFrame::Section);
                const BeckPoint above = beckPoint(1.001 * Pcr, n, LoadFrame::Section);
                std::printf("  n = %2d: flutter boundary %.6f, vs Beck's %.2f %.2e, vs the exact "
                            "equation %.2e; at 1.001 P_cr lambda = %.4f %+.4f i\n",
                            n, Pcr, published, std::abs(Pcr / published - 1),
                            std::abs(Pcr / exact.load - 1), above.growing().real(),
                            above.growing().imag());
                if (n == 8)
                    Pcr8 = Pcr;
                meshes.push_back({{"n", n},
                                  {"boundary", jsonNum(Pcr, 8)},
                                  {"rel_error_vs_published", jsonNum(std::abs(Pcr / published - 1), 3)},
                                  {"rel_error_vs_exact", jsonNum(std::abs(Pcr / exact.load - 1), 3)},
                                  {"frequency_at_boundary", jsonNum(above.growing().imag(), 6)}});
            }
            const double Pdead = test::stabilityBoundary(2.0, 3.0, 8, LoadFrame::Ground);
            std::printf("  the dead force (n = 8): divergence at %.6f (Euler pi^2/4 = %.6f)\n",
                        Pdead, M_PI * M_PI / 4);
            // The first two eigenvalues against P (n = 8), and the exact
            // frequencies below the boundary.
            std::ofstream c(out / "data" / "beam_loads_beck.csv");
            c << "P,re1,im1,re2,im2,stable,exact1,exact2\n";
            std::vector<double> Ps;
            for (double P = 0; P <= 25.0 + 1e-9; P += 0.25)
                Ps.push_back(P);
            for (double f : {0.99, 0.995, 0.999, 1.001, 1.005, 1.01})
                Ps.push_back(f * Pcr8);
            std::sort(Ps.begin(), Ps.end());
            for (double P : Ps) {
                const BeckPoint b = beckPoint(P, 8, LoadFrame::Section);
                double W1 = NAN, W2 = NAN;
                if (P < exact.load)
                    reference::beckFrequencies(P, W1, W2);
                c << P << "," << b.l1.real() << "," << b.l1.imag() << "," << b.l2.real() << ","
                  << b.l2.imag() << "," << int(b.stable) << "," << W1 << "," << W2 << "\n";
            }
            const double err = std::abs(Pcr8 / published - 1);
            std::printf("  n = 8 against Beck's published value: %.2e (target <= 1e-3), %.1f s\n",
                        err, seconds(t0));
            ok = ok && err <= 1e-3 && std::abs(Pcr8 / exact.load - 1) <= 1e-3;
            j["beck"] = {{"published", published},
                         {"published_source", "Beck, Z. angew. Math. Phys. 3 (1952) 225-228"},
                         {"exact_equation", jsonNum(exact.load, 8)},
                         {"exact_frequency", jsonNum(exact.frequency, 8)},
                         {"elements", 8},
                         {"boundary", jsonNum(Pcr8, 8)},
                         {"rel_error_vs_published", jsonNum(err, 3)},
                         {"rel_error_vs_exact", jsonNum(std::abs(Pcr8 / exact.load - 1), 3)},
                         {"meshes", meshes},
                         {"dead_divergence", jsonNum(Pdead, 8)},
                         {"euler", jsonNum(M_PI * M_PI / 4, 8)},
                         {"wall_s", jsonNum(seconds(t0), 3)}};
        }

        // Drag: built in against a callback.
        {
            const auto t0 = std::chrono::steady_clock::now();
            const int n = 8;
            const double h = 2e-4;
            Json rows = Json::array();
            std::ofstream c(out / "data" / "beam_loads_drag.csv");
            c << "model,t,tip_builtin,tip_callback,hub_builtin,hub_callback\n";
            c.precision(17); // the figure plots differences down to round-off
            double tlm = 0, ccm = 0, ccmPeak = 0;
            for (DeformationModel model : {DeformationModel::TLM, DeformationModel::CCM}) {
                const char* name = model == DeformationModel::TLM ? "TLM" : "CCM";
                const DragHistory a = spinUp(model, n, false, h);
                const DragHistory b = spinUp(model, n, true, h);
                const double dTip = maxDiff(a.tip, b.tip), dHub = maxDiff(a.hub, b.hub);
                std::printf("Drag, %s: max |tip deflection, built-in - callback| = %.2e m "
                            "(peak %.3e m), hub angle %.2e rad (%.1f + %.1f s)\n",
                            name, dTip, validation::maxAbs(a.tip), dHub, a.wall, b.wall);
                for (std::size_t i = 0; i < a.t.size(); ++i)
                    c << name << "," << a.t[i] << "," << a.tip[i] << "," << b.tip[i] << ","
                      << a.hub[i] << "," << b.hub[i] << "\n";
                rows.push_back({{"model", name},
                                {"tip_max_abs_diff_m", jsonNum(dTip, 3)},
                                {"hub_angle_max_abs_diff_rad", jsonNum(dHub, 3)},
                                {"peak_tip_deflection_m", jsonNum(validation::maxAbs(a.tip), 4)}});
                if (model == DeformationModel::TLM) {
                    tlm = dTip;
                } else {
                    ccm = dTip;
                    ccmPeak = validation::maxAbs(a.tip);
                }
            }
            // The CCM's difference against the amplitude: a quarter of the
            // torque. The built-in drag is the momentum of the second-order
            // kinetic energy (its velocity field expanded to second order in
            // the deformation), the callback sees the field's exact velocity:
            // they differ at third order in the deflection (a force of
            // second order times the virtual displacement).
            const DragHistory a = spinUp(DeformationModel::CCM, n, false, h, 0.5);
            const DragHistory b = spinUp(DeformationModel::CCM, n, true, h, 0.5);
            const double dSmall = maxDiff(a.tip, b.tip), peakSmall = validation::maxAbs(a.tip);
            const double slope = std::log(ccm / dSmall) / std::log(ccmPeak / peakSmall);
            std::printf("Drag, CCM at a quarter of the torque: %.2e m (peak %.3e m): the "
                        "difference grows as the peak deflection to the power %.2f\n",
                        dSmall, peakSmall, slope);
            ok = ok && tlm <= 1e-12;
            j["drag"] = {{"elements", n},
                         {"ccm_quarter_torque_tip_max_abs_diff_m", jsonNum(dSmall, 3)},
                         {"ccm_quarter_torque_peak_tip_deflection_m", jsonNum(peakSmall, 4)},
                         {"ccm_difference_power_of_amplitude", jsonNum(slope, 3)},
                         {"fixed_step", h},
                         {"beta1", 0.3},
                         {"quadrature_points", 4},
                         {"runs", rows},
                         {"wall_s", jsonNum(seconds(t0), 3)}};
        }
        j["wall_s"] = jsonNum(seconds(wall0), 3);
        validation::writeJson(out / "beam_loads.json", j);
        std::printf("beam loads: %s in %.1f s\n", ok ? "every target met" : "a target MISSED",
                    seconds(wall0));
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "beam_loads_validation: " << e.what() << "\n";
        return 2;
    }
}
