// BeamSubsystem::solveStaticEquilibrium() and solveSteadyState(): the beams'
// deformation at which their accelerations vanish at rest (or with the rigid
// bodies moving at their velocities in the State), by load continuation (pseudo-arclength
// path following of H(x, lambda) = a(x) - (1 - lambda) a(x0), passing limit
// points) and Newton's method at the full load, with finite-difference
// Jacobians of the exact coupled accelerations.
#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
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
    /** Steady state (solveSteadyState()): the rigid mobilities keep these
    velocities (and their Motions' prescribed ones) instead of zero. */
    bool steady = false;
    SimTK::Vector u0;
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
        try {
            if (steady) {
                s.updU() = u0;
                guts.getMultibodySystem().prescribe(s);
            } else {
                s.updU() = 0;
            }
            beams.assembleCarriedBodies(s);
            guts.getMultibodySystem().realize(s, Stage::Acceleration);
        } catch (const std::exception&) {
            // A trial state the model cannot evaluate (a predictor far past
            // the model's range): not finite, so the step is shortened.
            return Eigen::VectorXd::Constant(x.size(), std::numeric_limits<double>::quiet_NaN());
        }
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


// The path in scaled unknowns: xi = (x - x0) / scale (deflection scales),
// G(xi, lambda) = (a(x) - (1 - lambda) a0) / loadScale.
struct LoadPath {
    RestState& rest;
    Eigen::VectorXd x0, scale, a0;
    double loadScale = 1;
    int evaluations = 0;
    Eigen::VectorXd x(const Eigen::VectorXd& xi) const { return x0 + scale.cwiseProduct(xi); }
    Eigen::VectorXd G(const Eigen::VectorXd& xi, double lambda) {
        ++evaluations;
        return (rest.accelerations(x(xi)) - (1 - lambda) * a0) / loadScale;
    }
    // dG/dxi by forward differences of 1e-7 deflection scales, given G at xi.
    Eigen::MatrixXd jacobian(const Eigen::VectorXd& xi, double lambda,
                             const Eigen::VectorXd& g) {
        const int n = int(xi.size());
        Eigen::MatrixXd J(n, n);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd xp = xi;
            const double h = 1e-7 * std::max(1.0, std::abs(xi[j]));
            xp[j] += h;
            J.col(j) = (G(xp, lambda) - g) / h;
        }
        return J;
    }
};

// Newton's method at a fixed load fraction (backtracking on |G|): converged
// when the largest step is below tolerance or |G| below residualTolerance.
struct NewtonResult {
    bool converged = false;
    int iterations = 0;
    double largestStep = std::numeric_limits<double>::infinity();
};
NewtonResult newtonAt(LoadPath& path, Eigen::VectorXd& xi, double lambda, double tolerance,
                      double residualTolerance, int maxIterations) {
    NewtonResult out;
    Eigen::VectorXd g = path.G(xi, lambda);
    for (int it = 0; it < maxIterations; ++it) {
        if (g.allFinite() && g.cwiseAbs().maxCoeff() <= residualTolerance) {
            out.converged = true;
            return out;
        }
        const Eigen::MatrixXd J = path.jacobian(xi, lambda, g);
        const Eigen::VectorXd dx = J.partialPivLu().solve(-g);
        if (!dx.allFinite())
            return out;
        double t = 1;
        Eigen::VectorXd xn, gn;
        for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
            xn = xi + t * dx;
            gn = path.G(xn, lambda);
            if (gn.allFinite() && gn.norm() < g.norm())
                break;
        }
        if (!gn.allFinite())
            return out;
        xi = xn;
        g = gn;
        out.iterations = it + 1;
        out.largestStep = (t * dx).cwiseAbs().maxCoeff();
        if (out.largestStep < tolerance || g.cwiseAbs().maxCoeff() <= residualTolerance) {
            out.converged = true;
            return out;
        }
    }
    return out;
}

std::string fraction(double lambda) {
    std::ostringstream os;
    os.precision(4);
    os << lambda;
    return os.str();
}

