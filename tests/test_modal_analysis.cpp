// Modal analysis of whole models (flexbeam::analyzeModes, linearize,
// campbellDiagram): frequencies against the FE beam's own eigenvalues and
// closed forms, stiffening and softening with spin, damping ratios, the
// modes of a free hub and of a free-floating bus, a simulation started in a
// mode, and bad input.
#include "NonUniformCases.h"
#include "TestSupport.h"
#include "TwoLinkArm.h"
#include "reference/ClosedForms.h"
#include "reference/PaperHubBeam.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

using namespace flexbeam;
using Dof = BeamMesh::Dof;

namespace {

// A beam clamped to a body welded to Ground: no rigid coordinate at all.
struct WeldedBeam {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Weld base;
    std::unique_ptr<Beam> beam;
    WeldedBeam(const SectionProfile& section, const BeamOptions& options) {
        base = SimTK::MobilizedBody::Weld(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
            SimTK::Transform());
        beam = std::make_unique<Beam>(beams, base, SimTK::Transform(), section, options);
    }
};

// A beam on a hub spinning at a prescribed constant rate about z (Motion::Steady).
struct SpinningBeam {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;
    SpinningBeam(const SectionProfile& section, const BeamOptions& options, double Omega,
                 double rA) {
        hub = SimTK::MobilizedBody::Pin(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
            SimTK::Transform());
        SimTK::Motion::Steady(hub, Omega);
        beam = std::make_unique<Beam>(beams, hub, SimTK::Transform(SimTK::Vec3(rA, 0, 0)),
                                      section, options);
    }
    SimTK::State state() {
        SimTK::State s = system.realizeTopology();
        system.realize(s, SimTK::Stage::Velocity);
        return s;
    }
};

std::vector<double> flexibleFrequencies(const ModalAnalysis& a) {
    std::vector<double> w;
    for (const Mode& m : a.modes())
        if (!m.isRigidBody)
            w.push_back(m.naturalFrequency);
    return w;
}

// How much of a mode's beam coordinates lie in the DOF family @p kinds.
double familyShare(const Mode& m, const LinearModel& lm, const BeamModel& model,
                   std::initializer_list<Dof> kinds) {
    double in = 0, all = 0;
    for (std::size_t k = 0; k < lm.coordinates().size(); ++k) {
        const StateCoordinate& c = lm.coordinates()[k];
        if (c.kind != StateCoordinate::Kind::Beam)
            continue;
        const double v = std::norm(m.coordinates[Eigen::Index(k)]);
        all += v;
        for (int node = 1; node <= model.numElements(); ++node)
            for (Dof d : kinds)
                if (model.dofIndex(node, d) == c.index)
                    in += v;
    }
    return all > 0 ? in / all : 0;
}

// The frequencies (rad/s) of the modes whose shape lies mostly in a family.
std::vector<double> familyModes(const ModalAnalysis& a, const BeamModel& model,
                                std::initializer_list<Dof> kinds, bool oscillatoryOnly = true) {
    std::vector<double> w;
    for (const Mode& m : a.modes())
        if (!m.isRigidBody && (!oscillatoryOnly || !m.isReal) &&
            familyShare(m, a.linearModel(), model, kinds) > 0.5)
            w.push_back(m.naturalFrequency);
    return w;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

} // namespace

// Test 1: a clamped beam on a welded hub. With no rigid coordinate and no
// frame motion the FE beam is linear, M qdd + K q = 0: the linearization's
// frequencies must be the generalized eigenvalues of its own M and K to
// round-off, and against the Euler-Bernoulli roots they show the mesh error
// and its fourth order.
TEST(ModalAnalysis, ClampedBeamFrequenciesAreTheEigenvaluesOfItsOwnMassAndStiffness) {
    const BeamSection s = test::example2Section();
    const double L = 1.8, scale = std::sqrt(s.bendingStiffness / (s.massPerLength * L * L * L * L));
    const double beta[3] = {1.8751040687, 4.6940911330, 7.8547574382};
    std::vector<std::array<double, 3>> errors;
    for (int n : {4, 8, 16}) {
        BeamOptions o;
        o.length = L;
        o.numElements = n;
        WeldedBeam w(s, o);
        SimTK::State st = w.system.realizeTopology();
        const ModalAnalysis a = analyzeModes(w.system, st);
        const BeamModel& m = w.beam->getModel();
        ASSERT_EQ(int(a.modes().size()), m.numDofs()) << "one mode per DOF, no rigid-body mode";
        EXPECT_EQ(a.numRigidBodyModes(), 0);
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.stiffness().toDense(),
                                                                     m.mass().toDense());
        const Eigen::VectorXd exact = es.eigenvalues().cwiseSqrt();
        const std::vector<double> got = flexibleFrequencies(a);
        double worst = 0, worstZeta = 0;
        for (int k = 0; k < m.numDofs(); ++k) {
            worst = std::max(worst, std::abs(got[std::size_t(k)] / exact[k] - 1));
            worstZeta = std::max(worstZeta, std::abs(a.modes()[std::size_t(k)].dampingRatio));
            EXPECT_FALSE(a.modes()[std::size_t(k)].isReal);
        }
        std::printf("n = %2d: %d modes, largest relative difference from eig(K, M) %.1e "
                    "(omega_max %.3g rad/s), |zeta| <= %.1e, %d evaluations\n",
                    n, m.numDofs(), worst, exact[m.numDofs() - 1], worstZeta,
                    a.linearModel().numEvaluations());
        EXPECT_LT(worst, 1e-8);
        EXPECT_LT(worstZeta, 1e-8);
        std::array<double, 3> e{};
        for (int k = 0; k < 3; ++k)
            e[std::size_t(k)] = got[std::size_t(k)] / (beta[k] * beta[k] * scale) - 1;
        errors.push_back(e);
    }
    for (int k = 0; k < 3; ++k) {
        const double order = std::log2(errors[1][std::size_t(k)] / errors[2][std::size_t(k)]);
        std::printf("mode %d: error vs Euler-Bernoulli n = 4, 8, 16: %.2e %.2e %.2e, order %.2f\n",
                    k + 1, errors[0][std::size_t(k)], errors[1][std::size_t(k)],
                    errors[2][std::size_t(k)], order);
        EXPECT_GT(errors[2][std::size_t(k)], 0) << "Hermite elements are stiff: above the exact";
        EXPECT_NEAR(order, 4.0, 0.25);
    }
}

