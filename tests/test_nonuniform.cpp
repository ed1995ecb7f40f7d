// Non-uniform beams (SectionProfile.h) against independent references:
//  - a table of equal rows is the uniform beam (operators and a history);
//  - a stepped beam's frequencies against the closed-form frequency
//    equation of the two-segment beam, with the observed order of
//    convergence, the step on a node and inside an element;
//  - a depth-tapered cantilever (rho A ~ 1 - c x/L, EI ~ (1 - c x/L)^3):
//    the static tip deflection in closed form, and the first three
//    frequencies, still and spinning (flap and lead-lag, lambda = 5 and 10),
//    against a shooting solution of the differential equation;
//  - section loads: N(x) of a spinning tapered beam against the centrifugal
//    integral, M(x) under a tip load by both methods.
#include "NonUniformCases.h"
#include "TestSupport.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace flexbeam;
using Dof = BeamMesh::Dof;

using test::observedOrder;
using test::scaledSection;

namespace {

const Eigen::VectorXd zeros(int n) {
    return Eigen::VectorXd::Zero(n);
}

BeamOptions options(double L, int n) {
    return test::beamOptions(L, n);
}

double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).norm() / std::max(1e-300, b.norm());
}

} // namespace

TEST(NonUniform, TableOfEqualRowsIsTheUniformBeam) {
    const BeamSection s = test::nonUniformRootSection();
    BeamOptions o = options(1.8, 5);
    o.axialDofs = o.outOfPlaneBending = o.torsion = o.bendingRotaryInertia = true;
    o.tipMass = 0.2;
    o.linearDrag = 0.05;
    o.rayleighMass = 0.3;
    o.rayleighStiffness = 1e-3;
    // Stations inside elements and a (trivial) step at 1.0 m.
    const SectionProfile table =
        SectionProfile::table({0.0, 0.5, 1.0, 1.0, 1.8}, {s, s, s, s, s});
    EXPECT_FALSE(table.isUniform());
    EXPECT_EQ(table.breaks(), (std::vector<double>{0.5, 1.0}));
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
        o.model = model;
        const BeamModel u(s, o), t(table, o);
        EXPECT_LT(relativeDifference(t.mass().toDense(), u.mass().toDense()), 1e-14);
        EXPECT_LT(relativeDifference(t.stiffness().toDense(), u.stiffness().toDense()),
                  1e-14);
        const int n = u.numCoordinates();
        std::srand(3);
        const Eigen::VectorXd q = 0.02 * Eigen::VectorXd::Random(n),
                              qd = 0.1 * Eigen::VectorXd::Random(n);
        FrameMotion V;
        V.omega = Eigen::Vector3d(0.3, -0.7, 2.1);
        V.velocity = Eigen::Vector3d(0.2, 0.4, -0.1);
        Vector6d A;
        A << 0.5, -0.2, 1.1, 0.3, -9.81, 0.4;
        const Eigen::VectorXd au = u.evaluate(q, qd, V).accelerations(A),
                              at = t.evaluate(q, qd, V).accelerations(A);
        EXPECT_LT((at - au).norm(), 1e-12 * au.norm());
        EXPECT_LT(relativeDifference(t.couplingColumns(q), u.couplingColumns(q)), 1e-13);
        EXPECT_NEAR(t.kineticEnergy(q, qd, V), u.kineticEnergy(q, qd, V),
                    1e-13 * u.kineticEnergy(q, qd, V));
        const SectionLoads lu = u.sectionLoads(0.7, q, qd, zeros(n), V, A),
                           lt = t.sectionLoads(0.7, q, qd, zeros(n), V, A);
        EXPECT_NEAR(lt.Mz, lu.Mz, 1e-12 * std::abs(lu.Mz));
        EXPECT_NEAR(lt.N, lu.N, 1e-12 * std::abs(lu.N));
    }
}

