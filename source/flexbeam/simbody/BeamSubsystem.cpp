#include "flexbeam/simbody/BeamSubsystem.h"

#include "flexbeam/simbody/Beam.h"

#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

// No 'using namespace SimTK': its catch-all comparison operator templates
// collide with Eigen's internal enum comparisons.
using SimTK::Array_;
using SimTK::DecorativeCylinder;
using SimTK::DecorativeGeometry;
using SimTK::DecorativeLine;
using SimTK::DecorativeSphere;
using SimTK::ForceSubsystem;
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::MultibodySystem;
using SimTK::Real;
using SimTK::Rotation;
using SimTK::SimbodyMatterSubsystem;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Subsystem;
using SimTK::SubsystemIndex;
using SimTK::System;
using SimTK::Transform;
using SimTK::Value;
using SimTK::Vec2;
using SimTK::Vec3;
using SimTK::Vector;
using SimTK::Vector_;

namespace flexbeam {

namespace {

// Drawing defaults (BeamDrawing): a tube of 1 % of the length; red at the
// curvature at the root of a static tip deflection of 5 % of the length.
double drawnRadius(const BeamDrawing& d, double L) {
    return std::isnan(d.radius) ? 0.01 * L : d.radius;
}
double drawnCurvatureScale(const BeamDrawing& d, double L) {
    return std::isnan(d.curvatureScale) ? 3 * (0.05 * L) / (L * L) : d.curvatureScale;
}

// Terminates the simulation when a beam's deflection leaves the range the
// small-deformation model describes.
class DivergenceHandler : public SimTK::TriggeredEventHandler {
public:
    explicit DivergenceHandler(const BeamSubsystem::Guts& guts)
        : TriggeredEventHandler(Stage::Dynamics), guts_(guts) {
        getTriggerInfo().setTriggerOnRisingSignTransition(false);
    }
    Real getValue(const State& s) const override { return guts_.divergenceMargin(s); }
    void handleEvent(State& s, Real, bool& shouldTerminate) const override {
        guts_.recordDivergence(guts_.describeDivergence(s));
        shouldTerminate = true;
    }

private:
    const BeamSubsystem::Guts& guts_;
};
} // namespace

//------------------------------------------------------------------------------
// BeamSubsystem handle
//------------------------------------------------------------------------------
BeamSubsystem::BeamSubsystem(MultibodySystem& system) {
    adoptSubsystemGuts(new Guts());
    system.addForceSubsystem(*this); // the system takes ownership of the guts
    system.addEventHandler(new DivergenceHandler(getGuts()));
}

const std::string& BeamSubsystem::getDivergenceMessage() const {
    return getGuts().divergence();
}

const BeamSubsystem::Guts& BeamSubsystem::getGuts() const {
    return dynamic_cast<const Guts&>(getSubsystemGuts());
}
BeamSubsystem::Guts& BeamSubsystem::updGuts() {
    return dynamic_cast<Guts&>(updSubsystemGuts());
}

void BeamSubsystem::setGravity(const Vec3& g) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(g[i])) {
            std::ostringstream os;
            os << "flexbeam::BeamSubsystem::setGravity: gravity must be finite, got "
               << g;
            throw std::invalid_argument(os.str());
        }
    updGuts().setGravity(g);
}
const Vec3& BeamSubsystem::getGravity() const {
    return getGuts().gravity();
}
Vec3 BeamSubsystem::getGravity(const State& state) const {
    getGuts().requireStage(state, SimTK::Stage::Model, "BeamSubsystem::getGravity");
    return getGuts().gravityIn(state);
}
void BeamSubsystem::setShowDeformedShape(bool show) {
    updGuts().setShowDeformedShape(show);
}
void BeamSubsystem::setDrawing(const BeamDrawing& d) {
    auto reject = [](const std::string& what, double v, const std::string& rule) {
        std::ostringstream os;
        os << "flexbeam::BeamSubsystem::setDrawing: BeamDrawing." << what << " must "
           << rule << ", got " << v;
        throw std::invalid_argument(os.str());
    };
    if (!std::isnan(d.radius) && !(std::isfinite(d.radius) && d.radius > 0))
        reject("radius", d.radius,
               "be positive and finite (m), or NaN for 1 % of the length");
    if (!(std::isfinite(d.magnification) && d.magnification >= 0))
        reject("magnification", d.magnification, "be non-negative and finite");
    if (!std::isnan(d.curvatureScale) &&
        !(std::isfinite(d.curvatureScale) && d.curvatureScale > 0))
        reject("curvatureScale", d.curvatureScale,
               "be positive and finite (1/m), or NaN");
    for (int i = 0; i < 3; ++i)
        if (!(d.color[i] >= 0 && d.color[i] <= 1))
            reject("color component", d.color[i], "lie in [0, 1]");
    if (!(std::isfinite(d.loadScale) && d.loadScale >= 0))
        reject("loadScale", d.loadScale, "be non-negative and finite (m/N; 0: not drawn)");
    updGuts().setDrawing(d);
}
const BeamDrawing& BeamSubsystem::getDrawing() const {
    return getGuts().drawing();
}
std::string BeamSubsystem::describeDrawing() const {
    const Guts& g = getGuts();
    const BeamDrawing& d = g.drawing();
    std::ostringstream os;
    os.precision(3);
    for (int b = 0; b < g.numBeams(); ++b) {
        const double L = g.beam(b).model->length();
        os << "flexbeam: beam " << b << " drawn as a tube of radius " << drawnRadius(d, L)
           << " m";
        if (d.magnification != 1)
            os << ", deflections x" << d.magnification;
        if (d.colorByCurvature)
            os << ", coloured by |curvature| from 0 (blue) to "
               << drawnCurvatureScale(d, L) << " 1/m and above (red)";
        os << "\n";
    }
    return os.str();
}
void BeamSubsystem::assembleCarriedBodies(State& state) const {
    getGuts().assembleCarriedBodies(state);
}
int BeamSubsystem::getNumBeams() const {
    return getGuts().numBeams();
}
// find() relies on this: the handle is its base and nothing more.
static_assert(sizeof(BeamSubsystem) == sizeof(SimTK::ForceSubsystem),
              "BeamSubsystem must add no data to SimTK::ForceSubsystem");

