#ifndef FLEXBEAM_APPLIED_LOADS_H
#define FLEXBEAM_APPLIED_LOADS_H
/** @file
Loads applied along a beam (point, distributed, per-section callbacks) as the
physics core sees them: forces and couples at stations of the beam, in the
root frame F, and their generalized forces, the virtual work through the
beam's displacement and rotation fields (source/DESIGN.md, "Loads on the
beam").

A load at station s is a force f acting at the deformed centroid
p(s) = (s + u1(s), u2(s), u3(s)) of the section and a couple m acting on the
section, both expressed in F. Its virtual work is
    dW = f . dp(s) + m . dtheta(s),
dp the variation of the centroid (the CCM's foreshortening
w_c(s) = -1/2 int_0^s (w2'^2 + w3'^2) included, so an axial force works
through the lateral slopes: its geometric stiffness) and dtheta the section's
virtual rotation, Gamma (dphi, -dchi, dpsi) with Gamma's columns
Rz(psi) Ry(-chi) e_x, Rz(psi) e_y, e_z (AttachedBody.h). The generalized
force on the coordinates is dW/dq; on the root frame it is the load's
spatial force about F's origin, (p x f + m; f): the power of the loads is
then exactly Q.qd + W_root.V, the sum over the loads of f.v + m.omega with
the sections' absolute velocities (tested).

A distributed load is a set of such point loads at quadrature points with
their weights (the Simbody layer's BeamLoad chooses the points: Gauss-
Legendre per interval between nodes and the load's breaks). */

#include "flexbeam/model/Spatial.h"

#include <Eigen/Core>

namespace flexbeam {

/** A force and a couple on the beam at one station, in the root frame F:
the force acts at the deformed centroid of the section, the couple on the
section. For a distributed load, its value per unit length times the
quadrature weight (N and N m). */
struct StationLoad {
    double station = 0;                              ///< s in [0, L], m
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< f, N, in F
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(); ///< m, N m, in F
};

/** The generalized forces of a set of StationLoads (BeamModel::
generalizedLoad()): on the beam's generalized coordinates, and on its root
frame F as a spatial force (moment about F's origin; force) in F. Both
enter BeamModel::evaluate(): the coordinates' equations and the beam's load
on its hub. */
struct GeneralizedLoad {
    /** dW/dx, size BeamModel::numCoordinates() (modal: Phi^T dW/dq); empty
    for no load. */
    Eigen::VectorXd onCoordinates;
    Vector6d onRoot = Vector6d::Zero(); ///< (sum p x f + m; sum f), in F
    /** True if nothing is applied. */
    bool empty() const { return onCoordinates.size() == 0 && onRoot.isZero(0.0); }
};

} // namespace flexbeam
#endif