// Test 2: the spinning cantilever (CCM, hub radius 0, prescribed spin):
// flapwise frequencies against Wright et al. (1982); the lead-lag modes are
// the flap modes with omega^2 - Omega^2, exactly for the FE model; a
// depth-tapered beam against the shooting solution.
TEST(ModalAnalysis, SpinningCantileverFlapAndLagMatchWrightAndShooting) {
    BeamSection s = test::example2Section();
    s.outOfPlaneBendingStiffness = s.bendingStiffness;
    const double L = 1.8, t = std::sqrt(s.massPerLength * L * L * L * L / s.bendingStiffness);
    BeamOptions o;
    o.length = L;
    o.numElements = 16;
    o.outOfPlaneBending = true;
    double worstWright = 0, worstLag = 0;
    for (const auto& row : reference::wrightFlapwiseTable()) {
        if (row.speed > 10)
            continue;
        const double Omega = row.speed / t;
        SpinningBeam sb(s, o, Omega, 0.0);
        const ModalAnalysis a = analyzeModes(sb.system, sb.state());
        const BeamModel& m = sb.beam->getModel();
        EXPECT_EQ(a.linearModel().numStates(), 2 * m.numDofs()) << "the prescribed hub is no state";
        const std::vector<double> flap = familyModes(a, m, {Dof::OutOfPlane, Dof::OutOfPlaneSlope});
        const std::vector<double> lag = familyModes(a, m, {Dof::Transverse, Dof::Slope});
        ASSERT_GE(flap.size(), 3u);
        ASSERT_GE(lag.size(), 3u);
        for (int k = 0; k < 3; ++k) {
            const double e = std::abs(flap[std::size_t(k)] * t / row.lambda[k] - 1);
            worstWright = std::max(worstWright, e);
            EXPECT_LT(e, 1e-4) << "T = " << row.speed << " mode " << k + 1;
            const double w2 = flap[std::size_t(k)] * flap[std::size_t(k)] - Omega * Omega;
            const double el = std::abs(lag[std::size_t(k)] / std::sqrt(w2) - 1);
            worstLag = std::max(worstLag, el);
            EXPECT_LT(el, 1e-8) << "T = " << row.speed << " mode " << k + 1;
        }
    }
    std::printf("flap vs Wright et al.: worst %.1e over 3 modes, T = 0..10; lag vs "
                "sqrt(flap^2 - Omega^2): worst %.1e\n",
                worstWright, worstLag);
    // A depth-tapered beam (rho A ~ u, EI ~ u^3) spinning at lambda = 5, hub
    // radius 0.1 L: flap and lag against the shooting solution.
    const test::TaperCase taper;
    BeamOptions to = test::beamOptions(taper.L, 16);
    to.outOfPlaneBending = true;
    for (bool flap : {true, false}) {
        const reference::NonUniformCantilever ref = taper.shooting(flap, 5.0);
        const std::vector<double> exact = ref.frequencies(3);
        SpinningBeam sb(taper.profile(), to, ref.spin, 0.1 * taper.L);
        const ModalAnalysis a = analyzeModes(sb.system, sb.state());
        const std::vector<double> got =
            flap ? familyModes(a, sb.beam->getModel(), {Dof::OutOfPlane, Dof::OutOfPlaneSlope})
                 : familyModes(a, sb.beam->getModel(), {Dof::Transverse, Dof::Slope});
        for (int k = 0; k < 3; ++k) {
            const double e = std::abs(got[std::size_t(k)] / exact[std::size_t(k)] - 1);
            std::printf("tapered, %s mode %d: %.6f rad/s vs shooting %.6f (%.1e)\n",
                        flap ? "flap" : "lag", k + 1, got[std::size_t(k)], exact[std::size_t(k)], e);
            EXPECT_LT(e, 1e-4);
        }
    }
}