const BeamSubsystem* BeamSubsystem::find(const SimTK::MultibodySystem& system) {
    for (SimTK::SubsystemIndex i(0); i < system.getNumSubsystems(); ++i) {
        const SimTK::Subsystem& sub = system.getSubsystem(i);
        if (dynamic_cast<const Guts*>(&sub.getSubsystemGuts()))
            // The System keeps its subsystems as Subsystem handles; a
            // BeamSubsystem handle adds no data to its base, so the System's
            // handle is this subsystem's (Simbody's own downcast() idiom).
            return static_cast<const BeamSubsystem*>(&sub);
    }
    return nullptr;
}
Beam BeamSubsystem::getBeam(int index) const {
    const Guts& g = getGuts();
    if (index < 0 || index >= g.numBeams())
        throw std::out_of_range("flexbeam::BeamSubsystem::getBeam: beam " +
                                std::to_string(index) + " does not exist (the subsystem has " +
                                std::to_string(g.numBeams()) + ")");
    // A later piece of a split beam is addressed alone; a first piece (or an
    // unsplit beam) with everything it is made of.
    for (int b = 0; b < g.numBeams(); ++b) {
        const std::vector<int>& pieces = g.beam(b).pieces;
        if (pieces.size() > 1 && pieces.front() != index &&
            std::find(pieces.begin(), pieces.end(), index) != pieces.end())
            return Beam(const_cast<Guts*>(&g), index, true);
    }
    return Beam(const_cast<Guts*>(&g), index, false);
}
std::vector<Beam> BeamSubsystem::getBeams() const {
    const Guts& g = getGuts();
    std::vector<bool> laterPiece(std::size_t(g.numBeams()), false);
    for (int b = 0; b < g.numBeams(); ++b) {
        const std::vector<int>& pieces = g.beam(b).pieces;
        for (std::size_t i = 1; i < pieces.size(); ++i)
            laterPiece[std::size_t(pieces[i])] = true;
    }
    std::vector<Beam> out;
    for (int b = 0; b < g.numBeams(); ++b)
        if (!laterPiece[std::size_t(b)])
            out.push_back(Beam(const_cast<Guts*>(&g), b, false));
    return out;
}
bool BeamSubsystem::isCarried(SimTK::MobilizedBodyIndex body) const {
    const Guts& g = getGuts();
    for (int b = 0; b < g.numBeams(); ++b)
        for (const auto& c : g.beam(b).carried)
            if (c.body == body)
                return true;
    return false;
}
int BeamSubsystem::getNumForwardDynamicsCalls(const State& state) const {
    getGuts().requireStage(state, SimTK::Stage::Model, "BeamSubsystem::getNumForwardDynamicsCalls");
    return getGuts().forwardDynamicsCalls(state);
}

