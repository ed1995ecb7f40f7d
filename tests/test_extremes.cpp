// At the extremes: beams that feel Simbody's gravity, the static solve that
// finds the equilibrium (load continuation, path following past limit
// points), the range indicator of the second-order field, implicit
// integration of beams in floating frames.
#include "TestSupport.h"
#include "TipLoadedCantilever.h"
#include "reference/ClosedForms.h"
#include "reference/Elastica.h"
#include "reference/HeavyElastica.h"
#include "reference/MisesTruss.h"
#include "reference/RotatingCantilever.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace flexbeam;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

// The unit cantilever of the statics and range tests: rho = EI = L = 1.
BeamSection unitSection() {
    BeamSection s;
    s.massPerLength = 1;
    s.bendingStiffness = 1;
    return s;
}
BeamOptions unitOptions(int elements, int frames = 1) {
    BeamOptions o;
    o.length = 1;
    o.numElements = elements;
    o.floatingFrames = frames;
    return o;
}

// A cantilever clamped to a body welded to Ground, along x, in a model with
// (or without) a Force::Gravity.
struct Cantilever {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    std::unique_ptr<SimTK::Force::Gravity> gravity;
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Weld base;
    std::unique_ptr<Beam> beam;
    Cantilever(const SectionProfile& section, const BeamOptions& options, const SimTK::Vec3* g) {
        if (g)
            gravity = std::make_unique<SimTK::Force::Gravity>(forces, matter, *g);
        base = SimTK::MobilizedBody::Weld(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
            SimTK::Transform());
        beam = std::make_unique<Beam>(beams, base, SimTK::Transform(), section, options);
    }
};

} // namespace

// Beams feel the system's Force::Gravity, read from the State: the static
// droop of a cantilever under its own weight is rho g L^4 / 8 EI at small
// load; doubling the gravity in the State doubles it; disabling the element
// removes it; setGravity() that disagrees with the element is refused.
TEST(Gravity, BeamsFeelTheSystemsForceGravityFromTheState) {
    BeamSection s;
    s.massPerLength = 0.5;
    s.bendingStiffness = 200;
    BeamOptions o;
    o.length = 1.0;
    o.numElements = 8;
    const SimTK::Vec3 g(0, -9.81, 0);
    Cantilever c(s, o, &g);
    SimTK::State st = c.system.realizeTopology();
    EXPECT_EQ(c.beams.getGravity(st), g);
    c.beams.solveStaticEquilibrium(st);
    const double exact = reference::uniformLoadDeflection(s.massPerLength * 9.81, o.length,
                                                          s.bendingStiffness);
    const double droop = -c.beam->getTipDeflection(st);
    std::printf("droop under Force::Gravity %.6e m, rho g L^4/8EI %.6e m\n", droop, exact);
    EXPECT_NEAR(droop, exact, 1e-4 * exact) << "second-order effects of a 0.3 % droop";
    // Twice the gravity, in the State.
    SimTK::State st2 = c.system.realizeTopology();
    c.gravity->setGravityVector(st2, 2.0 * g);
    EXPECT_EQ(c.beams.getGravity(st2), 2.0 * g);
    c.beams.solveStaticEquilibrium(st2);
    EXPECT_NEAR(-c.beam->getTipDeflection(st2), 2 * exact, 2e-4 * exact);
    // Disabled: weightless.
    SimTK::State st0 = c.system.realizeTopology();
    c.gravity->disable(st0);
    EXPECT_EQ(c.beams.getGravity(st0), SimTK::Vec3(0));
    c.beams.solveStaticEquilibrium(st0);
    EXPECT_NEAR(c.beam->getTipDeflection(st0), 0.0, 1e-15);
    // The same vector given to setGravity() too is accepted; another refused.
    {
        Cantilever same(s, o, &g);
        same.beams.setGravity(g);
        EXPECT_NO_THROW(same.system.realizeTopology());
        Cantilever other(s, o, &g);
        other.beams.setGravity(SimTK::Vec3(0, -1.62, 0));
        const std::string e = errorOf([&] { other.system.realizeTopology(); });
        EXPECT_NE(e.find("does not agree with the system's Force::Gravity"), std::string::npos) << e;
    }
    // Without a Force::Gravity, setGravity() is what the beams feel.
    Cantilever none(s, o, nullptr);
    none.beams.setGravity(g);
    SimTK::State sn = none.system.realizeTopology();
    EXPECT_EQ(none.beams.getGravity(sn), g);
    none.beams.solveStaticEquilibrium(sn);
    EXPECT_NEAR(-none.beam->getTipDeflection(sn), droop, 1e-12 * droop);
}

