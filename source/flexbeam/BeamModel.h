#ifndef FLEXBEAM_BEAM_MODEL_H
#define FLEXBEAM_BEAM_MODEL_H
/** @file
The physics core of flexbeam: a planar finite-element Euler-Bernoulli beam
clamped in a moving frame F, with the second-order (CCM) or the traditional
linear (TLM) deformation field of Yang, Hong & Yu, J. Sound Vib. 266 (2003)
759-774. Plain C++/Eigen; no Simbody type appears here.

Frames and conventions (used throughout flexbeam):
- F is the beam's root frame. The beam is clamped at F's origin, lies along
  +x_F undeformed and deforms in F's x-y plane. Out of plane it is rigid.
- x in [0, L] is the undeformed arc-length coordinate (m).
- The deformation of the material point x is u1 (along x_F) and u2 (along
  y_F), eqs (10)-(14): u1 = w1 + w_c, u2 = w2, w_c = -1/2 int_0^x (w2')^2
  (CCM; the TLM sets w_c = 0).
- Hub motion enters as the spatial velocity V = (omega, v) and the effective
  spatial acceleration A = (alpha, a - g) of frame F, all expressed in F:
  omega and alpha are F's angular velocity/acceleration, v and a the velocity
  and acceleration of F's origin, g the gravity vector (m/s^2, expressed in F).
- Spatial 6-vectors are ordered (angular; linear), like Simbody's SpatialVec.
  The beam's force on the hub, W = (moment about F's origin; force), is in F.

Degrees of freedom (the vector q, SI units, m and rad): nodes 1..n (node 0 is
clamped), each carrying (w1, w2, psi) with axial DOFs or (w2, psi) without;
global index = (node - 1) * dofsPerNode() + local index, see dofIndex().

The equations of motion are the Lagrange equations of the kinetic energy
expanded to second order in the deformation, as the paper does:
    M qdd = f(q, qd, V) - E(q) A                        (q equations, eq. 24)
    W = W_applied - (M_rig(q) A + b(q, qd, V) + E(q)^T qdd)   (hub reaction)
M is constant, symmetric positive definite and banded; E has three non-zero
columns (alpha_z, a_x, a_y). Evaluation costs O(n); with modal reduction
(ModalOptions) the same equations run on projected k x k operators, O(k^2). */

#include "flexbeam/BandMatrix.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace flexbeam {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/** Which deformation field the beam uses. */
enum class DeformationModel {
    /** Consistent complete model: second-order field with the foreshortening
    w_c (eqs 10-15); captures dynamic stiffening. */
    CCM,
    /** Traditional linear model: w_c = 0, S = 0, D0 = D1 = 0 (section 3.5). */
    TLM
};

/** Uniform cross-section properties of the beam. */
struct BeamSection {
    /** Mass per unit length rho, kg/m; must be > 0. */
    double massPerLength = 0;
    /** Axial stiffness E*A_r, N; must be > 0 when axial DOFs are modelled
    (ignored otherwise, may then be 0). */
    double axialStiffness = 0;
    /** Bending stiffness E*I, N m^2; must be > 0. */
    double bendingStiffness = 0;
};

/** Modal reduction: q = Phi eta with k mass-normalized modes of the FE beam
(tip mass included), so that the beam has k coordinates instead of the
numDofs() FE DOFs. The FE model stays the source of truth: every operator is
projected (Galerkin), and outputs are computed from q = Phi eta.

Which basis: the default, fixed-interface normal modes of the non-rotating
beam (K phi = omega^2 M phi), is right when the hub's spin is small against
the first frequency or varies a lot. Modes of the beam spinning at a
reference rate (spinRate, stiffness K + Omega^2 (r D0 + D1 - M), CCM) are
better when the beam spins near a known steady rate, where the centrifugally
stiffened mode shapes differ from the clamped ones. */
struct ModalOptions {
    /** Use the reduction. */
    bool enabled = false;
    /** Number of modes k, 1 <= k <= numDofs(); or set cutoffFrequency. */
    int numModes = 0;
    /** Keep every mode below this frequency, rad/s (> 0); NaN: use numModes. */
    double cutoffFrequency = std::numeric_limits<double>::quiet_NaN();
    /** Reference spin rate Omega about z_F for the basis, rad/s; 0: the
    non-rotating modes. */
    double spinRate = 0;
    /** Distance r of F's origin from the reference spin axis, m (>= 0), along
    -x_F (the paper's hub radius r_A). */
    double spinRadius = 0;
};

