#ifndef FLEXBEAM_SWEEP_H
#define FLEXBEAM_SWEEP_H
/** @file
Many runs at once: a sweep of cases over a thread pool on one machine, or as
shards of a scheduler's job array (a Slurm array task is one shard), with a
merge that puts the shards back together.

A sweep is a list of cases (each a name and its inputs) and a function that
builds and runs one case, each in its own Simbody System, and returns named
numbers. Results come back in case order and do not depend on the number of
threads or shards: independent Systems in parallel threads give the same
numbers as one after the other, bit for bit (tests/test_threads.cpp,
tests/test_sweep.cpp). A case that throws is recorded with its message and
the sweep goes on; one that reports a divergence likewise.

Shards: shard i of N runs the cases whose index k has k mod N = i (round
robin: with cases ordered by cost, every shard gets a similar load) and
writes one result file that records the sweep's identity, a digest of the
full case list and of the program that ran it. Sweep::merge() refuses a
missing shard, a shard or case given twice, and shards of another sweep or
of another program, each with a message that says so. Nothing here
schedules, retries or places work: the scheduler does (README, "Beyond one
machine"). */

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace flexbeam {

/** One case: a name unique within its sweep and its inputs as (key, value)
text pairs, recorded with its results. */
struct SweepCase {
    std::string name; ///< unique within the sweep, not empty
    std::vector<std::pair<std::string, std::string>> inputs; ///< (key, value) in order
    /** The value of input @p key; throws std::invalid_argument naming the
    case and the key if there is none. */
    const std::string& input(const std::string& key) const;
    /** The value of input @p key as a number (std::stod of the whole text);
    throws std::invalid_argument if it is missing or not a number. */
    double number(const std::string& key) const;
};

/** What the function of a sweep returns for one case: named numbers in a
fixed order (SI units in the names are the caller's convention, e.g.
"tip_m"), and, for a run that diverged, diverged = true with its message
(a completed case may carry a note in message too). */
struct SweepOutput {
    std::vector<std::pair<std::string, double>> values; ///< (name, value) in order
    bool diverged = false; ///< the run diverged (recorded as such, not as completed)
    std::string message;   ///< why it diverged, or a note
};

/** One case's record in the results. */
struct SweepRecord {
    /** How a case ended. */
    enum class Status {
        Completed, ///< the function returned
        Diverged,  ///< the function returned, saying the run diverged
        Failed     ///< the function threw
    };
    int index = 0; ///< position in the sweep's full case list
    SweepCase input;                   ///< the case as given
    Status status = Status::Completed; ///< how it ended
    std::string message;  ///< the divergence's or the exception's message (or a note)
    double wallSeconds = 0; ///< the case's own wall time, s (not part of the identity)
    std::vector<std::pair<std::string, double>> values; ///< what the function returned
};

/** Shard @p index of @p count (0 <= index < count). */
struct SweepShard {
    int index = 0; ///< i, in [0, count)
    int count = 1; ///< N >= 1
    /** "i/N"; throws std::invalid_argument naming the text and the rule. */
    static SweepShard parse(const std::string& text);
    /** From a Slurm job array's environment: SLURM_ARRAY_TASK_ID with
    SLURM_ARRAY_TASK_COUNT, or with SLURM_ARRAY_TASK_MIN and _MAX (index =
    id - min, count = max - min + 1; array steps other than 1 are refused).
    Without SLURM_ARRAY_TASK_ID: 0/1 (everything). */
    static SweepShard fromEnvironment();
    /** "--shard i/N" among @p argv (also "--shard=i/N"), else
    fromEnvironment(). */
    static SweepShard fromCommandLine(int argc, const char* const* argv);
    /** Whether case @p caseIndex belongs to this shard (caseIndex mod count
    == index). */
    bool holds(int caseIndex) const { return caseIndex % count == index; }
    std::string text() const; ///< "i/N"
};

/** How a sweep runs. */
struct SweepOptions {
    /** Worker threads; 0: std::thread::hardware_concurrency(). */
    unsigned threads = 0;
    /** No progress lines. */
    bool quiet = false;
    /** Where progress lines go (nullptr: std::cerr). */
    std::ostream* progress = nullptr;
    /** Least time between two progress lines, s (the last is always
    printed). */
    double progressInterval = 5.0;
    /** The part of the cases to run. */
    SweepShard shard;
};

/** The results of a sweep, of one shard of it, or of merged shards. */
struct SweepResults {
    std::string sweep;              ///< the sweep's name
    std::uint64_t caseDigest = 0;   ///< Sweep::caseDigest()
    std::uint64_t programDigest = 0; ///< flexbeam::programDigest() of the program that ran it
    int totalCases = 0;             ///< cases in the whole sweep
    SweepShard shard;               ///< which part (0/1 for a whole or merged sweep)
    int mergedShards = 0;           ///< shards merged into these results (0: none)
    double wallSeconds = 0;         ///< wall time of the run, s (a merge: the sum)
    std::vector<SweepRecord> records; ///< in case order
    int completed() const; ///< records that completed
    int diverged() const;  ///< records whose run diverged
    int failed() const;    ///< records whose function threw
    /** One JSON document: the identity, then one record per case with its
    inputs, status, message, wall time and values (numbers to 17 digits,
    non-finite ones as the strings "NaN", "Infinity", "-Infinity").
    Throws std::runtime_error if the file cannot be written. */
    void writeJson(const std::string& path) const;
    /** CSV, one row per case: index, name, status, wall_s, every input key,
    every value name (the union over the records, in first-seen order),
    message. */
    void writeCsv(const std::string& path) const;
    /** Reads what writeJson() wrote; throws std::runtime_error naming the
    file, the line (and column, for text that is not JSON) and what was
    expected. */
    static SweepResults readJson(const std::string& path);
    /** As readJson(), from the text @p json; @p name stands for the file in
    messages. */
    static SweepResults parseJson(const std::string& json, const std::string& name);
};

/** A list of cases and the means to run them. */
class Sweep {
public:
    /** The function that builds and runs one case (its own Simbody System)
    and returns its numbers; it may throw (the case is recorded as failed).
    It is called from several threads at once. */
    using Function = std::function<SweepOutput(const SweepCase&)>;

    /** @p name identifies the sweep in its results; the case names must be
    unique and not empty (std::invalid_argument otherwise). */
    Sweep(std::string name, std::vector<SweepCase> cases);
    const std::string& name() const { return name_; }              ///< as given
    const std::vector<SweepCase>& cases() const { return cases_; } ///< as given, in order
    /** 64-bit FNV-1a digest of the name and of every case's name and inputs,
    in order: the sweep's identity in shard files. */
    std::uint64_t caseDigest() const { return digest_; }
    /** Runs the cases of options.shard on options.threads threads, with
    progress lines (cases done / total, failures, elapsed, estimated time
    left) unless quiet. */
    SweepResults run(const Function& function, const SweepOptions& options = {}) const;
    /** Puts shard files (SweepResults::writeJson of each shard) back
    together, in case order. Throws std::runtime_error, naming the files,
    for a missing shard, a shard or a case given twice, shards of different
    sweeps (name, case digest or case count) or of different programs
    (program digest). */
    static SweepResults merge(const std::vector<std::string>& shardFiles);

private:
    std::string name_;
    std::vector<SweepCase> cases_;
    std::uint64_t digest_ = 0;
};

/** Runs @p work(i) for every i in [0, @p count) on @p threads worker threads
(0: hardware concurrency), starting them in index order, and calls
@p done(i) under a lock as each finishes (may be empty): the sweep's pool,
for callers that keep their own records. An exception from work() ends the
pool and is rethrown. */
void parallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& done = {});

/** 64-bit FNV-1a digest of this program's executable (/proc/self/exe): the
"same program" of shard files; 0 where it cannot be read. */
std::uint64_t programDigest();

/** 64-bit FNV-1a digest of @p text (continuing from @p seed). */
std::uint64_t fnv1a64(const std::string& text, std::uint64_t seed = 1469598103934665603ull);

} // namespace flexbeam
#endif
