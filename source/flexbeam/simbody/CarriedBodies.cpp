// Simbody bodies carried by a beam (Beam::carry()): validation, the beam
// model with the carried inertia, the attachment's kinematics and errors, and
// the assembly of carried bodies onto their sections.
#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"
#include "flexbeam/model/detail/Format.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Rotation;
using SimTK::SimbodyMatterSubsystem;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// Spatial momentum of a rigid body about its origin, in Ground.
SpatialVec bodyMomentum(const MobilizedBody& mb, const State& s) {
    const SimTK::SpatialInertia& I = mb.getBodySpatialInertiaInGround(s);
    const SpatialVec& V = mb.getBodyVelocity(s);
    const double m = I.getMass();
    const Vec3 c = I.getMassCenter();
    return {m * (I.getUnitInertia() * V[0]) + m * (c % V[1]), m * (V[1] + V[0] % c)};
}

[[noreturn]] void rejectCarry(const std::string& what) {
    throw std::invalid_argument("flexbeam::Beam::carry: " + what);
}

bool isAncestorOrSelf(const MobilizedBody& candidate, const MobilizedBody& of) {
    for (const MobilizedBody* m = &of;; m = &m->getParentMobilizedBody()) {
        if (m->getMobilizedBodyIndex() == candidate.getMobilizedBodyIndex())
            return true;
        if (m->isGround())
            return false;
    }
}

// B's mass properties moved into the section frame S (B = S X_SB).
AttachedBody attachedBodyOf(const SimTK::MassProperties& mp, double station,
                            const Transform& X_SB) {
    AttachedBody a;
    a.station = station;
    a.mass = mp.getMass();
    a.massCenter = toEigen(X_SB * mp.getMassCenter());
    const SimTK::Mat33 Ic = mp.calcCentralInertia().toMat33();
    const Eigen::Matrix3d R = toEigen(X_SB.R());
    Eigen::Matrix3d I;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            I(i, k) = Ic(i, k);
    a.inertia = R * I * R.transpose();
    a.inertia = 0.5 * (a.inertia + a.inertia.transpose());
    return a;
}

std::string str(double v) { return detail::formatNumber(v); }

} // namespace