/** Everything about a beam except its section and where it is attached. */
struct BeamOptions {
    /** Undeformed length L, m; must be > 0. */
    double length = 0;
    /** Number of equal elements n >= 1; ignored when elementLengths is set. */
    int numElements = 8;
    /** Optional element lengths (m, each > 0, summing to length within 1e-9 L),
    root to tip. Overrides numElements when not empty. */
    std::vector<double> elementLengths;
    /** CCM (default) or TLM. */
    DeformationModel model = DeformationModel::CCM;
    /** Model the axial DOF w1 (linear shape functions, stiffness EA). Without
    it the beam is inextensible (w1 = 0) and the stiff axial modes are absent. */
    bool axialDofs = false;
    /** Tip mass m_t, kg; >= 0 (appendix A). */
    double tipMass = 0;
    /** Position L_t of the tip mass along the undeformed beam, m, in (0, L].
    NaN (default) means L. */
    double tipMassPosition = std::numeric_limits<double>::quiet_NaN();
    /** Rotary inertia of the tip body about F's z axis, kg m^2, >= 0; it turns
    with the slope psi(L_t). (The paper neglects it.) */
    double tipRotaryInertia = 0;
    /** Rayleigh mass-proportional damping b1, 1/s, >= 0 (eq. 35). As in the
    paper it multiplies the beam's own consistent mass matrix (eq. 19), not
    the tip mass. */
    double rayleighMass = 0;
    /** Rayleigh stiffness-proportional damping b2, s, >= 0 (eq. 35). */
    double rayleighStiffness = 0;
    /** Linear air drag beta1, N s/m^2 (force per length per absolute
    velocity), >= 0 (eq. 36, 38-39). Acts on the beam, not on the tip mass. */
    double linearDrag = 0;
    /** Quadratic air drag beta2, N s^2/m^3, >= 0, with the paper's
    simplification (eq. 41): the speed factor is that of the undeformed point
    moving with the hub. */
    double quadraticDrag = 0;
    /** Deflection considered significant for error control, m; > 0. NaN
    (default) means 0.01 L. The Z weights of a Simbody integrator are derived
    from it. */
    double deflectionScale = std::numeric_limits<double>::quiet_NaN();
    /** Divergence limit, m; > 0. NaN (default) means L. A nodal transverse
    deflection beyond it (or any non-finite deformation) stops the
    simulation with an error that says so: the small-deformation model no
    longer describes the beam (the TLM above its critical spin rate, for
    instance, diverges). */
    double divergenceLimit = std::numeric_limits<double>::quiet_NaN();
    /** Optional modal reduction (default off: all FE DOFs). */
    ModalOptions modal;
};

/** Checks @p section and @p options; throws std::invalid_argument naming the
parameter, the value and the rule at the first violation. */
void validateBeamInput(const BeamSection& section, const BeamOptions& options);

/** Shape functions of one element at one point: linear N1 for w1 (2 values)
and Hermite cubics N2 for w2 (4 values, order v_a, psi_a, v_b, psi_b), with
their x-derivatives. Indices are global DOF indices, -1 for a clamped DOF or
an absent axial DOF. */
struct ElementShape {
    int idx1[2];
    double n1[2], dn1[2];
    int idx2[4];
    double n2[4], dn2[4], ddn2[4];
};

/** Point mass on the beam (m kg at undeformed position x m). */
struct PointMass {
    double mass;
    double x;
};

/** Integrals of a mass-like distribution mu (line density plus point masses)
against the shape functions: the building blocks of eqs (18)-(23) and
(A.1)-(A.7). The geometric matrices D0, D1 (eq. 22) are assembled banded with
the swapped integration order int c(x) q^T S(x) q dx = int C(s) w2'(s)^2 ds,
C(s) = int_s^L c(x) dx (+ point masses beyond s). Mat is BandMatrix for the
FE model and a dense k x k matrix for a modally reduced one. */
template <class Mat>
struct MassMomentsT {
    double mass = 0;         ///< int mu dx, kg
    double firstMoment = 0;  ///< int mu x dx, kg m
    double secondMoment = 0; ///< int mu x^2 dx, kg m^2 (J_i about F's origin)
    Eigen::VectorXd u01, u02, u11, u12; ///< eq. (21): int mu N_k, int mu x N_k
    Mat m11, m22, m12;                  ///< int mu N1^T N1, N2^T N2, N1^T N2 (= R)
    Mat d0, d1;                         ///< eq. (22) (empty for the TLM)
    Mat mass_qq;                        ///< m11 + m22 + rotary term (eq. 19)
    double rotaryInertia = 0;           ///< J_t about z at the tip body, kg m^2
    Eigen::VectorXd slopeRow;           ///< psi(L_t) = slopeRow . q (rotary term)
};
using MassMoments = MassMomentsT<BandMatrix>;

