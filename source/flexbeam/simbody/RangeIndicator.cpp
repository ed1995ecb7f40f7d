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

namespace {
// The slopes (psi, chi) at every node of a beam relative to its first
// piece's frame: each piece's own, plus the rotation of its frame (the
// previous pieces' tip slopes, added as small-angle vectors); node 0 first.
template <class Slopes>
std::vector<Eigen::Vector2d> nodalRotations(const std::vector<int>& pieces, Slopes slopesOf) {
    std::vector<Eigen::Vector2d> theta{Eigen::Vector2d::Zero()};
    Eigen::Vector2d frame = Eigen::Vector2d::Zero();
    for (int p : pieces) {
        const Eigen::Matrix<double, 2, Eigen::Dynamic> a = slopesOf(p);
        for (int node = 1; node < a.cols(); ++node)
            theta.push_back(frame + a.col(node));
        frame += a.col(a.cols() - 1);
    }
    return theta;
}

// The largest rotation of a node relative to its piece's root when the
// ne = theta.size() - 1 elements are dealt out into k pieces as
// BeamOptions::floatingFrames does.
double worstLocalRotation(const std::vector<Eigen::Vector2d>& theta, int k) {
    const int ne = int(theta.size()) - 1;
    double worst = 0;
    int first = 0;
    for (int i = 0; i < k; ++i) {
        const int count = ne / k + (i < ne % k ? 1 : 0);
        for (int node = first + 1; node <= first + count; ++node)
            worst = std::max(worst, (theta[node] - theta[first]).norm());
        first += count;
    }
    return worst;
}
} // namespace

std::vector<Eigen::Vector2d> BeamSubsystem::Guts::rotationsAlong(const State& s, int b) const {
    return nodalRotations(piecesOf(b), [&](int p) { return beams_[p].model->nodalSlopes(q(s, p)); });
}

int BeamSubsystem::Guts::suggestFloatingFrames(const State& s, int b) const {
    const std::vector<Eigen::Vector2d> theta = rotationsAlong(s, b);
    const int ne = int(theta.size()) - 1;
    const double limit = beams_[b].options.rangeLimit;
    // The fewest pieces in which no section turns by more than the limit
    // relative to its piece's root.
    for (int k = int(piecesOf(b).size()); k < ne; ++k)
        if (worstLocalRotation(theta, k) <= limit)
            return k;
    // One piece per element is the most this mesh allows; if even that does
    // not bring this shape within the limit (farOutsideRange()), the
    // shape is so far outside the second-order field's range that its slopes
    // say little about the true shape's (an unsplit beam under a large load
    // bends into an "elastica" that is not one): the first try to solve or
    // run again with.
    return ne;
}

bool BeamSubsystem::Guts::farOutsideRange(const State& s, int b) const {
    const std::vector<Eigen::Vector2d> theta = rotationsAlong(s, b);
    const int ne = int(theta.size()) - 1;
    return worstLocalRotation(theta, ne) > beams_[b].options.rangeLimit;
}

std::string BeamSubsystem::Guts::rangeWarning(const State& s, int b, double rotation,
                                              bool statics) const {
    const BeamRecord& r = beams_[b];
    const int k = int(piecesOf(b).size());
    std::ostringstream os;
    os << "flexbeam: warning: ";
    if (statics)
        os << "the static solution of beam " << b
           << " is outside the second-order field's accurate range: ";
    else
        os << "beam " << b << " left the second-order field's accurate range at t = "
           << s.getTime() << " s: ";
    os << "a section turns by " << rotation
       << " rad relative to its frame, beyond BeamOptions::rangeLimit = " << r.options.rangeLimit
       << " rad (the kinematic error grows like its square); ";
    const int suggested = suggestFloatingFrames(s, b);
    if (!farOutsideRange(s, b))
        os << "floatingFrames = " << suggested << " (now " << k
           << ") would bring this shape back within it";
    else if (suggested <= k)
        os << "even one element per piece turns by more than the limit: refine the mesh "
              "(more elements, BeamOptions::numElements) and split it as finely "
              "(floatingFrames = numElements), then check again";
    else if (statics)
        os << "this shape is too far outside the range to say how many floating frames the "
              "true one needs: split it into floatingFrames = "
           << suggested << " (now " << k
           << ", one element per piece), solve again and check again (refine the mesh "
              "if that is still out of range)";
    else
        os << "this shape is too far outside the range to say how many floating frames the "
              "true one needs: try floatingFrames = "
           << suggested << " (now " << k
           << ", one element per piece) and check again; a shape this far out at the "
              "start of a run is normal for a large release, later it can mean the "
              "integration is blowing up";
    if (statics)
        os << " (StaticSolution::inRange is false; README, 'Limits'). Given once per beam.\n";
    else
        os << " (README, 'Limits'). Given once per beam.\n";
    return os.str();
}

// Judged on accepted states only (detail/OnceWarning.h says how).
void BeamSubsystem::Guts::checkRange(const State& s, bool accepted, bool statics) const {
    if (rangeCheckOff)
        return;
    const double t = s.getTime();
    for (int b = 0; b < numBeams(); ++b) {
        const BeamRecord& r = beams_[b];
        // Each beam as the user made it: a split beam once, on its first piece.
        if (r.laterPiece)
            continue;
        checkLoadPlane(s, b, accepted, statics);
        if (!std::isfinite(r.options.rangeLimit) || !r.rangeWarning.settle(t))
            continue;
        const double rotation = localRotation(s, b);
        if (rotation > r.options.rangeLimit)
            r.rangeWarning.raise(t, accepted, rangeWarning(s, b, rotation, statics));
    }
}

int BeamSubsystem::Guts::realizeSubsystemReportImpl(const State& s) const {
    checkRange(s, true);
    return 0;
}

double Beam::getLocalRotation(const State& state) const {
    guts_->requireStage(state, SimTK::Stage::Model, "Beam::getLocalRotation");
    return guts_->localRotation(state, index_);
}

int Beam::getSuggestedFloatingFrames(const State& state) const {
    guts_->requireStage(state, SimTK::Stage::Model, "Beam::getSuggestedFloatingFrames");
    return guts_->suggestFloatingFrames(state, index_);
}

} // namespace flexbeam
