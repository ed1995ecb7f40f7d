// The exact kinetic energy of the model's displacement field by quadrature
// (detail/ExactField.h): the points and bodies the beam's mass is made of,
// and the Gram matrix, velocity terms, momenta and drag at a state.
#include "flexbeam/model/detail/ExactField.h"

#include "flexbeam/model/detail/Quadrature.h"

#include <cmath>

namespace flexbeam::detail {

namespace {

// (w1, w2, w3) rows of the FE shape functions at x (3 x numDofs): the
// displacement rows of the section's.
Eigen::Matrix<double, 3, Eigen::Dynamic> displacementRows(const BeamMesh& mesh, double x) {
    return sectionRows(mesh, x).topRows<3>();
}

// Ds(x), dense.
Eigen::MatrixXd foreshortening(const BeamMesh& mesh, double x) {
    return foreshorteningMatrix(mesh, x).toDense();
}

// The generalized form of FE rows and matrices: X Phi and Phi^T D Phi.
struct Projection {
    const Eigen::MatrixXd& basis;
    template <class Rows> Eigen::MatrixXd rows(const Rows& X) const {
        return basis.size() == 0 ? Eigen::MatrixXd(X) : Eigen::MatrixXd(X * basis);
    }
    Eigen::MatrixXd square(const Eigen::MatrixXd& D) const {
        return basis.size() == 0 ? D : Eigen::MatrixXd(basis.transpose() * D * basis);
    }
};

FieldBody bodyAt(const BeamMesh& mesh, bool ccm, const Projection& P, double station,
                 bool slopes) {
    FieldBody b;
    b.section.k.station = station;
    Eigen::Matrix<double, 6, Eigen::Dynamic> S = sectionRows(mesh, station);
    if (!slopes)
        S.bottomRows<2>().setZero();
    b.section.S = P.rows(S);
    if (ccm)
        b.section.Ds = P.square(foreshortening(mesh, station));
    return b;
}

} // namespace

ExactField buildExactField(const BeamMesh& mesh, const SectionProfile& profile,
                           const BeamOptions& options, double tipX,
                           const AttachedBody& tipBody, const std::vector<AttachedBody>& bodies,
                           const Eigen::MatrixXd& basis, double from) {
    ExactField f;
    const Projection P{basis};
    const bool ccm = options.model == DeformationModel::CCM;
    f.numCoordinates = basis.size() == 0 ? mesh.numDofs() : int(basis.cols());
    // The ports (kinematics always; inertia beyond the cut only).
    for (const AttachedBody& a : bodies) {
        FieldBody b = bodyAt(mesh, ccm, P, a.station, true);
        if (!a.massless && a.station >= from) {
            b.mass = a.mass;
            b.massCenter = a.massCenter;
            const Eigen::Vector3d& r = a.massCenter;
            b.inertia = a.inertia +
                        a.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
        }
        f.bodies.push_back(std::move(b));
    }
    f.numPorts = int(bodies.size());
    // The centroid's line density and the sections' rotational inertia at
    // the Gauss points of every interval between nodes and breaks.
    const std::vector<double> cuts = integrationCuts(mesh.nodes(), profile.breaks(), from);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i], h = 0.5 * (cuts[i + 1] - a);
        for (int g = 0; g < kGauss; ++g) {
            const double x = a + h * (1 + kGaussX[g]), w = h * kGaussW[g];
            const BeamSection s = profile.at(x);
            FieldPoint p;
            p.mass = s.massPerLength * w;
            p.dragLength = w;
            p.station = x;
            p.N = P.rows(displacementRows(mesh, x));
            if (ccm)
                p.Ds = P.square(foreshortening(mesh, x));
            f.points.push_back(std::move(p));
            const Eigen::Vector3d j(s.polarInertiaPerLength, s.rotaryInertiaY,
                                    s.rotaryInertiaZ);
            if (j.cwiseAbs().maxCoeff() > 0) {
                FieldBody lamina = bodyAt(mesh, false, P, x, options.bendingRotaryInertia);
                lamina.inertia = (w * j).asDiagonal();
                f.bodies.push_back(std::move(lamina));
            }
        }
    }
    if (options.tipMass > 0 && tipX >= from) {
        FieldPoint p;
        p.mass = options.tipMass;
        p.station = tipX;
        p.N = P.rows(displacementRows(mesh, tipX));
        if (ccm)
            p.Ds = P.square(foreshortening(mesh, tipX));
        f.points.push_back(std::move(p));
    }
    if (tipX >= from && tipBody.inertia.cwiseAbs().maxCoeff() > 0) {
        FieldBody b = bodyAt(mesh, ccm, P, tipX, true);
        b.inertia = tipBody.inertia;
        f.bodies.push_back(std::move(b));
    }
    return f;
}

