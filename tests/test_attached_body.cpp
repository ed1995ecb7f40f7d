// Rigid bodies attached to a section of the beam (AttachedBody.h), in the
// physics core without Simbody:
//  - a point mass with an axisymmetric inertia diag(Jx, Jx, Jz) gives exactly
//    the equations of the tip mass of appendix A (an independent code path,
//    checked against the paper's dense equations elsewhere) plus the constant
//    rotational inertia diag(Jx, Jx, 0);
//  - the port algebra: the section Jacobian is the derivative of the section
//    pose, a port wrench acts through it (statics: P L^3 / 3 EI), the port
//    acceleration is the time derivative of the section velocity, and the
//    port responses are reciprocal (R_j = P_j^T, C symmetric).
// The Lagrange consistency of every term of a general body (offset mass
// centre, full inertia) is in test_lagrange_consistency.cpp.
#include "ModelSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;

namespace {

struct IdentityCase {
    DeformationModel model;
    bool axial;
    double station; // m, on a beam of 1.2 m
    int modes;      // 0: FE
    const char* name;
};

BeamOptions identityOptions(const IdentityCase& c) {
    BeamOptions o;
    o.length = 1.2;
    o.elementLengths = {0.2, 0.35, 0.25, 0.4};
    o.model = c.model;
    o.axialDofs = c.axial;
    o.rayleighMass = 0.05;
    o.linearDrag = 0.2;
    if (c.modes > 0) {
        o.modal.enabled = true;
        o.modal.numModes = c.modes;
    }
    return o;
}

BeamSection identitySection() {
    BeamSection s;
    s.massPerLength = 0.7;
    s.axialStiffness = 2.0e3;
    s.bendingStiffness = 9.0;
    return s;
}

FrameMotion tumbling() {
    FrameMotion V;
    V.omega = Eigen::Vector3d(0.7, -1.1, 2.3);
    V.velocity = Eigen::Vector3d(0.4, -0.2, 0.3);
    return V;
}

Eigen::VectorXd randomVector(int n, double scale, unsigned seed) {
    std::srand(seed);
    return scale * Eigen::VectorXd::Random(n);
}

double relDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).norm() / std::max(1e-300, b.norm());
}

class Identity : public ::testing::TestWithParam<IdentityCase> {};

} // namespace

