// Modal analysis of a whole model about an operating point (ModalAnalysis.h).
#include "flexbeam/analysis/ModalAnalysis.h"

#include "flexbeam/analysis/Eigenproblem.h"
#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/BeamSubsystem.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::Stage;
using SimTK::State;

namespace {

// The typical size of each coordinate: a beam's deflection scale (its
// step over the relative step), 1 rad or 1 m for a rigid one.
Eigen::VectorXd typicalSizes(const LinearModel& lm, const LinearizationOptions& o) {
    const auto& c = lm.coordinates();
    Eigen::VectorXd t(Eigen::Index(c.size()));
    for (std::size_t k = 0; k < c.size(); ++k)
        t[Eigen::Index(k)] = c[k].kind == StateCoordinate::Kind::Beam
                                 ? c[k].positionStep / o.relativeStep
                                 : 1.0;
    return t;
}

// Position of material point x of beam b relative to its root frame F, in F.
Eigen::Vector3d pointInRoot(const Beam& b, const State& s, double x) {
    const SimTK::Transform X_GF = b.findSectionTransformInGround(s, 0.0);
    const SimTK::Vec3 p = ~X_GF * b.findPointLocationInGround(s, x);
    return Eigen::Vector3d(p[0], p[1], p[2]);
}

} // namespace

bool ModalAnalysis::isStable() const {
    return leastStableMode() < 0 || modes_[std::size_t(leastStableMode())].isStable;
}

int ModalAnalysis::leastStableMode() const {
    int worst = -1;
    for (std::size_t k = 0; k < modes_.size(); ++k)
        if (!modes_[k].isRigidBody &&
            (worst < 0 || modes_[k].eigenvalue.real() >
                              modes_[std::size_t(worst)].eigenvalue.real()))
            worst = int(k);
    return worst;
}

int ModalAnalysis::numRigidBodyModes() const {
    return int(std::count_if(modes_.begin(), modes_.end(),
                             [](const Mode& m) { return m.isRigidBody; }));
}

std::string ModalAnalysis::stabilityReport() const {
    std::ostringstream os;
    const int w = leastStableMode();
    if (w < 0)
        os << "no flexible mode (" << numRigidBodyModes() << " rigid-body modes)";
    else if (isStable())
        os << "stable: every mode decays or oscillates (largest Re lambda "
           << modes_[std::size_t(w)].eigenvalue.real() << " 1/s, mode " << w << ")";
    else {
        const Mode& m = modes_[std::size_t(w)];
        os << "unstable: mode " << w << " (lambda = " << m.eigenvalue.real()
           << (m.eigenvalue.imag() >= 0 ? " + " : " - ") << std::abs(m.eigenvalue.imag())
           << " i 1/s" << (m.isReal ? ", a divergence" : ", a growing oscillation at ")
           << (m.isReal ? std::string() : std::to_string(m.frequencyHz) + " Hz")
           << ") grows by e in " << 1 / m.eigenvalue.real() << " s";
    }
    return os.str();
}

void ModalAnalysis::writeCsv(const std::string& path) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam::ModalAnalysis::writeCsv: cannot write " + path);
    f.precision(12);
    f << "mode,eigenvalue_re [1/s],eigenvalue_im [1/s],natural_frequency [rad/s],"
         "frequency [Hz],damped_frequency [rad/s],damping_ratio,kind,stable\n";
    for (std::size_t k = 0; k < modes_.size(); ++k) {
        const Mode& m = modes_[k];
        f << k << "," << m.eigenvalue.real() << "," << m.eigenvalue.imag() << ","
          << m.naturalFrequency << "," << m.frequencyHz << "," << m.dampedFrequency << ","
          << m.dampingRatio << ","
          << (m.isRigidBody ? "rigid_body" : m.isReal ? "real" : "oscillatory") << ","
          << (m.isStable ? "yes" : "no") << "\n";
    }
    if (!f)
        throw std::runtime_error("flexbeam::ModalAnalysis::writeCsv: writing " + path +
                                 " failed");
}

