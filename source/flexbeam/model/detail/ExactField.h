#ifndef FLEXBEAM_DETAIL_EXACT_FIELD_H
#define FLEXBEAM_DETAIL_EXACT_FIELD_H
// The exact kinetic energy of the model's displacement field
// (InertiaModel::ExactField, BeamOptions.h), evaluated by quadrature. Not
// public API.
//
// The beam's mass is a set of points and bodies fixed to sections: the
// centroid's line density at Gauss points (5 per interval between the nodes
// and the section's breaks) and its point masses (the tip mass), and rigid
// bodies at sections (the sections' rotational inertia at the same Gauss
// points, the tip body, the attached bodies). A point at station x is at
//     p(x, q) = (x + w1 - s, w2, w3),   s = 1/2 q^T Ds(x) q   (CCM; s = 0 TLM)
// in F, with Ds(x) = int_0^x (N2'^T N2' + N3'^T N3'), so its velocity relative
// to F is J q', J = [N1 - (Ds q)^T; N2; N3], and the velocity terms of its
// acceleration are (-q'^T Ds q', 0, 0). A body's section moves with the
// exact section kinematics of RigidAttachment.h. Then, with no truncation,
//     T = 1/2 sum_points mu |v + omega x p + J q'|^2
//       + 1/2 sum_bodies V_S^T M_F V_S,
// and the equations of motion follow from d'Alembert's principle with the
// exact accelerations (Kane's form of Lagrange's equations), written for
// the unknowns (A, q''):
//     M(q) q'' + E(q) A + h_q = Q,    W = -(A_rig(q) A + E^T q'' + h_A) + W_Q
// with the Gram matrix [[A_rig, E^T], [E, M]] = sum of U^T mu U, U = [T | J]:
// positive semi-definite at every q (positive definite in q), so the beam's
// articulated inertia A_rig - E^T M^-1 E is positive semi-definite at every
// deflection. Agrees with the second-order energy (SecondOrderInertia.h) to
// second order; the two differ by O(q^3).
//
// Storage is dense in the generalized coordinates (FE DOFs or modal
// coordinates): per point its rows N (3 x n) and Ds (n x n). Cost per
// evaluation O(points n^2 + n^3): meant for short pieces of a split beam and
// for modal coordinates.

#include "flexbeam/model/AttachedBody.h"
#include "flexbeam/model/BeamMesh.h"
#include "flexbeam/model/BeamOptions.h"
#include "flexbeam/model/SectionProfile.h"
#include "flexbeam/model/Spatial.h"
#include "flexbeam/model/detail/RigidAttachment.h"

#include <Eigen/Core>
#include <vector>

namespace flexbeam::detail {

/** A point mass of the centroid's distribution, in generalized coordinates. */
struct FieldPoint {
    double mass = 0;       ///< mu, kg (rho(x) times the Gauss weight, or a point mass)
    double dragLength = 0; ///< length the point stands for in drag integrals, m (0: none)
    double station = 0;    ///< x, m
    Eigen::Matrix<double, 3, Eigen::Dynamic> N; ///< (w1, w2, w3) = N q
    Eigen::MatrixXd Ds;                         ///< empty for the TLM
};

/** A rigid body (or massless lamina, or massless port) fixed to a section. */
struct FieldBody {
    AttachmentOps<Eigen::MatrixXd> section; ///< S and Ds (k.station set; k unused otherwise)
    double mass = 0;                        ///< kg
    Eigen::Vector3d massCenter = Eigen::Vector3d::Zero(); ///< in S, m
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    ///< about S's origin, in S, kg m^2
    bool hasInertia() const { return mass > 0 || inertia.cwiseAbs().maxCoeff() > 0; }
};

/** Everything the exact field needs, built once. */
struct ExactField {
    int numCoordinates = 0;
    std::vector<FieldPoint> points;
    std::vector<FieldBody> bodies; ///< the ports first (in port order), then the rest
    int numPorts = 0;              ///< bodies[0, numPorts) are the model's ports
};

/** What builds an ExactField: the mesh, the section and the options of the
model, its tip (point mass at tipX and the massless tip body), its attached
bodies (ports, in order), @p basis (n x k; empty: the FE DOFs themselves),
and the part [from, L] of the beam it describes (outboard loads). */
ExactField buildExactField(const BeamMesh& mesh, const SectionProfile& profile,
                           const BeamOptions& options, double tipX,
                           const AttachedBody& tipBody, const std::vector<AttachedBody>& bodies,
                           const Eigen::MatrixXd& basis, double from = 0);

/** A section's exact kinematics at a state: V_S = T V + J q', A_S = T A + J q'' +
kappa (RigidAttachment.h). */
struct BodyKinematics {
    SectionState state;
    SectionPort port;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
};

/** The Gram matrix and the velocity terms at one state (see the file comment). */
struct ExactInertia {
    Eigen::MatrixXd M;                          ///< n x n
    Eigen::Matrix<double, Eigen::Dynamic, 6> E; ///< n x 6
    Matrix6d A = Matrix6d::Zero();              ///< A_rig
    Eigen::VectorXd hq;                         ///< n
    Vector6d hA = Vector6d::Zero();
    double mass = 0;
    Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero(); ///< sum mu p, kg m
    double kinetic = 0;                                    ///< T, J
    Vector6d momentum = Vector6d::Zero(); ///< dT/dV (angular about F's origin; linear)
    Eigen::VectorXd generalizedMomentum;  ///< dT/dq'
    /** Drag: generalized force, force on F, and the power dissipated (>= 0). */
    Eigen::VectorXd dragOnCoordinates;
    Vector6d dragOnHub = Vector6d::Zero();
    double linearDragPower = 0, quadraticDragPower = 0;
    std::vector<BodyKinematics> ports; ///< the ports' kinematics, in port order
};

/** Evaluates the exact field at (q, q') for the root frame's velocity @p V,
with the drag coefficients of @p options. */
ExactInertia exactInertia(const ExactField& f, const BeamOptions& options,
                          const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const FrameMotion& V);

} // namespace flexbeam::detail
#endif
