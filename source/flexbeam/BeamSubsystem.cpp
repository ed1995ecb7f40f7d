#include "flexbeam/BeamSubsystem.h"

#include "flexbeam/SimbodyEigen.h"
#include "flexbeam/detail/BeamSubsystemGuts.h"

#include <Eigen/LU>
#include <limits>
#include <sstream>
#include <stdexcept>

// No 'using namespace SimTK': its catch-all comparison operator templates
// collide with Eigen's internal enum comparisons.
using SimTK::Array_;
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
Eigen::Matrix3d crossMatrix(const Vec3& c) {
    Eigen::Matrix3d m;
    m << 0, -c[2], c[1], c[2], 0, -c[0], -c[1], c[0], 0;
    return m;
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

const std::string& BeamSubsystem::getDivergenceMessage() const { return getGuts().divergence(); }

const BeamSubsystem::Guts& BeamSubsystem::getGuts() const {
    return dynamic_cast<const Guts&>(getSubsystemGuts());
}
BeamSubsystem::Guts& BeamSubsystem::updGuts() { return dynamic_cast<Guts&>(updSubsystemGuts()); }

void BeamSubsystem::setGravity(const Vec3& g) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(g[i])) {
            std::ostringstream os;
            os << "flexbeam::BeamSubsystem::setGravity: gravity must be finite, got " << g;
            throw std::invalid_argument(os.str());
        }
    updGuts().setGravity(g);
}
const Vec3& BeamSubsystem::getGravity() const { return getGuts().gravity(); }
void BeamSubsystem::setShowDeformedShape(bool show) { updGuts().setShowDeformedShape(show); }
int BeamSubsystem::getNumBeams() const { return getGuts().numBeams(); }
int BeamSubsystem::getNumForwardDynamicsCalls(const State& state) const {
    return getGuts().forwardDynamicsCalls(state);
}

Real BeamSubsystem::calcKineticEnergy(const State& s) const {
    const Guts& g = getGuts();
    Real ke = 0;
    for (int b = 0; b < g.numBeams(); ++b)
        ke += g.beam(b).model->kineticEnergy(g.q(s, b), g.qd(s, b), g.frameMotion(s, b));
    return ke;
}

Real BeamSubsystem::calcPotentialEnergy(const State& s) const {
    return getGuts().calcPotentialEnergy(s);
}

Real BeamSubsystem::calcDissipatedPower(const State& s) const {
    const Guts& g = getGuts();
    Real p = 0;
    for (int b = 0; b < g.numBeams(); ++b)
        p += g.beam(b).model->dissipation(g.q(s, b), g.qd(s, b), g.frameMotion(s, b)).total();
    return p;
}

SpatialVec BeamSubsystem::calcMomentumAboutGroundOrigin(const State& s) const {
    const Guts& g = getGuts();
    SpatialVec m(Vec3(0), Vec3(0));
    for (int b = 0; b < g.numBeams(); ++b) m += g.momentumInGround(s, b);
    return m;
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
    for (int i = 0; i < n; ++i) r[i] = z[zOffset_[b] + i];
    return r;
}

Eigen::VectorXd BeamSubsystem::Guts::qd(const State& s, int b) const {
    const Vector& z = getZ(s);
    const int n = beams_[b].model->numCoordinates();
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) r[i] = z[zOffset_[b] + n + i];
    return r;
}

void BeamSubsystem::Guts::setQ(State& s, int b, const Eigen::VectorXd& v, bool rates) const {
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
    for (int i = 0; i < n; ++i) z[zOffset_[b] + (rates ? n : 0) + i] = v[i];
}

Transform BeamSubsystem::Guts::X_GF(const State& s, int b) const {
    return matter().getMobilizedBody(beams_[b].hub).getBodyTransform(s) * beams_[b].X_BF;
}

BeamSubsystem::Guts::RootKinematics BeamSubsystem::Guts::rootKinematics(const State& s,
                                                                       int b) const {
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
    if (gravity_ == Vec3(0)) return 0;
    const BeamModel& m = *beams_[b].model;
    const Transform X = X_GF(s, b);
    const Vec3 c_G = X.R() * toSimTK(m.firstMassMoment(q(s, b)));
    return -dot(gravity_, m.totalMass() * X.p() + c_G);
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
        if (!mat.getConstraint(c).isDisabled(s)) return true;
    return false;
}