void ModalAnalysis::writeShapesCsv(const std::string& path) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam::ModalAnalysis::writeShapesCsv: cannot write " +
                                 path);
    f.precision(12);
    f << "mode,what,component,re,im\n";
    const auto& coords = model_.coordinates();
    for (std::size_t k = 0; k < modes_.size(); ++k) {
        const Mode& m = modes_[k];
        for (std::size_t c = 0; c < coords.size(); ++c)
            f << k << "," << coords[c].name << ",coordinate,"
              << m.coordinates[Eigen::Index(c)].real() << ","
              << m.coordinates[Eigen::Index(c)].imag() << "\n";
        for (const BeamModeShape& b : m.beams)
            for (std::size_t i = 0; i < b.stations.size(); ++i)
                for (int d = 0; d < 3; ++d)
                    f << k << ",beam " << b.beam << " x " << b.stations[i] << ",u" << d + 1
                      << "," << b.displacement[i][d].real() << ","
                      << b.displacement[i][d].imag() << "\n";
    }
    if (!f)
        throw std::runtime_error("flexbeam::ModalAnalysis::writeShapesCsv: writing " + path +
                                 " failed");
}

State ModalAnalysis::modeState(const SimTK::MultibodySystem& system, const State& operatingPoint,
                               int mode, double phase, double amplitude) const {
    if (mode < 0 || mode >= int(modes_.size()))
        throw std::out_of_range("flexbeam::ModalAnalysis::modeState: mode " +
                                std::to_string(mode) + " does not exist (the analysis has " +
                                std::to_string(modes_.size()) + ")");
    const Eigen::VectorXcd x =
        std::polar(amplitude, phase) * modes_[std::size_t(mode)].state;
    Eigen::VectorXcd dp, dv;
    model_.toCoordinates(x, dp, dv);
    State out;
    perturbState(system, model_, operatingPoint, dp.real(), dv.real(), out);
    return out;
}

