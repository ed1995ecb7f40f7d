// Loads on the beam (BeamLoad.h) in Simbody models: closed forms of the
// cantilever under point, distributed and torsional loads (static solve),
// the root reaction and the section loads seeing them, the Euler load of a
// dead compressive tip force, floating frames and child beams, the energy
// budget with dead and follower loads, momentum under an internal pair, a
// callback that reimplements the built-in air drag, a Winkler foundation,
// the amplitude as a State variable and a linearization input, the frames
// of a load's axes, the out-of-plane indicator, histories, both methods of
// section loads, the steady-state solve, and bad input (one test per rule).

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <iostream>
#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>

using namespace flexbeam;
using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// A cantilever clamped to a body welded to Ground at the origin, along x.
struct Cantilever {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Weld base;
    std::unique_ptr<Beam> beam;

    Cantilever(const BeamSection& section, const BeamOptions& o) {
        base = MobilizedBody::Weld(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))),
            Transform());
        beam = std::make_unique<Beam>(beams, base, Transform(), section, o);
    }
    // Static equilibrium from the undeformed state.
    State solve() {
        State s = system.realizeTopology();
        beams.solveStaticEquilibrium(s);
        system.realize(s, Stage::Acceleration);
        return s;
    }
};

BeamSection steelStrip() {
    BeamSection s;
    s.massPerLength = 2.0;
    s.axialStiffness = 2e7;
    s.bendingStiffness = 150.0;
    s.outOfPlaneBendingStiffness = 90.0;
    s.torsionalStiffness = 40.0;
    s.polarInertiaPerLength = 1e-4;
    return s;
}

// A soft strip for the dynamic runs (low frequencies: few steps).
BeamSection softStrip() {
    BeamSection s = steelStrip();
    s.bendingStiffness = 3.0;
    s.outOfPlaneBendingStiffness = 2.0;
    s.torsionalStiffness = 1.0;
    s.polarInertiaPerLength = 1e-3;
    return s;
}

BeamOptions cantileverOptions(int n, bool threeD) {
    BeamOptions o;
    o.length = 1.5;
    o.numElements = n;
    o.model = DeformationModel::TLM; // linear: the closed forms hold exactly
    o.outOfPlaneBending = threeD;
    o.torsion = threeD;
    return o;
}

} // namespace

// Tip force in both planes, tip moment, tip torque and a uniform load:
// PL^3/3EI, ML^2/2EI, TL/GJ, wL^4/8EI at the tip, to round-off (Hermite
// cubics are exact at the nodes; the quadrature is exact for a constant).
TEST(BeamLoadClosedForms, CantileverTipAndUniformLoads) {
    const BeamSection sec = steelStrip();
    const BeamOptions o = cantileverOptions(6, true);
    const double L = o.length, EIz = sec.bendingStiffness,
                 EIy = sec.outOfPlaneBendingStiffness, GJ = sec.torsionalStiffness;
    struct Load {
        const char* name;
        bool point;
        Vec3 force, moment;
    };
    const double P = 2.0, Q = -3.0, M = 1.5, T = 0.8, w = 4.0;
    for (const Load& l : {Load{"tip force y", true, Vec3(0, P, 0), Vec3(0)},
                          Load{"tip force z", true, Vec3(0, 0, Q), Vec3(0)},
                          Load{"tip moment z", true, Vec3(0), Vec3(0, 0, M)},
                          Load{"tip torque", true, Vec3(0), Vec3(T, 0, 0)},
                          Load{"uniform y", false, Vec3(0, w, 0), Vec3(0)}}) {
        Cantilever c(sec, o);
        if (l.point)
            BeamLoad::point(c.beams, *c.beam, L, l.force, l.moment);
        else
            BeamLoad::distributed(c.beams, *c.beam, l.force);
        const State s = c.solve();
        const double v = c.beam->getTipDeflection(s), u3 = c.beam->getTipOutOfPlaneDeflection(s);
        const double psi = c.beam->getTipSlope(s), phi = c.beam->getTipTwist(s);
        const double L2 = L * L, L3 = L2 * L, L4 = L3 * L;
        if (std::string(l.name) == "tip force y") {
            EXPECT_NEAR(v, P * L3 / (3 * EIz), 1e-10 * P * L3 / EIz) << l.name;
            EXPECT_NEAR(psi, P * L2 / (2 * EIz), 1e-10 * P * L2 / EIz) << l.name;
        } else if (std::string(l.name) == "tip force z") {
            EXPECT_NEAR(u3, Q * L3 / (3 * EIy), 1e-10 * std::abs(Q) * L3 / EIy) << l.name;
            EXPECT_NEAR(v, 0, 1e-14) << l.name;
        } else if (std::string(l.name) == "tip moment z") {
            EXPECT_NEAR(v, M * L2 / (2 * EIz), 1e-10 * M * L2 / EIz) << l.name;
            EXPECT_NEAR(psi, M * L / EIz, 1e-10 * M * L / EIz) << l.name;
        } else if (std::string(l.name) == "tip torque") {
            EXPECT_NEAR(phi, T * L / GJ, 1e-10 * T * L / GJ) << l.name;
        } else {
            EXPECT_NEAR(v, w * L4 / (8 * EIz), 1e-10 * w * L4 / EIz) << l.name;
            EXPECT_NEAR(psi, w * L3 / (6 * EIz), 1e-10 * w * L3 / EIz) << l.name;
        }
    }
}

