// The 3-D beam in the physics core (no Simbody): out-of-plane bending and
// torsion against closed forms and an independent solution of the rotating
// cantilever's differential equation.
//  - element integrals of the new DOF families against the in-plane and
//    axial ones they must equal (scaled) and against the single-element
//    closed forms; the banded geometric stiffness of both planes against the
//    dense S-integral form;
//  - statics: tip forces in both planes (P L^3 / 3 EI_z, P L^3 / 3 EI_y),
//    tip moments, a tip torque (T L / GJ) and a skew load combining them;
//  - frequencies: clamped-free bending in both planes, torsion
//    ((2k - 1) pi / 2 sqrt(GJ / rho I_p) / L, second-order convergence of
//    the linear elements), torsion with a tip inertia;
//  - rotating: flapwise frequencies against Wright et al. (1982) and the
//    shooting solution (hub radius, tip mass), lead-lag = flap - Omega^2,
//    the TLM without flap stiffening, the propeller moment on the twist;
//  - a 3-D beam loaded in its plane reproduces the planar beam and its
//    out-of-plane DOFs stay zero;
//  - bad input for every new parameter.
#include "ModelSupport.h"
#include "reference/ClosedForms.h"
#include "reference/RotatingCantilever.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace flexbeam;

namespace {

using Dof = BeamMesh::Dof;

BeamSection section3d() {
    BeamSection s;
    s.massPerLength = 0.7;
    s.axialStiffness = 2.0e3;
    s.bendingStiffness = 9.0;
    s.outOfPlaneBendingStiffness = 4.0;
    s.torsionalStiffness = 3.0;
    s.polarInertiaPerLength = 2e-3;
    return s;
}

BeamOptions options3d(std::vector<double> lengths, bool axial = true) {
    BeamOptions o;
    o.elementLengths = std::move(lengths);
    o.length = 0;
    for (double l : o.elementLengths)
        o.length += l;
    o.axialDofs = axial;
    o.outOfPlaneBending = true;
    o.torsion = true;
    return o;
}

// The submatrix of @p a on the DOFs @p rows x @p cols.
Eigen::MatrixXd sub(const Eigen::MatrixXd& a, const std::vector<int>& rows,
                    const std::vector<int>& cols) {
    Eigen::MatrixXd r(rows.size(), cols.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < cols.size(); ++j)
            r(i, j) = a(rows[i], cols[j]);
    return r;
}

// The FE indices of a family's DOFs, node by node.
std::vector<int> dofsOf(const BeamModel& m, std::initializer_list<Dof> kinds) {
    std::vector<int> r;
    for (int node = 1; node <= m.numElements(); ++node)
        for (Dof d : kinds)
            r.push_back(m.dofIndex(node, d));
    return r;
}

// Lowest frequencies^2 of (K, M) on the DOFs @p dofs only.
Eigen::VectorXd frequenciesSquared(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                                   const std::vector<int>& dofs) {
    const Eigen::MatrixXd k = sub(K, dofs, dofs), mm = sub(M, dofs, dofs);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (k + k.transpose()),
                                                                 mm);
    return es.eigenvalues();
}

} // namespace

