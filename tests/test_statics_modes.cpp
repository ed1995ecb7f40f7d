// Ladder step 2: statics and modes of the clamped-free beam.
#include "ModelSupport.h"
#include "reference/ClosedForms.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flexbeam;

namespace {
BeamModel cantilever(int n, bool axial, double mt = 0, std::vector<double> lengths = {}) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = n;
    o.elementLengths = std::move(lengths);
    o.axialDofs = axial;
    o.tipMass = mt;
    return BeamModel(test::example2Section(), o);
}
} // namespace

TEST(Statics, HermiteElementsGiveExactTipLoadDeflectionAndSlope) {
    const double P = 2.5, L = 1.8, EI = test::example2Section().bendingStiffness;
    for (int n : {1, 2, 5}) {
        for (bool axial : {false, true}) {
            const BeamModel m = cantilever(n, axial);
            Eigen::VectorXd f = Eigen::VectorXd::Zero(m.numDofs());
            f[m.dofIndex(n, BeamModel::Dof::Transverse)] = P;
            const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(f);
            const double w = q[m.dofIndex(n, BeamModel::Dof::Transverse)];
            const double psi = q[m.dofIndex(n, BeamModel::Dof::Slope)];
            EXPECT_NEAR(w, reference::tipLoadDeflection(P, L, EI), 1e-12 * std::abs(w));
            EXPECT_NEAR(psi, reference::tipLoadSlope(P, L, EI), 1e-12 * std::abs(psi));
            EXPECT_NEAR(m.displacement(q, L)[1], w, 1e-14);
        }
    }
    // A graded mesh is exact too.
    const BeamModel g = cantilever(0, false, 0, {0.1, 0.2, 0.4, 1.1});
    Eigen::VectorXd f = Eigen::VectorXd::Zero(g.numDofs());
    f[g.dofIndex(4, BeamModel::Dof::Transverse)] = P;
    const Eigen::VectorXd q = BandCholesky(g.stiffness()).solve(f);
    EXPECT_NEAR(q[g.dofIndex(4, BeamModel::Dof::Transverse)],
                reference::tipLoadDeflection(P, L, EI), 1e-12);
}

TEST(Statics, TransverseGravitySagIsUniformLoadDeflectionAndAnEquilibrium) {
    // Beam horizontal along x_F, gravity -y_F: A = (0, 0, 0, 0, +g, 0) since
    // the effective acceleration is a - g with a = 0.
    const double g = 9.81, L = 1.8;
    const BeamSection s = test::example2Section();
    const BeamModel m = cantilever(6, false);
    // Consistent load of a uniform line load: f = -U02 * (a_y - g_y).
    const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(Eigen::VectorXd(-m.inertia().u02 * g));
    EXPECT_NEAR(m.displacement(q, L)[1],
                -reference::uniformLoadDeflection(s.massPerLength * g, L, s.bendingStiffness),
                1e-12);
    // The equations of motion are at rest there (sign of gravity in E).
    const BeamDynamics d =
        m.evaluate(q, Eigen::VectorXd::Zero(m.numDofs()), FrameMotion{});
    Vector6d A = Vector6d::Zero();
    A[4] = g;
    // Relative to the gravity term alone; the residual is the round-off of
    // solving with K (condition number ~1e8 here).
    const Eigen::VectorXd gravityTerm = m.massFactor().solve(Eigen::VectorXd(m.inertia().u02 * g));
    EXPECT_LT(d.accelerations(A).norm(), 1e-8 * gravityTerm.norm());
    // ... and the beam pushes the hub down with its weight.
    const Vector6d W = d.W0 + d.Lambda * A;
    EXPECT_NEAR(W[4], -s.massPerLength * L * g, 1e-9);
}

TEST(Modes, ClampedFreeFrequenciesWithTipMassConvergeAtFourthOrder) {
    const BeamSection s = test::example2Section();
    const double L = 1.8, rho = s.massPerLength, EI = s.bendingStiffness;
    const double scale = std::sqrt(EI / (rho * L * L * L * L));
    for (double mu : {0.0, 0.1, 1.0}) {
        const std::vector<double> beta = reference::tipMassFrequencyRoots(mu, 3);
        std::vector<std::array<double, 3>> err;
        for (int n : {2, 4, 8, 16}) {
            const Eigen::VectorXd w = cantilever(n, false, mu * rho * L).naturalFrequencies();
            std::array<double, 3> e{};
            for (int k = 0; k < 3; ++k) {
                const double exact = beta[k] * beta[k] * scale;
                e[k] = std::abs(w[k] - exact) / exact;
            }
            err.push_back(e);
            std::printf("mu=%.1f n=%2d  rel. error modes 1..3: %.2e %.2e %.2e\n", mu, n, e[0],
                        e[1], e[2]);
        }
        // Converged: n = 16 within 1e-6 (mode 1) and 1e-4 (mode 3).
        EXPECT_LT(err[3][0], 1e-6);
        EXPECT_LT(err[3][2], 1e-4);
        // Observed order of convergence between n = 8 and 16 (theory: 4).
        for (int k = 0; k < 3; ++k) {
            const double order = std::log2(err[2][k] / err[3][k]);
            std::printf("mu=%.1f mode %d observed order %.2f\n", mu, k + 1, order);
            EXPECT_GT(order, 3.7);
            EXPECT_LT(order, 4.3);
        }
    }
}

TEST(Modes, PaperExample2ClampedFundamentalIs0548Hz) {
    // Section 4.2: "The fundamental frequency of this beam for clamped-free
    // condition is 0.548 Hz" (with the tip mass m_t = 0.09 kg).
    const Eigen::VectorXd w = cantilever(16, false, 0.09).naturalFrequencies();
    EXPECT_NEAR(w[0] / (2 * M_PI), 0.548, 0.0005);
}