int BeamSubsystem::Guts::carry(int b, const MobilizedBody& body, double station,
                               const Transform& X_SB, double stabilizationRate) {
    BeamRecord& r = beams_.at(b);
    const double L = r.options.length;
    if (!std::isfinite(station) || station < 0 || station > L)
        rejectCarry("station must lie in [0, L] with L = " + str(L) + " m, got " +
                    str(station) + " m");
    if (body.isGround())
        rejectCarry("the body to carry must be a moving body, got Ground");
    const SimbodyMatterSubsystem& mat = body.getMatterSubsystem();
    if (&mat != &matter())
        rejectCarry("the body belongs to another system's matter subsystem");
    const MobilizedBodyIndex index = body.getMobilizedBodyIndex();
    const MobilizedBody& hub = mat.getMobilizedBody(r.hub);
    if (isAncestorOrSelf(body, hub))
        rejectCarry("MobilizedBodyIndex " + std::to_string(int(index)) +
                    (index == r.hub
                         ? " is the beam's own hub"
                         : " is an ancestor of the beam's hub (MobilizedBodyIndex " +
                               std::to_string(int(r.hub)) + ")") +
                    ": the beam cannot carry what it is clamped to");
    for (int other = 0; other < numBeams(); ++other)
        for (const CarriedRecord& c : beams_[other].carried)
            if (c.body == index)
                rejectCarry("MobilizedBodyIndex " + std::to_string(int(index)) +
                            " is already carried by beam " + std::to_string(other) +
                            "; a body rides on one section only");
    if (!std::isnan(stabilizationRate) &&
        (!std::isfinite(stabilizationRate) || !(stabilizationRate > 0)))
        rejectCarry(
            "stabilizationRate must be positive and finite (or NaN for the default), "
            "got " +
            str(stabilizationRate) + " rad/s");

    // The mobilizer must be able to follow the section: six free mobilities,
    // or a Planar mobilizer on the hub whose plane is the beam's.
    CarriedRecord c;
    c.body = index;
    c.station = station;
    c.X_SB = X_SB;
    if (MobilizedBody::Free::isInstanceOf(body)) {
        c.planar = false;
    } else if (MobilizedBody::Planar::isInstanceOf(body)) {
        if (!r.planarChain)
            rejectCarry("a Planar mobilizer cannot follow a section of a beam clamped to "
                        "another beam that bends out of its plane, or whose frame turns "
                        "out of the hub's beam plane; carry the body on "
                        "MobilizedBody::Free");
        if (!(r.options.outOfPlaneBending == false && r.options.torsion == false))
            rejectCarry("a Planar mobilizer cannot follow a section of a beam that bends "
                        "out of its plane or twists (BeamOptions::outOfPlaneBending or "
                        "torsion is on); carry the body on MobilizedBody::Free");
        const std::string rule = "a Planar mobilizer can carry a body only if its parent "
                                 "is the beam's hub and its "
                                 "plane is the beam's (z axes of its frames along z_F, "
                                 "no offset along z_F); use "
                                 "MobilizedBody::Free otherwise";
        if (body.getParentMobilizedBody().getMobilizedBodyIndex() != r.hub)
            rejectCarry("the Planar mobilizer's parent is MobilizedBodyIndex " +
                        std::to_string(
                            int(body.getParentMobilizedBody().getMobilizedBodyIndex())) +
                        ", not the hub; " + rule);
        // X_FmM must stay planar: X_FmM = X_FmF X_FS(q) X_SB X_BM.
        const Transform X_FmF = ~body.getDefaultInboardFrame() * r.X_BF;
        const Transform C = X_SB * body.getDefaultOutboardFrame();
        const double tol = 1e-9;
        const double zz1 = X_FmF.R().asMat33()(2, 2), zz2 = C.R().asMat33()(2, 2);
        const double zOffset = X_FmF.p()[2] + zz1 * C.p()[2];
        if (std::abs(std::abs(zz1) - 1) > tol || std::abs(std::abs(zz2) - 1) > tol)
            rejectCarry("the Planar mobilizer's z axis is not along the beam's z_F; " +
                        rule);
        if (std::abs(zOffset) > tol * std::max(1.0, L))
            rejectCarry("the Planar mobilizer's plane is " + str(zOffset) +
                        " m off the beam's plane along z_F; " + rule);
        c.planar = true;
    } else {
        rejectCarry(
            "MobilizedBodyIndex " + std::to_string(int(index)) +
            " has a mobilizer that cannot follow a beam section; carry bodies on "
            "MobilizedBody::Free (any parent) or MobilizedBody::Planar (on the hub, "
            "in the beam's plane, for a planar beam)");
    }
    c.massProperties = body.getBody().getDefaultRigidBodyMassProperties();
    if (!(c.massProperties.getMass() > 0))
        rejectCarry(
            "the carried body must have positive mass in Simbody (its own Simbody "
            "inertia is replaced by the beam's second-order one, but the matter mass "
            "matrix must stay nonsingular), got " +
            str(c.massProperties.getMass()) + " kg");
    // Default drift-control rate: the bare beam's first clamped frequency,
    // the slowest time scale an integrator of the beam resolves anyway.
    c.stabilizationRate = std::isnan(stabilizationRate)
                              ? r.section.clampedFrequencyEstimate(L)
                              : stabilizationRate;

    r.carried.push_back(c);
    try {
        rebuildModel(b);
    } catch (...) {
        r.carried.pop_back();
        throw;
    }
    return int(r.carried.size()) - 1;
}

namespace {

// Rigid mass properties about a frame's origin, in its axes: mass, first
// moment, inertia about the origin.
struct RigidLump {
    double m = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    // Adds @p o given in a frame at p turned by R.
    void add(const RigidLump& o, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
        const Eigen::Vector3d cR = R * o.c;
        m += o.m;
        c += o.m * p + cR;
        I += R * o.I * R.transpose() +
             o.m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose()) +
             2 * p.dot(cR) * Eigen::Matrix3d::Identity() - p * cR.transpose() -
             cR * p.transpose();
    }
};

// The rigid inertia of a model at rest (its second-order energy at q = 0).
RigidLump restInertia(const BeamModel& model) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.numCoordinates());
    RigidLump l;
    l.m = model.totalMass();
    l.c = model.firstMassMoment(zero);
    auto T = [&](const Eigen::Vector3d& w) {
        FrameMotion V;
        V.omega = w;
        return model.kineticEnergy(zero, zero, V);
    };
    const Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
        l.I(i, i) = 2 * T(E.col(i));
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            l.I(i, j) = l.I(j, i) = T(E.col(i) + E.col(j)) - 0.5 * (l.I(i, i) + l.I(j, j));
    return l;
}

} // namespace

