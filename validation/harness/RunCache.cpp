#include "harness/RunCache.h"

#include "harness/Parallel.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace flexbeam::validation {

namespace {

std::string hex(std::uint64_t v) {
    std::ostringstream os;
    os << std::hex << v;
    return os.str();
}

using Json = nlohmann::ordered_json;

// A double exactly (nlohmann writes the shortest text that reads back as the
// same double), or "NaN", "Infinity", "-Infinity", which JSON has no number for.
Json exact(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    return v;
}
double fromExact(const Json& v) {
    if (v.is_number()) return v.get<double>();
    const std::string& s = v.get_ref<const std::string&>(); // throws if not a string
    if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
    throw std::runtime_error("not a number");
}

const char* const kSeries[] = {"t", "tip", "rate", "energy"};

// The cached result of the run `id`, if file holds it. Anything else (no
// file, another run, a file of an older format, a damaged one) is a miss.
bool load(const std::filesystem::path& file, const std::string& id, RunResult& out) {
    std::ifstream f(file);
    if (!f) return false;
    try {
        const Json doc = Json::parse(f);
        if (!doc.is_object() || doc.at("id").get<std::string>() != id) return false;
        RunResult r;
        r.key = doc.at("key").get<std::string>();
        r.diverged = doc.at("diverged").get<bool>();
        r.failed = doc.at("failed").get<bool>();
        r.wallSeconds = fromExact(doc.at("wall_s"));
        r.steps = doc.at("steps").get<long>();
        r.message = doc.at("message").get<std::string>();
        Series& s = r.series;
        std::vector<double>* v[] = {&s.t, &s.tip, &s.rate, &s.energy};
        for (int i = 0; i < 4; ++i)
            for (const Json& x : doc.at("series").at(kSeries[i]).get_ref<const Json::array_t&>())
                v[i]->push_back(fromExact(x));
        out = std::move(r);
        return true;
    } catch (const std::exception&) { // not JSON, or not a cache file of this format
        return false;
    }
}
void store(const std::filesystem::path& file, const std::string& id,
                  const RunResult& r) {
    const std::filesystem::path tmp = file.string() + ".tmp" +
        std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id()));
    Json doc;
    doc["id"] = id;
    doc["key"] = r.key;
    doc["diverged"] = r.diverged;
    doc["failed"] = r.failed;
    doc["wall_s"] = exact(r.wallSeconds);
    doc["steps"] = r.steps;
    doc["message"] = r.message;
    Json& series = doc["series"];
    const std::vector<double>* v[] = {&r.series.t, &r.series.tip, &r.series.rate,
                                      &r.series.energy};
    for (int i = 0; i < 4; ++i) {
        Json a = Json::array();
        for (double x : *v[i]) a.push_back(exact(x));
        series[kSeries[i]] = std::move(a);
    }
    {
        std::ofstream f(tmp);
        f << doc.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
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