TEST(Beam3dIntegrals, NewFamiliesAreTheInPlaneAndAxialOperatorsScaled) {
    // Out-of-plane bending uses the in-plane Hermite functions (mass rho,
    // stiffness EI_y), torsion the axial linear ones (inertia rho I_p,
    // stiffness GJ); the families do not couple in M or K.
    const BeamModel m(section3d(), options3d({0.2, 0.35, 0.25, 0.4}));
    const Eigen::MatrixXd M = m.mass().toDense(), K = m.stiffness().toDense();
    const auto inPlane = dofsOf(m, {Dof::Transverse, Dof::Slope});
    const auto outOfPlane = dofsOf(m, {Dof::OutOfPlane, Dof::OutOfPlaneSlope});
    const auto axial = dofsOf(m, {Dof::Axial}), twist = dofsOf(m, {Dof::Twist});
    const BeamSection s = section3d();
    const Eigen::MatrixXd Mv = sub(M, inPlane, inPlane), Kv = sub(K, inPlane, inPlane);
    EXPECT_LT((sub(M, outOfPlane, outOfPlane) - Mv).norm(), 1e-14 * Mv.norm());
    EXPECT_LT((sub(K, outOfPlane, outOfPlane) -
               (s.outOfPlaneBendingStiffness / s.bendingStiffness) * Kv)
                  .norm(),
              1e-12 * Kv.norm());
    const Eigen::MatrixXd Ma = sub(M, axial, axial), Ka = sub(K, axial, axial);
    EXPECT_LT((sub(M, twist, twist) - (s.polarInertiaPerLength / s.massPerLength) * Ma).norm(),
              1e-14 * Ma.norm());
    EXPECT_LT((sub(K, twist, twist) - (s.torsionalStiffness / s.axialStiffness) * Ka).norm(),
              1e-12 * Ka.norm());
    for (const auto* a : {&axial, &inPlane, &outOfPlane, &twist})
        for (const auto* b : {&axial, &inPlane, &outOfPlane, &twist})
            if (a != b) {
                EXPECT_EQ(sub(M, *a, *b).norm(), 0.0);
                EXPECT_EQ(sub(K, *a, *b).norm(), 0.0);
            }
}

TEST(Beam3dIntegrals, SingleElementMatchesTheClosedForms) {
    // One element of length l: at the free node the out-of-plane (w3, chi)
    // block is rho l / 420 [156, -22 l; -22 l, 4 l^2] and EI_y / l^3 [12, -6 l;
    // -6 l, 4 l^2]; the twist is rho I_p l / 3 and GJ / l.
    const double l = 0.8;
    const BeamModel m(section3d(), options3d({l}, false));
    const BeamSection s = section3d();
    const Eigen::MatrixXd M = m.mass().toDense(), K = m.stiffness().toDense();
    const std::vector<int> w = {m.dofIndex(1, Dof::OutOfPlane),
                                m.dofIndex(1, Dof::OutOfPlaneSlope)};
    Eigen::Matrix2d Mw, Kw;
    Mw << 156, -22 * l, -22 * l, 4 * l * l;
    Mw *= s.massPerLength * l / 420;
    Kw << 12, -6 * l, -6 * l, 4 * l * l;
    Kw *= s.outOfPlaneBendingStiffness / (l * l * l);
    EXPECT_LT((sub(M, w, w) - Mw).norm(), 1e-14 * Mw.norm());
    EXPECT_LT((sub(K, w, w) - Kw).norm(), 1e-12 * Kw.norm());
    const int p = m.dofIndex(1, Dof::Twist);
    EXPECT_NEAR(M(p, p), s.polarInertiaPerLength * l / 3, 1e-16);
    EXPECT_NEAR(K(p, p), s.torsionalStiffness / l, 1e-13);
}

