#ifndef FLEXBEAM_ATTACHED_BODY_H
#define FLEXBEAM_ATTACHED_BODY_H
/** @file
A rigid body attached to a section of the beam: the inertia of a body the beam
carries (see Beam::carry()), and a port through which loads enter the beam.

The section frame S at station s (undeformed arc length, m) has its origin at
the deformed centroid p_S = (s + u1(s), u2(s), u3(s)) in F (u1 includes the
CCM foreshortening w_c(s) = -1/2 int_0^s (w2'^2 + w3'^2)) and its axes turned
from F's by R_FS = Rz(psi(s)) Ry(-chi(s)) Rx(phi(s)): by the in-plane slope
psi = w2' about z, the out-of-plane slope chi = w3' about -y, then the twist
phi about the section's own axis. At zero deformation S is F shifted by s
along x_F. A planar beam has u3 = chi = phi = 0: S turns by psi about z_F.

The body's kinetic energy enters the beam's equations expanded to second
order in the deformation, exactly like the paper's tip mass (appendix A),
which is the special case of a point mass at the tip: a body with mass m and
centre of mass at S's origin and inertia diag(J_x, J_x, J_z) gives the same
equations as tipMass = m, tipRotaryInertia = J_z plus the constant rotational
inertia diag(J_x, J_x, 0). */

#include <Eigen/Core>

namespace flexbeam {

/** Mass properties of a rigid body fixed to the section frame S at station s. */
struct AttachedBody {
    /** Station s, m, in [0, L]. */
    double station = 0;
    /** Mass, kg; > 0. */
    double mass = 0;
    /** Mass centre, measured from S's origin and expressed in S, m. */
    Eigen::Vector3d massCenter = Eigen::Vector3d::Zero();
    /** Inertia about the mass centre, expressed in S, kg m^2; symmetric and
    positive semi-definite. */
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    /** A port without inertia: a section where loads enter the beam and
    whose motion is an output (the root of a beam clamped to this one,
    Beam's child constructor). mass, massCenter and inertia must then be
    zero. */
    bool massless = false;
};

/** Pose and velocity of an attached body's section frame S relative to the
root frame F, expressed in F. */
struct SectionMotion {
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< p_S, m
    /** R_FS = Rz(psi) Ry(-chi) Rx(phi). */
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< dp_S/dt in F, m/s
    /** Angular velocity of S relative to F, in F, rad/s. */
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
};

} // namespace flexbeam
#endif
