#ifndef FLEXBEAM_DETAIL_DAMPING_H
#define FLEXBEAM_DETAIL_DAMPING_H
// The non-conservative beam forces of section 3.4: Rayleigh damping (eq. 35)
// and air drag (eqs 36-45), as generalized forces on the beam and its hub,
// and their power. Not public API.

#include "flexbeam/model/BeamDynamics.h"
#include "flexbeam/model/BeamOptions.h"
#include "flexbeam/model/detail/Operators.h"

#include <utility>

namespace flexbeam::detail {

/** Drag forces: generalized force on the deformation coordinates and the
spatial force on the hub (in F, about F's origin). */
struct DragForces {
    Eigen::VectorXd onCoordinates;
    Vector6d onHub = Vector6d::Zero();
};

/** Linear (beta1) and quadratic (beta2, eq. 41) drag of the beam moving with
(q, qd) on a root frame with velocity V; zero forces when both are off. */
template <class Ops>
DragForces dragForces(const Ops& ops, const BeamOptions& o, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const FrameMotion& V);

/** Power dissipated by Rayleigh damping and drag (>= 0). */
template <class Ops>
DissipationBreakdown dissipation(const Ops& ops, const BeamOptions& o,
                                 const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const FrameMotion& V);

} // namespace flexbeam::detail
#endif