double BeamSubsystem::Guts::divergenceMargin(const State& s) const {
    double margin = std::numeric_limits<double>::infinity();
    for (int b = 0; b < numBeams(); ++b)
        margin = std::min(margin, beams_[b].model->divergenceMargin(
                                      beams_[b].model->toFE(q(s, b))));
    return margin;
}

std::string BeamSubsystem::Guts::describeDivergence(const State& s) const {
    for (int b = 0; b < numBeams(); ++b) {
        // At the event the deflection sits on the limit: a hair of slack.
        const BeamModel& m = *beams_[b].model;
        const std::string why = m.checkDivergence(m.toFE(q(s, b)), m.toFE(qd(s, b)), 1e-6);
        if (!why.empty()) {
            std::ostringstream os;
            os << "flexbeam::Beam " << b << " diverged at t = " << s.getTime() << " s: " << why;
            return os.str();
        }
    }
    return {};
}

Real BeamSubsystem::Guts::calcPotentialEnergy(const State& s) const {
    Real pe = 0;
    for (int b = 0; b < numBeams(); ++b)
        pe += beams_[b].model->strainEnergy(q(s, b)) + gravityPotential(s, b);
    return pe;
}

int BeamSubsystem::Guts::realizeSubsystemTopologyImpl(State& s) const {
    const System& sys = getSystem();
    for (SubsystemIndex i(getMySubsystemIndex() + 1); i < sys.getNumSubsystems(); ++i) {
        const Subsystem& other = sys.getSubsystem(i);
        if (dynamic_cast<const ForceSubsystem::Guts*>(&other.getSubsystemGuts())) {
            std::ostringstream os;
            os << "flexbeam::BeamSubsystem must be the last force subsystem of the system, but "
                  "force subsystem '"
               << other.getName() << "' (subsystem " << int(i)
               << ") was added after it (subsystem " << int(getMySubsystemIndex())
               << "). Construct the BeamSubsystem after every GeneralForceSubsystem.";
            throw std::logic_error(os.str());
        }
    }
    zOffset_.clear();
    hubs_.clear();
    hubSlot_.clear();
    int nz = 0;
    for (const BeamRecord& r : beams_) {
        if (int(r.hub) >= matter().getNumBodies())
            throw std::logic_error("flexbeam::BeamSubsystem: a beam's hub body index " +
                                   std::to_string(int(r.hub)) +
                                   " is not a body of this system's matter subsystem");
        zOffset_.push_back(nz);
        nz += 2 * r.model->numCoordinates();
        int slot = -1;
        for (std::size_t h = 0; h < hubs_.size(); ++h)
            if (hubs_[h] == r.hub) slot = int(h);
        if (slot < 0) {
            slot = int(hubs_.size());
            hubs_.push_back(r.hub);
        }
        hubSlot_.push_back(slot);
    }
    if (nz > 0) allocateZ(s, Vector(nz, 0.0));
    dynamicsCache_ = allocateCacheEntry(s, Stage::Dynamics, new Value<DynamicsCache>());
    return 0;
}

int BeamSubsystem::Guts::realizeSubsystemInstanceImpl(const State& s) const {
    if (beams_.empty()) return 0;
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
    // Z weights (BeamModel::stateWeights()). Setting them needs a writable
    // State; they only invalidate Stage::Report.
    Vector& zw = const_cast<State&>(s).updZWeights(getMySubsystemIndex());
    for (int b = 0; b < numBeams(); ++b) {
        const Eigen::VectorXd w = beams_[b].model->stateWeights();
        for (int i = 0; i < int(w.size()); ++i) zw[zOffset_[b] + i] = w[i];
    }
    return 0;
}