/** Inertia of a mass distribution at a given deformation, to second order:
first mass moment c, rotational inertia about F's origin, and the coupling
columns of E (see BeamModel). */
struct InertiaAtQ {
    double mass = 0;
    Eigen::Vector3d c;      ///< int mu p dx, kg m, in F
    Eigen::Matrix3d inertia; ///< about F's origin, kg m^2, in F
    Eigen::VectorXd eAz, eAx, eAy; ///< columns of E for alpha_z, a_x, a_y
    Eigen::VectorXd m12q, m21q, d0q, d1q; ///< products reused by the caller
    /** 6x6 rigid spatial inertia about F's origin (angular; linear). */
    Matrix6d spatialInertia() const;
};

/** Result of one evaluation of the beam equations for given (q, qd, V): the
accelerations and the force on the hub are affine in the effective hub
acceleration A = (alpha, a - g) (in F):
    qdd = qdd0 - Y * (A[2], A[3], A[4])
    W   = W0 + Lambda * A   (beam's force on the hub, in F, about F's origin)
Lambda is minus the condensed ("articulated") inertia of the beam. */
struct BeamDynamics {
    Eigen::VectorXd qdd0;
    Eigen::Matrix<double, Eigen::Dynamic, 3> Y;
    Vector6d W0;
    Matrix6d Lambda;
    /** qdd for a given effective hub acceleration A (in F). */
    Eigen::VectorXd accelerations(const Vector6d& A) const;
};

/** Kinematic state of the root frame F: spatial velocity V = (omega, v) of F
(v: velocity of F's origin), expressed in F. */
struct FrameMotion {
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    Vector6d spatial() const {
        Vector6d s;
        s << omega, velocity;
        return s;
    }
};

/** Power budget of the non-conservative beam forces at one instant, W. */
struct DissipationBreakdown {
    double rayleigh = 0;
    double linearDrag = 0;
    double quadraticDrag = 0;
    double total() const { return rayleigh + linearDrag + quadraticDrag; }
};

