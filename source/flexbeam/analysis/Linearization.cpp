// The linearization of a whole model about an operating point
// (Linearization.h; source/DESIGN.md §13).
#include "flexbeam/analysis/Linearization.h"

#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/BeamSubsystem.h"
#include "flexbeam/simbody/SimbodyEigen.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::Stage;
using SimTK::State;

namespace {

[[noreturn]] void refuse(const std::string& what) {
    throw std::invalid_argument("flexbeam::linearize: " + what);
}

// Every beam of the subsystem as a handle to that piece alone, by index.
std::vector<Beam> piecesOf(const BeamSubsystem& beams) {
    std::vector<Beam> out;
    out.reserve(std::size_t(beams.getNumBeams()));
    for (int b = 0; b < beams.getNumBeams(); ++b)
        out.push_back(beams.getBeam(b));
    for (const Beam& whole : beams.getBeams())
        for (int i = 0; i < whole.getNumPieces(); ++i) {
            const Beam piece = whole.getPiece(i);
            out[std::size_t(piece.getIndex())] = piece;
        }
    return out;
}

// What every perturbation needs: the system, its beams, the coordinates and
// the operating point (realized through Stage::Acceleration).
struct Chart {
    const SimTK::MultibodySystem& system;
    const SimTK::SimbodyMatterSubsystem& matter;
    const BeamSubsystem* beams = nullptr;
    const std::vector<StateCoordinate>& coords;
    State base;
    std::vector<int> uIndex;  // global u index of a Mobility coordinate, else -1
    std::vector<Beam> pieces; // by BeamSubsystem index

    Chart(const SimTK::MultibodySystem& sys, const std::vector<StateCoordinate>& c,
          const State& operatingPoint)
        : system(sys), matter(sys.getMatterSubsystem()), beams(BeamSubsystem::find(sys)),
          coords(c), base(operatingPoint) {
        system.realize(base, Stage::Acceleration);
        if (beams)
            pieces = piecesOf(*beams);
        for (const StateCoordinate& k : coords)
            uIndex.push_back(k.kind == StateCoordinate::Kind::Mobility
                                 ? int(matter.getMobilizedBody(k.body).getFirstUIndex(base)) +
                                       k.mobility
                                 : -1);
    }

    // s = the operating point moved by (dp, dv) in coordinates.
    void apply(const Eigen::VectorXd& dp, const Eigen::VectorXd& dv, State& s) const {
        s.updQ() = base.getQ();
        s.updU() = base.getU();
        s.updZ() = base.getZ();
        SimTK::Vector du(base.getNU(), 0.0);
        bool rigidMoves = false;
        for (std::size_t k = 0; k < coords.size(); ++k)
            if (uIndex[k] >= 0 && dp[Eigen::Index(k)] != 0) {
                du[uIndex[k]] = dp[Eigen::Index(k)];
                rigidMoves = true;
            }
        if (rigidMoves) {
            SimTK::Vector dq;
            matter.multiplyByN(base, false, du, dq);
            s.updQ() += dq;
            system.realize(s, Stage::Time); // normalizeQuaternions() needs it
            matter.normalizeQuaternions(s);
        }
        for (std::size_t k = 0; k < coords.size(); ++k)
            if (uIndex[k] >= 0)
                s.updU()[uIndex[k]] += dv[Eigen::Index(k)];
        // Beams: whole blocks, beam by beam.
        for (std::size_t k = 0; k < coords.size();) {
            if (coords[k].kind != StateCoordinate::Kind::Beam) {
                ++k;
                continue;
            }
            const int b = coords[k].beam;
            const Beam& piece = pieces[std::size_t(b)];
            SimTK::Vector x = piece.getQ(base), xd = piece.getQDot(base);
            bool moved = false;
            for (; k < coords.size() && coords[k].kind == StateCoordinate::Kind::Beam &&
                   coords[k].beam == b;
                 ++k) {
                x[coords[k].index] += dp[Eigen::Index(k)];
                xd[coords[k].index] += dv[Eigen::Index(k)];
                moved = moved || dp[Eigen::Index(k)] != 0 || dv[Eigen::Index(k)] != 0;
            }
            if (moved) {
                piece.setQ(s, x);
                piece.setQDot(s, xd);
            }
        }
        if (beams)
            beams->assembleCarriedBodies(s);
    }

