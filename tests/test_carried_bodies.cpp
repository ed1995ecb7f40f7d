// Simbody bodies carried by beams (Beam::carry()):
//  - identity with an independent code path: a carried rigid body with its
//    mass centre on the section and inertia diag(Jx, Jx, Jz) moves exactly like
//    the beam's built-in tipMass / tipRotaryInertia (appendix A, checked against
//    the paper's dense equations in test_paper_equations), on a pinned
//    spinning hub and on a 3-D tumbling free hub, CCM and TLM, with and
//    without axial DOFs, FE and modal, Free and Planar mobilizers;
//  - a free-floating two-link flexible chain with elbow and payload conserves
//    energy and all six momenta; with damping the energy never rises and the
//    dissipated power integrates to the loss;
//  - the attachment error stays at the integrator's accuracy over 1000
//    periods;
//  - a flexible slider-crank (a closed loop through a carried body) conserves
//    energy with its constraint errors at the integrator's accuracy;
//  - every bad input is rejected with a message that names the rule.
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;
using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

enum class Carrier { TipMass, Free, Planar };

struct IdentityCase {
    DeformationModel model;
    bool axial;
    int modes;
    const char* name;
    bool tapered = false; // a section table: a linear taper with a step inside an element
};

// Example 4.1's beam with a heavy tip body (mass ratio ~ 0.7), spun at
// 15 rad/s and released from a 5 mm tip deflection.
constexpr double kTipMass = 0.03, kJx = 2e-5, kJz = 3e-5;

BeamOptions tipOptions(const IdentityCase& c) {
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 3;
    o.model = c.model;
    o.axialDofs = c.axial;
    if (c.modes > 0) {
        o.modal.enabled = true;
        o.modal.numModes = c.modes;
    }
    return o;
}

BeamSection softAxial() {
    BeamSection s = test::example1Section();
    s.axialStiffness = 2e3; // keeps the axial modes cheap to integrate
    return s;
}

SectionProfile sectionOf(const IdentityCase& c) {
    if (!c.tapered)
        return softAxial();
    auto part = [](double f) {
        BeamSection s = softAxial();
        s.massPerLength *= f;
        s.bendingStiffness *= f * f;
        s.axialStiffness *= f;
        return s;
    };
    return SectionProfile::table({0.0, 0.25, 0.25, 0.5},
                                 {part(1.4), part(1.1), part(0.8), part(0.5)});
}

// A hub on a pin about z carrying one beam; the tip is either the built-in
// tip mass or a carried Simbody body.
struct PinnedCarrier {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Pin hub;
    MobilizedBody tipBody;
    std::unique_ptr<Beam> beam;

    PinnedCarrier(const IdentityCase& c, Carrier carrier) {
        hub = MobilizedBody::Pin(matter.Ground(), Transform(),
                                 SimTK::Body::Rigid(SimTK::MassProperties(
                                     1.0, Vec3(0), SimTK::Inertia(1e-3, 1e-3, 8e-4))),
                                 Transform());
        BeamOptions o = tipOptions(c);
        if (carrier == Carrier::TipMass) {
            o.tipMass = kTipMass;
            o.tipRotaryInertia = kJz;
        }
        beam = std::make_unique<Beam>(beams, hub, Transform(Vec3(0.05, 0, 0)), sectionOf(c),
                                      o);
        if (carrier == Carrier::TipMass)
            return;
        const SimTK::Body::Rigid body(
            SimTK::MassProperties(kTipMass, Vec3(0), SimTK::Inertia(kJx, kJx, kJz)));
        if (carrier == Carrier::Free)
            tipBody = MobilizedBody::Free(hub, Transform(), body, Transform());
        else
            tipBody = MobilizedBody::Planar(hub, Transform(Vec3(0.05, 0, 0)), body,
                                            Transform());
        beam->carry(tipBody, o.length);
    }
};

struct History {
    std::vector<double> tip, rate;
    double maxAttachment = 0;
};

History runPinned(const IdentityCase& c, Carrier carrier, double accuracy) {
    PinnedCarrier m(c, carrier);
    State s = m.system.realizeTopology();
    m.hub.setRate(s, 15.0);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.005)));
    m.beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    History h;
    for (int k = 1; k <= 20; ++k) { // 0.2 s: ~4 periods of the first mode
        ts.stepTo(0.01 * k);
        h.tip.push_back(m.beam->getTipDeflection(ts.getState()));
        h.rate.push_back(m.hub.getRate(ts.getState()));
        if (m.beam->getNumCarriedBodies() > 0) {
            const Beam::AttachmentError e = m.beam->calcAttachmentError(ts.getState(), 0);
            h.maxAttachment = std::max(h.maxAttachment, e.position.norm());
        }
    }
    return h;
}


class PinnedIdentity : public ::testing::TestWithParam<IdentityCase> {};

} // namespace

