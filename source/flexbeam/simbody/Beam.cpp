#include "flexbeam/simbody/Beam.h"

#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <sstream>
#include <stdexcept>

// No 'using namespace SimTK' (its catch-all operator templates collide with
// Eigen's internals).
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec2;
using SimTK::Vec3;
using SimTK::Vector;

namespace flexbeam {

Beam::Beam(BeamSubsystem& beams, const MobilizedBody& hub, const Transform& X_BF,
           const SectionProfile& section, const BeamOptions& options)
    : guts_(&beams.updGuts()), index_(-1) {
    if (hub.isGround())
        throw std::invalid_argument(
            "flexbeam::Beam: the hub must be a moving body, got Ground; clamp the beam to a "
            "MobilizedBody (Weld it to Ground for a fixed base)");
    validateBeamInput(section, options);
    BeamSubsystem::Guts::BeamRecord record;
    record.hub = hub.getMobilizedBodyIndex();
    record.X_BF = X_BF;
    record.section = section;
    record.options = options;
    if (options.floatingFrames > 1) {
        index_ = guts_->addSplitBeam(std::move(record));
        return;
    }
    record.model = std::make_shared<const BeamModel>(section, options);
    index_ = guts_->addBeam(std::move(record));
}

Beam::Beam(BeamSubsystem& beams, const Beam& parent, double station,
           const SimTK::Rotation& R_SF, const SectionProfile& section,
           const BeamOptions& options)
    : guts_(&beams.updGuts()), index_(-1) {
    if (parent.guts_ != guts_)
        throw std::invalid_argument(
            "flexbeam::Beam: the parent beam belongs to another BeamSubsystem; a beam can "
            "be clamped only to a beam of its own subsystem");
    const double L = parent.getLength();
    if (!(station >= 0 && station <= L))
        throw std::invalid_argument(
            "flexbeam::Beam: the station on the parent beam must lie in [0, L] = [0, " +
            std::to_string(L) + "] m, got " + std::to_string(station) + " m");
    if (options.floatingFrames > 1)
        throw std::invalid_argument(
            "flexbeam::Beam: BeamOptions.floatingFrames (k) of a beam clamped to another "
            "beam must be 1, got " +
            std::to_string(options.floatingFrames) +
            " (split it by clamping pieces to each other's tips)");
    validateBeamInput(section, options);
    const auto [piece, local] = parent.locate(station);
    BeamSubsystem::Guts::BeamRecord record;
    record.section = section;
    record.options = options; // addChildBeam resolves the inertia and builds the model
    index_ = guts_->addChildBeam(piece, local, R_SF, std::move(record));
}

int Beam::carry(const MobilizedBody& body, double station, const Transform& X_SB,
                double stabilizationRate) {
    if (getNumPieces() == 1) // the subsystem's checks and messages
        return guts_->carry(index_, body, station, X_SB, stabilizationRate);
    if (!(station >= 0 && station <= getLength())) {
        std::ostringstream os;
        os.precision(10);
        os << "flexbeam::Beam::carry: station must lie in [0, L] with L = " << getLength()
           << " m (the whole beam), got " << station << " m";
        throw std::invalid_argument(os.str());
    }
    const auto [piece, local] = locate(station);
    const int k = guts_->carry(piece, body, local, X_SB, stabilizationRate);
    int before = 0;
    for (int p : pieces()) {
        if (p == piece)
            break;
        before += int(guts_->beam(p).carried.size());
    }
    return before + k;
}

namespace {
// The piece and local index of carried body k of a (split) beam; piece -1 if
// there is no such body.
std::pair<int, int> carriedPiece(const BeamSubsystem::Guts& g, const std::vector<int>& pieces,
                                 int k) {
    for (int p : pieces) {
        const int n = int(g.beam(p).carried.size());
        if (k >= 0 && k < n)
            return {p, k};
        k -= n;
    }
    return {-1, -1};
}
} // namespace

int Beam::getNumCarriedBodies() const {
    int n = 0;
    for (int p : pieces())
        n += int(guts_->beam(p).carried.size());
    return n;
}

MobilizedBodyIndex Beam::getCarriedBodyIndex(int k) const {
    const auto [p, j] = carriedPiece(*guts_, pieces(), k);
    if (p < 0)
        throw std::out_of_range("flexbeam::Beam::getCarriedBodyIndex: carried body " +
                                std::to_string(k) + " does not exist");
    return guts_->beam(p).carried[j].body;
}

double Beam::getCarriedBodyStation(int k) const {
    const auto [p, j] = carriedPiece(*guts_, pieces(), k);
    if (p < 0)
        throw std::out_of_range("flexbeam::Beam::getCarriedBodyStation: carried body " +
                                std::to_string(k) + " does not exist");
    return guts_->beam(p).carried[j].station + pieceStartOf(p);
}

Beam::AttachmentError Beam::calcAttachmentError(const State& s, int k) const {
    guts_->requireStage(s, SimTK::Stage::Velocity, "Beam::calcAttachmentError");
    const auto [p, j] = carriedPiece(*guts_, pieces(), k);
    if (p < 0)
        throw std::invalid_argument("flexbeam::Beam::calcAttachmentError: carried body " +
                                    std::to_string(k) + " does not exist (the beam carries " +
                                    std::to_string(getNumCarriedBodies()) + ")");
    const BeamSubsystem::Guts::Attachment a = guts_->attachment(s, p, j);
    AttachmentError e;
    e.rotation = toSimTK(Eigen::Vector3d(a.poseError.head<3>()));
    e.position = toSimTK(Eigen::Vector3d(a.poseError.tail<3>()));
    e.angularVelocity = toSimTK(Eigen::Vector3d(a.velocityError.head<3>()));
    e.velocity = toSimTK(Eigen::Vector3d(a.velocityError.tail<3>()));
    return e;
}

void Beam::checkArcLength(const char* caller, double x) const {
    if (!(x >= 0 && x <= getLength()))
        throw std::invalid_argument(std::string("flexbeam::Beam::") + caller +
                                    ": x must lie in [0, L] = [0, " +
                                    std::to_string(getLength()) + "] m, got " +
                                    std::to_string(x) + " m");
}

SimTK::Transform Beam::findSectionTransformInGround(const State& s, double x) const {
    checkArcLength("findSectionTransformInGround", x);
    guts_->requireStage(s, SimTK::Stage::Position, "Beam::findSectionTransformInGround");
    const auto [p, xl] = locate(x);
    const BeamModel& m = *guts_->beam(p).model;
    const Eigen::VectorXd q = m.toFE(guts_->q(s, p));
    const Eigen::Vector3d u = m.displacement(q, xl);
    const SimTK::Rotation R(toSimTKMat33(m.sectionRotation(q, xl)));
    return guts_->X_GF(s, p) * Transform(R, Vec3(xl + u[0], u[1], u[2]));
}

const BeamModel& Beam::getModel() const { return *guts_->beam(index_).model; }
MobilizedBodyIndex Beam::getHubBodyIndex() const { return guts_->beam(index_).hub; }
const Transform& Beam::getRootFrameInHub() const { return guts_->beam(index_).X_BF; }

int Beam::getNumPieces() const { return int(pieces().size()); }
Beam Beam::getPiece(int i) const {
    const std::vector<int> all = pieces();
    if (i < 0 || i >= int(all.size()))
        throw std::out_of_range("flexbeam::Beam::getPiece: piece " + std::to_string(i) +
                                " does not exist (the beam has " +
                                std::to_string(all.size()) + ")");
    return Beam(guts_, all[i], true);
}
double Beam::getPieceStart(int i) const {
    getPiece(i); // range check
    const BeamSubsystem::Guts::BeamRecord& r = guts_->beam(index_);
    return single_ || r.pieceStart.empty() ? 0.0 : r.pieceStart[i];
}
std::vector<int> Beam::pieces() const {
    return single_ ? std::vector<int>{index_} : guts_->piecesOf(index_);
}
std::pair<int, double> Beam::locate(double x) const {
    return single_ ? std::pair<int, double>{index_, x} : guts_->locate(index_, x);
}
double Beam::pieceStartOf(int piece) const {
    const BeamSubsystem::Guts::BeamRecord& r = guts_->beam(index_);
    if (single_)
        return 0;
    for (std::size_t i = 0; i < r.pieces.size(); ++i)
        if (r.pieces[i] == piece)
            return r.pieceStart[i];
    return 0;
}
double Beam::getLength() const {
    double L = 0;
    for (int p : pieces())
        L += guts_->beam(p).options.length;
    return L;
}
int Beam::getNumCoordinates() const {
    int n = 0;
    for (int p : pieces())
        n += guts_->beam(p).model->numCoordinates();
    return n;
}
int Beam::getParentIndex() const { return guts_->beam(index_).parent; }

namespace {
// Concatenates f(piece) over the pieces of beam b.
template <class F>
Eigen::VectorXd concatenated(const std::vector<int>& pieces, F f) {
    std::vector<Eigen::VectorXd> parts;
    int n = 0;
    for (int p : pieces) {
        parts.push_back(f(p));
        n += int(parts.back().size());
    }
    Eigen::VectorXd v(n);
    int at = 0;
    for (const Eigen::VectorXd& part : parts) {
        v.segment(at, part.size()) = part;
        at += int(part.size());
    }
    return v;
}
} // namespace

Vector Beam::getQ(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Model, "Beam::getQ");
    return toSimTK(concatenated(pieces(), [&](int p) { return guts_->q(s, p); }));
}
Vector Beam::getQDot(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Model, "Beam::getQDot");
    return toSimTK(concatenated(pieces(), [&](int p) { return guts_->qd(s, p); }));
}
Vector Beam::getQDotDot(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Acceleration, "Beam::getQDotDot");
    const SimTK::Vector& zdot = guts_->getZDot(s);
    return toSimTK(concatenated(pieces(), [&](int p) {
        const int n = guts_->beam(p).model->numCoordinates(), z0 = guts_->zOffset(p);
        Eigen::VectorXd a(n);
        for (int i = 0; i < n; ++i)
            a[i] = zdot[z0 + n + i];
        return a;
    }));
}
void Beam::setCoordinates(State& s, const Vector& v, bool rates) const {
    const Eigen::VectorXd all = toEigen(v);
    if (all.size() != getNumCoordinates()) {
        // The per-piece check words the message (sizes of an unsplit beam).
        if (getNumPieces() == 1)
            guts_->setQ(s, index_, all, rates);
        throw std::invalid_argument(std::string("flexbeam::Beam::") +
                                    (rates ? "setQDot" : "setQ") + ": expected " +
                                    std::to_string(getNumCoordinates()) +
                                    " values (Beam::getNumCoordinates(), all pieces), got " +
                                    std::to_string(all.size()));
    }
    int at = 0;
    for (int p : pieces()) {
        const int n = guts_->beam(p).model->numCoordinates();
        guts_->setQ(s, p, all.segment(at, n), rates);
        at += n;
    }
}
void Beam::setQ(State& s, const Vector& q) const { setCoordinates(s, q, false); }
void Beam::setQDot(State& s, const Vector& qd) const { setCoordinates(s, qd, true); }