int BeamSubsystem::Guts::realizeSubsystemDynamicsImpl(const State& s) const {
    if (beams_.empty()) return 0;
    const MultibodySystem& mbs = getMultibodySystem();
    const SimbodyMatterSubsystem& mat = matter();
    DynamicsCache& cache =
        Value<DynamicsCache>::updDowncast(updCacheEntry(s, dynamicsCache_)).upd();
    cache.beams.resize(beams_.size());
    const int H = int(hubs_.size());
    const Eigen::Vector3d g_G = toEigen(gravity_);

    // 1. Each beam: W_B = F0_b + Lambda_b A_B on its hub body (Ground frame,
    //    moment about the body origin).
    Eigen::VectorXd F0 = Eigen::VectorXd::Zero(6 * H);
    Eigen::MatrixXd Lam = Eigen::MatrixXd::Zero(6 * H, 6 * H);
    for (int b = 0; b < numBeams(); ++b) {
        const BeamRecord& r = beams_[b];
        const RootKinematics k = rootKinematics(s, b);
        const Vec3& w = k.w_G;
        const Vec3& p_G = k.p_BF_G;
        BeamCache& bc = cache.beams[b];
        const Eigen::VectorXd qb = q(s, b), qdb = qd(s, b);
        if (!qb.allFinite() || !qdb.allFinite()) {
            recordDivergence(describeDivergence(s));
            throw std::runtime_error(divergence_);
        }
        bc.dynamics = r.model->evaluate(qb, qdb, k.V);
        const Eigen::Matrix3d R_FG = toEigen(k.R_GF).transpose();
        bc.Phi.setZero();
        bc.Phi.block<3, 3>(0, 0) = R_FG;
        bc.Phi.block<3, 3>(3, 0) = -R_FG * crossMatrix(p_G);
        bc.Phi.block<3, 3>(3, 3) = R_FG;
        bc.kappa.head<3>().setZero();
        bc.kappa.tail<3>() = R_FG * (toEigen(w % (w % p_G)) - g_G);
        const int h = hubSlot_[b];
        F0.segment<6>(6 * h) +=
            bc.Phi.transpose() * (bc.dynamics.W0 + bc.dynamics.Lambda * bc.kappa);
        Lam.block<6, 6>(6 * h, 6 * h) += bc.Phi.transpose() * bc.dynamics.Lambda * bc.Phi;
    }

    // 2. The rigid system's affine answer A = A0 + PhiSys F, constraints and
    //    prescribed motion included. A0: one forward-dynamics call with all
    //    the other forces.
    const Vector& mobilityForces = mbs.getMobilityForces(s, Stage::Dynamics);
    const Vector_<SpatialVec>& bodyForces = mbs.getRigidBodyForces(s, Stage::Dynamics);
    Vector udot;
    Vector_<SpatialVec> A_GB;
    mat.calcAcceleration(s, mobilityForces, bodyForces, udot, A_GB);
    Eigen::VectorXd A0(6 * H);
    for (int h = 0; h < H; ++h) A0.segment<6>(6 * h) = toEigen(A_GB[hubs_[h]]);
    Eigen::MatrixXd PhiSys(6 * H, 6 * H);
    if (!hasEnabledConstraints(s)) {
        // No constraints: the response to hub forces is Phi = J M^-1 J^T with
        // J the hubs' frame Jacobian; Simbody's M^-1 is restricted to the free
        // mobilities, so prescribed motion and locks are honoured. Cost:
        // O(nu^2) with an explicit M^-1 when nu <= 6H, else 6H O(n) products.
        const SimTK::Array_<MobilizedBodyIndex> bodies(hubs_.begin(), hubs_.end());
        const SimTK::Array_<Vec3> origins(H, Vec3(0));
        SimTK::Matrix J;
        mat.calcFrameJacobian(s, bodies, origins, J); // 6H x nu, rows (angular; linear)
        const int nu = J.ncol();
        Eigen::MatrixXd Je(6 * H, nu);
        for (int i = 0; i < 6 * H; ++i)
            for (int j = 0; j < nu; ++j) Je(i, j) = J(i, j);
        Eigen::MatrixXd MinvJt(nu, 6 * H);
        if (nu <= 6 * H) {
            SimTK::Matrix Minv;
            mat.calcMInv(s, Minv);
            Eigen::MatrixXd Me(nu, nu);
            for (int i = 0; i < nu; ++i)
                for (int j = 0; j < nu; ++j) Me(i, j) = Minv(i, j);
            MinvJt = Me * Je.transpose();
        } else {
            Vector f(nu), x;
            for (int c = 0; c < 6 * H; ++c) {
                for (int j = 0; j < nu; ++j) f[j] = Je(c, j);
                mat.multiplyByMInv(s, f, x);
                for (int j = 0; j < nu; ++j) MinvJt(j, c) = x[j];
            }
        }
        PhiSys = Je * MinvJt;
    } else {
        // Constraints: probe the full constrained forward dynamics with unit
        // spatial forces, 6 per hub body (calcAcceleration is affine in them).
        Vector_<SpatialVec> probe = bodyForces;
        for (int h = 0; h < H; ++h) {
            for (int i = 0; i < 6; ++i) {
                Real& entry = probe[hubs_[h]][i / 3][i % 3];
                const Real saved = entry;
                entry += 1.0;
                mat.calcAcceleration(s, mobilityForces, probe, udot, A_GB);
                entry = saved;
                for (int k = 0; k < H; ++k)
                    PhiSys.block<6, 1>(6 * k, 6 * h + i) =
                        toEigen(A_GB[hubs_[k]]) - A0.segment<6>(6 * k);
            }
        }
    }

    // 3. Solve (1 - Lambda PhiSys) F = F0 + Lambda A0 for all hubs at once.
    const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(6 * H, 6 * H) - Lam * PhiSys;
    const Eigen::VectorXd F = S.partialPivLu().solve(F0 + Lam * A0);
    for (int h = 0; h < H; ++h)
        if (!F.segment<6>(6 * h).allFinite()) {
            std::ostringstream os;
            os << "flexbeam::BeamSubsystem: non-finite beam force on hub body "
               << int(hubs_[h]) << " at t = " << s.getTime()
               << " s; the integration has blown up (deformation too large for the model?)";
            throw std::runtime_error(os.str());
        }
    Vector_<SpatialVec>& out = mbs.updRigidBodyForces(s, Stage::Dynamics);
    for (int h = 0; h < H; ++h) out[hubs_[h]] += toSpatialVec(F.segment<6>(6 * h));
    return 0;
}

