#ifndef FLEXBEAM_BEAM_OPTIONS_H
#define FLEXBEAM_BEAM_OPTIONS_H
/** @file
What a beam is made of and how it is modelled: section properties, options and
their validation. SI units throughout. */

#include "flexbeam/model/SectionLoads.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace flexbeam {

/** Which deformation field the beam uses. */
enum class DeformationModel {
    /** Consistent complete model: second-order field with the foreshortening
    w_c (eqs 10-15); captures dynamic stiffening. */
    CCM,
    /** Traditional linear model: w_c = 0, S = 0, D0 = D1 = 0 (section 3.5). */
    TLM
};

/** Which kinetic energy the equations of motion use. */
enum class InertiaModel {
    /** ExactField for the pieces of a beam split into floating frames and
    for beams clamped to beams (flexbeam::Beam decides), SecondOrder for
    every other beam. A BeamModel built directly treats it as SecondOrder. */
    Automatic,
    /** The paper's: the kinetic energy expanded to second order in the
    deformation (eq. 16, appendix A): constant banded mass matrix, O(n) per
    evaluation. Its articulated inertia (the beam's inertia as its root
    frame feels it) is positive only to second order: at a local deflection
    of a few per cent of a short piece it can turn indefinite, which a beam
    clamped to another beam cannot tolerate (README, "Large deflection"). */
    SecondOrder,
    /** The exact kinetic energy of the same displacement field (the
    foreshortening included in the velocity): mass matrix
    M(q) = int rho J^T J with J = dp/dq, factored at every evaluation.
    Positive definite at any deflection, and so is the articulated
    inertia; equal to SecondOrder to second order in the deformation
    (they differ by O(q^3)), exactly equal for the TLM without section
    inertia. Dense: O(n^3) per evaluation for n FE DOFs, O(m^2) per Gauss
    point for m modal coordinates; meant for short pieces and modal
    coordinates. */
    ExactField
};

/** Uniform cross-section properties of the beam. The section's principal
axes are those of the root frame F at rest (x_F along the beam); its shear
centre is at the centroid; Euler-Bernoulli (no shear deformation). */
struct BeamSection {
    /** Mass per unit length rho, kg/m; must be > 0. */
    double massPerLength = 0;
    /** Axial stiffness E*A_r, N; must be > 0 when axial DOFs are modelled
    (ignored otherwise, may then be 0). */
    double axialStiffness = 0;
    /** In-plane bending stiffness E*I_z (bending in the x-y plane of F, about
    z_F), N m^2; must be > 0. */
    double bendingStiffness = 0;
    /** Out-of-plane bending stiffness E*I_y (bending in the x-z plane, about
    y_F), N m^2; > 0 when BeamOptions::outOfPlaneBending is on. NaN (default)
    means equal to bendingStiffness (a round or square section). */
    double outOfPlaneBendingStiffness = std::numeric_limits<double>::quiet_NaN();
    /** Torsional stiffness G*J, N m^2; must be > 0 when BeamOptions::torsion
    is on (ignored otherwise). */
    double torsionalStiffness = 0;
    /** Polar mass moment of inertia per unit length rho*I_p about the beam's
    axis (j_x), kg m; must be > 0 when BeamOptions::torsion is on, >= 0
    otherwise. For a solid section rho*I_p = rho*I_y + rho*I_z. */
    double polarInertiaPerLength = 0;
    /** Mass moments of inertia per unit length of the section about its
    principal axes y and z (parallel to y_F, z_F at rest), rho*I_y and
    rho*I_z, kg m, >= 0; default 0. The section's rotational inertia is
    diag(rho I_p, rho I_y, rho I_z): it turns with the twist (with
    j_z != j_y, a spinning beam's centrifugal "propeller moment" acts on the
    twist) and, with BeamOptions::bendingRotaryInertia, also with the slopes
    (a Rayleigh beam). */
    double rotaryInertiaY = 0;
    double rotaryInertiaZ = 0; ///< see rotaryInertiaY
    /** Optional section data for stresses (Beam::calcMaxFibreStress()). */
    StressSection stress;
};