// A point load at mid-span: the root reaction is the load and its moment
// exactly; the force-summation shear jumps by the load across the station,
// and the bending moment there is P (L/2) ... 0 beyond.
TEST(BeamLoadClosedForms, MidSpanLoadRootReactionAndShearJump) {
    const BeamSection sec = steelStrip();
    BeamOptions o = cantileverOptions(4, false);
    o.model = DeformationModel::CCM;
    Cantilever c(sec, o);
    const double L = o.length, P = 5.0, a = 0.5 * L;
    BeamLoad::point(c.beams, *c.beam, a, Vec3(0, -P, 0));
    const State s = c.solve();
    // The beam's load on the hub, about the hub's origin (F's), in Ground:
    // the load itself, at the deformed station.
    const SpatialVec R = c.beam->calcRootReaction(s);
    const Vec3 p = c.beam->findPointLocationInGround(s, a);
    EXPECT_NEAR(R[1][1], -P, 1e-12 * P);
    EXPECT_NEAR(R[1][0], 0, 1e-12 * P);
    EXPECT_NEAR(R[0][2], (p % Vec3(0, -P, 0))[2], 1e-12 * P * L);
    const double eps = 1e-9;
    const SectionLoads before = c.beam->calcSectionLoads(s, a - eps);
    const SectionLoads after = c.beam->calcSectionLoads(s, a + eps);
    // In the section frame at the station (turned by the slope there).
    const SimTK::Rotation R_GS = c.beam->findSectionTransformInGround(s, a).R();
    EXPECT_NEAR(before.Vy - after.Vy, (~R_GS * Vec3(0, -P, 0))[1], 1e-9 * P);
    EXPECT_NEAR(after.Vy, 0, 1e-9 * P);
    EXPECT_NEAR(after.Mz, 0, 1e-9 * P * L);
    EXPECT_NEAR(c.beam->calcSectionLoads(s, 0).Mz, -P * (p[0]), 1e-9 * P * L);
}

// A dead compressive tip load P along -x: the static stiffness's smallest
// eigenvalue falls to zero at the FE Euler load of the cantilever,
// pi^2 EI / 4L^2 (2.4674 EI/L^2) within the mesh's error: the
// foreshortening's geometric stiffness with its sign. The TLM does not see
// the load at all.
TEST(BeamLoadStability, DeadCompressiveTipLoadBucklesAtTheEulerLoad) {
    const BeamSection sec = steelStrip();
    const double L = 1.5, Pe = M_PI * M_PI * sec.bendingStiffness / (4 * L * L);
    auto smallest = [&](double P, DeformationModel model) {
        BeamOptions o = cantileverOptions(8, false);
        o.model = model;
        Cantilever c(sec, o);
        BeamLoad::point(c.beams, *c.beam, L, Vec3(-P, 0, 0));
        State s = c.system.realizeTopology();
        return c.beams.solveStaticEquilibrium(s).smallestStiffnessEigenvalue;
    };
    const double k0 = smallest(0, DeformationModel::CCM);
    ASSERT_GT(k0, 0);
    EXPECT_GT(smallest(0.99 * Pe, DeformationModel::CCM), 0);
    EXPECT_LT(smallest(1.01 * Pe, DeformationModel::CCM), 0);
    // The load where the softest static mode reaches zero, by bisection.
    double lo = 0.99 * Pe, hi = 1.01 * Pe;
    for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (smallest(mid, DeformationModel::CCM) > 0 ? lo : hi) = mid;
    }
    const double Pcr = 0.5 * (lo + hi);
    // The independent reference: the textbook Hermite element's stiffness
    // and consistent geometric stiffness, K phi = P Kg phi, dense.
    const int n = 8, N = 2 * n;
    const double l = L / n, EI = sec.bendingStiffness;
    Eigen::Matrix4d ke, kg;
    ke << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l,
        6 * l, 2 * l * l, -6 * l, 4 * l * l;
    ke *= EI / (l * l * l);
    kg << 36, 3 * l, -36, 3 * l, 3 * l, 4 * l * l, -3 * l, -l * l, -36, -3 * l, 36, -3 * l,
        3 * l, -l * l, -3 * l, 4 * l * l;
    kg /= 30 * l;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(N + 2, N + 2), G = K;
    for (int e = 0; e < n; ++e) {
        K.block<4, 4>(2 * e, 2 * e) += ke;
        G.block<4, 4>(2 * e, 2 * e) += kg;
    }
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
        G.bottomRightCorner(N, N), K.bottomRightCorner(N, N));
    const double Pfe = 1.0 / es.eigenvalues().maxCoeff();
    std::cout << "buckling load: flexbeam " << Pcr << " N, textbook FE " << Pfe
              << " N, Euler " << Pe << " N (FE / Euler - 1 = " << Pfe / Pe - 1 << ")\n";
    EXPECT_NEAR(Pcr / Pfe, 1.0, 1e-8);
    EXPECT_NEAR(Pfe / Pe, 1.0, 1e-5); // the mesh's error, O(h^4)
    EXPECT_NEAR(smallest(1.5 * Pe, DeformationModel::TLM), smallest(0, DeformationModel::TLM),
                1e-9 * k0);
}

