// BeamModel's applied loads (AppliedLoads.h): the sections' motion at a set
// of stations and the generalized forces of loads there, both in one sweep
// along the beam, O(n + number of stations). Part of BeamModel's
// implementation (BeamModel.cpp holds the rest).
//
// The foreshortening. The CCM's centroid has u1 = w1 + w_c with
// w_c(s) = -1/2 int_0^s (w2'^2 + w3'^2), whose gradient
// dw_c(s)/dq = -int_0^s (w2' N2' + w3' N3') reaches every DOF inboard of s.
// Summed over the loads, sum_i f1_i dw_c(s_i)/dq splits into whole elements
// inboard of each load, weighted by the axial force of every load beyond
// them (a suffix sum, as the centrifugal tension of DESIGN.md §1), and the
// part of each load's own element up to its station: O(1) per load and per
// element, never a dense row.

#include "flexbeam/model/BeamModel.h"

#include "flexbeam/model/detail/Quadrature.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {

namespace {

using Gram = Eigen::Map<const Eigen::Matrix4d>;

// int_a^b N2'^T N2' within one element (exact: degree 4, 5-point Gauss),
// column by column.
std::array<double, 16> gramOf(const BeamMesh& mesh, double a, double b) {
    std::array<double, 16> out{};
    if (b <= a)
        return out;
    Eigen::Map<Eigen::Matrix4d> G(out.data());
    const double h = 0.5 * (b - a);
    for (int g = 0; g < detail::kGauss; ++g) {
        const ElementShape sh = mesh.shapeAt(a + h * (1 + detail::kGaussX[g]));
        const Eigen::Map<const Eigen::Vector4d> d(sh.dn2);
        G.noalias() += (h * detail::kGaussW[g]) * d * d.transpose();
    }
    return out;
}

// The in-plane (w2, psi) and out-of-plane (w3, chi) DOF indices of element
// e, in the Hermite functions' order; -1 for a clamped or absent DOF.
struct ElementDofs {
    int i2[4], i3[4];
};
ElementDofs dofsOf(const BeamMesh& mesh, int e) {
    using D = BeamMesh::Dof;
    return {{mesh.dofIndex(e, D::Transverse), mesh.dofIndex(e, D::Slope),
             mesh.dofIndex(e + 1, D::Transverse), mesh.dofIndex(e + 1, D::Slope)},
            {mesh.dofIndex(e, D::OutOfPlane), mesh.dofIndex(e, D::OutOfPlaneSlope),
             mesh.dofIndex(e + 1, D::OutOfPlane),
             mesh.dofIndex(e + 1, D::OutOfPlaneSlope)}};
}

Eigen::Vector4d gather(const int (&idx)[4], const Eigen::VectorXd& q) {
    Eigen::Vector4d v;
    for (int r = 0; r < 4; ++r)
        v[r] = idx[r] >= 0 ? q[idx[r]] : 0.0;
    return v;
}

void scatter(const int (&idx)[4], const Eigen::Vector4d& v, double scale,
             Eigen::VectorXd& Q) {
    for (int r = 0; r < 4; ++r)
        if (idx[r] >= 0)
            Q[idx[r]] += scale * v[r];
}

// int (w2'^2 + w3'^2) and its rate over a part of an element whose Gram
// matrix is G, from the element's DOFs.
// (the out-of-plane family only if @p both: a planar beam has none).
std::pair<double, double> slopeSquares(const Gram& G, const int (&i2)[4],
                                       const int (&i3)[4], bool both,
                                       const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd) {
    const Eigen::Vector4d a2 = gather(i2, q);
    const Eigen::Vector4d G2 = G * a2;
    double v = a2.dot(G2), r = 2 * gather(i2, qd).dot(G2);
    if (both) {
        const Eigen::Vector4d a3 = gather(i3, q);
        const Eigen::Vector4d G3 = G * a3;
        v += a3.dot(G3);
        r += 2 * gather(i3, qd).dot(G3);
    }
    return {v, r};
}

// Q += scale * int (w2' N2' + w3' N3') over a part of an element (Gram G).
void addSlopeGradient(const Gram& G, const int (&i2)[4], const int (&i3)[4], bool both,
                      const Eigen::VectorXd& q, double scale, Eigen::VectorXd& Q) {
    if (scale == 0)
        return;
    scatter(i2, G * gather(i2, q), scale, Q);
    if (both)
        scatter(i3, G * gather(i3, q), scale, Q);
}

template <int N>
void addRow(const int (&idx)[N], const double (&a)[N], double scale, Eigen::VectorXd& Q) {
    if (scale == 0)
        return;
    for (int r = 0; r < N; ++r)
        if (idx[r] >= 0)
            Q[idx[r]] += scale * a[r];
}

void checkAscending(const char* function, double s, double previous, double L) {
    if (!(s >= 0 && s <= L))
        throw std::invalid_argument(std::string("flexbeam::BeamModel::") + function +
                                    ": station " + std::to_string(s) +
                                    " m must lie in [0, L] = [0, " + std::to_string(L) +
                                    "] m");
    if (s < previous)
        throw std::invalid_argument(std::string("flexbeam::BeamModel::") + function +
                                    ": stations must be ascending, got " +
                                    std::to_string(s) + " m after " +
                                    std::to_string(previous) + " m");
}

} // namespace