TEST_P(Identity, PointMassWithAxisymmetricInertiaIsTheTipMassOfAppendixA) {
    const IdentityCase c = GetParam();
    const double m = 0.3, Jx = 0.004, Jz = 0.006;
    BeamOptions tipOptions = identityOptions(c);
    tipOptions.tipMass = m;
    tipOptions.tipMassPosition = c.station;
    tipOptions.tipRotaryInertia = Jz;
    const BeamModel tip(identitySection(), tipOptions);
    AttachedBody body;
    body.station = c.station;
    body.mass = m;
    body.inertia = Eigen::Vector3d(Jx, Jx, Jz).asDiagonal();
    const BeamModel carried(identitySection(), identityOptions(c), {body});

    const int n = tip.numCoordinates();
    ASSERT_EQ(n, carried.numCoordinates());
    const double scale =
        tip.isReduced() ? 0.1 / tip.modalBasis().cwiseAbs().maxCoeff() : 0.1;
    const Eigen::VectorXd q = randomVector(n, scale, 11),
                          qd = randomVector(n, 3 * scale, 12);
    const FrameMotion V = tumbling();
    const BeamDynamics a = tip.evaluate(q, qd, V), b = carried.evaluate(q, qd, V);

    // The constant rotational inertia diag(Jx, Jx, 0) about the mass centre:
    // a rigid-body term of the hub reaction only.
    Matrix6d delta = Matrix6d::Zero();
    delta.block<3, 3>(0, 0) = Eigen::Vector3d(Jx, Jx, 0).asDiagonal();
    Vector6d gyro = Vector6d::Zero();
    gyro.head<3>() = V.omega.cross(delta.block<3, 3>(0, 0) * V.omega);

    EXPECT_LT(relDiff(b.qdd0, a.qdd0), 1e-12);
    EXPECT_LT(relDiff(b.Y, a.Y), 1e-12);
    EXPECT_LT(relDiff(b.Lambda, a.Lambda - delta), 1e-12);
    EXPECT_LT(relDiff(b.W0, a.W0 - gyro), 1e-12);
    EXPECT_NEAR(carried.kineticEnergy(q, qd, V),
                tip.kineticEnergy(q, qd, V) + 0.5 * V.spatial().dot(delta * V.spatial()),
                1e-13 * tip.kineticEnergy(q, qd, V));
    EXPECT_LT(relDiff(carried.firstMassMoment(q), tip.firstMassMoment(q)), 1e-13);
    EXPECT_DOUBLE_EQ(carried.totalMass(), tip.totalMass());
    // The modal basis (modes with the carried inertia at the station) too.
    if (c.modes > 0)
        EXPECT_LT(relDiff(carried.modalBasis(), tip.modalBasis()), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Identity,
    ::testing::Values(
        IdentityCase{DeformationModel::CCM, false, 1.2, 0, "CCM_tip"},
        IdentityCase{DeformationModel::CCM, true, 1.2, 0, "CCM_axial_tip"},
        IdentityCase{DeformationModel::CCM, false, 0.7, 0, "CCM_midElement"},
        IdentityCase{DeformationModel::CCM, true, 0.55, 0, "CCM_axial_node"},
        IdentityCase{DeformationModel::TLM, false, 1.2, 0, "TLM_tip"},
        IdentityCase{DeformationModel::TLM, true, 0.7, 0, "TLM_axial_midElement"},
        IdentityCase{DeformationModel::CCM, false, 1.2, 3, "CCM_modal3"},
        IdentityCase{DeformationModel::TLM, true, 0.7, 4, "TLM_axial_modal4"}),
    [](const ::testing::TestParamInfo<IdentityCase>& i) {
        return std::string(i.param.name);
    });

namespace {

// A general body: mass centre off the section in all three directions, a full
// inertia tensor, at an interior station.
AttachedBody generalBody(double station) {
    AttachedBody b;
    b.station = station;
    b.mass = 0.4;
    b.massCenter = Eigen::Vector3d(0.05, -0.03, 0.02);
    Eigen::Matrix3d I;
    I << 3e-3, 2e-4, -1e-4, 2e-4, 4e-3, 3e-4, -1e-4, 3e-4, 5e-3;
    b.inertia = I;
    return b;
}

BeamModel portModel(DeformationModel model, bool axial, int modes = 0) {
    IdentityCase c{model, axial, 0, modes, ""};
    return BeamModel(identitySection(), identityOptions(c),
                     {generalBody(0.7), generalBody(1.2)});
}

} // namespace

// The angular velocity omega of a rotation R(t): [omega]x = dR/dt R^T, from
// R(t +- h).
Eigen::Vector3d angularRate(const Eigen::Matrix3d& Rp, const Eigen::Matrix3d& Rm,
                            const Eigen::Matrix3d& R, double h) {
    const Eigen::Matrix3d W = (Rp - Rm) / (2 * h) * R.transpose();
    return {0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1))};
}

TEST(Ports, SectionVelocityIsTheDerivativeOfTheSectionPose) {
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
        const BeamModel m = portModel(model, true);
        const int n = m.numCoordinates();
        const Eigen::VectorXd q = randomVector(n, 0.1, 21), qd = randomVector(n, 0.5, 22);
        for (int j = 0; j < m.numAttachedBodies(); ++j) {
            const double h = 1e-6;
            const SectionMotion p = m.sectionMotion(q + h * qd, qd, j);
            const SectionMotion mns = m.sectionMotion(q - h * qd, qd, j);
            const SectionMotion s = m.sectionMotion(q, qd, j);
            EXPECT_LT((s.velocity - (p.position - mns.position) / (2 * h)).norm(),
                      1e-8 * s.velocity.norm());
            EXPECT_LT((s.angularVelocity - angularRate(p.rotation, mns.rotation, s.rotation, h))
                          .norm(),
                      1e-8 * s.angularVelocity.norm());
            // Exact for the field: the section's position is the displacement
            // of the material point at the station, its rotation the section's.
            const double x = m.attachedBodies()[j].station;
            const Eigen::Vector3d u = m.displacement(q, x);
            EXPECT_LT((s.position - (Eigen::Vector3d(x, 0, 0) + u)).norm(), 1e-14);
            EXPECT_LT((s.rotation - m.sectionRotation(q, x)).norm(), 1e-14);
            // A planar beam turns its sections about z only.
            EXPECT_NEAR(std::atan2(s.rotation(1, 0), s.rotation(0, 0)), m.slope(q, x), 1e-14);
            EXPECT_EQ(s.rotation(2, 2), 1.0);
        }
    }
}

