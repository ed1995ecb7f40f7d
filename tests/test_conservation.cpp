// Ladder step 3: undamped, unforced motion conserves energy and momentum to
// integrator accuracy, in the plane (pinned hub, every model variant) and in
// 3-D (a free-floating hub tumbling with beams in two different planes).
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;
using SimTK::State;
using SimTK::Vec3;

namespace {

struct Variant {
    DeformationModel model;
    bool axial;
    bool tip;
    const char* name;
};

class PlanarConservation : public ::testing::TestWithParam<Variant> {};

BeamOptions example1Options(const Variant& v) {
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 3;
    o.model = v.model;
    o.axialDofs = v.axial;
    if (v.tip) {
        o.tipMass = 0.015;
        o.tipRotaryInertia = 2e-6;
    }
    return o;
}

} // namespace

TEST_P(PlanarConservation, UndampedFreeSpinningHubConservesEnergyAndAngularMomentum) {
    const Variant v = GetParam();
    // Example 4.1's hub and beam, spinning at 20 rad/s (below the TLM's
    // critical rate, ~113 rad/s), released from a 5 mm static tip deflection.
    test::PinnedHubModel m(7.845e-4, 0.05, test::example1Section(), example1Options(v));
    State s = m.system.realizeTopology();
    m.hub.setRate(s, 20.0);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.005)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-7;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    const double E0 = m.totalEnergy(ts.getState());
    const double L0 = m.totalMomentum(ts.getState())[0][2];
    double maxE = 0, maxL = 0, maxTip = 0;
    for (int k = 1; k <= 12; ++k) { // 0.6 s: ~11 periods of the first mode
        ts.stepTo(0.05 * k);
        const State& st = ts.getState();
        maxE = std::max(maxE, std::abs(m.totalEnergy(st) - E0));
        maxL = std::max(maxL, std::abs(m.totalMomentum(st)[0][2] - L0));
        maxTip = std::max(maxTip, std::abs(m.beam->getTipDeflection(st)));
    }
    std::printf("%s: max |dE|/E0 = %.2e, max |dLz|/Lz0 = %.2e, max |tip| = %.4f m\n", v.name,
                maxE / E0, maxL / std::abs(L0), maxTip);
    EXPECT_LT(maxE, 10 * accuracy * E0);
    EXPECT_LT(maxL, 10 * accuracy * std::abs(L0));
    EXPECT_GT(maxTip, 0.004); // it really vibrated
}

INSTANTIATE_TEST_SUITE_P(
    Variants, PlanarConservation,
    ::testing::Values(Variant{DeformationModel::CCM, false, false, "CCM"},
                      Variant{DeformationModel::CCM, true, false, "CCM_axial"},
                      Variant{DeformationModel::CCM, false, true, "CCM_tip"},
                      Variant{DeformationModel::CCM, true, true, "CCM_axial_tip"},
                      Variant{DeformationModel::TLM, false, false, "TLM"},
                      Variant{DeformationModel::TLM, true, false, "TLM_axial"},
                      Variant{DeformationModel::TLM, false, true, "TLM_tip"},
                      Variant{DeformationModel::TLM, true, true, "TLM_axial_tip"}),
    [](const ::testing::TestParamInfo<Variant>& i) { return std::string(i.param.name); });

namespace {

// A free-floating hub with two beams deforming in different planes.
struct TumblingModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Free hub;
    std::unique_ptr<Beam> a, b;

    // varying: beam a is 3-D (every family) with a tapered table, beam b a
    // planar stepped one.
    explicit TumblingModel(const Vec3& gravity, bool varying = false) {
        SimTK::Body::Rigid body(
            SimTK::MassProperties(0.4, Vec3(0.01, -0.02, 0.005), SimTK::Inertia(3e-3, 4e-3, 5e-3)));
        hub = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body,
                                         SimTK::Transform());
        if (gravity.norm() > 0) {
            SimTK::Force::Gravity(forces, matter, gravity);
            beams.setGravity(gravity);
        }
        BeamOptions oa;
        oa.length = 0.5;
        oa.numElements = 3;
        oa.axialDofs = true;
        SectionProfile pa = test::example1Section(), pb = test::example1Section();
        if (varying) {
            oa.outOfPlaneBending = oa.torsion = oa.bendingRotaryInertia = true;
            oa.numElements = 4;
            BeamSection root = test::bladeSection(), tip = root;
            tip.massPerLength *= 0.4;
            tip.axialStiffness *= 0.4;
            tip.bendingStiffness *= 0.1;
            tip.outOfPlaneBendingStiffness *= 0.1;
            tip.torsionalStiffness *= 0.1;
            tip.polarInertiaPerLength *= 0.1;
            tip.rotaryInertiaY *= 0.1;
            tip.rotaryInertiaZ *= 0.1;
            pa = SectionProfile::table({0.0, 0.2, 0.5},
                                       {root, interpolateSections(root, tip, 0.3), tip});
            BeamSection light = test::example1Section();
            light.massPerLength *= 0.5;
            light.bendingStiffness *= 0.3;
            pb = SectionProfile::steps({0.17, 0.4}, {test::example1Section(), light});
        }
        a = std::make_unique<Beam>(beams, hub, SimTK::Transform(Vec3(0.05, 0, 0)), pa, oa);
        BeamOptions ob;
        ob.length = 0.4;
        ob.numElements = 3;
        ob.tipMass = 0.01;
        ob.tipRotaryInertia = 1e-6;
        const SimTK::Rotation R(SimTK::BodyRotationSequence, M_PI / 2, SimTK::YAxis, M_PI / 3,
                                SimTK::XAxis);
        b = std::make_unique<Beam>(beams, hub, SimTK::Transform(R, Vec3(0, -0.05, 0.03)), pb,
                                   ob);
    }
    State initialState() {
        State s = system.realizeTopology();
        system.realize(s, SimTK::Stage::Position);
        hub.setUToFitAngularVelocity(s, Vec3(3, -2, 5));
        hub.setUToFitLinearVelocity(s, Vec3(0.3, 0.1, -0.2));
        a->setQ(s, toSimTK(a->getModel().staticTipLoadShape(0.01)));
        b->setQ(s, toSimTK(b->getModel().staticTipLoadShape(-0.008)));
        return s;
    }
    double energy(const State& s) const { return test::totalEnergy(system, beams, s); }
    SimTK::SpatialVec momentum(const State& s) const {
        return test::totalMomentum(matter, beams, s);
    }
};

} // namespace