    // The state derivative of s in coordinates: position rates (u of the
    // mobilities: the local coordinates' rates; the beams' rates) and
    // velocity rates (udot, the beams' accelerations).
    void derivative(State& s, Eigen::VectorXd& pdot, Eigen::VectorXd& vdot) const {
        system.realize(s, Stage::Acceleration);
        const Eigen::Index m = Eigen::Index(coords.size());
        pdot.resize(m);
        vdot.resize(m);
        const SimTK::Vector& u = s.getU();
        const SimTK::Vector& udot = s.getUDot();
        int lastBeam = -1;
        SimTK::Vector xd, xdd;
        for (Eigen::Index k = 0; k < m; ++k) {
            const StateCoordinate& c = coords[std::size_t(k)];
            if (uIndex[std::size_t(k)] >= 0) {
                pdot[k] = u[uIndex[std::size_t(k)]];
                vdot[k] = udot[uIndex[std::size_t(k)]];
                continue;
            }
            if (c.beam != lastBeam) {
                xd = pieces[std::size_t(c.beam)].getQDot(s);
                xdd = pieces[std::size_t(c.beam)].getQDotDot(s);
                lastBeam = c.beam;
            }
            pdot[k] = xd[c.index];
            vdot[k] = xdd[c.index];
        }
    }
};

// Central differences of f along direction d (steps +-h, +-2h for
// Richardson): (f(+h) - f(-h)) / 2h, or (8 (f(h) - f(-h)) - (f(2h) -
// f(-2h))) / 12 h.
template <class F> Eigen::VectorXd centralDifference(const F& f, bool richardson) {
    const Eigen::VectorXd p1 = f(1.0), m1 = f(-1.0);
    if (!richardson)
        return 0.5 * (p1 - m1);
    const Eigen::VectorXd p2 = f(2.0), m2 = f(-2.0);
    return (8.0 * (p1 - m1) - (p2 - m2)) / 12.0;
}

// An orthonormal basis of the null space of J (rows: constraint errors,
// columns: coordinates in units of their steps), by SVD.
Eigen::MatrixXd nullSpace(const Eigen::MatrixXd& J) {
    const Eigen::Index m = J.cols();
    if (J.rows() == 0 || J.norm() == 0)
        return Eigen::MatrixXd::Identity(m, m);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const Eigen::VectorXd& sv = svd.singularValues();
    const double tol = 1e-8 * sv[0];
    Eigen::Index rank = 0;
    while (rank < sv.size() && sv[rank] > tol)
        ++rank;
    return svd.matrixV().rightCols(m - rank);
}

std::string mobilityName(const SimTK::MobilizedBody& mb, int which) {
    std::ostringstream os;
    os << "body " << int(mb.getMobilizedBodyIndex()) << " u" << which;
    return os.str();
}

} // namespace

LinearInput LinearInput::mobilityForce(const SimTK::Force::DiscreteForces& forces,
                                       const SimTK::MobilizedBody& body, int which,
                                       std::string name) {
    LinearInput in;
    in.name = std::move(name);
    in.unit = "N m or N";
    const SimTK::Force::DiscreteForces f = forces;
    const SimTK::MobilizedBody b = body;
    in.apply = [f, b, which](State& s, double value) {
        if (which < 0 || which >= b.getNumU(s))
            throw std::invalid_argument("flexbeam::LinearInput::mobilityForce: body " +
                                        std::to_string(int(b.getMobilizedBodyIndex())) +
                                        " has no mobility " + std::to_string(which) +
                                        " (it has " + std::to_string(b.getNumU(s)) + ")");
        const SimTK::MobilizerUIndex u(which);
        f.setOneMobilityForce(s, b, u, f.getOneMobilityForce(s, b, u) + value);
    };
    return in;
}