Real BeamSubsystem::calcKineticEnergy(const State& s) const {
    const Guts& g = getGuts();
    g.requireStage(s, SimTK::Stage::Velocity, "BeamSubsystem::calcKineticEnergy");
    Real ke = 0;
    for (int b = 0; b < g.numBeams(); ++b)
        ke += g.beam(b).model->kineticEnergy(g.q(s, b), g.qd(s, b), g.frameMotion(s, b));
    // The carried bodies' energy is in the beams' (second order); the matter
    // subsystem counts it too (exactly).
    return ke - g.carriedKineticEnergy(s);
}

Real BeamSubsystem::calcPotentialEnergy(const State& s) const {
    getGuts().requireStage(s, SimTK::Stage::Position, "BeamSubsystem::calcPotentialEnergy");
    return getGuts().calcPotentialEnergy(s);
}

Real BeamSubsystem::calcDissipatedPower(const State& s) const {
    const Guts& g = getGuts();
    g.requireStage(s, SimTK::Stage::Velocity, "BeamSubsystem::calcDissipatedPower");
    Real p = 0;
    for (int b = 0; b < g.numBeams(); ++b)
        p += g.beam(b)
                 .model->dissipation(g.q(s, b), g.qd(s, b), g.frameMotion(s, b))
                 .total();
    return p;
}

SpatialVec BeamSubsystem::calcMomentumAboutGroundOrigin(const State& s) const {
    const Guts& g = getGuts();
    g.requireStage(s, SimTK::Stage::Velocity, "BeamSubsystem::calcMomentumAboutGroundOrigin");
    SpatialVec m(Vec3(0), Vec3(0));
    for (int b = 0; b < g.numBeams(); ++b)
        m += g.momentumInGround(s, b);
    return m - g.carriedMomentum(s);
}

//------------------------------------------------------------------------------
// Guts
//------------------------------------------------------------------------------
BeamSubsystem::Guts::Guts() : ForceSubsystem::Guts("flexbeam::BeamSubsystem", "0.1.0") {}

int BeamSubsystem::Guts::addBeam(BeamRecord record) {
    beams_.push_back(std::move(record));
    invalidateSubsystemTopologyCache();
    return int(beams_.size()) - 1;
}

Eigen::VectorXd BeamSubsystem::Guts::q(const State& s, int b) const {
    const Vector& z = getZ(s);
    const int n = beams_[b].model->numCoordinates();
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i)
        r[i] = z[zOffset_[b] + i];
    return r;
}

Eigen::VectorXd BeamSubsystem::Guts::qd(const State& s, int b) const {
    const Vector& z = getZ(s);
    const int n = beams_[b].model->numCoordinates();
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i)
        r[i] = z[zOffset_[b] + n + i];
    return r;
}

