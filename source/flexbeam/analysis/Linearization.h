#ifndef FLEXBEAM_ANALYSIS_LINEARIZATION_H
#define FLEXBEAM_ANALYSIS_LINEARIZATION_H
/** @file
The linearization of a whole Simbody model -- rigid bodies, constraints,
carried bodies and every flexbeam beam -- about an operating point: the
first-order system dx/dt = A x + B u, y = C x + D u in independent
coordinates (README, "Modal analysis"; source/DESIGN.md §13).

The independent coordinates:
- every mobility of the matter subsystem that is free: not prescribed by a
  Motion, not locked, and not of a body carried by a beam (Beam::carry(): its
  mobilities follow the beam's section, so they are not coordinates of their
  own). Each mobility's position coordinate is a local one, the change of
  q along N(q) times a unit change of that u: an angle for a Pin, the three
  components of a rotation vector (in the mobilizer's F frame, as Simbody's
  u) for a Ball or a Free mobilizer, not its four quaternion components;
- every beam's generalized coordinates (FE DOFs, or modal amplitudes with
  modal reduction), piece by piece for a beam split into floating frames.
Velocity coordinates pair with them: the mobilities' u and the beams' rates.
With Simbody constraints, the states are coordinates of a basis of the
constraint manifold's tangent (positions: the null space of the position
constraints' Jacobian; velocities: of the velocity constraints'), so that no
constraint-violation mode appears. After every perturbation the carried
bodies are put back on their sections (BeamSubsystem::assembleCarriedBodies),
so their drift control is never excited. Auxiliary states of other
subsystems (a Measure::Integrate, a user's z) are held at their values and
are not states of the linear model.

The Jacobian is by central differences of the exact state derivative (one
realization through Stage::Acceleration per direction and side), with steps
from the states' scales: a beam coordinate by LinearizationOptions::
relativeStep deflection scales (BeamOptions::deflectionScale, 1 % of L by
default), its rate by that times the beam's first clamped frequency, a rigid
coordinate by rigidStep (rad or m). */

#include "flexbeam/simbody/BeamLoad.h"

#include <Eigen/Core>
#include <Simbody.h>
#include <functional>
#include <string>
#include <vector>

namespace flexbeam {

/** How linearize() differentiates and what it accepts as an operating point. */
struct LinearizationOptions {
    /** Finite-difference step of a beam coordinate, in deflection scales
    (BeamOptions::deflectionScale); its rate's step is this times the
    deflection scale times the beam's first clamped frequency. > 0. */
    double relativeStep = 1e-6;
    /** Step of a rigid position coordinate, rad or m (> 0); its rate's step
    is rigidStep * max(1, |u|) in rad/s or m/s. */
    double rigidStep = 1e-6;
    /** Richardson-extrapolated central differences (4 evaluations per
    direction, fourth order) instead of plain ones (2, second order). */
    bool richardson = false;
    /** The largest equilibrium offset the residual accelerations may imply,
    in state scales (deflection scales for beams, rad or m for rigid
    coordinates): the residual acceleration of each velocity coordinate,
    divided by the stiffness of the linear model. > 0. */
    double operatingPointTolerance = 1e-3;
    /** Throw std::invalid_argument when the State is not an operating point
    (default), or return the linear model with OperatingPointReport::
    isOperatingPoint false. */
    bool requireOperatingPoint = true;
};

/** One input of the linear model: a generalized force applied to the system
through a Force::DiscreteForces element of the model (add one to your
GeneralForceSubsystem; it applies nothing until an input is set). */
struct LinearInput {
    std::string name; ///< column name of B (and D)
    std::string unit; ///< SI unit of the input ("N", "N m")
    /** Adds @p value of the input to the forces the element applies in
    @p state (its discrete forces), on top of what the operating point
    applies. */
    std::function<void(SimTK::State& state, double value)> apply;