// solveStaticEquilibrium() (steady false: every velocity zero) and
// solveSteadyState() (steady true: the rigid velocities kept).
BeamSubsystem::StaticSolution solveRest(const BeamSubsystem& self, State& state,
                                        double tolerance, int maxIterations, bool steady,
                                        const char* where) {
    using Guts = BeamSubsystem::Guts;
    using StaticSolution = BeamSubsystem::StaticSolution;
    if (!(tolerance > 0) || !std::isfinite(tolerance))
        throw std::invalid_argument(std::string(where) +
                                    "tolerance must be positive and finite, got " +
                                    std::to_string(tolerance));
    if (maxIterations < 1)
        throw std::invalid_argument(std::string(where) + "maxIterations must be >= 1, got " +
                                    std::to_string(maxIterations));
    const Guts& guts = self.getGuts();
    guts.getMultibodySystem().realize(state, Stage::Instance);
    // No range warnings for the trial states; the solution is checked last.
    struct RangeCheckOff {
        const Guts& g;
        explicit RangeCheckOff(const Guts& guts) : g(guts) { g.rangeCheckOff = true; }
        ~RangeCheckOff() { g.rangeCheckOff = false; }
    } rangeCheckOff(guts);
    RestState rest{self, guts, state};
    if (steady) {
        guts.getMultibodySystem().prescribe(state);
        rest.steady = true;
        rest.u0 = state.getU();
        bool finite = true;
        for (int i = 0; i < rest.u0.size(); ++i)
            finite = finite && std::isfinite(rest.u0[i]);
        if (!finite)
            throw std::invalid_argument(std::string(where) +
                                        "the velocities in the State are not finite");
    }
    LoadPath path{rest, rest.coordinates(), {}, {}};
    const int n = int(path.x0.size());
    if (!path.x0.allFinite())
        throw std::invalid_argument(std::string(where) +
                                    "the beams' coordinates in the State are not finite");
    // Scale of a coordinate change: the beams' deflection scales.
    path.scale.resize(n);
    {
        int at = 0;
        for (int b = 0; b < guts.numBeams(); ++b) {
            const BeamModel& m = *guts.beam(b).model;
            const Eigen::VectorXd w = m.stateWeights().head(m.numCoordinates());
            path.scale.segment(at, w.size()) = w.cwiseInverse();
            at += int(w.size());
        }
    }
    // The load scale: the accelerations the loads give the undeformed beams
    // (and those at the start, if larger), so that a start close to the
    // equilibrium is recognized as such.
    path.a0 = rest.accelerations(path.x0);
    const double atStart = path.a0.cwiseAbs().maxCoeff();
    const double undeformed =
        path.x0.cwiseAbs().maxCoeff() > 0
            ? rest.accelerations(Eigen::VectorXd::Zero(n)).cwiseAbs().maxCoeff()
            : atStart;
    StaticSolution out;
    out.loadScale = std::max(atStart, undeformed);
    if (!std::isfinite(out.loadScale))
        throw std::runtime_error(std::string(where) +
                                 "the beams' accelerations at the start are not finite");
    path.loadScale = out.loadScale > 0 ? out.loadScale : 1.0;
    const double residualTolerance = 1e-9;   // of the load scale, at the full load
    const double pathTolerance = 1e-6;       // of the load scale, along the path
    Eigen::VectorXd xi = Eigen::VectorXd::Zero(n);
    double lambda = 0;
    bool reached = atStart <= residualTolerance * path.loadScale;
    if (!reached && atStart <= pathTolerance * path.loadScale) {
        // Close to the equilibrium already: Newton's method at the full load.
        Eigen::VectorXd xiEnd = xi;
        const NewtonResult nr =
            newtonAt(path, xiEnd, 1.0, tolerance, residualTolerance, maxIterations);
        out.iterations += nr.iterations;
        if (nr.converged) {
            xi = xiEnd;
            out.largestStep = std::isfinite(nr.largestStep) ? nr.largestStep : 0;
            reached = true;
        }
    }
    if (reached)
        lambda = 1;

    // Pseudo-arclength continuation in (xi, lambda) with the metric
    // theta^2 |dxi|^2 + dlambda^2; theta from the first tangent so that its
    // two parts weigh alike.
    Eigen::VectorXd g = path.G(xi, lambda);
    Eigen::VectorXd tXi = Eigen::VectorXd::Zero(n);
    double tLambda = 1, theta = 1, ds = 0;
    double previousTLambda = 1, previousLambda = 0, lastDs = 0;
    std::string lost;
    const int maxSteps = 400;
    for (int step = 0; !reached && step < maxSteps; ++step) {
        const Eigen::MatrixXd J = path.jacobian(xi, lambda, g);
        const Eigen::VectorXd Gl = path.a0 / path.loadScale;
        // The tangent: [J Gl; theta^2 t_prev^T] t = [0; 1] (bordered, regular
        // at limit points), normalized, oriented along the previous one.
        Eigen::MatrixXd B(n + 1, n + 1);
        B.topLeftCorner(n, n) = J;
        B.topRightCorner(n, 1) = Gl;
        if (step == 0) {
            const Eigen::VectorXd z = J.partialPivLu().solve(-Gl);
            if (!z.allFinite()) {
                lost = "the stiffness at the start is singular";
                break;
            }
            const double zn = z.cwiseAbs().maxCoeff();
            theta = zn > 0 ? 1 / zn : 1;
            tXi = z;
            tLambda = 1;
        } else {
            B.bottomLeftCorner(1, n) = theta * theta * tXi.transpose();
            B(n, n) = tLambda;
            Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
            rhs[n] = 1;
            const Eigen::VectorXd t = B.partialPivLu().solve(rhs);
            if (!t.allFinite()) {
                lost = "the tangent of the path is undefined (a bifurcation?)";
                break;
            }
            tXi = t.head(n);
            tLambda = t[n];
        }
        const double norm = std::sqrt(theta * theta * tXi.squaredNorm() + tLambda * tLambda);
        tXi /= norm;
        tLambda /= norm;
        if (step > 0 && previousTLambda * tLambda < 0) {
            // A limit point between the last two points: the vertex of the
            // parabola lambda(s) with the slopes of both tangents.
            ++out.limitPoints;
            const double c = (tLambda - previousTLambda) / (2 * lastDs);
            const double sStar = -previousTLambda / (2 * c);
            out.limitPointLoadFractions.push_back(previousLambda + 0.5 * previousTLambda * sStar);
        }
        previousTLambda = tLambda;
        previousLambda = lambda;
        if (step == 0)
            ds = (1 - lambda) / tLambda * 1.0001; // try the whole load at once
        B.bottomLeftCorner(1, n) = theta * theta * tXi.transpose();
        B(n, n) = tLambda;
        const Eigen::PartialPivLU<Eigen::MatrixXd> chord(B);
        // Predictor and chord-Newton corrector; halve the step until it converges.
        for (;;) {
            const Eigen::VectorXd xiP = xi + ds * tXi;
            const double lambdaP = lambda + ds * tLambda;
            Eigen::VectorXd xiN = xiP;
            double lambdaN = lambdaP;
            bool ok = false;
            int it = 0;
            for (; it < 8; ++it) {
                const Eigen::VectorXd gN = path.G(xiN, lambdaN);
                if (!gN.allFinite())
                    break;
                const double arc = theta * theta * tXi.dot(xiN - xiP) + tLambda * (lambdaN - lambdaP);
                if (gN.cwiseAbs().maxCoeff() < pathTolerance && std::abs(arc) < 1e-9) {
                    ok = true;
                    break;
                }
                Eigen::VectorXd F(n + 1);
                F.head(n) = gN;
                F[n] = arc;
                const Eigen::VectorXd d = chord.solve(-F);
                if (!d.allFinite())
                    break;
                xiN += d.head(n);
                lambdaN += d[n];
            }
            out.iterations += it;
            if (ok) {
                if (lambdaN >= 1) {
                    // Past the full load: back to lambda = 1 along the chord,
                    // then Newton there.
                    const double f = (1 - lambda) / (lambdaN - lambda);
                    Eigen::VectorXd xiEnd = xi + f * (xiN - xi);
                    const NewtonResult nr = newtonAt(path, xiEnd, 1.0, tolerance,
                                                     residualTolerance, maxIterations);
                    out.iterations += nr.iterations;
                    if (nr.converged) {
                        xi = xiEnd;
                        lambda = 1;
                        out.largestStep = std::isfinite(nr.largestStep) ? nr.largestStep : 0;
                        reached = true;
                        ++out.continuationSteps;
                        break;
                    }
                    ok = false; // the full load from too far: a shorter step
                } else {
                    xi = xiN;
                    lambda = lambdaN;
                    g = path.G(xi, lambda);
                    ++out.continuationSteps;
                    lastDs = ds;
                    if (it <= 2)
                        ds *= 2;
                    else if (it >= 5)
                        ds *= 0.5;
                    break;
                }
            }
            ds *= 0.5;
            if (std::abs(ds) < 1e-8) {
                lost = "the Newton corrector did not converge at the smallest step";
                break;
            }
        }
        if (!lost.empty())
            break;
        if (!reached && lambda < -1) {
            lost = "the path turned back to lambda < -1";
            break;
        }
    }
    const Eigen::VectorXd x = path.x(xi);
    const Eigen::VectorXd a = rest.accelerations(x);
    out.residual = a.cwiseAbs().maxCoeff();
    if (!reached) {
        if (lost.empty())
            lost = "no equilibrium within " + std::to_string(maxSteps) + " continuation steps";
        std::ostringstream os;
        os << where << "no equilibrium found: the load path was lost at load fraction "
           << fraction(lambda) << " (" << lost << "; " << out.continuationSteps
           << " continuation steps, " << out.limitPoints
           << " limit points passed, largest acceleration " << out.residual
           << "); the load may exceed what the beams can carry (a snap-through without "
              "an equilibrium beyond it)";
        throw std::runtime_error(os.str());
    }
    out.converged = true;
    // Stability: the eigenvalues of -da/dx at the equilibrium (M^-1 K_T).
    if (n > 0) {
        Eigen::MatrixXd K(n, n);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd xp = x, xm = x;
            const double h = 1e-6 * path.scale[j];
            xp[j] += h;
            xm[j] -= h;
            K.col(j) = -(rest.accelerations(xp) - rest.accelerations(xm)) / (2 * h);
        }
        const Eigen::EigenSolver<Eigen::MatrixXd> es(K, false);
        out.smallestStiffnessEigenvalue = es.eigenvalues().real().minCoeff();
        out.stable = out.smallestStiffnessEigenvalue > 0;
    } else {
        out.stable = true;
    }
    guts.rangeCheckOff = false;
    rest.accelerations(x); // leave the State at the solution
    // The range verdict of every beam as the user made it, and the warning.
    for (int b = 0; b < guts.numBeams(); ++b) {
        if (guts.beam(b).laterPiece)
            continue;
        StaticSolution::RangeVerdict v;
        v.beam = b;
        v.localRotation = guts.localRotation(state, b);
        v.rangeLimit = guts.beam(b).options.rangeLimit;
        v.floatingFrames = int(guts.piecesOf(b).size());
        v.inRange = !(v.localRotation > v.rangeLimit);
        v.suggestedFloatingFrames =
            v.inRange ? v.floatingFrames : guts.suggestFloatingFrames(state, b);
        v.farOutside = !v.inRange && guts.farOutsideRange(state, b);
        out.inRange = out.inRange && v.inRange;
        out.ranges.push_back(v);
    }
    guts.checkRange(state, true, true); // a solution: its range is reported now
    return out;
}

} // namespace

BeamSubsystem::StaticSolution BeamSubsystem::solveStaticEquilibrium(State& state,
                                                                    double tolerance,
                                                                    int maxIterations) const {
    return solveRest(*this, state, tolerance, maxIterations, false,
                     "flexbeam::BeamSubsystem::solveStaticEquilibrium: ");
}

BeamSubsystem::StaticSolution BeamSubsystem::solveSteadyState(State& state, double tolerance,
                                                              int maxIterations) const {
    return solveRest(*this, state, tolerance, maxIterations, true,
                     "flexbeam::BeamSubsystem::solveSteadyState: ");
}

} // namespace flexbeam
