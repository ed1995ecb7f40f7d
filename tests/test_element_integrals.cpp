// Ladder step 1: element integrals against closed forms, symmetry, and the
// banded geometric matrices D0, D1 against the dense S-integral form of the
// paper, eqs (15) and (22), computed here independently of the production code.
#include "ModelSupport.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace flexbeam;

namespace {

// Independent Hermite cubic derivative on an element of length l, xi in [0,1]:
// order (v_a, psi_a, v_b, psi_b).
Eigen::Vector4d hermiteSlope(double xi, double l) {
    return {(-6 * xi + 6 * xi * xi) / l, 1 - 4 * xi + 3 * xi * xi, (6 * xi - 6 * xi * xi) / l,
            3 * xi * xi - 2 * xi};
}

// 4-point Gauss-Legendre on [0, 1] (exact to degree 7).
const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                      0.9305681557970263};
const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                      0.1739274225687269};

// Global transverse/slope DOFs of element e's 4 Hermite DOFs (no axial DOFs),
// -1 for the clamped node 0.
std::array<int, 4> bendingDofs(int e) {
    if (e == 0) return {-1, -1, 0, 1};
    return {2 * (e - 1), 2 * (e - 1) + 1, 2 * e, 2 * e + 1};
}

// int_0^xbar N2'^T N2' dx over element e (partial), as a dense global matrix.
Eigen::MatrixXd partialSlopeGram(int e, double l, double xbar, int n) {
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
    const auto dofs = bendingDofs(e);
    for (int g = 0; g < 4; ++g) {
        const Eigen::Vector4d d = hermiteSlope(gx[g] * xbar / l, l);
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                if (dofs[a] >= 0 && dofs[b] >= 0)
                    s(dofs[a], dofs[b]) += gw[g] * xbar * d[a] * d[b];
    }
    return s;
}

// Eq. (15): S(i, xbar) = int_0^xbar (element i) + sum_{j<i} int_0^{l_j}.
Eigen::MatrixXd S(int i, double xbar, const std::vector<double>& lengths, int n) {
    Eigen::MatrixXd s = partialSlopeGram(i, lengths[i], xbar, n);
    for (int j = 0; j < i; ++j) s += partialSlopeGram(j, lengths[j], lengths[j], n);
    return s;
}

struct DenseD {
    Eigen::MatrixXd d0, d1;
};

// Eq. (22) summed over elements, plus the tip mass terms m_t S(n, gamma) and
// m_t L_t S(n, gamma) of (A.1)/(A.4); dense, O(n^2) per element on purpose.
DenseD denseGeometric(const std::vector<double>& lengths, double rho, double mt, double Lt) {
    const int ne = int(lengths.size()), n = 2 * ne;
    DenseD r{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
    double xi = 0;
    int tipElement = ne - 1;
    double xTip = 0;
    for (int i = 0; i < ne; ++i) {
        for (int g = 0; g < 4; ++g) {
            const double xbar = gx[g] * lengths[i];
            const Eigen::MatrixXd s = S(i, xbar, lengths, n);
            r.d0 += gw[g] * lengths[i] * rho * s;
            r.d1 += gw[g] * lengths[i] * rho * (xi + xbar) * s;
        }
        if (Lt > xi && Lt <= xi + lengths[i] + 1e-15) {
            tipElement = i;
            xTip = xi;
        }
        xi += lengths[i];
    }
    if (mt > 0) {
        const Eigen::MatrixXd s = S(tipElement, Lt - xTip, lengths, n);
        r.d0 += mt * s;
        r.d1 += mt * Lt * s;
    }
    return r;
}

BeamModel makeModel(const std::vector<double>& lengths, double mt, double Lt, bool axial) {
    BeamOptions o;
    o.length = 0;
    for (double l : lengths) o.length += l;
    o.elementLengths = lengths;
    o.tipMass = mt;
    o.tipMassPosition = std::min(Lt, o.length);
    o.axialDofs = axial;
    return BeamModel(test::example2Section(), o);
}

} // namespace

