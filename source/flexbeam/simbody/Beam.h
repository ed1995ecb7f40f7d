#ifndef FLEXBEAM_BEAM_H
#define FLEXBEAM_BEAM_H
/** @file
Beam: a handle to one flexible beam of a BeamSubsystem. */

#include "flexbeam/model/BeamModel.h"
#include "flexbeam/simbody/BeamSubsystem.h"

#include <Simbody.h>
#include <limits>
#include <utility>
#include <vector>

namespace flexbeam {

/** One flexible beam clamped to a Simbody body (the hub).

The beam's root frame F is fixed on the hub body B at @p X_BF: the beam is
clamped at F's origin, lies along +x_F and deforms in F's x-y plane (see
BeamModel.h for the DOF order and the equations). For the paper's hub of
radius r_A, use X_BF = Transform(Vec3(r_A, 0, 0)).

The handle is cheap to copy; it stays valid as long as its system lives.
State accessors need the state realized to the stage noted (Model for the
deformation itself, Position for positions, Velocity for energies and
momenta). */
class Beam {
public:
    /** Adds a beam to @p beams, clamped to @p hub at frame X_BF, with the
    section properties @p section along it: a BeamSection (uniform) or a
    SectionProfile (a table, steps, a function of x; SectionProfile.h).
    Throws std::invalid_argument on bad section/options (see
    validateBeamInput; a table that does not span the beam's length) or if
    @p hub is Ground. */
    Beam(BeamSubsystem& beams, const SimTK::MobilizedBody& hub, const SimTK::Transform& X_BF,
         const SectionProfile& section, const BeamOptions& options);

    /** Adds a beam clamped to a section of another beam, @p parent (a T, a
    branched structure, a chain of beams): its root frame F is the parent's
    section frame S at arc length @p station (m, in [0, parent L]; the
    parent's whole length if it is split) turned by @p R_SF (F in S; the
    identity continues the parent's axis). F's origin is the deformed
    centroid of that section and F turns with it (CCM foreshortening and
    slopes included), exactly: no body, mass, inertia or stiffness is added
    to the model. The child's load on its root frame enters the parent as a
    wrench at the section, and both beams are solved in the one exact
    coupled solve of the subsystem; energies and momenta count each beam
    once. A child beam has no hub body of its own: getHubBodyIndex() is the
    body the chain's root beam is clamped to. Throws std::invalid_argument if
    @p parent belongs to another BeamSubsystem, for a station outside
    [0, L], floatingFrames > 1 (split the child by clamping pieces to each
    other) and the errors of the hub constructor. Beams can only be clamped
    to beams that exist already, so they form trees: a cycle cannot be
    built. */
    Beam(BeamSubsystem& beams, const Beam& parent, double station,
         const SimTK::Rotation& R_SF, const SectionProfile& section,
         const BeamOptions& options);