// Test 3: the TLM softens: K - Omega^2 M (in plane) is singular at Omega =
// omega_1, the beam's first clamped frequency (with its tip mass): the first
// in-plane frequency falls to zero there and the eigenvalue is real and
// positive above it. The CCM stays stable at every rate.
TEST(ModalAnalysis, TlmLosesStabilityAtItsCriticalSpinAndTheCcmNever) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 8;
    o.tipMass = 0.09;
    o.model = DeformationModel::TLM;
    const double w1 = BeamModel(s, o).naturalFrequencies()[0];
    double previous = INFINITY;
    for (double ratio : {0.0, 0.5, 0.9, 0.99}) {
        SpinningBeam sb(s, o, ratio * w1, 0.121);
        const ModalAnalysis a = analyzeModes(sb.system, sb.state());
        const double f1 = a.modes().front().naturalFrequency;
        EXPECT_TRUE(a.isStable()) << ratio;
        EXPECT_LT(f1, previous) << "the TLM softens";
        // Closed form of the model: omega^2 = omega_1^2 - Omega^2.
        EXPECT_NEAR(f1, w1 * std::sqrt(1 - ratio * ratio), 1e-7 * w1) << ratio;
        previous = f1;
    }
    for (double ratio : {1.01, 1.5}) {
        SpinningBeam sb(s, o, ratio * w1, 0.121);
        const ModalAnalysis a = analyzeModes(sb.system, sb.state());
        EXPECT_FALSE(a.isStable()) << ratio;
        const Mode& m = a.modes()[std::size_t(a.leastStableMode())];
        EXPECT_TRUE(m.isReal);
        EXPECT_NEAR(m.eigenvalue.real(), w1 * std::sqrt(ratio * ratio - 1), 1e-6 * w1);
        std::printf("TLM at %.2f omega_1: %s\n", ratio, a.stabilityReport().c_str());
    }
    o.model = DeformationModel::CCM;
    for (double ratio : {0.5, 1.0, 1.5, 5.0, 20.0}) {
        SpinningBeam sb(s, o, ratio * w1, 0.121);
        const ModalAnalysis a = analyzeModes(sb.system, sb.state());
        EXPECT_TRUE(a.isStable()) << ratio << ": " << a.stabilityReport();
        EXPECT_GT(a.modes().front().naturalFrequency, w1) << "the CCM stiffens";
    }
}

// Test 5: Rayleigh damping C = b1 M + b2 K on the FE beam gives zeta_k =
// b1 / (2 omega_k) + b2 omega_k / 2 exactly; linear drag beta1 per length on
// a uniform beam without tip mass is C = (beta1 / rho) M: zeta_k = beta1 /
// (2 rho omega_k).
TEST(ModalAnalysis, RayleighAndDragDampingRatiosAreTheClosedForms) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 6;
    const Eigen::VectorXd w = BeamModel(s, o).naturalFrequencies();
    o.rayleighMass = 0.4;
    o.rayleighStiffness = 2e-4;
    {
        WeldedBeam wb(s, o);
        const ModalAnalysis a = analyzeModes(wb.system, wb.system.realizeTopology());
        double worst = 0;
        for (std::size_t k = 0; k < a.modes().size(); ++k) {
            const Mode& m = a.modes()[k];
            const double wk = w[Eigen::Index(k)];
            const double zeta = o.rayleighMass / (2 * wk) + o.rayleighStiffness * wk / 2;
            if (zeta >= 1)
                continue; // overdamped: a real pair
            worst = std::max(worst, std::abs(m.dampingRatio - zeta));
            EXPECT_NEAR(m.naturalFrequency, wk, 1e-8 * wk);
        }
        std::printf("Rayleigh: largest |zeta - (b1/(2w) + b2 w/2)| = %.1e\n", worst);
        EXPECT_LT(worst, 1e-8);
    }
    o.rayleighMass = o.rayleighStiffness = 0;
    o.linearDrag = 0.3;
    {
        WeldedBeam wb(s, o);
        const ModalAnalysis a = analyzeModes(wb.system, wb.system.realizeTopology());
        double worst = 0;
        for (std::size_t k = 0; k < a.modes().size(); ++k) {
            const double zeta = o.linearDrag / (2 * s.massPerLength * w[Eigen::Index(k)]);
            worst = std::max(worst, std::abs(a.modes()[k].dampingRatio - zeta));
        }
        std::printf("linear drag: largest |zeta - beta1/(2 rho w)| = %.1e\n", worst);
        EXPECT_LT(worst, 1e-8);
    }
}

