// 3-D beams in Simbody models:
//  - a free-floating bus tumbling in 3-D with two 3-D beams (out-of-plane
//    bending, torsion, rotary inertia, tip inertia) in different
//    orientations conserves energy and all six momenta, and gains momentum
//    (total mass) g t under gravity;
//  - a carried Simbody body on a 3-D beam moves exactly like the built-in
//    tip body with the same mass and full inertia (an independent code path:
//    Simbody constraints and ports instead of the folded inertia);
//  - with per-family Rayleigh damping and drag the energy never rises and the
//    reported dissipated power integrates to the loss;
//  - a 3-D beam spun in its plane reproduces the planar beam step by step
//    (fixed steps) and its out-of-plane DOFs stay exactly zero;
//  - a beam under gravity normal to its plane sits still at its static sag
//    q L^4 / 8 EI_y.
#include "TestSupport.h"
#include "reference/ClosedForms.h"

#include <gtest/gtest.h>

using namespace flexbeam;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

using test::bladeSection;

BeamOptions bladeOptions(double length, bool rayleigh) {
    BeamOptions o;
    o.length = length;
    o.numElements = 3;
    o.outOfPlaneBending = true;
    o.torsion = true;
    o.bendingRotaryInertia = rayleigh;
    return o;
}

// The static shape under a tip force in both planes and a tip torque.
Eigen::VectorXd skewShape(const BeamModel& m, double scale) {
    Eigen::VectorXd load = Eigen::VectorXd::Zero(m.numDofs());
    const int tip = m.numElements();
    load[m.dofIndex(tip, BeamMesh::Dof::Transverse)] = 1.0;
    load[m.dofIndex(tip, BeamMesh::Dof::OutOfPlane)] = -0.7;
    load[m.dofIndex(tip, BeamMesh::Dof::Twist)] = 0.05;
    const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(load);
    return q * (scale / q.cwiseAbs().maxCoeff());
}

struct Bus {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Free hub;
    std::unique_ptr<Beam> a, b;

    explicit Bus(const Vec3& gravity, bool damped = false) {
        hub = MobilizedBody::Free(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(0.4, Vec3(0.01, -0.02, 0.005),
                                                     SimTK::Inertia(3e-3, 4e-3, 5e-3))),
            Transform());
        if (gravity.norm() > 0) {
            SimTK::Force::Gravity(forces, matter, gravity);
            beams.setGravity(gravity);
        }
        BeamOptions oa = bladeOptions(0.5, true);
        oa.axialDofs = true;
        if (damped) { // each DOF family its own Rayleigh damping, and both drags
            oa.rayleighMass = 0.5;
            oa.outOfPlaneDamping = {2.0, 0.0};
            oa.torsionDamping = {0.0, 5e-4};
            oa.axialDamping = {0.0, 1e-5};
            oa.linearDrag = 0.05;
            oa.quadraticDrag = 0.1;
        }
        BeamSection sa = bladeSection();
        sa.axialStiffness = 2e3;
        a = std::make_unique<Beam>(beams, hub, Transform(Vec3(0.05, 0, 0)), sa, oa);
        BeamOptions ob = bladeOptions(0.4, false);
        ob.tipMass = 0.01;
        ob.tipInertia = {2e-6, 1e-6, 1.5e-6, 2e-7, -1e-7, 3e-7};
        const SimTK::Rotation R(SimTK::BodyRotationSequence, M_PI / 2, SimTK::YAxis, M_PI / 3,
                                SimTK::XAxis);
        b = std::make_unique<Beam>(beams, hub, Transform(R, Vec3(0, -0.05, 0.03)),
                                   bladeSection(), ob);
    }
    State initialState() {
        State s = system.realizeTopology();
        system.realize(s, SimTK::Stage::Position);
        hub.setUToFitAngularVelocity(s, Vec3(3, -2, 5));
        hub.setUToFitLinearVelocity(s, Vec3(0.3, 0.1, -0.2));
        a->setQ(s, toSimTK(skewShape(a->getModel(), 0.01)));
        b->setQ(s, toSimTK(skewShape(b->getModel(), -0.008)));
        return s;
    }
};

} // namespace