TEST(Beam3dIntegrals, BandedGeometricStiffnessOfBothPlanesEqualsDenseSIntegralForm) {
    // D0 = int rho S(x) dx + m_t S(L_t), D1 = int rho x S(x) dx + m_t L_t S(L_t),
    // S(x) = int_0^x (N2'^T N2' + N3'^T N3'), by nested quadrature on dense
    // matrices (no swapped integration order).
    const double rho = section3d().massPerLength;
    for (double Lt : {0.9, 1.2}) {
        BeamOptions o = options3d({0.2, 0.35, 0.25, 0.4});
        o.tipMass = 0.3;
        o.tipMassPosition = Lt;
        const BeamModel m(section3d(), o);
        const int n = m.numDofs();
        const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                              0.5384693101056831, 0.9061798459386640};
        const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                              0.4786286704993665, 0.2369268850561891};
        const std::vector<double>& nodes = m.nodes();
        // S(x), element by element (5-point Gauss: exact for the degree-4
        // integrand).
        auto Sdense = [&](double x) {
            Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
            for (std::size_t e = 0; e + 1 < nodes.size() && nodes[e] < x; ++e) {
                const double a = nodes[e], b = std::min(nodes[e + 1], x), h = 0.5 * (b - a);
                for (int g = 0; g < 5; ++g) {
                    const ElementShape sh = m.shapeAt(a + h * (1 + gx[g]));
                    Eigen::VectorXd d2 = Eigen::VectorXd::Zero(n), d3 = d2;
                    for (int i = 0; i < 4; ++i) {
                        if (sh.idx2[i] >= 0) d2[sh.idx2[i]] += sh.dn2[i];
                        if (sh.idx3[i] >= 0) d3[sh.idx3[i]] += sh.dn2[i];
                    }
                    S += h * gw[g] * (d2 * d2.transpose() + d3 * d3.transpose());
                }
            }
            return S;
        };
        Eigen::MatrixXd D0 = 0.3 * Sdense(Lt), D1 = 0.3 * Lt * Sdense(Lt);
        // Outer integral element by element: the integrand is polynomial of
        // degree <= 6 there, which the 5-point rule integrates exactly.
        for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
            const double a = nodes[e], h = 0.5 * (nodes[e + 1] - a);
            for (int g = 0; g < 5; ++g) {
                const double x = a + h * (1 + gx[g]), w = h * gw[g] * rho;
                const Eigen::MatrixXd S = Sdense(x);
                D0 += w * S;
                D1 += w * x * S;
            }
        }
        EXPECT_LT((m.inertia().d0.toDense() - D0).norm(), 1e-13 * D0.norm()) << Lt;
        EXPECT_LT((m.inertia().d1.toDense() - D1).norm(), 1e-13 * D1.norm()) << Lt;
    }
}

TEST(Beam3dStatics, TipLoadsInBothPlanesAndTorsionGiveTheCantileverValues) {
    // Loads through a tip port: J^T W with W = (T, M_y, M_z; 0, P_y, P_z).
    BeamOptions o = options3d({0.3, 0.3, 0.3, 0.3, 0.3, 0.3});
    AttachedBody tip;
    tip.station = o.length;
    tip.mass = 0.1;
    const BeamModel m(section3d(), o, {tip});
    const BeamSection s = section3d();
    const double L = o.length, EIz = s.bendingStiffness, EIy = s.outOfPlaneBendingStiffness,
                 GJ = s.torsionalStiffness;
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.numDofs());
    const BeamDynamics d = m.evaluate(z, z, FrameMotion());
    auto solve = [&](const Vector6d& W) {
        const Eigen::VectorXd load = m.multiplyByMass(Eigen::VectorXd(d.ports[0].Z * W));
        return Eigen::VectorXd(BandCholesky(m.stiffness()).solve(load));
    };
    const double P = 0.7, T = 0.05, Mm = 0.2;
    // A skew load: every component at once (the responses superpose exactly).
    Vector6d W;
    W << T, Mm, -Mm, 0, P, -P;
    const Eigen::VectorXd q = solve(W);
    const Eigen::Vector3d u = m.displacement(q, L);
    EXPECT_NEAR(u[1], P * L * L * L / (3 * EIz) - Mm * L * L / (2 * EIz), 1e-12);
    EXPECT_NEAR(u[2], -P * L * L * L / (3 * EIy) - Mm * L * L / (2 * EIy), 1e-12);
    EXPECT_NEAR(m.slope(q, L), P * L * L / (2 * EIz) - Mm * L / EIz, 1e-12);
    // A moment +M_y turns the section about +y: chi = w3' is negative.
    EXPECT_NEAR(m.outOfPlaneSlope(q, L), -P * L * L / (2 * EIy) - Mm * L / EIy, 1e-12);
    EXPECT_NEAR(m.twist(q, L), T * L / GJ, 1e-12);
    EXPECT_NEAR(m.twist(q, 0.5 * L), T * 0.5 * L / GJ, 1e-12);
    // Each alone: the classic values.
    Vector6d Wz = Vector6d::Zero();
    Wz[5] = P;
    EXPECT_NEAR(m.displacement(solve(Wz), L)[2], reference::tipLoadDeflection(P, L, EIy),
                1e-12);
    EXPECT_NEAR(m.displacement(solve(Wz), L)[1], 0.0, 1e-15);
}

