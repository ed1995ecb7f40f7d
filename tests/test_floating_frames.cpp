// Beams clamped to beams and beams split into floating frames (large
// deflection):
//  - small-amplitude identity: k pieces and the unsplit beam with the same
//    mesh have the same linearized dynamics; their difference shrinks at
//    least like amplitude^2 (the slope is measured);
//  - the elastica: a cantilever under a dead tip load, unsplit (the
//    second-order answer, PL^3/3EI) and split (converging to the exact
//    elastica as k grows, at an observed order);
//  - conservation: a tumbling free base with a split 3-D beam (energy and
//    all six momenta) and the damped budget;
//  - a T: a beam clamped mid-span to another conserves energy and momentum,
//    and a child continuing its parent's axis is the unsplit beam;
//  - bad input, one test per rule.
#include "TestSupport.h"
#include "TipLoadedCantilever.h"
#include "reference/Elastica.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>

using namespace flexbeam;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

TEST(Elastica, SplitBeamConvergesToTheExactElastica) {
    for (double load : {1.0, 3.0}) {
        const reference::ElasticaTip exact = reference::elasticaTip(load);
        std::vector<double> err;
        for (int k : {1, 2, 4, 8}) {
            const test::TipLoadedEquilibrium t = test::solveTipLoadedCantilever(load, k, 16);
            const double e = std::abs(t.deflection - exact.deflection) / exact.deflection;
            std::printf("PL^2/EI = %g  k = %d: v/L = %.6f (elastica %.6f, error %.3e), "
                        "shortening %.6f (elastica %.6f), %d Newton iterations, residual "
                        "%.1e\n",
                        load, k, t.deflection, exact.deflection, e, t.shortening,
                        exact.shortening, t.solution.iterations, t.solution.residual);
            // Accelerations left against the load per mass P / (rho L) = P.
            ASSERT_LT(t.solution.residual, 1e-6 * load);
            if (k == 1) // the second-order beam deflects as the linear one
                EXPECT_NEAR(t.deflection, load / 3, 1e-6 * load);
            err.push_back(e);
        }
        for (std::size_t i = 2; i < err.size(); ++i) {
            const double order = std::log2(err[i - 1] / err[i]);
            std::printf("  observed order k = %d -> %d: %.2f\n", 1 << (i - 1), 1 << i, order);
            EXPECT_GT(order, 1.5);
        }
        EXPECT_LT(err.back(), 0.01);
    }
}

namespace {

// A hub on a Pin about z (inertia 1 kg m^2) with one beam (Example 4.2's
// section, L = 1.8 m), driven by a torque pulse of peak @p torque (N m) for
// 0.5 s; the tip deflection in F every 0.01 s over 1.5 s, and the largest
// relative energy error after the pulse.
struct PulseRun {
    std::vector<double> tip;
    double energyDrift = 0;
};
PulseRun runPulse(double torque, int pieces, int elements, double accuracy,
                  bool modal = false, bool carry = false) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = elements;
    o.floatingFrames = pieces;
    if (modal) {
        o.modal.enabled = true;
        o.modal.numModes = 2;
    }
    test::PinnedHubModel m(1.0, 0.05, test::example2Section(), o);
    SimTK::Force::Custom(m.forces, new test::HubTorque(m.hub, [torque](double t) {
                             return t < 0.5 ? torque * std::sin(2 * M_PI * t / 0.5) : 0.0;
                         }));
    std::unique_ptr<MobilizedBody::Free> tip;
    if (carry) {
        SimTK::Body::Rigid tipBody(
            SimTK::MassProperties(0.05, Vec3(0), SimTK::Inertia(1e-4)));
        tip = std::make_unique<MobilizedBody::Free>(m.matter.Ground(), Transform(), tipBody,
                                                    Transform());
        m.beam->carry(*tip, 1.8);
    }
    State s = m.system.realizeTopology();
    if (carry)
        m.beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    PulseRun r;
    double E0 = 0;
    for (int k = 1; k <= 150; ++k) {
        ts.stepTo(0.01 * k);
        r.tip.push_back(m.beam->getTipDeflection(ts.getState()));
        if (k == 50)
            E0 = m.totalEnergy(ts.getState());
        if (k > 50)
            r.energyDrift =
                std::max(r.energyDrift, std::abs(m.totalEnergy(ts.getState()) - E0) / E0);
    }
    return r;
}


} // namespace