void BeamSubsystem::Guts::rebuildModel(int b) {
    BeamRecord& r = beams_.at(b);
    std::vector<AttachedBody> bodies, basisBodies;
    for (const CarriedRecord& k : r.carried)
        bodies.push_back(attachedBodyOf(k.massProperties, k.station, k.X_SB));
    // A modal beam's basis sees, at each child's port, everything beyond it
    // as a rigid body (at rest): the piece's modes loaded by what it carries.
    std::function<RigidLump(int)> beyond = [&](int c) {
        RigidLump l = restInertia(*beams_[c].model);
        for (int g : beams_[c].children)
            l.add(beyond(g), toEigen(beams_[g].R_SF),
                  Eigen::Vector3d(beams_[g].parentStation, 0, 0));
        return l;
    };
    for (int child : r.children) {
        AttachedBody port;
        port.station = beams_[child].parentStation;
        port.massless = true;
        bodies.push_back(port);
        if (!r.options.modal.enabled)
            continue;
        RigidLump inS; // in the section frame S at the port
        inS.add(beyond(child), toEigen(beams_[child].R_SF), Eigen::Vector3d::Zero());
        AttachedBody lump;
        lump.station = port.station;
        lump.mass = inS.m;
        lump.massCenter = inS.c / inS.m;
        const Eigen::Vector3d& x = lump.massCenter;
        lump.inertia = inS.I - inS.m * (x.squaredNorm() * Eigen::Matrix3d::Identity() -
                                        x * x.transpose());
        lump.inertia = 0.5 * (lump.inertia + lump.inertia.transpose());
        basisBodies.push_back(lump);
    }
    auto model = std::make_shared<const BeamModel>(r.section, r.options, std::move(bodies),
                                                   std::move(basisBodies));
    r.superseded.push_back(r.model);
    r.model = std::move(model);
    invalidateSubsystemTopologyCache();
    // What this beam carries is part of its parent's basis.
    if (r.parent >= 0 && beams_[r.parent].options.modal.enabled)
        rebuildModel(r.parent);
}

BeamSubsystem::Guts::Attachment BeamSubsystem::Guts::attachment(const State& s, int b,
                                                                int j) const {
    return attachment(s, b, j, rootKinematics(s, b), q(s, b), qd(s, b));
}

BeamSubsystem::Guts::Attachment
BeamSubsystem::Guts::attachment(const State& s, int b, int j, const RootKinematics& k,
                                const Eigen::VectorXd& qb, const Eigen::VectorXd& qdb) const {
    const BeamRecord& r = beams_[b];
    const CarriedRecord& c = r.carried[j];
    const MobilizedBody& mb = matter().getMobilizedBody(c.body);
    const SectionMotion sm = r.model->sectionMotion(qb, qdb, j);
    const Transform X_FS(Rotation(toSimTKMat33(sm.rotation)), toSimTK(sm.position));
    const Transform X_GS = Transform(k.R_GF, mb.getMatterSubsystem()
                                                 .getMobilizedBody(r.hub)
                                                 .getBodyOriginLocation(s) +
                                             k.p_BF_G) *
                           X_FS; // target section frame
    const Transform& X_GB = mb.getBodyTransform(s);
    const SpatialVec& V_GB = mb.getBodyVelocity(s);
    const Transform X_GSb = X_GB * ~c.X_SB; // the body's copy of S
    const Vec3 r_G = X_GSb.p() - X_GB.p();  // body origin -> its S point
    const Rotation R_FG = ~k.R_GF;
    const Eigen::Matrix3d RFG = toEigen(R_FG);

    Attachment a;
    a.Psi.setZero();
    a.Psi.block<3, 3>(0, 0) = RFG;
    a.Psi.block<3, 3>(3, 0) = -RFG * crossMatrix(toEigen(r_G));
    a.Psi.block<3, 3>(3, 3) = RFG;
    const Vec3& wB = V_GB[0];
    a.kappa.head<3>().setZero();
    a.kappa.tail<3>() = toEigen(R_FG * (wB % (wB % r_G)));

    const SimTK::Vec4 aa = (X_GSb.R() * ~X_GS.R()).convertRotationToAngleAxis();
    a.poseError.head<3>() = toEigen(R_FG * (aa[0] * Vec3(aa[1], aa[2], aa[3])));
    a.poseError.tail<3>() = toEigen(R_FG * (X_GSb.p() - X_GS.p()));
    // Absolute velocity of the section, in F's axes at S, and the body's.
    const Eigen::Vector3d& w = k.V.omega;
    Vector6d V_S;
    V_S.head<3>() = w + sm.angularVelocity;
    V_S.tail<3>() = k.V.velocity + w.cross(sm.position) + sm.velocity;
    Vector6d V_B;
    V_B.head<3>() = toEigen(R_FG * wB);
    V_B.tail<3>() = toEigen(R_FG * (V_GB[1] + wB % r_G));
    a.velocityError = V_B - V_S;

    a.X_GB_target = X_GS * c.X_SB;
    const Vec3 wS_G = k.R_GF * toSimTK(Eigen::Vector3d(V_S.head<3>()));
    const Vec3 vS_G = k.R_GF * toSimTK(Eigen::Vector3d(V_S.tail<3>()));
    a.V_GB_target = SpatialVec(wS_G, vS_G + wS_G % (a.X_GB_target.p() - X_GS.p()));
    return a;
}