TEST(Beam3dModes, BendingInBothPlanesAndTorsionMatchTheClosedForms) {
    BeamOptions o = options3d(std::vector<double>(16, 1.8 / 16), false);
    const BeamModel m(section3d(), o);
    const BeamSection s = section3d();
    const double L = o.length;
    const Eigen::MatrixXd M = m.mass().toDense(), K = m.stiffness().toDense();
    const std::vector<double> b = reference::tipMassFrequencyRoots(0.0, 3);
    const Eigen::VectorXd wv =
        frequenciesSquared(K, M, dofsOf(m, {Dof::Transverse, Dof::Slope})).cwiseSqrt();
    const Eigen::VectorXd ww =
        frequenciesSquared(K, M, dofsOf(m, {Dof::OutOfPlane, Dof::OutOfPlaneSlope}))
            .cwiseSqrt();
    for (int k = 0; k < 3; ++k) {
        const double scale = b[k] * b[k] / (L * L * std::sqrt(s.massPerLength));
        EXPECT_NEAR(wv[k] / (scale * std::sqrt(s.bendingStiffness)), 1.0, 4e-5) << k;
        EXPECT_NEAR(ww[k] / (scale * std::sqrt(s.outOfPlaneBendingStiffness)), 1.0, 4e-5) << k;
    }
    // The whole model's spectrum is the union of the families'.
    const Eigen::VectorXd all = m.naturalFrequencies();
    EXPECT_NEAR(all[0], std::min(wv[0], ww[0]), 1e-9 * all[0]);
}

TEST(Beam3dModes, TorsionConvergesAtSecondOrderToTheClosedForm) {
    // omega_k = (2k - 1) pi / 2 sqrt(GJ / rho I_p) / L; with a tip inertia J_t
    // the roots of beta L tan(beta L) = rho I_p L / J_t.
    const BeamSection s = section3d();
    const double L = 1.2, c = std::sqrt(s.torsionalStiffness / s.polarInertiaPerLength);
    for (double Jt : {0.0, 1e-3}) {
        std::vector<double> exact;
        for (int k = 1; k <= 3; ++k) {
            if (Jt == 0) {
                exact.push_back((2 * k - 1) * M_PI / 2 * c / L);
                continue;
            }
            // Root of f(b) = b tan b - r on ((k - 1) pi, (k - 1/2) pi).
            const double r = s.polarInertiaPerLength * L / Jt;
            double lo = (k - 1) * M_PI + 1e-12, hi = (k - 0.5) * M_PI - 1e-12;
            for (int it = 0; it < 200; ++it) {
                const double mid = 0.5 * (lo + hi);
                (mid * std::tan(mid) - r < 0 ? lo : hi) = mid;
            }
            exact.push_back(0.5 * (lo + hi) * c / L);
        }
        double previous[3] = {0, 0, 0};
        for (int n : {16, 32, 64}) {
            BeamOptions o;
            o.length = L;
            o.numElements = n;
            o.torsion = true;
            o.tipInertia.xx = Jt;
            const BeamModel m(s, o);
            const Eigen::VectorXd w =
                frequenciesSquared(m.stiffness().toDense(), m.mass().toDense(),
                                   dofsOf(m, {Dof::Twist}))
                    .cwiseSqrt();
            for (int k = 0; k < 3; ++k) {
                const double err = w[k] / exact[k] - 1;
                EXPECT_GT(err, 0.0); // consistent mass: from above
                if (previous[k] > 0) {
                    const double order = std::log2(previous[k] / err);
                    EXPECT_GT(order, 1.9) << "J_t " << Jt << " mode " << k << " n " << n;
                    EXPECT_LT(order, 2.1) << "J_t " << Jt << " mode " << k << " n " << n;
                }
                previous[k] = err;
            }
            if (n == 64)
                EXPECT_LT(previous[0], 1e-4);
        }
    }
}

