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

void runParallel(std::size_t count, unsigned threads,
                        const std::function<void(std::size_t)>& work,
                        const std::function<void(std::size_t)>& done) {
    std::mutex mutex;
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t i; (i = next++) < count;) {
            work(i);
            std::lock_guard<std::mutex> lock(mutex);
            done(i);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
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

std::uint64_t executableDigest() {
    static const std::uint64_t digest = [] {
        std::ifstream f("/proc/self/exe", std::ios::binary);
        std::uint64_t h = 1469598103934665603ull;
        char buf[1 << 16];
        while (f) {
            f.read(buf, sizeof buf);
            for (std::streamsize i = 0; i < f.gcount(); ++i) {
                h ^= static_cast<unsigned char>(buf[i]);
                h *= 1099511628211ull;
            }
        }
        return h;
    }();
    return digest;
}


std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

} // namespace flexbeam::validation