TEST_P(PinnedIdentity, CarriedBodyMovesLikeTheBuiltInTipMass) {
    const IdentityCase c = GetParam();
    const double accuracy = 1e-9;
    const History ref = runPinned(c, Carrier::TipMass, accuracy);
    for (Carrier carrier : {Carrier::Free, Carrier::Planar}) {
        const History h = runPinned(c, carrier, accuracy);
        const double dTip = test::maxDifference(h.tip, ref.tip), dRate = test::maxDifference(h.rate, ref.rate);
        std::printf("%s %s: max tip diff %.2e m (of %.1e), rate diff %.2e rad/s, max "
                    "attachment error %.2e m\n",
                    c.name, carrier == Carrier::Free ? "Free" : "Planar", dTip,
                    test::maxAbs(ref.tip), dRate, h.maxAttachment);
        // Two integrations of the same equations with different state vectors
        // (the carried body's q, u are states too): they agree to the
        // integrator's accuracy relative to the motion.
        EXPECT_LT(dTip, 100 * accuracy * test::maxAbs(ref.tip));
        EXPECT_LT(dRate, 100 * accuracy * 15.0);
        EXPECT_LT(h.maxAttachment, 100 * accuracy * 0.5);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PinnedIdentity,
    ::testing::Values(IdentityCase{DeformationModel::CCM, false, 0, "CCM"},
                      IdentityCase{DeformationModel::CCM, true, 0, "CCM_axial"},
                      IdentityCase{DeformationModel::TLM, false, 0, "TLM"},
                      IdentityCase{DeformationModel::TLM, true, 0, "TLM_axial"},
                      IdentityCase{DeformationModel::CCM, false, 2, "CCM_modal2"},
                      IdentityCase{DeformationModel::TLM, true, 3, "TLM_axial_modal3"},
                      IdentityCase{DeformationModel::CCM, true, 0, "CCM_axial_tapered", true},
                      IdentityCase{DeformationModel::TLM, false, 2, "TLM_modal2_tapered", true}),
    [](const ::testing::TestParamInfo<IdentityCase>& i) {
        return std::string(i.param.name);
    });

namespace {

// A free hub tumbling in 3-D with one beam; the tip is the built-in tip mass
// (and the body's constant rotational inertia diag(Jx, Jx, 0) added to the
// hub, which is what an axisymmetric tip body adds beyond tipRotaryInertia)
// or a carried body.
struct TumblingCarrier {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Free hub;
    std::unique_ptr<Beam> beam;

    TumblingCarrier(const IdentityCase& c, Carrier carrier) {
        const SimTK::Rotation R_HF(SimTK::BodyRotationSequence, 0.4, SimTK::YAxis, -0.7,
                                   SimTK::XAxis);
        SimTK::Mat33 I(0);
        I(0, 0) = 3e-3;
        I(1, 1) = 4e-3;
        I(2, 2) = 5e-3;
        if (carrier == Carrier::TipMass) {
            SimTK::Mat33 D(0);
            D(0, 0) = D(1, 1) = kJx;
            const SimTK::Mat33 extra = R_HF.asMat33() * D * (~R_HF).asMat33();
            I += extra;
        }
        const Vec3 com(0.01, -0.02, 0.005);
        // MassProperties take the inertia about the body origin.
        const SimTK::Inertia Io =
            SimTK::Inertia(SimTK::SymMat33(I)).shiftFromMassCenter(com, 0.4);
        hub = MobilizedBody::Free(matter.Ground(), Transform(),
                                  SimTK::Body::Rigid(SimTK::MassProperties(0.4, com, Io)),
                                  Transform());
        BeamOptions o = tipOptions(c);
        if (carrier == Carrier::TipMass) {
            o.tipMass = kTipMass;
            o.tipRotaryInertia = kJz;
        }
        beam = std::make_unique<Beam>(
            beams, hub, Transform(R_HF, Vec3(0.05, 0.01, -0.02)), softAxial(), o);
        if (carrier == Carrier::TipMass)
            return;
        MobilizedBody::Free tip(hub, Transform(Vec3(0.3, 0, 0)),
                                SimTK::Body::Rigid(SimTK::MassProperties(
                                    kTipMass, Vec3(0), SimTK::Inertia(kJx, kJx, kJz))),
                                Transform());
        beam->carry(tip, o.length);
    }
};

struct Tumble {
    std::vector<Vec3> omega;
    std::vector<double> tip;
};

Tumble runTumbling(const IdentityCase& c, Carrier carrier, double accuracy) {
    TumblingCarrier m(c, carrier);
    State s = m.system.realizeTopology();
    m.system.realize(s, SimTK::Stage::Position);
    m.hub.setUToFitAngularVelocity(s, Vec3(3, -2, 5));
    m.hub.setUToFitLinearVelocity(s, Vec3(0.3, 0.1, -0.2));
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.005)));
    m.beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    Tumble r;
    for (int k = 1; k <= 10; ++k) {
        ts.stepTo(0.02 * k);
        r.omega.push_back(m.hub.getBodyAngularVelocity(ts.getState()));
        r.tip.push_back(m.beam->getTipDeflection(ts.getState()));
    }
    return r;
}