/** Rayleigh damping coefficients of one DOF family; NaN means the same as
BeamOptions::rayleighMass / rayleighStiffness. */
struct RayleighDamping {
    /** Mass-proportional b1, 1/s, >= 0 (NaN: BeamOptions::rayleighMass). */
    double mass = std::numeric_limits<double>::quiet_NaN();
    /** Stiffness-proportional b2, s, >= 0 (NaN: BeamOptions::rayleighStiffness). */
    double stiffness = std::numeric_limits<double>::quiet_NaN();
};

/** Rotational inertia of the tip body about the tip point (on the deformed
centroid at L_t), in the section's axes (F's axes at rest), kg m^2;
symmetric positive semi-definite. The body turns with the section (slopes
and twist). */
struct TipInertia {
    double xx = 0; ///< about x (the beam's axis)
    double yy = 0; ///< about y
    double zz = 0; ///< about z (adds to BeamOptions::tipRotaryInertia)
    double xy = 0; ///< product of inertia (tensor entry, not its negative)
    double xz = 0; ///< product of inertia
    double yz = 0; ///< product of inertia
};

/** Modal reduction: q = Phi eta with k mass-normalized modes of the FE beam
(tip mass and carried bodies included), so that the beam has k coordinates
instead of the numDofs() FE DOFs. The FE model stays the source of truth:
every operator is projected (Galerkin), and outputs are computed from
q = Phi eta.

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
    /** A default from the report interval @p dt (s, > 0): reduction on, every
    mode below the Nyquist frequency of the reports, cutoffFrequency = pi / dt
    rad/s (1 / (2 dt) Hz): the modes a record at that interval can show. In
    the quick validation this picks k = 6 for Example 4.2 (dt = 0.01 s) and
    k = 3 for Example 4.1 (dt = 1 ms); performance.md, "modal_nyquist",
    gives their errors and wall times. Throws std::invalid_argument for dt
    not positive and finite. */
    static ModalOptions resolvedBy(double dt);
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
    /** Model bending out of the beam's plane: the displacement w3 along z_F
    and its slope chi (Hermite cubics, stiffness EI_y), with the CCM's
    foreshortening of both planes. Off (default): the beam is rigid out of
    its x-y plane, exactly the paper's planar beam. */
    bool outOfPlaneBending = false;
    /** Model torsion: the twist phi of the sections about their axis (linear
    shape functions, stiffness GJ, inertia rho I_p). Off (default): the
    sections do not twist. */
    bool torsion = false;
    /** Include the sections' rotary inertia in bending: their rotational
    inertia diag(rho I_p, rho I_y, rho I_z) turns with the slopes as well as
    the twist (a Rayleigh beam; then rho I_p <= rho I_y + rho I_z and
    cyclically, as for any rigid body). Off (default): an Euler-Bernoulli
    beam without rotary inertia in bending, as in the paper; the sections'
    inertia turns with the twist only. */
    bool bendingRotaryInertia = false;
    /** Tip mass m_t, kg; >= 0 (appendix A). */
    double tipMass = 0;
    /** Position L_t of the tip mass along the undeformed beam, m, in (0, L].
    NaN (default) means L. */
    double tipMassPosition = std::numeric_limits<double>::quiet_NaN();
    /** Rotary inertia of the tip body about F's z axis, kg m^2, >= 0; it turns
    with the slope psi(L_t). (The paper neglects it.) */
    double tipRotaryInertia = 0;
    /** The tip body's full rotational inertia (adds to tipRotaryInertia); it
    turns with the section at L_t. Default zero. */
    TipInertia tipInertia;
    /** Rayleigh mass-proportional damping b1, 1/s, >= 0 (eq. 35). As in the
    paper it multiplies the beam's own consistent mass matrix (eq. 19), not
    the tip mass. */
    double rayleighMass = 0;
    /** Rayleigh stiffness-proportional damping b2, s, >= 0 (eq. 35). */
    double rayleighStiffness = 0;
    /** Rayleigh damping of the axial, out-of-plane and torsion DOF families
    (NaN entries: rayleighMass / rayleighStiffness, which damp in-plane
    bending). The damping matrix is sum over families of b1 M_f + b2 K_f,
    M_f the beam's own mass matrix (centroid and sections, not the tip or
    carried bodies) restricted to the family. */
    RayleighDamping axialDamping;
    RayleighDamping outOfPlaneDamping; ///< see axialDamping
    RayleighDamping torsionDamping;    ///< see axialDamping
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
    /** The second-order field's range: the largest rotation of a section
    relative to the beam's (each piece's) frame, rad; > 0 (infinity: no
    warning). Default 0.15 rad, where the unsplit elastica's tip is about
    1 % off (0.7 % at 0.12 rad, 10.5 % at 0.5 rad; the error grows like the
    rotation's square). Beyond it flexbeam warns once per beam, with the
    time and the number of floating frames that would bring it back
    (Beam::getLocalRotation(), README "Limits"). */
    double rangeLimit = 0.15;
    /** The out-of-plane load indicator of a planar beam (outOfPlaneBending
    off), which is rigid out of its x-y plane: when the specific force on it
    (gravity and the inertial load of F's rigid motion, at the root or the
    tip) normal to that plane exceeds this share of the in-plane one,
    flexbeam warns once per beam that the beam does not bend under it (a
    rotor blade with gravity along the rotor's axis; an arm moving in a
    horizontal plane). > 0; default 0.01 (1 %); infinity: no warning.
    Ignored by a beam that bends out of its plane. README "Limits". */
    double outOfPlaneLoadShare = 0.01;
    /** Optional modal reduction (default off: all FE DOFs). With
    floatingFrames > 1 it applies to each piece: numModes modes per piece (or
    every mode of a piece below cutoffFrequency), of the piece clamped in its
    own frame with the tip mass and carried bodies it holds and, lumped at
    its tip as a rigid body at rest, everything beyond it
    (BeamModel::basisBodies()). */
    ModalOptions modal;
    /** Number of floating frames k >= 1 (large deflection; a flexbeam::Beam
    option, a BeamModel is always one piece). With k > 1 the Beam is split
    into k pieces, each a beam clamped to the previous piece's tip section
    in its own frame, which follows that section's exact motion: each
    piece's second-order field then only has to describe the deformation
    relative to its own frame, so the kinematic error of the CCM falls as
    k grows while the mesh stays the same (README, "Large deflection").
    The elements are dealt out in order, numElements / k to each piece
    (the first numElements % k pieces get one more); k must not exceed the
    number of elements. The tip mass goes to the piece that holds its
    station. */
    int floatingFrames = 1;
    /** The kinetic energy of the equations of motion (InertiaModel):
    Automatic (default) uses the exact field's for the pieces of a split
    beam and for beams clamped to beams, the paper's second-order one
    otherwise. */
    InertiaModel inertia = InertiaModel::Automatic;
};

