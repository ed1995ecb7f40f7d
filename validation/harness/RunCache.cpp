#include "harness/RunCache.h"

#include "harness/Parallel.h"

#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

namespace flexbeam::validation {

namespace {

std::string hex(std::uint64_t v) {
    std::ostringstream os;
    os << std::hex << v;
    return os.str();
}

bool load(const std::filesystem::path& file, const std::string& id, RunResult& out) {
    std::ifstream f(file);
    std::string line;
    if (!f || !std::getline(f, line) || line != id) return false;
    std::size_t n = 0;
    if (!(f >> out.key >> out.diverged >> out.failed >> out.wallSeconds >> out.steps >> n))
        return false;
    std::getline(f, line);
    std::getline(f, out.message);
    Series& s = out.series;
    for (std::vector<double>* v : {&s.t, &s.tip, &s.rate, &s.energy}) {
        std::size_t m = 0;
        if (!(f >> m)) return false;
        v->resize(m);
        for (double& x : *v)
            if (!(f >> x)) return false;
    }
    return true;
}
void store(const std::filesystem::path& file, const std::string& id,
                  const RunResult& r) {
    const std::filesystem::path tmp = file.string() + ".tmp" +
        std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id()));
    {
        std::ofstream f(tmp);
        f.precision(17);
        f << id << "\n" << r.key << " " << r.diverged << " " << r.failed << " "
          << r.wallSeconds << " " << r.steps << " " << r.series.t.size() << "\n"
          << r.message << "\n";
        for (const std::vector<double>* v :
             {&r.series.t, &r.series.tip, &r.series.rate, &r.series.energy}) {
            f << v->size();
            for (double x : *v) f << " " << x;
            f << "\n";
        }
    }
    std::filesystem::rename(tmp, file);
}
} // namespace

RunCache::RunCache(std::filesystem::path dir) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_);
}

RunResult RunCache::simulate(const std::string& key, const HubBeamRun& r, bool* cached) const {
    if (r.channels) { // a function has no key
        if (cached) *cached = false;
        return validation::simulate(key, r);
    }
    const std::string id =
        "exe " + std::to_string(flexbeam::programDigest()) + " key " + key + " " + describe(r);
    const std::filesystem::path file = dir_ / (hex(flexbeam::fnv1a64(id)) + ".run");
    RunResult out;
    if (load(file, id, out)) {
        if (cached) *cached = true;
        return out;
    }
    out = validation::simulate(key, r);
    if (cached) *cached = false;
    if (!out.failed) store(file, id, out);
    return out;
}

} // namespace flexbeam::validation