// Test 8: a free-floating bus with two beams: six rigid-body modes, and
// flexible frequencies that do not depend on where the bus is or how it is
// turned.
TEST(ModalAnalysis, FreeFloatingBusHasSixRigidBodyModesAndPoseIndependentFrequencies) {
    std::vector<double> reference;
    for (int pose = 0; pose < 3; ++pose) {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        SimTK::GeneralForceSubsystem forces(system);
        BeamSubsystem beams(system);
        SimTK::MobilizedBody::Free bus(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(
                SimTK::MassProperties(20, SimTK::Vec3(0), SimTK::Inertia(2, 3, 4))),
            SimTK::Transform());
        BeamSection s = test::example1Section();
        s.outOfPlaneBendingStiffness = 3.0;
        BeamOptions o;
        o.length = 0.5;
        o.numElements = 4;
        o.outOfPlaneBending = true;
        o.tipMass = 0.01;
        Beam left(beams, bus, SimTK::Transform(SimTK::Rotation(SimTK::Pi, SimTK::ZAxis),
                                               SimTK::Vec3(-0.3, 0, 0)),
                  s, o);
        Beam right(beams, bus, SimTK::Transform(SimTK::Vec3(0.3, 0, 0)), s, o);
        SimTK::State st = system.realizeTopology();
        system.realize(st, SimTK::Stage::Time);
        if (pose > 0) {
            bus.setQToFitTransform(
                st, SimTK::Transform(SimTK::Rotation(0.7 * pose, SimTK::UnitVec3(1, 2, 3)),
                                     SimTK::Vec3(pose, -2.0 * pose, 0.5)));
        }
        const ModalAnalysis a = analyzeModes(system, st);
        EXPECT_EQ(a.numRigidBodyModes(), 6) << pose;
        const std::vector<double> w = flexibleFrequencies(a);
        EXPECT_EQ(int(w.size()), left.getModel().numDofs() + right.getModel().numDofs());
        if (pose == 0) {
            reference = w;
            continue;
        }
        double worst = 0;
        for (std::size_t k = 0; k < w.size(); ++k)
            worst = std::max(worst, std::abs(w[k] / reference[k] - 1));
        std::printf("pose %d: flexible frequencies differ from pose 0 by %.1e at most\n", pose,
                    worst);
        EXPECT_LT(worst, 1e-7);
    }
}

// Test 4: the paper's hub, free (no motor; J_H), with its beam (Example
// 4.2, inextensible, tip mass): the coupled frequencies against an
// independent computation from the dense matrix form of the paper's
// equations (reference/PaperHubBeam.h): at rest, the generalized eigenvalues
// of its mass and stiffness; spinning freely at 3.473 rad/s, the eigenvalues
// of its own central-difference Jacobian. The free hub's angle is a
// rigid-body mode.
TEST(ModalAnalysis, FreeHubAndBeamMatchTheDenseHubBeamEquations) {
    reference::PaperSystem p;
    p.rho = 0.69167;
    p.EA = 0;
    p.EI = 6.8952e10 * 1.3021e-10;
    p.L = 1.8;
    p.JH = 1.16;
    p.rA = 0.121;
    p.mt = 0.09;
    p.b1 = p.b2 = p.beta1 = 0;
    p.ne = 6;
    p.axial = false;
    p.torque = [](double) { return 0.0; };
    p.build();
    const int n = p.n;
    for (double Omega : {0.0, 3.473}) {
        // The dense model's linearization: y = (theta, thetadot, q, qd).
        const int N = 2 + 2 * n;
        Eigen::VectorXd y0 = Eigen::VectorXd::Zero(N);
        y0[1] = Omega;
        Eigen::MatrixXd J(N, N);
        for (int j = 0; j < N; ++j) {
            const double h = 1e-7;
            Eigen::VectorXd a = y0, b = y0;
            a[j] += h;
            b[j] -= h;
            J.col(j) = (p.rhs(0, a) - p.rhs(0, b)) / (2 * h);
        }
        Eigen::EigenSolver<Eigen::MatrixXd> es(J);
        std::vector<double> dense;
        for (int k = 0; k < N; ++k)
            if (es.eigenvalues()[k].imag() > 0 && std::abs(es.eigenvalues()[k]) > 1e-3)
                dense.push_back(std::abs(es.eigenvalues()[k]));
        std::sort(dense.begin(), dense.end());
        // flexbeam: a free pin hub with the beam at radius r_A, spinning.
        BeamSection sec{p.rho, 0, p.EI};
        BeamOptions o;
        o.length = p.L;
        o.numElements = p.ne;
        o.tipMass = p.mt;
        test::PinnedHubModel m(p.JH, p.rA, sec, o);
        SimTK::State s = m.system.realizeTopology();
        m.hub.setRate(s, Omega);
        const ModalAnalysis a = analyzeModes(m.system, s);
        EXPECT_EQ(a.numRigidBodyModes(), 1) << "the free hub's angle and its spin";
        const std::vector<double> w = flexibleFrequencies(a);
        ASSERT_EQ(w.size(), dense.size());
        double worst = 0;
        for (std::size_t k = 0; k < w.size(); ++k)
            worst = std::max(worst, std::abs(w[k] / dense[k] - 1));
        std::printf("free hub at %.3f rad/s: %zu coupled frequencies (first %.6f rad/s, dense "
                    "%.6f) within %.1e of the dense equations\n",
                    Omega, w.size(), w[0], dense[0], worst);
        EXPECT_LT(worst, 1e-7);
        // The cyclic angle moves at the spin rate and nothing depends on it.
        if (Omega > 0)
            ASSERT_EQ(a.linearModel().operatingPoint().cyclicCoordinates.size(), 1u);
        // The clamped-hub (J_H -> infinity) frequency lies below the free one.
        EXPECT_GT(w[0], BeamModel(sec, o).naturalFrequencies()[0]);
    }
}