Vector Beam::getFEDeformation(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Model, "Beam::getFEDeformation");
    return toSimTK(concatenated(pieces(), [&](int p) {
        return guts_->beam(p).model->toFE(guts_->q(s, p));
    }));
}

Transform Beam::findTipSectionInRootFrame(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Position, "Beam::findTipSectionInRootFrame");
    const Transform X_GS = findSectionTransformInGround(s, getLength());
    return ~guts_->X_GF(s, index_) * X_GS;
}

namespace {
// The stage an output needs: an unsplit beam's own coordinates (Stage::Model),
// or, split, the pieces' frames, which follow the earlier pieces' sections
// (@p split: Position for where they are, Velocity for how they move).
SimTK::Stage whenSplit(const Beam& b, SimTK::Stage split) {
    return b.getNumPieces() > 1 ? split : SimTK::Stage::Model;
}
} // namespace

namespace {
// The tip section's angles relative to F: R_FS = Rz(psi) Ry(-chi) Rx(phi).
Vec3 tipAngles(const Transform& X_FS) {
    const Vec3 a = X_FS.R().convertThreeAxesRotationToThreeAngles(
        SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis);
    return {a[0], -a[1], a[2]}; // psi, chi, phi
}
} // namespace

double Beam::getTipDeflection(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getTipDeflection");
    if (getNumPieces() > 1)
        return findTipSectionInRootFrame(s).p()[1];
    return getModel().lateralDisplacement(getModel().toFE(guts_->q(s, index_)), getModel().length())[0];
}
double Beam::getTipOutOfPlaneDeflection(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getTipOutOfPlaneDeflection");
    if (getNumPieces() > 1)
        return findTipSectionInRootFrame(s).p()[2];
    return getModel().lateralDisplacement(getModel().toFE(guts_->q(s, index_)), getModel().length())[1];
}
double Beam::getTipDeflectionRate(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Velocity),
                        "Beam::getTipDeflectionRate");
    if (getNumPieces() > 1)
        return calcSectionMotion(s, getLength()).velocity[1];
    return getModel().lateralDisplacement(getModel().toFE(guts_->qd(s, index_)), getModel().length())[0];
}
double Beam::getTipOutOfPlaneDeflectionRate(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Velocity),
                        "Beam::getTipOutOfPlaneDeflectionRate");
    if (getNumPieces() > 1)
        return calcSectionMotion(s, getLength()).velocity[2];
    return getModel().lateralDisplacement(getModel().toFE(guts_->qd(s, index_)), getModel().length())[1];
}
double Beam::getTipOutOfPlaneSlope(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getTipOutOfPlaneSlope");
    if (getNumPieces() > 1)
        return tipAngles(findTipSectionInRootFrame(s))[1];
    return getModel().outOfPlaneSlope(getModel().toFE(guts_->q(s, index_)), getModel().length());
}
double Beam::getTipTwist(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getTipTwist");
    if (getNumPieces() > 1)
        return tipAngles(findTipSectionInRootFrame(s))[2];
    return getModel().twist(getModel().toFE(guts_->q(s, index_)), getModel().length());
}
double Beam::getTipAxialDisplacement(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getTipAxialDisplacement");
    if (getNumPieces() > 1)
        return findTipSectionInRootFrame(s).p()[0] - getLength();
    return getModel().displacement(getModel().toFE(guts_->q(s, index_)), getModel().length())[0];
}
double Beam::getTipSlope(const State& s) const {
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getTipSlope");
    if (getNumPieces() > 1)
        return tipAngles(findTipSectionInRootFrame(s))[0];
    return getModel().slope(getModel().toFE(guts_->q(s, index_)), getModel().length());
}

