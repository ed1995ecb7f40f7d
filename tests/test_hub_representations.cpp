// Ladder step 5: the same beam gives the same motion whatever the hub's
// Simbody representation (Pin; Free held by constraints; prescribed Motion
// against the physics core integrated on its own), and several beams on one
// hub or on a chain are coupled exactly.
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

const double kJH = 1.16, kRA = 0.121, kRate0 = 3.0;

BeamOptions options() {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    o.tipMass = 0.09;
    o.linearDrag = 0.3; // exercise the velocity-dependent hub loads too
    return o;
}

double torque(double t) { return 2.0 * std::sin(4 * t); }

SimTK::MassProperties hubMass(double J) {
    return SimTK::MassProperties(1.0, Vec3(0), SimTK::Inertia(J / 2 + 1e-3, J / 2 + 1e-3, J));
}

test::Trajectory runPin() {
    test::PinnedHubModel m(kJH, kRA, test::example2Section(), options());
    SimTK::Force::Custom(m.forces, new test::HubTorque(m.hub, torque));
    return test::runPinnedHub(m, kRate0, -0.1, 1e-10, 0.1, 5);
}

} // namespace

TEST(HubRepresentations, FreeHubHeldByConstraintsMovesLikeAPin) {
    const test::Trajectory pin = runPin();
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Free hub(matter.Ground(), Transform(), SimTK::Body::Rigid(hubMass(kJH)),
                                   Transform());
    SimTK::Constraint::Ball(matter.Ground(), Vec3(0), hub, Vec3(0));
    SimTK::Constraint::ConstantAngle(matter.Ground(), SimTK::UnitVec3(SimTK::ZAxis), hub,
                                     SimTK::UnitVec3(SimTK::XAxis));
    SimTK::Constraint::ConstantAngle(matter.Ground(), SimTK::UnitVec3(SimTK::ZAxis), hub,
                                     SimTK::UnitVec3(SimTK::YAxis));
    SimTK::Force::Custom(forces, new test::HubTorque(hub, torque));
    Beam beam(beams, hub, Transform(Vec3(kRA, 0, 0)), test::example2Section(), options());
    State s = system.realizeTopology();
    system.realize(s, SimTK::Stage::Position);
    hub.setUToFitAngularVelocity(s, Vec3(0, 0, kRate0));
    beam.setQ(s, toSimTK(beam.getModel().staticTipLoadShape(-0.1)));
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-10);
    integ.setConstraintTolerance(1e-12);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    double maxTip = 0, maxRate = 0;
    for (int k = 1; k <= 5; ++k) {
        ts.stepTo(0.1 * k);
        const State& st = ts.getState();
        maxTip = std::max(maxTip, std::abs(beam.getTipDeflection(st) - pin.tip[k - 1]));
        maxRate = std::max(maxRate,
                           std::abs(hub.getBodyAngularVelocity(st)[2] - pin.rate[k - 1]));
    }
    EXPECT_EQ(beams.getNumForwardDynamicsCalls(ts.getState()), 1 + 6); // probed: constrained
    std::printf("Free+constraints vs Pin: max tip diff %.2e m, max rate diff %.2e rad/s\n",
                maxTip, maxRate);
    EXPECT_LT(maxTip, 1e-8);
    EXPECT_LT(maxRate, 1e-8);
}

TEST(HubRepresentations, PrescribedHubMotionMatchesStandaloneCoreIntegration) {
    // theta(t) = a sin(w t): Motion::Sinusoid in Simbody; the physics core
    // integrated here by RK4 with the analytic frame kinematics.
    const double a = 0.3, w = 3.0;
    test::PinnedHubModel m(kJH, kRA, test::example2Section(), options());
    SimTK::Motion::Sinusoid(m.hub, SimTK::Motion::Position, a, w, 0.0);
    State s = m.system.realizeTopology();
    const Eigen::VectorXd q0 = m.beam->getModel().staticTipLoadShape(0.05);
    m.beam->setQ(s, toSimTK(q0));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-10);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);

    const BeamModel& model = m.beam->getModel();
    const int n = model.numDofs();
    auto rhs = [&](double t, const Eigen::VectorXd& y) {
        const double td = a * w * std::cos(w * t), tdd = -a * w * w * std::sin(w * t);
        FrameMotion V;
        V.omega = Eigen::Vector3d(0, 0, td);
        V.velocity = Eigen::Vector3d(0, td * kRA, 0);
        Vector6d A;
        A << 0, 0, tdd, -td * td * kRA, tdd * kRA, 0;
        Eigen::VectorXd dy(2 * n);
        dy << y.tail(n), model.evaluate(y.head(n), y.tail(n), V).accelerations(A);
        return dy;
    };
    Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * n);
    y.head(n) = q0;
    double t = 0, maxDiff = 0, maxTip = 0;
    for (int k = 1; k <= 5; ++k) {
        const double t1 = 0.1 * k;
        y = test::rk4(rhs, y, t, t1, 10000);
        t = t1;
        ts.stepTo(t1);
        const double tipCore = model.displacement(y.head(n), model.length())[1];
        maxTip = std::max(maxTip, std::abs(tipCore));
        maxDiff = std::max(maxDiff, std::abs(m.beam->getTipDeflection(ts.getState()) - tipCore));
        EXPECT_NEAR(m.hub.getAngle(ts.getState()), a * std::sin(w * t1), 1e-9);
    }
    std::printf("Prescribed Motion vs standalone core: max tip diff %.2e m (of %.3f m)\n",
                maxDiff, maxTip);
    EXPECT_LT(maxDiff, 1e-8 * maxTip);
}

