#include "flexbeam/model/detail/RigidAttachment.h"

#include "flexbeam/model/detail/Quadrature.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace flexbeam::detail {

namespace {

Matrix6d blockDiag(const Eigen::Matrix3d& m) {
    Matrix6d r = Matrix6d::Zero();
    r.block<3, 3>(0, 0) = m;
    r.block<3, 3>(3, 3) = m;
    return r;
}

// K(e) V = (0; omega x e) for a constant direction e.
Matrix6d omegaCross(const Eigen::Vector3d& e) {
    Matrix6d k = Matrix6d::Zero();
    k.block<3, 3>(3, 0) = -crossMatrix(e);
    return k;
}

Matrix6d sym(const Matrix6d& a, const Matrix6d& b, const Matrix6d& c) {
    return a.transpose() * b * c + c.transpose() * b.transpose() * a;
}

// The rotation of a section is Rz(xi_5) Ry(xi_4) Rx(xi_3): position of each
// rotation DOF in that product, outermost first.
int productOrder(int dof) {
    return kThetaZ - dof; // theta_z: 0, theta_y: 1, phi: 2
}
// Axis of rotation DOF kPhi + m: e_x, e_y, e_z.
Eigen::Vector3d axisOf(int dof) {
    return Eigen::Vector3d::Unit(dof - kPhi);
}

// Entry e of a spatial inertia [[I, [c]x], [-[c]x, m 1]].
double entryOf(const Matrix6d& A, int e) {
    switch (e) {
    case kIxx: return A(0, 0);
    case kIyy: return A(1, 1);
    case kIzz: return A(2, 2);
    case kIxy: return A(0, 1);
    case kIxz: return A(0, 2);
    case kIyz: return A(1, 2);
    case kCx: return A(2, 4);
    case kCy: return A(0, 5);
    default: return A(1, 3); // kCz
    }
}

} // namespace

