// Loads on the beam (BeamLoad.h) in Simbody models: closed forms of the
// cantilever under point, distributed and torsional loads (static solve),
// the root reaction and the section loads seeing them, the Euler load of a
// dead compressive tip force, floating frames and child beams, the energy
// budget with dead and follower loads, momentum under an internal pair, a
// callback that reimplements the built-in air drag, a Winkler foundation,
// the amplitude as a State variable, and bad input (one test per rule).

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <iostream>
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