class TumblingIdentity : public ::testing::TestWithParam<IdentityCase> {};

} // namespace

TEST_P(TumblingIdentity, CarriedBodyOnA3DTumblingHubMovesLikeTheBuiltInTipMass) {
    const IdentityCase c = GetParam();
    const double accuracy = 1e-9;
    const Tumble ref = runTumbling(c, Carrier::TipMass, accuracy);
    const Tumble h = runTumbling(c, Carrier::Free, accuracy);
    double dOmega = 0, dTip = 0;
    for (std::size_t k = 0; k < ref.tip.size(); ++k) {
        dOmega = std::max(dOmega, (h.omega[k] - ref.omega[k]).norm());
        dTip = std::max(dTip, std::abs(h.tip[k] - ref.tip[k]));
    }
    std::printf("%s tumbling: max |d omega| %.2e rad/s, max tip diff %.2e m (of %.1e)\n",
                c.name, dOmega, dTip, test::maxAbs(ref.tip));
    EXPECT_LT(dOmega, 100 * accuracy * ref.omega[0].norm());
    EXPECT_LT(dTip, 100 * accuracy * test::maxAbs(ref.tip));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TumblingIdentity,
    ::testing::Values(IdentityCase{DeformationModel::CCM, false, 0, "CCM"},
                      IdentityCase{DeformationModel::CCM, true, 0, "CCM_axial"},
                      IdentityCase{DeformationModel::TLM, false, 0, "TLM"},
                      IdentityCase{DeformationModel::CCM, false, 2, "CCM_modal2"},
                      IdentityCase{DeformationModel::TLM, true, 3, "TLM_axial_modal3"}),
    [](const ::testing::TestParamInfo<IdentityCase>& i) {
        return std::string(i.param.name);
    });

namespace {

// A free-floating base, flexible link 1 on it, an elbow body carried at link
// 1's tip, a pin joint on the elbow, flexible link 2 on the pin's body and a
// payload carried at link 2's tip, tumbling in 3-D.
struct FlexibleChain {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Free base;
    MobilizedBody::Free elbow;
    MobilizedBody::Pin forearm;
    MobilizedBody::Free payload;
    std::unique_ptr<Beam> link1, link2;

    explicit FlexibleChain(bool damped, int modes = 0) {
        base = MobilizedBody::Free(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(2.0, Vec3(0.02, 0, 0.01),
                                                     SimTK::Inertia(0.02, 0.03, 0.04))),
            Transform());
        BeamSection s;
        s.massPerLength = 0.5;    // kg/m
        s.bendingStiffness = 3.0; // N m^2: first clamped mode of link 1 ~ 13 rad/s
        BeamOptions o;
        o.length = 0.8;
        o.numElements = 3;
        if (damped) {
            o.rayleighMass = 0.5;
            o.linearDrag = 0.05;
        }
        if (modes > 0) {
            o.modal.enabled = true;
            o.modal.numModes = modes;
        }
        link1 = std::make_unique<Beam>(beams, base, Transform(Vec3(0.1, 0, 0)), s, o);
        // Elbow housing: mass centre off the section, a full inertia.
        elbow =
            MobilizedBody::Free(base, Transform(Vec3(0.9, 0, 0)),
                                SimTK::Body::Rigid(SimTK::MassProperties(
                                    0.2, Vec3(0.02, 0.01, -0.01),
                                    SimTK::Inertia(4e-4, 5e-4, 6e-4, 1e-5, -2e-5, 3e-5))),
                                Transform());
        link1->carry(elbow, o.length);
        forearm = MobilizedBody::Pin(elbow, Transform(Vec3(0.03, 0, 0)),
                                     SimTK::Body::Rigid(SimTK::MassProperties(
                                         0.1, Vec3(0.02, 0, 0), SimTK::Inertia(1e-4))),
                                     Transform());
        o.length = 0.6;
        link2 = std::make_unique<Beam>(beams, forearm, Transform(Vec3(0.04, 0, 0)), s, o);
        payload = MobilizedBody::Free(
            forearm, Transform(Vec3(0.64, 0, 0)),
            SimTK::Body::Rigid(SimTK::MassProperties(0.15, Vec3(0.01, 0, 0.005),
                                                     SimTK::Inertia(2e-4, 3e-4, 2.5e-4))),
            Transform());
        link2->carry(payload, o.length,
                     Transform(SimTK::Rotation(0.3, SimTK::XAxis), Vec3(0.01, 0, 0)));
    }
    State initialState() {
        State s = system.realizeTopology();
        system.realize(s, SimTK::Stage::Position);
        base.setUToFitAngularVelocity(s, Vec3(1.5, -1.0, 3.0));
        base.setUToFitLinearVelocity(s, Vec3(0.2, 0.1, -0.1));
        forearm.setAngle(s, 0.4);
        forearm.setRate(s, 2.0);
        link1->setQ(s, toSimTK(link1->getModel().staticTipLoadShape(0.02)));
        link2->setQ(s, toSimTK(link2->getModel().staticTipLoadShape(-0.015)));
        beams.assembleCarriedBodies(s);
        return s;
    }
    double energy(const State& s) const { return test::totalEnergy(system, beams, s); }
    SimTK::SpatialVec momentum(const State& s) const {
        return test::totalMomentum(matter, beams, s);
    }
    double attachmentError(const State& s) const {
        double e = 0;
        for (const Beam* b : {link1.get(), link2.get()}) {
            const Beam::AttachmentError a = b->calcAttachmentError(s, 0);
            e = std::max({e, a.position.norm(), a.rotation.norm() * 0.8});
        }
        return e;
    }
};

} // namespace

