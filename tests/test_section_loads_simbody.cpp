// Section loads of beams in Simbody models: the root reaction against the
// load Simbody's own hub dynamics feels, the force summation at the root
// against the coupling's reaction, the displacement method's convergence
// under mesh refinement, modal beams converging with k, Measures and a
// stress-limit stop, and bad input.

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace flexbeam;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Vec3;

namespace {

BeamOptions example2Options(int n) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = n;
    o.tipMass = 0.09;
    return o;
}

// The root reaction (Ground, about the hub origin) moved to F's origin and
// expressed in F: what calcSectionLoads(0) returns.
SectionLoads rootReactionInF(const Beam& beam, const SimTK::MobilizedBody& hub,
                             const State& s) {
    const SpatialVec W = beam.calcRootReaction(s);
    const SimTK::Transform X_GF = hub.getBodyTransform(s) * beam.getRootFrameInHub();
    const Vec3 p = X_GF.p() - hub.getBodyOriginLocation(s);
    const Vec3 M = ~X_GF.R() * (W[0] - p % W[1]);
    const Vec3 F = ~X_GF.R() * W[1];
    SectionLoads l;
    l.T = M[0];
    l.My = M[1];
    l.Mz = M[2];
    l.N = F[0];
    l.Vy = F[1];
    l.Vz = F[2];
    return l;
}

double distance(const SectionLoads& a, const SectionLoads& b) {
    return std::sqrt(std::pow(a.N - b.N, 2) + std::pow(a.Vy - b.Vy, 2) +
                     std::pow(a.Vz - b.Vz, 2) + std::pow(a.T - b.T, 2) +
                     std::pow(a.My - b.My, 2) + std::pow(a.Mz - b.Mz, 2));
}

double magnitude(const SectionLoads& a) { return distance(a, SectionLoads()); }

} // namespace

// Simbody's pin reaction on the hub and the hub's own equation of motion
// know nothing of flexbeam: the hub (mass centre on the axis, principal
// axes) is held by the pin, pulled by gravity and turned by the beam alone,
// so F_pin + F_beam + m_h g = 0, M_pin,xy + M_beam,xy = 0 and J_h alpha =
// M_beam,z.
TEST(RootReaction, IsTheLoadSimbodysHubFeels) {
    const double Jh = 1.16, rA = 0.121, mh = 1.0;
    BeamOptions o = example2Options(8);
    o.rayleighMass = 0.056;
    o.linearDrag = 0.3;
    test::PinnedHubModel m(Jh, rA, test::example2Section(), o);
    const Vec3 g(0, -9.81, 0); // in the plane of the hub's rotation
    m.beams.setGravity(g);
    SimTK::Force::UniformGravity(m.forces, m.matter, g);
    State s = m.system.realizeTopology();
    m.hub.setRate(s, 3.473);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(-0.2)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    double worst = 0, scale = 0;
    for (int k = 1; k <= 6; ++k) {
        ts.stepTo(0.25 * k);
        const State& st = ts.getState();
        m.system.realize(st, Stage::Acceleration);
        const SpatialVec W = m.beam->calcRootReaction(st);
        SimTK::Vector_<SpatialVec> reactions;
        m.matter.calcMobilizerReactionForces(st, reactions);
        const SpatialVec pin = reactions[m.hub.getMobilizedBodyIndex()];
        const double alpha = m.hub.getBodyAngularAcceleration(st)[2];
        const Vec3 forceResidual = W[1] + pin[1] + mh * g;
        const Vec3 momentResidual(W[0][0] + pin[0][0], W[0][1] + pin[0][1],
                                  W[0][2] - Jh * alpha);
        worst = std::max({worst, forceResidual.norm(), momentResidual.norm()});
        scale = std::max({scale, W[1].norm(), std::abs(Jh * alpha)});
    }
    std::cout << "root reaction vs Simbody's hub: max residual " << worst << " (loads up to "
              << scale << ")\n";
    EXPECT_GT(scale, 1.0);
    EXPECT_LT(worst, 1e-10 * scale);
}