TEST(NonUniform, TableOfEqualRowsSimulatesTheUniformBeam) {
    // A pinned hub released spinning with the beam bent, one beam uniform,
    // one a table of equal rows: the same history.
    const BeamSection s = test::example1Section();
    BeamOptions o = options(0.5, 4);
    o.tipMass = 0.01;
    const SectionProfile table =
        SectionProfile::table({0.0, 0.21, 0.21, 0.5}, {s, s, s, s});
    std::vector<double> tips[2];
    for (int k = 0; k < 2; ++k) {
        test::PinnedHubModel m(7.845e-4, 0.05, k == 0 ? SectionProfile(s) : table, o);
        tips[k] = test::runPinnedHub(m, 3.0, 0.004, 1e-9, 0.01, 20).tip;
    }
    double scale = 0, diff = 0;
    for (std::size_t i = 0; i < tips[0].size(); ++i) {
        scale = std::max(scale, std::abs(tips[0][i]));
        diff = std::max(diff, std::abs(tips[1][i] - tips[0][i]));
    }
    EXPECT_GT(scale, 1e-4);
    EXPECT_LT(diff, 1e-9 * scale);
}

namespace {

// FE frequencies of a stepped case on n equal elements.
Eigen::VectorXd steppedFe(const test::SteppedCase& c, int n) {
    return BeamModel(c.profile(), options(c.L, n)).naturalFrequencies();
}

} // namespace