void BeamSubsystem::Guts::setQ(State& s, int b, const Eigen::VectorXd& v,
                               bool rates) const {
    const int n = beams_[b].model->numCoordinates();
    if (v.size() != n) {
        std::ostringstream os;
        os << "flexbeam::Beam::" << (rates ? "setQDot" : "setQ") << ": expected " << n
           << " values (BeamModel::numCoordinates()), got " << v.size();
        throw std::invalid_argument(os.str());
    }
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) {
            std::ostringstream os;
            os << "flexbeam::Beam::" << (rates ? "setQDot" : "setQ") << ": entry " << i
               << " must be finite, got " << v[i];
            throw std::invalid_argument(os.str());
        }
    Vector& z = updZ(s);
    for (int i = 0; i < n; ++i)
        z[zOffset_[b] + (rates ? n : 0) + i] = v[i];
}

Transform BeamSubsystem::Guts::X_GF(const State& s, int b) const {
    const BeamRecord& r = beams_[b];
    if (r.parent < 0)
        return matter().getMobilizedBody(r.hub).getBodyTransform(s) * r.X_BF;
    // The parent's section frame at the station (positions only: Stage::Position).
    const BeamModel& pm = *beams_[r.parent].model;
    const Eigen::VectorXd qp = pm.toFE(q(s, r.parent));
    const Eigen::Vector3d u = pm.displacement(qp, r.parentStation);
    const SimTK::Rotation R_PS(toSimTKMat33(pm.sectionRotation(qp, r.parentStation)));
    return X_GF(s, r.parent) *
           Transform(R_PS * r.R_SF, Vec3(r.parentStation + u[0], u[1], u[2]));
}

BeamSubsystem::Guts::RootKinematics BeamSubsystem::Guts::rootKinematics(const State& s,
                                                                        int b) const {
    if (const int p = beams_[b].parent; p >= 0)
        return childKinematics(b, rootKinematics(s, p), q(s, p), qd(s, p));
    const MobilizedBody& mb = matter().getMobilizedBody(beams_[b].hub);
    const Transform& X_GB = mb.getBodyTransform(s);
    const SpatialVec& V_GB = mb.getBodyVelocity(s);
    RootKinematics k;
    k.R_GF = X_GB.R() * beams_[b].X_BF.R();
    k.p_BF_G = X_GB.R() * beams_[b].X_BF.p();
    k.w_G = V_GB[0];
    const Vec3 vF = V_GB[1] + k.w_G % k.p_BF_G;
    k.V.omega = toEigen(~k.R_GF * k.w_G);
    k.V.velocity = toEigen(~k.R_GF * vF);
    return k;
}

double BeamSubsystem::Guts::gravityPotential(const State& s, int b) const {
    const Vec3 g = gravityIn(s);
    if (g == Vec3(0))
        return 0;
    const BeamModel& m = *beams_[b].model;
    const Transform X = X_GF(s, b);
    const Vec3 c_G = X.R() * toSimTK(m.firstMassMoment(q(s, b)));
    return -dot(g, m.totalMass() * X.p() + c_G);
}

Vec3 BeamSubsystem::Guts::gravityIn(const State& s) const {
    if (gravityForces_.empty() && uniformGravityForces_.empty())
        return gravity_;
    Vec3 g(0);
    for (const SimTK::Force::Gravity& f : gravityForces_)
        if (!f.isDisabled(s))
            g += f.getGravityVector(s);
    for (const SimTK::Force::UniformGravity& f : uniformGravityForces_)
        if (!f.isDisabled(s))
            g += f.getGravity();
    return g;
}

SpatialVec BeamSubsystem::Guts::momentumInGround(const State& s, int b) const {
    const BeamModel& m = *beams_[b].model;
    const Vector6d P = m.spatialMomentum(q(s, b), qd(s, b), frameMotion(s, b));
    const Transform X = X_GF(s, b);
    const Vec3 L_G = X.R() * Vec3(P[3], P[4], P[5]);
    const Vec3 H_G = X.R() * Vec3(P[0], P[1], P[2]) + X.p() % L_G;
    return {H_G, L_G};
}