// Bad input: one test per rule.
TEST(BeamLoadInput, StationOutsideTheBeamIsRejected) {
    Cantilever c(steelStrip(), cantileverOptions(2, false));
    EXPECT_THROW(BeamLoad::point(c.beams, *c.beam, 1.6, Vec3(0, 1, 0)), std::invalid_argument);
    EXPECT_THROW(BeamLoad::point(c.beams, *c.beam, -0.1, Vec3(0, 1, 0)), std::invalid_argument);
    EXPECT_THROW(BeamLoad::distributed(c.beams, *c.beam, Vec3(0, 1, 0), Vec3(0),
                                       LoadFrame::Ground, 0.5, 2.0),
                 std::invalid_argument);
    EXPECT_THROW(BeamLoad::distributed(c.beams, *c.beam, Vec3(0, 1, 0), Vec3(0),
                                       LoadFrame::Ground, 0.8, 0.8),
                 std::invalid_argument);
    try {
        BeamLoad::point(c.beams, *c.beam, 1.6, Vec3(0, 1, 0));
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("station = 1.6"), std::string::npos) << what;
        EXPECT_NE(what.find("[0, L]"), std::string::npos) << what;
    }
}

TEST(BeamLoadInput, NonFiniteValuesAreRejected) {
    Cantilever c(steelStrip(), cantileverOptions(2, false));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(BeamLoad::point(c.beams, *c.beam, 1.0, Vec3(0, nan, 0)), std::invalid_argument);
    EXPECT_THROW(BeamLoad::point(c.beams, *c.beam, 1.0, Vec3(0), Vec3(INFINITY, 0, 0)),
                 std::invalid_argument);
    EXPECT_THROW(BeamLoad::distributed(c.beams, *c.beam, Vec3(nan, 0, 0)), std::invalid_argument);
    EXPECT_THROW(BeamLoad::table(c.beams, *c.beam, {0, 1}, {Vec3(0), Vec3(0, nan, 0)}),
                 std::invalid_argument);
    BeamLoad ok = BeamLoad::point(c.beams, *c.beam, 1.0, Vec3(0, 1, 0));
    State s = c.system.realizeTopology();
    EXPECT_THROW(ok.setAmplitude(s, nan), std::invalid_argument);
}

TEST(BeamLoadInput, TablesMustBeAscendingAndMatchInSize) {
    Cantilever c(steelStrip(), cantileverOptions(2, false));
    EXPECT_THROW(BeamLoad::table(c.beams, *c.beam, {0.0}, {Vec3(0)}), std::invalid_argument);
    EXPECT_THROW(BeamLoad::table(c.beams, *c.beam, {0.5, 0.2}, {Vec3(0), Vec3(0)}),
                 std::invalid_argument);
    EXPECT_THROW(BeamLoad::table(c.beams, *c.beam, {0.0, 1.0}, {Vec3(0)}), std::invalid_argument);
    EXPECT_THROW(BeamLoad::table(c.beams, *c.beam, {0.0, 1.0}, {Vec3(0), Vec3(0)}, {Vec3(0)}),
                 std::invalid_argument);
}

TEST(BeamLoadInput, QuadratureAndFunctionsMustBeUsable) {
    Cantilever c(steelStrip(), cantileverOptions(2, false));
    LoadQuadrature q;
    q.points = 6;
    auto f = [](const State&, const SectionKinematics&) { return LoadValue{}; };
    EXPECT_THROW(BeamLoad::distributed(c.beams, *c.beam, f, LoadFrame::Ground, 0, 1.0, q),
                 std::invalid_argument);
    q.points = 0;
    EXPECT_THROW(BeamLoad::distributed(c.beams, *c.beam, f, LoadFrame::Ground, 0, 1.0, q),
                 std::invalid_argument);
    EXPECT_THROW(BeamLoad::point(c.beams, *c.beam, 1.0, LoadFunction(), LoadFrame::Ground),
                 std::invalid_argument);
    EXPECT_THROW(
        BeamLoad::distributed(c.beams, *c.beam, LoadFunction(), LoadFrame::Ground),
        std::invalid_argument);
}

