#include "flexbeam/runs/HistoryRecorder.h"

#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/BeamSubsystem.h"
#include "flexbeam/model/detail/Format.h"

#include <Simbody.h>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::State;

namespace {

std::string str(double v) { return detail::formatNumber(v, 17); }

// The tip section's angles (psi, chi, phi) relative to F and their rates,
// from R_FS = Rz(psi) Ry(-chi) Rx(phi) and the section's angular velocity
// relative to F (in F): a body-fixed 3-2-1 sequence (z, y, x) with angles
// (psi, -chi, phi).
SimTK::Vec3 angleRates(const SectionMotion& m) {
    SimTK::Mat33 R;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = m.rotation(i, j);
    const SimTK::Rotation R_FS(R, true);
    const SimTK::Vec3 a = R_FS.convertThreeAxesRotationToThreeAngles(
        SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis);
    const SimTK::Vec3 w_F(m.angularVelocity[0], m.angularVelocity[1], m.angularVelocity[2]);
    const SimTK::Vec3 ad = SimTK::Rotation::convertAngVelToBodyFixed321Dot(a, ~R_FS * w_F);
    return {ad[0], -ad[1], ad[2]};
}

void checkAxis(const char* method, int axis) {
    if (axis < 0 || axis > 2)
        throw std::invalid_argument(std::string("flexbeam::HistoryRecorder::") + method +
                                    ": axis = " + std::to_string(axis) +
                                    " must be 0, 1 or 2 (x, y, z)");
}

} // namespace

HistoryRecorder::HistoryRecorder(const SimTK::System& system) : system_(system) {}

void HistoryRecorder::setSampleTimes(std::vector<double> times) {
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (!std::isfinite(times[k]))
            throw std::invalid_argument("flexbeam::HistoryRecorder::setSampleTimes: times[" +
                                        std::to_string(k) + "] = " + str(times[k]) +
                                        " must be finite");
        if (k > 0 && !(times[k] > times[k - 1]))
            throw std::invalid_argument(
                "flexbeam::HistoryRecorder::setSampleTimes: times[" + std::to_string(k) +
                "] = " + str(times[k]) + " must be greater than times[" +
                std::to_string(k - 1) + "] = " + str(times[k - 1]) +
                " (strictly increasing)");
    }
    sampleTimes_ = std::move(times);
    resetSamples();
}

void HistoryRecorder::setUniformSampleTimes(double start, double interval, double end) {
    if (!std::isfinite(start))
        throw std::invalid_argument(
            "flexbeam::HistoryRecorder::setUniformSampleTimes: start = " + str(start) +
            " s must be finite");
    if (!(interval > 0) || !std::isfinite(interval))
        throw std::invalid_argument(
            "flexbeam::HistoryRecorder::setUniformSampleTimes: interval = " + str(interval) +
            " s must be finite and > 0");
    if (!(end >= start) || !std::isfinite(end))
        throw std::invalid_argument("flexbeam::HistoryRecorder::setUniformSampleTimes: end = " +
                                    str(end) + " s must be finite and >= start = " +
                                    str(start) + " s");
    const long n = long(std::floor((end - start) / interval + 1e-9));
    std::vector<double> t(std::size_t(n + 1));
    for (long k = 0; k <= n; ++k) t[std::size_t(k)] = start + double(k) * interval;
    setSampleTimes(std::move(t));
}

void HistoryRecorder::resetSamples() {
    next_ = 0;
    times_.clear();
    times_.reserve(sampleTimes_.size());
    for (std::vector<double>& v : values_) {
        v.clear();
        v.reserve(sampleTimes_.size());
    }
}

int HistoryRecorder::addChannel(HistoryChannel c) {
    if (c.name.empty() || c.name.find_first_of(",\n\r") != std::string::npos)
        throw std::invalid_argument("flexbeam::HistoryRecorder::addChannel: name '" + c.name +
                                    "' must be non-empty, without commas or line breaks");
    if (!c.value)
        throw std::invalid_argument("flexbeam::HistoryRecorder::addChannel: channel '" +
                                    c.name + "' has no value function");
    if (!times_.empty())
        throw std::logic_error("flexbeam::HistoryRecorder::addChannel: channel '" + c.name +
                               "' added after samples were recorded; add every channel "
                               "before run()");
    channels_.push_back(std::move(c));
    values_.emplace_back();
    values_.back().reserve(sampleTimes_.size());
    return int(channels_.size()) - 1;
}

int HistoryRecorder::addChannel(std::string name, std::string unit,
                                std::function<double(const State&)> value,
                                std::function<double(const State&)> rate) {
    return addChannel(HistoryChannel{std::move(name), std::move(unit), std::move(value),
                                     std::move(rate)});
}