AttachmentCoefficients attachmentCoefficients(const AttachedBody& b) {
    AttachmentCoefficients k;
    k.mass = b.mass;
    k.station = b.station;
    const double m = b.mass;
    const Eigen::Vector3d& r = b.massCenter;
    // Spatial inertia about S's origin, in S: [[J_S, m [r]x], [-m [r]x, m 1]].
    const Eigen::Matrix3d JS =
        b.inertia +
        m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    Matrix6d M0 = Matrix6d::Zero();
    M0.block<3, 3>(0, 0) = JS;
    M0.block<3, 3>(0, 3) = m * crossMatrix(r);
    M0.block<3, 3>(3, 0) = -m * crossMatrix(r);
    M0.block<3, 3>(3, 3) = m * Eigen::Matrix3d::Identity();
    // First and second derivatives of R M0 R^T with respect to the rotation
    // angles at zero (dR/dtheta_m = [e_m]x R for the outermost factor).
    Matrix6d Jr[6], M1[6];
    for (int d = kPhi; d <= kThetaZ; ++d) {
        Jr[d] = blockDiag(crossMatrix(axisOf(d)));
        M1[d] = Jr[d] * M0 - M0 * Jr[d];
    }
    // V0 = X0 V: the velocity of (s, 0, 0) on F.
    Matrix6d X0 = Matrix6d::Identity();
    X0.block<3, 3>(3, 0) = -b.station * crossMatrix(Eigen::Vector3d::UnitX());
    // H xid: section displacement rates -> relative spatial velocity at S.
    Matrix6d H = Matrix6d::Zero();
    for (int i = 0; i < 3; ++i) {
        H(3 + i, kW1 + i) = 1;      // v_i <- w_(i+1)d
        H(i, kPhi + i) = 1;         // omega_i <- rotation rate about e_i
    }
    Matrix6d K[3];
    for (int i = 0; i < 3; ++i)
        K[i] = omegaCross(Eigen::Vector3d::Unit(i));

    k.A0 = X0.transpose() * M0 * X0;
    for (int i = 0; i < 3; ++i) {
        k.A1[kW1 + i] = sym(X0, M0, K[i]);
        for (int j = 0; j < 3; ++j)
            k.A2[kW1 + i][kW1 + j] = K[i].transpose() * M0 * K[j] +
                                     K[j].transpose() * M0 * K[i];
        for (int d = kPhi; d <= kThetaZ; ++d)
            k.A2[kW1 + i][d] = k.A2[d][kW1 + i] = sym(X0, M1[d], K[i]);
    }
    for (int d = kPhi; d <= kThetaZ; ++d) {
        k.A1[d] = X0.transpose() * M1[d] * X0;
        for (int e = kPhi; e <= kThetaZ; ++e) {
            Matrix6d M2;
            if (d == e) {
                M2 = Jr[d] * Jr[d] * M0 + M0 * Jr[d] * Jr[d] - 2 * Jr[d] * M0 * Jr[d];
            } else {
                // Cross term of (outer o, inner i) in R M0 R^T, R = ... R_o ... R_i ...
                const int o = productOrder(d) < productOrder(e) ? d : e;
                const int i = o == d ? e : d;
                M2 = Jr[o] * Jr[i] * M0 + M0 * Jr[i] * Jr[o] - Jr[o] * M0 * Jr[i] -
                     Jr[i] * M0 * Jr[o];
            }
            k.A2[d][e] = X0.transpose() * M2 * X0;
        }
    }
    k.B0 = H.transpose() * M0 * X0;
    for (int i = 0; i < 3; ++i)
        k.B1[kW1 + i] = H.transpose() * M0 * K[i];
    for (int d = kPhi; d <= kThetaZ; ++d)
        k.B1[d] = H.transpose() * M1[d] * X0;
    // omega_2 = sum over (outer o, inner i) of theta_o (e_o x e_i) theta_id:
    // qd^T ... V0^T M0 (omega_2; 0) adds (e_o x e_i; 0)^T M0 X0 to row i of B1_o.
    for (int o = kPhi; o <= kThetaZ; ++o)
        for (int i = kPhi; i <= kThetaZ; ++i)
            if (productOrder(o) < productOrder(i)) {
                Vector6d w = Vector6d::Zero();
                w.head<3>() = axisOf(o).cross(axisOf(i));
                k.B1[o].row(i) += w.transpose() * M0 * X0;
            }
    k.C = H.transpose() * M0 * H;
    return k;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> sectionRows(const BeamMesh& mesh, double s) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> S =
        Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, mesh.numDofs());
    const ElementShape sh = mesh.shapeAt(s);
    for (int i = 0; i < 2; ++i) {
        if (sh.idx1[i] >= 0)
            S(kW1, sh.idx1[i]) += sh.n1[i];
        if (sh.idx4[i] >= 0)
            S(kPhi, sh.idx4[i]) += sh.n1[i];
    }
    for (int i = 0; i < 4; ++i) {
        if (sh.idx2[i] >= 0) {
            S(kW2, sh.idx2[i]) += sh.n2[i];
            S(kThetaZ, sh.idx2[i]) += sh.dn2[i];
        }
        if (sh.idx3[i] >= 0) {
            S(kW3, sh.idx3[i]) += sh.n2[i];
            S(kThetaY, sh.idx3[i]) -= sh.dn2[i];
        }
    }
    return S;
}

AttachmentOps<BandMatrix> assembleAttachment(const BeamMesh& mesh, DeformationModel model,
                                             const AttachedBody& body) {
    AttachmentOps<BandMatrix> a;
    a.k = attachmentCoefficients(body);
    const double s = body.station;
    a.S = sectionRows(mesh, s);
    if (model == DeformationModel::CCM)
        a.Ds = foreshorteningMatrix(mesh, s);
    return a;
}

BandMatrix foreshorteningMatrix(const BeamMesh& mesh, double s) {
    BandMatrix Ds(mesh.numDofs(), mesh.halfBandwidth());
    const std::vector<double>& nodes = mesh.nodes();
    for (int e = 0; e < mesh.numElements() && nodes[e] < s; ++e) {
        const double x0 = nodes[e], x1 = std::min(nodes[e + 1], s), h = 0.5 * (x1 - x0);
        for (int g = 0; g < kGauss; ++g) {
            const ElementShape eg = mesh.shapeAt(x0 + h * (1 + kGaussX[g]));
            addOuter(Ds, eg.idx2, eg.dn2, eg.idx2, eg.dn2, h * kGaussW[g]);
            addOuter(Ds, eg.idx3, eg.dn2, eg.idx3, eg.dn2, h * kGaussW[g]);
        }
    }
    return Ds;
}