LinearInput LinearInput::stationForce(const SimTK::Force::DiscreteForces& forces,
                                      const SimTK::MobilizedBody& body,
                                      const SimTK::Vec3& station, const SimTK::Vec3& direction,
                                      std::string name) {
    if (!(direction.norm() > 0) || !direction.isFinite())
        throw std::invalid_argument(
            "flexbeam::LinearInput::stationForce: the direction must be a finite, non-zero "
            "vector");
    LinearInput in;
    in.name = std::move(name);
    in.unit = "N";
    const SimTK::Force::DiscreteForces f = forces;
    const SimTK::MobilizedBody b = body;
    const SimTK::Vec3 d = direction / direction.norm();
    in.apply = [f, b, station, d](State& s, double value) {
        b.getMatterSubsystem().getSystem().realize(s, Stage::Position);
        f.addForceToBodyPoint(s, b, station, value * d);
    };
    return in;
}

LinearInput LinearInput::beamLoad(const BeamLoad& load, std::string name) {
    LinearInput in;
    in.name = std::move(name);
    in.unit = "1 (amplitude of the load)";
    const BeamLoad l = load;
    in.apply = [l](State& s, double value) { l.setAmplitude(s, l.getAmplitude(s) + value); };
    return in;
}

Eigen::MatrixXcd LinearModel::frequencyResponse(double omega) const {
    const Eigen::Index n = A_.rows();
    const Eigen::MatrixXcd sI =
        std::complex<double>(0, omega) * Eigen::MatrixXcd::Identity(n, n) -
        A_.cast<std::complex<double>>();
    const Eigen::MatrixXcd X = sI.partialPivLu().solve(B_.cast<std::complex<double>>());
    return C_.cast<std::complex<double>>() * X + D_.cast<std::complex<double>>();
}

void LinearModel::toCoordinates(const Eigen::VectorXcd& x, Eigen::VectorXcd& dp,
                                Eigen::VectorXcd& dv) const {
    if (x.size() != A_.rows())
        throw std::invalid_argument("flexbeam::LinearModel::toCoordinates: expected " +
                                    std::to_string(A_.rows()) + " states, got " +
                                    std::to_string(x.size()));
    const Eigen::Index rp = Tp_.cols(), rv = Tv_.cols();
    dp = Tp_.cast<std::complex<double>>() * x.head(rp);
    dv = Tv_.cast<std::complex<double>>() * x.segment(rp, rv);
}