// Test 6: a small-amplitude simulation started in a mode oscillates at the
// mode's frequency and decays at its damping: the nonlinear model follows
// its linearization Re(a e^{lambda t} shape), to the order of the amplitude.
// The hub is free (a beam on a prescribed hub has linear q-equations: the
// CCM's nonlinearity is in the coupling with the hub), spinning at 3.473
// rad/s, with mass-proportional damping.
TEST(ModalAnalysis, ASimulationStartedInAModeFollowsIt) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 6;
    o.tipMass = 0.09;
    o.rayleighMass = 0.2;
    std::vector<double> misfit;
    for (double amplitude : {1e-2, 1.0, 10.0}) {
        test::PinnedHubModel m(1.16, 0.121, s, o);
        SimTK::State op = m.system.realizeTopology();
        m.hub.setRate(op, 3.473);
        const ModalAnalysis a = analyzeModes(m.system, op);
        int k = 0;
        while (a.modes()[std::size_t(k)].isRigidBody)
            ++k; // the first flexible mode
        const Mode& mode = a.modes()[std::size_t(k)];
        const std::complex<double> tipShape = mode.beams[0].displacement.back()[1];
        const SimTK::State s0 = a.modeState(m.system, op, k, 0.0, amplitude);
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(1e-10);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s0);
        const double period = 2 * M_PI / mode.dampedFrequency;
        double worst = 0;
        for (int i = 1; i <= 200; ++i) {
            const double t = 3 * period * i / 200;
            ts.stepTo(t);
            const double linear = (amplitude * std::exp(mode.eigenvalue * t) * tipShape).real();
            worst = std::max(worst, std::abs(m.beam->getTipDeflection(ts.getState()) - linear));
        }
        misfit.push_back(worst / (amplitude * std::abs(tipShape)));
        std::printf("first flexible mode (%.4f Hz, zeta %.4f), amplitude %.0e deflection "
                    "scales: simulation vs linear prediction over 3 periods %.2e of the "
                    "amplitude\n",
                    mode.dampedFrequency / (2 * M_PI), mode.dampingRatio, amplitude,
                    misfit.back());
        EXPECT_GT(mode.dampingRatio, 0.0);
    }
    // At 1e-4 L the simulation follows the linear mode closely: same
    // frequency, same decay.
    EXPECT_LT(misfit[0], 1e-3);
    // What remains is the nonlinearity: it grows with the amplitude, at
    // least in proportion to it.
    EXPECT_GT(misfit[1] / misfit[0], 50.0);
    EXPECT_GT(misfit[2] / misfit[1], 5.0);
}

// Test 7: the two-link arm (a body and a second beam carried) hanging under
// gravity, against the same arm built as a pure-Simbody rigid-finite-element
// chain and analysed by the same code: the chain's frequencies converge to
// flexbeam's as the chain is refined (second order), and no drift-control
// mode appears (the carried bodies are no coordinates).
TEST(ModalAnalysis, TwoLinkArmMatchesTheRigidElementChainAsItIsRefined) {
    const SimTK::Vec3 g(0, -9.81, 0);
    const double down = -M_PI / 2;
    test::TwoLinkArm fb(0, 8, down, g);
    const ModalAnalysis a = analyzeModes(fb.system, fb.state());
    const int dofs = fb.link1->getModel().numDofs() + fb.link2->getModel().numDofs() + 1;
    EXPECT_EQ(a.linearModel().numStates(), 2 * dofs) << "elbow pin and both beams, nothing else";
    EXPECT_EQ(int(a.modes().size()), dofs);
    EXPECT_EQ(a.numRigidBodyModes(), 0);
    EXPECT_TRUE(a.isStable());
    const std::vector<double> w = flexibleFrequencies(a);
    std::vector<std::array<double, 4>> errors;
    for (int m : {4, 8, 16}) {
        test::TwoLinkArm chain(m, 0, down, g);
        const ModalAnalysis c = analyzeModes(chain.system, chain.state());
        EXPECT_EQ(int(c.modes().size()), 2 * m + 1);
        const std::vector<double> wc = flexibleFrequencies(c);
        std::array<double, 4> e{};
        for (int k = 0; k < 4; ++k)
            e[std::size_t(k)] = std::abs(wc[std::size_t(k)] / w[std::size_t(k)] - 1);
        errors.push_back(e);
        std::printf("RFE chain m = %2d: frequencies %.4f %.4f %.4f %.4f rad/s, relative to "
                    "flexbeam %.1e %.1e %.1e %.1e\n",
                    m, wc[0], wc[1], wc[2], wc[3], e[0], e[1], e[2], e[3]);
    }
    std::printf("flexbeam n = 8: %.4f %.4f %.4f %.4f rad/s\n", w[0], w[1], w[2], w[3]);
    for (int k = 0; k < 4; ++k) {
        const double order = std::log2(errors[1][std::size_t(k)] / errors[2][std::size_t(k)]);
        EXPECT_GT(order, 1.6) << "mode " << k + 1;
        EXPECT_LT(errors[2][std::size_t(k)], 1e-2) << "mode " << k + 1;
    }
}