SectionMotion BeamModel::motionOf(const ElementShape& sh, double x,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  double wc, double wcDot) const {
    SectionMotion m;
    m.position = Eigen::Vector3d(x + detail::dotRow(sh.idx1, sh.n1, q) + wc,
                                 detail::dotRow(sh.idx2, sh.n2, q),
                                 detail::dotRow(sh.idx3, sh.n2, q));
    m.velocity = Eigen::Vector3d(detail::dotRow(sh.idx1, sh.n1, qd) + wcDot,
                                 detail::dotRow(sh.idx2, sh.n2, qd),
                                 detail::dotRow(sh.idx3, sh.n2, qd));
    const double psi = detail::dotRow(sh.idx2, sh.dn2, q);
    const double cp = std::cos(psi), sp = std::sin(psi);
    Eigen::Matrix3d Rz;
    Rz << cp, -sp, 0, sp, cp, 0, 0, 0, 1;
    if (isPlanar()) {
        // R_FS = Rz(psi): no out-of-plane slope, no twist.
        m.rotation = Rz;
        m.angularVelocity =
            detail::dotRow(sh.idx2, sh.dn2, qd) * Eigen::Vector3d::UnitZ();
        return m;
    }
    const double chi = detail::dotRow(sh.idx3, sh.dn2, q);
    const Eigen::Matrix3d Rzy =
        Rz * Eigen::AngleAxisd(-chi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    m.rotation = Rzy * Eigen::AngleAxisd(detail::dotRow(sh.idx4, sh.n1, q),
                                         Eigen::Vector3d::UnitX())
                           .toRotationMatrix();
    // R_FS = Rz(psi) Ry(-chi) Rx(phi): omega = psi' z + Rz (-chi' y) + Rz Ry (phi' x).
    m.angularVelocity = detail::dotRow(sh.idx2, sh.dn2, qd) * Eigen::Vector3d::UnitZ() -
                        detail::dotRow(sh.idx3, sh.dn2, qd) * Rz.col(1) +
                        detail::dotRow(sh.idx4, sh.n1, qd) * Rzy.col(0);
    return m;
}

void BeamModel::buildSlopeGram() {
    slopeGram_.clear();
    for (int e = 0; e < numElements(); ++e)
        slopeGram_.push_back(gramOf(mesh_, mesh_.nodes()[e], mesh_.nodes()[e + 1]));
}

LoadStations BeamModel::prepareStations(const std::vector<double>& stations) const {
    LoadStations p;
    p.stations = stations;
    double previous = 0;
    for (double s : stations) {
        checkAscending("prepareStations", s, previous, length());
        previous = s;
        const int e = mesh_.elementOf(s);
        p.element.push_back(e);
        p.shape.push_back(mesh_.shapeAt(s));
        p.partialGram.push_back(gramOf(mesh_, mesh_.nodes()[e], s));
    }
    return p;
}

void BeamModel::sectionMotions(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                               const std::vector<double>& stations,
                               std::vector<SectionMotion>& motions) const {
    sectionMotions(x, xd, prepareStations(stations), motions);
}

void BeamModel::sectionMotions(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                               const LoadStations& st,
                               std::vector<SectionMotion>& motions) const {
    Eigen::VectorXd qr, qdr; // the FE DOFs of a reduced beam
    if (isReduced()) {
        qr = toFE(x);
        qdr = toFE(xd);
    }
    const Eigen::VectorXd& q = isReduced() ? qr : x;
    const Eigen::VectorXd& qd = isReduced() ? qdr : xd;
    const bool ccm = options_.model == DeformationModel::CCM;
    const bool both = mesh_.families().outOfPlane;
    motions.resize(st.size());
    // Running int_0^{x_e} (w2'^2 + w3'^2) and its rate over whole elements.
    double whole = 0, wholeRate = 0;
    int eDone = 0;
    for (std::size_t i = 0; i < st.size(); ++i) {
        const int e = st.element[i];
        const ElementShape& sh = st.shape[i];
        double wc = 0, wcDot = 0;
        if (ccm) {
            for (; eDone < e; ++eDone) {
                const ElementDofs d = dofsOf(mesh_, eDone);
                const auto [v, r] =
                    slopeSquares(Gram(slopeGram_[eDone].data()), d.i2, d.i3, both, q, qd);
                whole += v;
                wholeRate += r;
            }
            const auto [v, r] = slopeSquares(Gram(st.partialGram[i].data()), sh.idx2,
                                             sh.idx3, both, q, qd);
            wc = -0.5 * (whole + v);
            wcDot = -0.5 * (wholeRate + r);
        }
        motions[i] = motionOf(sh, st.stations[i], q, qd, wc, wcDot);
    }
}

void BeamModel::generalizedLoad(const Eigen::VectorXd& x,
                                const std::vector<StationLoad>& loads,
                                const std::vector<SectionMotion>& motions,
                                GeneralizedLoad& out) const {
    std::vector<double> stations;
    for (const StationLoad& l : loads)
        stations.push_back(l.station);
    generalizedLoad(x, prepareStations(stations), loads, motions, out);
}

void BeamModel::generalizedLoad(const Eigen::VectorXd& x, const LoadStations& st,
                                const std::vector<StationLoad>& loads,
                                const std::vector<SectionMotion>& motions,
                                GeneralizedLoad& out) const {
    if (motions.size() != loads.size() || st.size() != loads.size())
        throw std::invalid_argument(
            "flexbeam::BeamModel::generalizedLoad: " + std::to_string(motions.size()) +
            " section motions and " + std::to_string(st.size()) + " stations for " +
            std::to_string(loads.size()) +
            " loads (sectionMotions() at the loads' stations)");
    out.onRoot.setZero();
    if (loads.empty()) {
        out.onCoordinates.resize(0);
        return;
    }
    Eigen::VectorXd qr; // the FE DOFs of a reduced beam
    if (isReduced())
        qr = toFE(x);
    const Eigen::VectorXd& q = isReduced() ? qr : x;
    const bool ccm = options_.model == DeformationModel::CCM;
    const bool both = mesh_.families().outOfPlane;
    // The FE generalized forces: in place (keeping its capacity) unless reduced.
    Eigen::VectorXd Qr;
    Eigen::VectorXd& Q = isReduced() ? Qr : out.onCoordinates;
    Q.setZero(numDofs());
    double axialBeyond = 0; // sum of f1 over the loads not yet passed
    for (const StationLoad& l : loads)
        axialBeyond += l.force.x();
    int eDone = 0;
    for (std::size_t i = 0; i < loads.size(); ++i) {
        const StationLoad& l = loads[i];
        const int e = st.element[i];
        const ElementShape& sh = st.shape[i];
        if (ccm)
            for (; eDone < e; ++eDone) {
                const ElementDofs d = dofsOf(mesh_, eDone);
                addSlopeGradient(Gram(slopeGram_[eDone].data()), d.i2, d.i3, both, q,
                                 -axialBeyond, Q);
            }
        const Eigen::Vector3d& f = l.force;
        const Eigen::Vector3d& m = l.moment;
        // The force through the centroid's displacement (w1, w2, w3) ...
        addRow(sh.idx1, sh.n1, f.x(), Q);
        addRow(sh.idx2, sh.n2, f.y(), Q);
        addRow(sh.idx3, sh.n2, f.z(), Q);
        // ... and its foreshortening up to the station in its own element.
        if (ccm)
            addSlopeGradient(Gram(st.partialGram[i].data()), sh.idx2, sh.idx3, both, q,
                             -f.x(), Q);
        axialBeyond -= f.x();
        // The couple through the section's virtual rotation Gamma (dphi,
        // dtheta_y, dtheta_z), theta_y = -chi, theta_z = psi.
        if (!m.isZero(0.0)) {
            addRow(sh.idx2, sh.dn2, m.z(), Q);
            if (!isPlanar()) {
                const double psi = detail::dotRow(sh.idx2, sh.dn2, q),
                             chi = detail::dotRow(sh.idx3, sh.dn2, q);
                const double cp = std::cos(psi), sp = std::sin(psi), cc = std::cos(chi),
                             sc = std::sin(chi);
                // Rz(psi) e_y and Rz(psi) Ry(-chi) e_x.
                const double gThetaY = -sp * m.x() + cp * m.y();
                const double gPhi = cp * cc * m.x() + sp * cc * m.y() + sc * m.z();
                addRow(sh.idx4, sh.n1, gPhi, Q);
                addRow(sh.idx3, sh.dn2, -gThetaY, Q);
            }
        }
        out.onRoot.head<3>() += motions[i].position.cross(f) + m;
        out.onRoot.tail<3>() += f;
    }
    if (isReduced())
        out.onCoordinates.noalias() = basis_.transpose() * Q;
}

UniformLoadOperators BeamModel::uniformLoadOperators(double from, double to) const {
    if (!(from >= 0 && to > from && to <= length()))
        throw std::invalid_argument(
            "flexbeam::BeamModel::uniformLoadOperators: the span [" +
            std::to_string(from) + ", " + std::to_string(to) +
            "] m must satisfy 0 <= from < to <= L = " + std::to_string(length()) + " m");
    UniformLoadOperators ops;
    ops.from = from;
    ops.to = to;
    const int n = numDofs();
    ops.C = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(n, 3);
    ops.cz = Eigen::VectorXd::Zero(n);
    ops.firstMoment = 0.5 * (to * to - from * from);
    const bool ccm = options_.model == DeformationModel::CCM;
    if (ccm)
        ops.K = BandMatrix(n, mesh_.halfBandwidth());
    // Cut at the nodes and at from and to: the integrands are polynomials
    // between the cuts (degree <= 5: 5-point Gauss is exact).
    std::vector<double> cuts = {0.0, from, to};
    for (double x : mesh_.nodes())
        cuts.push_back(x);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        const double a = cuts[c], b = cuts[c + 1], h = 0.5 * (b - a);
        if (!(b > a) || a >= to)
            continue;
        for (int g = 0; g < detail::kGauss; ++g) {
            const double s = a + h * (1 + detail::kGaussX[g]);
            const double w = h * detail::kGaussW[g];
            const ElementShape sh = mesh_.shapeAt(s);
            if (s >= from) {
                for (int r = 0; r < 2; ++r)
                    if (sh.idx1[r] >= 0)
                        ops.C(sh.idx1[r], 0) += w * sh.n1[r];
                for (int r = 0; r < 4; ++r) {
                    if (sh.idx2[r] >= 0) {
                        ops.C(sh.idx2[r], 1) += w * sh.n2[r];
                        ops.cz[sh.idx2[r]] += w * sh.dn2[r];
                    }
                    if (sh.idx3[r] >= 0)
                        ops.C(sh.idx3[r], 2) += w * sh.n2[r];
                }
            }
            if (ccm) {
                // l(s): the length of the span beyond s.
                const double beyond = to - std::max(s, from);
                detail::addOuter(ops.K, sh.idx2, sh.dn2, sh.idx2, sh.dn2, w * beyond);
                detail::addOuter(ops.K, sh.idx3, sh.dn2, sh.idx3, sh.dn2, w * beyond);
            }
        }
    }
    return ops;
}

