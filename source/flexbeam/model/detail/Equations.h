#ifndef FLEXBEAM_DETAIL_EQUATIONS_H
#define FLEXBEAM_DETAIL_EQUATIONS_H
// The beam's equations of motion for a given motion of its root frame (the
// Lagrange equations of the second-order kinetic energy, eqs 24-29 and
// A.1-A.7 generalized to 3-D frame motion). Not public API.

#include "flexbeam/model/AppliedLoads.h"
#include "flexbeam/model/BeamDynamics.h"
#include "flexbeam/model/BeamOptions.h"
#include "flexbeam/model/detail/ExactField.h"
#include "flexbeam/model/detail/Operators.h"

namespace flexbeam::detail {

/** Evaluates the equations of motion in the coordinates of @p ops (see
BeamDynamics), with the loads @p applied along the beam (none if null). */
template <class Ops>
BeamDynamics evaluateEquations(const Ops& ops, const BeamOptions& o,
                               const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const FrameMotion& V, const GeneralizedLoad* applied = nullptr);

/** The coupling matrix E(q) (n x 6, a column per component of the effective
frame acceleration A) of the q equations M qdd = f - E A. */
template <class Ops>
Eigen::Matrix<double, Eigen::Dynamic, 6> couplingMatrix(const Ops& ops,
                                                        const Eigen::VectorXd& q);

/** The same equations from the exact kinetic energy of the field
(ExactField.h, InertiaModel::ExactField): the Gram matrix at q is factored
per evaluation; stiffness and Rayleigh damping are those of @p ops. */
template <class Ops>
BeamDynamics evaluateExactEquations(const Ops& ops, const ExactField& field,
                                    const BeamOptions& o, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, const FrameMotion& V,
                                    const GeneralizedLoad* applied = nullptr);

} // namespace flexbeam::detail
#endif
