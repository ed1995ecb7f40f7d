#ifndef FLEXBEAM_VALIDATION_RUN_CACHE_H
#define FLEXBEAM_VALIDATION_RUN_CACHE_H
// Results of simulate() cached in a directory (in the build folder), keyed by
// the run's key, every input of the run (describe()) and the executable's
// digest, one JSON file per run (its doubles exactly; a file that is not one
// of these, such as one of the older text format, is a miss). Wall times in a
// cached result are those of the run that computed it. A run with its own
// channels (HubBeamRun::channels) is never cached.

#include "harness/HubBeamRun.h"

#include <filesystem>
#include <string>

namespace flexbeam::validation {

class RunCache {
public:
    explicit RunCache(std::filesystem::path dir);
    // The simulation, from the cache if it holds it; `cached` tells which.
    RunResult simulate(const std::string& key, const HubBeamRun& r, bool* cached = nullptr) const;

private:
    std::filesystem::path dir_;
};

} // namespace flexbeam::validation
#endif
