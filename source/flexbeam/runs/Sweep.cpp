// Sweeps over threads and shards (Sweep.h): the pool, the run, shards from
// the command line or a Slurm array's environment, digests. Writing,
// reading and merging result files is in SweepFiles.cpp.

#include "flexbeam/runs/Sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace flexbeam {

const std::string& SweepCase::input(const std::string& key) const {
    for (const auto& [k, v] : inputs)
        if (k == key)
            return v;
    throw std::invalid_argument("flexbeam: sweep case '" + name + "' has no input '" + key + "'");
}

double SweepCase::number(const std::string& key) const {
    const std::string& v = input(key);
    std::size_t used = 0;
    double x = 0;
    try {
        x = std::stod(v, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != v.size())
        throw std::invalid_argument("flexbeam: sweep case '" + name + "' input '" + key +
                                    "' = '" + v + "' is not a number");
    return x;
}

SweepShard SweepShard::parse(const std::string& text) {
    const auto slash = text.find('/');
    auto bad = [&text](const std::string& why) {
        throw std::invalid_argument("flexbeam: shard '" + text + "' must be i/N " + why);
    };
    if (slash == std::string::npos)
        bad("(the shard index, a slash, the shard count)");
    SweepShard s;
    try {
        std::size_t a = 0, b = 0;
        s.index = std::stoi(text.substr(0, slash), &a);
        s.count = std::stoi(text.substr(slash + 1), &b);
        if (a != slash || b != text.size() - slash - 1)
            bad("with whole numbers");
    } catch (const std::invalid_argument&) {
        bad("with whole numbers");
    } catch (const std::out_of_range&) {
        bad("with whole numbers in range");
    }
    if (s.count < 1 || s.index < 0 || s.index >= s.count)
        bad("with N >= 1 and 0 <= i < N");
    return s;
}

SweepShard SweepShard::fromEnvironment() {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!id)
        return {};
    auto integer = [](const char* name) -> int {
        const char* v = std::getenv(name);
        if (!v)
            return -1;
        char* end = nullptr;
        const long x = std::strtol(v, &end, 10);
        if (end == v || *end != '\0' || x < 0)
            throw std::invalid_argument(std::string("flexbeam: ") + name + " = '" + v +
                                        "' is not a non-negative whole number");
        return int(x);
    };
    const int task = integer("SLURM_ARRAY_TASK_ID");
    const int count = integer("SLURM_ARRAY_TASK_COUNT"), lo = integer("SLURM_ARRAY_TASK_MIN"),
              hi = integer("SLURM_ARRAY_TASK_MAX"), step = integer("SLURM_ARRAY_TASK_STEP");
    if (step > 1)
        throw std::invalid_argument(
            "flexbeam: SLURM_ARRAY_TASK_STEP = " + std::to_string(step) +
            ": a sweep's shards are a job array without steps (--array=0-" +
            "(N-1)), so that every shard index is a task");
    SweepShard s;
    if (lo >= 0 && hi >= lo) {
        s.index = task - lo;
        s.count = hi - lo + 1;
        if (count >= 0 && count != s.count)
            throw std::invalid_argument(
                "flexbeam: SLURM_ARRAY_TASK_COUNT = " + std::to_string(count) +
                " but SLURM_ARRAY_TASK_MIN..MAX span " + std::to_string(s.count) +
                " tasks: the array must be a contiguous range (--array=0-(N-1))");
    } else if (count >= 1) {
        s.index = task;
        s.count = count;
    } else {
        throw std::invalid_argument(
            "flexbeam: SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_COUNT nor "
            "SLURM_ARRAY_TASK_MIN/MAX: cannot tell the shard count");
    }
    if (s.index < 0 || s.index >= s.count)
        throw std::invalid_argument("flexbeam: SLURM_ARRAY_TASK_ID = " + std::to_string(task) +
                                    " is not inside the array's range of " +
                                    std::to_string(s.count) + " tasks");
    return s;
}

SweepShard SweepShard::fromCommandLine(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--shard") {
            if (i + 1 >= argc)
                throw std::invalid_argument("flexbeam: --shard needs a value i/N");
            return parse(argv[i + 1]);
        }
        if (a.rfind("--shard=", 0) == 0)
            return parse(a.substr(8));
    }
    return fromEnvironment();
}

std::string SweepShard::text() const {
    return std::to_string(index) + "/" + std::to_string(count);
}

int SweepResults::completed() const {
    return int(std::count_if(records.begin(), records.end(), [](const SweepRecord& r) {
        return r.status == SweepRecord::Status::Completed;
    }));
}
int SweepResults::diverged() const {
    return int(std::count_if(records.begin(), records.end(), [](const SweepRecord& r) {
        return r.status == SweepRecord::Status::Diverged;
    }));
}
int SweepResults::failed() const {
    return int(std::count_if(records.begin(), records.end(), [](const SweepRecord& r) {
        return r.status == SweepRecord::Status::Failed;
    }));
}

