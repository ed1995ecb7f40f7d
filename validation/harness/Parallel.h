#ifndef FLEXBEAM_VALIDATION_PARALLEL_H
#define FLEXBEAM_VALIDATION_PARALLEL_H
// Running many simulations: the validation programs' command line, a thread
// pool, progress notes and the digest of the running program.

#include <cstdint>
#include <functional>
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

// Runs work(i) for every i in [0, count) on `threads` worker threads, in
// index order of start (put the longest first so that the workers finish
// together), and calls done(i) under a lock as each finishes. Each
// simulation builds its own Simbody System: independent systems in parallel
// threads give the same results as one after the other, bit for bit
// (tests/test_threads.cpp).
void runParallel(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& done);

// "k/N done, elapsed, about X s left" for progress lines: the time left is
// extrapolated from the estimated cost of what is done and what remains.
std::string progressNote(double doneCost, double totalCost, double elapsed);

// A digest of this program's own executable: results cached by one build are
// never reused by another (a changed library or driver is a new key).
std::uint64_t executableDigest();

// FNV-1a digest of a string.
std::uint64_t fnv1a(const std::string& s);

} // namespace flexbeam::validation
#endif
