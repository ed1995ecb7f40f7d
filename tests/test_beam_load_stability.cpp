// Follower loads (BeamLoad, LoadFrame::Section) at large deflection and in
// stability:
//  - a follower end moment bends the cantilever into a circular arc of
//    radius EI/M, at any angle up to a full circle: the beam split into
//    floating frames converges to it as the pieces and the mesh are refined
//    (observed order 3), at theta = pi/2, pi and 2 pi;
//  - Beck's column: a follower tangential compressive tip force; the modal
//    analysis about the straight column finds the first two frequencies
//    approaching each other and merging into a growing complex pair
//    (flutter) at P L^2/EI = 20.05 (reference/BeckColumn.h: Beck 1952 and
//    the exact frequency equation), found by bisection on stability;
//    simulations above the boundary grow and below it do not;
//  - the same force dead (LoadFrame::Ground) diverges at the Euler load
//    pi^2/4 EI/L^2 instead: what the Beck test would find if the follower's
//    turning were lost.

#include "FollowerLoadCases.h"
#include "reference/BeckColumn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

using namespace flexbeam;
using SimTK::MobilizedBody;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

using namespace flexbeam::test;

// The arc at theta = pi/2, pi and 2 pi (a full circle) with k pieces of one
// element each, k = 8, 16, 32: the largest distance from the circle at 16
// stations falls at the observed order 3 (each piece's second-order field
// is off by O(phi^3) of its length l = L/k at its turn phi = theta/k; k
// pieces: O(theta^3 L / k^3)). The tip section turns by exactly theta (the
// Hermite cubic holds a constant curvature; each piece's frame follows its
// tip), and at 2 pi the tip is back at the root to round-off (k equal
// chords close a regular polygon): there the error is in the shape between.
TEST(FollowerMoment, CantileverBendsIntoACircularArc) {
    for (double theta : {M_PI / 2, M_PI, 2 * M_PI}) {
        std::vector<double> err;
        for (int k : {8, 16, 32}) {
            const int ramps = theta > 4 ? 8 : (theta > 2 ? 2 : 1);
            const ArcSolution a = solveArc(theta, k, k, ramps);
            std::printf("theta = %.4f, k = n = %2d: tip error %.3e L, shape %.3e L, tip angle "
                        "%.2e rad, %d Newton iterations, %d continuation steps in %d ramps, "
                        "residual %.1e of the load scale; polished: tip moved %.1e m, last step "
                        "%.1e\n",
                        theta, k, a.tipError, a.shapeError, a.tipAngleError,
                        a.solution.iterations, a.solution.continuationSteps, ramps,
                        a.solution.residual / a.solution.loadScale, a.polishMoved,
                        a.polishStep);
            ASSERT_LT(a.polishStep, 1e-3 * a.shapeError);
            ASSERT_LT(a.solution.residual, 1e-8 * a.solution.loadScale);
            EXPECT_LT(a.tipAngleError, 1e-7);
            err.push_back(a.shapeError);
        }
        for (std::size_t i = 1; i < err.size(); ++i) {
            const double order = std::log2(err[i - 1] / err[i]);
            std::printf("  observed order k = %d -> %d: %.2f\n", 8 << (i - 1), 8 << i, order);
            EXPECT_GT(order, 2.5) << "theta = " << theta;
        }
    }
}

// The flutter boundary: the first two frequencies merge and a complex pair
// with Re lambda > 0 appears at the flutter load of the exact frequency
// equation (20.0510 = Beck's 20.05), within the mesh's error.
TEST(BeckColumn, FlutterAtTheLoadOfBeck) {
    const reference::BeckFlutter exact = reference::beckFlutter();
    std::printf("Beck's column, exact frequency equation: P_cr L^2/EI = %.6f, Omega_cr = "
                "%.6f (Beck 1952: 20.05)\n",
                exact.load, exact.frequency);
    // The exact equation's root is the published figure, to its digits.
    EXPECT_NEAR(exact.load, 20.05, 0.005);
    std::vector<double> errors;
    for (int n : {4, 8}) {
        const double Pcr = stabilityBoundary(15, 25, n, LoadFrame::Section);
        ASSERT_TRUE(std::isfinite(Pcr)) << "stable at 15, unstable at 25 expected";
        const double e = std::abs(Pcr / exact.load - 1);
        std::printf("n = %d: flutter boundary P L^2/EI = %.6f, relative error %.2e\n", n, Pcr, e);
        errors.push_back(e);
        // Just beyond it: a complex pair (Im lambda != 0) grows.
        const ModalAnalysis above = beckModes(Pcr * 1.01, n);
        const int m = above.leastStableMode();
        ASSERT_GE(m, 0);
        const Mode& u = above.modes()[m];
        std::printf("  at 1.01 P_cr: lambda = %.4f %+.4f i (exact Omega_cr %.4f)\n",
                    u.eigenvalue.real(), u.eigenvalue.imag(), exact.frequency);
        EXPECT_FALSE(u.isStable);
        EXPECT_FALSE(u.isReal);
        EXPECT_GT(u.eigenvalue.real(), 0);
        EXPECT_NEAR(u.eigenvalue.imag() / exact.frequency, 1, 0.02);
    }
    EXPECT_LT(errors.back(), 1e-3);
    EXPECT_LT(errors.back(), errors.front()); // converging with the mesh
}

