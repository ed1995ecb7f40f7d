// Ladder step 4: a small dense implementation of the paper's matrix
// equations (18)-(46), (A.1)-(A.7) for the hub-beam system in the
// generalized coordinates (theta, q), written here from the printed formulas
// (with the sign of the q^T G term of eq. 26 corrected, source/DESIGN.md §1), and
// independent of the production code path: own shape functions, dense
// S(i, xbar) of eq. (15), dense D0, D1 of eq. (22), own RK4. It must agree
// with the Simbody subsystem on a pinned hub to integrator accuracy.
#include "TestSupport.h"
#include "reference/PaperHubBeam.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace flexbeam;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

using reference::PaperSystem;

struct PaperCase {
    const char* name;
    bool axial;
    double EA, b1, b2, beta1;
};

class PaperEquations : public ::testing::TestWithParam<PaperCase> {};

} // namespace

TEST_P(PaperEquations, DenseMatrixFormAgreesWithSimbodySubsystemOnPinnedHub) {
    const PaperCase c = GetParam();
    PaperSystem p;
    p.rho = 0.69167;
    p.EA = c.EA;
    p.EI = 6.8952e10 * 1.3021e-10;
    p.L = 1.8;
    p.JH = 1.16;
    p.rA = 0.121;
    p.mt = 0.09;
    p.b1 = c.b1;
    p.b2 = c.b2;
    p.beta1 = c.beta1;
    p.ne = 3;
    p.axial = c.axial;
    p.torque = [](double t) { return 0.8 * std::sin(5 * t); };
    p.build();

    BeamSection sec{p.rho, p.EA, p.EI};
    BeamOptions o;
    o.length = p.L;
    o.numElements = p.ne;
    o.axialDofs = p.axial;
    o.tipMass = p.mt;
    o.rayleighMass = p.b1;
    o.rayleighStiffness = p.b2;
    o.linearDrag = p.beta1;
    test::PinnedHubModel m(p.JH, p.rA, sec, o);
    SimTK::Force::Custom(m.forces, new test::HubTorque(m.hub, p.torque));
    SimTK::State s = m.system.realizeTopology();
    const VectorXd q0 = m.beam->getModel().staticTipLoadShape(-0.229);
    const double rate0 = 3.473;
    m.hub.setRate(s, rate0);
    m.beam->setQ(s, toSimTK(q0));
    ASSERT_EQ(m.beam->getModel().numDofs(), p.n);

    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    const double accuracy = 1e-10;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);

    VectorXd y = VectorXd::Zero(2 + 2 * p.n);
    y[1] = rate0;
    y.segment(2, p.n) = q0;
    const double T = 0.5;
    double t = 0, maxTipErr = 0, maxRateErr = 0, maxTip = 0;
    for (int k = 1; k <= 5; ++k) {
        const double t1 = T * k / 5;
        y = test::rk4([&](double tt, const VectorXd& yy) { return p.rhs(tt, yy); }, y, t, t1,
                      int((t1 - t) / 1e-5));
        t = t1;
        ts.stepTo(t1);
        const SimTK::State& st = ts.getState();
        const double tipDense = y[2 + p.dof(p.ne, 1)];
        maxTip = std::max(maxTip, std::abs(tipDense));
        maxTipErr = std::max(maxTipErr, std::abs(m.beam->getTipDeflection(st) - tipDense));
        maxRateErr = std::max(maxRateErr, std::abs(m.hub.getRate(st) - y[1]));
        EXPECT_NEAR(m.hub.getAngle(st), y[0], 1e-7 * std::abs(y[0]));
    }
    std::printf("%s: max tip error %.2e m (of %.3f m), max hub-rate error %.2e rad/s\n", c.name,
                maxTipErr, maxTip, maxRateErr);
    // Integrator accuracy 1e-10 (relative, per step); 100x for 0.5 s of motion.
    EXPECT_LT(maxTipErr, 100 * accuracy * maxTip);
    EXPECT_LT(maxRateErr, 100 * accuracy * rate0);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PaperEquations,
    ::testing::Values(PaperCase{"Inextensible", false, 0, 0, 0, 0},
                      PaperCase{"InextensibleDamped", false, 0, 0.056, 1e-3, 0.3},
                      PaperCase{"AxialDamped", true, 2.0e4, 0.056, 1e-3, 0.3}),
    [](const ::testing::TestParamInfo<PaperCase>& i) { return std::string(i.param.name); });