TEST(Beam3dSimbody, TumblingBusWithTwo3dBeamsConservesEnergyAndAllSixMomenta) {
    Bus m(Vec3(0));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-8;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = test::totalEnergy(m.system, m.beams, ts.getState());
    const SimTK::SpatialVec P0 = test::totalMomentum(m.matter, m.beams, ts.getState());
    double maxE = 0, maxH = 0, maxL = 0, maxW3 = 0, maxTwist = 0;
    for (int k = 1; k <= 10; ++k) {
        ts.stepTo(0.025 * k);
        const State& st = ts.getState();
        const SimTK::SpatialVec P = test::totalMomentum(m.matter, m.beams, st);
        maxE = std::max(maxE, std::abs(test::totalEnergy(m.system, m.beams, st) - E0));
        maxH = std::max(maxH, (P[0] - P0[0]).norm());
        maxL = std::max(maxL, (P[1] - P0[1]).norm());
        maxW3 = std::max(maxW3, std::abs(m.a->getTipOutOfPlaneDeflection(st)));
        maxTwist = std::max(maxTwist, std::abs(m.b->getTipTwist(st)));
    }
    std::printf("3-D tumbling: |dE|/E0 = %.2e, |dH|/|H0| = %.2e, |dP|/|P0| = %.2e; "
                "max out-of-plane tip %.1e m, max tip twist %.1e rad\n",
                maxE / E0, maxH / P0[0].norm(), maxL / P0[1].norm(), maxW3, maxTwist);
    EXPECT_GT(maxW3, 1e-3); // the new DOFs do move
    EXPECT_GT(maxTwist, 1e-4);
    EXPECT_LT(maxE, 10 * accuracy * E0);
    EXPECT_LT(maxH, 10 * accuracy * P0[0].norm());
    EXPECT_LT(maxL, 10 * accuracy * P0[1].norm());
}

TEST(Beam3dSimbody, TumblingBusInGravityGainsTotalMassTimesGravity) {
    const Vec3 g(0.5, -9.81, 1.2);
    Bus m(g);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = test::totalEnergy(m.system, m.beams, ts.getState());
    const SimTK::SpatialVec P0 = test::totalMomentum(m.matter, m.beams, ts.getState());
    const double mass = 0.4 + m.a->getModel().totalMass() + m.b->getModel().totalMass();
    const double t = 0.3;
    ts.stepTo(t);
    const SimTK::SpatialVec P = test::totalMomentum(m.matter, m.beams, ts.getState());
    const Vec3 expected = P0[1] + mass * g * t;
    EXPECT_LT((P[1] - expected).norm(), 1e-6 * expected.norm());
    EXPECT_LT(std::abs(test::totalEnergy(m.system, m.beams, ts.getState()) - E0), 1e-7 * E0);
}

TEST(Beam3dSimbody, DampedTumblingBusLosesExactlyTheDissipatedEnergy) {
    // Per-family Rayleigh damping, linear and quadratic drag on a 3-D beam:
    // the energy never rises and the reported power integrates to the loss.
    Bus m(Vec3(0), true);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-9;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = test::totalEnergy(m.system, m.beams, ts.getState());
    // Samples fine enough for the torsion modes' dissipation (up to ~2e3 rad/s).
    const double dt = 1e-4, tEnd = 0.1;
    const int steps = int(tEnd / dt + 0.5);
    std::vector<double> P(steps + 1);
    m.system.realize(ts.getState(), SimTK::Stage::Velocity);
    P[0] = m.beams.calcDissipatedPower(ts.getState());
    double E = E0, maxRise = 0;
    for (int k = 1; k <= steps; ++k) {
        ts.stepTo(k * dt);
        const double Ek = test::totalEnergy(m.system, m.beams, ts.getState());
        maxRise = std::max(maxRise, Ek - E);
        E = Ek;
        P[k] = m.beams.calcDissipatedPower(ts.getState());
        ASSERT_GE(P[k], 0.0);
    }
    double dissipated = 0; // Simpson's rule
    for (int k = 0; k + 2 <= steps; k += 2)
        dissipated += dt / 3 * (P[k] + 4 * P[k + 1] + P[k + 2]);
    const double lost = E0 - E;
    std::printf("3-D damped: energy lost %.6e J (%.2f%%), integral of power %.6e J, rel. diff "
                "%.2e, max rise %.1e J\n",
                lost, 100 * lost / E0, dissipated, std::abs(dissipated - lost) / lost, maxRise);
    EXPECT_GT(lost, 1e-4 * E0);
    EXPECT_LE(maxRise, 10 * accuracy * E0);
    EXPECT_NEAR(dissipated, lost, 1e-4 * lost + 10 * accuracy * E0);
}

