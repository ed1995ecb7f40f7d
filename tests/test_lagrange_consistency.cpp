// Every term of the equations for arbitrary 3-D frame motion, established
// without the derivation used by the production code:
//  - the second-order kinetic energy T2 is the expansion of the exact one
//    (direct quadrature of 1/2 int rho |v_P|^2 with the deformation field of
//    eqs (10)-(14) in both planes, plus the sections' rotational energy with
//    their exact rotation, the tip body and the attached bodies): the
//    difference is O(eps^3);
//  - the generalized momenta are the derivatives of T2 (finite differences);
//  - the q equations are Lagrange's, d/dt dT2/dqd - dT2/dq = -K q, and the
//    hub reaction is the Euler-Poincare rate of change of the momentum,
//    both by finite differences along a trajectory;
//  - quadratic drag at q = 0 reduces to the paper's matrices (42)-(45).
#include "NonUniformCases.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace flexbeam;

namespace {

struct Case {
    DeformationModel model;
    bool axial;
    double tipMass, tipPosition, tipInertia;
    int modes = 0;          // modal reduction: k (0: full FE model)
    double spinRate = 0;    // reference spin of the modal basis, rad/s
    bool bodies = false;    // two attached rigid bodies with general mass properties
    bool outOfPlane = false; // out-of-plane bending
    bool torsion = false;    // torsion
    bool rotary = false;     // section inertias j_y != j_z and a full tip inertia tensor
    bool bendingRotary = false; // the sections' inertia turns with the slopes too
    bool varying = false;    // every section property varies along x (a table with a step)
    bool exact = false;      // InertiaModel::ExactField instead of the second-order energy
};

// The same case with the exact field's kinetic energy.
Case exactField(Case c) {
    c.exact = true;
    return c;
}

// Attached bodies with every coupling: mass centre off the section in all
// three directions, a full inertia tensor; one inside an element, one at
// the tip.
std::vector<AttachedBody> generalBodies() {
    AttachedBody a;
    a.station = 0.7;
    a.mass = 0.4;
    a.massCenter = Eigen::Vector3d(0.05, -0.03, 0.02);
    a.inertia << 3e-3, 2e-4, -1e-4, 2e-4, 4e-3, 3e-4, -1e-4, 3e-4, 5e-3;
    AttachedBody b;
    b.station = 1.2;
    b.mass = 0.25;
    b.massCenter = Eigen::Vector3d(-0.02, 0.04, -0.03);
    b.inertia << 2e-3, -3e-4, 2e-4, -3e-4, 1e-3, -1e-4, 2e-4, -1e-4, 2.5e-3;
    return {a, b};
}

BeamModel makeModel(const Case& c) {
    BeamOptions o;
    o.length = 1.2;
    o.elementLengths = {0.2, 0.35, 0.25, 0.4};
    o.model = c.model;
    o.axialDofs = c.axial;
    o.outOfPlaneBending = c.outOfPlane;
    o.torsion = c.torsion;
    o.bendingRotaryInertia = c.bendingRotary;
    o.tipMass = c.tipMass;
    o.tipMassPosition = c.tipPosition;
    o.tipRotaryInertia = c.tipInertia;
    if (c.exact)
        o.inertia = InertiaModel::ExactField;
    if (c.rotary)
        o.tipInertia = {4e-3, 3e-3, 2e-3, 5e-4, -4e-4, 3e-4};
    if (c.modes > 0) {
        o.modal.enabled = true;
        o.modal.numModes = c.modes;
        o.modal.spinRate = c.spinRate;
        o.modal.spinRadius = 0.1;
    }
    BeamSection s;
    s.massPerLength = 0.7;
    s.axialStiffness = 2.0e3;
    s.bendingStiffness = 9.0;
    s.outOfPlaneBendingStiffness = 6.0;
    s.torsionalStiffness = 4.0;
    if (c.torsion || c.rotary)
        s.polarInertiaPerLength = 1.9e-3;
    if (c.rotary) {
        s.rotaryInertiaY = 1.5e-3;
        s.rotaryInertiaZ = 0.5e-3;
    }
    std::vector<AttachedBody> bodies = c.bodies ? generalBodies() : std::vector<AttachedBody>{};
    if (!c.varying)
        return BeamModel(s, o, bodies);
    // Every property varies, linearly between stations inside elements
    // (nodes at 0.2, 0.55, 0.8) and with a step at 0.7 m.
    auto scaled = [&s](double fm, double fk) { return test::scaledSection(s, fm, fk); };
    const SectionProfile table = SectionProfile::table(
        {0.0, 0.3, 0.7, 0.7, 1.2},
        {scaled(1.6, 2.0), scaled(1.2, 1.5), scaled(0.9, 0.8), scaled(0.5, 0.4),
         scaled(0.3, 0.2)});
    return BeamModel(table, o, bodies);
}

const double gxs[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
const double gws[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                       0.4786286704993665, 0.2369268850561891};

// The section rotation, built independently of the production code: bend by
// the in-plane slope about z, then by the out-of-plane slope about -y, then
// twist about the section's own axis.
Eigen::Matrix3d sectionRotation(double psi, double chi, double phi) {
    return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(-chi, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

// Exact kinetic energy of the field p = (x + w1 + w_c, w2, w3) with sections
// turned by sectionRotation(w2', w3', phi) (no truncation): centroid line
// density, section rotational inertia diag(j_x, j_y, j_z), tip mass, tip body
// and attached rigid bodies. Angular velocities of the sections come from
// finite differences of their rotation, [omega_rel]x = dR/dt R^T.
double exactKineticEnergy(const BeamModel& m, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd, const FrameMotion& V) {
    const bool ccm = m.options().model == DeformationModel::CCM;
    // The section at x (varying or not).
    auto rhoAt = [&m](double x) { return m.sectionAt(x).massPerLength; };
    auto jAt = [&m](double x) {
        const BeamSection s = m.sectionAt(x);
        return Eigen::Vector3d(s.polarInertiaPerLength, s.rotaryInertiaY, s.rotaryInertiaZ);
    };
    auto field = [&](double x, const Eigen::VectorXd& qq) {
        const ElementShape s = m.shapeAt(x);
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        for (int k = 0; k < 2; ++k)
            if (s.idx1[k] >= 0)
                w[0] += s.n1[k] * qq[s.idx1[k]];
        for (int k = 0; k < 4; ++k) {
            if (s.idx2[k] >= 0)
                w[1] += s.n2[k] * qq[s.idx2[k]];
            if (s.idx3[k] >= 0)
                w[2] += s.n2[k] * qq[s.idx3[k]];
        }
        return w;
    };
    // (psi, chi, phi) at x for coordinates qq.
    auto angles = [&](double x, const Eigen::VectorXd& qq) {
        const ElementShape s = m.shapeAt(x);
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        for (int k = 0; k < 4; ++k) {
            if (s.idx2[k] >= 0)
                a[0] += s.dn2[k] * qq[s.idx2[k]];
            if (s.idx3[k] >= 0)
                a[1] += s.dn2[k] * qq[s.idx3[k]];
        }
        for (int k = 0; k < 2; ++k)
            if (s.idx4[k] >= 0)
                a[2] += s.n1[k] * qq[s.idx4[k]];
        return a;
    };
    // w_c(x) and its rate, integrated exactly (Gauss) from 0 to x.
    auto foreshortening = [&](double x) {
        double wc = 0, wcd = 0;
        if (!ccm) return std::pair<double, double>(0, 0);
        const auto& nodes = m.nodes();
        for (std::size_t e = 0; e + 1 < nodes.size() && nodes[e] < x; ++e) {
            const double a = nodes[e], b = std::min(nodes[e + 1], x), h = (b - a) / 2;
            for (int g = 0; g < 5; ++g) {
                const double xg = a + h * (1 + gxs[g]);
                const Eigen::Vector3d sl = angles(xg, q), sld = angles(xg, qd);
                wc -= 0.5 * h * gws[g] * (sl[0] * sl[0] + sl[1] * sl[1]);
                wcd -= h * gws[g] * (sl[0] * sld[0] + sl[1] * sld[1]);
            }
        }
        return std::pair<double, double>(wc, wcd);
    };
    // Pose and velocity of the section at x: position, velocity, rotation and
    // absolute angular velocity, in F.
    struct Section {
        Eigen::Vector3d p, v, w, wtwist;
        Eigen::Matrix3d R, Rtwist;
    };
    auto section = [&](double x) {
        const auto [wc, wcd] = foreshortening(x);
        Section S;
        S.p = Eigen::Vector3d(x + wc, 0, 0) + field(x, q);
        S.v = V.velocity + V.omega.cross(S.p) + Eigen::Vector3d(wcd, 0, 0) + field(x, qd);
        auto rot = [&](const Eigen::VectorXd& qq) {
            const Eigen::Vector3d a = angles(x, qq);
            return sectionRotation(a[0], a[1], a[2]);
        };
        S.R = rot(q);
        const double h = 1e-6;
        const Eigen::Matrix3d W = (rot(q + h * qd) - rot(q - h * qd)) / (2 * h) * S.R.transpose();
        S.w = V.omega + Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
        // The twist alone (the sections' own inertia without rotary inertia in
        // bending).
        const double phi = angles(x, q)[2], phid = angles(x, qd)[2];
        S.Rtwist = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
        S.wtwist = V.omega + Eigen::Vector3d(phid, 0, 0);
        return S;
    };
    double T = 0;
    // The integration intervals: the nodes and the section's stations.
    std::vector<double> nodes = m.nodes();
    for (double b : m.profile().breaks())
        nodes.push_back(b);
    std::sort(nodes.begin(), nodes.end());
    for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
        // 8 sub-intervals of 5 Gauss points: converged far below the O(eps^3)
        // differences this test looks at.
        for (int sub = 0; sub < 8; ++sub) {
            const double a = nodes[e] + (nodes[e + 1] - nodes[e]) * sub / 8.0;
            const double b = nodes[e] + (nodes[e + 1] - nodes[e]) * (sub + 1) / 8.0;
            const double h = (b - a) / 2;
            for (int g = 0; g < 5; ++g) {
                const double xg = a + h * (1 + gxs[g]);
                const Section S = section(xg);
                const double rho = rhoAt(xg);
                const Eigen::Vector3d jS = jAt(xg);
                const Eigen::Matrix3d& Rs = m.options().bendingRotaryInertia ? S.R : S.Rtwist;
                const Eigen::Vector3d& ws = m.options().bendingRotaryInertia ? S.w : S.wtwist;
                T += 0.5 * h * gws[g] *
                     (rho * S.v.squaredNorm() +
                      ws.dot(Rs * jS.asDiagonal() * Rs.transpose() * ws));
            }
        }
    }
    const Section tip = section(m.tipMassPosition());
    if (m.options().tipMass > 0)
        T += 0.5 * m.options().tipMass * tip.v.squaredNorm();
    const TipInertia& J = m.options().tipInertia;
    Eigen::Matrix3d Jt;
    Jt << J.xx, J.xy, J.xz, J.xy, J.yy, J.yz, J.xz, J.yz, J.zz + m.options().tipRotaryInertia;
    T += 0.5 * tip.w.dot(tip.R * Jt * tip.R.transpose() * tip.w);
    // Attached rigid bodies: 1/2 V_B^T M V_B with the section frame's exact
    // pose (origin at the deformed centroid, turned with the section).
    for (const AttachedBody& b : m.attachedBodies()) {
        const Section S = section(b.station);
        const Eigen::Vector3d c = S.R * b.massCenter; // mass centre from S, in F
        const Eigen::Matrix3d Ic = S.R * b.inertia * S.R.transpose();
        const Eigen::Vector3d vC = S.v + S.w.cross(c);
        T += 0.5 * b.mass * vC.squaredNorm() + 0.5 * S.w.dot(Ic * S.w);
    }
    return T;
}

Eigen::VectorXd randomVector(int n, double scale, unsigned seed) {
    std::srand(seed);
    return scale * Eigen::VectorXd::Random(n);
}

FrameMotion someMotion() {
    FrameMotion V;
    V.omega = Eigen::Vector3d(0.7, -1.1, 2.3);
    V.velocity = Eigen::Vector3d(0.4, -0.2, 0.3);
    return V;
}

class Consistency : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(Consistency, SecondOrderKineticEnergyIsTheExpansionOfTheExactOne) {
    const BeamModel m = makeModel(GetParam());
    const int n = m.numCoordinates();
    // Generalized coordinates scaled so that the FE deformation is O(0.2).
    const double scale = m.isReduced() ? 0.2 / m.modalBasis().cwiseAbs().maxCoeff() : 0.2;
    const Eigen::VectorXd q = randomVector(n, scale, 1), qd = randomVector(n, 2.5 * scale, 2);
    const FrameMotion V = someMotion();
    double previous = 0;
    for (double eps : {0.005, 0.0025, 0.00125}) {
        const double t2 = m.kineticEnergy(eps * q, eps * qd, V);
        const double te = exactKineticEnergy(m, m.toFE(eps * q), m.toFE(eps * qd), V);
        const double diff = std::abs(t2 - te);
        const Case& c = GetParam();
        if (c.exact) {
            // The exact field's energy is the exact one (quadrature and the
            // reference's differenced angular velocities aside).
            EXPECT_LT(diff, 1e-10 * te) << "eps = " << eps;
        } else if (previous > 0) {
            // Third order: halving eps divides the difference by ~8 (2^3; the
            // quartic terms are negligible at these amplitudes). The TLM's
            // field is linear, so its energy is exactly quadratic, unless
            // rigid bodies turn with the slope (their rotation is not linear).
            if (c.model == DeformationModel::CCM || c.bodies || c.torsion || c.rotary) {
                EXPECT_GT(previous / diff, 7.0) << "eps = " << eps;
                EXPECT_LT(previous / diff, 9.0) << "eps = " << eps;
            } else {
                EXPECT_LT(diff, 1e-12 * te);
            }
        }
        previous = diff;
    }
    // At zero deformation both are the rigid-body energy.
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    EXPECT_NEAR(m.kineticEnergy(z, z, V),
                exactKineticEnergy(m, Eigen::VectorXd::Zero(m.numDofs()),
                                   Eigen::VectorXd::Zero(m.numDofs()), V),
                1e-12);
}

TEST_P(Consistency, MomentaAreDerivativesOfTheKineticEnergy) {
    const BeamModel m = makeModel(GetParam());
    const int n = m.numCoordinates();
    const Eigen::VectorXd q = randomVector(n, 0.05, 3), qd = randomVector(n, 0.3, 4);
    const FrameMotion V = someMotion();
    const auto [pq, P] = m.generalizedMomentum(q, qd, V);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd a = qd, b = qd;
        a[j] += h;
        b[j] -= h;
        const double fd = (m.kineticEnergy(q, a, V) - m.kineticEnergy(q, b, V)) / (2 * h);
        EXPECT_NEAR(pq[j], fd, 1e-7 * (1 + std::abs(fd)));
    }
    for (int j = 0; j < 6; ++j) {
        FrameMotion a = V, b = V;
        (j < 3 ? a.omega[j] : a.velocity[j - 3]) += h;
        (j < 3 ? b.omega[j] : b.velocity[j - 3]) -= h;
        const double fd = (m.kineticEnergy(q, qd, a) - m.kineticEnergy(q, qd, b)) / (2 * h);
        EXPECT_NEAR(P[j], fd, 1e-7 * (1 + std::abs(fd)));
    }
}

TEST_P(Consistency, EquationsAreLagrangeAndEulerPoincareOfTheSecondOrderEnergy) {
    const BeamModel m = makeModel(GetParam());
    const int n = m.numCoordinates();
    const Eigen::VectorXd q = randomVector(n, 0.05, 5), qd = randomVector(n, 0.3, 6);
    const Eigen::VectorXd qdd = randomVector(n, 2.0, 7);
    const FrameMotion V = someMotion();
    const Eigen::Vector3d alpha(0.5, 0.8, -1.2), a(0.3, -0.6, 0.9);
    Vector6d A;
    A << alpha, a; // no gravity
    // Rate of change of V's components in F: (alpha, a - omega x v).
    FrameMotion Vdot;
    Vdot.omega = alpha;
    Vdot.velocity = a - V.omega.cross(V.velocity);

    auto along = [&](double e) {
        FrameMotion Ve;
        Ve.omega = V.omega + e * Vdot.omega;
        Ve.velocity = V.velocity + e * Vdot.velocity;
        return m.generalizedMomentum(q + e * qd + 0.5 * e * e * qdd, qd + e * qdd, Ve);
    };
    const double e = 1e-4;
    const auto [pqp, Pp] = along(e);
    const auto [pqm, Pm] = along(-e);
    const Eigen::VectorXd dpq = (pqp - pqm) / (2 * e);
    const Vector6d dP = (Pp - Pm) / (2 * e);
    Eigen::VectorXd dTdq(n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qa = q, qb = q;
        qa[j] += h;
        qb[j] -= h;
        dTdq[j] = (m.kineticEnergy(qa, qd, V) - m.kineticEnergy(qb, qd, V)) / (2 * h);
    }
    const BeamDynamics d = m.evaluate(q, qd, V);
    const Eigen::VectorXd qddModel = d.accelerations(A);
    // q equations: d/dt dT/dqd - dT/dq = M (qdd - qdd(A)) - K q.
    const Eigen::VectorXd lhs = dpq - dTdq;
    // M(q) from the momenta at rest (constant for the second-order energy).
    Eigen::MatrixXd Mq(n, n);
    for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd ej = Eigen::VectorXd::Unit(n, j);
        Mq.col(j) = m.generalizedMomentum(q, ej, FrameMotion{}).first;
        if (!GetParam().exact)
            EXPECT_LT((Mq.col(j) - m.multiplyByMass(ej)).norm(), 1e-12 * (1 + Mq.col(j).norm()));
    }
    const Eigen::VectorXd rhs = Mq * (qdd - qddModel) - m.multiplyByStiffness(q);
    EXPECT_LT((lhs - rhs).norm(), 1e-6 * (1 + rhs.norm())) << "lhs " << lhs.transpose()
                                                           << "\nrhs " << rhs.transpose();
    // Hub: dH/dt + w x H + v x P = -W, dP/dt + w x P = -F, with qdd arbitrary.
    const auto [pq0, P0] = m.generalizedMomentum(q, qd, V);
    const Eigen::Vector3d H = P0.head<3>(), L = P0.tail<3>();
    Vector6d reaction;
    reaction.head<3>() = dP.head<3>() + V.omega.cross(H) + V.velocity.cross(L);
    reaction.tail<3>() = dP.tail<3>() + V.omega.cross(L);
    const Eigen::Matrix<double, Eigen::Dynamic, 6> E = m.couplingColumns(q);
    Vector6d expected = -(d.W0 + d.Lambda * A);
    expected += E.transpose() * (qdd - qddModel);
    EXPECT_LT((reaction - expected).norm(), 1e-6 * (1 + expected.norm()))
        << "reaction " << reaction.transpose() << "\nexpected " << expected.transpose();
}

INSTANTIATE_TEST_SUITE_P(
    Models, Consistency,
    ::testing::Values(Case{DeformationModel::CCM, false, 0, std::nan(""), 0},
                      Case{DeformationModel::CCM, true, 0, std::nan(""), 0},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002},
                      Case{DeformationModel::CCM, false, 0.3, 1.2, 0.002},
                      Case{DeformationModel::TLM, false, 0.3, 1.2, 0},
                      Case{DeformationModel::TLM, true, 0.3, 0.9, 0.002},
                      // Modally reduced: 4 non-rotating modes; 3 modes spinning at 5 rad/s.
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 4, 0.0},
                      Case{DeformationModel::CCM, false, 0.3, 1.2, 0.002, 3, 5.0},
                      Case{DeformationModel::TLM, true, 0.3, 1.2, 0.0, 4, 0.0},
                      // Attached rigid bodies with every coupling (FE and modal).
                      Case{DeformationModel::CCM, false, 0, std::nan(""), 0, 0, 0, true},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, true},
                      Case{DeformationModel::TLM, true, 0, std::nan(""), 0, 0, 0, true},
                      Case{DeformationModel::CCM, true, 0, std::nan(""), 0, 5, 0.0, true},
                      Case{DeformationModel::TLM, false, 0, std::nan(""), 0, 3, 0.0, true},
                      // 3-D: out-of-plane bending, torsion, both; with section rotary
                      // inertia, a full tip inertia, bodies and modal reduction.
                      Case{DeformationModel::CCM, false, 0, std::nan(""), 0, 0, 0, false, true},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0, 0, 0, false, false, true},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, false, true,
                           true},
                      Case{DeformationModel::CCM, false, 0.3, 1.2, 0.002, 0, 0, false, true,
                           true, true},
                      Case{DeformationModel::TLM, true, 0.3, 0.9, 0, 0, 0, false, true, true,
                           true},
                      Case{DeformationModel::CCM, true, 0, std::nan(""), 0, 0, 0, true, true,
                           true, true},
                      Case{DeformationModel::TLM, false, 0, std::nan(""), 0, 0, 0, true, true,
                           true},
                      Case{DeformationModel::CCM, false, 0.3, 1.2, 0, 6, 0.0, true, true, true,
                           true},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 5, 4.0, false, true,
                           true, true},
                      // The sections' inertia turning with the slopes too (Rayleigh).
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, false, true,
                           true, true, true},
                      Case{DeformationModel::TLM, false, 0, std::nan(""), 0, 0, 0, true, true,
                           false, true, true},
                      Case{DeformationModel::CCM, false, 0, std::nan(""), 0, 4, 0.0, true,
                           true, true, true, true},
                      // Every section property varying along x (a table with a step
                      // inside an element): each family, FE and modal, CCM and TLM.
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, false, false,
                           false, false, false, true},
                      Case{DeformationModel::TLM, true, 0.3, 1.2, 0, 0, 0, false, false, false,
                           false, false, true},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, true, true, true,
                           true, true, true},
                      Case{DeformationModel::TLM, false, 0, std::nan(""), 0, 0, 0, true, true,
                           true, true, false, true},
                      Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 5, 4.0, false, true,
                           true, true, true, true}));

