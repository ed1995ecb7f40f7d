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

#include "flexbeam/model/BandMatrix.h"
#include "flexbeam/model/BeamMesh.h"
#include "flexbeam/model/Spatial.h"

#include <Eigen/Core>
#include <array>
#include <vector>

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

/** Stations where loads act, prepared once (BeamModel::prepareStations())
for evaluations at many states: each station's element, its shape
functions and the slopes' Gram matrix of its element up to the station,
int_{x_e}^{s} N2'^T N2' (the foreshortening's partial integral), so that an
evaluation computes no shape function. */
struct LoadStations {
    std::vector<double> stations;         ///< ascending, in [0, L], m
    std::vector<int> element;             ///< the element of each station
    std::vector<ElementShape> shape;      ///< the shape functions at each station
    /** int_{x_e}^{s} N2'^T N2' dx, 1/m (Hermite functions of the element),
    a 4 x 4 matrix column by column (plain arrays: no fixed-size Eigen type
    in a container of a public header, which a user's `using namespace
    SimTK` would make ambiguous). */
    std::vector<std::array<double, 16>> partialGram;
    std::size_t size() const { return stations.size(); } ///< number of stations
};

/** A distributed load that is constant along its span [from, to] in the
root frame F (force f and moment m per unit length, in F), as operators
prepared once (BeamModel::uniformLoadOperators()): its generalized forces
are then exact and cost O(n) with no quadrature point,
    Q = C f + c_z m_z - f_x K q        (K: the foreshortening, CCM only)
    W = (int p dx x f + m (to - from); f (to - from)),
    int p dx = (int x dx + C_x.q - 1/2 q^T K q, C_y.q, C_z.q),
with C the consistent load vectors of unit forces along x_F, y_F, z_F, c_z
that of a unit moment about z_F and K = int l(s) (N2'^T N2' + N3'^T N3') ds,
l(s) the length of the span beyond s. A dead load (constant in Ground) is
the same with f = R_FG f_G at each evaluation. A moment on a beam that
bends out of its plane works through the section's rotation, which is not
linear in q (even m_z: the twist turns with the out-of-plane slope): such
loads are evaluated at quadrature points instead (BeamModel::
generalizedLoad()); a planar beam takes m_z through its slope and passes
m_x, m_y to its root. */
struct UniformLoadOperators {
    double from = 0;                            ///< the span's start, m
    double to = 0;                              ///< the span's end, m
    Eigen::Matrix<double, Eigen::Dynamic, 3> C; ///< FE, N per (N/m)
    Eigen::VectorXd cz;                         ///< FE, for m_z
    BandMatrix K;                               ///< FE; empty for the TLM
    double firstMoment = 0;                     ///< int_from^to x dx, m^2
};

} // namespace flexbeam
#endif
