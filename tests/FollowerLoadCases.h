#ifndef FLEXBEAM_TESTS_FOLLOWER_LOAD_CASES_H
#define FLEXBEAM_TESTS_FOLLOWER_LOAD_CASES_H
// The follower-load cases shared by test_beam_load_stability and
// validation/beam_loads_validation: a unit cantilever (L = 1 m, EI = 1 N m^2,
// rho = 1 kg/m) clamped to a welded base, bent into a circular arc by a
// follower end moment (split into floating frames), and Beck's column, the
// same cantilever under a follower tangential compressive tip force, whose
// modes about the straight column are analyzed (reference/BeckColumn.h).

#include "flexbeam/analysis/ModalAnalysis.h"
#include "flexbeam/flexbeam.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace flexbeam::test {

using SimTK::MobilizedBody;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

// A cantilever (L = 1 m, EI = 1 N m^2, rho = 1 kg/m) clamped to a body
// welded to Ground at the origin, along x.
struct UnitCantilever {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    MobilizedBody::Weld base;
    std::unique_ptr<Beam> beam;

    UnitCantilever(int elements, int pieces, DeformationModel model = DeformationModel::CCM) {
        base = MobilizedBody::Weld(
            matter.Ground(), Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))),
            Transform());
        BeamSection section;
        section.massPerLength = 1;
        section.bendingStiffness = 1;
        BeamOptions o;
        o.length = 1;
        o.numElements = elements;
        o.floatingFrames = pieces;
        o.model = model;
        // Far beyond the second-order range on purpose (the arc): no warning.
        o.rangeLimit = std::numeric_limits<double>::infinity();
        o.divergenceLimit = 10;
        beam = std::make_unique<Beam>(beams, base, Transform(), section, o);
    }
};

// The exact arc of a cantilever under an end moment M = theta EI / L: the
// centroid at arc length s is (R sin(s/R), R (1 - cos(s/R))), R = L/theta.
inline Vec3 arcPoint(double theta, double s) {
    const double R = 1.0 / theta;
    return Vec3(R * std::sin(s / R), R * (1 - std::cos(s / R)), 0);
}

// Newton's method on the beam's accelerations at rest, from an
// equilibrium of solveStaticEquilibrium(), to round-off: the solver stops
// once the accelerations are below 1e-9 of its load scale (the undeformed
// beam's accelerations under the load), which the stiff rotations of short
// pieces make large: an end moment on one-element pieces of L/32 left the
// tip up to 8e-5 L from the equilibrium (theta = 3 pi/2), more than the
// field's error. The arc's error is the beam's, not
// the solver's, only once this is gone. Returns the last step (m or rad).
inline double polishEquilibrium(const SimTK::MultibodySystem& system, const Beam& beam, State& s) {
    const int pieces = beam.getNumPieces();
    auto get = [&](auto&& f) {
        std::vector<double> v;
        for (int i = 0; i < pieces; ++i) {
            const SimTK::Vector x = f(beam.getPiece(i));
            v.insert(v.end(), &x[0], &x[0] + x.size());
        }
        return Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).eval();
    };
    auto setQ = [&](const Eigen::VectorXd& q) {
        int at = 0;
        for (int i = 0; i < pieces; ++i) {
            const Beam p = beam.getPiece(i);
            SimTK::Vector x(p.getNumCoordinates());
            for (int j = 0; j < x.size(); ++j)
                x[j] = q[at++];
            p.setQ(s, x);
        }
    };
    auto accelerations = [&](const Eigen::VectorXd& q) {
        setQ(q);
        system.realize(s, Stage::Acceleration);
        return get([&](const Beam& p) { return p.getQDotDot(s); });
    };
    Eigen::VectorXd q = get([&](const Beam& p) { return p.getQ(s); });
    const int n = int(q.size());
    double step = 0, previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < 8; ++it) {
        const Eigen::VectorXd a = accelerations(q);
        Eigen::MatrixXd J(n, n);
        for (int j = 0; j < n; ++j) {
            const double h = 1e-7;
            Eigen::VectorXd qp = q, qm = q;
            qp[j] += h;
            qm[j] -= h;
            J.col(j) = (accelerations(qp) - accelerations(qm)) / (2 * h);
        }
        const Eigen::VectorXd dq = J.partialPivLu().solve(-a);
        q += dq;
        step = dq.cwiseAbs().maxCoeff();
        // Round-off reached, or no longer converging (the differenced
        // Jacobian's error then rules the step).
        if (step < 1e-13 || step > 0.1 * previous)
            break;
        previous = step;
    }
    accelerations(q);
    return step;
}