bool BeamSubsystem::Guts::hasEnabledConstraints(const State& s) const {
    const SimbodyMatterSubsystem& mat = matter();
    for (SimTK::ConstraintIndex c(0); c < mat.getNumConstraints(); ++c)
        if (!mat.getConstraint(c).isDisabled(s))
            return true;
    return false;
}

double BeamSubsystem::Guts::divergenceMargin(const State& s) const {
    double margin = std::numeric_limits<double>::infinity();
    for (int b = 0; b < numBeams(); ++b)
        margin = std::min(
            margin, beams_[b].model->divergenceMargin(beams_[b].model->toFE(q(s, b))));
    return margin;
}

std::string BeamSubsystem::Guts::describeDivergence(const State& s) const {
    for (int b = 0; b < numBeams(); ++b) {
        // At the event the deflection sits on the limit: a hair of slack.
        const BeamModel& m = *beams_[b].model;
        const std::string why =
            m.checkDivergence(m.toFE(q(s, b)), m.toFE(qd(s, b)), 1e-6);
        if (!why.empty()) {
            std::ostringstream os;
            os << "flexbeam::Beam " << b << " diverged at t = " << s.getTime()
               << " s: " << why;
            return os.str();
        }
    }
    return {};
}

Real BeamSubsystem::Guts::calcPotentialEnergy(const State& s) const {
    Real pe = 0;
    for (int b = 0; b < numBeams(); ++b)
        pe += beams_[b].model->strainEnergy(q(s, b)) + gravityPotential(s, b);
    return pe + carriedGravityPotential(s);
}

int BeamSubsystem::Guts::touchedSlot(MobilizedBodyIndex body) const {
    for (std::size_t t = 0; t < touched_.size(); ++t)
        if (touched_[t] == body)
            return int(t);
    touched_.push_back(body);
    return int(touched_.size()) - 1;
}