ExactInertia exactInertia(const ExactField& f, const BeamOptions& options,
                          const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const FrameMotion& V) {
    const int n = f.numCoordinates;
    ExactInertia r;
    r.M = Eigen::MatrixXd::Zero(n, n);
    r.E = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
    r.hq = Eigen::VectorXd::Zero(n);
    r.generalizedMomentum = Eigen::VectorXd::Zero(n);
    r.dragOnCoordinates = Eigen::VectorXd::Zero(n);
    const Eigen::Vector3d& w = V.omega;
    const Eigen::Vector3d& v = V.velocity;
    const double beta1 = options.linearDrag, beta2 = options.quadraticDrag;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n), muJ(3, n);
    Eigen::VectorXd dsq(n), dsqd(n); // scratch: nothing is allocated per point
    Eigen::Matrix<double, 3, 6> Tp;
    Tp.rightCols<3>().setIdentity();

    for (const FieldPoint& pt : f.points) {
        const Eigen::Vector3d Nq = pt.N * q, Nqd = pt.N * qd;
        Eigen::Vector3d p(pt.station + Nq[0], Nq[1], Nq[2]), pd = Nqd;
        J = pt.N;
        double qdDqd = 0;
        if (pt.Ds.size() > 0) {
            dsq.noalias() = pt.Ds * q;
            p[0] -= 0.5 * q.dot(dsq);
            pd[0] -= qd.dot(dsq);
            dsqd.noalias() = pt.Ds * qd;
            qdDqd = qd.dot(dsqd);
            J.row(0) -= dsq.transpose();
        }
        // Velocity terms of the absolute acceleration of the point.
        const Eigen::Vector3d b =
            w.cross(w.cross(p)) + 2 * w.cross(pd) - Eigen::Vector3d(qdDqd, 0, 0);
        Tp.leftCols<3>() = -crossMatrix(p);
        const double mu = pt.mass;
        r.M.noalias() += mu * J.transpose() * J;
        // mu J^T for the small product with Tp in scratch: Eigen's
        // coefficient-based product would evaluate it into a heap temporary
        // (the same values, so the same arithmetic).
        muJ.noalias() = mu * J;
        r.E.noalias() += muJ.transpose() * Tp;
        r.A.noalias() += mu * Tp.transpose() * Tp;
        r.hq.noalias() += mu * J.transpose() * b;
        r.hA.noalias() += mu * Tp.transpose() * b;
        const Eigen::Vector3d vAbs = v + w.cross(p) + pd;
        r.kinetic += 0.5 * mu * vAbs.squaredNorm();
        r.momentum.noalias() += mu * Tp.transpose() * vAbs;
        r.generalizedMomentum.noalias() += mu * J.transpose() * vAbs;
        r.mass += mu;
        r.firstMoment += mu * p;
        if (pt.dragLength > 0 && (beta1 > 0 || beta2 > 0)) {
            // Eq. (41): the quadratic drag's speed factor is frozen at the
            // rigid speed of the undeformed point.
            const double c2 =
                beta2 > 0 ? beta2 * (v + w.cross(Eigen::Vector3d(pt.station, 0, 0))).norm() : 0;
            const Eigen::Vector3d force = -(beta1 + c2) * pt.dragLength * vAbs;
            r.dragOnCoordinates.noalias() += J.transpose() * force;
            r.dragOnHub.noalias() += Tp.transpose() * force;
            r.linearDragPower += beta1 * pt.dragLength * vAbs.squaredNorm();
            r.quadraticDragPower += c2 * pt.dragLength * vAbs.squaredNorm();
        }
    }

    r.ports.resize(f.numPorts);
    Eigen::Matrix<double, 6, Eigen::Dynamic> Jb(6, n);
    for (int i = 0; i < int(f.bodies.size()); ++i) {
        const FieldBody& body = f.bodies[i];
        if (i >= f.numPorts && !body.hasInertia())
            continue;
        const SectionState st = sectionState(body.section, q, qd);
        const SectionPort port = sectionPort(body.section, st, V);
        const Eigen::Matrix<double, 6, Eigen::Dynamic>& S = body.section.S;
        Jb.topRows<3>().noalias() = port.Gamma * S.middleRows<3>(kPhi);
        Jb.bottomRows<3>() = S.topRows<3>();
        if (st.dsq.size() > 0)
            Jb.row(3) -= st.dsq.transpose();
        if (i < f.numPorts)
            r.ports[i] = {st, port, Jb};
        if (!body.hasInertia())
            continue;
        // Spatial inertia about the section's origin in F's axes, and the
        // Newton-Euler velocity terms of the body turning at omega_S.
        const Eigen::Matrix3d& R = port.rotation;
        const Eigen::Matrix3d I = R * body.inertia * R.transpose();
        const Eigen::Vector3d c = R * body.massCenter;
        const double m = body.mass;
        Matrix6d MF;
        MF << I, m * crossMatrix(c), -m * crossMatrix(c), m * Eigen::Matrix3d::Identity();
        const Vector6d VS = port.T * V.spatial() + Jb * qd;
        const Eigen::Vector3d wS = VS.head<3>();
        Vector6d beta;
        beta << wS.cross(I * wS), m * wS.cross(wS.cross(c));
        const Vector6d load = MF * port.kappa + beta;
        const Eigen::Matrix<double, Eigen::Dynamic, 6> JtM = Jb.transpose() * MF;
        r.M.noalias() += JtM * Jb;
        r.E.noalias() += JtM * port.T;
        r.A.noalias() += port.T.transpose() * MF * port.T;
        r.hq.noalias() += Jb.transpose() * load;
        r.hA.noalias() += port.T.transpose() * load;
        r.kinetic += 0.5 * VS.dot(MF * VS);
        r.momentum.noalias() += port.T.transpose() * (MF * VS);
        r.generalizedMomentum.noalias() += JtM * VS;
        r.mass += m;
        r.firstMoment += m * (port.position + c);
    }
    return r;
}

} // namespace flexbeam::detail