TEST(Beam3dRotating, FlapwiseFrequenciesMatchWrightEtAlAndTheShootingSolution) {
    // A beam spinning about z_F bends out of its plane of rotation (flap).
    BeamSection s = section3d();
    s.outOfPlaneBendingStiffness = s.bendingStiffness;
    const double L = 1.8, t = std::sqrt(s.massPerLength * L * L * L * L / s.bendingStiffness);
    BeamOptions o;
    o.length = L;
    o.numElements = 16;
    o.outOfPlaneBending = true;
    const BeamModel m(s, o);
    const auto flap = dofsOf(m, {Dof::OutOfPlane, Dof::OutOfPlaneSlope});
    for (const auto& row : reference::rotatingCantileverTable()) {
        const double Omega = row.speed / t;
        const Eigen::VectorXd w2 =
            frequenciesSquared(test::spinStiffness(m, Omega, 0.0), m.mass().toDense(), flap);
        EXPECT_NEAR(std::sqrt(w2[0]) * t, row.lambda1, 1.5e-4 * row.lambda1) << row.speed;
    }
    // With a hub radius and a tip mass: the shooting solution of the ODE.
    o.tipMass = 0.3 * s.massPerLength * L;
    const BeamModel mt(s, o);
    for (double delta : {0.0, 0.5}) {
        reference::RotatingCantilever rc;
        rc.speed = 6.0;
        rc.hubRadius = delta;
        rc.tipMass = 0.3;
        rc.steps = 2000;
        const std::vector<double> ref = rc.flapwise(2);
        const double Omega = rc.speed / t;
        const Eigen::VectorXd w2 = frequenciesSquared(test::spinStiffness(mt, Omega, delta * L),
                                                      mt.mass().toDense(), flap);
        for (int k = 0; k < 2; ++k)
            EXPECT_NEAR(std::sqrt(w2[k]) * t, ref[k], 2e-5 * ref[k]) << delta << " " << k;
    }
}

TEST(Beam3dRotating, LeadLagIsFlapMinusSpinSquaredAndTheTlmFlapDoesNotStiffen) {
    BeamSection s = section3d();
    s.outOfPlaneBendingStiffness = s.bendingStiffness;
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 8;
    o.outOfPlaneBending = true;
    o.tipMass = 0.2;
    const BeamModel ccm(s, o);
    const auto lag = dofsOf(ccm, {Dof::Transverse, Dof::Slope});
    const auto flap = dofsOf(ccm, {Dof::OutOfPlane, Dof::OutOfPlaneSlope});
    const Eigen::MatrixXd M = ccm.mass().toDense();
    for (double Omega : {1.0, 4.0}) {
        const Eigen::MatrixXd K = test::spinStiffness(ccm, Omega, 0.3);
        const Eigen::VectorXd wl = frequenciesSquared(K, M, lag),
                              wf = frequenciesSquared(K, M, flap);
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(wl[k], wf[k] - Omega * Omega, 1e-9 * wf[k]) << Omega << " " << k;
    }
    o.model = DeformationModel::TLM;
    const BeamModel tlm(s, o);
    const Eigen::VectorXd still =
        frequenciesSquared(tlm.stiffness().toDense(), tlm.mass().toDense(), flap);
    const Eigen::VectorXd spinning =
        frequenciesSquared(test::spinStiffness(tlm, 4.0, 0.3), tlm.mass().toDense(), flap);
    EXPECT_LT((spinning - still).cwiseAbs().maxCoeff(), 1e-8 * still[0]);
}