TEST(FlexibleChain, FreeFloatingTwoLinkChainConservesEnergyAndAllSixMomenta) {
    for (int modes : {0, 2}) {
        FlexibleChain m(false, modes);
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        const double accuracy = 1e-7;
        integ.setAccuracy(accuracy);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(m.initialState());
        const double E0 = m.energy(ts.getState());
        const SimTK::SpatialVec P0 = m.momentum(ts.getState());
        double maxE = 0, maxH = 0, maxL = 0, maxAtt = 0, maxTip = 0;
        for (int k = 1; k <= 15; ++k) { // 1.5 s: ~4 periods of link 1's first mode
            ts.stepTo(0.1 * k);
            const State& st = ts.getState();
            const SimTK::SpatialVec P = m.momentum(st);
            maxE = std::max(maxE, std::abs(m.energy(st) - E0));
            maxH = std::max(maxH, (P[0] - P0[0]).norm());
            maxL = std::max(maxL, (P[1] - P0[1]).norm());
            maxAtt = std::max(maxAtt, m.attachmentError(st));
            maxTip = std::max(maxTip, std::abs(m.link2->getTipDeflection(st)));
        }
        std::printf("chain (%s): |dE|/E0 = %.2e, |dH|/|H0| = %.2e, |dP|/|P0| = %.2e, max "
                    "attachment error %.2e m, max link-2 tip %.2e m, %d steps\n",
                    modes ? "modal 2" : "FE", maxE / E0, maxH / P0[0].norm(),
                    maxL / P0[1].norm(), maxAtt, maxTip, integ.getNumStepsTaken());
        EXPECT_LT(maxE, 10 * accuracy * E0);
        EXPECT_LT(maxH, 10 * accuracy * P0[0].norm());
        EXPECT_LT(maxL, 10 * accuracy * P0[1].norm());
        EXPECT_LT(maxAtt, 10 * accuracy * 0.8);
        EXPECT_GT(maxTip, 5e-3); // it really vibrated
    }
}

TEST(FlexibleChain, DampedChainNeverGainsEnergyAndLosesWhatItDissipates) {
    FlexibleChain m(true);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-7;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = m.energy(ts.getState());
    // Trapezoidal integral of the dissipated power on a fine output grid.
    double prevE = E0, prevP = m.beams.calcDissipatedPower(ts.getState()), dissipated = 0;
    double maxRise = 0, maxBudget = 0;
    const double dt = 2e-3;
    for (int k = 1; k <= 750; ++k) {
        ts.stepTo(dt * k);
        const State& st = ts.getState();
        const double E = m.energy(st), P = m.beams.calcDissipatedPower(st);
        dissipated += 0.5 * dt * (P + prevP);
        maxRise = std::max(maxRise, E - prevE);
        maxBudget = std::max(maxBudget, std::abs(E0 - E - dissipated));
        prevE = E;
        prevP = P;
    }
    std::printf(
        "damped chain: lost %.3e J of %.3e J, budget error %.2e J, max rise %.2e J\n",
        E0 - prevE, E0, maxBudget, maxRise);
    EXPECT_GT(E0 - prevE, 0.01 * E0); // the damping did something
    EXPECT_LT(maxRise, 10 * accuracy * E0);
    // Trapezoidal rule on dt = 2 ms: its error, not the model's, dominates.
    EXPECT_LT(maxBudget, 1e-3 * (E0 - prevE));
}

namespace {

// Example 4.2's beam (first mode ~0.5 Hz) with one mode on a hub spinning at
// 2 rad/s, carrying a 0.2 kg payload at the tip on a Free mobilizer.
struct DriftModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;

    explicit DriftModel(double stabilizationRate) {
        hub = MobilizedBody::Pin(matter.Ground(), Transform(),
                                 SimTK::Body::Rigid(SimTK::MassProperties(
                                     5, Vec3(0), SimTK::Inertia(1, 1, 1.16))),
                                 Transform());
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 8;
        o.modal.enabled = true;
        o.modal.numModes = 1;
        beam = std::make_unique<Beam>(beams, hub, Transform(Vec3(0.121, 0, 0)),
                                      test::example2Section(), o);
        MobilizedBody::Free payload(hub, Transform(Vec3(1.9, 0, 0)),
                                    SimTK::Body::Rigid(SimTK::MassProperties(
                                        0.2, Vec3(0.02, 0, 0), SimTK::Inertia(1e-3))),
                                    Transform());
        beam->carry(payload, o.length, Transform(), stabilizationRate);
    }
};