TEST(MultipleBeams, TwoOpposedBeamsOnOneHubEqualOneBeamOnHalfTheHub) {
    // By symmetry, beams at 0 and 180 degrees with equal deformation each
    // load a hub of inertia J like one beam loads a hub of inertia J/2.
    auto run = [](int beamsOnHub) {
        test::PinnedHubModel m(beamsOnHub == 2 ? kJH : kJH / 2, kRA, test::example2Section(),
                               options());
        std::unique_ptr<Beam> second;
        if (beamsOnHub == 2)
            second = std::make_unique<Beam>(
                m.beams, m.hub, Transform(SimTK::Rotation(M_PI, SimTK::ZAxis), Vec3(-kRA, 0, 0)),
                test::example2Section(), options());
        State s = m.system.realizeTopology();
        m.hub.setRate(s, kRate0);
        const SimTK::Vector q0 = toSimTK(m.beam->getModel().staticTipLoadShape(-0.2));
        m.beam->setQ(s, q0);
        if (second) second->setQ(s, q0);
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(1e-10);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        ts.stepTo(0.7);
        std::vector<double> r = {m.beam->getTipDeflection(ts.getState()),
                                 m.hub.getRate(ts.getState())};
        if (second) r.push_back(second->getTipDeflection(ts.getState()));
        return r;
    };
    const std::vector<double> one = run(1), two = run(2);
    EXPECT_NEAR(two[0], one[0], 1e-9);
    EXPECT_NEAR(two[2], one[0], 1e-9);
    EXPECT_NEAR(two[1], one[1], 1e-9);
    EXPECT_GT(std::abs(one[1] - kRate0), 1e-3); // the beams did load the hub
}

TEST(MultipleBeams, BeamsOnTwoBodiesOfAChainAreCoupledExactly) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Pin link1(matter.Ground(), Transform(), SimTK::Body::Rigid(hubMass(0.05)),
                                    Transform());
    SimTK::MobilizedBody::Pin link2(link1, Transform(Vec3(0.3, 0, 0)),
                                    SimTK::Body::Rigid(hubMass(0.02)), Transform());
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 3;
    o.tipMass = 0.015;
    Beam b1(beams, link1, Transform(SimTK::Rotation(M_PI / 2, SimTK::ZAxis), Vec3(0.05, 0, 0)),
            test::example1Section(), o);
    Beam b2(beams, link2, Transform(Vec3(0.05, 0, 0)), test::example1Section(), o);
    State s = system.realizeTopology();
    link1.setRate(s, 4.0);
    link2.setRate(s, -6.0);
    b1.setQ(s, toSimTK(b1.getModel().staticTipLoadShape(0.01)));
    b2.setQ(s, toSimTK(b2.getModel().staticTipLoadShape(-0.01)));
    SimTK::RungeKuttaMersonIntegrator integ(system);
    const double accuracy = 1e-8;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    auto energy = [&](const State& st) { return test::totalEnergy(system, beams, st); };
    auto Lz = [&](const State& st) { return test::totalMomentum(matter, beams, st)[0][2]; };
    const double E0 = energy(ts.getState()), L0 = Lz(ts.getState());
    ts.stepTo(0.3);
    EXPECT_EQ(beams.getNumForwardDynamicsCalls(ts.getState()), 1); // no constraints: J M^-1 J^T
    EXPECT_LT(std::abs(energy(ts.getState()) - E0), 10 * accuracy * E0);
    EXPECT_LT(std::abs(Lz(ts.getState()) - L0), 10 * accuracy * std::abs(L0));
    EXPECT_GT(std::abs(link2.getRate(ts.getState()) + 6.0), 1e-3);
}