// A 3-D beam on a free-floating base, carrying a body mid-span, under
// gravity, FE and modal: the force summation at the root equals the
// reaction the coupling applies to the hub.
TEST(RootReaction, EqualsTheForceSummationAtTheRootIn3DWithACarriedBody) {
    for (bool modal : {false, true}) {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter(system);
        SimTK::GeneralForceSubsystem forces(system);
        BeamSubsystem beams(system);
        const Vec3 g(0.3, -9.81, 1.2);
        beams.setGravity(g);
        SimTK::Force::UniformGravity(forces, matter, g);
        SimTK::Body::Rigid busBody(
            SimTK::MassProperties(20, Vec3(0), SimTK::Inertia(2.0, 3.0, 2.5)));
        SimTK::MobilizedBody::Free bus(matter.Ground(), SimTK::Transform(), busBody,
                                       SimTK::Transform());
        BeamSection sec = test::example2Section();
        sec.outOfPlaneBendingStiffness = 2 * sec.bendingStiffness;
        sec.torsionalStiffness = 5.0;
        sec.polarInertiaPerLength = 1e-4;
        BeamOptions o = example2Options(6);
        o.outOfPlaneBending = true;
        o.torsion = true;
        o.modal.enabled = modal;
        o.modal.numModes = 8;
        Beam beam(beams, bus, SimTK::Transform(SimTK::Rotation(0.4, SimTK::YAxis), Vec3(0.2, 0, 0)),
                  sec, o);
        SimTK::Body::Rigid payloadBody(
            SimTK::MassProperties(0.5, Vec3(0.02, 0, 0.01), SimTK::Inertia(1e-3, 2e-3, 1.5e-3)));
        SimTK::MobilizedBody::Free payload(bus, SimTK::Transform(), payloadBody,
                                           SimTK::Transform());
        beam.carry(payload, 0.9);
        State s = system.realizeTopology();
        bus.setU(s, SimTK::Vec6(0.3, -0.2, 1.0, 0.1, 0.0, -0.2));
        Eigen::VectorXd q0 = beam.getModel().fromFE(
            Eigen::VectorXd::Constant(beam.getModel().numDofs(), 0.004));
        beam.setQ(s, toSimTK(q0));
        beams.assembleCarriedBodies(s);
        SimTK::RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-7);
        SimTK::TimeStepper ts(system, integ);
        ts.initialize(s);
        double worst = 0, scale = 0;
        for (int k = 1; k <= 4; ++k) {
            ts.stepTo(0.1 * k);
            const State& st = ts.getState();
            system.realize(st, Stage::Acceleration);
            const SectionLoads sum = beam.calcSectionLoads(st, 0.0);
            const SectionLoads reaction = rootReactionInF(beam, bus, st);
            worst = std::max(worst, distance(sum, reaction));
            scale = std::max(scale, magnitude(reaction));
        }
        std::cout << (modal ? "modal" : "FE") << ": |force summation - root reaction| "
                  << worst << " of " << scale << "\n";
        EXPECT_GT(scale, 0.1);
        EXPECT_LT(worst, 1e-11 * scale) << "modal " << modal;
    }
}

namespace {

// A hub spinning steadily at 3 rad/s (Motion) with the beam released from a
// static tip-load shape: the loads at t = 0.3 s.
struct SpinningRelease {
    test::PinnedHubModel m;
    State s;
    SpinningRelease(const BeamOptions& o, double accuracy)
        : m(1.16, 0.121, test::example2Section(), o) {
        SimTK::Motion::Steady(m.hub, 3.0);
        s = m.system.realizeTopology();
        m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.05)));
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(accuracy);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        ts.stepTo(0.3);
        s = ts.getState();
        m.system.realize(s, Stage::Acceleration);
    }
};

} // namespace