TEST(BeamLoadInput, ABeamOfAnotherSystemIsRejected) {
    Cantilever a(steelStrip(), cantileverOptions(2, false));
    Cantilever b(steelStrip(), cantileverOptions(2, false));
    EXPECT_THROW(BeamLoad::point(a.beams, *b.beam, 1.0, Vec3(0, 1, 0)), std::invalid_argument);
}

// A load function that returns NaN or throws fails the realization with a
// message naming the load, the beam, the station and the time.
TEST(BeamLoadInput, AFunctionThatReturnsNaNOrThrowsIsReported) {
    for (int mode = 0; mode < 2; ++mode) {
        Cantilever c(steelStrip(), cantileverOptions(2, false));
        BeamLoad::distributed(
            c.beams, *c.beam,
            [mode](const State&, const SectionKinematics& k) {
                if (k.station > 1.0) {
                    if (mode == 0)
                        return LoadValue{Vec3(0, std::nan(""), 0), Vec3(0)};
                    throw std::domain_error("no aerodynamic data beyond 1 m");
                }
                return LoadValue{Vec3(0, 1, 0), Vec3(0)};
            },
            LoadFrame::Ground);
        State s = c.system.realizeTopology();
        s.setTime(0.25);
        try {
            c.system.realize(s, Stage::Dynamics);
            ADD_FAILURE() << "the realization should have failed";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("BeamLoad 0"), std::string::npos) << what;
            EXPECT_NE(what.find("beam 0"), std::string::npos) << what;
            EXPECT_NE(what.find("t = 0.25"), std::string::npos) << what;
            EXPECT_NE(what.find(mode == 0 ? "non-finite" : "no aerodynamic data"),
                      std::string::npos)
                << what;
        }
    }
}

namespace {

// A hub on a pin about z (Ground's), free to spin, with one beam: no motor.
struct SpinningHub {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;
    SpinningHub(const BeamSection& section, const BeamOptions& o) {
        hub = MobilizedBody::Pin(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(0.5, 0.5, 0.8))),
            Transform());
        beam = std::make_unique<Beam>(beams, hub, Transform(Vec3(0.1, 0, 0)), section, o);
    }
};

} // namespace

// The energy budget with dead and follower loads (and a Root-frame
// distributed load): E - E0 equals the work of the beam loads, the integral
// of BeamLoadPower, to the integrator's accuracy. Without the loads' work
// the budget is off by far more (the test can fail).
TEST(BeamLoadEnergy, BudgetClosesWithDeadAndFollowerLoads) {
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
        BeamOptions o;
        o.length = 1.2;
        o.numElements = 4;
        o.model = model;
        o.rangeLimit = std::numeric_limits<double>::infinity(); // large motion on purpose
        SpinningHub m(softStrip(), o);
        BeamLoad::point(m.beams, *m.beam, 1.2, Vec3(0.5, -2.0, 0), Vec3(0), LoadFrame::Ground);
        BeamLoad::point(m.beams, *m.beam, 0.9, Vec3(-1.0, 1.5, 0), Vec3(0, 0, 0.4),
                        LoadFrame::Section);
        BeamLoad::distributed(m.beams, *m.beam, Vec3(0, 0.8, 0), Vec3(0), LoadFrame::Root, 0.3,
                              1.1);
        BeamLoadPower power(m.beams);
        SimTK::Measure::Integrate work(m.beams, power, SimTK::Measure::Zero());
        State s = m.system.realizeTopology();
        m.hub.setRate(s, 2.0);
        m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.02)));
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(1e-10);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        work.setValue(ts.updIntegrator().updAdvancedState(), 0.0);
        const double E0 = test::totalEnergy(m.system, m.beams, ts.getState());
        double worst = 0, largestWork = 0;
        for (int k = 1; k <= 20; ++k) {
            ts.stepTo(0.05 * k);
            const State& st = ts.getState();
            m.system.realize(st, Stage::Acceleration);
            const double E = test::totalEnergy(m.system, m.beams, st);
            worst = std::max(worst, std::abs(E - E0 - work.getValue(st)));
            largestWork = std::max(largestWork, std::abs(work.getValue(st)));
        }
        EXPECT_GT(largestWork, 0.05) << "the loads must do work for the test to mean something";
        EXPECT_LT(worst, 1e-7 * std::max(1.0, largestWork)) << (model == DeformationModel::CCM ? "CCM" : "TLM");
    }
}

