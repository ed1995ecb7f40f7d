#ifndef FLEXBEAM_BEAM_SUBSYSTEM_H
#define FLEXBEAM_BEAM_SUBSYSTEM_H
/** @file
BeamSubsystem: the Simbody force subsystem that owns every flexible beam of a
MultibodySystem and couples them exactly to the rigid system. */

#include <Simbody.h>
#include <limits>
#include <vector>

namespace flexbeam {

class Beam;

/** How a Simbody Visualizer draws the beams (BeamSubsystem::setDrawing()).
Drawing never changes the simulation. */
struct BeamDrawing {
    /** Draw each beam's deformed centre line as a tube. */
    bool showDeformedShape = true;
    /** Draw the undeformed beam as a thin grey line. */
    bool showUndeformedShape = true;
    /** Tube radius, m (> 0); NaN: 1 % of each beam's length. A beam whose
    section varies (SectionProfile) is drawn with the radius of a solid
    section of its mass per length, radius sqrt(rho(x) / rho_max): a
    tapered blade is drawn tapered. */
    double radius = std::numeric_limits<double>::quiet_NaN();
    /** Deflections are drawn multiplied by this factor (>= 0; 1: true
    scale, 0: the undeformed beam), to see small deflections. */
    double magnification = 1;
    /** Colour the tube by the curvature's magnitude sqrt(w2''^2 + w3''^2) from blue (0) to red
    (curvatureScale and above), instead of color. */
    bool colorByCurvature = false;
    /** Curvature drawn red, 1/m (> 0); NaN: for each beam, the curvature at
    the root of a static tip deflection of 5 % of its length, 3 (0.05 L)/L^2. */
    double curvatureScale = std::numeric_limits<double>::quiet_NaN();
    /** Tube colour (RGB in [0, 1]) when not coloured by curvature. */
    SimTK::Vec3 color{0.1, 0.3, 0.9};
    /** Draw the loads along the beams (BeamLoad) as arrows from the drawn
    centroid of their stations, m per N (>= 0; 0, the default: not drawn):
    a point load's force, and for a distributed load the force that each
    quadrature point applies (its value per length times the length it
    stands for; a constant load in Ground or Root axes, which needs no
    quadrature points, one arrow per element at its middle: the force on
    that element). Moments are not drawn. Loads evaluated at stations are
    drawn for a State realized to Stage::Dynamics (a Visualizer report
    is). */
    double loadScale = 0;
};

/** A SimTK::ForceSubsystem holding flexible beams (see flexbeam::Beam).

Each beam's deformation (q, qd) is a block of auxiliary continuous states z
of this subsystem, integrated by any Simbody integrator together with the
rigid states. At Stage::Dynamics the subsystem solves, for all beams at once,
the beams' equations together with the rigid system's response to the beams'
forces on their hub bodies (source/DESIGN.md section 3): the beams' spatial forces
are affine in the hub accelerations, F = F0 + Lambda A, and the rigid system
answers affinely, A = A0 + Phi F: A0 from
SimbodyMatterSubsystem::calcAcceleration() with all other forces, Phi from
the hubs' frame Jacobian and M^-1 (or, with constraints, from
calcAcceleration() probes; constraints and prescribed motion are honoured). The solved F is added to the rigid-body forces, so the
coupling is exact, not staggered.

Rules:
- It must be the last force subsystem of the system: construct it after
  every GeneralForceSubsystem (realizeTopology() throws otherwise), because
  the coupling needs all other forces to be known.
- Every hub body needs positive mass in Simbody.
- Gravity: the beams feel the gravity of the system's Force::Gravity
  elements (and Force::UniformGravity), read from the State, so that a change
  of gravity in the State (Force::Gravity::setGravityVector()) or a disabled
  element is followed. setGravity() gives beams gravity in a system without
  such an element; with one, it must agree with it (realizeTopology() throws
  otherwise).

Potential energy (strain + gravity of the beams) is included in
MultibodySystem::calcPotentialEnergy(). Kinetic energy is not included in
MultibodySystem::calcKineticEnergy() (that is the matter subsystem's); use
calcKineticEnergy() here or Beam::calcKineticEnergy(). */
class BeamSubsystem : public SimTK::ForceSubsystem {
public:
    /** Creates the subsystem and adds it to @p system (which owns it). */
    explicit BeamSubsystem(SimTK::MultibodySystem& system);

    /** Gravity acting on all beams and tip masses, m/s^2, expressed in
    Ground, for a system without a Force::Gravity element (default zero). A
    system with one does not need it: the beams follow the element's gravity
    (getGravity(const State&)); given anyway, the vector must agree with the
    element's default (realizeTopology() throws std::logic_error naming both
    vectors otherwise). Throws std::invalid_argument for a non-finite vector.
    Changing it invalidates the topology. */
    void setGravity(const SimTK::Vec3& gravity);
    /** Gravity set by setGravity(), m/s^2, in Ground (zero if never set). */
    const SimTK::Vec3& getGravity() const;
    /** The gravity the beams feel in @p state, m/s^2, in Ground: the sum of
    the system's enabled Force::Gravity and Force::UniformGravity elements
    (their vectors in the State), or setGravity()'s vector if the system has
    none. The state must be realized to Stage::Topology. */
    SimTK::Vec3 getGravity(const SimTK::State& state) const;

