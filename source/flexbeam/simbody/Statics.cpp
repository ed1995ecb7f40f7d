// BeamSubsystem::solveStaticEquilibrium(): the beams' deformation at which
// their accelerations vanish at rest, by Newton's method on the beam
// coordinates with a finite-difference Jacobian of the exact coupled
// accelerations.
#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::Stage;
using SimTK::State;

namespace {

// The beams' coordinates x (all beams, in order) and their accelerations at
// rest: every u, every beam rate zero, carried bodies on their sections.
struct RestState {
    const BeamSubsystem& beams;
    const BeamSubsystem::Guts& guts;
    State& s;
    int size() const {
        int n = 0;
        for (int b = 0; b < guts.numBeams(); ++b)
            n += guts.beam(b).model->numCoordinates();
        return n;
    }
    Eigen::VectorXd coordinates() const {
        Eigen::VectorXd x(size());
        int at = 0;
        for (int b = 0; b < guts.numBeams(); ++b) {
            const Eigen::VectorXd qb = guts.q(s, b);
            x.segment(at, qb.size()) = qb;
            at += int(qb.size());
        }
        return x;
    }
    Eigen::VectorXd accelerations(const Eigen::VectorXd& x) {
        int at = 0;
        for (int b = 0; b < guts.numBeams(); ++b) {
            const int n = guts.beam(b).model->numCoordinates();
            guts.setQ(s, b, x.segment(at, n), false);
            guts.setQ(s, b, Eigen::VectorXd::Zero(n), true);
            at += n;
        }
        s.updU() = 0;
        beams.assembleCarriedBodies(s);
        guts.getMultibodySystem().realize(s, Stage::Acceleration);
        const SimTK::Vector& zdot = guts.getZDot(s);
        Eigen::VectorXd a(x.size());
        at = 0;
        for (int b = 0; b < guts.numBeams(); ++b) {
            const int n = guts.beam(b).model->numCoordinates();
            const int z0 = guts.zOffset(b);
            for (int i = 0; i < n; ++i)
                a[at + i] = zdot[z0 + n + i];
            at += n;
        }
        return a;
    }
};

} // namespace

BeamSubsystem::StaticSolution BeamSubsystem::solveStaticEquilibrium(State& state,
                                                                    double tolerance,
                                                                    int maxIterations) const {
    if (!(tolerance > 0) || !std::isfinite(tolerance))
        throw std::invalid_argument(
            "flexbeam::BeamSubsystem::solveStaticEquilibrium: tolerance must be positive "
            "and finite, got " +
            std::to_string(tolerance));
    if (maxIterations < 1)
        throw std::invalid_argument(
            "flexbeam::BeamSubsystem::solveStaticEquilibrium: maxIterations must be >= 1, "
            "got " +
            std::to_string(maxIterations));
    const Guts& guts = getGuts();
    guts.getMultibodySystem().realize(state, Stage::Instance);
    RestState rest{*this, guts, state};
    Eigen::VectorXd x = rest.coordinates();
    const int n = int(x.size());
    // Scale of a coordinate change: the beams' deflection scales.
    Eigen::VectorXd scale(n);
    {
        int at = 0;
        for (int b = 0; b < guts.numBeams(); ++b) {
            const BeamModel& m = *guts.beam(b).model;
            const Eigen::VectorXd w = m.stateWeights().head(m.numCoordinates());
            scale.segment(at, w.size()) = w.cwiseInverse();
            at += int(w.size());
        }
    }
    StaticSolution out;
    Eigen::VectorXd r = rest.accelerations(x);
    Eigen::MatrixXd J(n, n);
    for (int it = 0; it < maxIterations; ++it) {
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd xp = x;
            const double h = 1e-7 * scale[j];
            xp[j] += h;
            J.col(j) = (rest.accelerations(xp) - r) / h;
        }
        const Eigen::VectorXd dx = J.partialPivLu().solve(-r);
        if (!dx.allFinite())
            break;
        // Backtracking on the accelerations' norm.
        double t = 1;
        Eigen::VectorXd xn, rn;
        for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
            xn = x + t * dx;
            rn = rest.accelerations(xn);
            if (rn.allFinite() && rn.norm() < r.norm())
                break;
        }
        x = xn;
        r = rn;
        out.iterations = it + 1;
        out.largestStep = (t * dx).cwiseQuotient(scale).cwiseAbs().maxCoeff();
        if (out.largestStep < tolerance) {
            out.converged = true;
            break;
        }
    }
    r = rest.accelerations(x);
    out.residual = r.cwiseAbs().maxCoeff();
    if (!out.converged) {
        std::ostringstream os;
        os << "flexbeam::BeamSubsystem::solveStaticEquilibrium: no equilibrium found in "
           << maxIterations << " Newton iterations (last step " << out.largestStep
           << " deflection scales, largest acceleration " << out.residual
           << "); the load may exceed what the beams can carry";
        throw std::runtime_error(os.str());
    }
    return out;
}

} // namespace flexbeam