// A free-floating body with a beam, no gravity: an internal pair of loads
// (equal and opposite couples at two stations, opposite forces at one)
// leaves the total momentum unchanged; a dead force F changes the linear
// momentum by F t exactly.
TEST(BeamLoadMomentum, InternalPairConservesAndADeadForceChangesItByFt) {
    for (int external = 0; external < 2; ++external) {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        SimTK::GeneralForceSubsystem forces(system);
        BeamSubsystem beams(system);
        MobilizedBody::Free body(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(2, Vec3(0), SimTK::Inertia(0.3, 0.4, 0.5))),
            Transform());
        BeamOptions o;
        o.length = 1.0;
        o.numElements = 3;
        o.rangeLimit = std::numeric_limits<double>::infinity(); // large motion on purpose
        o.outOfPlaneBending = true;
        o.torsion = true;
        Beam beam(beams, body, Transform(Vec3(0.2, 0, 0)), softStrip(), o);
        const Vec3 F(0.3, -0.2, 0.1);
        if (external) {
            BeamLoad::point(beams, beam, 0.7, F);
        } else {
            BeamLoad::point(beams, beam, 0.3, Vec3(0), Vec3(0.2, 0.1, 0.5));
            BeamLoad::point(beams, beam, 0.9, Vec3(0), Vec3(-0.2, -0.1, -0.5));
            BeamLoad::point(beams, beam, 0.6, Vec3(1, 2, 3), Vec3(0), LoadFrame::Section);
            BeamLoad::point(beams, beam, 0.6, Vec3(-1, -2, -3), Vec3(0), LoadFrame::Section);
        }
        State s = system.realizeTopology();
        body.setUToFitAngularVelocity(s, Vec3(0.3, -0.5, 1.0));
        SimTK::RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-10);
        SimTK::TimeStepper ts(system, integ);
        ts.initialize(s);
        const SpatialVec P0 = test::totalMomentum(matter, beams, ts.getState());
        ts.stepTo(1.0);
        const SpatialVec P1 = test::totalMomentum(matter, beams, ts.getState());
        if (external) {
            EXPECT_LT((P1[1] - P0[1] - F * 1.0).norm(), 1e-8) << "linear momentum";
        } else {
            EXPECT_LT((P1[0] - P0[0]).norm(), 1e-8) << "angular momentum";
            EXPECT_LT((P1[1] - P0[1]).norm(), 1e-8) << "linear momentum";
        }
    }
}

// A per-section callback that reimplements the built-in linear air drag
// (force -beta1 v per unit length, v the absolute velocity) gives the same
// trajectory to round-off: a fixed-step run, so that no step choice can
// differ. The TLM's drag is exactly the callback's; four Gauss points make
// the quadrature exact for the cubic velocity field.
TEST(BeamLoadCallback, ReimplementedAirDragGivesTheBuiltInTrajectory) {
    auto run = [](bool builtin) {
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 6;
        o.model = DeformationModel::TLM;
        o.rangeLimit = std::numeric_limits<double>::infinity(); // a large initial shape
        const double beta = 0.3;
        if (builtin)
            o.linearDrag = beta;
        test::PinnedHubModel m(1.16, 0.121, test::example2Section(), o);
        if (!builtin) {
            LoadQuadrature q;
            q.points = 4;
            BeamLoad::distributed(
                m.beams, *m.beam,
                [beta](const State&, const SectionKinematics& k) {
                    return LoadValue{-beta * k.velocity, Vec3(0)};
                },
                LoadFrame::Ground, 0, std::numeric_limits<double>::quiet_NaN(), q);
        }
        State s = m.system.realizeTopology();
        m.hub.setRate(s, 3.473);
        m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(-0.2)));
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setFixedStepSize(1e-3);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        std::vector<double> tip, rate;
        for (int k = 1; k <= 50; ++k) {
            ts.stepTo(0.01 * k);
            m.system.realize(ts.getState(), Stage::Position);
            tip.push_back(m.beam->getTipDeflection(ts.getState()));
            rate.push_back(m.hub.getRate(ts.getState()));
        }
        return std::make_pair(tip, rate);
    };
    const auto a = run(true), b = run(false);
    EXPECT_LT(test::maxDifference(a.first, b.first), 1e-12);
    EXPECT_LT(test::maxDifference(a.second, b.second), 1e-11);
    // The drag matters: without it the trajectory differs by far more.
    EXPECT_GT(test::maxAbs(a.first), 0.1);
}

// A Winkler foundation of stiffness k (force -k u_y per unit length, a
// callback) raises every omega^2 of a uniform clamped beam by k / rho A
// exactly: K + k M/rho against M, the modes unchanged.
TEST(BeamLoadCallback, WinklerFoundationRaisesEverySquaredFrequencyByKOverRhoA) {
    const BeamSection sec = steelStrip();
    const double kw = 3000.0; // N/m per m
    auto frequencies = [&](bool foundation) {
        BeamOptions o = cantileverOptions(6, false);
        Cantilever c(sec, o);
        if (foundation) {
            LoadQuadrature q;
            q.points = 4; // N2 N2 has degree 6
            BeamLoad::distributed(
                c.beams, *c.beam,
                [kw](const State&, const SectionKinematics& k) {
                    return LoadValue{Vec3(0, -kw * k.X_GS.p()[1], 0), Vec3(0)};
                },
                LoadFrame::Ground, 0, std::numeric_limits<double>::quiet_NaN(), q);
        }
        State s = c.system.realizeTopology();
        const ModalAnalysis modes = analyzeModes(c.system, s);
        std::vector<double> w2;
        for (const Mode& m : modes.modes())
            w2.push_back(m.naturalFrequency * m.naturalFrequency);
        std::sort(w2.begin(), w2.end());
        return w2;
    };
    const std::vector<double> bare = frequencies(false), founded = frequencies(true);
    ASSERT_EQ(bare.size(), founded.size());
    ASSERT_GE(bare.size(), 4u);
    const double shift = kw / sec.massPerLength;
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(founded[i] - bare[i], shift, 1e-6 * founded[i]) << "mode " << i;
}