TEST(Ports, PortWrenchActsThroughTheSectionJacobian) {
    // M Z_j W = J_j^T W with J_j the derivative of the section pose (finite
    // differences), for every wrench component; out-of-plane components do
    // not load the deformation of a planar beam.
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM})
        for (int modes : {0, 4}) {
            const BeamModel m = portModel(model, true, modes);
            const int n = m.numCoordinates();
            const Eigen::VectorXd q = randomVector(n, 0.1 / (modes ? 3.0 : 1.0), 23);
            const Eigen::VectorXd qd = randomVector(n, 0.4, 24);
            const BeamDynamics d = m.evaluate(q, qd, tumbling());
            for (int j = 0; j < m.numAttachedBodies(); ++j) {
                Eigen::MatrixXd Jfd(6, n); // rows: rotation (in F), position
                const SectionMotion s0 = m.sectionMotion(q, qd, j);
                for (int i = 0; i < n; ++i) {
                    Eigen::VectorXd a = q, b = q;
                    a[i] += 1e-6;
                    b[i] -= 1e-6;
                    const SectionMotion sa = m.sectionMotion(a, qd, j);
                    const SectionMotion sb = m.sectionMotion(b, qd, j);
                    Jfd.block<3, 1>(0, i) = angularRate(sa.rotation, sb.rotation, s0.rotation, 1e-6);
                    Jfd.block<3, 1>(3, i) = (sa.position - sb.position) / 2e-6;
                }
                const Eigen::MatrixXd MZ = [&] {
                    Eigen::MatrixXd r(n, 6);
                    for (int c = 0; c < 6; ++c)
                        r.col(c) = m.multiplyByMass(Eigen::VectorXd(d.ports[j].Z.col(c)));
                    return r;
                }();
                EXPECT_LT((MZ - Jfd.transpose()).norm(), 1e-7 * Jfd.norm());
                for (int c : {0, 1, 5})
                    EXPECT_EQ(MZ.col(c).norm(), 0.0);
            }
        }
}

TEST(Ports, TipForceThroughAPortGivesTheCantileverDeflection) {
    // Statics through the port: K q = J^T W at q = 0 with a transverse force P
    // at the tip gives w(L) = P L^3 / 3 EI and psi(L) = P L^2 / 2 EI exactly.
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 5;
    AttachedBody body;
    body.station = 1.8;
    body.mass = 0.1;
    const BeamModel m(test::example2Section(), o, {body});
    const int n = m.numDofs();
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    const BeamDynamics d = m.evaluate(z, z, FrameMotion());
    const double P = 0.7, EI = m.section().bendingStiffness, L = 1.8;
    Vector6d W = Vector6d::Zero();
    W[4] = P;
    const Eigen::VectorXd load = m.multiplyByMass(Eigen::VectorXd(d.ports[0].Z * W));
    const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(load);
    EXPECT_NEAR(m.displacement(q, L)[1], P * L * L * L / (3 * EI), 1e-12);
    EXPECT_NEAR(m.slope(q, L), P * L * L / (2 * EI), 1e-12);
}

