#include "flexbeam/model/detail/Damping.h"

#include "flexbeam/model/detail/SecondOrderInertia.h"

namespace flexbeam::detail {

namespace {

// Eq. (41): a linear drag whose per-length coefficient beta2 |v + omega x x e_x|
// is frozen at the rigid speed of the undeformed point; the speed factor is
// interpolated linearly between the stations (hat densities).
template <class Mat>
DragForces quadraticDrag(const std::vector<SecondOrderInertia<Mat>>& hats, double beta2,
                         double L, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const FrameMotion& V) {
    DragForces d;
    d.onCoordinates = Eigen::VectorXd::Zero(q.size());
    const int m = int(hats.size());
    for (int j = 0; j < m; ++j) {
        const double x = L * j / (m - 1);
        const double c =
            beta2 * (V.velocity + V.omega.cross(Eigen::Vector3d(x, 0, 0))).norm();
        if (c == 0)
            continue;
        const auto [pq, P] = momentumOf(hats[j], q, qd, V);
        d.onCoordinates -= c * pq;
        d.onHub -= c * P;
    }
    return d;
}

} // namespace

template <class Ops>
DragForces dragForces(const Ops& ops, const BeamOptions& o, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const FrameMotion& V) {
    DragForces d;
    d.onCoordinates = Eigen::VectorXd::Zero(q.size());
    if (o.linearDrag > 0) {
        const auto [pq, P] = momentumOf(ops.unitLine, q, qd, V);
        d.onCoordinates -= o.linearDrag * pq;
        d.onHub -= o.linearDrag * P;
    }
    if (o.quadraticDrag > 0) {
        const DragForces q2 =
            quadraticDrag(ops.dragStations, o.quadraticDrag, o.length, q, qd, V);
        d.onCoordinates += q2.onCoordinates;
        d.onHub += q2.onHub;
    }
    return d;
}

template <class Ops>
DissipationBreakdown dissipation(const Ops& ops, const BeamOptions& o,
                                 const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const FrameMotion& V) {
    DissipationBreakdown d;
    if (!isEmpty(ops.damping))
        d.rayleigh = bil(ops.damping, qd, qd);
    if (o.linearDrag > 0) {
        const auto [pq, P] = momentumOf(ops.unitLine, q, qd, V);
        d.linearDrag = o.linearDrag * (pq.dot(qd) + P.dot(V.spatial()));
    }
    if (o.quadraticDrag > 0) {
        const DragForces q2 =
            quadraticDrag(ops.dragStations, o.quadraticDrag, o.length, q, qd, V);
        d.quadraticDrag = -(q2.onCoordinates.dot(qd) + q2.onHub.dot(V.spatial()));
    }
    return d;
}

template DragForces dragForces(const FeOperators&, const BeamOptions&,
                               const Eigen::VectorXd&, const Eigen::VectorXd&,
                               const FrameMotion&);
template DragForces dragForces(const ModalOperators&, const BeamOptions&,
                               const Eigen::VectorXd&, const Eigen::VectorXd&,
                               const FrameMotion&);
template DissipationBreakdown dissipation(const FeOperators&, const BeamOptions&,
                                          const Eigen::VectorXd&, const Eigen::VectorXd&,
                                          const FrameMotion&);
template DissipationBreakdown dissipation(const ModalOperators&, const BeamOptions&,
                                          const Eigen::VectorXd&, const Eigen::VectorXd&,
                                          const FrameMotion&);

} // namespace flexbeam::detail