// The amplitude is a State variable: an input of the linearization (B's
// column), whose static gain -C A^-1 B is the tip deflection of the load,
// P L^3 / 3 EI.
TEST(BeamLoadAmplitude, IsAStateVariableAndALinearizationInput) {
    const BeamSection sec = steelStrip();
    BeamOptions o = cantileverOptions(4, false);
    Cantilever c(sec, o);
    const double P = 2.0, L = o.length;
    const BeamLoad tip = BeamLoad::point(c.beams, *c.beam, L, Vec3(0, P, 0));
    State s = c.system.realizeTopology();
    tip.setAmplitude(s, 0.0);
    EXPECT_EQ(tip.getAmplitude(s), 0.0);
    c.system.realize(s, Stage::Dynamics);
    EXPECT_EQ(tip.calcResultantInGround(s)[1].norm(), 0.0);
    LinearOutput deflection{"tip deflection", "m",
                            [&c](const State& st) { return c.beam->getTipDeflection(st); }};
    const LinearModel lin = linearize(c.system, s, LinearizationOptions(),
                                      {LinearInput::beamLoad(tip, "tip load")}, {deflection});
    const Eigen::MatrixXd gain = -lin.C() * lin.A().partialPivLu().solve(lin.B());
    const double exact = P * L * L * L / (3 * sec.bendingStiffness);
    EXPECT_NEAR(gain(0, 0), exact, 1e-6 * exact);
    // And the amplitude scales the static solution.
    tip.setAmplitude(s, 0.5);
    c.beams.solveStaticEquilibrium(s);
    c.system.realize(s, Stage::Position);
    EXPECT_NEAR(c.beam->getTipDeflection(s), 0.5 * exact, 1e-10 * exact);
}

// Directions: on a base turned by 90 degrees about z, a Root-frame load
// bends the beam as in its own frame; the same components in Ground pull
// along the beam (no bending); a small follower force bends it like the
// dead one to second order.
TEST(BeamLoadFrames, RootGroundAndSectionDirections) {
    const BeamSection sec = steelStrip();
    auto tipDeflection = [&](LoadFrame frame, double P) {
        BeamOptions o = cantileverOptions(4, false);
        o.model = DeformationModel::CCM;
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        SimTK::GeneralForceSubsystem forces(system);
        BeamSubsystem beams(system);
        MobilizedBody::Weld base(
            matter.Ground(), Transform(SimTK::Rotation(M_PI / 2, SimTK::ZAxis)),
            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))), Transform());
        Beam beam(beams, base, Transform(), sec, o);
        BeamLoad::point(beams, beam, o.length, Vec3(0, P, 0), Vec3(0), frame);
        State s = system.realizeTopology();
        beams.solveStaticEquilibrium(s);
        system.realize(s, Stage::Position);
        return beam.getTipDeflection(s);
    };
    const double L = 1.5, P = 1e-3, exact = P * L * L * L / (3 * sec.bendingStiffness);
    EXPECT_NEAR(tipDeflection(LoadFrame::Root, P), exact, 1e-8 * exact);
    EXPECT_NEAR(tipDeflection(LoadFrame::Ground, P), 0, 1e-12 * exact); // along the beam
    EXPECT_NEAR(tipDeflection(LoadFrame::Section, P), exact, 1e-8 * exact);
    // At a tip slope of 0.1 rad the follower force has turned with the
    // section: a different load.
    const double big = 0.1 * 2 * sec.bendingStiffness / (L * L);
    const double dead = tipDeflection(LoadFrame::Root, big);
    const double follower = tipDeflection(LoadFrame::Section, big);
    EXPECT_GT(std::abs(follower - dead), 1e-3 * dead);
}