int BeamSubsystem::Guts::realizeSubsystemTopologyImpl(State& s) const {
    const System& sys = getSystem();
    for (SubsystemIndex i(getMySubsystemIndex() + 1); i < sys.getNumSubsystems(); ++i) {
        const Subsystem& other = sys.getSubsystem(i);
        if (dynamic_cast<const ForceSubsystem::Guts*>(&other.getSubsystemGuts())) {
            std::ostringstream os;
            os << "flexbeam::BeamSubsystem must be the last force subsystem of the "
                  "system, but "
                  "force subsystem '"
               << other.getName() << "' (subsystem " << int(i)
               << ") was added after it (subsystem " << int(getMySubsystemIndex())
               << "). Construct the BeamSubsystem after every GeneralForceSubsystem.";
            throw std::logic_error(os.str());
        }
    }
    matter_ = &getMultibodySystem().getMatterSubsystem();
    // The system's gravity: every Force::Gravity (and Force::UniformGravity)
    // of its GeneralForceSubsystems. The beams feel what they apply, read from
    // the State; a vector given to setGravity() must agree with them.
    gravityForces_.clear();
    uniformGravityForces_.clear();
    Vec3 defaultGravity(0);
    for (SubsystemIndex i(0); i < sys.getNumSubsystems(); ++i) {
        const Subsystem& sub = sys.getSubsystem(i);
        if (sub.getName() != "GeneralForceSubsystem")
            continue;
        const auto& forces = static_cast<const SimTK::GeneralForceSubsystem&>(sub);
        for (SimTK::ForceIndex f(0); f < forces.getNumForces(); ++f) {
            const SimTK::Force& force = forces.getForce(f);
            if (SimTK::Force::Gravity::isInstanceOf(force)) {
                gravityForces_.push_back(SimTK::Force::Gravity::downcast(force));
                if (!force.isDisabledByDefault())
                    defaultGravity += gravityForces_.back().getDefaultGravityVector();
            } else if (SimTK::Force::UniformGravity::isInstanceOf(force)) {
                uniformGravityForces_.push_back(SimTK::Force::UniformGravity::downcast(force));
                if (!force.isDisabledByDefault())
                    defaultGravity += uniformGravityForces_.back().getGravity();
            }
        }
    }
    if (gravityExplicit_ && !(gravityForces_.empty() && uniformGravityForces_.empty()) &&
        (gravity_ - defaultGravity).norm() > 1e-12 * std::max(1.0, defaultGravity.norm())) {
        std::ostringstream os;
        os << "flexbeam::BeamSubsystem: setGravity(" << gravity_
           << " m/s^2) does not agree with the system's Force::Gravity (" << defaultGravity
           << " m/s^2): the beams would feel another gravity than the bodies. Remove the "
              "setGravity() call (the beams follow the system's Force::Gravity, from the "
              "State) or give it the same vector";
        throw std::logic_error(os.str());
    }
    zOffset_.clear();
    touched_.clear();
    hubSlot_.clear();
    carriedSlot_.clear();
    int nz = 0;
    for (const BeamRecord& r : beams_) {
        if (int(r.hub) >= matter().getNumBodies())
            throw std::logic_error("flexbeam::BeamSubsystem: a beam's hub body index " +
                                   std::to_string(int(r.hub)) +
                                   " is not a body of this system's matter subsystem");
        zOffset_.push_back(nz);
        nz += 2 * r.model->numCoordinates();
        hubSlot_.push_back(r.parent < 0 ? touchedSlot(r.hub) : -1);
        carriedSlot_.emplace_back();
        for (const CarriedRecord& c : r.carried) {
            if (matter().getMobilizedBody(c.body).hasMotion()) {
                std::ostringstream os;
                os << "flexbeam::Beam::carry: carried body (MobilizedBodyIndex "
                   << int(c.body)
                   << ") has a Motion on its mobilizer; a carried body's motion is the "
                      "beam's, so its mobilizer must be free (put Motions on the joints "
                      "of "
                      "its children instead)";
                throw std::logic_error(os.str());
            }
            carriedSlot_.back().push_back(touchedSlot(c.body));
        }
    }
    if (nz > 0)
        allocateZ(s, Vector(nz, 0.0));
    dynamicsCache_ = allocateCacheEntry(s, Stage::Dynamics, new Value<DynamicsCache>());
    // The loads along the beams: every load's stations on each beam, in
    // order (AppliedLoadEvaluation.cpp), and their amplitudes.
    // The constant distributed loads in Ground or Root axes by their exact
    // operators; the others at their stations.
    loadSamples_.assign(beams_.size(), {});
    loadStations_.assign(beams_.size(), {});
    uniformLoads_.assign(beams_.size(), {});
    for (int b = 0; b < numBeams(); ++b) {
        const BeamModel& m = *beams_[b].model;
        for (int i = 0; i < numLoads(); ++i) {
            if (!isUniformOn(i, b)) {
                appendLoadSamples(i, b, 0.0, loadSamples_[b]);
                continue;
            }
            const LoadRecord& r = loads_[i];
            const std::size_t k =
                std::find(r.pieces.begin(), r.pieces.end(), b) - r.pieces.begin();
            const double lo = std::max(r.from - r.pieceStart[k], 0.0);
            const double hi = std::min(r.to - r.pieceStart[k], m.length());
            if (hi > lo + 1e-12 * m.length())
                uniformLoads_[b].push_back({i, m.uniformLoadOperators(lo, hi)});
        }
        std::stable_sort(loadSamples_[b].begin(), loadSamples_[b].end(),
                         [](const LoadSample& a, const LoadSample& c) {
                             return a.station < c.station;
                         });
        std::vector<double> stations;
        for (const LoadSample& smp : loadSamples_[b])
            stations.push_back(smp.station);
        loadStations_[b] = m.prepareStations(stations);
    }
    if (!loads_.empty())
        loadAmplitudes_ = allocateDiscreteVariable(
            s, Stage::Dynamics, new Value<Vector>(Vector(numLoads(), 1.0)));
    return 0;
}