    /** @name Floating frames (BeamOptions::floatingFrames)
    A Beam made with floatingFrames = k > 1 is k pieces, piece i + 1
    clamped to piece i's tip section (the child constructor above). Every
    output that takes an arc length x in [0, L] addresses the whole beam;
    the tip outputs (getTipDeflection() and its kin) describe the whole
    beam's tip section in the first piece's root frame F, exactly (not to
    second order): deflection and axial displacement are the components of
    the tip's displacement along y_F and x_F (the axial one includes the
    shortening of a beam bent by a large angle), the slopes and twist are
    the angles psi, chi, phi of the tip section's rotation relative to F,
    R_FS = Rz(psi) Ry(-chi) Rx(phi) (psi = 90 degrees: the tip points along
    y_F). Unsplit, they are the model's second-order values (w2(L), w2'(L),
    ...). getQ() and its kin concatenate the pieces' coordinates in piece
    order; getModel() is the first piece's. */
    ///@{
    /** The range indicator: the largest rotation of a section relative to
    its beam's frame (each piece's, if split), sqrt(psi^2 + chi^2) at the
    nodes, rad (from Stage::Model). Beyond BeamOptions::rangeLimit the
    second-order field's kinematic error (third order in this rotation)
    is no longer small, and the subsystem warns once (std::cerr, with the
    time and getSuggestedFloatingFrames()). BeamMeasure::Quantity::
    LocalRotation is its Measure. */
    double getLocalRotation(const SimTK::State& state) const;
    /** The fewest floating frames (>= the current number, <= numElements)
    in which no section of the current shape would turn by more than
    BeamOptions::rangeLimit relative to its piece: the elements dealt out as
    BeamOptions::floatingFrames does, the shape's nodal slopes relative to
    the first frame. An estimate from this shape (the split beam's shape
    differs from the unsplit one's at large rotation): check
    getLocalRotation() again after splitting. If not even one piece per
    element is enough, numElements: such a shape is so far outside the
    range (an unsplit beam under a load it cannot carry in the second-order
    field) that its slopes say little about the true shape's, and one piece
    per element is the first try; the warning and
    BeamSubsystem::StaticSolution::RangeVerdict say so. */
    int getSuggestedFloatingFrames(const SimTK::State& state) const;
    /** Number of pieces (1 unless split into floating frames). */
    int getNumPieces() const;
    /** Piece @p i as a Beam handle of its own (0 <= i < getNumPieces()). */
    Beam getPiece(int i) const;
    /** Arc length where piece @p i starts, m. */
    double getPieceStart(int i) const;
    /** Undeformed length of the whole beam, m. */
    double getLength() const;
    /** Number of generalized coordinates of all pieces. */
    int getNumCoordinates() const;
    /** The tip section frame S(L) in the root frame F of the (first piece of
    the) beam (Stage::Position). */
    SimTK::Transform findTipSectionInRootFrame(const SimTK::State& state) const;
    /** Index of the beam this one is clamped to (child constructor), or -1
    if it is clamped to its hub body. */
    int getParentIndex() const;
    ///@}

    /** Makes the Simbody body @p body ride on this beam: its frame B follows
    the section frame S at station @p station (m, in [0, L]) with B = S X_SB
    (@p X_SB: B in S). S has its origin at the deformed centroid at the
    station (the CCM foreshortening included) and turns with the slope
    psi(station) about z_F; out of the beam's plane it is rigid (see
    AttachedBody.h). Users attach joints, further bodies and beams, forces
    and constraints to @p body as to any MobilizedBody.

    What is exact: the attachment at the acceleration level, solved with the
    beams' coupling, and the loads: everything Simbody puts on @p body
    (gravity, its children's joint reactions, forces, constraint forces) acts
    on the beam through the section's exact velocity Jacobian, so a tension
    along the beam stiffens it (CCM). @p body's own mass properties (read
    from its Body now) become part of the beam's second-order kinetic energy,
    exactly like the paper's tip mass; Simbody's rigid inertia of @p body is
    cancelled by the subsystem. Position and velocity of the attachment are
    kept by a critically damped drift control at rate @p stabilizationRate
    (rad/s; NaN, the default: the beam's first clamped frequency
    3.516 sqrt(EI/(rho L^4))); calcAttachmentError() shows the residue, which
    stays at the integrator's accuracy.

    Mobilizers that can follow: MobilizedBody::Free (any parent), or
    MobilizedBody::Planar on the beam's hub in the beam's plane (cheaper:
    3 mobilities). Place the body on its section before integrating with
    BeamSubsystem::assembleCarriedBodies(). The beam's model is rebuilt
    (getModel() then includes the carried inertia, and a modal basis its
    modes with it); returns the carried body's index k in this beam.

    Throws std::invalid_argument for a station outside [0, L], Ground, the
    beam's hub or an ancestor of it, a body already carried, a mobilizer that
    cannot follow, or a body without mass. */
    int carry(const SimTK::MobilizedBody& body, double station,
              const SimTK::Transform& X_SB = SimTK::Transform(),
              double stabilizationRate = std::numeric_limits<double>::quiet_NaN());
    /** Number of bodies this beam carries. */
    int getNumCarriedBodies() const;
    /** The mobilized body carried as number @p k (0 <= k < getNumCarriedBodies()). */
    SimTK::MobilizedBodyIndex getCarriedBodyIndex(int k) const;
    /** Station of carried body @p k, m. */
    double getCarriedBodyStation(int k) const;