namespace {

// A free hub tumbling in 3-D with one 3-D beam whose tip is either the
// built-in tip body (tipMass, tipInertia) or a carried Simbody body with the
// same mass and inertia.
struct TipCarrier {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Free hub;
    std::unique_ptr<Beam> beam;

    TipCarrier(bool carried, int modes) {
        hub = MobilizedBody::Free(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(0.4, Vec3(0.01, -0.02, 0.005),
                                                     SimTK::Inertia(3e-3, 4e-3, 5e-3))),
            Transform());
        BeamOptions o = bladeOptions(0.5, true);
        if (modes > 0) {
            o.modal.enabled = true;
            o.modal.numModes = modes;
        }
        const double mt = 0.03;
        const SimTK::Inertia J(2e-5, 3e-5, 2.5e-5, 4e-6, -3e-6, 2e-6);
        if (!carried) {
            o.tipMass = mt;
            o.tipInertia = {J.getMoments()[0], J.getMoments()[1], J.getMoments()[2],
                            J.getProducts()[0], J.getProducts()[1], J.getProducts()[2]};
        }
        const SimTK::Rotation R_HF(SimTK::BodyRotationSequence, 0.4, SimTK::YAxis, -0.7,
                                   SimTK::XAxis);
        beam = std::make_unique<Beam>(beams, hub, Transform(R_HF, Vec3(0.05, 0.01, -0.02)),
                                      bladeSection(), o);
        if (!carried)
            return;
        MobilizedBody::Free tip(hub, Transform(),
                                SimTK::Body::Rigid(SimTK::MassProperties(mt, Vec3(0), J)),
                                Transform());
        beam->carry(tip, o.length);
    }
};

struct TipHistory {
    std::vector<Vec3> omega;
    std::vector<Vec3> tip;
    double maxGap = 0;
};

TipHistory runTip(bool carried, int modes, double accuracy) {
    TipCarrier m(carried, modes);
    State s = m.system.realizeTopology();
    m.system.realize(s, SimTK::Stage::Position);
    m.hub.setUToFitAngularVelocity(s, Vec3(3, -2, 5));
    m.hub.setUToFitLinearVelocity(s, Vec3(0.3, 0.1, -0.2));
    const BeamModel& model = m.beam->getModel();
    m.beam->setQ(s, toSimTK(model.fromFE(skewShape(model, 0.005))));
    m.beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    TipHistory h;
    for (int k = 1; k <= 10; ++k) {
        ts.stepTo(0.02 * k);
        h.omega.push_back(m.hub.getBodyAngularVelocity(ts.getState()));
        h.tip.push_back(Vec3(m.beam->getTipDeflection(ts.getState()),
                             m.beam->getTipOutOfPlaneDeflection(ts.getState()),
                             m.beam->getTipTwist(ts.getState())));
        if (carried)
            h.maxGap = std::max(
                h.maxGap, m.beam->calcAttachmentError(ts.getState(), 0).position.norm());
    }
    return h;
}

} // namespace

TEST(Beam3dSimbody, CarriedBodyOn3dBeamMovesLikeTheBuiltInTipBody) {
    for (int modes : {0, 4}) {
        const double accuracy = 1e-9;
        const TipHistory ref = runTip(false, modes, accuracy);
        const TipHistory h = runTip(true, modes, accuracy);
        double dOmega = 0, dTip = 0, tipScale = 0;
        for (std::size_t k = 0; k < ref.tip.size(); ++k) {
            dOmega = std::max(dOmega, (h.omega[k] - ref.omega[k]).norm());
            dTip = std::max(dTip, (h.tip[k] - ref.tip[k]).norm());
            tipScale = std::max(tipScale, ref.tip[k].norm());
        }
        std::printf("3-D tip body (modes %d): max |d omega| %.2e rad/s, max tip diff %.2e "
                    "(of %.1e), attachment gap %.1e m\n",
                    modes, dOmega, dTip, tipScale, h.maxGap);
        EXPECT_LT(dOmega, 100 * accuracy * ref.omega[0].norm());
        EXPECT_LT(dTip, 100 * accuracy * tipScale);
        EXPECT_LT(h.maxGap, 1e-8);
    }
}

TEST(Beam3dSimbody, PlanarCarryOfA3dBeamIsRejected) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    BeamSubsystem beams(system);
    MobilizedBody::Pin hub(matter.Ground(), Transform(),
                           SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))),
                           Transform());
    Beam beam(beams, hub, Transform(), bladeSection(), bladeOptions(0.5, false));
    MobilizedBody::Planar tip(hub, Transform(Vec3(0.5, 0, 0)),
                              SimTK::Body::Rigid(SimTK::MassProperties(0.1, Vec3(0),
                                                                       SimTK::Inertia(1e-4))),
                              Transform());
    try {
        beam.carry(tip, 0.5);
        ADD_FAILURE() << "a Planar mobilizer was accepted on a 3-D beam";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("carry the body on MobilizedBody::Free"),
                  std::string::npos)
            << e.what();
    }
}

