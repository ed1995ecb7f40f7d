#ifndef FLEXBEAM_BEAM_MODEL_H
#define FLEXBEAM_BEAM_MODEL_H
/** @file
The physics core of flexbeam: a finite-element Euler-Bernoulli beam clamped
in a moving frame F, with the second-order (CCM) or the traditional linear
(TLM) deformation field of Yang, Hong & Yu, J. Sound Vib. 266 (2003)
759-774, bending in its plane (the paper's beam) and, as options, out of
its plane and in torsion. Plain C++/Eigen; no Simbody type appears here.

Frames and conventions (used throughout flexbeam):
- F is the beam's root frame. The beam is clamped at F's origin and lies
  along +x_F undeformed; "in-plane" is F's x-y plane. Without the
  out-of-plane and torsion options the beam is rigid out of that plane.
- x in [0, L] is the undeformed arc-length coordinate (m).
- The deformation of the material point x is u1 (along x_F), u2 (along
  y_F) and u3 (along z_F), eqs (10)-(14) extended to both planes:
  u1 = w1 + w_c, u2 = w2, u3 = w3, w_c = -1/2 int_0^x (w2'^2 + w3'^2)
  (CCM; the TLM sets w_c = 0). The section at x turns by
  Rz(w2') Ry(-w3') Rx(phi) relative to F: bent by the slopes, then twisted.
- Hub motion enters as the spatial velocity V = (omega, v) and the effective
  spatial acceleration A = (alpha, a - g) of frame F, all expressed in F:
  omega and alpha are F's angular velocity/acceleration, v and a the velocity
  and acceleration of F's origin, g the gravity vector (m/s^2, expressed in F).
- Spatial 6-vectors are ordered (angular; linear), like Simbody's SpatialVec.
  The beam's force on the hub, W = (moment about F's origin; force), is in F.

Degrees of freedom (the vector q, SI units, m and rad): see BeamMesh.h.

The equations of motion are the Lagrange equations of the kinetic energy
expanded to second order in the deformation, as the paper does (one generic
form for every part of the beam, source/DESIGN.md §1a and §2):
    M qdd = f(q, qd, V) - E(q) A                        (q equations, eq. 24)
    W = W_applied - (M_rig(q) A + b(q, qd, V) + E(q)^T qdd)   (hub reaction)
M is constant, symmetric positive definite and banded; E has a column per
component of A. Evaluation costs O(n); with modal reduction (ModalOptions)
the same equations run on projected k x k operators, O(k^2). */