// The Campbell diagram of the spinning CCM beam: the lag branch stiffens with
// the spin, modes are tracked by shape, and the TLM's first branch loses
// stability at its critical rate.
TEST(ModalAnalysis, CampbellDiagramTracksModesAndFindsTheTlmCriticalRate) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 6;
    o.tipMass = 0.09;
    const double w1 = BeamModel(s, o).naturalFrequencies()[0];
    std::vector<double> rates;
    for (int i = 0; i <= 12; ++i)
        rates.push_back(1.5 * w1 * i / 12);
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
        o.model = model;
        CampbellOptions co;
        co.numBranches = 3;
        const CampbellDiagram d = campbellDiagram(
            [&](double Omega) {
                SpinningBeam sb(s, o, Omega, 0.121);
                return analyzeModes(sb.system, sb.state());
            },
            rates, co);
        ASSERT_EQ(d.branches().size(), 3u);
        const CampbellBranch& first = d.branches()[0];
        for (std::size_t b = 0; b < 3; ++b)
            for (const CampbellPoint& pt : d.branches()[b].points)
                if (pt.mac < 0.99)
                    std::printf("%s branch %zu at %.3f rad/s: MAC %.3f, %.4f Hz\n",
                                model == DeformationModel::CCM ? "CCM" : "TLM", b, pt.parameter,
                                pt.mac, pt.naturalFrequencyHz);
        EXPECT_GT(d.smallestMac(), 0.9);
        if (model == DeformationModel::CCM) {
            for (std::size_t i = 1; i < first.points.size(); ++i)
                EXPECT_GT(first.points[i].naturalFrequencyHz, first.points[i - 1].naturalFrequencyHz);
            EXPECT_TRUE(std::isnan(first.instabilityOnset()));
        } else {
            // Unstable from the first rate above omega_1 (1.0 w1 is at i = 8).
            EXPECT_NEAR(first.instabilityOnset(), rates[9], 1e-12);
            EXPECT_TRUE(std::isnan(d.branches()[1].instabilityOnset()));
        }
        const std::string csv = ::testing::TempDir() + "campbell.csv";
        d.writeCsv(csv, "spin [rad/s]");
        std::ifstream f(csv);
        std::string header;
        std::getline(f, header);
        EXPECT_EQ(header.rfind("spin [rad/s],branch,", 0), 0u) << header;
        int rows = 0;
        for (std::string line; std::getline(f, line);)
            ++rows;
        EXPECT_EQ(rows, 3 * int(rates.size()));
    }
}

// Inputs and outputs: B, C, D and the transfer function of a welded beam
// with a tip force: at omega -> 0 the static compliance L^3/(3 EI), and the
// transfer function's poles at the modes.
TEST(ModalAnalysis, InputAndOutputMatricesGiveTheStaticComplianceAndThePoles) {
    const BeamSection s = test::example2Section();
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::DiscreteForces inputs(forces, matter);
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Weld base(
        matter.Ground(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
        SimTK::Transform());
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 6;
    o.rayleighMass = 0.1;
    Beam beam(beams, base, SimTK::Transform(), s, o);
    // The tip force acts on a small body carried at the tip.
    SimTK::MobilizedBody::Planar tip(
        base, SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1e-3, SimTK::Vec3(0), SimTK::Inertia(1e-8))),
        SimTK::Transform());
    beam.carry(tip, o.length);
    SimTK::State st = system.realizeTopology();
    beams.assembleCarriedBodies(st);
    const LinearModel lm = linearize(
        system, st, LinearizationOptions(),
        {LinearInput::stationForce(inputs, tip, SimTK::Vec3(0), SimTK::Vec3(0, 1, 0), "tip_force")},
        {{"tip_deflection", "m", [&](const SimTK::State& x) { return beam.getTipDeflection(x); }}});
    ASSERT_EQ(lm.B().cols(), 1);
    ASSERT_EQ(lm.C().rows(), 1);
    EXPECT_EQ(lm.inputNames()[0], "tip_force");
    EXPECT_NEAR(lm.D()(0, 0), 0.0, 1e-12);
    const double compliance = std::real(lm.frequencyResponse(0.0)(0, 0));
    const double exact = std::pow(o.length, 3) / (3 * s.bendingStiffness);
    std::printf("static compliance from C (-A)^-1 B: %.9e m/N, L^3/(3 EI) = %.9e\n",
                compliance, exact);
    EXPECT_NEAR(compliance, exact, 1e-7 * exact);
    // Near a pole the response is large.
    const ModalAnalysis a = analyzeModes(system, st);
    const double w0 = a.modes()[0].dampedFrequency;
    EXPECT_GT(std::abs(lm.frequencyResponse(w0)(0, 0)), 10 * compliance);
}

// Mode states and CSV files: a mode drawn at a phase moves the beam by the
// shape; the files hold every mode.
TEST(ModalAnalysis, ModeStatesAndFilesHoldTheModes) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    WeldedBeam w(s, o);
    const SimTK::State op = w.system.realizeTopology();
    const ModalAnalysis a = analyzeModes(w.system, op);
    for (int k : {0, 2}) {
        const Mode& m = a.modes()[std::size_t(k)];
        for (double phase : {0.0, 1.0}) {
            const SimTK::State x = a.modeState(w.system, op, k, phase, 0.5);
            const double expected =
                (std::polar(0.5, phase) * m.beams[0].displacement.back()[1]).real();
            EXPECT_NEAR(w.beam->getTipDeflection(x), expected, 1e-6 * std::abs(expected) + 1e-15);
        }
    }
    EXPECT_THROW(a.modeState(w.system, op, 99, 0, 1), std::out_of_range);
    const std::string dir = ::testing::TempDir();
    a.writeCsv(dir + "modes.csv");
    a.writeShapesCsv(dir + "shapes.csv");
    std::ifstream f(dir + "modes.csv");
    int rows = -1;
    for (std::string line; std::getline(f, line);)
        ++rows;
    EXPECT_EQ(rows, int(a.modes().size()));
    std::ifstream g(dir + "shapes.csv");
    int shapeRows = -1;
    for (std::string line; std::getline(g, line);)
        ++shapeRows;
    EXPECT_EQ(shapeRows, int(a.modes().size()) *
                             (w.beam->getModel().numDofs() + 3 * 11));
}