LinearModel linearize(const SimTK::MultibodySystem& system, const State& state,
                      const LinearizationOptions& options, const std::vector<LinearInput>& inputs,
                      const std::vector<LinearOutput>& outputs) {
    if (!(options.relativeStep > 0) || !std::isfinite(options.relativeStep))
        refuse("LinearizationOptions.relativeStep must be positive and finite, got " +
               std::to_string(options.relativeStep));
    if (!(options.rigidStep > 0) || !std::isfinite(options.rigidStep))
        refuse("LinearizationOptions.rigidStep must be positive and finite, got " +
               std::to_string(options.rigidStep) + " (rad or m)");
    if (!(options.operatingPointTolerance > 0))
        refuse("LinearizationOptions.operatingPointTolerance must be positive, got " +
               std::to_string(options.operatingPointTolerance));
    if (!system.systemTopologyHasBeenRealized() ||
        state.getSystemStage() < Stage::Topology)
        refuse("the State is not realized: call system.realizeTopology() and take the State "
               "it returns (or one made from it)");
    if (state.getSystemTopologyStageVersion() != system.getSystemTopologyCacheVersion() ||
        state.getNumSubsystems() != system.getNumSubsystems())
        refuse("the State belongs to another system (or to this one before its topology "
               "changed): use a State made by this system's realizeTopology()");
    for (const LinearInput& in : inputs)
        if (!in.apply)
            refuse("input '" + in.name + "' has no function to apply it");
    for (const LinearOutput& out : outputs)
        if (!out.value)
            refuse("output '" + out.name + "' has no function");
    State op = state;
    system.realize(op, Stage::Instance);
    for (int i = 0; i < op.getNQ(); ++i)
        if (!std::isfinite(op.getQ()[i]))
            refuse("generalized coordinate q[" + std::to_string(i) + "] is not finite");
    for (int i = 0; i < op.getNU(); ++i)
        if (!std::isfinite(op.getU()[i]))
            refuse("generalized speed u[" + std::to_string(i) + "] is not finite");
    for (int i = 0; i < op.getNZ(); ++i)
        if (!std::isfinite(op.getZ()[i]))
            refuse("auxiliary state z[" + std::to_string(i) + "] (a beam's coordinate or rate, "
                   "or another subsystem's) is not finite");
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    const BeamSubsystem* beams = BeamSubsystem::find(system);
    // The State as the model defines it: prescribed q and u from their
    // Motions (Simbody sets them only when asked, or when an integrator
    // starts), carried bodies on their sections.
    system.realize(op, Stage::Time);
    system.prescribeQ(op);
    system.realize(op, Stage::Position);
    system.prescribeU(op);
    if (beams)
        beams->assembleCarriedBodies(op);
    system.realize(op, Stage::Acceleration);

    // ---- the independent coordinates ----------------------------------------
    LinearModel lm;
    std::vector<StateCoordinate>& coords = lm.coordinates_;
    struct Prescribed {
        SimTK::MobilizedBodyIndex body;
        int mobility, u;
    };
    std::vector<Prescribed> prescribed;
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
        if (beams && beams->isCarried(b))
            continue;
        const bool free = mb.getUMotionMethod(op) == SimTK::Motion::Free &&
                          mb.getUDotMotionMethod(op) == SimTK::Motion::Free &&
                          !mb.isLocked(op);
        for (int i = 0; i < mb.getNumU(op); ++i) {
            if (!free) {
                prescribed.push_back({b, i, int(mb.getFirstUIndex(op)) + i});
                continue;
            }
            StateCoordinate c;
            c.kind = StateCoordinate::Kind::Mobility;
            c.body = b;
            c.mobility = i;
            c.name = mobilityName(mb, i);
            c.positionStep = options.rigidStep;
            c.rateStep = options.rigidStep * std::max(1.0, std::abs(mb.getOneU(op, SimTK::MobilizerUIndex(i))));
            coords.push_back(c);
        }
    }
    const std::vector<Beam> pieces = beams ? piecesOf(*beams) : std::vector<Beam>();
    for (std::size_t b = 0; b < pieces.size(); ++b) {
        const BeamModel& bm = pieces[b].getModel();
        const Eigen::VectorXd w = bm.stateWeights();
        const int nb = bm.numCoordinates();
        for (int i = 0; i < nb; ++i) {
            StateCoordinate c;
            c.kind = StateCoordinate::Kind::Beam;
            c.beam = int(b);
            c.index = i;
            c.name = "beam " + std::to_string(b) + (bm.isReduced() ? " eta" : " q") +
                     std::to_string(i);
            c.positionStep = options.relativeStep / w[i];
            c.rateStep = options.relativeStep / w[nb + i];
            coords.push_back(c);
        }
    }
    const Eigen::Index m = Eigen::Index(coords.size());
    Chart chart(system, coords, op);
    Eigen::VectorXd hp(m), hv(m);
    for (Eigen::Index k = 0; k < m; ++k) {
        hp[k] = coords[std::size_t(k)].positionStep;
        hv[k] = coords[std::size_t(k)].rateStep;
    }
    State work = chart.base;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m);

    // ---- the constraint manifold ----------------------------------------------
    // Position constraints' Jacobian in step units (columns: dp_k = +-h_k),
    // from the position errors; velocity constraints' from the velocity errors.
    bool constrained = false;
    for (SimTK::ConstraintIndex c(0); c < matter.getNumConstraints(); ++c)
        if (!matter.getConstraint(c).isDisabled(op))
            constrained = true;
    Eigen::MatrixXd Np = Eigen::MatrixXd::Identity(m, m), Nv = Np;
    if (constrained && m > 0) {
        const int nqerr = op.getNQErr(), nuerr = op.getNUErr();
        Eigen::MatrixXd Jp(nqerr, m), Jv(nuerr, m);
        for (Eigen::Index k = 0; k < m; ++k) {
            Jp.col(k) = centralDifference(
                [&](double side) {
                    Eigen::VectorXd dp = zero;
                    dp[k] = side * hp[k];
                    chart.apply(dp, zero, work);
                    system.realize(work, Stage::Position);
                    return Eigen::VectorXd(toEigen(work.getQErr()));
                },
                false);
            Jv.col(k) = centralDifference(
                [&](double side) {
                    Eigen::VectorXd dv = zero;
                    dv[k] = side * hv[k];
                    chart.apply(zero, dv, work);
                    system.realize(work, Stage::Velocity);
                    return Eigen::VectorXd(toEigen(work.getUErr()));
                },
                false);
        }
        Np = nullSpace(Jp);
        Nv = nullSpace(Jv);
    }
    // dp = Tp x_p, dv = Tv x_v with Tp = diag(hp) Np (x in step units with
    // constraints; without, Tp = 1 and x is the coordinates' change itself).
    if (constrained) {
        lm.Tp_ = hp.asDiagonal() * Np;
        lm.Tv_ = hv.asDiagonal() * Nv;
    } else {
        lm.Tp_ = Eigen::MatrixXd::Identity(m, m);
        lm.Tv_ = Eigen::MatrixXd::Identity(m, m);
    }
    const Eigen::Index rp = lm.Tp_.cols(), rv = lm.Tv_.cols(), n = rp + rv;
    lm.scales_.resize(n);
    if (constrained)
        lm.scales_.setOnes();
    else
        lm.scales_ << hp, hv;
    // Reduced rates from coordinate rates: x_p' = Tp^+ p', x_v' = Tv^+ v'.
    const Eigen::MatrixXd TpPinv = lm.Tp_.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::MatrixXd TvPinv = lm.Tv_.completeOrthogonalDecomposition().pseudoInverse();

    // ---- the operating point's own derivative -------------------------------
    Eigen::VectorXd pdot0, vdot0;
    chart.apply(zero, zero, work);
    chart.derivative(work, pdot0, vdot0);
    int evaluations = 1;
    const Eigen::Index ny = Eigen::Index(outputs.size()), nu = Eigen::Index(inputs.size());
    lm.A_.setZero(n, n);
    lm.B_.setZero(n, nu);
    lm.C_.setZero(ny, n);
    lm.D_.setZero(ny, nu);
    auto outputValues = [&](const State& s) {
        Eigen::VectorXd y(ny);
        for (Eigen::Index i = 0; i < ny; ++i)
            y[i] = outputs[std::size_t(i)].value(s);
        return y;
    };
    // One column of [A; C] (direction j of the reduced state): the
    // derivative of (x_p', x_v', y) along it.
    auto column = [&](const Eigen::VectorXd& dpDir, const Eigen::VectorXd& dvDir) {
        return centralDifference(
            [&](double side) {
                chart.apply(side * dpDir, side * dvDir, work);
                Eigen::VectorXd pd, vd;
                chart.derivative(work, pd, vd);
                ++evaluations;
                Eigen::VectorXd f(n + ny);
                f.head(rp) = TpPinv * pd;
                f.segment(rp, rv) = TvPinv * vd;
                f.tail(ny) = outputValues(work);
                return f;
            },
            options.richardson);
    };
    // A unit of state j is scales_[j] steps' worth of change along it (1
    // with constraints, whose bases are in step units already): differences
    // along sigma_j times the direction, divided by sigma_j.
    for (Eigen::Index j = 0; j < rp; ++j) {
        const double sigma = lm.scales_[j];
        const Eigen::VectorXd f = column(sigma * lm.Tp_.col(j), zero) / sigma;
        lm.A_.col(j) = f.head(n);
        lm.C_.col(j) = f.tail(ny);
    }
    for (Eigen::Index j = 0; j < rv; ++j) {
        const double sigma = lm.scales_[rp + j];
        const Eigen::VectorXd f = column(zero, sigma * lm.Tv_.col(j)) / sigma;
        lm.A_.col(rp + j) = f.head(n);
        lm.C_.col(rp + j) = f.tail(ny);
    }
    // The position rows are kinematic: x_p' = Tp^+ Tv x_v exactly (the local
    // coordinates' rates are the velocity coordinates at the operating point);
    // their finite differences only add round-off.
    lm.A_.topRows(rp).setZero();
    lm.A_.block(0, rp, rp, rv) = TpPinv * lm.Tv_;
    for (Eigen::Index i = 0; i < nu; ++i) {
        const LinearInput& in = inputs[std::size_t(i)];
        const Eigen::VectorXd f = centralDifference(
            [&](double side) {
                // A fresh copy: the input changes the State's discrete
                // variables, which apply() does not reset.
                State s = chart.base;
                in.apply(s, side);
                Eigen::VectorXd pd, vd;
                chart.derivative(s, pd, vd);
                ++evaluations;
                Eigen::VectorXd g(n + ny);
                g.head(rp).setZero();
                g.segment(rp, rv) = TvPinv * vd;
                g.tail(ny) = outputValues(s);
                return g;
            },
            false);
        lm.B_.col(i) = f.head(n);
        lm.D_.col(i) = f.tail(ny);
        lm.inputNames_.push_back(in.name);
    }
    for (const LinearOutput& out : outputs)
        lm.outputNames_.push_back(out.name);
    lm.evaluations_ = evaluations;

    // ---- is it an operating point? ---------------------------------------------
    OperatingPointReport& rep = lm.report_;
    // Scaled A: rates of states in units of their steps.
    Eigen::MatrixXd As = lm.A_;
    for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = 0; i < n; ++i)
            As(i, j) *= lm.scales_[j] / lm.scales_[i];
    const Eigen::VectorXd xvdot = TvPinv * vdot0; // reduced residual accelerations
    std::ostringstream why;
    {
        // Prescribed mobilities: no acceleration, and a moving one must be
        // cyclic too.
        const SimTK::Vector& u = op.getU();
        const SimTK::Vector& udot = op.getUDot();
        for (const Prescribed& p : prescribed) {
            const double a = udot[p.u];
            if (std::abs(a) > 1e-9 * std::max(1.0, std::abs(u[p.u])) && why.tellp() == 0)
                why << "prescribed motion of body " << int(p.body) << " (mobility "
                    << p.mobility << ") accelerates at " << a
                    << " per s^2: a prescribed motion must be steady at an operating point";
            if (std::abs(u[p.u]) > 0 && why.tellp() == 0) {
                // Its position moves: move it by a step and look.
                SimTK::Vector du(op.getNU(), 0.0);
                du[p.u] = options.rigidStep;
                auto at = [&](double side) {
                    chart.apply(zero, zero, work);
                    SimTK::Vector dq;
                    matter.multiplyByN(chart.base, false, du, dq);
                    work.updQ() += side * dq;
                    system.realize(work, Stage::Time);
                    matter.normalizeQuaternions(work);
                    if (beams)
                        beams->assembleCarriedBodies(work);
                    Eigen::VectorXd pd, vd;
                    chart.derivative(work, pd, vd);
                    ++lm.evaluations_;
                    return Eigen::VectorXd(TvPinv * vd);
                };
                const Eigen::VectorXd d = 0.5 * (at(1) - at(-1));
                double change = 0;
                for (Eigen::Index i = 0; i < rv; ++i)
                    change = std::max(change, std::abs(d[i]) / lm.scales_[rp + i]);
                const double Anorm = As.cwiseAbs().maxCoeff();
                if (change > 1e-6 * std::max(Anorm, 1e-300))
                    why << "prescribed mobility " << p.mobility << " of body " << int(p.body)
                        << " moves and the dynamics depend on its position (gravity in the "
                           "plane of a prescribed rotation?): the linear model would be "
                           "periodic, not constant";
            }
        }
    }
    {
        // The equilibrium offset the residual implies: the displacement y (in
        // steps) whose restoring acceleration cancels the residual, A_vp y =
        // -r (least squares), times the relative step: state scales. A
        // residual that no stiffness resists (a torque on a free hub) leaves
        // the least squares unexplained: no equilibrium at any offset. A
        // residual below 1e-6 rate steps per second is round-off.
        Eigen::VectorXd r(rv);
        for (Eigen::Index i = 0; i < rv; ++i)
            r[i] = xvdot[i] / lm.scales_[rp + i];
        Eigen::Index worstCoord = 0;
        for (Eigen::Index k = 1; k < m; ++k)
            if (std::abs(vdot0[k]) / hv[k] > std::abs(vdot0[worstCoord]) / hv[worstCoord])
                worstCoord = k;
        if (m > 0) {
            rep.worstCoordinate = coords[std::size_t(worstCoord)].name;
            rep.worstAcceleration = vdot0[worstCoord];
        }
        const double rmax = rv > 0 ? r.cwiseAbs().maxCoeff() : 0.0;
        if (rmax < 1e-6) {
            rep.residualOffset = 0;
        } else {
            const Eigen::MatrixXd Avp = As.block(rp, 0, rv, rp);
            Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Avp);
            cod.setThreshold(1e-10);
            const Eigen::VectorXd y = cod.solve(r);
            const double unexplained = (Avp * y - r).cwiseAbs().maxCoeff();
            rep.residualOffset = unexplained > 1e-6 * rmax
                                     ? std::numeric_limits<double>::infinity()
                                     : y.cwiseAbs().maxCoeff() * options.relativeStep;
        }
        if (rep.residualOffset > options.operatingPointTolerance && why.tellp() == 0) {
            // What to do depends on whether the model moves: a static solve
            // sets every velocity to zero, which is not what a spinning
            // model wants.
            bool moving = false;
            for (int i = 0; i < op.getNU(); ++i)
                moving = moving || op.getU()[i] != 0;
            if (beams)
                for (int b = 0; b < beams->getNumBeams() && !moving; ++b) {
                    const SimTK::Vector qd = beams->getBeam(b).getQDot(op);
                    for (int i = 0; i < qd.size(); ++i)
                        moving = moving || qd[i] != 0;
                }
            why << "the state is not an equilibrium: " << rep.worstCoordinate
                << " accelerates at " << rep.worstAcceleration << " (its units per s^2), "
                << (std::isinf(rep.residualOffset)
                        ? std::string("along a direction nothing holds (no equilibrium "
                                      "nearby)")
                        : "an offset of " + std::to_string(rep.residualOffset) +
                              " state scales from the equilibrium (a state scale is a "
                              "coordinate's typical size: BeamOptions::deflectionScale for "
                              "a beam coordinate, LinearizationOptions::rigidStep / "
                              "relativeStep for a rigid one)")
                << ", above the tolerance " << options.operatingPointTolerance
                << (moving ? " (the model moves: hold a spinning hub's rate with a Motion, "
                             "e.g. Motion::Steady, since drag or a torque slows or speeds a "
                             "free hub, and put the beams in their steady shape at that "
                             "spin with BeamSubsystem::solveSteadyState(); or hold the "
                             "coordinate)"
                           : " (solve the static equilibrium first, "
                             "BeamSubsystem::solveStaticEquilibrium(), or hold the "
                             "coordinate)");
        }
    }
    {
        // Moving coordinates must be cyclic: nothing may depend on them.
        const Eigen::VectorXd xpdot = TpPinv * pdot0;
        const double Anorm = As.cwiseAbs().maxCoeff();
        for (Eigen::Index j = 0; j < rp; ++j) {
            const double rate = std::abs(xpdot[j]) / lm.scales_[j]; // steps per second
            if (!(rate > 1e-6 * std::max(1.0, Anorm)))
                continue;
            const double dependence = As.col(j).cwiseAbs().maxCoeff();
            const std::string name =
                constrained ? "position state " + std::to_string(j) : coords[std::size_t(j)].name;
            if (dependence <= 1e-6 * std::max(Anorm, 1e-300))
                rep.cyclicCoordinates.push_back(name);
            else if (why.tellp() == 0)
                why << "the state is not a steady motion: " << name << " moves at "
                    << xpdot[j] << " per s and the dynamics depend on it (the linear model would change "
                       "with time)";
        }
    }
    rep.message = why.str();
    rep.isOperatingPoint = rep.message.empty();
    if (!rep.isOperatingPoint && options.requireOperatingPoint)
        refuse(rep.message);
    return lm;
}

void perturbState(const SimTK::MultibodySystem& system, const LinearModel& model,
                  const State& operatingPoint, const Eigen::VectorXd& dp,
                  const Eigen::VectorXd& dv, State& out) {
    const Eigen::Index m = Eigen::Index(model.coordinates().size());
    if (dp.size() != m || dv.size() != m)
        throw std::invalid_argument("flexbeam::perturbState: expected " + std::to_string(m) +
                                    " coordinate changes, got " + std::to_string(dp.size()) +
                                    " and " + std::to_string(dv.size()));
    const Chart chart(system, model.coordinates(), operatingPoint);
    out = chart.base;
    chart.apply(dp, dv, out);
    system.realize(out, Stage::Position);
}

} // namespace flexbeam