Vector6d BeamModel::addUniformLoad(const UniformLoadOperators& ops,
                                   const Eigen::VectorXd& x, const Eigen::Vector3d& f,
                                   const Eigen::Vector3d& m, GeneralizedLoad& out,
                                   const Eigen::VectorXd* xd,
                                   double* coordinatePower) const {
    if (!isPlanar() && !m.isZero(0.0))
        throw std::invalid_argument(
            "flexbeam::BeamModel::addUniformLoad: a moment on a beam that bends out of "
            "its "
            "plane works through the section's rotation (about z_F too: the twist turns "
            "with the out-of-plane slope); evaluate it at stations (generalizedLoad())");
    Eigen::VectorXd qr; // the FE DOFs of a reduced beam
    if (isReduced())
        qr = toFE(x);
    const Eigen::VectorXd& q = isReduced() ? qr : x;
    double wc = 0; // int w_c dx over the span
    Eigen::VectorXd Kq;
    if (!detail::isEmpty(ops.K)) {
        Kq = detail::mul(ops.K, q);
        wc = -0.5 * q.dot(Kq);
    }
    if (out.onCoordinates.size() == 0)
        out.onCoordinates = Eigen::VectorXd::Zero(numCoordinates());
    // Q = C f + c_z m_z - f_x K q, on the FE DOFs (projected if reduced).
    if (!isReduced()) {
        out.onCoordinates.noalias() += ops.C * f;
        if (m.z() != 0)
            out.onCoordinates += m.z() * ops.cz;
        if (Kq.size() > 0)
            out.onCoordinates -= f.x() * Kq;
        if (xd && coordinatePower) {
            double p = (ops.C.transpose() * *xd).dot(f) + m.z() * ops.cz.dot(*xd);
            if (Kq.size() > 0)
                p -= f.x() * Kq.dot(*xd);
            *coordinatePower = p;
        }
    } else {
        Eigen::VectorXd Q = ops.C * f;
        if (m.z() != 0)
            Q += m.z() * ops.cz;
        if (Kq.size() > 0)
            Q -= f.x() * Kq;
        const Eigen::VectorXd Qx = basis_.transpose() * Q;
        out.onCoordinates += Qx;
        if (xd && coordinatePower)
            *coordinatePower = Qx.dot(*xd);
    }
    const Eigen::Vector3d firstMoment(ops.firstMoment + ops.C.col(0).dot(q) + wc,
                                      ops.C.col(1).dot(q), ops.C.col(2).dot(q));
    const double length = ops.to - ops.from;
    Vector6d W;
    W.head<3>() = firstMoment.cross(f) + length * m;
    W.tail<3>() = length * f;
    out.onRoot += W;
    return W;
}

Vector6d BeamModel::loadResultant(const std::vector<StationLoad>& loads,
                                  const std::vector<SectionMotion>& motions) {
    Vector6d W = Vector6d::Zero();
    for (std::size_t i = 0; i < loads.size() && i < motions.size(); ++i) {
        W.head<3>() += motions[i].position.cross(loads[i].force) + loads[i].moment;
        W.tail<3>() += loads[i].force;
    }
    return W;
}

} // namespace flexbeam