// Beams split into floating frames and modal beams are linearized piece by
// piece, coordinate by coordinate: the linearized dynamics of k pieces are
// those of the unsplit beam (the frames only re-parametrize the rigid part),
// and a modal beam keeping all its modes is the FE beam.
TEST(ModalAnalysis, SplitAndModalBeamsHaveTheFrequenciesOfTheFeBeam) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 8;
    o.tipMass = 0.09;
    auto frequencies = [&](const BeamOptions& opt, double Omega) {
        SpinningBeam sb(s, opt, Omega, 0.121);
        return flexibleFrequencies(analyzeModes(sb.system, sb.state()));
    };
    for (double Omega : {0.0, 3.473}) {
        const std::vector<double> fe = frequencies(o, Omega);
        for (int k : {2, 4}) {
            BeamOptions split = o;
            split.floatingFrames = k;
            const std::vector<double> w = frequencies(split, Omega);
            ASSERT_EQ(w.size(), fe.size());
            double worst = 0;
            for (std::size_t i = 0; i < 6; ++i)
                worst = std::max(worst, std::abs(w[i] / fe[i] - 1));
            std::printf("spin %.3f rad/s, %d floating frames: first 6 frequencies within %.1e of "
                        "the unsplit beam's\n",
                        Omega, k, worst);
            EXPECT_LT(worst, 1e-8);
        }
        BeamOptions modal = o;
        modal.modal.enabled = true;
        modal.modal.numModes = 16; // all of the 8-element beam's modes
        const std::vector<double> w = frequencies(modal, Omega);
        ASSERT_EQ(w.size(), fe.size());
        for (std::size_t i = 0; i < w.size(); ++i)
            EXPECT_NEAR(w[i], fe[i], 1e-8 * fe[i]) << i;
    }
}

// Test 9: bad input, one test per rule.
TEST(ModalAnalysisInput, BadInputIsRefusedWithTheRule) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 2;
    WeldedBeam w(s, o);
    SimTK::State st = w.system.realizeTopology();
    // A State of another system.
    WeldedBeam other(s, o);
    SimTK::State foreign = other.system.realizeTopology();
    other.beam->setQ(foreign, SimTK::Vector(other.beam->getNumCoordinates(), 0.0));
    {
        SimTK::MultibodySystem bigger;
        SimTK::SimbodyMatterSubsystem m2(bigger);
        SimTK::MobilizedBody::Pin p(m2.Ground(), SimTK::Transform(),
                                    SimTK::Body::Rigid(SimTK::MassProperties(
                                        1, SimTK::Vec3(0), SimTK::Inertia(1))),
                                    SimTK::Transform());
        SimTK::State sb = bigger.realizeTopology();
        EXPECT_NE(errorOf([&] { analyzeModes(w.system, sb); }).find("belongs to another system"),
                  std::string::npos);
    }
    // Not realized.
    {
        SimTK::State empty;
        EXPECT_NE(errorOf([&] { analyzeModes(w.system, empty); }).find("not realized"),
                  std::string::npos);
    }
    // Non-finite coordinates.
    {
        SimTK::State bad = st;
        w.system.realize(bad, SimTK::Stage::Model);
        bad.updZ()[0] = NAN; // a beam coordinate (Beam::setQ() refuses NaN itself)
        EXPECT_NE(errorOf([&] { analyzeModes(w.system, bad); }).find("is not finite"),
                  std::string::npos);
    }
    // Options out of range.
    {
        LinearizationOptions lo;
        lo.relativeStep = 0;
        EXPECT_NE(errorOf([&] { linearize(w.system, st, lo); }).find("relativeStep"),
                  std::string::npos);
        lo = LinearizationOptions();
        lo.rigidStep = -1;
        EXPECT_NE(errorOf([&] { linearize(w.system, st, lo); }).find("rigidStep"),
                  std::string::npos);
        ModalAnalysisOptions mo;
        mo.stationsPerBeam = 1;
        EXPECT_NE(errorOf([&] { analyzeModes(w.system, st, mo); }).find("stationsPerBeam"),
                  std::string::npos);
        mo = ModalAnalysisOptions();
        mo.rigidBodyTolerance = -1;
        EXPECT_NE(errorOf([&] { analyzeModes(w.system, st, mo); }).find("rigidBodyTolerance"),
                  std::string::npos);
    }
    // A state that is not an equilibrium: the beam deflected and released.
    {
        SimTK::State bent = st;
        w.beam->setQ(bent, toSimTK(w.beam->getModel().staticTipLoadShape(0.1)));
        const std::string e = errorOf([&] { analyzeModes(w.system, bent); });
        EXPECT_NE(e.find("not an equilibrium"), std::string::npos) << e;
        EXPECT_NE(e.find("beam 0"), std::string::npos) << e;
        // Flagged instead of refused when asked.
        LinearizationOptions lo;
        lo.requireOperatingPoint = false;
        const LinearModel lm = linearize(w.system, bent, lo);
        EXPECT_FALSE(lm.operatingPoint().isOperatingPoint);
        EXPECT_GT(lm.operatingPoint().residualOffset, 1.0);
    }
    // A prescribed motion that accelerates.
    {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        BeamSubsystem beams(system);
        SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                      SimTK::Body::Rigid(SimTK::MassProperties(
                                          1, SimTK::Vec3(0), SimTK::Inertia(1))),
                                      SimTK::Transform());
        SimTK::Motion::Sinusoid(hub, SimTK::Motion::Velocity, 2.0, 3.0, 0.5);
        Beam b(beams, hub, SimTK::Transform(), s, o);
        SimTK::State sp = system.realizeTopology();
        const std::string e = errorOf([&] { analyzeModes(system, sp); });
        EXPECT_NE(e.find("prescribed motion"), std::string::npos) << e;
        EXPECT_NE(e.find("accelerates"), std::string::npos) << e;
    }
    // Campbell diagram input.
    EXPECT_NE(errorOf([&] { campbellDiagram([](double) { return ModalAnalysis(); }, {}); })
                  .find("no parameters"),
              std::string::npos);
    // Eigen-solver input.
    EXPECT_NE(errorOf([] { solveEigenproblem(Eigen::MatrixXd::Zero(2, 3)); }).find("square"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  solveEigenproblem(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Zero(2));
              }).find("positive"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  modalAssurance(Eigen::VectorXcd::Zero(2), Eigen::VectorXcd::Zero(3));
              }).find("different sizes"),
              std::string::npos);
}