TEST(QuadraticDrag, AtZeroDeformationMatchesPaperMatrices42To45) {
    // Planar spin theta_dot about the hub axis, F at radius rA, no axial DOFs:
    // generalized drag forces -(beta2 |theta_dot| / rho) [Cb1 Cb2; Cb3 Cb4].
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 5;
    o.quadraticDrag = 0.7;
    const BeamSection s = test::example2Section();
    const BeamModel drag(s, o);
    o.quadraticDrag = 0;
    const BeamModel none(s, o);
    const int n = drag.numDofs();
    const double rA = 0.121, td = -2.3, rho = s.massPerLength;
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = randomVector(n, 0.4, 9);
    FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, td);
    V.velocity = Eigen::Vector3d(0, td * rA, 0);
    const BeamDynamics dd = drag.evaluate(q, qd, V), d0 = none.evaluate(q, qd, V);
    const Eigen::VectorXd Qq = drag.mass() * Eigen::VectorXd(dd.qdd0 - d0.qdd0);
    const Eigen::Matrix<double, Eigen::Dynamic, 6> E = drag.couplingColumns(q);
    Vector6d W = dd.W0 - d0.W0;
    W += E.transpose() * (dd.qdd0 - d0.qdd0);
    const double Qtheta = W[2] + rA * W[4]; // moment about the hub axis

    // Paper's matrices by independent quadrature (eqs 43-45).
    const double L = 1.8;
    const double cb1 = rho * (std::pow(rA + L, 4) - std::pow(rA, 4)) / 4;
    Eigen::VectorXd cb2 = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd cb4 = rA * drag.mass().toDense();
    const auto& nodes = drag.nodes();
    for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
        const double a = nodes[e], h = (nodes[e + 1] - a) / 2;
        for (int g = 0; g < 5; ++g) {
            const double x = a + h * (1 + gxs[g]), w = h * gws[g];
            const ElementShape sh = drag.shapeAt(x);
            for (int i = 0; i < 4; ++i) {
                if (sh.idx2[i] < 0) continue;
                cb2[sh.idx2[i]] += w * rho * (rA + x) * (rA + x) * sh.n2[i];
                for (int j = 0; j < 4; ++j)
                    if (sh.idx2[j] >= 0)
                        cb4(sh.idx2[i], sh.idx2[j]) += w * rho * x * sh.n2[i] * sh.n2[j];
            }
        }
    }
    const double c = 0.7 * std::abs(td) / rho;
    const double QthetaPaper = -c * (cb1 * td + cb2.dot(qd));
    const Eigen::VectorXd QqPaper = -c * (cb2 * td + cb4 * qd);
    EXPECT_NEAR(Qtheta, QthetaPaper, 1e-10 * std::abs(QthetaPaper));
    EXPECT_LT((Qq - QqPaper).norm(), 1e-10 * QqPaper.norm());
}

