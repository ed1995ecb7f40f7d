#ifndef FLEXBEAM_HISTORY_RECORDER_H
#define FLEXBEAM_HISTORY_RECORDER_H
/** @file
Histories at the cost of the steps: a time grid of samples of beam outputs,
Simbody quantities and user functions, taken between the integrator's own
steps by cubic Hermite interpolation, without copying a State and without
shortening a step. */

#include "flexbeam/model/SectionLoads.h"
#include "flexbeam/simbody/BeamLoad.h"

#include <SimTKcommon.h>
#include <functional>
#include <string>
#include <vector>

namespace SimTK {
class Integrator;
class MobilizedBody;
class MultibodySystem;
} // namespace SimTK

namespace flexbeam {

class Beam;
class BeamSubsystem;

/** One recorded quantity: a function of a State realized through
Stage::Acceleration and, where it exists, its time derivative. */
struct HistoryChannel {
    std::string name; ///< CSV column name (no commas)
    std::string unit; ///< SI unit for the CSV header, e.g. "m", "rad/s", "J"
    /** The quantity at a State (realized through Stage::Acceleration). */
    std::function<double(const SimTK::State&)> value;
    /** d(value)/dt; empty when the quantity has no rate: the recorder then
    interpolates it linearly between step ends (error O(h^2) in the step h,
    against O(h^4) with a rate). */
    std::function<double(const SimTK::State&)> rate;
};

/** How HistoryRecorder::run() ended. */
struct HistoryRunResult {
    /** Why the run ended. */
    enum class End {
        ReachedFinalTime, ///< the integrator reached the requested final time
        /** An event handler terminated the simulation (the beams' divergence
        stop, a user's handler) or the integrator's own final time was reached
        first. */
        Terminated,
        Stopped ///< the stop condition (HistoryRecorder::setStopCondition) asked to stop
    };
    End end = End::ReachedFinalTime; ///< why the run ended
    /** The time of the last State recorded, s: the final time, or the step
    end where the run stopped or was terminated. */
    double time = 0;
    long steps = 0;       ///< internal steps taken in this run
    long samples = 0;     ///< samples recorded in this run
};

/** Samples a simulation on a time grid at the cost of its steps.

Instead of ending a step at every sample (what TimeStepper::stepTo(t) does:
it passes t to the integrator as the time to stop at) or copying a State per
sample (Simbody's interpolated reports), run() lets the integrator take its
own steps, returning after each one (Integrator::setReturnEveryInternalStep).
At every step end it evaluates each channel's value and rate once, on the
integrator's own State by reference (already realized through
Stage::Acceleration by the integrator), and fills the samples inside the
step by the cubic Hermite interpolant of value and rate: error O(h^4) in the
step h, the order of Simbody's own interpolation. A channel without a rate
is interpolated linearly.

Events behave as under TimeStepper: scheduled and triggered events are
handled (run() drives Simbody's event handling itself, like TimeStepper's
loop), reporters are called, and a handler that terminates the simulation
ends the run (Terminated). A step always ends at an event, so no sample is
interpolated across one; a sample exactly at an event time takes the value
before the event (the step that ends there), as TimeStepper::stepTo(t)
reports it. A step that fails throws the
integrator's exception; the samples up to the last completed step are kept.

Works with every Simbody integrator. run() switches the integrator's
ReturnEveryInternalStep on and, at its end, off again (Simbody's default; the
setting cannot be read back). The State of the integrator at the
end is at the final time (one interpolated State, once per run, when the last
step passes it).

Usage:
@code
flexbeam::HistoryRecorder rec(system);
rec.setUniformSampleTimes(0, 0.01, 20);            // s
rec.addTipDeflection(beam);                         // "tip_deflection" [m]
rec.addMobilizerU(hub, 0, "hub_rate", "rad/s");
SimTK::RungeKuttaMersonIntegrator integ(system);
integ.setAccuracy(1e-5);
integ.initialize(state);
rec.run(integ, 20);
rec.writeCsv("history.csv");
@endcode */
class HistoryRecorder {
public:
    /** Records histories of @p system (kept by reference: it must outlive the
    recorder). */
    explicit HistoryRecorder(const SimTK::System& system);

    /** The sample times, s: finite and strictly increasing. Throws
    std::invalid_argument naming the offending entry. Resets the samples. */
    void setSampleTimes(std::vector<double> times);
    /** Samples at start, start + interval, ... up to end (inclusive within
    1e-9 of an interval). Throws std::invalid_argument for an interval that
    is not > 0 or an end before start. Resets the samples. */
    void setUniformSampleTimes(double start, double interval, double end);

    /** Adds a channel; returns its index. Throws std::invalid_argument for an
    empty name, a name with a comma or a newline, or a missing value
    function. */
    int addChannel(HistoryChannel channel);
    /** Convenience: addChannel({name, unit, value, rate}). */
    int addChannel(std::string name, std::string unit,
                   std::function<double(const SimTK::State&)> value,
                   std::function<double(const SimTK::State&)> rate = {});