/** Checks @p section and @p options; throws std::invalid_argument naming the
parameter, the value and the rule at the first violation. */
void validateBeamInput(const BeamSection& section, const BeamOptions& options);
/** The section's part of validateBeamInput(): the rules of @p section for a
beam with @p options (which families need a positive stiffness). */
void validateBeamSection(const BeamSection& section, const BeamOptions& options);
/** The options' part of validateBeamInput(). */
void validateBeamOptions(const BeamOptions& options);

/** DOFs per node of a beam with @p options: 2 (w2, psi), plus 1 (w1), 2
(w3, chi), 1 (phi) for each family that is on. */
int dofsPerNodeOf(const BeamOptions& options);

namespace detail {
/** EI_y of @p s: outOfPlaneBendingStiffness, or bendingStiffness where that
is NaN ("as EI_z"); of a section's slope (SectionProfile::slopeAt) alike. */
inline double outOfPlaneStiffnessOf(const BeamSection& s) {
    return std::isnan(s.outOfPlaneBendingStiffness) ? s.bendingStiffness
                                                    : s.outOfPlaneBendingStiffness;
}
/** Throws std::invalid_argument "flexbeam: <parameter> must <rule>, got
<value> <unit>": the one format of every input error. */
[[noreturn]] void rejectInput(const std::string& parameter, double value,
                              const std::string& unit, const std::string& rule);
} // namespace detail

} // namespace flexbeam
#endif
