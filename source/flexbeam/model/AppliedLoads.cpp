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
#include <stdexcept>
#include <string>

namespace flexbeam {

namespace {

// int_a^b (w2'^2 + w3'^2) and its rate 2 int_a^b (w2' w2'_dot + w3' w3'_dot)
// over a part of one element (exact: degree 4).
std::pair<double, double> slopeSquares(const BeamMesh& mesh, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd* qd, double a, double b) {
    double v = 0, r = 0;
    if (b <= a)
        return {0, 0};
    const double h = 0.5 * (b - a);
    for (int g = 0; g < detail::kGauss; ++g) {
        const ElementShape sh = mesh.shapeAt(a + h * (1 + detail::kGaussX[g]));
        const double w = h * detail::kGaussW[g];
        const double s2 = detail::dotRow(sh.idx2, sh.dn2, q),
                     s3 = detail::dotRow(sh.idx3, sh.dn2, q);
        v += w * (s2 * s2 + s3 * s3);
        if (qd)
            r += 2 * w *
                 (s2 * detail::dotRow(sh.idx2, sh.dn2, *qd) +
                  s3 * detail::dotRow(sh.idx3, sh.dn2, *qd));
    }
    return {v, r};
}

// Q += scale * int_a^b (w2' N2' + w3' N3') over a part of one element.
void addSlopeGradient(const BeamMesh& mesh, const Eigen::VectorXd& q, double a, double b,
                      double scale, Eigen::VectorXd& Q) {
    if (b <= a || scale == 0)
        return;
    const double h = 0.5 * (b - a);
    for (int g = 0; g < detail::kGauss; ++g) {
        const ElementShape sh = mesh.shapeAt(a + h * (1 + detail::kGaussX[g]));
        const double w = scale * h * detail::kGaussW[g];
        const double s2 = detail::dotRow(sh.idx2, sh.dn2, q),
                     s3 = detail::dotRow(sh.idx3, sh.dn2, q);
        for (int r = 0; r < 4; ++r) {
            if (sh.idx2[r] >= 0)
                Q[sh.idx2[r]] += w * s2 * sh.dn2[r];
            if (sh.idx3[r] >= 0)
                Q[sh.idx3[r]] += w * s3 * sh.dn2[r];
        }
    }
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

SectionMotion BeamModel::motionOf(const ElementShape& sh, double x, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, double wc, double wcDot) const {
    SectionMotion m;
    m.position = Eigen::Vector3d(x + detail::dotRow(sh.idx1, sh.n1, q) + wc,
                                 detail::dotRow(sh.idx2, sh.n2, q),
                                 detail::dotRow(sh.idx3, sh.n2, q));
    m.velocity = Eigen::Vector3d(detail::dotRow(sh.idx1, sh.n1, qd) + wcDot,
                                 detail::dotRow(sh.idx2, sh.n2, qd),
                                 detail::dotRow(sh.idx3, sh.n2, qd));
    const double psi = detail::dotRow(sh.idx2, sh.dn2, q),
                 chi = detail::dotRow(sh.idx3, sh.dn2, q);
    const Eigen::Matrix3d Rz =
        Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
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

void BeamModel::sectionMotions(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                               const std::vector<double>& stations,
                               std::vector<SectionMotion>& motions) const {
    const Eigen::VectorXd q = toFE(x), qd = toFE(xd);
    const bool ccm = options_.model == DeformationModel::CCM;
    const std::vector<double>& nodes = mesh_.nodes();
    motions.resize(stations.size());
    // Running int_0^{x_e} (w2'^2 + w3'^2) and its rate over whole elements.
    double whole = 0, wholeRate = 0;
    int eDone = 0;
    double previous = 0;
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const double s = stations[i];
        checkAscending("sectionMotions", s, previous, length());
        previous = s;
        const int e = mesh_.elementOf(s);
        double wc = 0, wcDot = 0;
        if (ccm) {
            for (; eDone < e; ++eDone) {
                const auto [v, r] = slopeSquares(mesh_, q, &qd, nodes[eDone], nodes[eDone + 1]);
                whole += v;
                wholeRate += r;
            }
            const auto [v, r] = slopeSquares(mesh_, q, &qd, nodes[e], s);
            wc = -0.5 * (whole + v);
            wcDot = -0.5 * (wholeRate + r);
        }
        motions[i] = motionOf(mesh_.shapeAt(s), s, q, qd, wc, wcDot);
    }
}

void BeamModel::generalizedLoad(const Eigen::VectorXd& x, const std::vector<StationLoad>& loads,
                                const std::vector<SectionMotion>& motions,
                                GeneralizedLoad& out) const {
    if (motions.size() != loads.size())
        throw std::invalid_argument(
            "flexbeam::BeamModel::generalizedLoad: " + std::to_string(motions.size()) +
            " section motions for " + std::to_string(loads.size()) +
            " loads (sectionMotions() at the loads' stations)");
    out.onRoot.setZero();
    if (loads.empty()) {
        out.onCoordinates.resize(0);
        return;
    }
    const Eigen::VectorXd q = toFE(x);
    const bool ccm = options_.model == DeformationModel::CCM;
    const std::vector<double>& nodes = mesh_.nodes();
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(numDofs());
    double axialBeyond = 0; // sum of f1 over the loads not yet passed
    for (const StationLoad& l : loads)
        axialBeyond += l.force.x();
    int eDone = 0;
    double previous = 0;
    for (std::size_t i = 0; i < loads.size(); ++i) {
        const StationLoad& l = loads[i];
        const double s = l.station;
        checkAscending("generalizedLoad", s, previous, length());
        previous = s;
        const int e = mesh_.elementOf(s);
        if (ccm)
            for (; eDone < e; ++eDone)
                addSlopeGradient(mesh_, q, nodes[eDone], nodes[eDone + 1], -axialBeyond, Q);
        const ElementShape sh = mesh_.shapeAt(s);
        const Eigen::Vector3d& f = l.force;
        const Eigen::Vector3d& m = l.moment;
        // The force through the centroid's displacement (w1, w2, w3) ...
        addRow(sh.idx1, sh.n1, f.x(), Q);
        addRow(sh.idx2, sh.n2, f.y(), Q);
        addRow(sh.idx3, sh.n2, f.z(), Q);
        // ... and its foreshortening up to the station in its own element.
        if (ccm)
            addSlopeGradient(mesh_, q, nodes[e], s, -f.x(), Q);
        axialBeyond -= f.x();
        // The couple through the section's virtual rotation Gamma (dphi,
        // dtheta_y, dtheta_z), theta_y = -chi, theta_z = psi.
        if (!m.isZero(0.0)) {
            const double psi = detail::dotRow(sh.idx2, sh.dn2, q),
                         chi = detail::dotRow(sh.idx3, sh.dn2, q);
            const Eigen::Matrix3d Rz =
                Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            const Eigen::Matrix3d Rzy =
                Rz * Eigen::AngleAxisd(-chi, Eigen::Vector3d::UnitY()).toRotationMatrix();
            const double gPhi = Rzy.col(0).dot(m), gThetaY = Rz.col(1).dot(m), gPsi = m.z();
            addRow(sh.idx4, sh.n1, gPhi, Q);
            addRow(sh.idx3, sh.dn2, -gThetaY, Q);
            addRow(sh.idx2, sh.dn2, gPsi, Q);
        }
        out.onRoot.head<3>() += motions[i].position.cross(f) + m;
        out.onRoot.tail<3>() += f;
    }
    if (isReduced())
        out.onCoordinates.noalias() = basis_.transpose() * Q;
    else
        out.onCoordinates = std::move(Q);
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