    /** Enable or disable drawing of the deformed beams (default on). The
    geometry is only generated when a Visualizer asks for it. */
    void setShowDeformedShape(bool show);
    /** How beams, tip masses and carried bodies' sections are drawn (see
    BeamDrawing). Throws std::invalid_argument for a radius, magnification or
    curvature scale out of range or a colour outside [0, 1]. */
    void setDrawing(const BeamDrawing& drawing);
    /** How beams are drawn (setDrawing()). */
    const BeamDrawing& getDrawing() const;
    /** One line per beam saying how it is drawn (magnification, and the
    colour scale when coloured by curvature): a legend to print next to the
    Visualizer. */
    std::string describeDrawing() const;

    /** Moves every carried body (Beam::carry()) onto its section: sets its
    mobilizer's q and u so that the body's pose and velocity are exactly
    those of the section frame in @p state (the beams' deformation and the
    rest of the system are not changed). Call it after setting the initial
    conditions and before TimeStepper::initialize(); bodies are placed
    parents first, so carried bodies on further beams are placed too. */
    void assembleCarriedBodies(SimTK::State& state) const;

    /** What solveStaticEquilibrium() found. */
    struct StaticSolution {
        bool converged = false;   ///< the equilibrium was found (always true on return)
        int iterations = 0;       ///< Newton iterations taken, all continuation steps together
        int continuationSteps = 0; ///< accepted steps along the load path (1: one full step)
        int limitPoints = 0;      ///< turning points of the load passed (snap-through)
        /** The load fraction lambda at each limit point passed, in order
        (the vertex of a parabola through the neighbouring path points). */
        std::vector<double> limitPointLoadFractions;
        double largestStep = 0;   ///< last Newton step, in deflection scales (BeamOptions::deflectionScale)
        double residual = 0;      ///< largest beam acceleration left, m/s^2 or rad/s^2 (generalized)
        double loadScale = 0;     ///< largest beam acceleration of the loads at the start (same units)
        /** Smallest eigenvalue of the linearized static stiffness at the
        equilibrium, 1/s^2: of -dqdd/dq at rest, which is M^-1 K_T (M the
        coupled inertia, K_T the tangent stiffness): the squared frequency of
        the softest static mode; negative: the equilibrium is unstable. */
        double smallestStiffnessEigenvalue = 0;
        bool stable = false;      ///< smallestStiffnessEigenvalue > 0
        /** The range verdict of one beam at the solution (README,
        "Limits"): does the second-order field describe this shape? */
        struct RangeVerdict {
            int beam = 0;             ///< Beam::getIndex() of the beam as made (a split one's first piece)
            double localRotation = 0; ///< Beam::getLocalRotation() at the solution, rad
            double rangeLimit = 0;    ///< its BeamOptions::rangeLimit, rad
            int floatingFrames = 1;   ///< its pieces now
            /** Beam::getSuggestedFloatingFrames() at the solution: the fewest
            pieces that would bring this shape within rangeLimit (an
            estimate: solve again split and check again). */
            int suggestedFloatingFrames = 1;
            /** The shape is so far outside the range that not even one piece
            per element brings it within: suggestedFloatingFrames (one piece
            per element) is only a first try. */
            bool farOutside = false;
            bool inRange = true;      ///< localRotation <= rangeLimit
        };
        /** One verdict per beam as the user made it (BeamSubsystem::getBeams()
        order). A beam out of range is also warned about once on std::cerr. */
        std::vector<RangeVerdict> ranges;
        /** Every beam's verdict is inRange: the solution is within the
        accuracy the second-order field is meant for. A converged solution
        that is not in range is the model's equilibrium, not the beam's:
        split the beam (BeamOptions::floatingFrames) and solve again. */
        bool inRange = true;
    };
    /** Static equilibrium of the beams: sets every beam's coordinates in
    @p state to those at which the beams' accelerations vanish at rest, with
    every rigid coordinate held as it is, every velocity zero and the
    carried bodies assembled on their sections, under the loads of the model
    (gravity, forces on carried bodies, ...).

    Method (README, "Large deflection"): load continuation from the
    coordinates in @p state (x0, normally undeformed) by pseudo-arclength
    path following of H(x, lambda) = a(x) - (1 - lambda) a(x0) = 0 from
    lambda = 0 to 1, where a(x) are the beams' accelerations at rest (the
    exact coupled ones); for inertia that does not change with the
    deformation this is the load scaled by lambda. Tangent predictor,
    Newton corrector with a finite-difference Jacobian, step control by the
    corrector's convergence; it passes limit points where the load turns
    back (snap-through), and ends with Newton's method at lambda = 1.
    Converged when the largest Newton step is below @p tolerance deflection
    scales (BeamOptions::deflectionScale, 1 % of L by default) or the
    largest acceleration is below 1e-9 of the load scale. Rigid coordinates
    are not solved for: hold the bodies that are not carried (Weld, locks)
    or accept that they are not in equilibrium. Cost per Jacobian: one
    realization per beam coordinate. The stability of the equilibrium is
    reported with it (StaticSolution::stable).

    Throws std::invalid_argument for a tolerance that is not positive or
    maxIterations < 1 (the Newton iterations of one corrector or of the
    final solve), std::runtime_error saying at which load fraction lambda
    the path was lost if no equilibrium is found (a load beyond what the
    beams can carry, or the Newton corrector failing at the smallest step). */
    StaticSolution solveStaticEquilibrium(SimTK::State& state, double tolerance = 1e-10,
                                          int maxIterations = 50) const;
    /** Steady state of the beams in a moving rigid system (a hub spinning at
    a constant rate): as solveStaticEquilibrium(), the beams' coordinates at
    which their accelerations vanish with their rates zero, but every rigid
    mobility keeps its velocity u in @p state (prescribed ones as their
    Motions give them at the State's time, System::prescribe()) instead of
    zero, so the beams carry the centrifugal loads and stiffening of the
    rotation (CCM; the TLM has no stiffening), with gravity and the other
    loads. The state is a steady state of the whole system when the rigid
    accelerations vanish too: hold the rate with a Motion (Motion::Steady,
    or a Motion at constant rate) or a free hub whose beams exert no torque
    about its axis. Same method, tolerances, StaticSolution (its stability
    includes the rotation's stiffening or softening) and exceptions as
    solveStaticEquilibrium(), which is this with every velocity zero; also
    throws std::invalid_argument for velocities that are not finite.
    Validated against the rotating cantilever's equation (README, "Large
    deflection"). */
    StaticSolution solveSteadyState(SimTK::State& state, double tolerance = 1e-10,
                                    int maxIterations = 50) const;

