#ifndef FLEXBEAM_VISUALIZATION_H
#define FLEXBEAM_VISUALIZATION_H
/** @file
Opening Simbody's Visualizer for a model with beams, on Debian and elsewhere.

Debian's Simbody 3.7 is compiled without NDEBUG, so SimTK::Visualizer looks
for the debug executable `simbody-visualizer_d`, while the package installs
only `simbody-visualizer` (in /usr/lib/ARCH-TRIPLET/simbody/libexec/): a plain
`Visualizer viz(system)` throws "Unable to spawn executable". openVisualizer()
finds the executable that is there (its location was found when flexbeam was
configured, and a few standard places are searched at run time), tells Simbody
its name (the SIMBODY_VISUALIZER_NAME environment variable, unless the user
set it) and its folder, and returns nullptr with a one-line explanation when
there is no display or no visualizer, so that a program can simulate without
drawing. How beams are drawn is set with BeamSubsystem::setDrawing(). */

#include <Simbody.h>
#include <iosfwd>
#include <string>

namespace flexbeam {

/** Opens a Simbody Visualizer for @p system, drawing a frame every
@p reportInterval simulated seconds (> 0; default 1/30 s) through a
Visualizer::Reporter added to the system, on a white background without
Simbody's default body frames (SimbodyMatterSubsystem::setShowDefaultGeometry
turns them back on). Returns the visualizer (owned by the system's reporter),
or nullptr, after writing why to @p log (nullptr: silent), when there is no
display (DISPLAY unset), no visualizer executable, or the visualizer does not
start. Call it before realizeTopology(). */
const SimTK::Visualizer* openVisualizer(SimTK::MultibodySystem& system,
                                        double reportInterval = 1.0 / 30,
                                        std::ostream* log = nullptr);

/** Draws @p state once and points the camera at everything drawn, looking
along -z at the system's x-y plane (where planar beams move). Call it after
the initial conditions are set. */
void frameCamera(const SimTK::Visualizer& visualizer, const SimTK::State& state);

/** The visualizer executable openVisualizer() would start ("" if none was
found). */
std::string findVisualizerExecutable();

} // namespace flexbeam
#endif