TEST(FloatingFrames, SmallAmplitudeIdentityWithTheUnsplitBeam) {
    for (int k : {2, 4}) {
        std::vector<double> diff, amp;
        for (double torque : {0.4, 0.2, 0.1}) {
            const PulseRun one = runPulse(torque, 1, 8, 1e-10);
            const PulseRun split = runPulse(torque, k, 8, 1e-10);
            diff.push_back(test::maxDifference(one.tip, split.tip));
            amp.push_back(test::maxAbs(one.tip));
            std::printf("k = %d, torque %.2f N m: tip amplitude %.4e m (%.2f %% of L), max "
                        "difference %.3e m, energy drift %.1e / %.1e\n",
                        k, torque, amp.back(), 100 * amp.back() / 1.8, diff.back(),
                        one.energyDrift, split.energyDrift);
            EXPECT_LT(split.energyDrift, 1e-7);
        }
        for (std::size_t i = 1; i < diff.size(); ++i) {
            const double slope = std::log(diff[i - 1] / diff[i]) / std::log(amp[i - 1] / amp[i]);
            std::printf("  slope of the difference against the amplitude: %.2f\n", slope);
            EXPECT_GT(slope, 2.0);
        }
    }
}

TEST(FloatingFrames, CarriedTipBodyOnTheLastPiece) {
    const PulseRun one = runPulse(0.4, 1, 8, 1e-10, false, true);
    const PulseRun split = runPulse(0.4, 2, 8, 1e-10, false, true);
    std::printf("carried tip: amplitude %.4e, difference %.3e, energy drift %.1e / %.1e\n",
                test::maxAbs(one.tip), test::maxDifference(one.tip, split.tip), one.energyDrift,
                split.energyDrift);
    EXPECT_LT(split.energyDrift, 1e-7);
}

namespace {

using test::bladeSection;

// A free-floating bus tumbling in 3-D with a 3-D beam split into 3 floating
// frames, released from a skew deformation.
struct SplitBus {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Free hub;
    std::unique_ptr<Beam> beam;

    explicit SplitBus(bool damped) {
        hub = MobilizedBody::Free(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(0.4, Vec3(0.01, -0.02, 0.005),
                                                     SimTK::Inertia(3e-3, 4e-3, 5e-3))),
            Transform());
        BeamOptions o;
        o.length = 0.5;
        o.numElements = 3;
        o.floatingFrames = 3;
        o.outOfPlaneBending = true;
        o.torsion = true;
        o.tipMass = 0.01;
        if (damped) {
            o.rayleighStiffness = 2e-4;
            o.linearDrag = 0.02;
        }
        beam = std::make_unique<Beam>(
            beams, hub, Transform(SimTK::Rotation(0.3, SimTK::XAxis), Vec3(0.05, 0, 0)),
            bladeSection(), o);
    }
    // Tumbling; with @p deformed, released from a skew deformation (which
    // excites every mode: stiffness-proportional damping then dissipates
    // the highest ones within microseconds, faster than a sampled power
    // integral resolves, so the damped budget starts undeformed).
    State initialState(bool deformed) {
        State s = system.realizeTopology();
        hub.setUToFitAngularVelocity(s, Vec3(3.0, -5.0, 8.0));
        hub.setUToFitLinearVelocity(s, Vec3(0.1, 0.2, -0.1));
        SimTK::Vector q(beam->getNumCoordinates());
        for (int i = 0; i < q.size(); ++i)
            q[i] = deformed ? 2e-3 * std::sin(1.7 * i + 0.3) : 0.0;
        beam->setQ(s, q);
        return s;
    }
};

} // namespace