class TumblingConservation : public ::testing::TestWithParam<bool> {};

TEST_P(TumblingConservation, FreeHubWithTwoBeamsConservesEnergyAndAllSixMomenta) {
    TumblingModel m(Vec3(0), GetParam());
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-8;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = m.energy(ts.getState());
    const SimTK::SpatialVec P0 = m.momentum(ts.getState());
    const double h0 = P0[0].norm(), l0 = P0[1].norm();
    double maxE = 0, maxH = 0, maxL = 0;
    for (int k = 1; k <= 10; ++k) {
        ts.stepTo(0.025 * k);
        const State& st = ts.getState();
        const SimTK::SpatialVec P = m.momentum(st);
        maxE = std::max(maxE, std::abs(m.energy(st) - E0));
        maxH = std::max(maxH, (P[0] - P0[0]).norm());
        maxL = std::max(maxL, (P[1] - P0[1]).norm());
    }
    std::printf("tumbling%s: |dE|/E0 = %.2e, |dH|/|H0| = %.2e, |dP|/|P0| = %.2e\n",
                GetParam() ? " (varying sections)" : "", maxE / E0, maxH / h0, maxL / l0);
    EXPECT_LT(maxE, 10 * accuracy * E0);
    EXPECT_LT(maxH, 10 * accuracy * h0);
    EXPECT_LT(maxL, 10 * accuracy * l0);
}

INSTANTIATE_TEST_SUITE_P(Sections, TumblingConservation, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) {
                             return std::string(i.param ? "Varying" : "Uniform");
                         });

TEST(SpatialConservation, FreeHubInGravityGainsMomentumTotalMassTimesGravity) {
    const Vec3 g(0.5, -9.81, 1.2);
    TumblingModel m(g);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(m.initialState());
    const double E0 = m.energy(ts.getState());
    const SimTK::SpatialVec P0 = m.momentum(ts.getState());
    const double mass = 0.4 + m.a->getModel().totalMass() + m.b->getModel().totalMass();
    const double t = 0.3;
    ts.stepTo(t);
    const SimTK::SpatialVec P = m.momentum(ts.getState());
    const Vec3 expected = P0[1] + mass * g * t;
    EXPECT_LT((P[1] - expected).norm(), 1e-6 * expected.norm());
    // Energy with the beams' gravitational potential energy included.
    EXPECT_LT(std::abs(m.energy(ts.getState()) - E0), 1e-7 * E0);
}

TEST(GravityConservation, FlexiblePendulumConservesEnergyWithBeamPotential) {
    const Vec3 g(0, -9.81, 0);
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 4;
    o.tipMass = 0.015;
    test::PinnedHubModel m(1e-3, 0.05, test::example1Section(), o);
    SimTK::Force::Gravity(m.forces, m.matter, g);
    m.beams.setGravity(g);
    State s = m.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    const double E0 = m.totalEnergy(ts.getState());
    m.system.realize(ts.getState(), SimTK::Stage::Dynamics);
    const double V0 = m.system.calcPotentialEnergy(ts.getState());
    double maxE = 0;
    for (int k = 1; k <= 10; ++k) {
        ts.stepTo(0.05 * k);
        maxE = std::max(maxE, std::abs(m.totalEnergy(ts.getState()) - E0));
    }
    m.system.realize(ts.getState(), SimTK::Stage::Dynamics);
    // It fell: the potential energy dropped by a lot, and the total stayed.
    EXPECT_LT(m.system.calcPotentialEnergy(ts.getState()), V0 - 0.01);
    EXPECT_LT(maxE, 1e-7 * std::abs(V0 - m.system.calcPotentialEnergy(ts.getState())));
}