int BeamSubsystem::Guts::realizeSubsystemInstanceImpl(const State& s) const {
    if (beams_.empty())
        return 0;
    for (int b = 0; b < numBeams(); ++b) {
        const Real mass = matter().getMobilizedBody(beams_[b].hub).getBodyMass(s);
        if (!(mass > 0)) {
            std::ostringstream os;
            os << "flexbeam::Beam " << b << ": its hub body (MobilizedBodyIndex "
               << int(beams_[b].hub) << ") has mass " << mass
               << " kg; a hub body must have positive mass in Simbody (the matter mass "
                  "matrix must be nonsingular)";
            throw std::logic_error(os.str());
        }
    }
    for (int b = 0; b < numBeams(); ++b)
        for (std::size_t j = 0; j < beams_[b].carried.size(); ++j) {
            const CarriedRecord& c = beams_[b].carried[j];
            const MobilizedBody& mb = matter().getMobilizedBody(c.body);
            const SimTK::MassProperties& mp = mb.getBodyMassProperties(s);
            const SimTK::MassProperties& used = c.massProperties;
            if (std::abs(mp.getMass() - used.getMass()) > 1e-12 * used.getMass() ||
                (mp.getMassCenter() - used.getMassCenter()).norm() > 1e-12 ||
                (mp.getUnitInertia().asSymMat33() - used.getUnitInertia().asSymMat33())
                        .norm() > 1e-12 * used.getUnitInertia().asSymMat33().norm()) {
                std::ostringstream os;
                os << "flexbeam::Beam " << b << ": carried body (MobilizedBodyIndex "
                   << int(c.body) << ") has mass properties in this State (mass "
                   << mp.getMass()
                   << " kg) that differ from those it had when carry() was "
                      "called (mass "
                   << used.getMass()
                   << " kg); the beam's equations include the carried body's inertia, so "
                      "set "
                      "its mass properties on the Body before calling Beam::carry()";
                throw std::logic_error(os.str());
            }
            if (mb.isLocked(s)) {
                std::ostringstream os;
                os << "flexbeam::Beam " << b << ": carried body (MobilizedBodyIndex "
                   << int(c.body)
                   << ") has a locked mobilizer; a carried body's mobilizer must be free "
                      "to "
                      "follow the beam";
                throw std::logic_error(os.str());
            }
        }
    // Z weights (BeamModel::stateWeights()). Setting them needs a writable
    // State; they only invalidate Stage::Report.
    Vector& zw = const_cast<State&>(s).updZWeights(getMySubsystemIndex());
    for (int b = 0; b < numBeams(); ++b) {
        const Eigen::VectorXd w = beams_[b].model->stateWeights();
        for (int i = 0; i < int(w.size()); ++i)
            zw[zOffset_[b] + i] = w[i];
    }
    return 0;
}