struct DriftResult {
    double maxPosition = 0, maxRotation = 0, maxVelocity = 0;
    double periods = 0;
    long steps = 0;
};

DriftResult runDrift(double stabilizationRate, double accuracy, double periods) {
    DriftModel m(stabilizationRate);
    State s = m.system.realizeTopology();
    m.hub.setRate(s, 2.0);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.1)));
    m.beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    // The first mode spinning at 2 rad/s, from the linearized equations.
    const double w1 = m.beam->getModel().modalFrequencies()[0];
    const double T1 = 2 * M_PI / w1;
    DriftResult r;
    r.periods = periods;
    const int samples = int(periods * 4);
    for (int k = 1; k <= samples; ++k) {
        ts.stepTo(k * T1 / 4);
        const Beam::AttachmentError e = m.beam->calcAttachmentError(ts.getState(), 0);
        r.maxPosition = std::max(r.maxPosition, e.position.norm());
        r.maxRotation = std::max(r.maxRotation, e.rotation.norm());
        r.maxVelocity = std::max(r.maxVelocity, e.velocity.norm());
    }
    r.steps = integ.getNumStepsTaken();
    return r;
}

} // namespace

TEST(AttachmentDrift, StaysAtIntegratorAccuracyOverAThousandPeriods) {
    const double accuracy = 1e-6, L = 1.8;
    const DriftResult r = runDrift(std::nan(""), accuracy, 1000);
    // Without the drift control (a rate of 1e-9 rad/s does nothing) the error
    // is free to accumulate: shown for comparison over 100 periods.
    const DriftResult loose = runDrift(1e-9, accuracy, 100);
    std::printf(
        "1000 periods, %ld steps: max attachment error %.2e m, %.2e rad, %.2e m/s; "
        "without drift control, 100 periods: %.2e m, %.2e rad\n",
        r.steps, r.maxPosition, r.maxRotation, r.maxVelocity, loose.maxPosition,
        loose.maxRotation);
    EXPECT_LT(r.maxPosition, accuracy * L);
    EXPECT_LT(r.maxRotation, accuracy);
}

namespace {

// A flexible slider-crank: a rigid crank (flywheel) on a pin, a flexible rod
// clamped to a small hub pinned at the crank pin, a body carried at the rod's
// tip and held by a Constraint::Ball on a slider moving along x. No motor, no
// gravity: the mechanism coasts and the rod vibrates.
struct SliderCrank {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Pin crank, rodHub;
    MobilizedBody::Free tip;
    MobilizedBody::Slider slider;
    std::unique_ptr<Beam> rod;
    static constexpr double r = 0.1, L = 0.4;

    SliderCrank() {
        crank = MobilizedBody::Pin(matter.Ground(), Transform(),
                                   SimTK::Body::Rigid(SimTK::MassProperties(
                                       1.0, Vec3(0), SimTK::Inertia(0.03, 0.03, 0.05))),
                                   Transform());
        rodHub = MobilizedBody::Pin(crank, Transform(Vec3(r, 0, 0)),
                                    SimTK::Body::Rigid(SimTK::MassProperties(
                                        0.05, Vec3(0), SimTK::Inertia(1e-4))),
                                    Transform());
        BeamSection s;
        s.massPerLength = 1.0;
        s.bendingStiffness = 0.8; // first clamped mode ~20 rad/s, twice the crank rate
        BeamOptions o;
        o.length = L;
        o.numElements = 3;
        rod = std::make_unique<Beam>(beams, rodHub, Transform(), s, o);
        tip = MobilizedBody::Free(
            rodHub, Transform(Vec3(L, 0, 0)),
            SimTK::Body::Rigid(SimTK::MassProperties(0.1, Vec3(0), SimTK::Inertia(1e-4))),
            Transform());
        rod->carry(tip, L);
        slider = MobilizedBody::Slider(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(0.2, Vec3(0), SimTK::Inertia(1e-4))),
            Transform());
        SimTK::Constraint::Ball(tip, Vec3(0), slider, Vec3(0));
    }
    State initialState() {
        // Top dead centre: crank, rod and slider on the x axis; the rod turns
        // so that its tip does not move sideways.
        State s = system.realizeTopology();
        const double w = 10.0;
        crank.setRate(s, w);
        rodHub.setRate(s, -w * r / L - w);
        slider.setQ(s, r + L);
        beams.assembleCarriedBodies(s);
        return s;
    }
};

} // namespace