// Floating frames, a point load on a junction, child beams and modal beams:
// every way of building the same cantilever gives its closed forms.
TEST(BeamLoadStructures, SplitChildAndModalBeamsCarryTheLoadsExactly) {
    const BeamSection sec = steelStrip();
    const double L = 1.5, P = 1e-3, w = 2e-3;
    const double EI = sec.bendingStiffness, L3 = L * L * L;
    const double tipExact = P * L3 / (3 * EI) + w * L3 * L / (8 * EI);
    // The deflection at the junction x = L/2 under the same loads.
    const double a = 0.5 * L;
    const double midExact = P * a * a * (3 * L - a) / (6 * EI) +
                            w * a * a * (6 * L * L - 4 * L * a + a * a) / (24 * EI);
    BeamOptions o = cantileverOptions(8, false);
    o.model = DeformationModel::CCM; // small loads: linear to (w/L)^2 ~ 1e-10
    for (int variant = 0; variant < 3; ++variant) {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        SimTK::GeneralForceSubsystem forces(system);
        BeamSubsystem beams(system);
        MobilizedBody::Weld base(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))), Transform());
        BeamOptions v = o;
        const char* name = "";
        std::unique_ptr<Beam> beam, child;
        if (variant == 0) {
            name = "two floating frames, a point load on the junction";
            v.floatingFrames = 2;
            beam = std::make_unique<Beam>(beams, base, Transform(), sec, v);
            BeamLoad::point(beams, *beam, L, Vec3(0, P, 0));
            BeamLoad::distributed(beams, *beam, Vec3(0, w, 0));
            BeamLoad::point(beams, *beam, a, Vec3(0, 0, 0)); // nothing, on the junction
        } else if (variant == 1) {
            name = "a child beam clamped to the parent's tip";
            v.length = a;
            v.numElements = 4;
            beam = std::make_unique<Beam>(beams, base, Transform(), sec, v);
            child = std::make_unique<Beam>(beams, *beam, a, SimTK::Rotation(), sec, v);
            BeamLoad::point(beams, *child, a, Vec3(0, P, 0));
            BeamLoad::distributed(beams, *beam, Vec3(0, w, 0));
            BeamLoad::distributed(beams, *child, Vec3(0, w, 0));
        } else {
            name = "a modal beam with every mode";
            v.modal.enabled = true;
            v.modal.numModes = 2 * v.numElements;
            beam = std::make_unique<Beam>(beams, base, Transform(), sec, v);
            BeamLoad::point(beams, *beam, L, Vec3(0, P, 0));
            BeamLoad::distributed(beams, *beam, Vec3(0, w, 0));
        }
        State s = system.realizeTopology();
        beams.solveStaticEquilibrium(s);
        system.realize(s, Stage::Acceleration);
        const Beam& tipBeam = child ? *child : *beam;
        const double tip = tipBeam.findPointLocationInGround(s, tipBeam.getLength())[1];
        const double mid = beam->findPointLocationInGround(s, a)[1];
        EXPECT_NEAR(tip, tipExact, 1e-8 * tipExact) << name;
        EXPECT_NEAR(mid, midExact, 1e-8 * midExact) << name;
        // The root reaction carries the whole load.
        EXPECT_NEAR(beam->calcRootReaction(s)[1][1], P + w * L, 1e-9 * (P + w * L)) << name;
    }
}

// A planar beam is rigid out of its plane: a load along z_F reaches the
// hub but does not bend it, and the beam says so once; an in-plane load or
// a beam that bends out of its plane is not warned about.
TEST(BeamLoadIndicators, LoadsNormalToAPlanarBeamAreWarnedOnce) {
    auto warnings = [](bool threeD, const Vec3& force) {
        BeamOptions o = cantileverOptions(4, threeD);
        Cantilever c(steelStrip(), o);
        BeamLoad::point(c.beams, *c.beam, o.length, force);
        testing::internal::CaptureStderr();
        State s = c.system.realizeTopology();
        c.beams.solveStaticEquilibrium(s);
        c.system.realize(s, Stage::Report);
        c.system.realize(s, Stage::Report);
        const std::string err = testing::internal::GetCapturedStderr();
        int count = 0;
        for (std::size_t at = err.find("BeamLoad"); at != std::string::npos;
             at = err.find("BeamLoad", at + 1))
            ++count;
        return count;
    };
    EXPECT_EQ(warnings(false, Vec3(0, 1, 2)), 1);
    EXPECT_EQ(warnings(false, Vec3(0, 1, 0)), 0);
    EXPECT_EQ(warnings(true, Vec3(0, 1, 2)), 0);
}

// Histories: a load's power and the root moment it causes are channels.
TEST(BeamLoadHistories, PowerAndSectionLoadChannelsSeeTheLoads) {
    BeamOptions o;
    o.length = 1.2;
    o.numElements = 4;
    SpinningHub m(softStrip(), o);
    const BeamLoad tip = BeamLoad::point(m.beams, *m.beam, 1.2, Vec3(0, -1.5, 0));
    HistoryRecorder r(m.system);
    r.setSampleTimes({0.0, 0.3});
    const int power = r.addLoadPower(tip);
    const int moment = r.addSectionLoad(*m.beam, 0.0, 5, "root_moment");
    State s = m.system.realizeTopology();
    m.hub.setRate(s, 1.0);
    auto integ = makeIntegrator("RungeKuttaMerson", m.system);
    integ->setAccuracy(1e-8);
    integ->initialize(s);
    r.run(*integ, 0.3);
    const State& end = integ->getState();
    m.system.realize(end, Stage::Acceleration);
    ASSERT_EQ(r.getValues(power).size(), 2u);
    EXPECT_EQ(r.getValues(power)[1], tip.calcPower(end));
    EXPECT_NE(r.getValues(power)[1], 0.0);
    EXPECT_EQ(r.getValues(moment)[1], m.beam->calcSectionLoads(end, 0.0).Mz);
    // Released undeformed, the beam starts to bend under the load: the
    // root moment grows towards the static -1.5 N x 1.2 m (about -0.7 N m
    // after 0.3 s, a seventh of the first period), from nearly nothing.
    EXPECT_LT(std::abs(r.getValues(moment)[0]), 0.01);
    EXPECT_LT(r.getValues(moment)[1], -0.2);
}