struct ArcSolution {
    double tipError = 0;   ///< |p(L) - p_exact(L)| / L
    double shapeError = 0; ///< largest |p(s) - p_exact(s)| / L over 16 stations
    double tipAngleError = 0; ///< |angle of the tip section - theta|, rad
    BeamSubsystem::StaticSolution solution;
    int ramps = 0;
    double polishStep = 0; ///< polishEquilibrium()'s last step
    double polishMoved = 0; ///< how far it moved the tip, m
    std::vector<Vec3> shape; ///< the centroid in Ground at 65 equal stations from 0 to L
};

// The follower end moment M = theta EI/L about the tip section's z,
// applied in @p ramps equal amplitude steps (each solve continues from the
// previous equilibrium).
inline ArcSolution solveArc(double theta, int elements, int pieces, int ramps,
                     LoadFrame frame = LoadFrame::Section) {
    UnitCantilever c(elements, pieces);
    const BeamLoad load =
        BeamLoad::point(c.beams, *c.beam, 1.0, Vec3(0), Vec3(0, 0, theta), frame);
    State s = c.system.realizeTopology();
    ArcSolution r;
    r.ramps = ramps;
    for (int i = 1; i <= ramps; ++i) {
        load.setAmplitude(s, double(i) / ramps);
        r.solution = c.beams.solveStaticEquilibrium(s);
    }
    c.system.realize(s, Stage::Position);
    const Vec3 solved = c.beam->findPointLocationInGround(s, 1.0);
    r.polishStep = polishEquilibrium(c.system, *c.beam, s);
    r.polishMoved = (c.beam->findPointLocationInGround(s, 1.0) - solved).norm();
    for (int j = 1; j <= 16; ++j) {
        const double x = j / 16.0;
        const double e = (c.beam->findPointLocationInGround(s, x) - arcPoint(theta, x)).norm();
        r.shapeError = std::max(r.shapeError, e);
        if (j == 16)
            r.tipError = e;
    }
    for (int j = 0; j <= 64; ++j)
        r.shape.push_back(c.beam->findPointLocationInGround(s, j / 64.0));
    // The tip section's x axis turned by theta about z (mod 2 pi).
    const SimTK::Rotation R = c.beam->findSectionTransformInGround(s, 1.0).R();
    const double angle = std::atan2(R[1][0], R[0][0]);
    r.tipAngleError = std::abs(std::remainder(angle - theta, 2 * M_PI));
    return r;
}

// Beck's column: the unit cantilever (one piece) under the tip force P
// (P L^2 / EI) along -x of @p frame (LoadFrame::Section: tangential, a
// follower; LoadFrame::Ground: dead).
struct BeckColumn {
    UnitCantilever c;
    BeamLoad load;
    BeckColumn(double P, int elements, LoadFrame frame)
        : c(elements, 1),
          load(BeamLoad::point(c.beams, *c.beam, 1.0, Vec3(-P, 0, 0), Vec3(0), frame)) {}
};

// The modes of the straight column under the tip force P (P L^2 / EI).
inline ModalAnalysis beckModes(double P, int elements, LoadFrame frame = LoadFrame::Section) {
    BeckColumn b(P, elements, frame);
    State s = b.c.system.realizeTopology();
    b.c.system.realize(s, Stage::Acceleration);
    return analyzeModes(b.c.system, s);
}

// The load where the straight column loses stability, by bisection on
// ModalAnalysis::isStable() in [lo, hi] (lo must be stable, hi not: NaN
// otherwise).
inline double stabilityBoundary(double lo, double hi, int elements, LoadFrame frame) {
    if (!beckModes(lo, elements, frame).isStable() || beckModes(hi, elements, frame).isStable())
        return std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 40 && hi - lo > 1e-10 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (beckModes(mid, elements, frame).isStable() ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace flexbeam::test
#endif