namespace {

// Largest changes of the total energy, the angular and the linear momentum
// (norms of the changes of the vectors, or of H_z alone with zOnly) over
// @p steps outputs every @p dt, and the largest |f| of an output f.
struct Drift {
    double energy = 0, angular = 0, linear = 0, output = 0;
    double E0 = 0;
    SimTK::SpatialVec H0;
};
Drift trackConservation(const SimTK::MultibodySystem& system,
                        const SimTK::SimbodyMatterSubsystem& matter, const BeamSubsystem& beams,
                        SimTK::TimeStepper& ts, int steps, double dt, bool zOnly,
                        const std::function<double(const State&)>& output) {
    Drift d;
    d.E0 = test::totalEnergy(system, beams, ts.getState());
    d.H0 = test::totalMomentum(matter, beams, ts.getState());
    for (int k = 1; k <= steps; ++k) {
        ts.stepTo(dt * k);
        const State& e = ts.getState();
        d.energy = std::max(d.energy, std::abs(test::totalEnergy(system, beams, e) - d.E0));
        const SimTK::SpatialVec H = test::totalMomentum(matter, beams, e);
        d.angular = std::max(d.angular, zOnly ? std::abs(H[0][2] - d.H0[0][2])
                                              : (H[0] - d.H0[0]).norm());
        d.linear = std::max(d.linear, (H[1] - d.H0[1]).norm());
        d.output = std::max(d.output, std::abs(output(e)));
    }
    return d;
}

} // namespace

TEST(FloatingFrames, TumblingSplit3DBeamConservesEnergyAndAllSixMomenta) {
    SplitBus m(false);
    ASSERT_EQ(m.beam->getNumPieces(), 3);
    State s = m.initialState(true);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    const Drift d = trackConservation(m.system, m.matter, m.beams, ts, 50, 0.01, false,
                                      [&](const State& e) { return m.beam->getTipTwist(e); });
    std::printf("energy %.3e J (E0 %.3e), angular %.3e (|H0| %.3e), linear %.3e (|P0| %.3e), "
                "max tip twist %.2e rad\n",
                d.energy, d.E0, d.angular, d.H0[0].norm(), d.linear, d.H0[1].norm(), d.output);
    EXPECT_GT(d.output, 1e-4); // the 3-D families move
    EXPECT_LT(d.energy, 1e-7 * d.E0);
    EXPECT_LT(d.angular, 1e-7 * d.H0[0].norm());
    EXPECT_LT(d.linear, 1e-7 * d.H0[1].norm());
}

TEST(FloatingFrames, DampedSplit3DBeamClosesItsEnergyBudget) {
    SplitBus m(true);
    State s = m.initialState(false);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    const double E0 = test::totalEnergy(m.system, m.beams, ts.getState());
    double dissipated = 0, rise = 0, Eprev = E0;
    double Pprev = m.beams.calcDissipatedPower(ts.getState());
    const double dt = 2e-4;
    for (int k = 1; k <= 2500; ++k) {
        ts.stepTo(dt * k);
        const double P = m.beams.calcDissipatedPower(ts.getState());
        dissipated += 0.5 * dt * (P + Pprev); // trapezoid
        Pprev = P;
        const double E = test::totalEnergy(m.system, m.beams, ts.getState());
        rise = std::max(rise, E - Eprev);
        Eprev = E;
    }
    const double lost = E0 - Eprev;
    std::printf("lost %.6e J, dissipated %.6e J, relative budget error %.2e, max rise %.1e\n",
                lost, dissipated, std::abs(lost - dissipated) / lost, rise);
    EXPECT_GT(lost, 1e-3 * E0);
    EXPECT_LT(std::abs(lost - dissipated), 1e-4 * lost);
    EXPECT_LE(rise, 1e-9 * E0);
}

