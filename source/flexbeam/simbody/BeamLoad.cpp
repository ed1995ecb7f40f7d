// BeamLoad's handle: the loads' validation and records, the amplitude, the
// power and resultant outputs, and the power Measure (BeamLoad.h). Their
// evaluation is in AppliedLoadEvaluation.cpp.

#include "flexbeam/simbody/BeamLoad.h"

#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace flexbeam {

using SimTK::Stage;
using SimTK::State;
using SimTK::Vec3;

namespace {

[[noreturn]] void reject(const char* function, const std::string& parameter, double value,
                         const std::string& unit, const std::string& rule) {
    std::ostringstream os;
    os.precision(10);
    os << "flexbeam::BeamLoad::" << function << ": " << parameter << " = " << value
       << (unit.empty() ? "" : " ") << unit << ": must " << rule;
    throw std::invalid_argument(os.str());
}

void requireFinite(const char* function, const char* parameter, const Vec3& v,
                   const char* unit) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(v[i]))
            reject(function, std::string(parameter) + "[" + std::to_string(i) + "]", v[i], unit,
                   "be finite");
}

// The record's Beam: its pieces and where they start; checks that the Beam
// belongs to this subsystem.
BeamSubsystem::Guts::LoadRecord recordFor(const char* function, BeamSubsystem& beams,
                                          const Beam& beam, bool sameSubsystem) {
    if (!sameSubsystem)
        throw std::invalid_argument(std::string("flexbeam::BeamLoad::") + function +
                                    ": the beam (index " + std::to_string(beam.getIndex()) +
                                    ") belongs to another BeamSubsystem; add the load to "
                                    "the beam's own subsystem");
    (void)beams;
    BeamSubsystem::Guts::LoadRecord r;
    for (int i = 0; i < beam.getNumPieces(); ++i) {
        r.pieces.push_back(beam.getPiece(i).getIndex());
        r.pieceStart.push_back(beam.getPieceStart(i));
    }
    return r;
}

void checkStation(const char* function, const char* parameter, double x, double L) {
    if (!(std::isfinite(x) && x >= 0 && x <= L))
        reject(function, parameter, x, "m",
               "lie in [0, L] with the beam's length L = " + std::to_string(L) + " m");
}

void checkSpan(const char* function, double from, double& to, double L) {
    checkStation(function, "from", from, L);
    if (std::isnan(to))
        to = L;
    checkStation(function, "to", to, L);
    if (!(to > from))
        reject(function, "to", to, "m",
               "exceed from = " + std::to_string(from) + " m (an empty span)");
}

} // namespace

BeamLoad BeamLoad::point(BeamSubsystem& beams, const Beam& beam, double station,
                         const Vec3& force, const Vec3& moment, LoadFrame frame) {
    requireFinite("point", "force", force, "N");
    requireFinite("point", "moment", moment, "N m");
    BeamSubsystem::Guts::LoadRecord r =
        recordFor("point", beams, beam, &beams.updGuts() == beam.guts_);
    checkStation("point", "station", station, beam.getLength());
    r.point = true;
    r.station = station;
    r.frame = frame;
    r.constant = {force, moment};
    return BeamLoad(&beams.updGuts(), beams.updGuts().addLoad(std::move(r)));
}

BeamLoad BeamLoad::point(BeamSubsystem& beams, const Beam& beam, double station,
                         LoadFunction load, LoadFrame frame) {
    if (!load)
        throw std::invalid_argument("flexbeam::BeamLoad::point: the load function is empty");
    BeamSubsystem::Guts::LoadRecord r =
        recordFor("point", beams, beam, &beams.updGuts() == beam.guts_);
    checkStation("point", "station", station, beam.getLength());
    r.point = true;
    r.station = station;
    r.frame = frame;
    r.function = std::move(load);
    return BeamLoad(&beams.updGuts(), beams.updGuts().addLoad(std::move(r)));
}

BeamLoad BeamLoad::distributed(BeamSubsystem& beams, const Beam& beam,
                               const Vec3& forcePerLength, const Vec3& momentPerLength,
                               LoadFrame frame, double from, double to) {
    requireFinite("distributed", "forcePerLength", forcePerLength, "N/m");
    requireFinite("distributed", "momentPerLength", momentPerLength, "N m/m");
    BeamSubsystem::Guts::LoadRecord r =
        recordFor("distributed", beams, beam, &beams.updGuts() == beam.guts_);
    checkSpan("distributed", from, to, beam.getLength());
    r.point = false;
    r.from = from;
    r.to = to;
    r.frame = frame;
    r.constant = {forcePerLength, momentPerLength};
    return BeamLoad(&beams.updGuts(), beams.updGuts().addLoad(std::move(r)));
}

BeamLoad BeamLoad::distributed(BeamSubsystem& beams, const Beam& beam, LoadFunction load,
                               LoadFrame frame, double from, double to,
                               const Quadrature& quadrature) {
    if (!load)
        throw std::invalid_argument(
            "flexbeam::BeamLoad::distributed: the load function is empty");
    BeamSubsystem::Guts::LoadRecord r =
        recordFor("distributed", beams, beam, &beams.updGuts() == beam.guts_);
    checkSpan("distributed", from, to, beam.getLength());
    if (quadrature.points < 1 || quadrature.points > 5)
        reject("distributed", "quadrature.points", quadrature.points, "",
               "be 1, 2, 3, 4 or 5 (Gauss-Legendre points per interval)");
    for (std::size_t i = 0; i < quadrature.breaks.size(); ++i)
        checkStation("distributed", ("quadrature.breaks[" + std::to_string(i) + "]").c_str(),
                     quadrature.breaks[i], beam.getLength());
    r.point = false;
    r.from = from;
    r.to = to;
    r.frame = frame;
    r.function = std::move(load);
    r.points = quadrature.points;
    r.breaks = quadrature.breaks;
    return BeamLoad(&beams.updGuts(), beams.updGuts().addLoad(std::move(r)));
}