namespace detail {
/** Everything the equations of motion need, in one coordinate system: the
FE DOFs (Mat = BandMatrix) or the modal coordinates (Mat = dense). */
template <class Mat, class Factor>
struct Operators {
    MassMomentsT<Mat> inertia;   ///< beam + tip mass (+ rotary inertia)
    MassMomentsT<Mat> unitLine;  ///< unit line density: linear drag
    std::vector<MassMomentsT<Mat>> dragStations; ///< hat densities: quadratic drag
    Mat stiffness;               ///< K (eq. 20)
    Mat beamMass;                ///< rho-only M for Rayleigh b1 (eq. 35)
    Factor massFactor;           ///< factored inertia.mass_qq
};
/** Dense Cholesky with the BandCholesky interface. */
struct DenseCholesky {
    Eigen::MatrixXd l;
    DenseCholesky() = default;
    explicit DenseCholesky(const Eigen::MatrixXd& a);
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
};
using FeOperators = Operators<BandMatrix, BandCholesky>;
using ModalOperators = Operators<Eigen::MatrixXd, DenseCholesky>;
} // namespace detail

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
    costs O(k^2), independent of n). */
    BeamModel(const BeamSection& section, const BeamOptions& options);

    const BeamSection& section() const { return section_; }
    const BeamOptions& options() const { return options_; }
    double length() const { return options_.length; }
    int numElements() const { return int(nodes_.size()) - 1; }
    /** 3 with axial DOFs (w1, w2, psi), else 2 (w2, psi). */
    int dofsPerNode() const { return options_.axialDofs ? 3 : 2; }
    /** Number of FE DOFs: numElements() * dofsPerNode(). */
    int numDofs() const { return numElements() * dofsPerNode(); }
    /** Number of generalized coordinates: k with modal reduction, else numDofs(). */
    int numCoordinates() const { return isReduced() ? int(basis_.cols()) : numDofs(); }
    bool isReduced() const { return options_.modal.enabled; }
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
    const std::vector<double>& nodes() const { return nodes_; }
    /** Tip-mass position L_t, m. */
    double tipMassPosition() const { return tipX_; }

    enum class Dof { Axial = 0, Transverse = 1, Slope = 2 };
    /** FE index of DOF @p d at @p node (1..n); -1 for node 0 (clamped) or an
    axial DOF when axial DOFs are off. */
    int dofIndex(int node, Dof d) const;

    /** Shape functions at undeformed position x in [0, L]. */
    ElementShape shapeAt(double x) const;

    /** FE inertia moments of beam plus tip mass (and tip rotary inertia). */
    const MassMoments& inertia() const { return fe_.inertia; }
    /** FE stiffness K, eq. (20), banded. */
    const BandMatrix& stiffness() const { return fe_.stiffness; }
    /** FE mass matrix M = M_qq (eqs 19, A.3 and the rotary term), banded SPD. */
    const BandMatrix& mass() const { return fe_.inertia.mass_qq; }
    const BandCholesky& massFactor() const { return fe_.massFactor; }

    /** Assembles the FE moments of an arbitrary distribution: line density
    @p lineDensity(x) (may be empty: none) plus @p points. Exact for line
    densities that are polynomials of degree <= 2 between consecutive
    @p densityBreaks (and element nodes). */
    MassMoments assembleMoments(const std::function<double(double)>& lineDensity,
                                const std::vector<PointMass>& points, double rotaryInertia = 0,
                                const std::vector<double>& densityBreaks = {}) const;

    /** FE: inertia of @p mm at deformation @p q, to second order. */
    InertiaAtQ inertiaAt(const MassMoments& mm, const Eigen::VectorXd& q) const;
    /** FE: generalized momentum of distribution @p mm: (p_q, P) with p_q =
    dT2/dqd and P = (angular momentum about F's origin; linear momentum), in F. */
    std::pair<Eigen::VectorXd, Vector6d> momentum(const MassMoments& mm,
                                                  const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& qd,
                                                  const FrameMotion& V) const;

    /** Generalized: evaluates the equations of motion (see BeamDynamics). */
    BeamDynamics evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                          const FrameMotion& V) const;
    /** Generalized momentum of beam and tip: (dT2/dxd, P), P as in momentum(). */
    std::pair<Eigen::VectorXd, Vector6d> generalizedMomentum(const Eigen::VectorXd& x,
                                                             const Eigen::VectorXd& xd,
                                                             const FrameMotion& V) const;
    /** Generalized mass and stiffness products M x, K x. */
    Eigen::VectorXd multiplyByMass(const Eigen::VectorXd& x) const;
    Eigen::VectorXd multiplyByStiffness(const Eigen::VectorXd& x) const;
    /** Generalized coupling columns E(x) = (alpha_z, a_x, a_y) columns. */
    Eigen::Matrix<double, Eigen::Dynamic, 3> couplingColumns(const Eigen::VectorXd& x) const;

    /** Generalized: kinetic energy of beam and tip (second order, eq. 16), J. */
    double kineticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                         const FrameMotion& V) const;
    /** Generalized: strain energy 1/2 x^T K x, eq. (17), J. */
    double strainEnergy(const Eigen::VectorXd& x) const;
    /** Generalized: spatial momentum of beam and tip about F's origin, in F
    (angular; linear), kg m^2/s and kg m/s. */
    Vector6d spatialMomentum(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                             const FrameMotion& V) const;
    /** Generalized: first mass moment c = int mu p dx of beam and tip (second
    order), in F, kg m; the mass centre is c / totalMass(). */
    Eigen::Vector3d firstMassMoment(const Eigen::VectorXd& x) const;
    double totalMass() const { return fe_.inertia.mass; }
    /** Generalized: power dissipated by Rayleigh damping and drag (>= 0), W. */
    DissipationBreakdown dissipation(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                     const FrameMotion& V) const;

    /** FE: deformation (u1, u2) at undeformed position x in [0, L], in F, m;
    u1 includes the foreshortening w_c in the CCM. O(number of elements). */
    Eigen::Vector2d displacement(const Eigen::VectorXd& q, double x) const;
    /** FE: slope psi = dw2/dx at x, rad. */
    double slope(const Eigen::VectorXd& q, double x) const;

    /** The divergence limit in use, m (BeamOptions::divergenceLimit or L). */
    double divergenceLimit() const;
    /** FE: limit - max nodal |w2|, m: negative once the beam has diverged. */
    double divergenceMargin(const Eigen::VectorXd& q) const;
    /** FE: empty if @p q, @p qd are finite and every nodal transverse
    deflection is below limit * (1 - slack); otherwise a sentence saying what
    diverged. */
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
    BeamSection section_;
    BeamOptions options_;
    std::vector<double> nodes_;
    double tipX_ = 0;
    detail::FeOperators fe_;
    detail::ModalOperators modal_;
    Eigen::MatrixXd basis_;
    Eigen::VectorXd modalFrequencies_;

    int elementOf(double x) const;
    void buildModalBasis();
};

} // namespace flexbeam
#endif
