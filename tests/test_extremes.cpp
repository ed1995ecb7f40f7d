// At the extremes: beams that feel Simbody's gravity, the static solve that
// finds the equilibrium (load continuation, path following past limit
// points), the range indicator of the second-order field, implicit
// integration of beams in floating frames.
#include "TestSupport.h"
#include "reference/ClosedForms.h"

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
// inertia made the right-hand side non-smooth.) Tighter than about 1e-5 the
// split run stalls once at rest: CPodes' difference-quotient Jacobian
// perturbs a velocity by sqrt(eps) |u|, which at rest falls below the
// round-off of the split beam's right-hand side (README, "Large deflection").
TEST(Implicit, CPodesSettlesASplitDampedBeamToItsStaticEquilibrium) {
    BeamSection s;
    s.massPerLength = 1;
    s.bendingStiffness = 1;
    const SimTK::Vec3 g(0, -3, 0);
    struct Run {
        double tip = 0, statics = 0;
        int steps = 0;
    };
    auto run = [&](int k) {
        BeamOptions o;
        o.length = 1;
        o.numElements = 8;
        o.floatingFrames = k;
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