// What a newcomer meets (README, "Modal analysis"): a free hub spinning
// against drag is not an operating point, and the message says what to do
// with a moving state (a Motion, solveSteadyState(), not a static solve that
// zeroes the velocities) and what a state scale is; held by Motion::Steady
// and in its steady shape, the same model is analyzed. A rigid-body mode's
// damping ratio is 0 (its lambda is round-off); a modal beam without a
// number of modes names both ways to give one.
TEST(ModalAnalysisInput, MessagesSayWhatToDo) {
    const BeamSection s = test::example2Section();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    o.linearDrag = 0.3;
    {
        // A free hub spinning against drag.
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        BeamSubsystem beams(system);
        SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                      SimTK::Body::Rigid(SimTK::MassProperties(
                                          5, SimTK::Vec3(0), SimTK::Inertia(1.16))),
                                      SimTK::Transform());
        Beam b(beams, hub, SimTK::Transform(SimTK::Vec3(0.121, 0, 0)), s, o);
        SimTK::State st = system.realizeTopology();
        hub.setRate(st, 3.473);
        const std::string e = errorOf([&] { analyzeModes(system, st); });
        EXPECT_NE(e.find("not an equilibrium"), std::string::npos) << e;
        EXPECT_NE(e.find("the model moves"), std::string::npos) << e;
        EXPECT_NE(e.find("Motion::Steady"), std::string::npos) << e;
        EXPECT_NE(e.find("solveSteadyState()"), std::string::npos) << e;
        EXPECT_EQ(e.find("solve the static equilibrium first"), std::string::npos) << e;
    }
    {
        // At rest and bent: a static solve is the advice, and a state scale is said.
        WeldedBeam w(s, o);
        SimTK::State bent = w.system.realizeTopology();
        w.beam->setQ(bent, toSimTK(w.beam->getModel().staticTipLoadShape(1e-3)));
        const std::string e = errorOf([&] { analyzeModes(w.system, bent); });
        EXPECT_NE(e.find("solveStaticEquilibrium()"), std::string::npos) << e;
        EXPECT_NE(e.find("a state scale is a coordinate's typical size"), std::string::npos) << e;
    }
    {
        // The same free hub held by a Motion, in its steady shape: analyzed.
        SpinningBeam sb(s, o, 3.473, 0.121);
        SimTK::State st = sb.state();
        sb.beams.solveSteadyState(st);
        const ModalAnalysis a = analyzeModes(sb.system, st);
        EXPECT_TRUE(a.isStable());
        EXPECT_EQ(a.modes().size(), 8u); // 2 x 4 beam coordinates, the hub held
    }
    {
        // A rigid-body mode at rest: damping ratio 0.
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        BeamSubsystem beams(system);
        SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                      SimTK::Body::Rigid(SimTK::MassProperties(
                                          5, SimTK::Vec3(0), SimTK::Inertia(1.16))),
                                      SimTK::Transform());
        BeamOptions undamped = o;
        undamped.linearDrag = 0;
        Beam b(beams, hub, SimTK::Transform(), s, undamped);
        const SimTK::State st = system.realizeTopology();
        const ModalAnalysis a = analyzeModes(system, st);
        ASSERT_FALSE(a.modes().empty());
        ASSERT_TRUE(a.modes()[0].isRigidBody);
        EXPECT_EQ(a.modes()[0].dampingRatio, 0.0);
        EXPECT_FALSE(a.modes()[1].isRigidBody);
    }
    {
        BeamOptions m = o;
        m.modal.enabled = true;
        const std::string e = errorOf([&] { validateBeamOptions(m); });
        EXPECT_NE(e.find("modal.numModes"), std::string::npos) << e;
        EXPECT_NE(e.find("modal.cutoffFrequency"), std::string::npos) << e;
    }
}
