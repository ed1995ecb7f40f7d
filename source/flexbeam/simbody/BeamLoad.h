#ifndef FLEXBEAM_BEAM_LOAD_H
#define FLEXBEAM_BEAM_LOAD_H
/** @file
BeamLoad: forces and moments applied along a beam: at a station (a tip
force, a follower end moment), distributed over a span (a pressure, a
weight, a table of values) or given per section by a function of the
section's motion and the State (strip-theory aerodynamics, a foundation,
contact).

How a load enters the model. At Stage::Dynamics the subsystem evaluates
every load at its stations (a point load's own station; a distributed load's
quadrature points), expresses it in the beam's root frame F and applies its
virtual work through the beam's field: the generalized forces of the beam's
coordinates and the load's spatial force on the hub (AppliedLoads.h). The
force acts at the deformed centroid of the section (the CCM's foreshortening
included: an axial load stiffens or softens the beam, a compressive dead tip
load buckles it at the Euler load), the moment on the section. Through the
coupled solve the hub and every body of the system see the loads exactly, so
the static and steady-state solves, the linearization, the section loads,
the root reaction and the energies see them too.

Directions (LoadFrame): Ground (a dead load), Root (F, fixed on the hub:
turns with the hub, not with the deformation) or Section (the deformed
section frame S at the station: a follower load, which turns with the
beam; its work is path-dependent).

Quadrature of distributed loads. The span [from, to] is cut at the beam's
nodes (every piece's, if the beam is split into floating frames) and at the
load's breaks; each interval gets an N-point Gauss-Legendre rule (N = 3 by
default, 1 to 5), exact for polynomials of degree 2N - 1: a transverse load
of degree <= 2N - 4 along an element (against the Hermite cubics; quadratic
for N = 3), a moment of degree <= 2N - 3, and an axial load, which works
through the foreshortening (degree 5 in the element), of degree
<= 2N - 6 (a constant for N = 3). A load that depends on the section's
cubic displacement or velocity field (a foundation, drag) needs N = 4. A
per-section function is called once per
quadrature point per evaluation of the right-hand side: its cost is the
user's times that number, plus a measured overhead per point (README, "Loads
on the beam").

Values may change during a simulation: through the function (of time and
the State) or through the amplitude, a discrete State variable (default 1)
that scales the whole load (LinearInput::beamLoad() makes it an input of a
linearization).

Bad input throws std::invalid_argument naming the parameter, its value and
the rule; a load function that returns a non-finite value or throws fails
the realization with a std::runtime_error naming the load, the beam, the
station and the time. */

#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/BeamSubsystem.h"

#include <Simbody.h>
#include <functional>
#include <limits>
#include <vector>

namespace flexbeam {

/** The axes a load's components are given in. */
enum class LoadFrame {
    Ground,  ///< Ground's axes: a dead load, its direction fixed in space
    Root,    ///< the beam's root frame F (fixed on the hub; the first piece's if split)
    Section  ///< the deformed section frame S at the station: a follower load
};

/** A force and a moment (a point load: N and N m; a distributed load: per
unit length, N/m and N m/m), in the load's LoadFrame. The force acts at the
deformed centroid of the section. */
struct LoadValue {
    SimTK::Vec3 force = SimTK::Vec3(0);  ///< N (point) or N/m (distributed)
    SimTK::Vec3 moment = SimTK::Vec3(0); ///< N m (point) or N m/m (distributed)
};

/** What a load function sees of the section where it acts, all in Ground. */
struct SectionKinematics {
    /** Arc length of the section along the Beam (the whole beam if split), m. */
    double station = 0;
    /** The deformed section frame S in Ground: origin at the centroid, x_S
    along the deformed axis (Beam::findSectionTransformInGround()). */
    SimTK::Transform X_GS;
    SimTK::Vec3 velocity = SimTK::Vec3(0);        ///< of the centroid, m/s
    SimTK::Vec3 angularVelocity = SimTK::Vec3(0); ///< of the section, rad/s
};

/** A load as a function of the State (its time and any variable: the
State is realized through Stage::Velocity) and of the section: returns the
load at that section in the load's LoadFrame. For a distributed load, per
unit length. */
using LoadFunction =
    std::function<LoadValue(const SimTK::State& state, const SectionKinematics& section)>;

/** Quadrature of a distributed load (file comment). */
struct LoadQuadrature {
    /** Gauss-Legendre points per interval, 1 ... 5. */
    int points = 3;
    /** Arc lengths (m) where the load's value has a kink or a jump: the
    intervals are cut there too, so that a piecewise-polynomial load is
    integrated exactly. */
    std::vector<double> breaks;
};

/** A load applied along a Beam of a BeamSubsystem: a handle, cheap to copy,
valid as long as the subsystem lives. Loads are part of the model's
topology: add them before realizeTopology(). */
class BeamLoad {
public:
    /** Quadrature of a distributed load (LoadQuadrature). */
    using Quadrature = LoadQuadrature;