TEST(SliderCrank, FlexibleSliderCrankConservesEnergyWithConstraintErrorsAtAccuracy) {
    SliderCrank m;
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-7;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = test::totalEnergy(m.system, m.beams, ts.getState());
    double maxE = 0, maxPerr = 0, maxVerr = 0, maxMid = 0, maxAtt = 0, minX = 1e9,
           maxX = -1e9;
    for (int k = 1; k <= 40; ++k) { // 1 s: ~1.6 crank turns
        ts.stepTo(0.025 * k);
        const State& st = ts.getState();
        maxE = std::max(maxE, std::abs(test::totalEnergy(m.system, m.beams, st) - E0));
        maxPerr = std::max(maxPerr, st.getQErr().normInf());
        maxVerr = std::max(maxVerr, st.getUErr().normInf());
        maxMid =
            std::max(maxMid, std::abs(m.rod->getDisplacement(st, SliderCrank::L / 2)[1]));
        maxAtt = std::max(maxAtt, m.rod->calcAttachmentError(st, 0).position.norm());
        minX = std::min(minX, m.slider.getQ(st));
        maxX = std::max(maxX, m.slider.getQ(st));
    }
    std::printf(
        "slider-crank: |dE|/E0 = %.2e, max |perr| = %.2e m, max |verr| = %.2e m/s, "
        "max mid-span deflection %.2e m, max attachment error %.2e m, slider in "
        "[%.4f, %.4f] m, %d steps\n",
        maxE / E0, maxPerr, maxVerr, maxMid, maxAtt, minX, maxX,
        integ.getNumStepsTaken());
    EXPECT_LT(maxE, 10 * accuracy * E0);
    EXPECT_LT(maxPerr, 10 * accuracy);
    EXPECT_LT(maxVerr, 10 * accuracy * 10 * SliderCrank::r);
    EXPECT_LT(maxAtt, 10 * accuracy);
    EXPECT_GT(maxMid, 1e-5);                            // the rod bends
    EXPECT_NEAR(maxX - minX, 2 * SliderCrank::r, 0.01); // the slider strokes 2 r
}

namespace {

struct BadInputModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::Body::Rigid body{SimTK::MassProperties(0.1, Vec3(0), SimTK::Inertia(1e-3))};
    MobilizedBody::Pin base, hub;
    std::unique_ptr<Beam> beam, other;
    BadInputModel() {
        base = MobilizedBody::Pin(matter.Ground(), Transform(), body, Transform());
        hub = MobilizedBody::Pin(base, Transform(Vec3(0.1, 0, 0)), body, Transform());
        BeamOptions o;
        o.length = 0.5;
        o.numElements = 2;
        beam =
            std::make_unique<Beam>(beams, hub, Transform(), test::example1Section(), o);
        other =
            std::make_unique<Beam>(beams, base, Transform(), test::example1Section(), o);
    }
};

void expectCarryRejected(const std::function<void()>& f, const std::string& rule) {
    try {
        f();
        ADD_FAILURE() << "accepted: " << rule;
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(rule), std::string::npos) << e.what();
    }
}

} // namespace

TEST(CarryInput, StationOutsideTheBeamIsRejected) {
    BadInputModel m;
    MobilizedBody::Free b(m.hub, Transform(), m.body, Transform());
    expectCarryRejected([&] { m.beam->carry(b, 0.6); },
                        "station must lie in [0, L] with L = 0.5 m, got 0.6 m");
    expectCarryRejected([&] { m.beam->carry(b, -0.1); }, "station must lie in [0, L]");
    expectCarryRejected([&] { m.beam->carry(b, std::nan("")); },
                        "station must lie in [0, L]");
}

TEST(CarryInput, GroundTheHubAndItsAncestorsCannotBeCarried) {
    BadInputModel m;
    expectCarryRejected([&] { m.beam->carry(m.matter.Ground(), 0.5); }, "got Ground");
    expectCarryRejected([&] { m.beam->carry(m.hub, 0.5); }, "is the beam's own hub");
    expectCarryRejected([&] { m.beam->carry(m.base, 0.5); },
                        "is an ancestor of the beam's hub");
}

TEST(CarryInput, ABodyIsCarriedOnlyOnce) {
    BadInputModel m;
    MobilizedBody::Free b(m.hub, Transform(), m.body, Transform());
    m.beam->carry(b, 0.5);
    expectCarryRejected([&] { m.beam->carry(b, 0.25); }, "is already carried by beam 0");
    expectCarryRejected([&] { m.other->carry(b, 0.5); }, "is already carried by beam 0");
}

TEST(CarryInput, MobilizersThatCannotFollowTheSectionAreRejected) {
    BadInputModel m;
    MobilizedBody::Pin pin(m.hub, Transform(), m.body, Transform());
    expectCarryRejected([&] { m.beam->carry(pin, 0.5); }, "cannot follow a beam section");
    MobilizedBody::Planar notOnHub(m.base, Transform(), m.body, Transform());
    expectCarryRejected([&] { m.beam->carry(notOnHub, 0.5); }, "not the hub");
    MobilizedBody::Planar tilted(m.hub, Transform(SimTK::Rotation(0.3, SimTK::XAxis)),
                                 m.body, Transform());
    expectCarryRejected([&] { m.beam->carry(tilted, 0.5); },
                        "z axis is not along the beam's z_F");
    MobilizedBody::Planar lifted(m.hub, Transform(Vec3(0, 0, 0.02)), m.body, Transform());
    expectCarryRejected([&] { m.beam->carry(lifted, 0.5); }, "off the beam's plane");
    MobilizedBody::Planar aligned(m.hub, Transform(Vec3(0.3, 0.1, 0)), m.body,
                                  Transform());
    EXPECT_NO_THROW(m.beam->carry(aligned, 0.5));
}