#include "flexbeam/model/AppliedLoads.h"
#include "flexbeam/model/AttachedBody.h"
#include "flexbeam/model/BandMatrix.h"
#include "flexbeam/model/BeamDynamics.h"
#include "flexbeam/model/BeamMesh.h"
#include "flexbeam/model/BeamOptions.h"
#include "flexbeam/model/MassMoments.h"
#include "flexbeam/model/SectionLoads.h"
#include "flexbeam/model/SectionProfile.h"
#include "flexbeam/model/Spatial.h"
#include "flexbeam/model/detail/ExactField.h"
#include "flexbeam/model/detail/Operators.h"
#include "flexbeam/model/detail/SecondOrderInertia.h"

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace flexbeam {

/** A finite-element beam: mesh, assembled constant operators and the
evaluation of its equations of motion for a given motion of its root frame.
Immutable after construction.

Coordinates. The beam's generalized coordinates x (size numCoordinates())
are the FE DOFs q, or, with modal reduction (BeamOptions::modal), the modal
coordinates eta with q = Phi eta (units m sqrt(kg): the modes are
mass-normalized). Functions documented "generalized" take and return x;
functions documented "FE" work on q. toFE() maps x to q. */
class BeamModel {
public:
    /** Validates the input (see validateBeamInput), assembles the mesh and
    the constant operators, factors M once and, with modal reduction, builds
    the basis and projects every operator (after which the right-hand side
    costs O(k^2), independent of n). @p bodies are rigid bodies attached to
    sections of the beam (AttachedBody.h): their inertia is part of the
    beam's equations and each is a port of BeamDynamics, in this order.
    Throws std::invalid_argument for a station outside [0, L], a mass that
    is not positive, or an inertia that is not symmetric positive
    semi-definite. */
    BeamModel(const SectionProfile& section, const BeamOptions& options,
              std::vector<AttachedBody> bodies = {},
              std::vector<AttachedBody> basisBodies = {});
    /** Rigid bodies whose inertia the modal basis includes but the
    equations do not (second constructor argument list): the structure
    beyond a piece of a beam split into floating frames, lumped at the
    piece's child ports, so that the piece's modes are those of the piece
    loaded by what it carries. The basis is then M-orthonormalized again in
    the model's own mass matrix; modalFrequencies() are those of the beam
    with these bodies. Ignored without modal reduction. */
    const std::vector<AttachedBody>& basisBodies() const { return basisBodies_; }

    /** The section of a uniform beam (throws std::logic_error when it varies
    along x: use sectionAt()). */
    const BeamSection& section() const { return profile_.uniform(); }
    /** The section properties along the beam, as given (SectionProfile.h). */
    const SectionProfile& profile() const { return profile_; }
    /** The section at arc length @p x (m; the tip side at a step). */
    BeamSection sectionAt(double x) const { return profile_.at(x); }
    const BeamOptions& options() const { return options_; } ///< as given
    double length() const { return options_.length; }       ///< L, m
    /** The mesh: nodes, DOF numbering, shape functions. */
    const BeamMesh& mesh() const { return mesh_; }
    int numElements() const { return mesh_.numElements(); } ///< n
    /** DOFs per node (BeamMesh.h): 2 (w2, psi), plus w1, (w3, chi), phi
    for the families that are on. */
    int dofsPerNode() const { return mesh_.dofsPerNode(); }
    /** Whether the beam deforms only in F's x-y plane. */
    bool isPlanar() const { return mesh_.isPlanar(); }
    /** Number of FE DOFs: numElements() * dofsPerNode(). */
    int numDofs() const { return mesh_.numDofs(); }
    /** Number of generalized coordinates: k with modal reduction, else numDofs(). */
    int numCoordinates() const { return isReduced() ? int(basis_.cols()) : numDofs(); }
    bool isReduced() const { return options_.modal.enabled; } ///< modal reduction on
    /** The kinetic energy in use: SecondOrder or ExactField
    (BeamOptions::inertia; Automatic is SecondOrder here). */
    InertiaModel inertiaModel() const {
        return exact_ ? InertiaModel::ExactField : InertiaModel::SecondOrder;
    }
    /** The largest rotation of a section relative to F at the nodes,
    sqrt(psi^2 + chi^2) of the bending slopes (the range indicator of
    BeamOptions::rangeLimit), rad, for generalized coordinates @p x.
    O(n) (O(n k) with modal reduction), no allocation. */
    double maxLocalRotation(const Eigen::Ref<const Eigen::VectorXd>& x) const;
    /** The bending slopes (psi, chi) at the nodes 0 ... n for generalized
    coordinates @p x, rad (chi = 0 for a planar beam). */
    Eigen::Matrix<double, 2, Eigen::Dynamic> nodalSlopes(const Eigen::VectorXd& x) const;
    /** The modal basis Phi (numDofs() x k, mass-normalized); empty if not reduced. */
    const Eigen::MatrixXd& modalBasis() const { return basis_; }
    /** Frequencies of the kept modes, rad/s (of the reference-spin stiffness
    when ModalOptions::spinRate != 0); empty if not reduced. */
    const Eigen::VectorXd& modalFrequencies() const { return modalFrequencies_; }
    /** q = Phi x (or x itself without reduction). */
    Eigen::VectorXd toFE(const Eigen::VectorXd& x) const;
    /** Generalized coordinates closest to FE DOFs q in the mass norm:
    eta = Phi^T M q (or q itself without reduction). */
    Eigen::VectorXd fromFE(const Eigen::VectorXd& q) const;

    /** Undeformed node positions x_0 = 0 < ... < x_n = L, m. */
    const std::vector<double>& nodes() const { return mesh_.nodes(); }
    /** Tip-mass position L_t, m. */
    double tipMassPosition() const { return tipX_; }
    /** The attached rigid bodies, in port order. */
    const std::vector<AttachedBody>& attachedBodies() const { return bodies_; }
    int numAttachedBodies() const { return int(bodies_.size()); } ///< p
    /** Generalized: pose and velocity of attached body @p j's section frame
    relative to F (exact for the model's field: foreshortening included in
    the CCM). */
    SectionMotion sectionMotion(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                int j) const;

    using Dof = BeamMesh::Dof; ///< node DOF kinds
    /** FE index of DOF @p d at @p node (1..n); -1 for node 0 (clamped) or a
    DOF of a family that is off. */
    int dofIndex(int node, Dof d) const { return mesh_.dofIndex(node, d); }

    /** Shape functions at undeformed position x in [0, L]. */
    ElementShape shapeAt(double x) const { return mesh_.shapeAt(x); }

    /** FE inertia moments of the centroid's mass distribution: beam plus
    tip mass (the translational part of the kinetic energy). */
    const MassMoments& inertia() const { return moments_; }
    /** FE stiffness K, eq. (20), banded. */
    const BandMatrix& stiffness() const { return fe_.stiffness; }
    /** FE mass matrix M = M_qq (eqs 19, A.3, the sections' and the tip body's
    rotational inertia and the attached bodies), banded SPD; with
    InertiaModel::ExactField the mass matrix at q = 0. */
    const BandMatrix& mass() const { return fe_.kinetic.M; }
    /** Cholesky factor of mass(), computed once. */
    const BandCholesky& massFactor() const { return fe_.massFactor; }

    /** Generalized: evaluates the equations of motion (see BeamDynamics). */
    BeamDynamics evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                          const FrameMotion& V) const;
    /** The same with loads applied along the beam (AppliedLoads.h): @p
    applied.onCoordinates joins the generalized forces of the coordinates'
    equations and @p applied.onRoot the beam's load on its hub (both in the
    share of everything but the damping, BeamDynamics::Share). */
    BeamDynamics evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                          const FrameMotion& V, const GeneralizedLoad& applied) const;

    /** @name Loads along the beam (AppliedLoads.h)
    The two steps of applying loads: the sections' motion where the loads
    act (what a load function needs), then the loads' generalized forces.
    Both sweep the beam once, O(n + number of stations), and keep the
    capacity of their output vectors (no allocation per station). */
    ///@{
    /** Generalized: the section frames at @p stations (ascending, each in
    [0, L], m) relative to F with their rates, as sectionMotionAt() gives
    them one by one (the CCM's foreshortening and its rate included).
    Throws std::invalid_argument for a station outside [0, L] or out of
    order. */
    void sectionMotions(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                        const std::vector<double>& stations,
                        std::vector<SectionMotion>& motions) const;
    /** Generalized: the generalized forces of @p loads (ascending stations,
    in F) at coordinates @p x, with @p motions the sectionMotions() at their
    stations (for the moments about F's origin): the virtual work through
    the beam's field (AppliedLoads.h), exact for the model's field, the
    foreshortening's geometric stiffness included. Throws
    std::invalid_argument for sizes that do not match or stations out of
    order. */
    void generalizedLoad(const Eigen::VectorXd& x, const std::vector<StationLoad>& loads,
                         const std::vector<SectionMotion>& motions,
                         GeneralizedLoad& out) const;
    /** Prepares @p stations (ascending, each in [0, L], m) for the two
    functions below: their elements, shape functions and partial Gram
    matrices (LoadStations). Throws std::invalid_argument for a station
    outside [0, L] or out of order. */
    LoadStations prepareStations(const std::vector<double>& stations) const;
    /** sectionMotions() at prepared stations: no shape function computed. */
    void sectionMotions(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                        const LoadStations& stations,
                        std::vector<SectionMotion>& motions) const;
    /** generalizedLoad() at prepared stations (@p loads[i] acts at
    stations.stations[i]). */
    void generalizedLoad(const Eigen::VectorXd& x, const LoadStations& stations,
                         const std::vector<StationLoad>& loads,
                         const std::vector<SectionMotion>& motions,
                         GeneralizedLoad& out) const;
    /** The operators of a load constant along [@p from, @p to] in F
    (UniformLoadOperators), exact (Gauss per element). Throws
    std::invalid_argument unless 0 <= from < to <= L. */
    UniformLoadOperators uniformLoadOperators(double from, double to) const;
    /** Generalized: adds the generalized forces of the uniform load of
    @p ops with force @p forcePerLength and moment @p momentPerLength per
    unit length (N/m, N m/m, in F) at coordinates @p x to @p out
    (onCoordinates sized numCoordinates() if it is empty): O(n), exact. A
    planar beam takes m_z through its slope and all of the moment on its
    root; a moment on a beam that bends out of its plane is refused
    (std::invalid_argument: evaluate it at stations). Returns this load's
    share of out.onRoot; with rates @p xd, sets @p coordinatePower to the
    power of its generalized forces on the coordinates (Q . xd), so that
    its whole power is that plus the returned wrench . V. */
    Vector6d addUniformLoad(const UniformLoadOperators& ops, const Eigen::VectorXd& x,
                            const Eigen::Vector3d& forcePerLength,
                            const Eigen::Vector3d& momentPerLength, GeneralizedLoad& out,
                            const Eigen::VectorXd* xd = nullptr,
                            double* coordinatePower = nullptr) const;
    /** The spatial force (moment about F's origin; force) of @p loads at
    the centroids of @p motions, in F: GeneralizedLoad::onRoot without the
    coordinates' part. */
    static Vector6d loadResultant(const std::vector<StationLoad>& loads,
                                  const std::vector<SectionMotion>& motions);
    ///@}
    /** Generalized momentum of beam, tip and attached bodies: (dT2/dxd, P),
    P = dT2/dV = (angular momentum about F's origin; linear momentum), in F. */
    std::pair<Eigen::VectorXd, Vector6d> generalizedMomentum(const Eigen::VectorXd& x,
                                                             const Eigen::VectorXd& xd,
                                                             const FrameMotion& V) const;
    /** M x (generalized: Phi^T M Phi x with modal reduction); M at q = 0
    with InertiaModel::ExactField. */
    Eigen::VectorXd multiplyByMass(const Eigen::VectorXd& x) const;
    /** K x (generalized: Phi^T K Phi x with modal reduction). */
    Eigen::VectorXd multiplyByStiffness(const Eigen::VectorXd& x) const;
    /** Generalized coupling matrix E(x) of the q equations M xdd = f - E A,
    a column per component of the effective frame acceleration A (n x 6). */
    Eigen::Matrix<double, Eigen::Dynamic, 6>
    couplingColumns(const Eigen::VectorXd& x) const;

    /** Generalized: kinetic energy of beam (centroid and sections), tip and
    attached bodies (second order, eq. 16; exact for InertiaModel::ExactField), J. */
    double kineticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                         const FrameMotion& V) const;
    /** Generalized: strain energy 1/2 x^T K x, eq. (17), J. */
    double strainEnergy(const Eigen::VectorXd& x) const;
    /** Generalized: spatial momentum of beam, tip and attached bodies about
    F's origin, in F (angular; linear), kg m^2/s and kg m/s. */
    Vector6d spatialMomentum(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                             const FrameMotion& V) const;
    /** Generalized: first mass moment c = int mu p dx of beam, tip and
    attached bodies (second order), in F, kg m; the mass centre is
    c / totalMass(). */
    Eigen::Vector3d firstMassMoment(const Eigen::VectorXd& x) const;
    /** Mass of beam, tip and attached bodies, kg. */
    double totalMass() const { return totalMass_; }
    /** Generalized: power dissipated by Rayleigh damping and drag (>= 0), W. */
    DissipationBreakdown dissipation(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                     const FrameMotion& V) const;

    /** FE: deformation (u1, u2, u3) at undeformed position x in [0, L], in F,
    m; u1 includes the foreshortening w_c in the CCM, u3 = 0 for a planar
    beam. O(number of elements). */
    Eigen::Vector3d displacement(const Eigen::VectorXd& q, double x) const;
    /** FE: in-plane slope psi = dw2/dx at x, rad (the section's turn about z_F). */
    double slope(const Eigen::VectorXd& q, double x) const;
    /** FE: out-of-plane slope chi = dw3/dx at x, rad (the section turns by
    -chi about y_F); 0 for a planar beam. */
    double outOfPlaneSlope(const Eigen::VectorXd& q, double x) const;
    /** FE: twist phi at x, rad (about the section's axis); 0 without torsion. */
    double twist(const Eigen::VectorXd& q, double x) const;
    /** FE: the section's rotation R_FS = Rz(psi) Ry(-chi) Rx(phi) at x
    (AttachedBody.h). */
    Eigen::Matrix3d sectionRotation(const Eigen::VectorXd& q, double x) const;
    /** FE: (u2, u3) at x, m: displacement() without its axial component,
    O(1) (no foreshortening integral). */
    Eigen::Vector2d lateralDisplacement(const Eigen::VectorXd& q, double x) const;
    /** FE: pose of the deformed section at x in [0, L] relative to F and its
    rates, in F, for FE coordinates @p q and rates @p qd: the centroid
    (x + u1, u2, u3) and its velocity, R_FS = sectionRotation() and the
    section's angular velocity relative to F. Exact: the lateral field, the
    slopes and the twist are linear in q; u1's foreshortening rate is
    -int_0^x (w2' w2'_dot + w3' w3'_dot), integrated exactly in the same
    Gauss pass as w_c. O(elements up to x). */
    SectionMotion sectionMotionAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  double x) const;
    /** FE: in-plane curvature w2'' at x, 1/m (linear within each element). */
    double curvature(const Eigen::VectorXd& q, double x) const;
    /** FE: out-of-plane curvature w3'' at x, 1/m; 0 for a planar beam. */
    double outOfPlaneCurvature(const Eigen::VectorXd& q, double x) const;

    /** Generalized: the load that the part [@p station, L] of the beam (with
    the tip mass and body and the attached bodies at stations >= @p station)
    exerts on the rest, as a spatial force (moment about F's origin; force)
    in F: its gravity, drag and port wrenches minus the rate of its momentum,
    from its second-order kinetic energy (SectionLoads.h, source/DESIGN.md
    §8). @p xdd are the accelerations, @p A the effective acceleration
    (alpha, a - g) of F, in F, @p portWrenches the wrenches on the beam at the
    attached bodies' sections (BeamDynamics; empty: none). At station 0 it
    is the beam's whole load on its hub, W of BeamDynamics. @p appliedBeyond
    is the resultant of the loads applied along the beam on [station, L]
    (loadResultant(), about F's origin, in F). Allocates and
    assembles O(n): an output, not for the right-hand side. Throws
    std::invalid_argument for a station outside [0, L] or sizes that do not
    match. */
    Vector6d outboardLoad(double station, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd,
                          const FrameMotion& V, const Vector6d& A,
                          const std::vector<Vector6d>& portWrenches = {},
                          const Vector6d& appliedBeyond = Vector6d::Zero()) const;
    /** Generalized: the section loads at @p station (SectionLoads.h: outboard
    part on inboard part, in the section frame) by @p method. The arguments
    are those of outboardLoad(); the Displacement method uses only @p x,
    except for the axial force of a beam without axial DOFs. */
    SectionLoads sectionLoads(double station, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd,
                              const FrameMotion& V, const Vector6d& A,
                              const std::vector<Vector6d>& portWrenches = {},
                              SectionLoadMethod method =
                                  SectionLoadMethod::ForceSummation,
                              const Vector6d& appliedBeyond = Vector6d::Zero()) const;
    /** FE: the Displacement-method loads at @p station from q alone: M_z =
    EI_z w2'', M_y = -EI_y w3'', V_y = -EI_z w2''', V_z = -EI_y w3''', T = GJ
    phi' and N = EA w1' (N = 0 without axial DOFs), in the section frame, of
    the element containing the station (the left one at an interior node).
    Throws std::invalid_argument for a station outside [0, L]. */
    SectionLoads elasticSectionLoads(const Eigen::VectorXd& q, double station) const;

    /** The divergence limit in use, m (BeamOptions::divergenceLimit or L). */
    double divergenceLimit() const;
    /** FE: limit - max nodal transverse deflection (|w2|, |w3|), m: negative
    once the beam has diverged. */
    double divergenceMargin(const Eigen::VectorXd& q) const;
    /** FE: empty if @p q, @p qd are finite and every nodal transverse
    deflection (w2 and w3) is below limit * (1 - slack); otherwise a sentence
    saying what diverged. */
    std::string checkDivergence(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                double slack = 0) const;

    /** Generalized: the static deflection shape under a transverse tip force
    (K q = F), scaled so that w2(L) = @p tipDeflection (m); with modal
    reduction its mass-norm projection, rescaled to the same tip deflection. */
    Eigen::VectorXd staticTipLoadShape(double tipDeflection) const;
    /** Clamped-free natural frequencies of the non-rotating FE beam with its
    tip mass, rad/s, ascending (dense eigen-solve: a diagnostic, O(n^3)). */
    Eigen::VectorXd naturalFrequencies() const;
    /** Integrator weights 1/(unit change) for z = (x, xd): a deflection of
    deflectionScale (a slope of deflectionScale/L) and rates of those times the
    first clamped frequency are equally significant. */
    Eigen::VectorXd stateWeights() const;

    /** Number of stations of the piecewise-linear speed factor of the
    quadratic drag (eq. 41): exact when the rigid speed varies linearly along
    the beam, as for any rotation about an axis normal to the beam's plane. */
    static constexpr int kDragStations = 9;