void foldAttachment(SecondOrderInertia<BandMatrix>& t, const AttachmentCoefficients& k,
                    const Eigen::Matrix<double, 6, Eigen::Dynamic>& S, const BandMatrix& Ds,
                    int kd, double weight) {
    const int n = int(S.cols());
    std::vector<int> dofs; // the DOFs of the station's element
    for (int c = 0; c < n; ++c)
        if (S.col(c).cwiseAbs().maxCoeff() > 0)
            dofs.push_back(c);
    const int nd = int(dofs.size());
    Eigen::Matrix<double, 6, Eigen::Dynamic> Sl(6, nd);
    for (int j = 0; j < nd; ++j)
        Sl.col(j) = S.col(dofs[j]);
    auto band = [&](BandMatrix& B) {
        if (B.size() == 0)
            B = BandMatrix(n, kd);
        return &B;
    };
    auto addLocal = [&](BandMatrix& B, const Eigen::MatrixXd& local) {
        if (local.cwiseAbs().maxCoeff() == 0)
            return;
        BandMatrix* b = band(B);
        for (int i = 0; i < nd; ++i)
            for (int j = 0; j < nd; ++j)
                b->add(dofs[i], dofs[j], local(i, j));
    };
    auto addVector = [&](Eigen::VectorXd& v, const Eigen::VectorXd& add) {
        if (add.cwiseAbs().maxCoeff() == 0)
            return;
        if (v.size() == 0)
            v = Eigen::VectorXd::Zero(n);
        v += add;
    };
    const bool ccm = Ds.size() > 0;
    t.mass += weight * k.mass;
    for (int e = 0; e < kNumEntries; ++e) {
        QuadraticFunction<BandMatrix>& f = t.entry[e];
        f.c0 += weight * entryOf(k.A0, e);
        Vector6d a1;
        Matrix6d a2;
        for (int i = 0; i < 6; ++i) {
            a1[i] = entryOf(k.A1[i], e);
            for (int j = 0; j < 6; ++j)
                a2(i, j) = entryOf(k.A2[i][j], e);
        }
        addVector(f.c1, weight * S.transpose() * a1);
        addLocal(f.c2, weight * Sl.transpose() * a2 * Sl);
        if (ccm && a1[kW1] != 0)
            accumulate(*band(f.c2), Ds, -weight * a1[kW1]);
    }
    const Vector6d beta = k.B0.row(0).transpose();
    for (int c = 0; c < 3; ++c) {
        addVector(t.e0[c], weight * S.transpose() * k.B0.col(c));
        Matrix6d Bc; // Bc(i, l) = B1_l(i, c)
        for (int l = 0; l < 6; ++l)
            Bc.col(l) = k.B1[l].col(c);
        const Eigen::MatrixXd G = weight * Sl.transpose() * Bc * Sl;
        addLocal(t.Gs[c], 0.5 * (G + G.transpose()));
        addLocal(t.Ga[c], 0.5 * (G - G.transpose()));
        if (ccm && beta[c] != 0)
            accumulate(*band(t.Gs[c]), Ds, -weight * beta[c]);
    }
    addLocal(t.M, weight * Sl.transpose() * k.C * Sl);
}

template <class Mat>
SectionState sectionState(const AttachmentOps<Mat>& a, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd) {
    SectionState st;
    st.xi = a.S * q;
    st.xid = a.S * qd;
    if (!isEmpty(a.Ds)) {
        st.dsq = mul(a.Ds, q);
        st.wc = -0.5 * q.dot(st.dsq);
        st.wcd = -qd.dot(st.dsq);
        st.qdDsqd = bil(a.Ds, qd, qd);
    }
    return st;
}

