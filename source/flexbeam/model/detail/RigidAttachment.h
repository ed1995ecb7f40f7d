#ifndef FLEXBEAM_DETAIL_RIGID_ATTACHMENT_H
#define FLEXBEAM_DETAIL_RIGID_ATTACHMENT_H
// A rigid body fixed to the section frame S at station s (AttachedBody.h):
// the coefficients of its second-order kinetic energy, and the kinematics of
// the section as a port through which a wrench enters the beam. Not public API.
//
// Section kinematics (exact functions of q, source/DESIGN.md §1a). Let
// xi = S q = (w1, w2, w3, phi, theta_y, theta_z)(s), theta_y = -chi(s) =
// -w3'(s), theta_z = psi(s) = w2'(s), be the section's six displacements
// (linear in q) and w_c = -1/2 q^T Ds q its foreshortening (CCM; zero in the
// TLM). S's origin is at p_S = (s + w1 + w_c, w2, w3) in F and its axes are
// turned by R = Rz(theta_z) Ry(theta_y) Rx(phi): bent by the slopes, then
// twisted about its own (tangent) axis. Its angular velocity relative to F is
// omega_rel = Gamma(xi) (phid, theta_yd, theta_zd) with Gamma's columns
// Rz Ry e_x, Rz e_y, e_z.
//
// Second-order kinetic energy. The body's spatial velocity at S's origin in
// F's axes is, to second order,
//     V_B = X0 V + H xid + K(xi) V + w_c K_0 V + wcd h_0 + (omega_2; 0),
// with V = (omega, v) the velocity of F, X0 the shift from F's origin to
// (s, 0, 0), H xid = (phid, theta_yd, theta_zd; w1d, w2d, w3d), K(xi) V = (0;
// omega x (w1, w2, w3)), K_0 = K(e_x), h_0 = H e_0 and omega_2 = (-theta_z
// theta_yd, theta_z phid, -theta_y phid) the second-order part of
// omega_rel. Its spatial inertia about S's origin in F's axes is M(R) =
// R M_S R^T, expanded to second order in the rotation angles in the order of
// the product Rz Ry Rx. Expanding T = 1/2 V_B^T M V_B to second order in
// (q, qd), as the paper does for the tip mass, gives
//     T2 = 1/2 V^T A(q) V + qd^T E(q) V + 1/2 qd^T S^T C S qd,
//     A = A0 + sum xi_k A1_k + 1/2 sum xi_k xi_l A2_kl + w_c A1_0,
//     E = S^T (B0 + sum xi_k B1_k) - (Ds q) beta^T,   beta = B0.row(0),
// with the constant coefficient matrices of AttachmentCoefficients. This is
// the generic form of SecondOrderInertia.h, into which foldAttachment() adds
// the body. w_c only appears multiplied by zeroth-order coefficients: it acts
// like an axial displacement (the tension of the body's axial inertial load
// stiffens the beam through Ds). A planar beam has w3 = phi = theta_y = 0,
// and the expansion reduces to the rotation Rz(psi) of the paper's tip mass.

#include "flexbeam/model/AttachedBody.h"
#include "flexbeam/model/BandMatrix.h"
#include "flexbeam/model/BeamMesh.h"
#include "flexbeam/model/BeamOptions.h"
#include "flexbeam/model/Spatial.h"
#include "flexbeam/model/detail/Algebra.h"
#include "flexbeam/model/detail/SecondOrderInertia.h"

#include <Eigen/Core>