void BeamSubsystem::Guts::assembleCarriedBodies(State& s) const {
    // Parents before children: a carried body's section may ride on another
    // carried body's descendants.
    std::vector<std::pair<int, int>> order;
    for (int b = 0; b < numBeams(); ++b)
        for (std::size_t j = 0; j < beams_[b].carried.size(); ++j)
            order.emplace_back(b, int(j));
    std::sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
        return beams_[x.first].carried[x.second].body <
               beams_[y.first].carried[y.second].body;
    });
    const SimTK::MultibodySystem& sys = getMultibodySystem();
    for (const auto& [b, j] : order) {
        sys.realize(s, Stage::Velocity);
        const MobilizedBody& mb = matter().getMobilizedBody(beams_[b].carried[j].body);
        const Transform X_GB = attachment(s, b, j).X_GB_target;
        const Transform X_GFm =
            mb.getParentMobilizedBody().getBodyTransform(s) * mb.getInboardFrame(s);
        mb.setQToFitTransform(s, ~X_GFm * X_GB * mb.getOutboardFrame(s));
    }
    for (const auto& [b, j] : order) {
        sys.realize(s, Stage::Velocity);
        const MobilizedBody& mb = matter().getMobilizedBody(beams_[b].carried[j].body);
        const MobilizedBody& parent = mb.getParentMobilizedBody();
        const Attachment a = attachment(s, b, j);
        // V_FM: the target velocity of the mobilizer's outboard frame M in
        // its inboard frame Fm, expressed in Fm.
        const Transform X_GFm = parent.getBodyTransform(s) * mb.getInboardFrame(s);
        const SpatialVec& V_GP = parent.getBodyVelocity(s);
        const Vec3 vFm = V_GP[1] + V_GP[0] % (X_GFm.p() - parent.getBodyTransform(s).p());
        const Transform X_GM = a.X_GB_target * mb.getOutboardFrame(s);
        const Vec3 wM = a.V_GB_target[0];
        const Vec3 vM = a.V_GB_target[1] + wM % (X_GM.p() - a.X_GB_target.p());
        const Rotation R_FmG = ~X_GFm.R();
        mb.setUToFitVelocity(
            s, SpatialVec(R_FmG * (wM - V_GP[0]),
                          R_FmG * (vM - vFm - V_GP[0] % (X_GM.p() - X_GFm.p()))));
    }
    sys.realize(s, Stage::Velocity);
}

double BeamSubsystem::Guts::carriedKineticEnergy(const State& s) const {
    double ke = 0;
    for (const BeamRecord& r : beams_)
        for (const CarriedRecord& c : r.carried) {
            const MobilizedBody& mb = matter().getMobilizedBody(c.body);
            const SpatialVec P = bodyMomentum(mb, s);
            const SpatialVec& V = mb.getBodyVelocity(s);
            ke += 0.5 * (dot(V[0], P[0]) + dot(V[1], P[1]));
        }
    return ke;
}

SpatialVec BeamSubsystem::Guts::carriedMomentum(const State& s) const {
    SpatialVec m(Vec3(0), Vec3(0));
    for (const BeamRecord& r : beams_)
        for (const CarriedRecord& c : r.carried) {
            const MobilizedBody& mb = matter().getMobilizedBody(c.body);
            const SpatialVec P = bodyMomentum(mb, s);
            m += SpatialVec(P[0] + mb.getBodyOriginLocation(s) % P[1], P[1]);
        }
    return m;
}

double BeamSubsystem::Guts::carriedGravityPotential(const State& s) const {
    const Vec3 gravity = gravityIn(s);
    if (gravity == Vec3(0))
        return 0;
    double pe = 0;
    for (const BeamRecord& r : beams_)
        for (const CarriedRecord& c : r.carried) {
            const MobilizedBody& mb = matter().getMobilizedBody(c.body);
            pe += mb.getBodyMass(s) * dot(gravity, mb.findMassCenterLocationInGround(s));
        }
    return pe;
}

} // namespace flexbeam