// Section loads under a tip load: the force summation (which counts the
// load beyond the cut) and the displacement method (EI w'', exact for the
// cubic deflection of a tip load) agree at every node. They differ by
// terms of second order in the deflection (the force summation takes the
// deformed geometry and section frames): a small load keeps those below
// 1e-9.
TEST(BeamLoadSectionLoads, BothMethodsAgreeUnderATipLoad) {
    const BeamSection sec = steelStrip();
    BeamOptions o = cantileverOptions(4, true);
    Cantilever c(sec, o);
    const double P = 2e-5, Q = 1e-5, L = o.length;
    BeamLoad::point(c.beams, *c.beam, L, Vec3(0, P, Q));
    const State s = c.solve();
    for (double x : c.beam->getModel().nodes()) {
        if (x == L)
            continue; // beyond the last node nothing is left outboard
        const SectionLoads f = c.beam->calcSectionLoads(s, x, SectionLoadMethod::ForceSummation);
        const SectionLoads d = c.beam->calcSectionLoads(s, x, SectionLoadMethod::Displacement);
        EXPECT_NEAR(f.Mz, P * (L - x), 1e-9 * P * L) << "x = " << x;
        EXPECT_NEAR(d.Mz, f.Mz, 1e-9 * P * L) << "x = " << x;
        EXPECT_NEAR(d.My, f.My, 1e-9 * Q * L) << "x = " << x;
        EXPECT_NEAR(d.Vy, f.Vy, 1e-9 * P) << "x = " << x;
        EXPECT_NEAR(d.Vz, f.Vz, 1e-9 * Q) << "x = " << x;
    }
}

// The steady-state solve sees the loads: a blade spinning slowly (a Motion)
// under a uniform load along y_F deflects as the static cantilever does,
// w L^4 / 8 EI, up to the centrifugal stiffening of its slow spin.
TEST(BeamLoadSteadyState, ASlowlySpinningBladeDeflectsUnderItsLoad) {
    const BeamSection sec = steelStrip();
    BeamOptions o = cantileverOptions(4, false);
    o.model = DeformationModel::CCM;
    SpinningHub m(sec, o);
    const double w = 1e-3, Omega = 1e-3, L = o.length;
    SimTK::Motion::Steady(m.hub, Omega);
    BeamLoad::distributed(m.beams, *m.beam, Vec3(0, w, 0), Vec3(0), LoadFrame::Root);
    State s = m.system.realizeTopology();
    m.beams.solveSteadyState(s);
    m.system.realize(s, Stage::Position);
    const double exact = w * L * L * L * L / (8 * sec.bendingStiffness);
    // Omega^2 rho L^4 / EI ~ 1e-7: the stiffening is below the tolerance.
    EXPECT_NEAR(m.beam->getTipDeflection(s), exact, 1e-6 * exact);
}

// The Displacement method does not evaluate the loads beyond the cut (it
// reads the deformation only); force summation does, once per station on
// (x, L]. An inextensible beam's axial force is the force summation's, so
// there both methods evaluate them.
TEST(BeamLoadSectionLoads, TheDisplacementMethodDoesNotCallTheLoadFunctions) {
    for (bool axial : {true, false}) {
        BeamOptions o = cantileverOptions(4, false);
        o.axialDofs = axial;
        Cantilever c(steelStrip(), o);
        auto calls = std::make_shared<int>(0);
        BeamLoad::distributed(
            c.beams, *c.beam,
            [calls](const State&, const SectionKinematics&) {
                ++*calls;
                return LoadValue{Vec3(0, 1, 0), Vec3(0)};
            },
            LoadFrame::Ground);
        State s = c.system.realizeTopology();
        c.system.realize(s, Stage::Acceleration);
        *calls = 0;
        c.beam->calcSectionLoads(s, 0.2, SectionLoadMethod::Displacement);
        if (axial)
            EXPECT_EQ(*calls, 0);
        else
            EXPECT_GT(*calls, 0);
        *calls = 0;
        c.beam->calcSectionLoads(s, 0.2, SectionLoadMethod::ForceSummation);
        EXPECT_GT(*calls, 0);
    }
}