    /** How far carried body k is from its section, in F's axes at S: the
    rotation vector from the section frame to the body's copy of it (rad),
    the offset of the body's S point from the section's origin (m), and the
    difference of their angular and linear velocities (Stage::Velocity). */
    struct AttachmentError {
        SimTK::Vec3 rotation;        ///< rad
        SimTK::Vec3 position;        ///< m
        SimTK::Vec3 angularVelocity; ///< rad/s
        SimTK::Vec3 velocity;        ///< m/s
    };
    /** The AttachmentError of carried body @p k; Stage::Velocity. */
    AttachmentError calcAttachmentError(const SimTK::State& state, int k) const;
    /** The section frame S at station x in [0, L] in Ground (origin at the
    deformed centroid, turned by the slope about z_F), Stage::Position. */
    SimTK::Transform findSectionTransformInGround(const SimTK::State& state, double x) const;

    /** Index of this beam in its subsystem. */
    int getIndex() const { return index_; }
    /** The physics model (mesh, operators). */
    const BeamModel& getModel() const;
    /** The hub body B the beam is clamped to. */
    SimTK::MobilizedBodyIndex getHubBodyIndex() const;
    /** X_BF: the root frame F in the hub body frame. */
    const SimTK::Transform& getRootFrameInHub() const;

    /** Generalized deformation coordinates (size getNumCoordinates()):
    the FE DOFs q (m and rad, order in BeamModel.h) or, with modal
    reduction, the modal coordinates eta (q = Phi eta). */
    SimTK::Vector getQ(const SimTK::State& state) const;
    /** Their rates. */
    SimTK::Vector getQDot(const SimTK::State& state) const;
    /** Accelerations of the coordinates getQ() returns (Stage::Acceleration):
    the beam's part of the system's state derivative. */
    SimTK::Vector getQDotDot(const SimTK::State& state) const;
    /** The FE DOFs q = Phi eta (= getQ() without modal reduction). */
    SimTK::Vector getFEDeformation(const SimTK::State& state) const;
    /** Sets the coordinates getQ() returns (size getNumCoordinates()). */
    void setQ(SimTK::State& state, const SimTK::Vector& q) const;
    /** Sets their rates. */
    void setQDot(SimTK::State& state, const SimTK::Vector& qd) const;

    /** In-plane transverse tip deflection u2(L) (along y_F), m. */
    double getTipDeflection(const SimTK::State& state) const;
    /** Out-of-plane tip deflection u3(L) (along z_F), m; 0 for a planar beam. */
    double getTipOutOfPlaneDeflection(const SimTK::State& state) const;
    /** d/dt of getTipDeflection(), m/s (Stage::Velocity): O(1) for a single
    piece (the lateral field is linear in q), calcSectionMotion() otherwise. */
    double getTipDeflectionRate(const SimTK::State& state) const;
    /** d/dt of getTipOutOfPlaneDeflection(), m/s (as getTipDeflectionRate()). */
    double getTipOutOfPlaneDeflectionRate(const SimTK::State& state) const;
    /** Axial tip displacement u1(L) in F (includes the foreshortening in the
    CCM), m. */
    double getTipAxialDisplacement(const SimTK::State& state) const;
    /** In-plane tip slope psi(L) = w2'(L), rad. */
    double getTipSlope(const SimTK::State& state) const;
    /** Out-of-plane tip slope chi(L) = w3'(L), rad (the tip section turns by
    -chi about y_F); 0 for a planar beam. */
    double getTipOutOfPlaneSlope(const SimTK::State& state) const;
    /** Tip twist phi(L), rad (about the section's axis); 0 without torsion. */
    double getTipTwist(const SimTK::State& state) const;
    /** Deformation (u1, u2, u3) at undeformed position x in [0, L], in F, m. */
    SimTK::Vec3 getDisplacement(const SimTK::State& state, double x) const;
    /** The deformed section at arc length x in [0, L] relative to the root
    frame F, in F, with its rates (Stage::Velocity): centroid position
    (x + u1, u2, u3) and velocity (m, m/s), R_FS and the section's angular
    velocity relative to F (rad/s). For a beam in floating frames the pieces'
    frames are included: position and R_FS are those of
    findSectionTransformInGround() seen from F. The rates of the tip outputs
    above (HistoryRecorder uses them) follow from it exactly. */
    SectionMotion calcSectionMotion(const SimTK::State& state, double x) const;
    /** Location of material point x in Ground, m (Stage::Position). */
    SimTK::Vec3 findPointLocationInGround(const SimTK::State& state, double x) const;