TEST(NonUniform, SteppedBeamFrequenciesMatchTheClosedFormFrequencyEquation) {
    const test::SteppedCase c;
    const std::vector<double> ref = c.reference();
    // The closed form is what it claims: a uniform "stepped" beam gives the
    // classical roots beta L = 1.8751, 4.6941, 7.8548.
    {
        const BeamSection& s = c.root;
        const std::vector<double> u =
            reference::steppedFrequencies({{0.3, s.bendingStiffness, s.massPerLength},
                                           {0.7, s.bendingStiffness, s.massPerLength}},
                                          3);
        const double beta[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(
                u[k], beta[k] * beta[k] * std::sqrt(s.bendingStiffness / s.massPerLength),
                1e-10 * u[k]);
    }
    // The step on a node (n even): fourth order, as for a uniform beam.
    std::vector<std::array<double, 3>> err;
    for (int n : {4, 8, 16, 32}) {
        const Eigen::VectorXd w = steppedFe(c, n);
        std::array<double, 3> e{};
        for (int k = 0; k < 3; ++k) {
            e[k] = (w[k] - ref[k]) / ref[k];
            EXPECT_GT(e[k], -1e-12) << "Galerkin frequencies are upper bounds, n = " << n;
        }
        std::printf("stepped n = %2d: rel errors %.3e %.3e %.3e\n", n, e[0], e[1], e[2]);
        err.push_back(e);
    }
    const std::array<double, 3> uniform16 = test::uniformBeamErrors(16);
    for (int k = 0; k < 3; ++k) {
        // Within a small factor of the uniform beam's error on the same mesh
        // (a wrong mass or stiffness integral would be off by far more).
        EXPECT_LT(err[2][k], 4 * uniform16[k]) << "n = 16, mode " << k + 1;
        std::printf("stepped mode %d: error / uniform beam's error at n = 16: %.2f\n",
                    k + 1, err[2][k] / uniform16[k]);
        const double p = observedOrder(err[2][k], err[3][k], 2.0);
        EXPECT_GT(p, 3.7) << "mode " << k + 1;
        EXPECT_LT(p, 4.3) << "mode " << k + 1;
    }
}

TEST(NonUniform,
     AStepInsideAnElementConvergesAtFirstOrderAndAGradedMeshRestoresTheFourth) {
    // The step integrated exactly inside an element: the element's cubic
    // cannot follow the jump of the curvature at the step (M is continuous,
    // EI jumps), so the energy error of that element is O(h) and so is the
    // frequencies' error. A mesh with a node at the step
    // (SectionProfile::meshFollowingBreaks) has the uniform beam's fourth
    // order.
    test::SteppedCase c;
    c.a = 0.53; // inside an element for n = 5, 10, 20, 40 (at 0.65, 0.3, 0.6, 0.2 of it)
    const std::vector<double> ref = c.reference();
    std::vector<double> inside, graded;
    for (int n : {5, 10, 20, 40}) {
        Eigen::VectorXd w = steppedFe(c, n);
        inside.push_back((w[0] - ref[0]) / ref[0]);
        BeamOptions o = options(c.L, n);
        o.elementLengths = c.profile().meshFollowingBreaks(c.L, n);
        ASSERT_EQ(int(o.elementLengths.size()), n);
        w = BeamModel(c.profile(), o).naturalFrequencies();
        graded.push_back((w[0] - ref[0]) / ref[0]);
        EXPECT_GT(inside.back(), 0);
        EXPECT_GT(graded.back(), 0);
        std::printf("step inside, n = %2d: mode 1 rel error %.3e; graded mesh %.3e\n", n,
                    inside.back(), graded.back());
    }
    // First order on average over the refinements (the step's place in its
    // element changes with n, so single ratios scatter).
    const double pInside = observedOrder(inside[0], inside[3], 8.0);
    EXPECT_GT(pInside, 0.7);
    EXPECT_LT(pInside, 1.5);
    const double pGraded = observedOrder(graded[2], graded[3], 2.0);
    EXPECT_GT(pGraded, 3.7);
    EXPECT_LT(pGraded, 4.3);
    EXPECT_LT(graded[3], 0.01 * inside[3]);
}

TEST(NonUniform, MeshFollowingBreaksPutsANodeAtEveryBreak) {
    const BeamSection s = test::example1Section();
    const SectionProfile p = SectionProfile::table(
        {0.0, 0.1, 0.1, 0.7, 1.0}, {s, s, scaledSection(s, 0.5, 0.5), s, s});
    for (int n : {3, 4, 7, 10, 33}) {
        const std::vector<double> h = p.meshFollowingBreaks(1.0, n);
        ASSERT_EQ(int(h.size()), n);
        double x = 0, sum = 0;
        std::vector<double> nodes{0.0};
        for (double e : h) {
            EXPECT_GT(e, 0);
            x += e;
            sum += e;
            nodes.push_back(x);
        }
        EXPECT_NEAR(sum, 1.0, 1e-14);
        for (double b : {0.1, 0.7}) {
            double nearest = 1;
            for (double xn : nodes)
                nearest = std::min(nearest, std::abs(xn - b));
            EXPECT_LT(nearest, 1e-14) << n << " " << b;
        }
    }
    EXPECT_THROW(p.meshFollowingBreaks(1.0, 2), std::invalid_argument);
    EXPECT_EQ(SectionProfile(s).meshFollowingBreaks(2.0, 4),
              (std::vector<double>(4, 0.5)));
}

TEST(NonUniform, TaperedCantileverTipDeflectionMatchesTheClosedForm) {
    // w(L) = P int_0^L (L - x)^2 / EI(x) dx in closed form (NonUniformCases.h).
    test::TaperCase t;
    const double P = 0.3, L = t.L, EI0 = t.root.bendingStiffness;
    const double exact = t.tipDeflection(P);
    std::vector<double> err, tip;
    for (int n : {4, 8, 16, 32}) {
        const BeamModel m(t.profile(), options(L, n));
        Eigen::VectorXd f = zeros(m.numDofs());
        f[m.dofIndex(n, Dof::Transverse)] = P;
        const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(f);
        tip.push_back(q[m.dofIndex(n, Dof::Transverse)]);
        err.push_back(std::abs(tip.back() - exact) / exact);
        std::printf("taper static n = %2d: tip %.12e (exact %.12e), rel error %.2e\n", n,
                    q[m.dofIndex(n, Dof::Transverse)], exact, err.back());
    }
    // Fourth order, and the Richardson extrapolation of n = 16 and 32 lands
    // on the closed form far closer than either: the FE converges to it.
    for (int i = 2; i < 4; ++i) {
        const double p = observedOrder(err[i - 1], err[i], 2.0);
        EXPECT_GT(p, 3.7) << i;
        EXPECT_LT(p, 4.3) << i;
    }
    EXPECT_LT(std::abs((16 * tip[3] - tip[2]) / 15 - exact), 0.05 * err[3] * exact);
    // The uniform beam (c -> 0) is the classical P L^3 / (3 EI) (a check of
    // the closed form above, evaluated at a small c).
    t.c = 1e-4;
    EXPECT_NEAR(t.tipDeflection(P), P * L * L * L / (3 * EI0),
                1e-3 * P * L * L * L / (3 * EI0));
}

TEST(NonUniform, TaperedCantileverFrequenciesMatchTheShootingSolutionStillAndSpinning) {
    const test::TaperCase t;
    BeamOptions o = options(t.L, 16);
    o.outOfPlaneBending = true;
    for (double lambda : {0.0, 5.0, 10.0})
        for (bool flap : {true, false}) {
            // The yardstick: the uniform beam's error on the same mesh at
            // the same nondimensional spin.
            const std::array<double, 3> uniform16 =
                test::uniformSpinningBeamErrors(16, lambda, flap);
            const reference::NonUniformCantilever r = t.shooting(flap, lambda);
            const std::vector<double> ref = r.frequencies(3);
            std::array<double, 3> errs{};
            for (int n : {8, 16}) {
                o.numElements = n;
                const BeamModel m(t.profile(), o);
                const Eigen::VectorXd w =
                    test::spinningFrequencies(m, r.spin, r.hubRadius, flap);
                for (int k = 0; k < 3; ++k) {
                    const double e = (w[k] - ref[k]) / ref[k];
                    if (n == 16) {
                        EXPECT_LT(std::abs(e), 4 * uniform16[k])
                            << (flap ? "flap" : "lag") << " lambda " << lambda << " mode "
                            << k + 1;
                        const double p =
                            observedOrder(std::abs(errs[k]), std::abs(e), 2.0);
                        EXPECT_GT(p, 3.5) << (flap ? "flap" : "lag") << " lambda "
                                          << lambda << " mode " << k + 1;
                        std::printf(
                            "taper %s lambda %4.1f mode %d: %.6f rad/s ref %.6f, rel "
                            "error %.2e (uniform beam %.2e), order %.2f\n",
                            flap ? "flap" : "lag ", lambda, k + 1, w[k], ref[k], e,
                            uniform16[k], p);
                    }
                    errs[k] = e;
                }
            }
        }
}

TEST(NonUniform, SpinningTaperedBeamAxialForceIsTheCentrifugalIntegral) {
    // N(x) = Omega^2 int_x^L rho(s) (r + s) ds + m_t Omega^2 (r + L) with
    // rho = rho0 (1 - c s / L), by force summation, for CCM and TLM, planar
    // and 3-D, with a linearly tapered table (not a function).
    const double L = 1.8, r = 0.3, Omega = 4.0, mt = 0.25, c = 0.6;
    const BeamSection s = test::nonUniformRootSection();
    const SectionProfile table =
        SectionProfile::table({0.0, 0.7, L}, {s, scaledSection(s, 1 - c * 0.7 / L, 1.0),
                                              scaledSection(s, 1 - c, 1.0)});
    const double rho0 = s.massPerLength;
    auto G = [&](double x) { // int (1 - c s/L)(r + s) ds
        return r * x + x * x / 2 - c / L * (r * x * x / 2 + x * x * x / 3);
    };
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM})
        for (bool threeD : {false, true}) {
            BeamOptions o = options(L, 7);
            o.model = model;
            o.outOfPlaneBending = o.torsion = o.axialDofs = threeD;
            o.tipMass = mt;
            const BeamModel m(table, o);
            FrameMotion V;
            V.omega = Eigen::Vector3d(0, 0, Omega);
            V.velocity = Eigen::Vector3d(0, Omega * r, 0);
            Vector6d A = Vector6d::Zero();
            A[3] = -Omega * Omega * r;
            const int nc = m.numCoordinates();
            for (double x : {0.0, 0.25, 0.7, 0.9, 1.3, L}) {
                const SectionLoads l =
                    m.sectionLoads(x, zeros(nc), zeros(nc), zeros(nc), V, A);
                const double exact =
                    rho0 * Omega * Omega * (G(L) - G(x)) + mt * Omega * Omega * (r + L);
                EXPECT_NEAR(l.N, exact, 1e-12 * exact) << x;
                EXPECT_NEAR(l.Mz, 0, 1e-12 * exact);
                EXPECT_NEAR(l.Vy, 0, 1e-12 * exact);
            }
        }
}