// The displacement method (EI w'' and EI w''' of the Hermite elements)
// converges to the force summation under mesh refinement: the moments at
// second order, the shear at first. A smooth hub-torque pulse (no high modes
// excited) of small amplitude (tip 0.14 mm: the two methods also differ by
// the second-order inertial terms the force summation carries, relative
// size ~ tip deflection / L, measured in the validation report).
TEST(SectionLoadsInDynamics, DisplacementMethodConvergesToTheForceSummation) {
    std::vector<double> eM, eV, eMid;
    for (int n : {2, 4, 8, 16}) {
        test::PinnedHubModel m(1.16, 0.121, test::example2Section(), example2Options(n));
        const double T = 0.5, tau0 = 1e-3;
        SimTK::Force::Custom(m.forces, new test::HubTorque(m.hub, [=](double t) {
                                 return t < T ? tau0 * (1 - std::cos(2 * M_PI * t / T)) : 0.0;
                             }));
        State s = m.system.realizeTopology();
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(1e-10);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        double dM = 0, dV = 0, dMid = 0, sM = 0, sV = 0, sMid = 0;
        for (int k = 1; k <= 10; ++k) {
            ts.stepTo(0.05 * k);
            const State& st = ts.getState();
            m.system.realize(st, Stage::Acceleration);
            const Beam& b = *m.beam;
            const SectionLoads sum = b.calcSectionLoads(st, 0.0);
            const SectionLoads disp = b.calcSectionLoads(st, 0.0, SectionLoadMethod::Displacement);
            const SectionLoads sumMid = b.calcSectionLoads(st, 0.9);
            const SectionLoads dispMid =
                b.calcSectionLoads(st, 0.9, SectionLoadMethod::Displacement);
            dM = std::max(dM, std::abs(disp.Mz - sum.Mz));
            dV = std::max(dV, std::abs(disp.Vy - sum.Vy));
            dMid = std::max(dMid, std::abs(dispMid.Mz - sumMid.Mz));
            sM = std::max(sM, std::abs(sum.Mz));
            sV = std::max(sV, std::abs(sum.Vy));
            sMid = std::max(sMid, std::abs(sumMid.Mz));
            // The axial force of an inextensible beam is the force summation's.
            EXPECT_DOUBLE_EQ(disp.N, sum.N);
        }
        eM.push_back(dM / sM);
        eV.push_back(dV / sV);
        eMid.push_back(dMid / sMid);
        std::cout << "n = " << n << ": displacement vs force summation, relative: root M_z "
                  << eM.back() << ", root V_y " << eV.back() << ", M_z(L/2) " << eMid.back()
                  << "\n";
    }
    for (std::size_t i = 1; i < eM.size(); ++i) {
        const double oM = std::log2(eM[i - 1] / eM[i]), oV = std::log2(eV[i - 1] / eV[i]),
                     oMid = std::log2(eMid[i - 1] / eMid[i]);
        std::cout << "orders: root moment " << oM << ", root shear " << oV << ", mid moment "
                  << oMid << "\n";
        EXPECT_GT(oM, 1.8);
        EXPECT_LT(oM, 3.0);
        EXPECT_GT(oMid, 1.8);
        EXPECT_LT(oMid, 3.0);
        EXPECT_GT(oV, 0.9);
        EXPECT_LT(oV, 1.8);
    }
}

// Modal beams: the loads converge with the number of modes to the FE beam
// they reduce, and with all modes equal it to integrator accuracy.
TEST(SectionLoadsInDynamics, ModalLoadsConvergeWithTheNumberOfModes) {
    const BeamOptions o = example2Options(8);
    SpinningRelease fe(o, 1e-10);
    const SectionLoads ref = fe.m.beam->calcSectionLoads(fe.s, 0.0);
    std::vector<double> err;
    for (int k : {1, 2, 4, 16}) {
        BeamOptions om = o;
        om.modal.enabled = true;
        om.modal.numModes = k;
        SpinningRelease r(om, 1e-10);
        const SectionLoads l = r.m.beam->calcSectionLoads(r.s, 0.0);
        err.push_back(std::abs(l.Mz - ref.Mz));
        std::cout << "k = " << k << ": root M_z " << l.Mz << " N m, FE " << ref.Mz
                  << ", difference " << err.back() << "\n";
    }
    EXPECT_LT(err[1], err[0]);
    EXPECT_LT(err[2], err[1]);
    EXPECT_LT(err[3], 1e-6 * std::abs(ref.Mz));
}

