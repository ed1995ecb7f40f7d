// Ladder step 3 (dissipative): with each kind of damping alone the total
// energy never increases, and the dissipated power the beam reports
// integrates to the energy lost; also on a beam whose section varies.
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;
using SimTK::State;

namespace {

struct DampingCase {
    const char* name;
    double b1, b2, beta1, beta2;
    bool tapered = false; // a section table: linear taper, a step inside an element
};

SectionProfile sectionOf(const DampingCase& c) {
    const BeamSection s = test::example2Section();
    if (!c.tapered)
        return s;
    auto part = [&s](double f) {
        BeamSection r = s;
        r.massPerLength *= f;
        r.bendingStiffness *= f * f * f;
        return r;
    };
    return SectionProfile::table({0.0, 0.8, 1.1, 1.1, 1.8},
                                 {part(1.3), part(1.1), part(1.0), part(0.8), part(0.6)});
}

class Damping : public ::testing::TestWithParam<DampingCase> {};

} // namespace

TEST_P(Damping, EnergyNeverIncreasesAndDissipatedPowerIntegratesToTheLoss) {
    const DampingCase c = GetParam();
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    o.tipMass = 0.09;
    o.rayleighMass = c.b1;
    o.rayleighStiffness = c.b2;
    o.linearDrag = c.beta1;
    o.quadraticDrag = c.beta2;
    // Example 4.2: J_H = 1.16 kg m^2, r_A = 0.121 m, 3.473 rad/s, 0.229 m.
    test::PinnedHubModel m(1.16, 0.121, sectionOf(c), o);
    State s = m.system.realizeTopology();
    m.hub.setRate(s, 3.473);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(-0.229)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-8;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    const double E0 = m.totalEnergy(ts.getState());
    const double dt = 0.002, tEnd = 1.0;
    const int steps = int(tEnd / dt + 0.5);
    std::vector<double> P(steps + 1);
    m.system.realize(ts.getState(), SimTK::Stage::Velocity);
    P[0] = m.beams.calcDissipatedPower(ts.getState());
    double E = E0, maxRise = 0;
    for (int k = 1; k <= steps; ++k) {
        ts.stepTo(k * dt);
        const double Ek = m.totalEnergy(ts.getState());
        maxRise = std::max(maxRise, Ek - E);
        E = Ek;
        P[k] = m.beams.calcDissipatedPower(ts.getState());
        ASSERT_GE(P[k], 0.0);
    }
    double dissipated = 0; // Simpson's rule
    for (int k = 0; k + 2 <= steps; k += 2) dissipated += dt / 3 * (P[k] + 4 * P[k + 1] + P[k + 2]);
    const double lost = E0 - E;
    std::printf("%s: energy lost %.6e J (%.2f%%), integral of power %.6e J, rel. diff %.2e, "
                "max rise %.1e J\n",
                c.name, lost, 100 * lost / E0, dissipated, std::abs(dissipated - lost) / lost,
                maxRise);
    EXPECT_GT(lost, 1e-4 * E0); // the damping really acts
    EXPECT_LE(maxRise, 10 * accuracy * E0);
    // Simpson on 2 ms samples: quadrature error well below 1e-4 of the loss.
    EXPECT_NEAR(dissipated, lost, 1e-4 * lost + 10 * accuracy * E0);
}

INSTANTIATE_TEST_SUITE_P(Kinds, Damping,
                         ::testing::Values(DampingCase{"RayleighMass", 0.056, 0, 0, 0},
                                           DampingCase{"RayleighStiffness", 0, 2e-3, 0, 0},
                                           DampingCase{"LinearDrag", 0, 0, 0.3, 0},
                                           DampingCase{"QuadraticDrag", 0, 0, 0, 0.5},
                                           // b1 M(x), b2 K(x) and drag on a varying section.
                                           DampingCase{"RayleighMassTapered", 0.056, 0, 0, 0, true},
                                           DampingCase{"RayleighStiffnessTapered", 0, 2e-3, 0, 0,
                                                       true},
                                           DampingCase{"DragTapered", 0, 0, 0.3, 0.5, true}),
                         [](const ::testing::TestParamInfo<DampingCase>& i) {
                             return std::string(i.param.name);
                         });
