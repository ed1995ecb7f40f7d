// An integration that blows up is reported as such: the TLM spun above its
// critical rate diverges and the simulation stops with a message; the CCM at
// the same rate stays bounded.
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;

namespace {
struct SpinResult {
    bool terminatedByEvent;
    std::string message;
    double maxTip, endTime;
};

SpinResult spin(DeformationModel model, double rateOverOmega1) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    o.tipMass = 0.09;
    o.model = model;
    test::PinnedHubModel m(1.16, 0.121, test::example2Section(), o);
    SimTK::Motion::Steady(m.hub, rateOverOmega1 * m.beam->getModel().naturalFrequencies()[0]);
    SimTK::State s = m.system.realizeTopology();
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.01)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-6);
    integ.setFinalTime(10.0);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    double maxTip = 0;
    while (ts.getTime() < 10.0 - 1e-12) {
        const SimTK::Integrator::SuccessfulStepStatus st = ts.stepTo(ts.getTime() + 0.1);
        maxTip = std::max(maxTip, std::abs(m.beam->getTipDeflection(ts.getState())));
        if (st == SimTK::Integrator::EndOfSimulation) break;
    }
    const bool byEvent = integ.isSimulationOver() && integ.getTerminationReason() ==
                                                         SimTK::Integrator::EventHandlerRequestedTermination;
    return {byEvent, m.beams.getDivergenceMessage(), maxTip, ts.getTime()};
}
} // namespace

TEST(Divergence, TlmAboveCriticalSpinStopsWithAMessageNamingTheCause) {
    const SpinResult r = spin(DeformationModel::TLM, 3.0);
    EXPECT_TRUE(r.terminatedByEvent);
    EXPECT_LT(r.endTime, 10.0);
    EXPECT_NE(r.message.find("diverged at t = "), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("divergence limit 1.8 m"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("traditional linear model"), std::string::npos) << r.message;
    EXPECT_NEAR(r.maxTip, 1.8, 1e-3); // stopped at the limit, no runaway output
}

TEST(Divergence, CcmAtTheSameSpinStaysBounded) {
    const SpinResult r = spin(DeformationModel::CCM, 3.0);
    EXPECT_FALSE(r.terminatedByEvent);
    EXPECT_TRUE(r.message.empty()) << r.message;
    EXPECT_NEAR(r.endTime, 10.0, 1e-9);
    EXPECT_LT(r.maxTip, 0.1);
}
