#ifndef FLEXBEAM_ANALYSIS_MODAL_ANALYSIS_H
#define FLEXBEAM_ANALYSIS_MODAL_ANALYSIS_H
/** @file
Modal analysis of a whole Simbody model with beams (or without): the
frequencies, damping ratios, stability and mode shapes of its linearization
about an operating point (Linearization.h; README, "Modal analysis"). */

#include "flexbeam/analysis/Linearization.h"

#include <Eigen/Core>
#include <Simbody.h>
#include <array>
#include <complex>
#include <string>
#include <vector>

namespace flexbeam {

/** A mode shape along one beam: the deformation at stations, in the beam's
root frame F (of its first piece for a beam split into floating frames). */
struct BeamModeShape {
    int beam = -1;                 ///< BeamSubsystem::getBeams() position of the beam
    std::vector<double> stations;  ///< undeformed arc lengths x, m, from 0 to L
    /** Complex amplitude of the displacement (u1, u2, u3) of the material
    point at each station relative to F, in F, m per unit mode amplitude
    (the motion of F itself, the hub's, is in the rigid coordinates). */
    std::vector<std::array<std::complex<double>, 3>> displacement;
};

/** One mode: an eigenvalue lambda of the state matrix (a complex-conjugate
pair reported once, with Im lambda > 0) and its shape. */
struct Mode {
    std::complex<double> eigenvalue;  ///< lambda, 1/s
    double naturalFrequency = 0;      ///< |lambda|, rad/s
    double frequencyHz = 0;           ///< |lambda| / 2 pi, Hz
    double dampedFrequency = 0;       ///< |Im lambda|, rad/s (0 for a real eigenvalue)
    /** -Re lambda / |lambda|: 0 undamped, 1 critically damped; +1 for a
    decaying real eigenvalue, -1 for a growing one; 0 for a rigid-body mode
    (isRigidBody: its lambda is zero up to round-off, and the ratio of that
    round-off would say nothing). */
    double dampingRatio = 0;
    /** |lambda| below ModalAnalysisOptions::rigidBodyTolerance: a rigid-body
    (zero) mode, e.g. the angle of a free hub or the six of a free-floating
    body. */
    bool isRigidBody = false;
    bool isReal = false;   ///< lambda is real (a divergence, or an overdamped mode)
    bool isStable = true;  ///< Re lambda <= the stability tolerance (rigid-body modes: true)
    /** The state eigenvector (LinearModel's states), normalized so that its
    largest position component is 1 and real in units of each coordinate's
    typical size: the beam's deflection scale (BeamOptions::deflectionScale,
    1 % of L by default) for a beam coordinate, 1 rad or 1 m for a rigid one. */
    Eigen::VectorXcd state;
    /** Its position part in the independent coordinates (m, rad; generalized
    for modal beams): LinearModel::coordinates() order. */
    Eigen::VectorXcd coordinates;
    /** The deformation along every beam (BeamSubsystem::getBeams() order). */
    std::vector<BeamModeShape> beams;
};

/** How analyzeModes() linearizes and classifies. */
struct ModalAnalysisOptions {
    LinearizationOptions linearization; ///< steps, operating-point tolerance
    /** Modes with |lambda| below this are rigid-body modes, rad/s (>= 0).
    The finite-difference error of a zero eigenvalue pair (a Jordan block)
    is about the square root of the Jacobian's relative error: 1e-5 to 1e-4
    rad/s in the tests. */
    double rigidBodyTolerance = 1e-3;
    /** Re lambda above stabilityTolerance + 1e-9 max|lambda| (1/s) makes a
    mode unstable (>= 0). */
    double stabilityTolerance = 1e-6;
    /** Stations per beam at which shapes are reported (>= 2, from 0 to L). */
    int stationsPerBeam = 11;
};

/** The modes of a model at an operating point: what analyzeModes() returns.
A plain value: it holds no reference to the system. */
class ModalAnalysis {
public:
    /** Every mode, sorted by natural frequency (rigid-body modes first). */
    const std::vector<Mode>& modes() const { return modes_; }
    /** The linearization the modes come from. */
    const LinearModel& linearModel() const { return model_; }
    /** True if no mode other than a rigid-body one has Re lambda above the
    stability tolerance. */
    bool isStable() const;
    /** The mode with the largest Re lambda among the non-rigid-body modes
    (-1 if there is none). */
    int leastStableMode() const;
    /** One line saying whether the point is stable and, if not, which mode
    grows at which rate. */
    std::string stabilityReport() const;
    /** Number of rigid-body modes. */
    int numRigidBodyModes() const;
    /** Writes the modes as CSV (one row per mode: index, eigenvalue, natural
    and damped frequencies, damping ratio, kind, stability). Throws
    std::runtime_error if the file cannot be written. */
    void writeCsv(const std::string& path) const;
    /** Writes the shapes as CSV in long form (mode, what: a coordinate's
    name or "beam B x", component, real and imaginary part). */
    void writeShapesCsv(const std::string& path) const;
    /** The operating point moved by mode @p mode at @p phase (rad) and
    @p amplitude: the state Re(amplitude e^{i phase} Mode::state), positions
    and velocities (amplitude 1 moves the largest coordinate by one typical
    size, Mode::state). For drawing a mode (animateMode()) and for starting
    a simulation in it. @p operatingPoint is the State the analysis was made
    at. Throws std::out_of_range for a mode that does not exist. */
    SimTK::State modeState(const SimTK::MultibodySystem& system,
                           const SimTK::State& operatingPoint, int mode, double phase,
                           double amplitude) const;

private:
    friend ModalAnalysis analyzeModes(const SimTK::MultibodySystem&, const SimTK::State&,
                                      const ModalAnalysisOptions&);
    LinearModel model_;
    std::vector<Mode> modes_;
    double stabilityTolerance_ = 0;
};

/** The modes of @p system about the operating point @p state (a static
equilibrium or a steady motion; see linearize()): the linearization, its
eigenvalues (dense, Eigenproblem.h) and the mode shapes in the coordinates
and along every beam. Throws what linearize() throws, and
std::invalid_argument for options out of range. */
ModalAnalysis analyzeModes(const SimTK::MultibodySystem& system, const SimTK::State& state,
                           const ModalAnalysisOptions& options = ModalAnalysisOptions());

/** Draws mode @p mode of @p analysis in @p viz: @p cycles periods of the
motion Re(amplitude e^{i phase} shape) around @p operatingPoint, @p frames
per period, as fast as the Visualizer takes them (each frame a
Visualizer::report()). Amplitude as ModalAnalysis::modeState(). */
void animateMode(const SimTK::Visualizer& viz, const SimTK::MultibodySystem& system,
                 const SimTK::State& operatingPoint, const ModalAnalysis& analysis, int mode,
                 double amplitude, int cycles = 2, int frames = 48);

} // namespace flexbeam
#endif