Vec3 Beam::getDisplacement(const State& s, double x) const {
    checkArcLength("getDisplacement", x);
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Position), "Beam::getDisplacement");
    if (getNumPieces() > 1)
        return ~guts_->X_GF(s, index_) * findPointLocationInGround(s, x) - Vec3(x, 0, 0);
    return toSimTK(Eigen::Vector3d(getModel().displacement(getModel().toFE(guts_->q(s, index_)), x)));
}

SectionMotion Beam::calcSectionMotion(const State& s, double x) const {
    checkArcLength("calcSectionMotion", x);
    guts_->requireStage(s, whenSplit(*this, SimTK::Stage::Velocity), "Beam::calcSectionMotion");
    const auto [p, xl] = locate(x);
    const BeamModel& m = *guts_->beam(p).model;
    const SectionMotion local =
        m.sectionMotionAt(m.toFE(guts_->q(s, p)), m.toFE(guts_->qd(s, p)), xl);
    if (p == index_)
        return local;
    // The piece's section in Ground, then seen from the root frame F.
    const BeamSubsystem::Guts::RootKinematics kp = guts_->rootKinematics(s, p);
    const BeamSubsystem::Guts::RootKinematics kr = guts_->rootKinematics(s, index_);
    const Eigen::Matrix3d R_GP = toEigen(kp.R_GF), R_GR = toEigen(kr.R_GF);
    const Eigen::Vector3d r_RP = toEigen(Vec3(kp.p_BF_G - kr.p_BF_G)); // in Ground
    const Eigen::Vector3d r_G = r_RP + R_GP * local.position;          // F origin to section
    const Eigen::Vector3d v_G =
        R_GP * (kp.V.velocity + kp.V.omega.cross(local.position) + local.velocity);
    const Eigen::Vector3d vR_G = R_GR * kr.V.velocity, wR_G = toEigen(kr.w_G);
    SectionMotion out;
    out.position = R_GR.transpose() * r_G;
    out.velocity = R_GR.transpose() * (v_G - vR_G - wR_G.cross(r_G));
    out.rotation = R_GR.transpose() * R_GP * local.rotation;
    out.angularVelocity =
        R_GR.transpose() * (toEigen(kp.w_G) + R_GP * local.angularVelocity - wR_G);
    return out;
}