int BeamSubsystem::Guts::realizeSubsystemAccelerationImpl(const State& s) const {
    if (beams_.empty()) return 0;
    const DynamicsCache& cache =
        Value<DynamicsCache>::downcast(getCacheEntry(s, dynamicsCache_)).get();
    Vector& zdot = updZDot(s);
    for (int b = 0; b < numBeams(); ++b) {
        const BeamCache& bc = cache.beams[b];
        const Vector6d A_B =
            toEigen(matter().getMobilizedBody(beams_[b].hub).getBodyAcceleration(s));
        const Eigen::VectorXd qdd = bc.dynamics.accelerations(bc.Phi * A_B + bc.kappa);
        const Eigen::VectorXd v = qd(s, b);
        const int n = int(v.size());
        for (int i = 0; i < n; ++i) {
            zdot[zOffset_[b] + i] = v[i];
            zdot[zOffset_[b] + n + i] = qdd[i];
        }
    }
    return 0;
}

int BeamSubsystem::Guts::calcDecorativeGeometryAndAppendImpl(
    const State& s, Stage stage, Array_<DecorativeGeometry>& geometry) const {
    if (!show_ || stage != Stage::Position) return 0;
    for (int b = 0; b < numBeams(); ++b) {
        const BeamRecord& r = beams_[b];
        const BeamModel& m = *r.model;
        const Eigen::VectorXd qb = m.toFE(q(s, b));
        const int samples = 4 * m.numElements();
        Vec3 prev = r.X_BF * Vec3(0);
        for (int k = 1; k <= samples; ++k) {
            const double x = m.length() * k / samples;
            const Eigen::Vector2d u = m.displacement(qb, x);
            const Vec3 p = r.X_BF * Vec3(x + u[0], u[1], 0);
            geometry.push_back(DecorativeLine(prev, p)
                                   .setBodyId(int(r.hub))
                                   .setColor(Vec3(0.1, 0.3, 0.9))
                                   .setLineThickness(3));
            prev = p;
        }
        if (m.options().tipMass > 0) {
            const double xt = m.tipMassPosition();
            const Eigen::Vector2d u = m.displacement(qb, xt);
            geometry.push_back(DecorativeSphere(0.02 * m.length())
                                   .setBodyId(int(r.hub))
                                   .setTransform(r.X_BF * Vec3(xt + u[0], u[1], 0))
                                   .setColor(Vec3(0.9, 0.2, 0.1)));
        }
    }
    return 0;
}

} // namespace flexbeam