TEST(Ports, PortAccelerationIsTheRateOfTheSectionVelocity) {
    // Along a trajectory with the model's own qdd (port wrenches applied), the
    // absolute spatial velocity of S in F's axes, V_S = (omega + omega_rel;
    // v + omega x p_S + pd_S), changes at the rate A_S - (omega x omega_S;
    // omega x v_S) that the ports report.
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
        const BeamModel m = portModel(model, true);
        const int n = m.numCoordinates();
        const Eigen::VectorXd q = randomVector(n, 0.1, 31), qd = randomVector(n, 0.5, 32);
        const FrameMotion V = tumbling();
        Vector6d A;
        A << 0.5, 0.8, -1.2, 0.3, -0.6, 0.9;
        // Port wrenches of the size of the bodies' weight (~4 N, ~0.4 N m).
        const std::vector<Vector6d> W = {Vector6d::Constant(0.3),
                                         Vector6d::LinSpaced(6, -4, 4)};
        const BeamDynamics d = m.evaluate(q, qd, V);
        const Eigen::VectorXd qdd = d.accelerations(A, W);
        FrameMotion Vdot;
        Vdot.omega = A.head<3>();
        Vdot.velocity = A.tail<3>() - V.omega.cross(V.velocity);
        auto sectionVelocity = [&](double e, int j) {
            FrameMotion Ve;
            Ve.omega = V.omega + e * Vdot.omega;
            Ve.velocity = V.velocity + e * Vdot.velocity;
            const SectionMotion s =
                m.sectionMotion(q + e * qd + 0.5 * e * e * qdd, qd + e * qdd, j);
            Vector6d VS;
            VS.head<3>() = Ve.omega + s.angularVelocity;
            VS.tail<3>() = Ve.velocity + Ve.omega.cross(s.position) + s.velocity;
            return VS;
        };
        for (int j = 0; j < m.numAttachedBodies(); ++j) {
            // Fourth-order central difference: the trajectory is polynomial but
            // fast (qdd ~ 1e4), so the second-order one leaves ~1e-3.
            const double e = 1e-5;
            const Vector6d rate =
                (8 * (sectionVelocity(e, j) - sectionVelocity(-e, j)) -
                 (sectionVelocity(2 * e, j) - sectionVelocity(-2 * e, j))) /
                (12 * e);
            const Vector6d VS = sectionVelocity(0, j);
            Vector6d AS = d.ports[j].a0 + d.ports[j].P * A;
            for (int k = 0; k < m.numAttachedBodies(); ++k)
                AS += d.C.block<6, 6>(6 * j, 6 * k) * W[k];
            Vector6d expected = AS;
            expected.head<3>() -= V.omega.cross(VS.head<3>());
            expected.tail<3>() -= V.omega.cross(VS.tail<3>());
            EXPECT_LT((rate - expected).norm(), 1e-7 * (1 + expected.norm()))
                << "rate " << rate.transpose() << "\nexpected " << expected.transpose();
        }
    }
}

TEST(Ports, ResponsesAreReciprocal) {
    for (int modes : {0, 3}) {
        const BeamModel m = portModel(DeformationModel::CCM, true, modes);
        const int n = m.numCoordinates();
        const Eigen::VectorXd q = randomVector(n, 0.05, 41),
                              qd = randomVector(n, 0.4, 42);
        const BeamDynamics d = m.evaluate(q, qd, tumbling());
        for (const PortDynamics& p : d.ports)
            EXPECT_LT((p.R - p.P.transpose()).norm(), 1e-12 * p.P.norm());
        EXPECT_LT((d.C - d.C.transpose()).norm(), 1e-12 * d.C.norm());
        // Minus the condensed inertia is symmetric too.
        EXPECT_LT((d.Lambda - d.Lambda.transpose()).norm(), 1e-12 * d.Lambda.norm());
    }
}

TEST(AttachedBodyInput, BadBodiesAreRejectedWithTheRule) {
    BeamOptions o;
    o.length = 1.0;
    o.numElements = 2;
    const BeamSection s = identitySection();
    auto expectRejected = [&](AttachedBody b, const std::string& what) {
        try {
            BeamModel(s, o, {b});
            ADD_FAILURE() << "accepted " << what;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    AttachedBody ok;
    ok.station = 1.0;
    ok.mass = 1.0;
    AttachedBody b = ok;
    b.station = 1.5;
    expectRejected(b, "AttachedBody[0].station must lie in [0, L]");
    b = ok;
    b.station = -0.1;
    expectRejected(b, "AttachedBody[0].station must lie in [0, L]");
    b = ok;
    b.mass = 0;
    expectRejected(b, "AttachedBody[0].mass must be positive");
    b = ok;
    b.inertia(0, 1) = 1e-3;
    expectRejected(b, "must be a finite symmetric matrix");
    b = ok;
    b.inertia = Eigen::Vector3d(1e-3, -1e-3, 1e-3).asDiagonal();
    expectRejected(b, "must be positive semi-definite");
    b = ok;
    b.massCenter.x() = std::nan("");
    expectRejected(b, "massCenter (norm) must be finite");
    EXPECT_NO_THROW(BeamModel(s, o, {ok}));
}