    /** A constant force @p force (N) and moment @p moment (N m) at arc
    length @p station (m, in [0, L] of @p beam), in @p frame. */
    static BeamLoad point(BeamSubsystem& beams, const Beam& beam, double station,
                          const SimTK::Vec3& force, const SimTK::Vec3& moment = SimTK::Vec3(0),
                          LoadFrame frame = LoadFrame::Ground);
    /** A point load at @p station whose value @p load gives at each
    evaluation (N, N m, in @p frame). */
    static BeamLoad point(BeamSubsystem& beams, const Beam& beam, double station,
                          LoadFunction load, LoadFrame frame);
    /** A uniform load per unit length, force @p forcePerLength (N/m) and
    moment @p momentPerLength (N m/m), in @p frame, on [@p from, @p to]
    (m; NaN: to the tip). */
    static BeamLoad distributed(BeamSubsystem& beams, const Beam& beam,
                                const SimTK::Vec3& forcePerLength,
                                const SimTK::Vec3& momentPerLength = SimTK::Vec3(0),
                                LoadFrame frame = LoadFrame::Ground, double from = 0,
                                double to = std::numeric_limits<double>::quiet_NaN());
    /** A load per unit length given by @p load at each quadrature point
    (a function of x through SectionKinematics::station, of the section's
    motion and of the State: strip theory, a foundation), on [@p from, @p to]. */
    static BeamLoad distributed(BeamSubsystem& beams, const Beam& beam, LoadFunction load,
                                LoadFrame frame, double from = 0,
                                double to = std::numeric_limits<double>::quiet_NaN(),
                                const Quadrature& quadrature = Quadrature());
    /** A load per unit length interpolated linearly in a table: values
    @p forcePerLength and @p momentPerLength (N/m, N m/m, in @p frame) at the
    ascending arc lengths @p stations (m, at least two, in [0, L]); zero
    outside [stations.front(), stations.back()]. The table's stations are
    breaks of the quadrature, so it is integrated exactly. An empty
    @p momentPerLength means no moment. */
    static BeamLoad table(BeamSubsystem& beams, const Beam& beam,
                          const std::vector<double>& stations,
                          const std::vector<SimTK::Vec3>& forcePerLength,
                          const std::vector<SimTK::Vec3>& momentPerLength = {},
                          LoadFrame frame = LoadFrame::Ground);

    /** Scales the whole load by @p amplitude (a discrete State variable,
    default 1; invalidates Stage::Dynamics). Throws std::invalid_argument
    for a non-finite value. */
    void setAmplitude(SimTK::State& state, double amplitude) const;
    /** The amplitude in @p state. */
    double getAmplitude(const SimTK::State& state) const;
    /** The power of this load on the system, sum of f . v + m . omega over
    its stations with the sections' absolute velocities (distributed: the
    quadrature of it), W (Stage::Dynamics). */
    double calcPower(const SimTK::State& state) const;
    /** The resultant of this load in Ground: the sum of its forces (N) and
    of its moments about Ground's origin (N m), as applied in @p state
    (Stage::Dynamics). */
    SimTK::SpatialVec calcResultantInGround(const SimTK::State& state) const;
    /** Number of stations where the load is evaluated (1 for a point load;
    the quadrature points of a distributed one). A constant distributed
    load in Ground or Root axes (without a moment, unless the beam is
    planar) enters the equations of motion through exact
    operators instead (UniformLoadOperators: O(n), no station); force
    summation (Beam::calcSectionLoads()) still evaluates it at these
    stations. */
    int getNumStations() const;
    /** Index of this load in its subsystem. */
    int getIndex() const { return index_; }

private:
    BeamLoad(BeamSubsystem::Guts* guts, int index) : guts_(guts), index_(index) {}
    BeamSubsystem::Guts* guts_;
    int index_;
};

/** The power of every BeamLoad of a subsystem (the sum of
BeamLoad::calcPower()), W, as a Measure (Stage::Dynamics): integrate it
with Measure::Integrate for the work of the loads, so that an energy budget
E - E0 - W_loads = 0 closes. */
class BeamLoadPower : public SimTK::Measure_<SimTK::Real> {
public:
    /** The power of every load of @p beams (which owns the Measure). */
    explicit BeamLoadPower(BeamSubsystem& beams);
    class Implementation;
};

} // namespace flexbeam
#endif