namespace {

struct SpunBeam {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;

    explicit SpunBeam(bool threeD) {
        hub = MobilizedBody::Pin(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1.0, Vec3(0), SimTK::Inertia(1e-3))),
            Transform());
        SimTK::Force::Custom(forces, new test::HubTorque(hub, [](double t) {
                                 return t < 0.3 ? 0.2 * std::sin(10 * t) : 0.0;
                             }));
        BeamOptions o;
        o.length = 0.5;
        o.numElements = 4;
        o.tipMass = 0.01;
        o.tipRotaryInertia = 1e-6;
        o.rayleighStiffness = 1e-4;
        o.outOfPlaneBending = o.torsion = threeD;
        beam = std::make_unique<Beam>(beams, hub, Transform(Vec3(0.05, 0, 0)), bladeSection(), o);
    }
};

} // namespace

TEST(Beam3dSimbody, InPlaneSpinOfA3dBeamReproducesThePlanarBeamStepByStep) {
    SpunBeam planar(false), full(true);
    State sp = planar.system.realizeTopology(), sf = full.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator ip(planar.system), ifull(full.system);
    for (auto* integ : {&ip, &ifull})
        integ->setFixedStepSize(1e-4);
    SimTK::TimeStepper tp(planar.system, ip), tf(full.system, ifull);
    tp.initialize(sp);
    tf.initialize(sf);
    double maxDiff = 0, maxTip = 0, maxOut = 0;
    for (int k = 1; k <= 20; ++k) {
        tp.stepTo(0.025 * k);
        tf.stepTo(0.025 * k);
        const double a = planar.beam->getTipDeflection(tp.getState());
        const double b = full.beam->getTipDeflection(tf.getState());
        maxDiff = std::max(maxDiff, std::abs(a - b));
        maxTip = std::max(maxTip, std::abs(a));
        maxOut = std::max({maxOut, std::abs(full.beam->getTipOutOfPlaneDeflection(tf.getState())),
                           std::abs(full.beam->getTipTwist(tf.getState()))});
    }
    std::printf("in-plane spin: planar vs 3-D tip %.2e m (of %.1e m), out of plane %.1e\n",
                maxDiff, maxTip, maxOut);
    EXPECT_GT(maxTip, 1e-4);
    EXPECT_LT(maxDiff, 1e-12 * std::max(1.0, maxTip / 1e-3));
    EXPECT_EQ(maxOut, 0.0);
}

TEST(Beam3dSimbody, BeamUnderGravityNormalToItsPlaneSitsAtItsStaticSag) {
    // Weld the hub to Ground; gravity along -z_F loads the beam out of its
    // plane. The FE static solution (exact at the nodes for a uniform load:
    // w3(L) = -q L^4 / 8 EI_y) is an equilibrium of the coupled model.
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    const Vec3 g(0, 0, -9.81);
    SimTK::Force::Gravity(forces, matter, g);
    beams.setGravity(g);
    MobilizedBody::Weld hub(matter.Ground(), Transform(),
                            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))),
                            Transform());
    BeamOptions o = bladeOptions(0.5, false);
    o.numElements = 4;
    const BeamSection s = bladeSection();
    Beam beam(beams, hub, Transform(), s, o);
    State st = system.realizeTopology();
    const BeamModel& m = beam.getModel();
    const Eigen::VectorXd q =
        BandCholesky(m.stiffness()).solve(Eigen::VectorXd(m.inertia().u03 * g[2]));
    beam.setQ(st, toSimTK(q));
    const double sag = -reference::uniformLoadDeflection(s.massPerLength * 9.81, 0.5,
                                                         s.outOfPlaneBendingStiffness);
    EXPECT_NEAR(beam.getTipOutOfPlaneDeflection(st), sag, 1e-12 * std::abs(sag));
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(st);
    ts.stepTo(0.5);
    EXPECT_NEAR(beam.getTipOutOfPlaneDeflection(ts.getState()), sag, 1e-9 * std::abs(sag));
    EXPECT_EQ(beam.getTipDeflection(ts.getState()), 0.0);
}