int BeamSubsystem::Guts::calcDecorativeGeometryAndAppendImpl(
    const State& s, Stage stage, Array_<DecorativeGeometry>& geometry) const {
    if (stage != Stage::Position)
        return 0;
    const BeamDrawing& d = drawing_;
    for (int b = 0; b < numBeams(); ++b) {
        const BeamRecord& r = beams_[b];
        const BeamModel& m = *r.model;
        const double L = m.length();
        const double radius = drawnRadius(d, L);
        // A child beam's F moves with its parent's deformation: drawn in Ground.
        const int body = r.parent < 0 ? int(r.hub) : 0;
        const Transform X_BF = r.parent < 0 ? r.X_BF : X_GF(s, b);
        if (d.showUndeformedShape)
            geometry.push_back(DecorativeLine(X_BF * Vec3(0), X_BF * Vec3(L, 0, 0))
                                   .setBodyId(body)
                                   .setColor(Vec3(0.55))
                                   .setOpacity(0.6)
                                   .setLineThickness(1));
        if (!d.showDeformedShape)
            continue;
        const Eigen::VectorXd qb = m.toFE(q(s, b));
        // The drawn point of material point x (deflection magnified).
        auto drawn = [&](double x) {
            const Eigen::Vector3d u = d.magnification * m.displacement(qb, x);
            return X_BF * Vec3(x + u[0], u[1], u[2]);
        };
        const double kScale = drawnCurvatureScale(d, L);
        const int samples = std::max(16, 4 * m.numElements());
        // A varying section is drawn with the radius of a solid section of
        // its mass per length, r(x) = r sqrt(rho(x) / rho_max).
        std::vector<double> tube(samples + 1, radius);
        if (!m.profile().isUniform()) {
            double rhoMax = 0;
            for (int k = 0; k <= samples; ++k)
                rhoMax = std::max(rhoMax, m.sectionAt(L * k / samples).massPerLength);
            for (int k = 0; k <= samples; ++k)
                tube[k] = radius * std::sqrt(m.sectionAt(L * k / samples).massPerLength / rhoMax);
        }
        Vec3 prev = drawn(0);
        for (int k = 1; k <= samples; ++k) {
            const double x0 = L * (k - 1) / samples, x1 = L * k / samples;
            const Vec3 p = drawn(x1);
            Vec3 color = d.color;
            if (d.colorByCurvature) {
                const double xm = 0.5 * (x0 + x1);
                const double t = std::min(
                    1.0, std::hypot(m.curvature(qb, xm), m.outOfPlaneCurvature(qb, xm)) /
                             kScale);
                color = Vec3(0.1 + 0.85 * t, 0.3 * (1 - t), 0.9 * (1 - t));
            }
            const Vec3 axis = p - prev;
            if (axis.norm() > 0)
                geometry.push_back(DecorativeCylinder(0.5 * (tube[k - 1] + tube[k]),
                                                      0.5 * axis.norm())
                                       .setBodyId(body)
                                       .setTransform(Transform(
                                           Rotation(SimTK::UnitVec3(axis), SimTK::YAxis),
                                           0.5 * (prev + p)))
                                       .setColor(color));
            // Round joints between the straight pieces.
            geometry.push_back(
                DecorativeSphere(tube[k]).setBodyId(body).setTransform(p).setColor(color));
            prev = p;
        }
        if (m.options().tipMass > 0)
            geometry.push_back(DecorativeSphere(2.5 * radius)
                                   .setBodyId(body)
                                   .setTransform(drawn(m.tipMassPosition()))
                                   .setColor(Vec3(0.9, 0.2, 0.1)));
        for (const CarriedRecord& c : r.carried)
            geometry.push_back(DecorativeSphere(2.5 * radius)
                                   .setBodyId(body)
                                   .setTransform(drawn(c.station))
                                   .setColor(Vec3(0.95, 0.6, 0.1)));
        // The loads along the beam as applied at this State's Dynamics stage.
        auto arrow = [&](double x, const Eigen::Vector3d& force) {
            const Vec3 f = X_BF.R() * toSimTK(force);
            const Vec3 start = drawn(x);
            if (f.norm() > 0)
                geometry.push_back(SimTK::DecorativeArrow(start, start + d.loadScale * f)
                                       .setBodyId(body)
                                       .setColor(Vec3(0.85, 0.1, 0.6)));
        };
        if (d.loadScale > 0 && numLoads() > 0 && getStage(s) >= Stage::Dynamics)
            for (const StationLoad& l : dynamicsCache(s).beams[b].loadEvaluation.loads)
                arrow(l.station, l.force);
        // A constant distributed load applied by its operators: one arrow
        // per element it covers, at the middle, the force on that part.
        if (d.loadScale > 0)
            for (const UniformLoad& u : uniformLoads_[b]) {
                const Eigen::Vector3d f = uniformLoadInF(s, b, u).first;
                const std::vector<double>& nodes = m.nodes();
                for (int e = 0; e < m.numElements(); ++e) {
                    const double a = std::max(nodes[e], u.ops.from),
                                 c = std::min(nodes[e + 1], u.ops.to);
                    if (c > a)
                        arrow(0.5 * (a + c), (c - a) * f);
                }
            }
    }
    return 0;
}

} // namespace flexbeam