TEST(CarryInput, MasslessBodiesAndBadRatesAreRejected) {
    BadInputModel m;
    MobilizedBody::Free massless(
        m.hub, Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(0, Vec3(0), SimTK::Inertia(0))),
        Transform());
    expectCarryRejected([&] { m.beam->carry(massless, 0.5); }, "must have positive mass");
    MobilizedBody::Free b(m.hub, Transform(), m.body, Transform());
    expectCarryRejected([&] { m.beam->carry(b, 0.5, Transform(), -3.0); },
                        "stabilizationRate must be positive and finite");
}

TEST(CarryInput, MotionOnACarriedBodyAndChangedMassPropertiesAreRejected) {
    {
        BadInputModel m;
        MobilizedBody::Planar b(m.hub, Transform(), m.body, Transform());
        m.beam->carry(b, 0.5);
        SimTK::Motion::Steady(b, 1.0);
        expectCarryRejected([&] { m.system.realizeTopology(); },
                            "has a Motion on its mobilizer");
    }
    {
        BadInputModel m;
        MobilizedBody::Free b(m.hub, Transform(), m.body, Transform());
        m.beam->carry(b, 0.5);
        b.updBody().setDefaultRigidBodyMassProperties(
            SimTK::MassProperties(0.3, Vec3(0), SimTK::Inertia(1e-3)));
        expectCarryRejected(
            [&] {
                State s = m.system.realizeTopology();
                m.system.realize(s, SimTK::Stage::Instance);
            },
            "differ from those it had when carry() was called");
    }
    {
        BadInputModel m;
        MobilizedBody::Free b(m.hub, Transform(), m.body, Transform());
        m.beam->carry(b, 0.5);
        State s = m.system.realizeTopology();
        m.system.realize(s, SimTK::Stage::Velocity);
        expectCarryRejected([&] { m.beam->calcAttachmentError(s, 1); },
                            "carried body 1 does not exist (the beam carries 1)");
    }
}

TEST(MotionOnChildren, PrescribedElbowJointDoesTheWorkTheEnergyGains) {
    // Shoulder: a free pin; link 1; elbow carried on a Planar mobilizer;
    // the elbow joint (a pin on the elbow) prescribed by a sinusoid; link 2
    // and a payload carried on a Free mobilizer. The energy changes by the
    // work of the Motion, to integrator accuracy.
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    const SimTK::Body::Rigid housing(
        SimTK::MassProperties(0.05, Vec3(0), SimTK::Inertia(1e-4)));
    MobilizedBody::Pin shoulder(matter.Ground(), Transform(), housing, Transform());
    BeamSection s;
    s.massPerLength = 0.5;
    s.bendingStiffness = 10.0;
    BeamOptions o;
    o.length = 0.8;
    o.numElements = 3;
    Beam link1(beams, shoulder, Transform(Vec3(0.05, 0, 0)), s, o);
    MobilizedBody::Planar elbow(shoulder, Transform(Vec3(0.85, 0, 0)), housing,
                                Transform());
    link1.carry(elbow, o.length);
    MobilizedBody::Pin forearm(elbow, Transform(), housing, Transform());
    SimTK::Motion::Sinusoid(forearm, SimTK::Motion::Position, 0.3, 2 * M_PI, 0.0);
    o.length = 0.6;
    Beam link2(beams, forearm, Transform(Vec3(0.05, 0, 0)), s, o);
    MobilizedBody::Free payload(forearm, Transform(Vec3(0.65, 0, 0)), housing,
                                Transform());
    link2.carry(payload, o.length);

    State st = system.realizeTopology();
    shoulder.setRate(st, 1.0);
    system.realize(st, SimTK::Stage::Position); // the Motion sets the elbow angle
    beams.assembleCarriedBodies(st);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    const double accuracy = 1e-8;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(st);
    auto power = [&](const State& x) {
        system.realize(x, SimTK::Stage::Acceleration);
        return matter.calcMotionPower(x);
    };
    const double E0 = test::totalEnergy(system, beams, ts.getState());
    double work = 0, prevP = power(ts.getState()), maxBudget = 0, maxAngle = 0,
           maxAtt = 0, maxWork = 0;
    const double dt = 1e-3;
    for (int k = 1; k <= 1000; ++k) {
        ts.stepTo(dt * k);
        const State& x = ts.getState();
        const double P = power(x);
        work += 0.5 * dt * (P + prevP);
        prevP = P;
        maxWork = std::max(maxWork, std::abs(work));
        maxBudget = std::max(maxBudget,
                             std::abs(test::totalEnergy(system, beams, x) - E0 - work));
        maxAngle = std::max(maxAngle, std::abs(forearm.getAngle(x) -
                                               0.3 * std::sin(2 * M_PI * x.getTime())));
        maxAtt = std::max({maxAtt, link1.calcAttachmentError(x, 0).position.norm(),
                           link2.calcAttachmentError(x, 0).position.norm()});
    }
    std::printf("prescribed elbow: max |work| %.3e J, energy budget error %.2e J, joint "
                "tracking %.1e rad, attachment %.2e m\n",
                maxWork, maxBudget, maxAngle, maxAtt);
    EXPECT_GT(maxWork, 0.01);             // the Motion really works on the system
    EXPECT_LT(maxBudget, 1e-4 * maxWork); // trapezoidal rule on 1 ms, not the model
    EXPECT_LT(maxAngle, 1e-12);           // Simbody's Motion is honoured exactly
    EXPECT_LT(maxAtt, 10 * accuracy);
}