TEST(Beam3dRotating, PropellerMomentStiffensTheTwistByTheSectionInertias) {
    // A section spinning at Omega about z_F and twisted by phi has the
    // rotational energy 1/2 Omega^2 (j_z cos^2 phi + j_y sin^2 phi): the twist's
    // frequencies rise by omega^2 - omega_0^2 = Omega^2 (j_z - j_y) / j_x, every
    // mode alike.
    BeamSection s = section3d();
    s.rotaryInertiaY = 0.2e-3;
    s.rotaryInertiaZ = 1.8e-3;
    BeamOptions o;
    o.length = 1.2;
    o.numElements = 10;
    o.torsion = true;
    const BeamModel m(s, o);
    const auto twist = dofsOf(m, {Dof::Twist});
    const Eigen::MatrixXd M = m.mass().toDense();
    const Eigen::VectorXd w0 = frequenciesSquared(m.stiffness().toDense(), M, twist);
    const double Omega = 7.0;
    const Eigen::VectorXd w = frequenciesSquared(test::spinStiffness(m, Omega, 0.2), M, twist);
    const double shift = Omega * Omega * (s.rotaryInertiaZ - s.rotaryInertiaY) /
                         s.polarInertiaPerLength;
    for (int k = 0; k < 5; ++k)
        EXPECT_NEAR(w[k] - w0[k], shift, 1e-8 * w[k]) << k;
}

TEST(Beam3dPlanarLimit, InPlaneLoadingReproducesThePlanarBeamAndLeavesTheRestAtZero) {
    // The same beam with and without the out-of-plane and torsion families,
    // deformed in its plane and moved in its plane (spin about z_F,
    // acceleration in x-y): the in-plane accelerations, the in-plane columns
    // of the coupling and the hub reaction agree, the new DOFs do not move.
    BeamSection s = section3d();
    for (bool axial : {false, true})
        for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM}) {
            BeamOptions planar;
            planar.length = 1.2;
            planar.elementLengths = {0.2, 0.35, 0.25, 0.4};
            planar.axialDofs = axial;
            planar.model = model;
            planar.tipMass = 0.3;
            planar.tipMassPosition = 0.9;
            planar.tipRotaryInertia = 0.002;
            planar.rayleighMass = 0.1;
            planar.rayleighStiffness = 1e-3;
            planar.linearDrag = 0.05;
            BeamOptions full = planar;
            full.outOfPlaneBending = full.torsion = true;
            // The planar beam has no twist inertia to carry; the section's
            // spin inertia acts in both (about x, which a planar motion
            // does not excite).
            const BeamModel p(s, planar), f(s, full);
            std::srand(3);
            const Eigen::VectorXd qp = 0.02 * Eigen::VectorXd::Random(p.numDofs()),
                                  qdp = 0.3 * Eigen::VectorXd::Random(p.numDofs());
            Eigen::VectorXd qf = Eigen::VectorXd::Zero(f.numDofs()), qdf = qf;
            for (int node = 1; node <= p.numElements(); ++node)
                for (Dof d : {Dof::Axial, Dof::Transverse, Dof::Slope}) {
                    const int i = p.dofIndex(node, d), j = f.dofIndex(node, d);
                    if (i < 0) continue;
                    qf[j] = qp[i];
                    qdf[j] = qdp[i];
                }
            FrameMotion V;
            V.omega = Eigen::Vector3d(0, 0, 2.3);
            V.velocity = Eigen::Vector3d(0.4, -0.2, 0);
            const BeamDynamics dp = p.evaluate(qp, qdp, V), df = f.evaluate(qf, qdf, V);
            Vector6d A;
            A << 0, 0, -1.2, 0.3, -0.6, 0;
            const Eigen::VectorXd ap = dp.accelerations(A), af = df.accelerations(A);
            for (int node = 1; node <= p.numElements(); ++node) {
                for (Dof d : {Dof::Axial, Dof::Transverse, Dof::Slope}) {
                    const int i = p.dofIndex(node, d), j = f.dofIndex(node, d);
                    if (i >= 0)
                        EXPECT_NEAR(af[j], ap[i], 1e-12 * ap.norm());
                }
                for (Dof d : {Dof::OutOfPlane, Dof::OutOfPlaneSlope, Dof::Twist})
                    EXPECT_EQ(af[f.dofIndex(node, d)], 0.0);
            }
            const Vector6d Wp = dp.W0 + dp.Lambda * A, Wf = df.W0 + df.Lambda * A;
            EXPECT_LT((Wf - Wp).norm(), 1e-12 * Wp.norm());
            EXPECT_NEAR(f.kineticEnergy(qf, qdf, V), p.kineticEnergy(qp, qdp, V),
                        1e-13 * p.kineticEnergy(qp, qdp, V));
        }
}

