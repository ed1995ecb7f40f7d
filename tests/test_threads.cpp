// Independent Simbody systems with beams, simulated in parallel threads, give
// the same results as one after the other, bit for bit: flexbeam keeps no
// shared mutable state (the validation drivers rely on this to run their
// simulations on all cores).

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <thread>

using namespace flexbeam;

namespace {

// One simulation: a pinned hub with one beam (variant v changes the model:
// CCM/TLM, tip mass, damping, modal, 3-D, carried body), its tip deflection,
// hub rate and root moment at 20 output times.
std::vector<double> run(int v) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4 + v % 3;
    o.model = v % 2 ? DeformationModel::TLM : DeformationModel::CCM;
    o.tipMass = 0.05 * (v % 4);
    o.rayleighMass = v % 3 == 1 ? 0.05 : 0.0;
    o.linearDrag = v % 5 == 2 ? 0.2 : 0.0;
    o.modal.enabled = v % 4 == 3;
    o.modal.numModes = 3;
    BeamSection sec = test::example2Section();
    if (v % 5 == 4) {
        o.outOfPlaneBending = true;
        o.torsion = true;
        sec.torsionalStiffness = 3.0;
        sec.polarInertiaPerLength = 1e-4;
    }
    test::PinnedHubModel m(1.16, 0.121, sec, o);
    m.beams.setGravity(SimTK::Vec3(0, -9.81, 0.5 * (v % 2)));
    if (v % 3 == 2) {
        SimTK::Body::Rigid body(SimTK::MassProperties(0.2, SimTK::Vec3(0), SimTK::Inertia(1e-3)));
        SimTK::MobilizedBody::Free payload(m.hub, SimTK::Transform(), body, SimTK::Transform());
        m.beam->carry(payload, 0.9);
    }
    SimTK::State s = m.system.realizeTopology();
    m.hub.setRate(s, 2.0 + 0.1 * v);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.05)));
    m.beams.assembleCarriedBodies(s);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-6);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    std::vector<double> out;
    for (int k = 1; k <= 20; ++k) {
        ts.stepTo(0.05 * k);
        const SimTK::State& st = ts.getState();
        m.system.realize(st, SimTK::Stage::Acceleration);
        out.push_back(m.beam->getTipDeflection(st));
        out.push_back(m.hub.getRate(st));
        out.push_back(m.beam->calcSectionLoads(st, 0.0).Mz);
    }
    return out;
}

} // namespace

TEST(Threads, ParallelSimulationsEqualSequentialOnesBitForBit) {
    const int count = 8;
    std::vector<std::vector<double>> sequential(count), parallel(count);
    for (int v = 0; v < count; ++v)
        sequential[v] = run(v);
    std::vector<std::thread> pool;
    for (int v = 0; v < count; ++v)
        pool.emplace_back([v, &parallel] { parallel[v] = run(v); });
    for (auto& t : pool)
        t.join();
    for (int v = 0; v < count; ++v) {
        ASSERT_EQ(parallel[v].size(), sequential[v].size());
        for (std::size_t i = 0; i < sequential[v].size(); ++i)
            EXPECT_EQ(parallel[v][i], sequential[v][i]) << "variant " << v << " output " << i;
    }
    // The variants really differ (the comparison is not of one run with itself).
    EXPECT_NE(sequential[0][0], sequential[1][0]);
}