TEST(SeveralCarriedBodies,
     TwoBodiesOnOneBeamOfAFreeFloatingBaseConserveEnergyAndMomenta) {
    // A mid-span body (Free, at a node) and a tip body (Planar) on one beam
    // whose base floats freely and tumbles; FE and modal.
    for (int modes : {0, 3}) {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        SimTK::GeneralForceSubsystem forces(system);
        BeamSubsystem beams(system);
        MobilizedBody::Free base(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1.0, Vec3(0.01, 0, 0),
                                                     SimTK::Inertia(0.01, 0.02, 0.025))),
            Transform());
        BeamSection s;
        s.massPerLength = 0.5;
        s.bendingStiffness = 3.0;
        BeamOptions o;
        o.length = 0.8;
        o.numElements = 4;
        if (modes > 0) {
            o.modal.enabled = true;
            o.modal.numModes = modes;
        }
        Beam beam(beams, base, Transform(Vec3(0.1, 0, 0)), s, o);
        MobilizedBody::Free middle(base, Transform(Vec3(0.5, 0, 0)),
                                   SimTK::Body::Rigid(SimTK::MassProperties(
                                       0.1, Vec3(0, 0.01, 0.01), SimTK::Inertia(1e-4))),
                                   Transform());
        MobilizedBody::Planar tip(base, Transform(Vec3(0.1, 0, 0)),
                                  SimTK::Body::Rigid(SimTK::MassProperties(
                                      0.15, Vec3(0.02, 0, 0), SimTK::Inertia(2e-4))),
                                  Transform());
        EXPECT_EQ(beam.carry(middle, 0.4), 0);
        EXPECT_EQ(beam.carry(tip, 0.8), 1);
        State st = system.realizeTopology();
        system.realize(st, SimTK::Stage::Position);
        base.setUToFitAngularVelocity(st, Vec3(1.0, -0.5, 2.0));
        base.setUToFitLinearVelocity(st, Vec3(0.1, 0.2, 0.0));
        beam.setQ(st, toSimTK(beam.getModel().staticTipLoadShape(0.02)));
        beams.assembleCarriedBodies(st);
        SimTK::RungeKuttaMersonIntegrator integ(system);
        const double accuracy = 1e-7;
        integ.setAccuracy(accuracy);
        SimTK::TimeStepper ts(system, integ);
        ts.initialize(st);
        const double E0 = test::totalEnergy(system, beams, ts.getState());
        const SimTK::SpatialVec P0 = test::totalMomentum(matter, beams, ts.getState());
        double maxE = 0, maxH = 0, maxL = 0, maxAtt = 0;
        for (int k = 1; k <= 10; ++k) {
            ts.stepTo(0.1 * k);
            const State& x = ts.getState();
            const SimTK::SpatialVec P = test::totalMomentum(matter, beams, x);
            maxE = std::max(maxE, std::abs(test::totalEnergy(system, beams, x) - E0));
            maxH = std::max(maxH, (P[0] - P0[0]).norm());
            maxL = std::max(maxL, (P[1] - P0[1]).norm());
            for (int j = 0; j < 2; ++j)
                maxAtt = std::max(maxAtt, beam.calcAttachmentError(x, j).position.norm());
        }
        std::printf(
            "two bodies on one beam (%s): |dE|/E0 = %.2e, |dH|/|H0| = %.2e, |dP|/|P0| = "
            "%.2e, attachment %.2e m\n",
            modes ? "modal 3" : "FE", maxE / E0, maxH / P0[0].norm(), maxL / P0[1].norm(),
            maxAtt);
        EXPECT_LT(maxE, 10 * accuracy * E0);
        EXPECT_LT(maxH, 10 * accuracy * P0[0].norm());
        EXPECT_LT(maxL, 10 * accuracy * P0[1].norm());
        EXPECT_LT(maxAtt, 10 * accuracy * o.length);
    }
}