TEST(NonUniform, TipLoadOnATaperedBeamGivesALinearMomentByBothMethods) {
    const test::TaperCase t;
    const double L = t.L, P = 0.7;
    AttachedBody port;
    port.station = L;
    port.mass = 1e-6;
    Vector6d W = Vector6d::Zero();
    W[4] = P;
    const std::vector<Vector6d> ports{W};
    std::vector<double> errM, errV;
    for (int n : {4, 8, 16, 32}) {
        const BeamModel m(t.profile(), options(L, n), {port});
        const int nc = m.numCoordinates();
        // Force summation at rest: exact whatever the section.
        for (double x : {0.0, 0.3, 0.95, 1.4, L}) {
            const SectionLoads l = m.sectionLoads(x, zeros(nc), zeros(nc), zeros(nc), {},
                                                  Vector6d::Zero(), ports);
            EXPECT_NEAR(l.Mz, P * (L - x), 1e-13) << x;
            EXPECT_NEAR(l.Vy, P, 1e-13) << x;
        }
        // Displacement method at the static solution, with EI(x) and the
        // shear -(EI w'')': its largest error over the beam (9 points per
        // element) converges to P (L - x) and P at the orders of the FE
        // curvature (2) and of its derivative (1).
        const BeamDynamics d = m.evaluate(zeros(nc), zeros(nc), {});
        const Eigen::VectorXd f = m.multiplyByMass(Eigen::VectorXd(d.ports[0].Z * W));
        const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(f);
        double eM = 0, eV = 0;
        for (int e = 0; e < n; ++e)
            for (int k = 0; k <= 8; ++k) {
                const double x = std::min(L, L * (e + k / 8.0) / n);
                const SectionLoads l = m.elasticSectionLoads(q, x);
                eM = std::max(eM, std::abs(l.Mz - P * (L - x)) / (P * L));
                eV = std::max(eV, std::abs(l.Vy - P) / P);
            }
        errM.push_back(eM);
        errV.push_back(eV);
        std::printf(
            "taper tip load n = %2d: displacement method max error M %.2e, V %.2e\n", n,
            eM, eV);
    }
    for (int i = 2; i < 4; ++i) { // n = 4 is not yet asymptotic
        EXPECT_GT(observedOrder(errM[i - 1], errM[i], 2.0), 1.8) << i;
        EXPECT_GT(observedOrder(errV[i - 1], errV[i], 2.0), 0.9) << i;
    }
}