int HistoryRecorder::addTipDeflection(const Beam& b, std::string name) {
    return addChannel(
        std::move(name), "m", [&b](const State& s) { return b.getTipDeflection(s); },
        [&b](const State& s) { return b.getTipDeflectionRate(s); });
}
int HistoryRecorder::addTipOutOfPlaneDeflection(const Beam& b, std::string name) {
    return addChannel(
        std::move(name), "m", [&b](const State& s) { return b.getTipOutOfPlaneDeflection(s); },
        [&b](const State& s) { return b.getTipOutOfPlaneDeflectionRate(s); });
}
int HistoryRecorder::addTipAxialDisplacement(const Beam& b, std::string name) {
    return addChannel(
        std::move(name), "m", [&b](const State& s) { return b.getTipAxialDisplacement(s); },
        [&b](const State& s) { return b.calcSectionMotion(s, b.getLength()).velocity[0]; });
}
int HistoryRecorder::addTipSlope(const Beam& b, std::string name) {
    return addChannel(
        std::move(name), "rad", [&b](const State& s) { return b.getTipSlope(s); },
        [&b](const State& s) { return angleRates(b.calcSectionMotion(s, b.getLength()))[0]; });
}
int HistoryRecorder::addTipOutOfPlaneSlope(const Beam& b, std::string name) {
    return addChannel(
        std::move(name), "rad", [&b](const State& s) { return b.getTipOutOfPlaneSlope(s); },
        [&b](const State& s) { return angleRates(b.calcSectionMotion(s, b.getLength()))[1]; });
}
int HistoryRecorder::addTipTwist(const Beam& b, std::string name) {
    return addChannel(
        std::move(name), "rad", [&b](const State& s) { return b.getTipTwist(s); },
        [&b](const State& s) { return angleRates(b.calcSectionMotion(s, b.getLength()))[2]; });
}
int HistoryRecorder::addDisplacement(const Beam& b, double x, int axis, std::string name) {
    checkAxis("addDisplacement", axis);
    if (!(x >= 0 && x <= b.getLength()))
        throw std::invalid_argument("flexbeam::HistoryRecorder::addDisplacement: x = " +
                                    str(x) + " m must lie in [0, L = " + str(b.getLength()) +
                                    " m]");
    return addChannel(
        std::move(name), "m", [&b, x, axis](const State& s) { return b.getDisplacement(s, x)[axis]; },
        [&b, x, axis](const State& s) { return b.calcSectionMotion(s, x).velocity[axis]; });
}
int HistoryRecorder::addSectionLoad(const Beam& b, double x, int component, std::string name,
                                    SectionLoadMethod method) {
    if (component < 0 || component > 5)
        throw std::invalid_argument("flexbeam::HistoryRecorder::addSectionLoad: component = " +
                                    std::to_string(component) +
                                    " must be 0..5 (N, V_y, V_z, T, M_y, M_z)");
    if (!(x >= 0 && x <= b.getLength()))
        throw std::invalid_argument("flexbeam::HistoryRecorder::addSectionLoad: x = " + str(x) +
                                    " m must lie in [0, L = " + str(b.getLength()) + " m]");
    return addChannel(std::move(name), component < 3 ? "N" : "N m",
                      [&b, x, component, method](const State& s) {
                          const SectionLoads l = b.calcSectionLoads(s, x, method);
                          const double v[6] = {l.N, l.Vy, l.Vz, l.T, l.My, l.Mz};
                          return v[component];
                      });
}
int HistoryRecorder::addLoadPower(const BeamLoad& load, std::string name) {
    return addChannel(std::move(name), "W",
                      [load](const State& s) { return load.calcPower(s); });
}
int HistoryRecorder::addTotalEnergy(const SimTK::MultibodySystem& system,
                                    const BeamSubsystem& beams, std::string name) {
    return addChannel(std::move(name), "J", [&system, &beams](const State& s) {
        return system.calcKineticEnergy(s) + beams.calcKineticEnergy(s) +
               system.calcPotentialEnergy(s);
    });
}
int HistoryRecorder::addMobilizerQ(const SimTK::MobilizedBody& body, int which,
                                   std::string name, std::string unit) {
    const SimTK::MobilizedBody mb = body;
    return addChannel(
        std::move(name), std::move(unit),
        [mb, which](const State& s) { return mb.getOneQ(s, which); },
        [mb, which](const State& s) { return mb.getOneQDot(s, which); });
}
int HistoryRecorder::addMobilizerU(const SimTK::MobilizedBody& body, int which,
                                   std::string name, std::string unit) {
    const SimTK::MobilizedBody mb = body;
    return addChannel(
        std::move(name), std::move(unit),
        [mb, which](const State& s) { return mb.getOneU(s, which); },
        [mb, which](const State& s) { return mb.getOneUDot(s, which); });
}
int HistoryRecorder::addStationLocation(const SimTK::MobilizedBody& body,
                                        const SimTK::Vec3& station, int axis, std::string name) {
    checkAxis("addStationLocation", axis);
    const SimTK::MobilizedBody mb = body;
    return addChannel(
        std::move(name), "m",
        [mb, station, axis](const State& s) {
            return mb.findStationLocationInGround(s, station)[axis];
        },
        [mb, station, axis](const State& s) {
            return mb.findStationVelocityInGround(s, station)[axis];
        });
}