// Implicit integration of beams in floating frames: CPodes (BDF, Newton)
// settles a heavy cantilever (q = rho g L^3 / EI = 3, 8 elements) with
// stiffness-proportional damping b2 to its static equilibrium, split into 4
// frames as unsplit, in as many steps. (Before the pieces used the exact
// field's inertia the split run did not finish: the junction's lifted
// inertia made the right-hand side non-smooth.) Tighter accuracies are in
// CPodesAtTightAccuracy below.
TEST(Implicit, CPodesSettlesASplitDampedBeamToItsStaticEquilibrium) {
    const BeamSection s = unitSection();
    const SimTK::Vec3 g(0, -3, 0);
    struct Run {
        double tip = 0, statics = 0;
        int steps = 0;
    };
    auto run = [&](int k) {
        BeamOptions o = unitOptions(8, k);
        o.divergenceLimit = 10;
        o.rayleighStiffness = 0.1; // first mode zeta 0.18, the highest overdamped
        Cantilever c(s, o, &g);
        SimTK::State st = c.system.realizeTopology();
        SimTK::State eq = st;
        c.beams.solveStaticEquilibrium(eq);
        c.system.realize(eq, SimTK::Stage::Position);
        Run r;
        r.statics = c.beam->getTipDeflection(eq);
        SimTK::CPodesIntegrator integ(c.system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
        integ.setAccuracy(1e-5);
        SimTK::TimeStepper ts(c.system, integ);
        ts.initialize(st);
        ts.stepTo(40.0); // 26 time constants of the first mode
        c.system.realize(integ.getState(), SimTK::Stage::Position);
        r.tip = c.beam->getTipDeflection(integ.getState());
        r.steps = integ.getNumStepsTaken();
        std::printf("k = %d: tip %.8f m, static %.8f m, %d CPodes steps\n", k, r.tip, r.statics,
                    r.steps);
        return r;
    };
    const Run one = run(1), four = run(4);
    EXPECT_NEAR(one.tip, one.statics, 1e-4 * std::abs(one.statics));
    EXPECT_NEAR(four.tip, four.statics, 1e-4 * std::abs(four.statics));
    EXPECT_LT(four.steps, 1.5 * one.steps);
}

// The heavy damped cantilever of the test above, at accuracies 1e-6 and
// 1e-8, and its dynamics. CPodes' difference-quotient Jacobian perturbs a
// velocity at rest by ~1e-16 or less; the coupling keeps the damping forces'
// share apart from the static loads (BeamDynamics::Share), so that this tiny
// increment is not lost in the round-off of the junction loads (before, the
// split beam's velocity columns were 13x off at a 1e-16 increment, 4.7e-3
// unsplit, and at 1e-6 the split run stalled at rest from t = 18.8 s with
// "mxstep steps taken"). Every run settles within its step budget, the split
// one in about the unsplit one's steps; and CPodes at 1e-8 follows the first
// 1.5 s of the motion as RKM at 1e-10 does (lighter damping there).
TEST(Implicit, CPodesAtTightAccuracy) {
    const BeamSection s = unitSection();
    const SimTK::Vec3 g(0, -3, 0);
    auto options = [](int k, double b2 = 0.1) {
        BeamOptions o = unitOptions(8, k);
        o.divergenceLimit = 10;
        o.rayleighStiffness = b2;
        o.rangeLimit = 1e3; // the release from straight is far out of range by design
        return o;
    };
    // Steps to t = 40 s (26 time constants), or -1 past the budget.
    auto settle = [&](int k, double accuracy, double& tip, double& statics) {
        Cantilever c(s, options(k), &g);
        SimTK::State st = c.system.realizeTopology();
        SimTK::State eq = st;
        c.beams.solveStaticEquilibrium(eq);
        c.system.realize(eq, SimTK::Stage::Position);
        statics = c.beam->getTipDeflection(eq);
        SimTK::CPodesIntegrator integ(c.system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
        integ.setAccuracy(accuracy);
        integ.setReturnEveryInternalStep(true);
        integ.initialize(st);
        const int budget = 5000;
        while (integ.getTime() < 40.0 && integ.getNumStepsTaken() < budget)
            integ.stepTo(40.0);
        c.system.realize(integ.getState(), SimTK::Stage::Position);
        tip = c.beam->getTipDeflection(integ.getState());
        std::printf("accuracy %.0e, k = %d: t = %.2f s after %d CPodes steps, tip %.9f m, "
                    "static %.9f m\n",
                    accuracy, k, integ.getTime(), integ.getNumStepsTaken(), tip, statics);
        return integ.getTime() >= 40.0 ? integ.getNumStepsTaken() : -1;
    };
    for (double accuracy : {1e-6, 1e-8}) {
        double tip1 = 0, static1 = 0, tip4 = 0, static4 = 0;
        const int one = settle(1, accuracy, tip1, static1);
        const int four = settle(4, accuracy, tip4, static4);
        ASSERT_GT(one, 0) << "unsplit, accuracy " << accuracy;
        ASSERT_GT(four, 0) << "4 frames, accuracy " << accuracy;
        EXPECT_NEAR(tip1, static1, 100 * accuracy * std::abs(static1));
        EXPECT_NEAR(tip4, static4, 100 * accuracy * std::abs(static4));
        EXPECT_LT(four, 1.5 * one) << "accuracy " << accuracy;
    }
    // Dynamics: the tip over the first 1.5 s (first period about 2.6 s),
    // CPodes at 1e-8 against Runge-Kutta-Merson at 1e-10, split in 4 frames,
    // with b2 = 1e-3 (at 0.1 the highest modes' damping rate, ~1e6 1/s,
    // holds RKM to microsecond steps: minutes).
    auto history = [&](bool implicit) {
        Cantilever c(s, options(4, 1e-3), &g);
        SimTK::State st = c.system.realizeTopology();
        std::unique_ptr<SimTK::Integrator> integ;
        if (implicit)
            integ = std::make_unique<SimTK::CPodesIntegrator>(c.system, SimTK::CPodes::BDF,
                                                              SimTK::CPodes::Newton);
        else
            integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(c.system);
        integ->setAccuracy(implicit ? 1e-8 : 1e-10);
        SimTK::TimeStepper ts(c.system, *integ);
        ts.initialize(st);
        std::vector<double> tips;
        for (int i = 1; i <= 15; ++i) {
            ts.stepTo(0.1 * i);
            c.system.realize(integ->getState(), SimTK::Stage::Position);
            tips.push_back(c.beam->getTipDeflection(integ->getState()));
        }
        return tips;
    };
    const std::vector<double> bdf = history(true), rk = history(false);
    double worst = 0, amplitude = 0;
    for (std::size_t i = 0; i < rk.size(); ++i) {
        worst = std::max(worst, std::abs(bdf[i] - rk[i]));
        amplitude = std::max(amplitude, std::abs(rk[i]));
    }
    std::printf("dynamics, 4 frames: CPodes 1e-8 vs RKM 1e-10, worst tip difference %.2e m of "
                "%.3f m\n",
                worst, amplitude);
    EXPECT_GT(amplitude, 0.3);
    EXPECT_LT(worst, 1e-5 * amplitude);
}

// The static solve on the heavy elastica (a cantilever under its own weight,
// q = rho g L^3 / EI), against the shooting solution of
// EI theta'' = q (L - s) cos(theta) (reference/HeavyElastica.h), with k = 1
// ... 16 floating frames on a mesh of 16 elements: every solve converges on
// the physical branch, and the tip error falls like k^-3 (the kinematic error
// of the second-order field in each piece) until the mesh error is reached.
TEST(Statics, HeavyElasticaConvergesForEveryFrameCount) {
    for (double q : {3.0, 10.0, 30.0}) {
        const reference::HeavyElasticaSolution exact = reference::heavyElastica(1, q, 1);
        ASSERT_TRUE(exact.converged);
        std::vector<double> errors;
        for (int k : {1, 2, 4, 8, 16}) {
            test::HeavyEquilibrium h;
            ASSERT_NO_THROW(h = test::solveHeavyCantilever(q, k, 16)) << "q " << q << " k " << k;
            const BeamSubsystem::StaticSolution& sol = h.solution;
            EXPECT_TRUE(sol.converged);
            EXPECT_TRUE(sol.stable) << "q " << q << " k " << k;
            EXPECT_LE(sol.residual, 1e-7 * sol.loadScale); // round-off of short pieces
            const SimTK::Vec3& tip = h.tip;
            // The tip deflection's error (as in the tip-load table), and the
            // tip's distance from the exact one.
            const double err = std::abs(tip[1] - exact.tipY);
            errors.push_back(err);
            std::printf("q = %4.0f k = %2d: tip (%.6f, %.6f) exact (%.6f, %.6f), deflection error "
                        "%.2e, distance %.2e L; %d steps, %d iterations, lambda_min %.3e\n",
                        q, k, tip[0], tip[1], exact.tipX, exact.tipY, err / -exact.tipY,
                        std::hypot(tip[0] - exact.tipX, tip[1] - exact.tipY),
                        sol.continuationSteps, sol.iterations, sol.smallestStiffnessEigenvalue);
        }
        // k = 16: the deflection within 1e-3 at q <= 30.
        EXPECT_LT(errors[4], 1e-3 * -exact.tipY) << "q " << q;
        // The order between k = 4 and 16: about 3.
        const double order = std::log2(errors[2] / errors[4]) / 2;
        EXPECT_GT(order, 2.5) << "q " << q;
        EXPECT_LT(order, 3.5) << "q " << q;
    }
}

// The tip-loaded elastica from PL^2/EI = 0.25 to 10, k = 1 ... 16: every
// solve converges on the physical branch: the split beam overstates the
// deflection (the second-order field's foreshortening is only quadratic) and
// the tip's deflection converges from above, monotonically in k.
TEST(Statics, TipLoadedElasticaConvergesFromAboveForEveryLoad) {
    for (double load : {0.25, 1.0, 3.0, 5.0, 10.0}) {
        const reference::ElasticaTip exact = reference::elasticaTip(load);
        double previous = std::numeric_limits<double>::infinity();
        for (int k : {1, 2, 4, 8, 16}) {
            test::TipLoadedEquilibrium r;
            ASSERT_NO_THROW(r = test::solveTipLoadedCantilever(load, k, 16))
                << "load " << load << " k " << k;
            EXPECT_TRUE(r.solution.stable);
            const double err = r.deflection - exact.deflection;
            std::printf("PL2/EI = %5.2f k = %2d: v/L %.6f exact %.6f (error %+.3e), %d steps, "
                        "%d iterations\n",
                        load, k, r.deflection, exact.deflection, err, r.solution.continuationSteps,
                        r.solution.iterations);
            EXPECT_GT(err, 0) << "load " << load << " k " << k;
            EXPECT_LT(err, previous) << "load " << load << " k " << k;
            previous = err;
        }
    }
}

// A snap-through followed past its limit points: a von Mises truss (two
// springs k from supports at (L -+ a, -h) to the tip of a long, soft
// cantilever, which adds the lateral stiffness k_b = 3 EI / L^3 and keeps the
// apex moving along y to O(w^2 / L); L = 100 a, so that the tension the
// springs put in the beam as its tip shortens, about 2 k (3/5) w^2 / L,
// stiffens it by only 1 % of k_b) under a dead load P = 1.5 P_lim pushing
// the apex down. Reference: P(w) = P_Mises(w) + k_b w (reference/
// MisesTruss.h). The path turns at the upper limit point, runs through the
// unstable branch, turns again at the lower one and reaches the inverted,
// stable equilibrium.
TEST(Statics, SnapThroughOfAMisesTrussIsFollowedPastItsLimitPoints) {
    const double L = 100, kb = 2.0;
    const reference::MisesTruss truss{1.0, 0.2, 1000.0};
    auto total = [&](double w) { return truss.load(w) + kb * w; };
    // The reference's upper limit load (dP/dw = 0 on (0, h), by bisection)
    // and the inverted equilibrium under P (P(w) = P on (2h, 1)).
    auto bisect = [](const std::function<double(double)>& f, double lo, double hi) {
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const double wLim = bisect([&](double w) { return truss.loadSlope(w) + kb; }, 0.0, truss.h);
    const double Plim = total(wLim);
    const double P = 1.5 * Plim;
    const double wRef = bisect([&](double w) { return total(w) - P; }, 2 * truss.h, 1.0);

    BeamSection s;
    s.massPerLength = 1;
    s.bendingStiffness = kb * L * L * L / 3;
    BeamOptions o;
    o.length = L;
    o.numElements = 8;
    o.divergenceLimit = L;
    Cantilever c(s, o, nullptr);
    SimTK::MobilizedBody::Free apex(
        c.matter.Ground(), SimTK::Transform(SimTK::Vec3(L, 0, 0)),
        SimTK::Body::Rigid(SimTK::MassProperties(1e-3, SimTK::Vec3(0), SimTK::Inertia(1e-6))),
        SimTK::Transform());
    c.beam->carry(apex, L);
    const double l0 = truss.naturalLength();
    SimTK::Force::TwoPointLinearSpring(c.forces, c.matter.Ground(),
                                       SimTK::Vec3(L - truss.a, -truss.h, 0), apex,
                                       SimTK::Vec3(0), truss.k, l0);
    SimTK::Force::TwoPointLinearSpring(c.forces, c.matter.Ground(),
                                       SimTK::Vec3(L + truss.a, -truss.h, 0), apex,
                                       SimTK::Vec3(0), truss.k, l0);
    SimTK::Force::ConstantForce(c.forces, apex, SimTK::Vec3(0), SimTK::Vec3(0, -P, 0));
    SimTK::State st = c.system.realizeTopology();
    const BeamSubsystem::StaticSolution sol = c.beams.solveStaticEquilibrium(st);
    c.system.realize(st, SimTK::Stage::Position);
    const double w = -c.beam->getTipDeflection(st);
    std::printf("P_lim %.6f N at w = %.6f m; under 1.5 P_lim: w %.6f m, reference %.6f m; "
                "%d steps, %d iterations, %d limit points at lambda",
                Plim, wLim, w, wRef, sol.continuationSteps, sol.iterations, sol.limitPoints);
    for (double l : sol.limitPointLoadFractions)
        std::printf(" %.5f", l);
    std::printf(" (reference %.5f, %.5f), lambda_min %.3e\n", 1 / 1.5,
                total(bisect([&](double v) { return truss.loadSlope(v) + kb; }, truss.h,
                             2 * truss.h)) / P,
                sol.smallestStiffnessEigenvalue);
    EXPECT_NEAR(w, wRef, 1e-3 * wRef);
    EXPECT_TRUE(sol.stable);
    ASSERT_EQ(sol.limitPoints, 2);
    EXPECT_NEAR(sol.limitPointLoadFractions[0] * P, Plim, 1e-2 * Plim);
}

// The equilibrium's stability: the smallest eigenvalue of -dqdd/dq at rest
// is the squared first clamped frequency of the unloaded cantilever
// ((1.8751)^4 EI / rho L^4, mesh error aside), falls under an axial
// compression and turns negative above the buckling load
// P_cr = pi^2 EI / 4 L^2: the straight column is then an equilibrium, but
// an unstable one, and is reported so.
TEST(Statics, StabilityOfTheEquilibriumIsReported) {
    auto column = [](double P) {
        Cantilever c(unitSection(), unitOptions(16), nullptr);
        SimTK::MobilizedBody::Free tip(
            c.matter.Ground(), SimTK::Transform(SimTK::Vec3(1, 0, 0)),
            SimTK::Body::Rigid(SimTK::MassProperties(1e-9, SimTK::Vec3(0), SimTK::Inertia(1e-12))),
            SimTK::Transform());
        c.beam->carry(tip, 1.0);
        SimTK::Force::ConstantForce(c.forces, tip, SimTK::Vec3(0), SimTK::Vec3(-P, 0, 0));
        SimTK::State st = c.system.realizeTopology();
        return c.beams.solveStaticEquilibrium(st);
    };
    const double Pcr = M_PI * M_PI / 4;
    const BeamSubsystem::StaticSolution free = column(0), below = column(0.5 * Pcr),
                                        above = column(2 * Pcr);
    const double w1 = std::pow(1.8751040687, 2);
    std::printf("lambda_min: unloaded %.6f (omega_1^2 = %.6f), 0.5 P_cr %.4f, 2 P_cr %.4f\n",
                free.smallestStiffnessEigenvalue, w1 * w1, below.smallestStiffnessEigenvalue,
                above.smallestStiffnessEigenvalue);
    EXPECT_NEAR(free.smallestStiffnessEigenvalue, w1 * w1, 1e-4 * w1 * w1);
    EXPECT_TRUE(free.stable);
    EXPECT_TRUE(below.stable);
    EXPECT_LT(below.smallestStiffnessEigenvalue, free.smallestStiffnessEigenvalue);
    EXPECT_FALSE(above.stable);
    EXPECT_LT(above.smallestStiffnessEigenvalue, 0);
}

// Bad input to the static solve, one test per rule; a model without loads.
TEST(Statics, BadInputIsRefusedAndNoLoadNeedsNoStep) {
    const SimTK::Vec3 g(0, -30, 0);
    Cantilever c(unitSection(), unitOptions(8, 4), &g);
    SimTK::State st = c.system.realizeTopology();
    std::string e = errorOf([&] { c.beams.solveStaticEquilibrium(st, 0.0); });
    EXPECT_NE(e.find("tolerance must be positive and finite, got 0"), std::string::npos) << e;
    e = errorOf([&] { c.beams.solveStaticEquilibrium(st, 1e-10, 0); });
    EXPECT_NE(e.find("maxIterations must be >= 1, got 0"), std::string::npos) << e;
    SimTK::State bad = st;
    bad.updZ()[0] = std::nan("");
    e = errorOf([&] { c.beams.solveStaticEquilibrium(bad); });
    EXPECT_NE(e.find("not finite"), std::string::npos) << e;
    // Without loads the start is the equilibrium: no step, no iteration.
    SimTK::State unloaded = c.system.realizeTopology();
    c.gravity->disable(unloaded);
    const BeamSubsystem::StaticSolution none = c.beams.solveStaticEquilibrium(unloaded);
    EXPECT_TRUE(none.converged);
    EXPECT_EQ(none.loadScale, 0.0);
    EXPECT_EQ(none.continuationSteps, 0);
    EXPECT_TRUE(none.stable);
}

// The steady state of a spinning hub (solveSteadyState): a blade on a hub
// held at Omega by Motion::Steady droops under Force::Gravity normal to its
// plane of rotation, stiffened by the centrifugal tension. Against the
// rotating cantilever's equation EI w'''' - (T w')' = -rho g (a shooting
// solution, reference/RotatingCantilever.h): the FE droop converges to it
// with the mesh (order >= 3) at every rate; the TLM has no stiffening and
// keeps the droop at rest; modal beams and a beam in 2 floating frames
// agree to their truncation. The stiffness eigenvalue grows with the
// spin (CCM); the TLM, whose in-plane mode softens to omega_lag^2 - Omega^2
// (checked to 1e-4 of Omega^2), is reported unstable above its critical rate.
TEST(SteadyState, SpinningBladeDroopsAsTheRotatingCantileverEquation) {
    const double rho = 1, L = 2, EIflap = 500, EIlag = 2000, r = 0.2, mt = 0.5, g = 9.81;
    struct Blade {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter{system};
        SimTK::GeneralForceSubsystem forces{system};
        BeamSubsystem beams{system};
        std::unique_ptr<Beam> beam;
    };
    auto solve = [&](double Omega, DeformationModel model, int n, int modes, int frames,
                     BeamSubsystem::StaticSolution* sol = nullptr) {
        Blade b;
        SimTK::Force::Gravity(b.forces, b.matter, SimTK::Vec3(0, 0, -g));
        SimTK::MobilizedBody::Pin hub(
            b.matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(5, SimTK::Vec3(0), SimTK::Inertia(0.1))),
            SimTK::Transform());
        SimTK::Motion::Steady(hub, Omega);
        BeamSection s;
        s.massPerLength = rho;
        s.bendingStiffness = EIlag;
        s.outOfPlaneBendingStiffness = EIflap;
        s.torsionalStiffness = 200;
        s.polarInertiaPerLength = 1e-3;
        BeamOptions o;
        o.length = L;
        o.numElements = n;
        o.model = model;
        o.outOfPlaneBending = true;
        o.tipMass = mt;
        o.floatingFrames = frames;
        if (modes != 0) {
            o.modal.enabled = true;
            o.modal.numModes = std::abs(modes);
            if (modes < 0) { // the modes of the beam spinning at Omega
                o.modal.spinRate = Omega;
                o.modal.spinRadius = r;
            }
        }
        b.beam = std::make_unique<Beam>(b.beams, hub, SimTK::Transform(SimTK::Vec3(r, 0, 0)), s, o);
        SimTK::State st = b.system.realizeTopology();
        const BeamSubsystem::StaticSolution out = b.beams.solveSteadyState(st);
        EXPECT_TRUE(out.converged);
        EXPECT_DOUBLE_EQ(hub.getRate(st), Omega); // the rate is kept
        if (sol)
            *sol = out;
        return b.beam->getTipOutOfPlaneDeflection(st);
    };
    double previousEigenvalue = -1, flapAtRest = 0;
    for (double Omega : {0.0, 10.0, 20.0, 30.0}) {
        const double exact = reference::staticFlapDroop(EIflap, rho, L, Omega, r, mt, g);
        BeamSubsystem::StaticSolution sol;
        const double e8 = solve(Omega, DeformationModel::CCM, 8, 0, 1, &sol) / exact - 1;
        const double e16 = solve(Omega, DeformationModel::CCM, 16, 0, 1) / exact - 1;
        std::printf("Omega %4.0f rad/s: droop %.6f m (shooting), FE n = 8 %+.2e, n = 16 %+.2e "
                    "(order %.2f); lambda_min %.4g 1/s^2\n",
                    Omega, exact, e8, e16, std::log2(std::abs(e8 / e16)),
                    sol.smallestStiffnessEigenvalue);
        EXPECT_LT(std::abs(e16), 1e-5) << Omega;
        if (Omega > 0) // at rest the cubic elements are exact at the nodes
            EXPECT_GT(std::log2(std::abs(e8 / e16)), 3.0) << Omega;
        EXPECT_TRUE(sol.stable);
        EXPECT_GT(sol.smallestStiffnessEigenvalue, previousEigenvalue) << Omega;
        previousEigenvalue = sol.smallestStiffnessEigenvalue;
        if (Omega == 0)
            flapAtRest = sol.smallestStiffnessEigenvalue; // omega_flap^2
    }
    const double rest = reference::staticFlapDroop(EIflap, rho, L, 0, r, mt, g);
    const double spun = reference::staticFlapDroop(EIflap, rho, L, 20, r, mt, g);
    EXPECT_NEAR(solve(20, DeformationModel::TLM, 16, 0, 1) / rest, 1.0, 1e-5);
    // Modal beams of the n = 16 mesh: the non-rotating modes' truncation
    // error falls as modes are added (not monotonically at the tip: the
    // Galerkin solution is best in energy), the modes of the beam spinning
    // at the rate represent the stiffened shape better.
    const double modal8 = solve(20, DeformationModel::CCM, 16, 8, 1) / spun - 1;
    const double modal12 = solve(20, DeformationModel::CCM, 16, 12, 1) / spun - 1;
    const double spinning8 = solve(20, DeformationModel::CCM, 16, -8, 1) / spun - 1;
    const double split = solve(20, DeformationModel::CCM, 16, 0, 2) / spun - 1;
    std::printf("Omega 20 rad/s: TLM keeps the droop at rest; non-rotating modes 8 %+.2e, 12 "
                "%+.2e; 8 spinning modes %+.2e; 2 frames %+.2e\n",
                modal8, modal12, spinning8, split);
    EXPECT_LT(std::abs(modal12), std::abs(modal8));
    EXPECT_LT(std::abs(modal12), 1e-4);
    EXPECT_LT(std::abs(spinning8), std::abs(modal8));
    EXPECT_LT(std::abs(split), 1e-3); // 2 pieces of 8 elements, second-order fields
    BeamSubsystem::StaticSolution tlm;
    solve(30, DeformationModel::TLM, 8, 0, 1, &tlm);
    std::printf("TLM at 30 rad/s: lambda_min %.4g 1/s^2 (unstable: %s)\n",
                tlm.smallestStiffnessEigenvalue, tlm.stable ? "no" : "yes");
    EXPECT_FALSE(tlm.stable);
    // The TLM's in-plane fundamental softens to omega_lag^2 - Omega^2, and
    // omega_lag^2 = (EI_lag / EI_flap) omega_flap^2 for this section.
    EXPECT_NEAR(tlm.smallestStiffnessEigenvalue, EIlag / EIflap * flapAtRest - 30.0 * 30.0,
                1e-4 * 900);
}

// solveSteadyState's own rule: the velocities it keeps must be finite.
TEST(SteadyState, NonFiniteVelocitiesAreRefused) {
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 4;
    test::PinnedHubModel m(7.845e-4, 0.05, test::example1Section(), o);
    SimTK::State st = m.system.realizeTopology();
    m.hub.setRate(st, std::nan(""));
    const std::string e = errorOf([&] { m.beams.solveSteadyState(st); });
    EXPECT_NE(e.find("solveSteadyState: the velocities in the State are not finite"),
              std::string::npos)
        << e;
    m.hub.setRate(st, 3.0); // a free hub spinning with a straight beam: already steady
    const BeamSubsystem::StaticSolution sol = m.beams.solveSteadyState(st);
    EXPECT_TRUE(sol.converged);
    EXPECT_EQ(sol.continuationSteps, 0);
    EXPECT_EQ(m.hub.getRate(st), 3.0);
}

// The range indicator: a heavy cantilever (q = rho g L^3 / EI) whose sections
// turn by q/6 rad at the tip (unsplit, linear): off at q = 0.3 (no warning),
// on at q = 3 (0.5 rad > 0.15 rad: one warning, with the time and the
// suggested number of frames, and only one however often the state is
// realized); the suggested k brings the split beam's equilibrium back
// within the limit. The Measure gives the same number.
TEST(RangeIndicator, WarnsOnceBeyondTheLimitAndTheSuggestedFramesBringItBack) {
    const BeamSection s = unitSection();
    auto solved = [&](double q, int k, std::string& warnings) {
        BeamOptions o = unitOptions(16, k);
        o.divergenceLimit = 100;
        const SimTK::Vec3 g(0, -q, 0);
        auto c = std::make_unique<Cantilever>(s, o, &g);
        BeamMeasure rotation(c->beams, *c->beam, BeamMeasure::Quantity::LocalRotation);
        SimTK::State st = c->system.realizeTopology();
        testing::internal::CaptureStderr();
        c->beams.solveStaticEquilibrium(st);
        c->system.realize(st, SimTK::Stage::Report);
        SimTK::State again = st;
        again.updTime() = 1.5;
        c->system.realize(again, SimTK::Stage::Acceleration);
        warnings = testing::internal::GetCapturedStderr();
        EXPECT_DOUBLE_EQ(rotation.getValue(st), c->beam->getLocalRotation(st));
        return std::make_pair(c->beam->getLocalRotation(st), c->beam->getSuggestedFloatingFrames(st));
    };
    std::string w;
    const auto [small, kSmall] = solved(0.3, 1, w);
    EXPECT_NEAR(small, 0.05, 1e-3); // q L^3 / 6 EI
    EXPECT_EQ(kSmall, 1);
    EXPECT_EQ(w, "");
    const auto [large, kLarge] = solved(3.0, 1, w);
    EXPECT_NEAR(large, 0.5, 1e-3);
    std::printf("warning: %s", w.c_str());
    // A static solution: said as such, without a time.
    EXPECT_NE(w.find("the static solution of beam 0 is outside the second-order field's "
                     "accurate range"),
              std::string::npos) << w;
    EXPECT_EQ(w.find("at t = "), std::string::npos) << w;
    EXPECT_NE(w.find("floatingFrames = " + std::to_string(kLarge) + " (now 1)"), std::string::npos)
        << w;
    EXPECT_EQ(w.find("warning", w.find("warning") + 1), std::string::npos) << "warned twice: " << w;
    EXPECT_GT(kLarge, 1);
    const auto [split, kSplit] = solved(3.0, kLarge, w);
    std::printf("q = 3: unsplit %.4f rad, suggested k = %d: %.4f rad (limit 0.15), suggests %d\n",
                large, kLarge, split, kSplit);
    EXPECT_LE(split, 0.15);
    EXPECT_EQ(kSplit, kLarge);
    EXPECT_EQ(w, "");
}

// The range is judged on the states the integration accepts, not on its
// trial states: RKM's first step over the whole 0.01 s of a stiff 3-element
// TLM beam on a spinning hub extrapolates the beam to tens of radians at the
// step's end, the step is rejected and retried, and the beam never leaves
// 0.01 rad. No warning; the trial state over the limit is seen (a Force that
// records the rotation of every state the integrator realizes), so the test
// exercises the case. And a genuine excursion in a dynamic run (a heavy
// cantilever released straight, swinging to twice its static 0.5 rad) is
// warned once, at a time after the start.
TEST(RangeIndicator, TrialStatesOfRejectedStepsAreNotWarned) {
    struct Recorder : SimTK::Force::Custom::Implementation {
        const Beam* beam = nullptr;
        mutable double largest = 0;
        void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                       SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
            largest = std::max(largest, beam->getLocalRotation(s));
        }
        SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    };
    BeamSection s = test::example1Section();
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 3;
    o.model = DeformationModel::TLM;
    o.tipMass = 0.01;
    test::PinnedHubModel m(7.845e-4, 0.05, s, o);
    auto* rec = new Recorder;
    rec->beam = m.beam.get();
    SimTK::Force::Custom recorder(m.forces, rec);
    SimTK::State st = m.system.realizeTopology();
    m.hub.setRate(st, 2.0);
    m.beam->setQ(st, toSimTK(m.beam->getModel().staticTipLoadShape(0.004)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-7);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(st);
    testing::internal::CaptureStderr();
    ts.stepTo(0.01);
    m.system.realize(ts.getState(), SimTK::Stage::Report);
    const std::string w = testing::internal::GetCapturedStderr();
    const double final = m.beam->getLocalRotation(ts.getState());
    std::printf("largest rotation of a trial state %.3g rad, at the end %.3g rad\n",
                rec->largest, final);
    EXPECT_GT(rec->largest, 10 * o.rangeLimit); // the rejected trial
    EXPECT_LT(final, 0.1 * o.rangeLimit);
    EXPECT_EQ(w, "");

    // A genuine excursion: q = 3 released straight.
    BeamOptions ho = unitOptions(8);
    ho.divergenceLimit = 100;
    const SimTK::Vec3 g(0, -3, 0);
    Cantilever c(unitSection(), ho, &g);
    SimTK::State cs = c.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator ci(c.system);
    ci.setAccuracy(1e-5);
    SimTK::TimeStepper cts(c.system, ci);
    cts.initialize(cs);
    testing::internal::CaptureStderr();
    cts.stepTo(1.0);
    const std::string cw = testing::internal::GetCapturedStderr();
    std::printf("released heavy cantilever: %s", cw.c_str());
    EXPECT_NE(cw.find("beam 0 left the second-order field's accurate range"), std::string::npos)
        << cw;
    EXPECT_EQ(cw.find("at t = 0 s"), std::string::npos) << cw;
    EXPECT_EQ(cw.find("warning", cw.find("warning") + 1), std::string::npos) << cw;
}

// A static solution carries its range verdict: the unsplit cantilever under
// PL^2/EI = 10 converges, stable, to a "solution" far outside the
// second-order field's range (its tip beyond the beam's length); the
// verdict says so, the warning speaks of a static solution (no time, no
// "blowing up") and suggests one piece per element, and that split
// solution is in range and within the mesh's error of the elastica.
TEST(RangeIndicator, AStaticSolutionCarriesItsVerdict) {
    const double load = 10, limit = 0.15;
    const int n = 8;
    testing::internal::CaptureStderr();
    const test::TipLoadedEquilibrium unsplit = test::solveTipLoadedCantilever(load, 1, n, limit);
    const std::string w = testing::internal::GetCapturedStderr();
    std::printf("PL^2/EI = 10 unsplit: tip v/L = %.3f, %s", unsplit.deflection, w.c_str());
    const BeamSubsystem::StaticSolution& sol = unsplit.solution;
    EXPECT_TRUE(sol.converged);
    EXPECT_FALSE(sol.inRange);
    ASSERT_EQ(sol.ranges.size(), 1u);
    const BeamSubsystem::StaticSolution::RangeVerdict& v = sol.ranges[0];
    EXPECT_EQ(v.beam, 0);
    EXPECT_FALSE(v.inRange);
    EXPECT_GT(v.localRotation, limit);
    EXPECT_EQ(v.rangeLimit, limit);
    EXPECT_EQ(v.floatingFrames, 1);
    EXPECT_TRUE(v.farOutside);
    EXPECT_EQ(v.suggestedFloatingFrames, n); // one piece per element: the first try
    EXPECT_NE(w.find("the static solution of beam 0 is outside"), std::string::npos) << w;
    EXPECT_NE(w.find("floatingFrames = 8 (now 1, one element per piece)"), std::string::npos) << w;
    EXPECT_NE(w.find("StaticSolution::inRange is false"), std::string::npos) << w;
    EXPECT_EQ(w.find("at t = "), std::string::npos) << w;
    EXPECT_EQ(w.find("blowing up"), std::string::npos) << w;
    EXPECT_EQ(w.find("not even one"), std::string::npos) << w;

    const test::TipLoadedEquilibrium split =
        test::solveTipLoadedCantilever(load, v.suggestedFloatingFrames, n, limit);
    const reference::ElasticaTip exact = reference::elasticaTip(load);
    const double error = std::abs(split.deflection - exact.deflection) / exact.deflection;
    std::printf("split into %d: v/L = %.5f (elastica %.5f, %.2f %%), local rotation %.3f rad\n",
                v.suggestedFloatingFrames, split.deflection, exact.deflection, 100 * error,
                split.solution.ranges[0].localRotation);
    EXPECT_TRUE(split.solution.converged);
    EXPECT_LT(error, 0.01);
    // Still beyond the limit at one piece per element (the root element turns
    // by about PL/EI * L/8): the verdict says so, and the only way further is
    // a finer mesh, which the warning then says.
    const BeamSubsystem::StaticSolution::RangeVerdict& vs = split.solution.ranges[0];
    EXPECT_EQ(split.solution.inRange, vs.localRotation <= limit);
    if (!vs.inRange) {
        testing::internal::CaptureStderr();
        test::solveTipLoadedCantilever(load, n, n, limit);
        const std::string ws = testing::internal::GetCapturedStderr();
        EXPECT_TRUE(vs.farOutside);
        EXPECT_EQ(vs.suggestedFloatingFrames, n);
        EXPECT_NE(ws.find("refine the mesh"), std::string::npos) << ws;
        EXPECT_EQ(ws.find("split it into"), std::string::npos) << ws;
    }
}

// Bad options of this file's features, one test per rule.
TEST(RangeIndicator, BadOptionsNameTheParameter) {
    BeamOptions o;
    o.length = 1;
    o.rangeLimit = 0;
    std::string e = errorOf([&] { validateBeamOptions(o); });
    EXPECT_NE(e.find("BeamOptions.rangeLimit"), std::string::npos) << e;
    EXPECT_NE(e.find("be positive (infinity: no warning)"), std::string::npos) << e;
    o.rangeLimit = std::nan("");
    e = errorOf([&] { validateBeamOptions(o); });
    EXPECT_NE(e.find("BeamOptions.rangeLimit"), std::string::npos) << e;
    o.rangeLimit = std::numeric_limits<double>::infinity();
    EXPECT_NO_THROW(validateBeamOptions(o));
    o.inertia = static_cast<InertiaModel>(7);
    e = errorOf([&] { validateBeamOptions(o); });
    EXPECT_NE(e.find("BeamOptions.inertia"), std::string::npos) << e;
    EXPECT_NE(e.find("be InertiaModel::Automatic, SecondOrder or ExactField"), std::string::npos)
        << e;
}

// The out-of-plane load indicator: a planar beam is rigid out of its plane,
// so gravity normal to it gives no droop at all. Warned once, in the static
// solution's words or with the time of a run, when the normal specific force
// exceeds BeamOptions::outOfPlaneLoadShare (1 %) of the in-plane one; not
// warned for gravity in the plane, for a tilt of 0.5 % (below the share),
// for a beam that bends out of its plane (which then droops by the closed
// form), or with the share set to infinity.
TEST(LoadPlaneIndicator, LoadsNormalToAPlanarBeamAreWarnedOnce) {
    auto warnings = [](const SimTK::Vec3& g, bool outOfPlane, double share, bool run,
                       double* droop = nullptr) {
        BeamOptions o = unitOptions(8);
        o.outOfPlaneBending = outOfPlane;
        o.outOfPlaneLoadShare = share;
        BeamSection s = unitSection();
        s.bendingStiffness = s.outOfPlaneBendingStiffness = 100;
        Cantilever c(s, o, &g);
        SimTK::State st = c.system.realizeTopology();
        testing::internal::CaptureStderr();
        if (run) {
            SimTK::RungeKuttaMersonIntegrator integ(c.system);
            SimTK::TimeStepper ts(c.system, integ);
            ts.initialize(st);
            ts.stepTo(0.05);
            ts.stepTo(0.1);
        } else {
            c.beams.solveStaticEquilibrium(st);
            c.system.realize(st, SimTK::Stage::Report);
            if (droop)
                *droop = c.beam->getTipOutOfPlaneDeflection(st);
        }
        return testing::internal::GetCapturedStderr();
    };
    const double inf = std::numeric_limits<double>::infinity();
    // Gravity along z_F, none in the plane: the rotor with its axis vertical.
    std::string w = warnings({0, 0, -9.81}, false, 0.01, false);
    std::printf("%s", w.c_str());
    EXPECT_NE(w.find("beam 0 is planar (BeamOptions::outOfPlaneBending off) and rigid out of "
                     "its x-y plane, but at the static solution it carries a load normal to "
                     "that plane"),
              std::string::npos) << w;
    EXPECT_NE(w.find("9.81 m/s^2 normal to the plane, with none in it"), std::string::npos) << w;
    EXPECT_EQ(w.find("warning", w.find("warning") + 1), std::string::npos) << "twice: " << w;
    // A run: warned once, with its time.
    w = warnings({0, -9.81, 0.2}, false, 0.01, true);
    EXPECT_NE(w.find("at t = 0 s it carries a load normal to that plane"), std::string::npos) << w;
    EXPECT_NE(w.find(" 2.038"), std::string::npos) << w; // 0.2 / 9.81: 2.04 %
    EXPECT_NE(w.find("% of the in-plane one"), std::string::npos) << w;
    EXPECT_EQ(w.find("warning", w.find("warning") + 1), std::string::npos) << "twice: " << w;
    // Not warned: in the plane, below the share, silenced, or modelled.
    EXPECT_EQ(warnings({0, -9.81, 0}, false, 0.01, true), "");
    EXPECT_EQ(warnings({0, -9.81, 0.049}, false, 0.01, true), ""); // 0.5 %
    EXPECT_EQ(warnings({0, 0, -9.81}, false, inf, false), "");
    double droop = 0;
    EXPECT_EQ(warnings({0, 0, -9.81}, true, 0.01, false, &droop), "");
    const double exact = reference::uniformLoadDeflection(9.81, 1.0, 100);
    EXPECT_NEAR(-droop, exact, 1e-3 * exact); // modelled: it droops
    // Bad option.
    BeamOptions o = unitOptions(4);
    o.outOfPlaneLoadShare = 0;
    const std::string e = errorOf([&] { validateBeamOptions(o); });
    EXPECT_NE(e.find("BeamOptions.outOfPlaneLoadShare"), std::string::npos) << e;
    EXPECT_NE(e.find("be positive"), std::string::npos) << e;
}
