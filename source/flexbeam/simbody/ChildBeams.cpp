// Beams clamped to other beams' sections (source/DESIGN.md §9): a child
// beam's root frame F is its parent's section frame S at a station, turned by
// R_SF; a Beam split into floating frames is a chain of such pieces. No body,
// mass or stiffness is added: the child's F moves exactly as the section
// (kinematics below), and its reaction enters the parent as a port wrench in
// the one coupled solve (Coupling.cpp).
#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"
#include "flexbeam/model/detail/Format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::Rotation;
using SimTK::State;
using SimTK::Vec3;

namespace {

std::string str(double v) { return detail::formatNumber(v); }

// Whether R turns about z only (R e_z = e_z).
bool turnsAboutZ(const Rotation& R) {
    const SimTK::Mat33& m = R.asMat33();
    return std::abs(m(2, 2) - 1) < 1e-12 && std::abs(m(0, 2)) < 1e-12 &&
           std::abs(m(1, 2)) < 1e-12;
}

} // namespace

int BeamSubsystem::Guts::addChildBeam(int parent, double station, const Rotation& R_SF,
                                      BeamRecord record) {
    if (parent < 0 || parent >= numBeams())
        throw std::invalid_argument("flexbeam::Beam: parent beam " + std::to_string(parent) +
                                    " does not exist in this BeamSubsystem");
    BeamRecord& p = beams_[parent];
    const double L = p.options.length;
    if (!std::isfinite(station) || station < 0 || station > L)
        throw std::invalid_argument(
            "flexbeam::Beam: the station on the parent beam must lie in [0, L] with L = " +
            str(L) + " m, got " + str(station) + " m");
    record.hub = p.hub;
    record.X_BF = p.X_BF;
    record.parent = parent;
    record.parentStation = station;
    record.R_SF = R_SF;
    record.childIndex = int(p.children.size());
    // Beams clamped to beams, and the beams they are clamped to, use the
    // exact field's inertia unless told otherwise (InertiaModel::Automatic);
    // the child's model is built here, with the inertia resolved.
    const bool parentAutomatic = p.options.inertia == InertiaModel::Automatic;
    if (record.options.inertia == InertiaModel::Automatic)
        record.options.inertia = InertiaModel::ExactField;
    if (!record.model)
        record.model = std::make_shared<const BeamModel>(record.section, record.options);
    if (parentAutomatic)
        p.options.inertia = InertiaModel::ExactField;
    record.planarChain = p.planarChain && p.model->isPlanar() && turnsAboutZ(R_SF);
    const int index = addBeam(std::move(record));
    beams_[parent].children.push_back(index);
    try {
        rebuildModel(parent);
    } catch (...) {
        beams_[parent].children.pop_back();
        if (parentAutomatic)
            beams_[parent].options.inertia = InertiaModel::Automatic;
        beams_.pop_back();
        throw;
    }
    return index;
}

int BeamSubsystem::Guts::addSplitBeam(BeamRecord record) {
    const BeamOptions& o = record.options;
    const int k = o.floatingFrames;
    // Element lengths of the whole beam, dealt out in order.
    std::vector<double> h = o.elementLengths;
    if (h.empty())
        h.assign(o.numElements, o.length / o.numElements);
    const int ne = int(h.size());
    const double Lt = std::isnan(o.tipMassPosition) ? o.length : o.tipMassPosition;
    std::vector<int> pieces;
    std::vector<double> starts;
    double start = 0;
    int first = 0;
    for (int i = 0; i < k; ++i) {
        const int count = ne / k + (i < ne % k ? 1 : 0);
        BeamOptions po = o;
        po.floatingFrames = 1;
        // A piece is a beam clamped to a beam: its articulated inertia must
        // stay positive at any deflection (BeamOptions.h, InertiaModel).
        if (po.inertia == InertiaModel::Automatic)
            po.inertia = InertiaModel::ExactField;
        if (i + 1 == k) { // the rest: the whole beam's length exactly
            po.length = o.length - start;
        } else {
            po.length = 0;
            for (int e = first; e < first + count; ++e)
                po.length += h[e];
        }
        po.numElements = count;
        if (!o.elementLengths.empty()) { // the piece's slice, summing to its length
            po.elementLengths.assign(h.begin() + first, h.begin() + first + count);
            double sum = 0;
            for (double e : po.elementLengths)
                sum += e;
            po.elementLengths.back() += po.length - sum;
        }
        // Defaults of the whole beam, not of a piece.
        if (std::isnan(po.deflectionScale))
            po.deflectionScale = 0.01 * o.length;
        const bool holdsTip = Lt > start && (Lt <= start + po.length || i + 1 == k);
        if (holdsTip) {
            if (!std::isnan(o.tipMassPosition))
                po.tipMassPosition = std::min(po.length, Lt - start);
        } else {
            po.tipMass = 0;
            po.tipMassPosition = std::numeric_limits<double>::quiet_NaN();
            po.tipRotaryInertia = 0;
            po.tipInertia = TipInertia();
        }
        BeamRecord piece = record;
        piece.options = po;
        piece.section = record.section.slice(start, start + po.length);
        if (i == 0) // the later pieces' models are built by addChildBeam
            piece.model = std::make_shared<const BeamModel>(piece.section, po);
        const int index = i == 0 ? addBeam(std::move(piece))
                                 : addChildBeam(pieces.back(), beams_[pieces.back()].options.length,
                                                Rotation(0.0, SimTK::ZAxis), std::move(piece));
        pieces.push_back(index);
        starts.push_back(start);
        start += po.length;
        first += count;
    }
    beams_[pieces[0]].pieces = pieces;
    for (std::size_t i = 1; i < pieces.size(); ++i)
        beams_[pieces[i]].laterPiece = true;
    beams_[pieces[0]].pieceStart = starts;
    return pieces[0];
}

std::pair<int, double> BeamSubsystem::Guts::locate(int b, double x) const {
    const BeamRecord& r = beams_[b];
    if (r.pieces.empty())
        return {b, x};
    const int k = int(r.pieces.size());
    for (int i = 0; i < k; ++i) {
        const double len = beams_[r.pieces[i]].options.length;
        if (i + 1 == k || x <= r.pieceStart[i] + len)
            return {r.pieces[i], std::clamp(x - r.pieceStart[i], 0.0, len)};
    }
    return {r.pieces.back(), x};
}

BeamSubsystem::Guts::RootKinematics
BeamSubsystem::Guts::childKinematics(int b, const RootKinematics& kp, const Eigen::VectorXd& qp,
                                     const Eigen::VectorXd& qdp) const {
    const BeamRecord& r = beams_[b];
    const SectionMotion sm = beams_[r.parent].model->sectionMotion(qp, qdp, portInParent(b));
    const Rotation R_FpS(toSimTKMat33(sm.rotation));
    RootKinematics k;
    k.R_GF = kp.R_GF * R_FpS * r.R_SF;
    k.p_BF_G = kp.p_BF_G + kp.R_GF * toSimTK(sm.position);
    k.w_G = kp.w_G + kp.R_GF * toSimTK(sm.angularVelocity);
    const Eigen::Vector3d v_F =
        kp.V.velocity + kp.V.omega.cross(sm.position) + sm.velocity; // in Fp
    const Eigen::Matrix3d R_FcFp = toEigen(~(R_FpS * r.R_SF));
    k.V.omega = toEigen(~k.R_GF * k.w_G);
    k.V.velocity = R_FcFp * v_F;
    return k;
}

} // namespace flexbeam