// Measures report what the Beam's accessors do, and StopAtLimit stops a
// torque-driven spin-up when the root stress reaches a limit.
TEST(BeamMeasures, ReportTheBeamsOutputsAndStopAtAStressLimit) {
    // Example 4.2's aluminium strip: 100 mm x 2.5 mm (A = 2.5e-4 m^2, I =
    // 1.3021e-10 m^4), W_z = I / (h / 2).
    BeamSection sec = test::example2Section();
    sec.stress.area = 2.5e-4;
    sec.stress.sectionModulusZ = 1.3021e-10 / 1.25e-3;
    const BeamOptions o = example2Options(6);
    auto run = [&](double limit, double& peak, double& tStop, double& atStop) {
        test::PinnedHubModel m(1.16, 0.121, sec, o);
        SimTK::Force::Custom(m.forces, new test::HubTorque(m.hub, [](double) { return 2.0; }));
        const BeamMeasure tip(m.beams, *m.beam, BeamMeasure::Quantity::TipDeflection);
        const BeamMeasure root(m.beams, *m.beam, BeamMeasure::Quantity::RootBendingMoment);
        const BeamMeasure stress(m.beams, *m.beam, BeamMeasure::Quantity::MaxFibreStress);
        StopAtLimit* stop = nullptr;
        if (limit > 0) {
            stop = new StopAtLimit(stress, limit, "root stress", false);
            m.system.addEventHandler(stop);
        }
        State s = m.system.realizeTopology();
        SimTK::RungeKuttaMersonIntegrator integ(m.system);
        integ.setAccuracy(1e-8);
        SimTK::TimeStepper ts(m.system, integ);
        ts.initialize(s);
        peak = 0;
        tStop = NAN;
        for (int k = 1; k <= 100; ++k) {
            const auto status = ts.stepTo(0.01 * k);
            const State& st = ts.getState();
            m.system.realize(st, Stage::Acceleration);
            EXPECT_DOUBLE_EQ(tip.getValue(st), m.beam->getTipDeflection(st));
            EXPECT_DOUBLE_EQ(root.getValue(st), m.beam->calcSectionLoads(st, 0).Mz);
            const Beam::StressPeak p = m.beam->calcMaxFibreStress(st);
            EXPECT_DOUBLE_EQ(stress.getValue(st), p.stress);
            peak = std::max(peak, p.stress);
            if (status == SimTK::Integrator::EndOfSimulation) {
                tStop = st.getTime();
                atStop = p.stress;
                EXPECT_TRUE(stop && stop->hasFired());
                EXPECT_NEAR(stop->firedAt(), tStop, 1e-8);
                break;
            }
        }
    };
    double peak, tStop, atStop;
    run(0, peak, tStop, atStop);
    EXPECT_TRUE(std::isnan(tStop)); // no limit: runs to the end
    EXPECT_GT(peak, 1e6);           // MPa stresses in the strip
    const double limit = 0.8 * peak;
    double peak2, atStop2;
    run(limit, peak2, tStop, atStop2);
    std::cout << "peak stress " << peak << " Pa; limit " << limit << " Pa reached at t = "
              << tStop << " s with " << atStop2 << " Pa\n";
    ASSERT_TRUE(std::isfinite(tStop));
    EXPECT_LT(tStop, 1.0);
    EXPECT_NEAR(atStop2, limit, 1e-4 * limit);
    EXPECT_LE(peak2, limit * (1 + 1e-4)); // never above the limit before the stop
}

TEST(SectionLoadsBadInput, StageStationAndStressData) {
    test::PinnedHubModel m(1.16, 0.121, test::example2Section(), example2Options(4));
    State s = m.system.realizeTopology();
    m.system.realize(s, Stage::Velocity);
    try {
        m.beam->calcSectionLoads(s, 0.5);
        FAIL() << "no exception below Stage::Acceleration";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("Stage::Acceleration"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(m.beam->calcRootReaction(s), std::logic_error);
    m.system.realize(s, Stage::Acceleration);
    EXPECT_THROW(m.beam->calcSectionLoads(s, -0.1), std::invalid_argument);
    EXPECT_THROW(m.beam->calcSectionLoads(s, 1.9), std::invalid_argument);
    EXPECT_THROW(m.beam->calcFibreStress(s, 0.0), std::invalid_argument); // no section data
    EXPECT_THROW(m.beam->calcMaxFibreStress(s), std::invalid_argument);
}