template <class Mat>
SectionPort sectionPort(const AttachmentOps<Mat>& a, const SectionState& st,
                        const FrameMotion& V) {
    SectionPort p;
    const Vector6d& xi = st.xi;
    const Vector6d& xid = st.xid;
    p.position = Eigen::Vector3d(a.k.station + xi[kW1] + st.wc, xi[kW2], xi[kW3]);
    p.velocity = Eigen::Vector3d(xid[kW1] + st.wcd, xid[kW2], xid[kW3]);
    const Eigen::Matrix3d Rz =
        Eigen::AngleAxisd(xi[kThetaZ], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d Ry =
        Eigen::AngleAxisd(xi[kThetaY], Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d Rx =
        Eigen::AngleAxisd(xi[kPhi], Eigen::Vector3d::UnitX()).toRotationMatrix();
    p.rotation = Rz * Ry * Rx;
    const Eigen::Vector3d gx = Rz * Ry.col(0), gy = Rz.col(1), gz = Eigen::Vector3d::UnitZ();
    p.Gamma << gx, gy, gz;
    const Eigen::Vector3d rates = xid.segment<3>(kPhi);
    p.angularVelocity = p.Gamma * rates;
    p.T = Matrix6d::Identity();
    p.T.block<3, 3>(3, 0) = -crossMatrix(p.position);
    const Eigen::Vector3d& w = V.omega;
    // d/dt (Gamma) rates: the columns turn with the outer rotations.
    const Eigen::Vector3d wz = xid[kThetaZ] * gz;
    const Eigen::Vector3d gammaDotRates =
        rates[1] * wz.cross(gy) + rates[0] * (wz + xid[kThetaY] * gy).cross(gx);
    p.kappa.head<3>() = w.cross(p.angularVelocity) + gammaDotRates;
    p.kappa.tail<3>() = w.cross(w.cross(p.position)) + 2 * w.cross(p.velocity) -
                        Eigen::Vector3d(st.qdDsqd, 0, 0);
    return p;
}

template <class Mat>
Eigen::Matrix<double, 6, Eigen::Dynamic> sectionJacobianTimes(const AttachmentOps<Mat>& a,
                                                              const SectionState& st,
                                                              const SectionPort& port,
                                                              const Eigen::MatrixXd& X) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> JX(6, X.cols());
    const Eigen::Matrix<double, 6, Eigen::Dynamic> SX = a.S.lazyProduct(X);
    JX.topRows<3>() = port.Gamma * SX.middleRows<3>(kPhi);
    JX.bottomRows<3>() = SX.topRows<3>();
    if (st.dsq.size() > 0)
        JX.row(3) -= st.dsq.transpose().lazyProduct(X);
    return JX;
}

template <class Mat>
Eigen::Matrix<double, Eigen::Dynamic, 6> portResponse(const AttachmentOps<Mat>& a,
                                                      const SectionPort& port,
                                                      const Eigen::VectorXd& minvDsq) {
    const auto& Mst = a.MinvSt; // columns: xi components
    Eigen::Matrix<double, Eigen::Dynamic, 6> Z(Mst.rows(), 6);
    Z.template leftCols<3>() = Mst.template middleCols<3>(kPhi) * port.Gamma.transpose();
    Z.template rightCols<3>() = Mst.template leftCols<3>();
    if (minvDsq.size() > 0)
        Z.col(3) -= minvDsq;
    return Z;
}

#define FLEXBEAM_INSTANTIATE(Mat)                                                        \
    template SectionState sectionState(const AttachmentOps<Mat>&,                        \
                                       const Eigen::VectorXd&, const Eigen::VectorXd&);  \
    template Eigen::Matrix<double, 6, Eigen::Dynamic> sectionJacobianTimes(              \
        const AttachmentOps<Mat>&, const SectionState&, const SectionPort&,              \
        const Eigen::MatrixXd&);                                                         \
    template SectionPort sectionPort(const AttachmentOps<Mat>&, const SectionState&,     \
                                     const FrameMotion&);                                \
    template Eigen::Matrix<double, Eigen::Dynamic, 6> portResponse(                      \
        const AttachmentOps<Mat>&, const SectionPort&, const Eigen::VectorXd&);
FLEXBEAM_INSTANTIATE(BandMatrix)
FLEXBEAM_INSTANTIATE(Eigen::MatrixXd)
#undef FLEXBEAM_INSTANTIATE

} // namespace flexbeam::detail