    /** Spatial velocity (omega, v) of F, in F (Stage::Velocity). */
    FrameMotion calcRootFrameMotion(const SimTK::State& state) const;
    /** Kinetic energy of beam, tip mass and carried bodies, second order
    (eq. 16), J. (BeamSubsystem::calcKineticEnergy() subtracts what the matter
    subsystem counts for carried bodies.) */
    double calcKineticEnergy(const SimTK::State& state) const;
    /** Strain energy (eq. 17), J. */
    double calcStrainEnergy(const SimTK::State& state) const;
    /** Gravitational potential energy of beam and tip, zero at Ground's
    origin, J (Stage::Position). */
    double calcGravityPotentialEnergy(const SimTK::State& state) const;
    /** Power dissipated by Rayleigh damping and drag, W (>= 0). */
    double calcDissipatedPower(const SimTK::State& state) const;
    /** Spatial momentum of beam, tip and carried bodies (second order) about
    Ground's origin, in Ground (angular kg m^2/s; linear kg m/s). */
    SimTK::SpatialVec calcMomentumAboutGroundOrigin(const SimTK::State& state) const;

    /** @name Loads along the beam (Stage::Acceleration)
    Section forces, the root reaction and fibre stresses: outputs computed
    only when asked for (they cost nothing otherwise). Sign convention and
    frames: SectionLoads.h and the README ("Loads along the beam"). Each
    throws std::logic_error if @p state is not realized to
    Stage::Acceleration and std::invalid_argument for a station outside
    [0, L]. */
    ///@{
    /** The loads at station @p x (m, in [0, L]) in the section frame S
    (findSectionTransformInGround()): what the outboard part [x, L] (with
    the tip mass and the carried bodies on it) exerts on the inboard part.
    ForceSummation (default): the outboard part's gravity, drag and carried
    loads minus the rate of its momentum, consistent with the equations of
    motion at any mesh; O(n) work and allocation per call. Displacement:
    EI w'' and its derivatives, O(1), converging under mesh refinement (see
    the README for measured orders). At x = 0, F and S coincide and
    ForceSummation gives the beam's load on its hub (calcRootReaction()). */
    SectionLoads calcSectionLoads(const SimTK::State& state, double x,
                                  SectionLoadMethod method =
                                      SectionLoadMethod::ForceSummation) const;
    /** The spatial force the beam (with everything it carries) exerts on its
    hub body, in Ground, moment about the hub body's origin (the convention
    of Simbody's body forces), N m and N: the reaction the coupling solves. */
    SimTK::SpatialVec calcRootReaction(const SimTK::State& state) const;
    /** The largest normal stress at the extreme fibres of station @p x, Pa:
    |N| / A + |M_z| / W_z (+ |M_y| / W_y for a beam bending out of its plane)
    from BeamSection::stress (maxFibreStress()); throws
    std::invalid_argument if those section data are missing. */
    double calcFibreStress(const SimTK::State& state, double x,
                           SectionLoadMethod method =
                               SectionLoadMethod::ForceSummation) const;
    /** Where along the beam the fibre stress peaks. */
    struct StressPeak {
        double stress = 0;  ///< Pa
        double station = 0; ///< m
    };
    /** The largest calcFibreStress() over the nodes x_0 .. x_n (the left
    element's value at interior nodes for the Displacement method), with
    the node where it occurs. ForceSummation costs O(n^2) per call. */
    StressPeak calcMaxFibreStress(const SimTK::State& state,
                                  SectionLoadMethod method =
                                      SectionLoadMethod::ForceSummation) const;
    ///@}

private:
    friend class BeamSubsystem;
    friend class BeamLoad;
    Beam(BeamSubsystem::Guts* guts, int index, bool single)
        : guts_(guts), index_(index), single_(single) {}
    /** The subsystem's beams this handle addresses, in piece order. */
    std::vector<int> pieces() const;
    /** The piece holding arc length x and the station on it. */
    std::pair<int, double> locate(double x) const;
    void checkArcLength(const char* caller, double x) const;
    void setCoordinates(SimTK::State& state, const SimTK::Vector& v, bool rates) const;
    double pieceStartOf(int piece) const;
    BeamSubsystem::Guts* guts_;
    int index_;
    /** A handle to one piece of a split beam (getPiece()). */
    bool single_ = false;
};

} // namespace flexbeam
#endif