private:
    SectionProfile profile_;
    BeamOptions options_;
    BeamMesh mesh_;
    double tipX_ = 0;
    std::vector<AttachedBody> bodies_;
    std::vector<AttachedBody> basisBodies_;
    MassMoments moments_;
    double totalMass_ = 0;
    detail::FeOperators fe_;
    detail::ModalOperators modal_;
    /** int_e N2'^T N2' of each element (the foreshortening's whole-element
    integrals of the loads along the beam). */
    std::vector<std::array<double, 16>> slopeGram_; // 4 x 4, column by column
    bool exact_ = false;        ///< InertiaModel::ExactField
    detail::ExactField field_;  ///< its points and bodies (generalized coordinates)
    Eigen::MatrixXd basis_;
    Eigen::VectorXd modalFrequencies_;

    void buildModalBasis();
    /** slopeGram_ of the mesh (AppliedLoads.cpp). */
    void buildSlopeGram();
    /** The section at @p x with shape @p sh, given its foreshortening @p wc
    and rate @p wcDot (sectionMotionAt(), sectionMotions()). */
    SectionMotion motionOf(const ElementShape& sh, double x, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, double wc, double wcDot) const;
    /** FE T2 of the part [from, L] (outboardLoad()). */
    detail::SecondOrderInertia<BandMatrix> inertiaBeyond(double from) const;
    /** The tip mass's rotational inertia (TipInertia and tipRotaryInertia)
    as a massless body at the tip-mass station. */
    AttachedBody tipBody() const;
};

} // namespace flexbeam
#endif
