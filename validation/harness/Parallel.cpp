#include "harness/Parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace flexbeam::validation {

CommandLine parseCommandLine(int argc, char** argv) {
    CommandLine c;
    c.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            c.out = argv[++i];
        else if (a == "--full")
            c.full = true;
        else if (a == "--threads" && i + 1 < argc)
            c.threads = unsigned(std::max(1, std::atoi(argv[++i])));
        else
            c.ok = false;
    }
    return c;
}

std::string progressNote(double doneCost, double totalCost, double elapsed) {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(0);
    os << elapsed << " s elapsed";
    if (doneCost > 0 && totalCost > doneCost)
        os << ", about " << elapsed * (totalCost - doneCost) / doneCost << " s left";
    return os.str();
}

} // namespace flexbeam::validation