void HistoryRecorder::setStopCondition(std::function<bool(const State&)> stop) {
    stop_ = std::move(stop);
}

const HistoryChannel& HistoryRecorder::getChannel(int i) const {
    if (i < 0 || i >= getNumChannels())
        throw std::invalid_argument("flexbeam::HistoryRecorder::getChannel: channel " +
                                    std::to_string(i) + " does not exist (there are " +
                                    std::to_string(getNumChannels()) + ")");
    return channels_[std::size_t(i)];
}

int HistoryRecorder::findChannel(const std::string& name) const {
    for (int i = 0; i < getNumChannels(); ++i)
        if (channels_[std::size_t(i)].name == name) return i;
    throw std::invalid_argument("flexbeam::HistoryRecorder::findChannel: no channel '" + name +
                                "'");
}

const std::vector<double>& HistoryRecorder::getValues(int i) const {
    getChannel(i);
    return values_[std::size_t(i)];
}

void HistoryRecorder::evaluate(const State& s, End& e) const {
    if (s.getSystemStage() < SimTK::Stage::Acceleration)
        system_.realize(s, SimTK::Stage::Acceleration);
    e.t = s.getTime();
    e.value.resize(channels_.size());
    e.rate.resize(channels_.size());
    for (std::size_t i = 0; i < channels_.size(); ++i) {
        e.value[i] = channels_[i].value(s);
        e.rate[i] = channels_[i].rate ? channels_[i].rate(s) : std::nan("");
    }
}

long HistoryRecorder::emit(const End& a, const End& b, double limit) {
    long n = 0;
    const double h = b.t - a.t;
    while (next_ < sampleTimes_.size()) {
        const double t = sampleTimes_[next_];
        if (t > limit || t > b.t) break;
        times_.push_back(t);
        if (t <= a.t || t == b.t) {
            const End& e = t == b.t ? b : a;
            for (std::size_t i = 0; i < channels_.size(); ++i) values_[i].push_back(e.value[i]);
        } else {
            // Cubic Hermite on [a, b] in s = (t - a)/h.
            const double s = (t - a.t) / h, s2 = s * s, s3 = s2 * s;
            const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
            const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
            for (std::size_t i = 0; i < channels_.size(); ++i) {
                const double v = channels_[i].rate
                                     ? h00 * a.value[i] + h10 * h * a.rate[i] +
                                           h01 * b.value[i] + h11 * h * b.rate[i]
                                     : (1 - s) * a.value[i] + s * b.value[i];
                values_[i].push_back(v);
            }
        }
        ++next_;
        ++n;
    }
    return n;
}