// Below the boundary the first two frequencies approach each other (as the
// exact ones do), every mode undamped (Re lambda ~ 0), and close to it their
// gap closes as sqrt(P_cr - P), the mark of two frequencies merging: from
// 0.95 to 0.99 P_cr it shrinks by sqrt(5).
TEST(BeckColumn, FirstTwoFrequenciesApproachEachOtherBelowIt) {
    const reference::BeckFlutter exact = reference::beckFlutter();
    double previousGap = std::numeric_limits<double>::infinity(), gap95 = 0;
    for (double f : {0.0, 0.5, 0.8, 0.9, 0.95, 0.99}) {
        const double P = f * exact.load;
        const ModalAnalysis a = beckModes(P, 8);
        ASSERT_TRUE(a.isStable()) << a.stabilityReport();
        ASSERT_GE(a.modes().size(), 2u);
        const double w1 = a.modes()[0].naturalFrequency, w2 = a.modes()[1].naturalFrequency;
        double W1 = 0, W2 = 0;
        reference::beckFrequencies(P, W1, W2);
        std::printf("P = %.3f P_cr: omega_1 %.5f (exact %.5f), omega_2 %.5f (exact %.5f), gap "
                    "%.5f\n",
                    f, w1, W1, w2, W2, w2 - w1);
        EXPECT_NEAR(w1 / W1, 1, 1e-3);
        EXPECT_NEAR(w2 / W2, 1, 1e-3);
        EXPECT_LT(std::abs(a.modes()[0].eigenvalue.real()), 1e-6 * w1);
        EXPECT_LT(w2 - w1, previousGap);
        previousGap = w2 - w1;
        if (f == 0.95)
            gap95 = w2 - w1;
    }
    std::printf("gap at 0.95 P_cr over the gap at 0.99 P_cr: %.4f (sqrt(5) = %.4f)\n",
                gap95 / previousGap, std::sqrt(5.0));
    EXPECT_NEAR(gap95 / previousGap / std::sqrt(5.0), 1, 0.05);
}

// The same force dead (along -x_Ground) is conservative: the column
// diverges (a real eigenvalue through zero) at the Euler load pi^2/4, not
// flutter at 20.05. A follower whose turning were dropped would fail the
// tests above here.
TEST(BeckColumn, TheDeadForceDivergesAtTheEulerLoadInstead) {
    const double Pe = M_PI * M_PI / 4;
    const double Pcr = stabilityBoundary(2.0, 3.0, 8, LoadFrame::Ground);
    ASSERT_TRUE(std::isfinite(Pcr)) << "stable at 2, unstable at 3 expected";
    std::printf("dead compressive tip force: boundary %.6f (Euler %.6f)\n", Pcr, Pe);
    EXPECT_NEAR(Pcr / Pe, 1, 1e-4);
    const ModalAnalysis beyond = beckModes(1.05 * Pe, 8, LoadFrame::Ground);
    const Mode& u = beyond.modes()[beyond.leastStableMode()];
    EXPECT_TRUE(u.isReal);
    EXPECT_GT(u.eigenvalue.real(), 0);
    // The follower column is stable there.
    EXPECT_TRUE(beckModes(1.05 * Pe, 8, LoadFrame::Section).isStable());
}

namespace {

// The tip deflection's largest magnitude in each of @p windows windows of
// @p window s each, simulating from the straight column with a small tip
// velocity.
std::vector<double> simulateBeck(double P, int elements, double window, int windows) {
    BeckColumn b(P, elements, LoadFrame::Section);
    State s = b.c.system.realizeTopology();
    const int n = b.c.beam->getNumCoordinates();
    SimTK::Vector u(n, 0.0);
    u[n - 2] = 1e-4; // the tip's lateral velocity, m/s: a tip deflection of ~1e-5 L
    b.c.beam->setQDot(s, u);
    SimTK::RungeKuttaMersonIntegrator integ(b.c.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(b.c.system, integ);
    ts.initialize(s);
    std::vector<double> peaks;
    const int perWindow = 100;
    for (int w = 0; w < windows; ++w) {
        double peak = 0;
        for (int i = 1; i <= perWindow; ++i) {
            ts.stepTo(window * (w + double(i) / perWindow));
            peak = std::max(peak, std::abs(b.c.beam->getTipDeflection(ts.getState())));
        }
        peaks.push_back(peak);
    }
    return peaks;
}

} // namespace

// A small perturbation grows above the boundary, by the factor the modal
// analysis gives per period once the growing mode dominates, and does not
// grow below it. Windows of one period of the flutter mode, six of them
// (the growth stays within 1e-2 L: linear).
TEST(BeckColumn, SimulationGrowsAboveTheBoundaryAndNotBelow) {
    const double Pcr = reference::beckFlutter().load;
    const ModalAnalysis above = beckModes(1.05 * Pcr, 8);
    const std::complex<double> lambda = above.modes()[above.leastStableMode()].eigenvalue;
    const double period = 2 * M_PI / lambda.imag();
    const int windows = 6;
    const std::vector<double> up = simulateBeck(1.05 * Pcr, 8, period, windows);
    const std::vector<double> down = simulateBeck(0.95 * Pcr, 8, period, windows);
    const double perPeriod = up[windows - 1] / up[windows - 2];
    std::printf("1.05 P_cr: peak tip deflection per period");
    for (double p : up) std::printf(" %.3e", p);
    std::printf("\n  last period's growth x%.4f, modal analysis exp(Re lambda T) = x%.4f "
                "(lambda = %.4f %+.4f i)\n0.95 P_cr:",
                perPeriod, std::exp(lambda.real() * period), lambda.real(), lambda.imag());
    for (double p : down) std::printf(" %.3e", p);
    std::printf("\n");
    EXPECT_GT(up.back() / up.front(), 10);
    EXPECT_LT(up.back(), 1e-2);
    EXPECT_NEAR(std::log(perPeriod) / (lambda.real() * period), 1, 0.05);
    EXPECT_LT(down.back() / down.front(), 1.5);
}