ModalAnalysis analyzeModes(const SimTK::MultibodySystem& system, const State& state,
                           const ModalAnalysisOptions& options) {
    if (!(options.rigidBodyTolerance >= 0))
        throw std::invalid_argument(
            "flexbeam::analyzeModes: ModalAnalysisOptions.rigidBodyTolerance must be >= 0 rad/s, "
            "got " + std::to_string(options.rigidBodyTolerance));
    if (!(options.stabilityTolerance >= 0))
        throw std::invalid_argument(
            "flexbeam::analyzeModes: ModalAnalysisOptions.stabilityTolerance must be >= 0 1/s, "
            "got " + std::to_string(options.stabilityTolerance));
    if (options.stationsPerBeam < 2)
        throw std::invalid_argument(
            "flexbeam::analyzeModes: ModalAnalysisOptions.stationsPerBeam must be >= 2, got " +
            std::to_string(options.stationsPerBeam));
    ModalAnalysis out;
    out.model_ = linearize(system, state, options.linearization);
    const LinearModel& lm = out.model_;
    const EigenDecomposition eig = solveEigenproblem(lm.A(), lm.stateScales());
    const Eigen::Index n = lm.numStates();
    double largest = 0;
    for (Eigen::Index k = 0; k < n; ++k)
        largest = std::max(largest, std::abs(eig.values[k]));
    out.stabilityTolerance_ = options.stabilityTolerance + 1e-9 * largest;
    const Eigen::VectorXd typical = typicalSizes(lm, options.linearization);
    // The operating point, realized, for the shapes along the beams.
    State op = state;
    const BeamSubsystem* beams = BeamSubsystem::find(system);
    if (beams)
        beams->assembleCarriedBodies(op);
    system.realize(op, Stage::Acceleration);
    const std::vector<Beam> userBeams = beams ? beams->getBeams() : std::vector<Beam>();

    // Which eigenvalues become modes: a complex pair once (the member with
    // Im lambda > 0; Eigen's real solver returns exact conjugates), a real
    // eigenvalue on its own, except near zero: a rigid-body mode is a double
    // zero eigenvalue (position and velocity), which the finite differences
    // split into a real or an imaginary pair +-sqrt(error); real members of
    // such pairs are taken two at a time.
    std::vector<Eigen::Index> reported, rigidReal;
    for (Eigen::Index k = 0; k < n; ++k) {
        const std::complex<double> lambda = eig.values[k];
        if (lambda.imag() < 0)
            continue;
        if (lambda.imag() == 0 && std::abs(lambda) < options.rigidBodyTolerance)
            rigidReal.push_back(k);
        else
            reported.push_back(k);
    }
    std::sort(rigidReal.begin(), rigidReal.end(), [&](Eigen::Index a, Eigen::Index b) {
        return eig.values[a].real() < eig.values[b].real();
    });
    for (std::size_t i = 0; i < rigidReal.size(); i += 2)
        reported.push_back(rigidReal[i]);

    for (const Eigen::Index k : reported) {
        const std::complex<double> lambda = eig.values[k];
        Mode m;
        m.eigenvalue = lambda;
        m.naturalFrequency = std::abs(lambda);
        m.frequencyHz = m.naturalFrequency / (2 * M_PI);
        m.isReal = lambda.imag() == 0;
        m.dampedFrequency = std::abs(lambda.imag());
        m.isRigidBody = m.naturalFrequency < options.rigidBodyTolerance;
        // A rigid-body mode's lambda is zero up to round-off: its ratio
        // -Re/|lambda| would be that round-off's (+-1), not a damping.
        m.dampingRatio = m.isRigidBody || !(m.naturalFrequency > 0)
                             ? 0.0
                             : -lambda.real() / m.naturalFrequency;
        m.isStable = m.isRigidBody || lambda.real() <= out.stabilityTolerance_;
        // Normalize: the largest position component, in typical sizes, is 1
        // and real.
        Eigen::VectorXcd x = eig.vectors.col(k);
        Eigen::VectorXcd dp, dv;
        lm.toCoordinates(x, dp, dv);
        Eigen::Index imax = 0;
        double best = -1;
        for (Eigen::Index i = 0; i < dp.size(); ++i) {
            const double v = std::abs(dp[i]) / typical[i];
            if (v > best) {
                best = v;
                imax = i;
            }
        }
        if (best > 0) {
            const std::complex<double> scale = typical[imax] / dp[imax];
            x *= scale;
            dp *= scale;
        }
        m.state = x;
        m.coordinates = dp;
        // Shapes along the beams: the displacement relative to the root frame
        // along the mode's real and imaginary parts, by central differences.
        if (!userBeams.empty() && best > 0) {
            const double eps = options.linearization.relativeStep;
            auto along = [&](const Eigen::VectorXd& d, double side) {
                State s;
                perturbState(system, lm, op, side * eps * d, Eigen::VectorXd::Zero(d.size()), s);
                return s;
            };
            const State rePlus = along(dp.real(), 1), reMinus = along(dp.real(), -1);
            const State imPlus = along(dp.imag(), 1), imMinus = along(dp.imag(), -1);
            for (std::size_t b = 0; b < userBeams.size(); ++b) {
                const Beam& beam = userBeams[b];
                BeamModeShape shape;
                shape.beam = int(b);
                const double L = beam.getLength();
                for (int i = 0; i < options.stationsPerBeam; ++i) {
                    const double x0 = L * i / (options.stationsPerBeam - 1);
                    const Eigen::Vector3d re =
                        (pointInRoot(beam, rePlus, x0) - pointInRoot(beam, reMinus, x0)) /
                        (2 * eps);
                    const Eigen::Vector3d im =
                        (pointInRoot(beam, imPlus, x0) - pointInRoot(beam, imMinus, x0)) /
                        (2 * eps);
                    shape.stations.push_back(x0);
                    shape.displacement.push_back({std::complex<double>(re[0], im[0]),
                                                  std::complex<double>(re[1], im[1]),
                                                  std::complex<double>(re[2], im[2])});
                }
                m.beams.push_back(std::move(shape));
            }
        }
        out.modes_.push_back(std::move(m));
    }
    std::stable_sort(out.modes_.begin(), out.modes_.end(), [](const Mode& a, const Mode& b) {
        if (a.isRigidBody != b.isRigidBody)
            return a.isRigidBody;
        return a.naturalFrequency < b.naturalFrequency;
    });
    return out;
}

void animateMode(const SimTK::Visualizer& viz, const SimTK::MultibodySystem& system,
                 const State& operatingPoint, const ModalAnalysis& analysis, int mode,
                 double amplitude, int cycles, int frames) {
    if (cycles < 1 || frames < 2)
        throw std::invalid_argument("flexbeam::animateMode: cycles must be >= 1 and frames >= 2, "
                                    "got " + std::to_string(cycles) + " and " +
                                    std::to_string(frames));
    for (int c = 0; c < cycles; ++c)
        for (int f = 0; f < frames; ++f) {
            const State s =
                analysis.modeState(system, operatingPoint, mode, 2 * M_PI * f / frames, amplitude);
            viz.report(s);
        }
}

} // namespace flexbeam
