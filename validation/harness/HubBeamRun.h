#ifndef FLEXBEAM_VALIDATION_HUB_BEAM_RUN_H
#define FLEXBEAM_VALIDATION_HUB_BEAM_RUN_H
// One simulation of a hub carrying a beam (the paper's examples and their
// variants) as a Simbody model: a flexbeam beam, or the rigid-segment chain a
// Simbody user would build without flexbeam. Histories are taken with
// flexbeam::HistoryRecorder (no step ends at a sample, no State copy).

#include "harness/Signals.h"

#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace flexbeam::validation {

// A hub torque made of pieces: on [start_i, start_{i+1}) it is
// constant_i + cosine_i (1 - cos(2 pi (t - start_i) / period_i)). The piece
// starts are step boundaries: a Simbody scheduled event switches the piece (a
// discrete variable), so that every stage of a step sees one piece. Data only,
// so that the run cache can key on it.
struct TorquePiece {
    double start = 0;     // s
    double constant = 0;  // N m
    double cosine = 0;    // N m
    double period = 1;    // s (> 0)
};
using TorqueProfile = std::vector<TorquePiece>; // ascending starts; empty: no torque

struct RunResult {
    std::string key;
    Series series;
    bool diverged = false; // stopped by the divergence event
    bool failed = false;   // the integrator failed
    std::string message;
    double wallSeconds = 0;
    long steps = 0;
};

struct HubBeamRun {
    double hubInertia = 0, rA = 0, rate0 = 0, tip0 = 0;
    BeamSection section;
    BeamOptions options;
    TorqueProfile torque;
    double duration = 0, dtOut = 0, accuracy = 0;
    /** Simbody integrator: RungeKuttaMerson, RungeKutta3, RungeKuttaFeldberg,
    CPodes, SemiExplicitEuler2 or Verlet. */
    std::string integrator = "RungeKuttaMerson";
    /** > 0: instead of a flexbeam beam, the model a Simbody user would build
    without flexbeam: this many rigid segments joined by pins with rotational
    springs EI/l, lumped masses, tip mass on the last one. */
    int chainSegments = 0;
    /** With chainSegments: Wittbrodt's rigid-finite-element chain
    (RigidFiniteElements.h: springs EI/l at the segment centres, half pieces
    at both ends, second order in 1/m) instead of the first-order chain with
    a hinge at the start of every segment. */
    bool rfeChain = false;
    /** Finite: the hub is driven at this constant rate (Motion::Steady). */
    double prescribedRate = std::numeric_limits<double>::quiet_NaN();
    /** Record the total energy (rigid + beam kinetic, potential). */
    bool recordEnergy = false;
    /** Take the history by stepping to every sample time (TimeStepper::stepTo,
    a step ends at each sample): the route before the recorder, kept for the
    before/after measurement. */
    bool stepToEverySample = false;
    /** Give up (reported as a failure) after this much wall time, s: a
    safety net whose outcome depends on the machine. */
    double maxWallSeconds = std::numeric_limits<double>::infinity();
    /** Give up (reported as a failure) after this many integrator steps (0:
    no limit): a budget whose outcome is the same on every machine. */
    long maxSteps = 0;
    /** Further channels (flexbeam beam only), recorded into Series::extra.
    A run with channels is not cached (a function has no key). */
    std::function<void(HistoryRecorder&, const Beam&, const SimTK::MobilizedBody& hub)> channels;
};

// Runs r; never throws for a failed integration (failed/diverged + message).
RunResult simulate(const std::string& key, const HubBeamRun& r);

// Every input of a run as text (the run cache's key): all fields of the run,
// its section and its beam options. Adding a field to any of them without
// adding it here fails to compile (size checks in HubBeamRun.cpp).
std::string describe(const HubBeamRun& r);

} // namespace flexbeam::validation
#endif