TEST(Beam3dInput, EveryNewParameterIsCheckedWithItsRule) {
    auto expectRejected = [](BeamSection s, BeamOptions o, const std::string& what) {
        try {
            BeamModel(s, o);
            ADD_FAILURE() << "accepted " << what;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    const BeamSection ok = section3d();
    BeamOptions o;
    o.length = 1.0;
    o.numElements = 2;
    o.outOfPlaneBending = true;
    o.torsion = true;
    EXPECT_NO_THROW(BeamModel(ok, o));
    BeamSection s = ok;
    s.outOfPlaneBendingStiffness = 0;
    expectRejected(s, o, "outOfPlaneBendingStiffness (EI_y, out-of-plane bending on) must be "
                         "positive");
    s = ok;
    s.torsionalStiffness = 0;
    expectRejected(s, o, "torsionalStiffness (GJ, torsion on) must be positive");
    s = ok;
    s.polarInertiaPerLength = 0;
    expectRejected(s, o, "polarInertiaPerLength (rho I_p, torsion on) must be positive");
    s = ok;
    s.rotaryInertiaY = -1e-3;
    expectRejected(s, o, "rotaryInertiaY (rho I_y) must be non-negative");
    s = ok;
    s.rotaryInertiaZ = std::nan("");
    expectRejected(s, o, "rotaryInertiaZ (rho I_z) must be non-negative");
    s = ok;
    s.rotaryInertiaY = 0.5e-3; // j_x = 2e-3 > j_y + j_z
    s.rotaryInertiaZ = 0.5e-3;
    BeamOptions rayleigh = o;
    rayleigh.bendingRotaryInertia = true;
    expectRejected(s, rayleigh, "must be <= 0 (triangle inequality of a rigid body's inertia)");
    s.rotaryInertiaZ = 1.5e-3;
    EXPECT_NO_THROW(BeamModel(s, rayleigh));
    BeamOptions b = o;
    b.tipInertia.xx = -1e-3;
    expectRejected(ok, b, "tipInertia.xx must be non-negative");
    b = o;
    b.tipInertia = {1e-3, 1e-3, 1e-3, 2e-3, 0, 0};
    expectRejected(ok, b, "tipInertia (a 2 x 2 principal minor) must be non-negative");
    b = o;
    b.torsionDamping.stiffness = -1;
    expectRejected(ok, b, "torsionDamping.stiffness (b2) must be non-negative");
    b = o;
    b.outOfPlaneDamping.mass = std::numeric_limits<double>::infinity();
    expectRejected(ok, b, "outOfPlaneDamping.mass (b1) must be non-negative and finite");
    b = o;
    b.axialDofs = true; // 6 DOFs per node, 12 in all
    b.modal.enabled = true;
    b.modal.numModes = 13;
    expectRejected(ok, b, "numModes (k) must lie in [1, 12]");
}
