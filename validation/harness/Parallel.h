#ifndef FLEXBEAM_VALIDATION_PARALLEL_H
#define FLEXBEAM_VALIDATION_PARALLEL_H
// Running many simulations: the validation programs' command line and
// progress notes.

#include "flexbeam/runs/Sweep.h"

#include <string>

namespace flexbeam::validation {

// Command line shared by the validation programs: [--out DIR] [--full] [--threads N].
struct CommandLine {
    std::string out = "build/validation";
    bool full = false;
    unsigned threads = 2;
    bool ok = true;
};
CommandLine parseCommandLine(int argc, char** argv);

// The thread pool is flexbeam::parallelFor (flexbeam/Sweep.h), the digests
// flexbeam::programDigest and flexbeam::fnv1a64.

// "k/N done, elapsed, about X s left" for progress lines: the time left is
// extrapolated from the estimated cost of what is done and what remains.
std::string progressNote(double doneCost, double totalCost, double elapsed);

} // namespace flexbeam::validation
#endif