TEST(ElementIntegrals, SingleElementMatricesMatchClosedForms) {
    // Two elements of length l: the second element's matrices appear intact
    // in the block of nodes 1 and 2 once element 1's contribution is removed,
    // so compare the full assembly with closed-form element matrices instead.
    const double l = 0.3, rho = test::example2Section().massPerLength;
    const double EI = test::example2Section().bendingStiffness;
    const double EA = test::example2Section().axialStiffness;
    const BeamModel m = makeModel({l, l}, 0, std::nan(""), true);
    // Closed forms (per element, DOFs u_a v_a psi_a u_b v_b psi_b).
    Eigen::Matrix4d mb, kb;
    mb << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156,
        -22 * l, -13 * l, -3 * l * l, -22 * l, 4 * l * l;
    mb *= rho * l / 420;
    kb << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l,
        6 * l, 2 * l * l, -6 * l, 4 * l * l;
    kb *= EI / (l * l * l);
    Eigen::Matrix2d ma, ka;
    ma << 2, 1, 1, 2;
    ma *= rho * l / 6;
    ka << 1, -1, -1, 1;
    ka *= EA / l;
    Eigen::Matrix<double, 2, 4> rb; // int rho N1^T N2 (R of eq. 23)
    rb << 7.0 / 20, l / 20, 3.0 / 20, -l / 30, 3.0 / 20, l / 30, 7.0 / 20, -l / 20;
    rb *= rho * l;
    // Assemble the closed forms for 2 elements (global order per node: u, v, psi).
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6, 6), K = M, R = M;
    for (int e = 0; e < 2; ++e) {
        int ax[2] = {e == 0 ? -1 : 3 * (e - 1), 3 * e};
        int bd[4] = {e == 0 ? -1 : 3 * (e - 1) + 1, e == 0 ? -1 : 3 * (e - 1) + 2, 3 * e + 1,
                     3 * e + 2};
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                if (bd[a] >= 0 && bd[b] >= 0) {
                    M(bd[a], bd[b]) += mb(a, b);
                    K(bd[a], bd[b]) += kb(a, b);
                }
        for (int a = 0; a < 2; ++a) {
            for (int b = 0; b < 2; ++b)
                if (ax[a] >= 0 && ax[b] >= 0) {
                    M(ax[a], ax[b]) += ma(a, b);
                    K(ax[a], ax[b]) += ka(a, b);
                }
            for (int b = 0; b < 4; ++b)
                if (ax[a] >= 0 && bd[b] >= 0) R(ax[a], bd[b]) += rb(a, b);
        }
    }
    EXPECT_LT((m.mass().toDense() - M).norm(), 1e-13 * M.norm());
    EXPECT_LT((m.stiffness().toDense() - K).norm(), 1e-10 * K.norm());
    EXPECT_LT((m.inertia().m12.toDense() - R).norm(), 1e-13 * R.norm());
    // U vectors (eq. 21) and the rigid moments.
    const double L = 2 * l;
    EXPECT_NEAR(m.inertia().mass, rho * L, 1e-14);
    EXPECT_NEAR(m.inertia().firstMoment, rho * L * L / 2, 1e-14);
    EXPECT_NEAR(m.inertia().secondMoment, rho * L * L * L / 3, 1e-14);
    Eigen::VectorXd u02(6), u12(6), u01(6), u11(6);
    // node 1 (x = l) gets contributions of both elements, node 2 (x = 2l) of one.
    u01 << rho * l, 0, 0, rho * l / 2, 0, 0;
    u02 << 0, rho * l, 0, 0, rho * l / 2, -rho * l * l / 12;
    // int rho x N: element 1 on [0,l] gives rho l^2 (xi-moments), element 2 shifts by l.
    u11 << rho * l * l / 3 + (l * rho * l / 2 + rho * l * l / 6), 0, 0,
        l * rho * l / 2 + rho * l * l / 3, 0, 0;
    u12 << 0, rho * l * l * 7 / 20 + (l * rho * l / 2 + rho * l * l * 3 / 20),
        -rho * l * l * l / 20 + (l * rho * l * l / 12 + rho * l * l * l / 30), 0,
        l * rho * l / 2 + rho * l * l * 7 / 20, -l * rho * l * l / 12 - rho * l * l * l / 20;
    EXPECT_LT((m.inertia().u01 - u01).norm(), 1e-14);
    EXPECT_LT((m.inertia().u02 - u02).norm(), 1e-14);
    EXPECT_LT((m.inertia().u11 - u11).norm(), 1e-14);
    EXPECT_LT((m.inertia().u12 - u12).norm(), 1e-14);
}

TEST(ElementIntegrals, AssembledOperatorsAreSymmetricAndDefinite) {
    const BeamModel m = makeModel({0.2, 0.5, 0.3, 0.8}, 0.09, 1.5, true);
    for (const BandMatrix* b : {&m.mass(), &m.stiffness(), &m.inertia().d0, &m.inertia().d1}) {
        const Eigen::MatrixXd d = b->toDense();
        EXPECT_LT((d - d.transpose()).norm(), 1e-12 * d.norm());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> em(m.mass().toDense());
    EXPECT_GT(em.eigenvalues().minCoeff(), 0.0);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ek(m.stiffness().toDense());
    EXPECT_GT(ek.eigenvalues().minCoeff(), 0.0);
    for (const BandMatrix* b : {&m.inertia().d0, &m.inertia().d1}) {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e(b->toDense());
        EXPECT_GT(e.eigenvalues().minCoeff(), -1e-12 * e.eigenvalues().maxCoeff());
    }
}

TEST(ElementIntegrals, BandedGeometricStiffnessEqualsDenseSIntegralForm) {
    const double rho = test::example2Section().massPerLength;
    struct Case {
        std::vector<double> lengths;
        double mt, Lt;
    };
    const std::vector<Case> cases = {
        {{1.8}, 0, 1.8},
        {{0.6, 0.6, 0.6}, 0.09, 1.8},
        {{0.2, 0.5, 0.3, 0.8}, 0.09, 1.8},
        {{0.3, 0.3, 0.3, 0.3, 0.3, 0.3}, 0.5, 1.05}, // tip mass inside element 4
        {{0.1, 0.4, 0.2, 0.6, 0.25, 0.25}, 0.2, 0.5}, // tip mass on a node
    };
    for (const Case& c : cases) {
        const BeamModel m = makeModel(c.lengths, c.mt, c.Lt, false);
        const DenseD d = denseGeometric(c.lengths, rho, c.mt, m.tipMassPosition());
        const Eigen::MatrixXd d0 = m.inertia().d0.toDense(), d1 = m.inertia().d1.toDense();
        EXPECT_LT((d0 - d.d0).norm(), 1e-12 * d.d0.norm()) << "n = " << c.lengths.size();
        EXPECT_LT((d1 - d.d1).norm(), 1e-12 * d.d1.norm()) << "n = " << c.lengths.size();
    }
}

TEST(ElementIntegrals, TraditionalLinearModelHasNoGeometricMatrices) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    o.model = DeformationModel::TLM;
    const BeamModel m(test::example2Section(), o);
    EXPECT_EQ(m.inertia().d0.size(), 0);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(m.numDofs(), 0.01);
    // No foreshortening: u1 = w1 = 0 without axial DOFs.
    EXPECT_EQ(m.displacement(q, 1.8)[0], 0.0);
}