namespace flexbeam::detail {

/** Indices of the section displacements xi. */
enum SectionDof { kW1, kW2, kW3, kPhi, kThetaY, kThetaZ };

/** Constant coefficients of T2 for one attached body (see the file comment). */
struct AttachmentCoefficients {
    double mass = 0;
    double station = 0;
    Matrix6d A0, A1[6], A2[6][6]; ///< A2[k][l] = A2[l][k]
    Matrix6d B0, B1[6];           ///< rows: xid components; columns: V components
    Matrix6d C;                   ///< mass matrix of the section displacements xi
};

/** The coefficients of @p body (massless bodies allowed: a section's
rotational inertia). */
AttachmentCoefficients attachmentCoefficients(const AttachedBody& body);

/** An attached body's port in one coordinate system (FE DOFs or modal). */
template <class Mat> struct AttachmentOps {
    AttachmentCoefficients k;
    Eigen::Matrix<double, 6, Eigen::Dynamic> S; ///< xi = S q
    Mat Ds; ///< int_0^s (N2'^T N2' + N3'^T N3') dx; empty for the TLM
    /** M^-1 S^T (n x 6), the beam's response to unit loads on xi; set once
    the mass matrix is factored (precomputeSolves()). */
    Eigen::Matrix<double, Eigen::Dynamic, 6> MinvSt;
};

/** S (6 x numDofs) of station @p s on @p mesh. */
Eigen::Matrix<double, 6, Eigen::Dynamic> sectionRows(const BeamMesh& mesh, double s);

/** The foreshortening matrix Ds(s) = int_0^s (N2'^T N2' + N3'^T N3') dx
of station @p s on @p mesh (banded, exact: Gauss per element). */
BandMatrix foreshorteningMatrix(const BeamMesh& mesh, double s);

/** S and Ds of station @p body.station on @p mesh (Ds only for the CCM). */
AttachmentOps<BandMatrix> assembleAttachment(const BeamMesh& mesh, DeformationModel model,
                                             const AttachedBody& body);

/** Adds the body of coefficients @p k at the section rows @p S (and
foreshortening matrix @p Ds, empty for the TLM or a massless body), scaled by
@p weight, to the FE T2 @p t, whose banded matrices have half-bandwidth
@p kd. */
void foldAttachment(SecondOrderInertia<BandMatrix>& t, const AttachmentCoefficients& k,
                    const Eigen::Matrix<double, 6, Eigen::Dynamic>& S, const BandMatrix& Ds,
                    int kd, double weight = 1.0);

/** The section's state at (q, qd). */
struct SectionState {
    Vector6d xi, xid;       ///< section displacements and their rates
    Eigen::VectorXd dsq;    ///< Ds q (empty for the TLM)
    double wc = 0, wcd = 0; ///< foreshortening w_c(s) and its rate
    double qdDsqd = 0;      ///< qd^T Ds qd
};

template <class Mat>
SectionState sectionState(const AttachmentOps<Mat>& a, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd);

/** The section frame S as a port, all in F's axes at S's origin:
    V_S = T V + J qd   (absolute spatial velocity of S)
    A_S = T A + J qdd + kappa
with T the rigid shift from F's origin to S's, J the section's velocity
Jacobian (exact: the power of a wrench W at S is W.V_S, so J^T W and T^T W are
the wrench's generalized forces on q and on F) and kappa the velocity terms.
J's rows are omega: Gamma S_rot, v: S_disp - e_x (Ds q)^T
(sectionJacobianTimes()). */
struct SectionPort {
    Eigen::Vector3d position;        ///< p_S in F, m
    Eigen::Matrix3d rotation;        ///< R_FS
    Eigen::Vector3d velocity;        ///< dp_S/dt relative to F, in F
    Eigen::Vector3d angularVelocity; ///< omega_rel, in F
    Eigen::Matrix3d Gamma;           ///< omega_rel = Gamma (phid, theta_yd, theta_zd)
    Matrix6d T;                      ///< shift F origin -> S origin
    Vector6d kappa;
};

template <class Mat>
SectionPort sectionPort(const AttachmentOps<Mat>& a, const SectionState& st,
                        const FrameMotion& V);

/** J X for a matrix X with numCoordinates() rows (6 x X.cols()). */
template <class Mat>
Eigen::Matrix<double, 6, Eigen::Dynamic> sectionJacobianTimes(const AttachmentOps<Mat>& a,
                                                              const SectionState& st,
                                                              const SectionPort& port,
                                                              const Eigen::MatrixXd& X);

/** M^-1 J^T (n x 6): the accelerations of a unit wrench at the port. */
template <class Mat>
Eigen::Matrix<double, Eigen::Dynamic, 6> portResponse(const AttachmentOps<Mat>& a,
                                                      const SectionPort& port,
                                                      const Eigen::VectorXd& minvDsq);

} // namespace flexbeam::detail
#endif
