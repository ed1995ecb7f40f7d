// Dynamic stiffening: the CCM's geometric stiffness against the classical
// rotating-cantilever frequencies, and the TLM's loss of stiffness at the
// critical spin rate (the paper's explanation in section 4.2).
#include "ModelSupport.h"
#include "reference/ClosedForms.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace flexbeam;

namespace {

using test::spinStiffness;

double lowestFrequencySquared(const BeamModel& m, const Eigen::MatrixXd& K) {
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, m.mass().toDense());
    return es.eigenvalues()[0];
}

BeamModel beam(DeformationModel model, int n = 16) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = n;
    o.model = model;
    return BeamModel(test::example2Section(), o);
}

} // namespace

TEST(RotatingBeam, CcmInPlaneFrequenciesMatchCentrifugallyStiffenedCantilever) {
    const BeamModel m = beam(DeformationModel::CCM);
    const BeamSection s = test::example2Section();
    const double L = 1.8, t = std::sqrt(s.massPerLength * L * L * L * L / s.bendingStiffness);
    for (const auto& row : reference::rotatingCantileverTable()) {
        const double Omega = row.speed / t;
        const double w2 = lowestFrequencySquared(m, spinStiffness(m, Omega, 0.0));
        // In-plane: omega^2 = omega_flap^2 - Omega^2.
        const double lambda = std::sqrt(w2 + Omega * Omega) * t;
        std::printf("T = %4.1f  lambda1 = %.5f  (Wright et al. 1982: %.4f)\n", row.speed, lambda,
                    row.lambda1);
        EXPECT_NEAR(lambda, row.lambda1, 1.5e-4 * row.lambda1);
    }
}

TEST(RotatingBeam, HubRadiusAddsCentrifugalTensionOfTheOffsetHub) {
    // With the root at radius rA the tension is rho Omega^2 int_s^L (rA + x):
    // the geometric stiffness is Omega^2 (rA D0 + D1) (eq. 27).
    const BeamModel m = beam(DeformationModel::CCM, 6);
    const double Omega = 3.0, rA = 0.121;
    const Eigen::MatrixXd K = spinStiffness(m, Omega, rA);
    const Eigen::MatrixXd expected =
        m.stiffness().toDense() - Omega * Omega * m.mass().toDense() +
        Omega * Omega * (rA * m.inertia().d0.toDense() + m.inertia().d1.toDense());
    EXPECT_LT((K - expected).norm(), 1e-6 * expected.norm());
}

TEST(RotatingBeam, TlmLosesStiffnessAtTheFirstClampedFrequencyWhileCcmStiffens) {
    const BeamModel tlm = beam(DeformationModel::TLM), ccm = beam(DeformationModel::CCM);
    const double w1 = tlm.naturalFrequencies()[0];
    // TLM: K - Omega^2 M (eq. 27 without the underlined term) is singular at
    // Omega = omega_1, for any hub radius.
    EXPECT_GT(lowestFrequencySquared(tlm, spinStiffness(tlm, 0.99 * w1, 0.121)), 0.0);
    EXPECT_LT(lowestFrequencySquared(tlm, spinStiffness(tlm, 1.01 * w1, 0.121)), 0.0);
    EXPECT_NEAR(lowestFrequencySquared(tlm, spinStiffness(tlm, w1, 0.0)), 0.0,
                1e-6 * w1 * w1);
    // CCM: stiff at every rate up to 20 omega_1, frequency grows with spin.
    double previous = w1 * w1;
    for (double r : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
        const double w2 = lowestFrequencySquared(ccm, spinStiffness(ccm, r * w1, 0.121));
        EXPECT_GT(w2, previous);
        previous = w2;
    }
}