    /** Beam::getTipDeflection() [m], with its rate. */
    int addTipDeflection(const Beam& beam, std::string name = "tip_deflection");
    /** Beam::getTipOutOfPlaneDeflection() [m], with its rate. */
    int addTipOutOfPlaneDeflection(const Beam& beam,
                                   std::string name = "tip_out_of_plane_deflection");
    /** Beam::getTipAxialDisplacement() [m], with its rate. */
    int addTipAxialDisplacement(const Beam& beam, std::string name = "tip_axial_displacement");
    /** Beam::getTipSlope() [rad], with its rate. */
    int addTipSlope(const Beam& beam, std::string name = "tip_slope");
    /** Beam::getTipOutOfPlaneSlope() [rad], with its rate. */
    int addTipOutOfPlaneSlope(const Beam& beam, std::string name = "tip_out_of_plane_slope");
    /** Beam::getTipTwist() [rad], with its rate. */
    int addTipTwist(const Beam& beam, std::string name = "tip_twist");
    /** Component @p axis (0, 1, 2: along x_F, y_F, z_F) of
    Beam::getDisplacement() at arc length @p x [m], with its rate. */
    int addDisplacement(const Beam& beam, double x, int axis, std::string name);
    /** Component @p component (SectionLoads order: 0 N, 1 V_y, 2 V_z, 3 T,
    4 M_y, 5 M_z) of Beam::calcSectionLoads() at @p x by @p method [N or
    N m]; no rate (linear between step ends). */
    int addSectionLoad(const Beam& beam, double x, int component, std::string name,
                       SectionLoadMethod method = SectionLoadMethod::ForceSummation);
    /** BeamLoad::calcPower() of @p load [W]; no rate. Its work is the
    integral: a BeamLoadPower Measure with Measure::Integrate. */
    int addLoadPower(const BeamLoad& load, std::string name = "load_power");
    /** Total mechanical energy: matter kinetic + beams' kinetic + every
    subsystem's potential energy [J]; no rate (linear between step ends). */
    int addTotalEnergy(const SimTK::MultibodySystem& system, const BeamSubsystem& beams,
                       std::string name = "energy");
    /** Generalized coordinate @p which of a mobilizer (its q), with its
    rate qdot. */
    int addMobilizerQ(const SimTK::MobilizedBody& body, int which, std::string name,
                      std::string unit);
    /** Generalized speed @p which of a mobilizer (its u), with its rate
    udot. */
    int addMobilizerU(const SimTK::MobilizedBody& body, int which, std::string name,
                      std::string unit);
    /** Component @p axis of the location in Ground of station @p station (in
    the body frame) [m], with its velocity as rate. */
    int addStationLocation(const SimTK::MobilizedBody& body, const SimTK::Vec3& station,
                           int axis, std::string name);

    /** Called at every step end with the integrator's advanced State (realized
    through Stage::Acceleration); returning true stops run() (End::Stopped)
    after recording that step. For wall-time budgets and progress output. */
    void setStopCondition(std::function<bool(const SimTK::State&)> stop);

    /** Advances @p integrator (initialized, with a State of this system) to
    @p finalTime, recording every sample time in [its current time,
    finalTime]. May be called again to continue. Throws
    std::invalid_argument for a final time before the integrator's time or
    sample times before it that were never recorded. */
    HistoryRunResult run(SimTK::Integrator& integrator, double finalTime);

    /** Number of channels. */
    int getNumChannels() const { return int(channels_.size()); }
    /** Channel @p i (0 <= i < getNumChannels(); else std::invalid_argument). */
    const HistoryChannel& getChannel(int i) const;
    /** Index of the channel called @p name; throws std::invalid_argument if
    there is none. */
    int findChannel(const std::string& name) const;
    /** The sample times recorded so far, s. */
    const std::vector<double>& getTimes() const { return times_; }
    /** Channel @p i at getTimes(). */
    const std::vector<double>& getValues(int i) const;
    /** Internal steps taken by all runs so far. */
    long getNumSteps() const { return steps_; }

    /** Writes the samples as CSV: a header "t [s],name [unit],..." and one
    row per sample, 17 significant digits. Throws std::runtime_error naming
    the file if it cannot be written. */
    void writeCsv(const std::string& path) const;

private:
    struct End {
        double t = 0;
        std::vector<double> value, rate;
    };
    const SimTK::System& system_;
    std::vector<HistoryChannel> channels_;
    std::vector<double> sampleTimes_;
    std::size_t next_ = 0; // first sample time not yet recorded
    std::vector<double> times_;
    std::vector<std::vector<double>> values_;
    std::function<bool(const SimTK::State&)> stop_;
    long steps_ = 0;

    void evaluate(const SimTK::State& s, End& e) const;
    /** Records the samples not yet recorded with t <= b.t and t <= limit:
    at a (t <= a.t), at b, or interpolated in between. */
    long emit(const End& a, const End& b, double limit);
    void resetSamples();
};

} // namespace flexbeam
#endif