namespace {

// A T: a main beam on a hub free to move in its plane (Planar on Ground),
// with a second beam clamped at mid-span, perpendicular to it.
struct TModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Planar hub;
    std::unique_ptr<Beam> main, branch;

    TModel() {
        hub = MobilizedBody::Planar(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1.0, Vec3(0), SimTK::Inertia(0.1))),
            Transform());
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 8;
        o.tipMass = 0.1;
        main = std::make_unique<Beam>(beams, hub, Transform(Vec3(0.1, 0, 0)),
                                      test::example2Section(), o);
        BeamOptions ob;
        ob.length = 0.6;
        ob.numElements = 4;
        branch = std::make_unique<Beam>(beams, *main, 0.9,
                                        SimTK::Rotation(M_PI / 2, SimTK::ZAxis),
                                        test::example2Section(), ob);
    }
};

} // namespace

TEST(ChildBeams, BranchedStructureConservesEnergyAndMomentum) {
    TModel m;
    EXPECT_EQ(m.branch->getParentIndex(), m.main->getIndex());
    State s = m.system.realizeTopology();
    m.hub.setUToFitAngularVelocity(s, Vec3(0, 0, 2.0));
    m.hub.setUToFitLinearVelocity(s, Vec3(0.3, -0.2, 0));
    m.main->setQ(s, toSimTK(m.main->getModel().staticTipLoadShape(0.05)));
    m.branch->setQ(s, toSimTK(m.branch->getModel().staticTipLoadShape(-0.02)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    const Drift d = trackConservation(m.system, m.matter, m.beams, ts, 100, 0.01, true,
                                      [&](const State& e) { return m.branch->getTipDeflection(e); });
    std::printf("T: energy %.3e of %.3e J, H_z %.3e of %.3e, P %.3e of %.3e, branch tip %.3e m\n",
                d.energy, d.E0, d.angular, d.H0[0][2], d.linear, d.H0[1].norm(), d.output);
    EXPECT_GT(d.output, 0.01);
    EXPECT_LT(d.energy, 1e-7 * d.E0);
    EXPECT_LT(d.angular, 1e-7 * std::abs(d.H0[0][2]));
    EXPECT_LT(d.linear, 1e-7 * d.H0[1].norm());
    // The branch's root is the main beam's section at mid-span, exactly.
    const State& e = ts.getState();
    m.system.realize(e, SimTK::Stage::Position);
    const Transform X_GS = m.main->findSectionTransformInGround(e, 0.9);
    const Transform X_GF = m.branch->findSectionTransformInGround(e, 0.0);
    EXPECT_LT((X_GF.p() - X_GS.p()).norm(), 1e-14);
    EXPECT_LT((X_GF.R() * SimTK::UnitVec3(SimTK::XAxis) -
               X_GS.R() * SimTK::UnitVec3(SimTK::YAxis))
                  .norm(),
              1e-14);
}

TEST(ChildBeams, ChildContinuingItsParentIsTheSplitBeam) {
    // A child clamped by hand at its parent's tip with R_SF = identity
    // equals floatingFrames = 2 step for step.
    auto run = [](bool byHand) {
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 8;
        o.floatingFrames = byHand ? 1 : 2;
        o.deflectionScale = 0.018; // the split beam's default (1 % of the whole L)
        if (byHand) {
            o.length = 0.9;
            o.numElements = 4;
        }
        test::PinnedHubModel m(1.0, 0.05, test::example2Section(), o);
        std::unique_ptr<Beam> child;
        if (byHand)
            child = std::make_unique<Beam>(m.beams, *m.beam, 0.9, SimTK::Rotation(),
                                           test::example2Section(), o);
        State s = m.system.realizeTopology();
        m.hub.setRate(s, 3.0);
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(1e-8);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        ts.stepTo(0.3);
        m.system.realize(ts.getState(), SimTK::Stage::Position);
        const Beam& tipPiece = byHand ? *child : m.beam->getPiece(1);
        return tipPiece.findSectionTransformInGround(ts.getState(), 0.9).p();
    };
    const Vec3 a = run(true), b = run(false);
    EXPECT_LT((a - b).norm(), 1e-15) << a << " vs " << b;
}

TEST(FloatingFramesBadInput, EachRuleHasItsMessage) {
    auto expectThrow = [](const std::function<void()>& f, const std::string& what) {
        try {
            f();
            ADD_FAILURE() << "no exception, expected: " << what;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    BeamOptions o;
    o.length = 1.0;
    o.numElements = 4;
    test::PinnedHubModel m(1.0, 0.0, test::example2Section(), o);
    BeamOptions bad = o;
    bad.floatingFrames = 0;
    expectThrow([&] { Beam(m.beams, m.hub, Transform(), test::example2Section(), bad); },
                "BeamOptions.floatingFrames (k) must lie in [1, 4]");
    bad.floatingFrames = 5; // more pieces than elements
    expectThrow([&] { Beam(m.beams, m.hub, Transform(), test::example2Section(), bad); },
                "BeamOptions.floatingFrames (k) must lie in [1, 4]");
    expectThrow([&] { BeamModel(test::example2Section(), [&] { auto x = o; x.floatingFrames = 2; return x; }()); },
                "floatingFrames (k) of a BeamModel must be 1");
    // A child's station outside the parent, and a NaN station.
    expectThrow([&] { Beam(m.beams, *m.beam, 1.5, SimTK::Rotation(), test::example2Section(), o); },
                "station on the parent beam must lie in [0, L]");
    expectThrow([&] { Beam(m.beams, *m.beam, -0.1, SimTK::Rotation(), test::example2Section(), o); },
                "station on the parent beam must lie in [0, L]");
    expectThrow([&] { Beam(m.beams, *m.beam, std::nan(""), SimTK::Rotation(), test::example2Section(), o); },
                "station on the parent beam must lie in [0, L]");
    // A parent beam of another subsystem.
    test::PinnedHubModel other(1.0, 0.0, test::example2Section(), o);
    expectThrow([&] { Beam(m.beams, *other.beam, 0.5, SimTK::Rotation(), test::example2Section(), o); },
                "the parent beam belongs to another BeamSubsystem");
    // A split child (split it by clamping pieces instead).
    BeamOptions split = o;
    split.floatingFrames = 2;
    expectThrow([&] { Beam(m.beams, *m.beam, 0.5, SimTK::Rotation(), test::example2Section(), split); },
                "floatingFrames (k) of a beam clamped to another beam must be 1");
    // Arc lengths of a split beam address the whole beam.
    Beam whole(m.beams, m.hub, Transform(), test::example2Section(), split);
    State s = m.system.realizeTopology();
    m.system.realize(s, SimTK::Stage::Position);
    expectThrow([&] { whole.getDisplacement(s, 1.2); }, "x must lie in [0, L] = [0, 1.0");
    EXPECT_NO_THROW(whole.getDisplacement(s, 0.8));
    MobilizedBody::Free rider(m.matter.Ground(), Transform(),
                              SimTK::Body::Rigid(SimTK::MassProperties(0.1, Vec3(0), SimTK::Inertia(1e-3))),
                              Transform());
    expectThrow([&] { whole.carry(rider, 1.1); },
                "station must lie in [0, L] with L = 1 m (the whole beam), got 1.1 m");
    // A massless port must have no inertia.
    AttachedBody port;
    port.station = 0.5;
    port.massless = true;
    port.mass = 0.1;
    expectThrow([&] { BeamModel(test::example2Section(), o, {port}); },
                "AttachedBody[0].mass must be zero");
    // Cycles cannot be built: a beam is clamped only to a beam that exists
    // already, so every parent index is lower than its child's.
    EXPECT_LT(whole.getPiece(0).getIndex(), whole.getPiece(1).getIndex());
    EXPECT_EQ(whole.getPiece(1).getParentIndex(), whole.getPiece(0).getIndex());
}
// A link in two floating frames with a heavy body carried at its tip (the
// validation arm's elbow), swung hard by a torque pulse: the child piece's
// massless root frame meets the parent's port compliance through the
// child's second-order articulated inertia, which the truncation leaves
// slightly indefinite at about 9 % local deflection. Without the junction
// inertia (Coupling.cpp) the run stopped at t = 0.0767 s ("Unable to advance
// time"); with it the run goes on and the coast after the pulse conserves
// energy.
TEST(FloatingFrames, SplitLinkWithAHeavyTipBodyRunsThroughALargeSwing) {
    const int K = 2;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    auto rigid = [](double m, double i) {
        return SimTK::Body::Rigid(SimTK::MassProperties(m, Vec3(0), SimTK::Inertia(i, i, i)));
    };
    MobilizedBody::Pin shoulder(matter.Ground(), Transform(), rigid(1.0, 0.01), Transform());
    SimTK::Force::Custom(forces, new test::HubTorque(shoulder, [](double t) {
                             return t < 0.5 ? 20 * std::sin(2 * M_PI * t / 0.5) : 0.0;
                         }));
    BeamSection section;
    section.massPerLength = 0.675;
    section.bendingStiffness = 36.5;
    BeamOptions o;
    o.length = 0.6;
    o.numElements = 8;
    o.floatingFrames = K;
    const Transform X_HF1(Vec3(0.05, 0, 0));
    Beam link1(beams, shoulder, X_HF1, section, o);
    MobilizedBody::Free elbow(shoulder, X_HF1, rigid(0.5, 5e-4), Transform());
    link1.carry(elbow, 0.6);
    State s = system.realizeTopology();
    system.realize(s, SimTK::Stage::Position);
    beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-7);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    double E0 = 0, dE = 0, tipMax = 0;
    for (int k = 1; k <= 160; ++k) {
        ts.stepTo(0.005 * k);
        const State& e = ts.getState();
        tipMax = std::max(tipMax, std::abs(link1.getTipDeflection(e)));
        const double E = test::totalEnergy(system, beams, e);
        if (k == 100) E0 = E;
        if (k > 100) dE = std::max(dE, std::abs(E - E0));
    }
    std::printf("K = %d: steps %d, max tip %.4f m (%.1f %% of L), energy after the pulse "
                "%.6f J, drift %.3e J\n",
                K, integ.getNumStepsTaken(), tipMax, 100 * tipMax / 0.6, E0, dE);
    EXPECT_NEAR(ts.getState().getTime(), 0.8, 1e-12);
    EXPECT_GT(tipMax, 0.05);
    EXPECT_LT(dE, 1e-8 * E0);
}

TEST(FloatingFrames, ModalPiecesCarryTheInertiaBeyondThemInTheirBasis) {
    // Each piece's modes are those of the piece loaded, at its tip, by the
    // rest of the beam as a rigid body: 2 modes per piece then follow the FE
    // pieces closely; the piece's own clamped-free modes would not.
    const PulseRun fe = runPulse(0.4, 4, 8, 1e-9, false, true);
    const PulseRun modal = runPulse(0.4, 4, 8, 1e-9, true, true);
    const double amplitude = test::maxAbs(fe.tip);
    const double diff = test::maxDifference(fe.tip, modal.tip);
    std::printf("4 pieces, 2 modes each vs FE pieces: %.3e m of %.3e m (%.3f %%), energy drift "
                "%.1e\n",
                diff, amplitude, 100 * diff / amplitude, modal.energyDrift);
    EXPECT_LT(diff, 0.01 * amplitude);
    EXPECT_LT(modal.energyDrift, 1e-7);
}