// The exact field's energy (InertiaModel::ExactField) through the same
// checks: its energy is the exact one, its momenta and equations are the
// derivatives of it. Every family of terms: CCM and TLM, axial DOFs, tip mass
// and body, modal reduction, attached bodies, 3-D with section inertia
// (turning with the twist, and with the slopes), varying sections.
INSTANTIATE_TEST_SUITE_P(
    ExactField, Consistency,
    ::testing::Values(exactField(Case{DeformationModel::CCM, false, 0, std::nan(""), 0}),
                      exactField(Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002}),
                      exactField(Case{DeformationModel::TLM, true, 0.3, 0.9, 0.002}),
                      exactField(Case{DeformationModel::CCM, false, 0.3, 1.2, 0.002, 3, 5.0}),
                      exactField(Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, true}),
                      exactField(Case{DeformationModel::CCM, true, 0, std::nan(""), 0, 5, 0.0,
                                      true}),
                      exactField(Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, false,
                                      true, true}),
                      exactField(Case{DeformationModel::CCM, false, 0.3, 1.2, 0.002, 0, 0,
                                      false, true, true, true}),
                      exactField(Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, false,
                                      true, true, true, true}),
                      exactField(Case{DeformationModel::TLM, false, 0, std::nan(""), 0, 0, 0,
                                      true, true, false, true, true}),
                      exactField(Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 0, 0, true,
                                      true, true, true, true, true}),
                      exactField(Case{DeformationModel::CCM, true, 0.3, 0.9, 0.002, 5, 4.0,
                                      false, true, true, true, true, true})));