    /** The generalized force on mobility @p which of @p body (N m for a
    rotation, N for a translation). */
    static LinearInput mobilityForce(const SimTK::Force::DiscreteForces& forces,
                                     const SimTK::MobilizedBody& body, int which,
                                     std::string name);
    /** A force of unit magnitude along @p direction (in Ground, normalized)
    at @p station of @p body (in the body frame, m), N. */
    static LinearInput stationForce(const SimTK::Force::DiscreteForces& forces,
                                    const SimTK::MobilizedBody& body,
                                    const SimTK::Vec3& station, const SimTK::Vec3& direction,
                                    std::string name);
    /** The amplitude of a load along a beam (BeamLoad::setAmplitude(),
    dimensionless: 1 is the load as defined), added to the operating
    point's: B's column is the response to the load itself per unit of
    amplitude. Needs no DiscreteForces element. */
    static LinearInput beamLoad(const BeamLoad& load, std::string name);
};

/** One output of the linear model: any quantity of the State (realized
through Stage::Acceleration), e.g. a beam's tip deflection or a HistoryRecorder
channel's value. */
struct LinearOutput {
    std::string name; ///< row name of C (and D)
    std::string unit; ///< SI unit of the output
    std::function<double(const SimTK::State&)> value; ///< the output at a State
};

/** One independent coordinate of the linear model (before the constraint
basis): a free mobility of a rigid body or a beam's generalized coordinate.
Its position state and its velocity state pair up. */
struct StateCoordinate {
    /** What the coordinate is. */
    enum class Kind {
        Mobility, ///< a mobility of a rigid body (its local position coordinate and u)
        Beam      ///< a beam coordinate: q (or eta) and its rate
    };
    Kind kind = Kind::Mobility;             ///< what the coordinate is
    SimTK::MobilizedBodyIndex body;         ///< Mobility: the body
    int mobility = -1;                      ///< Mobility: which of the body's mobilities
    int beam = -1;                          ///< Beam: BeamSubsystem::getBeam() index (a piece)
    int index = -1;                         ///< Beam: which of the beam's coordinates
    std::string name;                       ///< e.g. "body 1 u0", "beam 0 q3"
    double positionStep = 0;                ///< finite-difference step, m or rad
    double rateStep = 0;                    ///< finite-difference step, m/s or rad/s
};

/** Whether the State linearize() was given is a point the linear model
describes: a static equilibrium, or a steady motion in which only cyclic
coordinates move (a hub spinning at a constant rate, prescribed or free; a
free body translating at constant velocity). */
struct OperatingPointReport {
    bool isOperatingPoint = true; ///< false: see message
    /** The largest equilibrium offset the residual accelerations imply, in
    state scales (LinearizationOptions::operatingPointTolerance). */
    double residualOffset = 0;
    /** The velocity coordinate with the largest residual acceleration. */
    std::string worstCoordinate;
    /** Its residual acceleration, m/s^2 or rad/s^2 (generalized for modal
    beams). */
    double worstAcceleration = 0;
    /** Position coordinates that move at the operating point and on which
    the dynamics do not depend. */
    std::vector<std::string> cyclicCoordinates;
    std::string message; ///< why it is not an operating point ("" if it is)
};

/** The linearization dx/dt = A x + B u, y = C x + D u of a model about an
operating point. States x: first numPositionStates() position coordinates,
then the velocity coordinates; without constraints they are the
coordinates() themselves (x = (dp, dv)), with constraints the coordinates of
bases of the manifold's tangent (dp = positionBasis() x_p, dv =
velocityBasis() x_v). */
class LinearModel {
public:
    const Eigen::MatrixXd& A() const { return A_; } ///< state matrix, 1/s (n x n)
    const Eigen::MatrixXd& B() const { return B_; } ///< input matrix (n x inputs)
    const Eigen::MatrixXd& C() const { return C_; } ///< output matrix (outputs x n)
    const Eigen::MatrixXd& D() const { return D_; } ///< feedthrough (outputs x inputs)
    int numStates() const { return int(A_.rows()); }        ///< n
    int numPositionStates() const { return int(Tp_.cols()); } ///< position states (first)
    /** The independent coordinates, in order: free mobilities in Simbody's
    u order, then the beams' coordinates beam by beam. */
    const std::vector<StateCoordinate>& coordinates() const { return coordinates_; }
    /** dp = positionBasis() x_p (coordinates() x position states); the
    identity without constraints. */
    const Eigen::MatrixXd& positionBasis() const { return Tp_; }
    /** dv = velocityBasis() x_v; the identity without constraints. */
    const Eigen::MatrixXd& velocityBasis() const { return Tv_; }
    /** The typical change of each state (its finite-difference step): the
    scaling of the eigen-solve. */
    const Eigen::VectorXd& stateScales() const { return scales_; }
    /** Whether the State was an operating point, and why not. */
    const OperatingPointReport& operatingPoint() const { return report_; }
    const std::vector<std::string>& inputNames() const { return inputNames_; }   ///< B's columns
    const std::vector<std::string>& outputNames() const { return outputNames_; } ///< C's rows
    /** The transfer matrix C (i omega 1 - A)^-1 B + D at angular frequency
    @p omega (rad/s): outputs x inputs. */
    Eigen::MatrixXcd frequencyResponse(double omega) const;
    /** Realizations through Stage::Acceleration the linearization took. */
    int numEvaluations() const { return evaluations_; }
    /** Coordinates of a state vector @p x: dp (position part) and dv. */
    void toCoordinates(const Eigen::VectorXcd& x, Eigen::VectorXcd& dp,
                       Eigen::VectorXcd& dv) const;

private:
    friend LinearModel linearize(const SimTK::MultibodySystem&, const SimTK::State&,
                                 const LinearizationOptions&, const std::vector<LinearInput>&,
                                 const std::vector<LinearOutput>&);
    Eigen::MatrixXd A_, B_, C_, D_, Tp_, Tv_;
    Eigen::VectorXd scales_;
    std::vector<StateCoordinate> coordinates_;
    OperatingPointReport report_;
    std::vector<std::string> inputNames_, outputNames_;
    int evaluations_ = 0;
};

/** Linearizes @p system about @p state (an operating point: see
OperatingPointReport). The State must belong to @p system and be realized
through Stage::Topology at least; it is not changed. @p inputs and @p outputs
give B, C and D (empty: none). Throws std::invalid_argument for a State of
another system or not realized to Topology, non-finite coordinates, options
out of range, an input or output without a function, and (with
LinearizationOptions::requireOperatingPoint) a State that is not an
operating point: residual accelerations (with the coordinate and the
number), a prescribed motion that accelerates, or a moving coordinate the
dynamics depend on. */
/// (Before differentiating, a copy of the State gets its prescribed q and u
/// from their Motions (System::prescribeQ(), prescribeU()), and its carried bodies are put on
/// their sections: the point linearized is the one an integrator would start
/// from.)
LinearModel linearize(const SimTK::MultibodySystem& system, const SimTK::State& state,
                      const LinearizationOptions& options = LinearizationOptions(),
                      const std::vector<LinearInput>& inputs = {},
                      const std::vector<LinearOutput>& outputs = {});

/** Sets @p out to @p operatingPoint moved by the coordinate changes @p dp
and @p dv (sizes coordinates().size(); zero vectors: the operating point
itself): rigid positions along N (quaternions normalized), beams' coordinates
directly, carried bodies put back on their sections. What linearize() does
to each perturbed State; ModalAnalysis::modeState() draws a mode with it.
Throws std::invalid_argument for sizes that do not match @p model. */
void perturbState(const SimTK::MultibodySystem& system, const LinearModel& model,
                  const SimTK::State& operatingPoint, const Eigen::VectorXd& dp,
                  const Eigen::VectorXd& dv, SimTK::State& out);

} // namespace flexbeam
#endif