    /** The beam subsystem of @p system (a handle to it, valid as long as
    the system lives), or nullptr if the system has none. */
    static const BeamSubsystem* find(const SimTK::MultibodySystem& system);

    /** Number of beams in the subsystem, each piece of a beam split into
    floating frames counted as a beam of its own (getBeam()). */
    int getNumBeams() const;
    /** Beam number @p index (0 <= index < getNumBeams(), Beam::getIndex()):
    a beam as its constructor made it, or one piece of a beam split into
    floating frames, alone (as Beam::getPiece() returns it). Throws
    std::out_of_range for an index that does not exist. */
    Beam getBeam(int index) const;
    /** Every beam as the user made it, in construction order: a beam split
    into floating frames once (with all its pieces; Beam::getPiece()), a
    beam clamped to another beam's section as a beam of its own. */
    std::vector<Beam> getBeams() const;
    /** Whether mobilized body @p body is carried by a beam (Beam::carry()):
    its mobilities then follow the beam's section and are not independent
    coordinates of the system. */
    bool isCarried(SimTK::MobilizedBodyIndex body) const;

    /** Sum of the beams' kinetic energies (carried bodies included, second
    order) minus the carried bodies' energy the matter subsystem counts too,
    so that MultibodySystem::calcKineticEnergy() plus this is the total, J
    (Stage::Velocity). */
    SimTK::Real calcKineticEnergy(const SimTK::State& state) const;
    /** Sum of the beams' strain + gravitational potential energies, J. */
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const;
    /** Total power dissipated in all beams, W (Stage::Velocity), >= 0. */
    SimTK::Real calcDissipatedPower(const SimTK::State& state) const;
    /** Sum of the beams' spatial momenta about Ground's origin, in Ground
    (angular; linear), carried bodies counted once as for the energy. Add
    SimbodyMatterSubsystem::calcSystemMomentumAboutGroundOrigin() for the
    total. */
    SimTK::SpatialVec calcMomentumAboutGroundOrigin(const SimTK::State& state) const;

    /** Why the beams stopped the last simulation, or "" if they did not.
    A beam whose nodal transverse deflection exceeds its divergence limit
    (BeamOptions::divergenceLimit) triggers a termination event: the
    integrator stops there with Integrator::EventHandlerRequestedTermination
    (TimeStepper::stepTo() returns Integrator::EndOfSimulation) and this
    message names the beam, the time and the deflection. A non-finite
    deformation makes the integrator fail; the message then says so too. */
    const std::string& getDivergenceMessage() const;

    /** Number of SimbodyMatterSubsystem::calcAcceleration() calls one
    Dynamics realization makes in @p state: 1 (for A0) without enabled
    constraints, where the hubs' response Phi = J M^-1 J^T comes from the
    frame Jacobian and M^-1 (restricted to the free mobilities, so Motion and
    locks are honoured); 1 + 6 per hub body with constraints, whose response is
    probed with unit forces. */
    int getNumForwardDynamicsCalls(const SimTK::State& state) const;

    /** @cond internal */
    class Guts;
    const Guts& getGuts() const;
    Guts& updGuts();
    /** @endcond */
};

} // namespace flexbeam
#endif