std::uint64_t fnv1a64(const std::string& text, std::uint64_t h) {
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::uint64_t programDigest() {
    static const std::uint64_t digest = [] {
        std::ifstream f("/proc/self/exe", std::ios::binary);
        if (!f)
            return std::uint64_t(0);
        std::uint64_t h = 1469598103934665603ull;
        std::vector<char> buf(1 << 16);
        while (f) {
            f.read(buf.data(), std::streamsize(buf.size()));
            for (std::streamsize i = 0; i < f.gcount(); ++i) {
                h ^= static_cast<unsigned char>(buf[std::size_t(i)]);
                h *= 1099511628211ull;
            }
        }
        return h;
    }();
    return digest;
}

void parallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& done) {
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(count, 1)));
    std::mutex mutex;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    auto worker = [&]() {
        for (std::size_t i; !stop && (i = next++) < count;) {
            try {
                work(i);
                std::lock_guard<std::mutex> lock(mutex);
                if (done)
                    done(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!error)
                    error = std::current_exception();
                stop = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back(worker);
    for (auto& t : pool)
        t.join();
    if (error)
        std::rethrow_exception(error);
}

Sweep::Sweep(std::string name, std::vector<SweepCase> cases)
    : name_(std::move(name)), cases_(std::move(cases)) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < cases_.size(); ++i) {
        if (cases_[i].name.empty())
            throw std::invalid_argument("flexbeam: sweep '" + name_ + "': case " +
                                        std::to_string(i) + " has no name");
        if (!names.insert(cases_[i].name).second)
            throw std::invalid_argument("flexbeam: sweep '" + name_ + "': the case name '" +
                                        cases_[i].name + "' is given twice (case " +
                                        std::to_string(i) + "); case names must be unique");
    }
    // Lengths before texts: no two different lists give the same stream.
    std::uint64_t h = fnv1a64(std::to_string(name_.size()) + ":" + name_);
    for (const SweepCase& c : cases_) {
        h = fnv1a64(std::to_string(c.name.size()) + ":" + c.name + ";", h);
        for (const auto& [k, v] : c.inputs)
            h = fnv1a64(std::to_string(k.size()) + ":" + k + "=" + std::to_string(v.size()) +
                            ":" + v + ";",
                        h);
        h = fnv1a64("|", h);
    }
    digest_ = h;
}

SweepResults Sweep::run(const Function& function, const SweepOptions& o) const {
    if (!function)
        throw std::invalid_argument("flexbeam: Sweep::run: the case function is empty");
    SweepResults res;
    res.sweep = name_;
    res.caseDigest = digest_;
    res.programDigest = programDigest();
    res.totalCases = int(cases_.size());
    res.shard = o.shard;
    std::vector<int> mine;
    for (int i = 0; i < int(cases_.size()); ++i)
        if (o.shard.holds(i))
            mine.push_back(i);
    res.records.resize(mine.size());
    std::ostream& log = o.progress ? *o.progress : std::cerr;
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&t0] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    int done = 0, failed = 0, diverged = 0;
    double lastNote = -1e300;
    auto note = [&](bool last) {
        const double e = elapsed();
        if (o.quiet || (!last && e - lastNote < o.progressInterval))
            return;
        lastNote = e;
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(1);
        os << "sweep " << name_;
        if (o.shard.count > 1)
            os << " shard " << o.shard.text();
        os << ": " << done << "/" << mine.size() << " cases done";
        if (failed)
            os << ", " << failed << " failed";
        if (diverged)
            os << ", " << diverged << " diverged";
        os << ", " << e << " s elapsed";
        if (done > 0 && done < int(mine.size()))
            os << ", about " << e / done * (int(mine.size()) - done) << " s left";
        log << os.str() << std::endl;
    };
    parallelFor(
        mine.size(), o.threads,
        [&](std::size_t j) {
            const int i = mine[j];
            SweepRecord& r = res.records[j];
            r.index = i;
            r.input = cases_[std::size_t(i)];
            const auto c0 = std::chrono::steady_clock::now();
            try {
                SweepOutput out = function(r.input);
                r.values = std::move(out.values);
                r.message = std::move(out.message);
                if (out.diverged)
                    r.status = SweepRecord::Status::Diverged;
            } catch (const std::exception& e) {
                r.status = SweepRecord::Status::Failed;
                r.message = e.what();
            } catch (...) {
                r.status = SweepRecord::Status::Failed;
                r.message = "an exception that is not a std::exception";
            }
            r.wallSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
        },
        [&](std::size_t j) {
            ++done;
            failed += res.records[j].status == SweepRecord::Status::Failed;
            diverged += res.records[j].status == SweepRecord::Status::Diverged;
            note(false);
        });
    res.wallSeconds = elapsed();
    note(true);
    return res;
}

} // namespace flexbeam