Vec3 Beam::findPointLocationInGround(const State& s, double x) const {
    checkArcLength("findPointLocationInGround", x);
    guts_->requireStage(s, SimTK::Stage::Position, "Beam::findPointLocationInGround");
    const auto [p, xl] = locate(x);
    const BeamModel& m = *guts_->beam(p).model;
    const Eigen::Vector3d u = m.displacement(m.toFE(guts_->q(s, p)), xl);
    return guts_->X_GF(s, p) * Vec3(xl + u[0], u[1], u[2]);
}

FrameMotion Beam::calcRootFrameMotion(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Velocity, "Beam::calcRootFrameMotion");
    return guts_->frameMotion(s, index_);
}

double Beam::calcKineticEnergy(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Velocity, "Beam::calcKineticEnergy");
    double e = 0;
    for (int p : pieces())
        e += guts_->beam(p).model->kineticEnergy(guts_->q(s, p), guts_->qd(s, p),
                                                  guts_->frameMotion(s, p));
    return e;
}
double Beam::calcStrainEnergy(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Model, "Beam::calcStrainEnergy");
    double e = 0;
    for (int p : pieces())
        e += guts_->beam(p).model->strainEnergy(guts_->q(s, p));
    return e;
}
double Beam::calcGravityPotentialEnergy(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Position, "Beam::calcGravityPotentialEnergy");
    double e = 0;
    for (int p : pieces())
        e += guts_->gravityPotential(s, p);
    return e;
}
double Beam::calcDissipatedPower(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Velocity, "Beam::calcDissipatedPower");
    double w = 0;
    for (int p : pieces())
        w += guts_->beam(p)
                 .model->dissipation(guts_->q(s, p), guts_->qd(s, p), guts_->frameMotion(s, p))
                 .total();
    return w;
}
SpatialVec Beam::calcMomentumAboutGroundOrigin(const State& s) const {
    guts_->requireStage(s, SimTK::Stage::Velocity, "Beam::calcMomentumAboutGroundOrigin");
    SpatialVec h(Vec3(0), Vec3(0));
    for (int p : pieces())
        h += guts_->momentumInGround(s, p);
    return h;
}

} // namespace flexbeam