HistoryRunResult HistoryRecorder::run(SimTK::Integrator& integ, double finalTime) {
    using SimTK::Integrator;
    using SimTK::Stage;
    const double t0 = integ.getTime();
    if (!(finalTime >= t0))
        throw std::invalid_argument("flexbeam::HistoryRecorder::run: finalTime = " +
                                    str(finalTime) + " s must be >= the integrator's time " +
                                    str(t0) + " s");
    if (next_ < sampleTimes_.size() && sampleTimes_[next_] < t0 - 1e-12 * std::max(1.0, t0))
        throw std::invalid_argument(
            "flexbeam::HistoryRecorder::run: sample time " + str(sampleTimes_[next_]) +
            " s lies before the integrator's time " + str(t0) +
            " s and can no longer be recorded (set sample times from " + str(t0) + " s on)");

    integ.setReturnEveryInternalStep(true);
    HistoryRunResult result;
    const long steps0 = integ.getNumStepsTaken();
    End a, b;
    evaluate(integ.getState(), a);
    result.samples += emit(a, a, finalTime); // a sample at the start time
    SimTK::HandleEventsOptions handleOpts(integ.getConstraintToleranceInUse());
    if (integ.isInfinityNormInUse())
        handleOpts.setOption(SimTK::HandleEventsOptions::UseInfinityNorm);
    SimTK::Array_<SimTK::EventId> eventIds, reportIds;
    double lastEventTime = -SimTK::Infinity, lastReportTime = -SimTK::Infinity;

    try {
        while (!integ.isSimulationOver() && integ.getTime() < finalTime) {
            // The loop of TimeStepper::stepTo(), with a return after every
            // step (Simbody's TimeStepper.cpp).
            const double now = integ.getTime();
            system_.realize(integ.getState(), Stage::Time);
            system_.realize(integ.getAdvancedState(), Stage::Time);
            double nextEvent = SimTK::Infinity, nextReport = SimTK::Infinity;
            system_.calcTimeOfNextScheduledEvent(integ.getState(), nextEvent, eventIds,
                                                 lastEventTime != now);
            system_.calcTimeOfNextScheduledReport(integ.getState(), nextReport, reportIds,
                                                  lastReportTime != now);
            const Integrator::SuccessfulStepStatus status =
                integ.stepTo(std::min(nextReport, finalTime), std::min(nextEvent, finalTime));

            // A new step end: record the samples inside the step.
            const State& adv = integ.getAdvancedState();
            if (adv.getTime() > a.t) {
                evaluate(adv, b);
                result.samples += emit(a, b, finalTime);
                std::swap(a, b);
                if (stop_ && stop_(adv)) {
                    result.end = HistoryRunResult::End::Stopped;
                    break;
                }
            }

            SimTK::Event::Cause cause;
            const SimTK::Array_<SimTK::EventId>* ids = &eventIds;
            const SimTK::Array_<SimTK::EventId> none;
            switch (status) {
            case Integrator::ReachedStepLimit:
            case Integrator::StartOfContinuousInterval:
                continue;
            case Integrator::ReachedReportTime:
                if (integ.getTime() >= nextReport) {
                    system_.reportEvents(integ.getState(), SimTK::Event::Cause::Scheduled,
                                         reportIds);
                    lastReportTime = integ.getTime();
                }
                continue;
            case Integrator::ReachedScheduledEvent:
                cause = SimTK::Event::Cause::Scheduled;
                break;
            case Integrator::TimeHasAdvanced:
                cause = SimTK::Event::Cause::TimeAdvanced;
                ids = &none;
                break;
            case Integrator::ReachedEventTrigger:
                cause = SimTK::Event::Cause::Triggered;
                ids = &integ.getTriggeredEvents();
                break;
            case Integrator::EndOfSimulation:
                cause = SimTK::Event::Cause::Termination;
                ids = &none;
                break;
            default:
                throw std::logic_error("flexbeam::HistoryRecorder::run: unexpected status " +
                                       Integrator::getSuccessfulStepStatusString(status));
            }
            SimTK::HandleEventsResults results;
            const SimTK::Array_<SimTK::EventId> handled = *ids; // the integrator may reset them
            system_.handleEvents(integ.updAdvancedState(), cause, handled, handleOpts, results);
            if (status == Integrator::ReachedScheduledEvent) lastEventTime = integ.getTime();
            const Stage lowest = results.getLowestModifiedStage();
            const bool terminate =
                results.getExitStatus() == SimTK::HandleEventsResults::ShouldTerminate;
            integ.reinitialize(lowest, terminate);
            // A handler may have changed the state: the next step starts
            // from the state after the event.
            if (lowest < Stage::Report && !integ.isSimulationOver())
                evaluate(integ.getAdvancedState(), a);
        }
    } catch (...) {
        steps_ += integ.getNumStepsTaken() - steps0;
        integ.setReturnEveryInternalStep(false);
        throw;
    }
    if (result.end != HistoryRunResult::End::Stopped && integ.isSimulationOver() &&
        integ.getTime() < finalTime)
        result.end = HistoryRunResult::End::Terminated;
    // The time of the last State used: the final time, or the step end where
    // the run stopped.
    result.time = result.end == HistoryRunResult::End::ReachedFinalTime
                      ? integ.getTime()
                      : a.t;
    result.steps = integ.getNumStepsTaken() - steps0;
    steps_ += result.steps;
    integ.setReturnEveryInternalStep(false);
    return result;
}

void HistoryRecorder::writeCsv(const std::string& path) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam::HistoryRecorder::writeCsv: cannot write '" + path +
                                 "'");
    f << "t [s]";
    for (const HistoryChannel& c : channels_) f << "," << c.name << " [" << c.unit << "]";
    f << "\n";
    f.precision(17);
    for (std::size_t k = 0; k < times_.size(); ++k) {
        f << times_[k];
        for (const std::vector<double>& v : values_) f << "," << v[k];
        f << "\n";
    }
    if (!f)
        throw std::runtime_error("flexbeam::HistoryRecorder::writeCsv: writing '" + path +
                                 "' failed");
}

} // namespace flexbeam