BeamLoad BeamLoad::table(BeamSubsystem& beams, const Beam& beam,
                         const std::vector<double>& stations,
                         const std::vector<Vec3>& forcePerLength,
                         const std::vector<Vec3>& momentPerLength, LoadFrame frame) {
    const double L = beam.getLength();
    if (stations.size() < 2)
        reject("table", "stations.size()", double(stations.size()), "",
               "be at least 2 (a table interpolates between stations)");
    if (forcePerLength.size() != stations.size())
        reject("table", "forcePerLength.size()", double(forcePerLength.size()), "",
               "equal stations.size() = " + std::to_string(stations.size()));
    if (!momentPerLength.empty() && momentPerLength.size() != stations.size())
        reject("table", "momentPerLength.size()", double(momentPerLength.size()), "",
               "equal stations.size() = " + std::to_string(stations.size()) +
                   " (or be empty: no moment)");
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const std::string at = "[" + std::to_string(i) + "]";
        checkStation("table", ("stations" + at).c_str(), stations[i], L);
        if (i > 0 && !(stations[i] > stations[i - 1]))
            reject("table", "stations" + at, stations[i], "m",
                   "exceed stations[" + std::to_string(i - 1) +
                       "] = " + std::to_string(stations[i - 1]) + " m (ascending)");
        requireFinite("table", ("forcePerLength" + at).c_str(), forcePerLength[i], "N/m");
        if (!momentPerLength.empty())
            requireFinite("table", ("momentPerLength" + at).c_str(), momentPerLength[i],
                          "N m/m");
    }
    const std::vector<double> x = stations;
    const std::vector<Vec3> f = forcePerLength;
    const std::vector<Vec3> m =
        momentPerLength.empty() ? std::vector<Vec3>(stations.size(), Vec3(0)) : momentPerLength;
    LoadFunction interpolate = [x, f, m](const State&, const SectionKinematics& k) {
        const double s = k.station;
        std::size_t j = std::upper_bound(x.begin(), x.end(), s) - x.begin();
        j = std::clamp<std::size_t>(j, 1, x.size() - 1);
        const double t = std::clamp((s - x[j - 1]) / (x[j] - x[j - 1]), 0.0, 1.0);
        return LoadValue{(1 - t) * f[j - 1] + t * f[j], (1 - t) * m[j - 1] + t * m[j]};
    };
    Quadrature q;
    q.breaks = stations;
    return distributed(beams, beam, std::move(interpolate), frame, stations.front(),
                       stations.back(), q);
}

void BeamLoad::setAmplitude(State& state, double amplitude) const {
    if (!std::isfinite(amplitude))
        reject("setAmplitude", "amplitude", amplitude, "", "be finite");
    guts_->updLoadAmplitudes(state)[index_] = amplitude;
}

double BeamLoad::getAmplitude(const State& state) const {
    return guts_->loadAmplitudes(state)[index_];
}

double BeamLoad::calcPower(const State& state) const {
    guts_->requireStage(state, Stage::Dynamics, "BeamLoad::calcPower");
    return guts_->dynamicsCache(state).loadPower.at(index_);
}

SimTK::SpatialVec BeamLoad::calcResultantInGround(const State& state) const {
    guts_->requireStage(state, Stage::Dynamics, "BeamLoad::calcResultantInGround");
    return guts_->dynamicsCache(state).loadResultant.at(index_);
}

int BeamLoad::getNumStations() const {
    std::vector<BeamSubsystem::Guts::LoadSample> samples;
    const BeamSubsystem::Guts::LoadRecord& r = guts_->load(index_);
    for (int b : r.pieces)
        guts_->appendLoadSamples(index_, b, 0.0, samples);
    return int(samples.size());
}

class BeamLoadPower::Implementation : public SimTK::Measure_<SimTK::Real>::Implementation {
public:
    explicit Implementation(const BeamSubsystem::Guts* guts)
        : SimTK::Measure_<SimTK::Real>::Implementation(1), guts_(guts) {}
    Implementation* cloneVirtual() const override { return new Implementation(*this); }
    int getNumTimeDerivativesVirtual() const override { return 0; }
    Stage getDependsOnStageVirtual(int) const override { return Stage::Dynamics; }
    void calcCachedValueVirtual(const State& s, int, SimTK::Real& value) const override {
        value = 0;
        if (guts_->numLoads() == 0)
            return;
        for (double p : guts_->dynamicsCache(s).loadPower)
            value += p;
    }

private:
    const BeamSubsystem::Guts* guts_;
};

BeamLoadPower::BeamLoadPower(BeamSubsystem& beams)
    : SimTK::Measure_<SimTK::Real>(beams, new Implementation(&beams.getGuts()),
                                   SimTK::AbstractMeasure::SetHandle()) {}

} // namespace flexbeam