TEST(NonUniform, FloatingFramePiecesTakeTheirSliceOfTheTable) {
    // A beam split into three floating frames: each piece's operators are
    // those of a beam built from its part of the table alone.
    const double L = 1.8;
    const BeamSection s = test::nonUniformRootSection();
    const SectionProfile table =
        SectionProfile::table({0.0, 0.5, 1.1, 1.1, L},
                              {s, scaledSection(s, 0.8, 0.6), scaledSection(s, 0.6, 0.4),
                               scaledSection(s, 0.3, 0.2), scaledSection(s, 0.25, 0.1)});
    BeamOptions o = options(L, 6);
    o.floatingFrames = 3;
    const test::PinnedHubModel m(1.0, 0.0, table, o);
    const Beam& beam = *m.beam;
    ASSERT_EQ(beam.getNumPieces(), 3);
    for (int i = 0; i < 3; ++i) {
        const Beam piece = beam.getPiece(i);
        const double a = beam.getPieceStart(i), len = piece.getLength();
        BeamOptions po = options(len, 2);
        const SectionProfile part = SectionProfile::function(
            len, [&table, a](double x) { return table.at(a + x); },
            i < 2 ? std::vector<double>{0.5} : std::vector<double>{});
        const BeamModel alone(part, po);
        EXPECT_LT(relativeDifference(piece.getModel().stiffness().toDense(),
                                     alone.stiffness().toDense()),
                  1e-13)
            << i;
        EXPECT_LT(
            relativeDifference(piece.getModel().mass().toDense(), alone.mass().toDense()),
            1e-13)
            << i;
    }
}
