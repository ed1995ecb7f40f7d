// The range indicator of the second-order field (BeamOptions::rangeLimit):
// how far each beam's sections turn relative to its (each piece's) frame,
// the number of floating frames that would bring that back within the
// limit, and the warning given once per beam when it is passed.
#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace flexbeam {

using SimTK::State;

double BeamSubsystem::Guts::localRotation(const State& s, int b) const {
    // Read in place from the State's z (checked at every Acceleration
    // realization until the warning is given: no allocation).
    const SimTK::Vector& z = getZ(s);
    auto rotationOf = [&](int p) {
        const BeamModel& m = *beams_[p].model;
        const int n = m.numCoordinates();
        if (z.hasContiguousData())
            return m.maxLocalRotation(
                Eigen::Map<const Eigen::VectorXd>(&z[zOffset_[p]], n));
        return m.maxLocalRotation(q(s, p));
    };
    const std::vector<int>& pieces = beams_[b].pieces;
    if (pieces.empty())
        return rotationOf(b);
    double largest = 0;
    for (int p : pieces)
        largest = std::max(largest, rotationOf(p));
    return largest;
}

int BeamSubsystem::Guts::suggestFloatingFrames(const State& s, int b) const {
    const std::vector<int> pieces = piecesOf(b);
    const BeamOptions& o = beams_[b].options;
    const double limit = o.rangeLimit;
    // The slopes (psi, chi) at every node of the whole beam relative to the
    // first piece's frame: each piece's own, plus the rotation of its frame
    // (the previous pieces' tip slopes, added as small-angle vectors).
    std::vector<Eigen::Vector2d> theta{Eigen::Vector2d::Zero()};
    Eigen::Vector2d frame = Eigen::Vector2d::Zero();
    for (int p : pieces) {
        const Eigen::Matrix<double, 2, Eigen::Dynamic> a =
            beams_[p].model->nodalSlopes(q(s, p));
        for (int node = 1; node < a.cols(); ++node)
            theta.push_back(frame + a.col(node));
        frame += a.col(a.cols() - 1);
    }
    const int ne = int(theta.size()) - 1;
    // The fewest pieces (elements dealt out as BeamOptions::floatingFrames
    // does) in which no section turns by more than the limit relative to its
    // piece's root.
    for (int k = int(pieces.size()); k <= ne; ++k) {
        double worst = 0;
        int first = 0;
        for (int i = 0; i < k; ++i) {
            const int count = ne / k + (i < ne % k ? 1 : 0);
            for (int node = first + 1; node <= first + count; ++node)
                worst = std::max(worst, (theta[node] - theta[first]).norm());
            first += count;
        }
        if (worst <= limit)
            return k;
    }
    return ne + 1; // not even one piece per element
}

std::string BeamSubsystem::Guts::rangeWarning(const State& s, int b, double rotation) const {
    const BeamRecord& r = beams_[b];
    const int k = int(piecesOf(b).size());
    std::ostringstream os;
    os << "flexbeam: warning: beam " << b << " left the second-order field's accurate range at t = "
       << s.getTime() << " s: a section turns by " << rotation
       << " rad relative to its frame, beyond BeamOptions::rangeLimit = " << r.options.rangeLimit
       << " rad (the kinematic error grows like its square); ";
    const int suggested = suggestFloatingFrames(s, b);
    int elements = 0;
    for (int p : piecesOf(b))
        elements += beams_[p].model->numElements();
    if (suggested <= elements)
        os << "floatingFrames = " << suggested << " (now " << k
           << ") would bring this shape back within it";
    else
        os << "not even one floating frame per element would bring this shape back within "
              "it (refine the mesh, or the integration may be blowing up)";
    os << " (README, 'Limits'). Given once per beam.\n";
    return os.str();
}

// An integrator realizes trial states that it then rejects: a first step
// that is too long extrapolates the beam far beyond its range at the step's
// end (RKM's last stage), and the step is retried from the same start. So a
// state over the limit at Stage::Acceleration is a candidate: it is reported
// once a later realization has gone past its time (the integration accepted
// a step through it), replaced by a later evaluation at the same time (the
// step's final state after its last stage), and dropped when the
// integration returns to an earlier time (the step was rejected). A state
// realized to Stage::Report, or the static solution, is reported at once.
void BeamSubsystem::Guts::checkRange(const State& s, bool accepted) const {
    if (rangeCheckOff)
        return;
    const double t = s.getTime();
    for (int b = 0; b < numBeams(); ++b) {
        const BeamRecord& r = beams_[b];
        // Each beam as the user made it: a split beam once, on its first piece.
        if (r.laterPiece || r.rangeWarned || !std::isfinite(r.options.rangeLimit))
            continue;
        if (r.rangePending) {
            if (t > r.rangePendingTime) { // the integration went past it
                r.rangeWarned = true;
                r.rangePending = false;
                std::cerr << r.rangePendingWarning;
                continue;
            }
            r.rangePending = false; // rejected (earlier) or superseded (same time)
        }
        const double rotation = localRotation(s, b);
        if (!(rotation > r.options.rangeLimit))
            continue;
        if (accepted) {
            r.rangeWarned = true;
            std::cerr << rangeWarning(s, b, rotation);
        } else {
            r.rangePending = true;
            r.rangePendingTime = t;
            r.rangePendingWarning = rangeWarning(s, b, rotation);
        }
    }
}

int BeamSubsystem::Guts::realizeSubsystemReportImpl(const State& s) const {
    checkRange(s, true);
    return 0;
}

double Beam::getLocalRotation(const State& state) const {
    return guts_->localRotation(state, index_);
}

int Beam::getSuggestedFloatingFrames(const State& state) const {
    return guts_->suggestFloatingFrames(state, index_);
}

} // namespace flexbeam
