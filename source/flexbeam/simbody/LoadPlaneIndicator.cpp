// The out-of-plane load indicator: a planar beam (BeamOptions::
// outOfPlaneBending off) is rigid out of its x-y plane, so a load normal to
// that plane (gravity along a rotor's axis, a robot arm in a horizontal
// plane) does not bend it at all. The beam warns once when the specific
// force normal to its plane exceeds BeamOptions::outOfPlaneLoadShare of the
// in-plane one, or when the loads applied along it (BeamLoad) act out of
// its plane by more than that share of their in-plane part.
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flexbeam {

using SimTK::State;

double BeamSubsystem::Guts::outOfPlaneLoadShare(const State& s, int b, double& normal) const {
    normal = 0;
    const BeamRecord& r = beams_[b];
    if (r.options.outOfPlaneBending)
        return 0;
    // The specific force on a material point at (x, 0, 0) of F moving
    // rigidly with F: -(a - g + alpha x r + omega x (omega x r)), in F.
    const Vector6d A = rootAcceleration(s, b); // (alpha; a - g) in F
    const FrameMotion V = frameMotion(s, b);
    const Eigen::Vector3d al = A.head<3>(), w = V.omega;
    double L = 0;
    for (int p : piecesOf(b))
        L += beams_[p].model->length();
    double inPlane = 0;
    for (const double x : {0.0, L}) {
        const double fx = A[3] - (w[1] * w[1] + w[2] * w[2]) * x;
        const double fy = A[4] + al[2] * x + w[0] * w[1] * x;
        const double fz = A[5] - al[1] * x + w[2] * w[0] * x;
        normal = std::max(normal, std::abs(fz));
        inPlane = std::max(inPlane, std::hypot(fx, fy));
    }
    if (!(normal > 0))
        return 0;
    return inPlane > 0 ? normal / inPlane : std::numeric_limits<double>::infinity();
}

double BeamSubsystem::Guts::appliedOutOfPlaneShare(const State& s, int b,
                                                  double& normal) const {
    normal = 0;
    if (beams_[b].options.outOfPlaneBending || numLoads() == 0)
        return 0;
    // The loads along the beam (BeamLoad) as applied, in each piece's F
    // (their z axes are the first piece's: the beam is planar): forces
    // normal to the plane and moments about in-plane axes (over the
    // beam's length) against the in-plane ones.
    double L = 0;
    for (int p : piecesOf(b))
        L += beams_[p].model->length();
    double inPlane = 0;
    const DynamicsCache& cache = dynamicsCache(s);
    for (int p : piecesOf(b)) {
        for (const StationLoad& l : cache.beams[p].loadEvaluation.loads) {
            normal += std::abs(l.force.z()) + std::hypot(l.moment.x(), l.moment.y()) / L;
            inPlane += std::hypot(l.force.x(), l.force.y()) + std::abs(l.moment.z()) / L;
        }
        // The constant distributed loads applied by their operators.
        for (const UniformLoad& u : uniformLoads(p)) {
            const auto [f, m] = uniformLoadInF(s, p, u);
            const double len = u.ops.to - u.ops.from;
            normal += len * (std::abs(f.z()) + std::hypot(m.x(), m.y()) / L);
            inPlane += len * (std::hypot(f.x(), f.y()) + std::abs(m.z()) / L);
        }
    }
    if (!(normal > 0))
        return 0;
    return inPlane > 0 ? normal / inPlane : std::numeric_limits<double>::infinity();
}

void BeamSubsystem::Guts::checkLoadPlane(const State& s, int b, bool accepted,
                                         bool statics) const {
    const BeamRecord& r = beams_[b];
    const double limit = r.options.outOfPlaneLoadShare;
    if (r.options.outOfPlaneBending || !std::isfinite(limit) || !r.planeWarning.settle(s.getTime()))
        return;
    double normal = 0;
    const double share = outOfPlaneLoadShare(s, b, normal);
    double appliedNormal = 0;
    const double applied = appliedOutOfPlaneShare(s, b, appliedNormal);
    // Round-off of an in-plane load is not a load (1e-12 of it).
    const bool inertial = share > limit && share > 1e-12;
    if (!inertial && !(applied > limit && applied > 1e-12))
        return;
    std::ostringstream os;
    if (!inertial) {
        os << "flexbeam: warning: beam " << b
           << " is planar (BeamOptions::outOfPlaneBending off) and rigid out of its x-y "
              "plane, but ";
        if (statics)
            os << "at the static solution ";
        else
            os << "at t = " << s.getTime() << " s ";
        os << "its loads (BeamLoad) act out of that plane: " << appliedNormal
           << " N of force normal to it and moment about its in-plane axes (per the beam's "
              "length), ";
        if (std::isinf(applied))
            os << "with none in it";
        else
            os << applied * 100 << " % of the in-plane ones";
        os << ", beyond BeamOptions::outOfPlaneLoadShare = " << limit * 100
           << " %. They reach the hub but do not bend the beam; turn on "
              "BeamOptions::outOfPlaneBending (and torsion) to model them (README, "
              "'Limits'). Given once per beam.\n";
        r.planeWarning.raise(s.getTime(), accepted, os.str());
        return;
    }
    os << "flexbeam: warning: beam " << b << " is planar (BeamOptions::outOfPlaneBending off) "
       << "and rigid out of its x-y plane, but ";
    if (statics)
        os << "at the static solution ";
    else
        os << "at t = " << s.getTime() << " s ";
    os << "it carries a load normal to that plane: a specific force (gravity and the inertia "
          "of its frame's motion) of "
       << normal << " m/s^2 normal to the plane, ";
    if (std::isinf(share))
        os << "with none in it";
    else
        os << share * 100 << " % of the in-plane one";
    os << ", beyond BeamOptions::outOfPlaneLoadShare = " << limit * 100
       << " %. The beam does not bend under it; turn on BeamOptions::outOfPlaneBending (and "
          "torsion) to model it (README, 'Limits'). Given once per beam.\n";
    r.planeWarning.raise(s.getTime(), accepted, os.str());
}

} // namespace flexbeam
