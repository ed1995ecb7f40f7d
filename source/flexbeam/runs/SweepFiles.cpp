// Sweep result files (Sweep.h): JSON through nlohmann-json, written and read
// back exactly (every double round trips), CSV, and the merge of shard files
// with its refusals.

#include "flexbeam/runs/Sweep.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

namespace {

const char* statusName(SweepRecord::Status s) {
    switch (s) {
    case SweepRecord::Status::Completed: return "completed";
    case SweepRecord::Status::Diverged: return "diverged";
    case SweepRecord::Status::Failed: return "failed";
    }
    return "?";
}

std::string hex(std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

using Json = nlohmann::ordered_json;

// A number as writeJson() writes it: a JSON number (nlohmann writes the
// shortest text that reads back as the same double, so every double round
// trips exactly), or the strings "NaN", "Infinity", "-Infinity", which JSON
// has no number for.
Json number(double v) {
    if (std::isnan(v))
        return "NaN";
    if (std::isinf(v))
        return v > 0 ? "Infinity" : "-Infinity";
    return v;
}

[[noreturn]] void refuseFile(const std::string& file, const std::string& what) {
    throw std::runtime_error("flexbeam: sweep results " + file + ": " + what);
}

const Json& field(const Json& object, const std::string& key, const std::string& file) {
    if (!object.is_object())
        refuseFile(file, "not a results file (expected an object holding '" + key + "')");
    const auto it = object.find(key);
    if (it == object.end())
        refuseFile(file, "no field '" + key + "'");
    return *it;
}

std::string text(const Json& v, const std::string& key, const std::string& file) {
    if (!v.is_string())
        refuseFile(file, "field '" + key + "' is not a string");
    return v.get<std::string>();
}

double toNumber(const Json& v, const std::string& file) {
    if (v.is_number())
        return v.get<double>();
    if (v.is_string()) {
        const std::string& s = v.get_ref<const std::string&>();
        if (s == "NaN")
            return std::numeric_limits<double>::quiet_NaN();
        if (s == "Infinity")
            return std::numeric_limits<double>::infinity();
        if (s == "-Infinity")
            return -std::numeric_limits<double>::infinity();
    }
    refuseFile(file, "a value is not a number");
}

std::uint64_t fromHex(const std::string& s, const std::string& file) {
    try {
        std::size_t used = 0;
        const unsigned long long v = std::stoull(s, &used, 16);
        if (used == s.size())
            return v;
    } catch (const std::exception&) {
    }
    refuseFile(file, "digest '" + s + "' is not hexadecimal");
}

} // namespace

void SweepResults::writeJson(const std::string& path) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam: cannot write sweep results to " + path);
    Json doc;
    doc["sweep"] = sweep;
    doc["case_digest"] = hex(caseDigest);
    doc["program_digest"] = hex(programDigest);
    doc["total_cases"] = totalCases;
    doc["shard"] = shard.text();
    doc["merged_shards"] = mergedShards;
    doc["wall_s"] = number(wallSeconds);
    doc["completed"] = completed();
    doc["diverged"] = diverged();
    doc["failed"] = failed();
    Json list = Json::array();
    for (const SweepRecord& r : records) {
        Json rec;
        rec["index"] = r.index;
        rec["name"] = r.input.name;
        Json inputs = Json::object();
        for (const auto& [k, v] : r.input.inputs)
            inputs[k] = v;
        rec["inputs"] = std::move(inputs);
        rec["status"] = statusName(r.status);
        rec["message"] = r.message;
        rec["wall_s"] = number(r.wallSeconds);
        Json values = Json::object();
        for (const auto& [k, v] : r.values)
            values[k] = number(v);
        rec["values"] = std::move(values);
        list.push_back(std::move(rec));
    }
    doc["records"] = std::move(list);
    f << doc.dump(2) << "\n";
    if (!f)
        throw std::runtime_error("flexbeam: writing sweep results to " + path + " failed");
}

void SweepResults::writeCsv(const std::string& path) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam: cannot write sweep results to " + path);
    std::vector<std::string> inputs, values;
    auto add = [](std::vector<std::string>& list, const std::string& k) {
        for (const auto& x : list)
            if (x == k)
                return;
        list.push_back(k);
    };
    for (const SweepRecord& r : records) {
        for (const auto& kv : r.input.inputs)
            add(inputs, kv.first);
        for (const auto& kv : r.values)
            add(values, kv.first);
    }
    auto csv = [](const std::string& s) {
        if (s.find_first_of(",\"\n") == std::string::npos)
            return s;
        std::string o = "\"";
        for (char c : s)
            o += c == '"' ? std::string("\"\"") : std::string(1, c);
        return o + "\"";
    };
    f << "index,name,status,wall_s";
    for (const auto& k : inputs)
        f << "," << csv(k);
    for (const auto& k : values)
        f << "," << csv(k);
    f << ",message\n";
    for (const SweepRecord& r : records) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", r.wallSeconds);
        f << r.index << "," << csv(r.input.name) << "," << statusName(r.status) << "," << buf;
        for (const auto& k : inputs) {
            std::string v;
            for (const auto& kv : r.input.inputs)
                if (kv.first == k)
                    v = kv.second;
            f << "," << csv(v);
        }
        for (const auto& k : values) {
            std::string v;
            for (const auto& kv : r.values)
                if (kv.first == k) {
                    std::snprintf(buf, sizeof buf, "%.17g", kv.second);
                    v = buf;
                }
            f << "," << v;
        }
        f << "," << csv(r.message) << "\n";
    }
    if (!f)
        throw std::runtime_error("flexbeam: writing sweep results to " + path + " failed");
}

SweepResults SweepResults::readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        refuseFile(path, "cannot open the file");
    Json doc;
    try {
        doc = Json::parse(in);
    } catch (const Json::parse_error& e) {
        refuseFile(path, std::string("not a results file (") + e.what() + ")");
    }
    if (!doc.is_object())
        refuseFile(path, "not a JSON object");
    SweepResults r;
    r.sweep = text(field(doc, "sweep", path), "sweep", path);
    r.caseDigest = fromHex(text(field(doc, "case_digest", path), "case_digest", path), path);
    r.programDigest =
        fromHex(text(field(doc, "program_digest", path), "program_digest", path), path);
    r.totalCases = int(toNumber(field(doc, "total_cases", path), path));
    r.shard = SweepShard::parse(text(field(doc, "shard", path), "shard", path));
    r.mergedShards = int(toNumber(field(doc, "merged_shards", path), path));
    r.wallSeconds = toNumber(field(doc, "wall_s", path), path);
    const Json& records = field(doc, "records", path);
    if (!records.is_array())
        refuseFile(path, "field 'records' is not a list");
    for (const Json& j : records) {
        SweepRecord rec;
        rec.index = int(toNumber(field(j, "index", path), path));
        rec.input.name = text(field(j, "name", path), "name", path);
        const Json& inputs = field(j, "inputs", path);
        if (!inputs.is_object())
            refuseFile(path, "field 'inputs' is not an object");
        for (const auto& [k, v] : inputs.items())
            rec.input.inputs.emplace_back(k, text(v, k, path));
        const std::string st = text(field(j, "status", path), "status", path);
        rec.status = st == "completed"  ? SweepRecord::Status::Completed
                     : st == "diverged" ? SweepRecord::Status::Diverged
                     : st == "failed"
                         ? SweepRecord::Status::Failed
                         : throw std::runtime_error("flexbeam: sweep results " + path +
                                                    ": unknown status '" + st + "'");
        rec.message = text(field(j, "message", path), "message", path);
        rec.wallSeconds = toNumber(field(j, "wall_s", path), path);
        const Json& values = field(j, "values", path);
        if (!values.is_object())
            refuseFile(path, "field 'values' is not an object");
        for (const auto& [k, v] : values.items())
            rec.values.emplace_back(k, toNumber(v, path));
        r.records.push_back(std::move(rec));
    }
    return r;
}

SweepResults Sweep::merge(const std::vector<std::string>& files) {
    if (files.empty())
        throw std::runtime_error("flexbeam: Sweep::merge: no shard files given");
    std::vector<SweepResults> parts;
    for (const std::string& f : files)
        parts.push_back(SweepResults::readJson(f));
    const SweepResults& first = parts[0];
    auto refuse = [](const std::string& what) {
        throw std::runtime_error("flexbeam: Sweep::merge: " + what);
    };
    const int N = first.shard.count;
    std::vector<int> fileOfShard(std::size_t(N), -1);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const SweepResults& p = parts[i];
        if (p.sweep != first.sweep || p.caseDigest != first.caseDigest ||
            p.totalCases != first.totalCases)
            refuse(files[i] + " is a shard of another sweep ('" + p.sweep + "', " +
                   std::to_string(p.totalCases) + " cases, case digest " + hex(p.caseDigest) +
                   ") than " + files[0] + " ('" + first.sweep + "', " +
                   std::to_string(first.totalCases) + " cases, case digest " +
                   hex(first.caseDigest) + ")");
        if (p.programDigest != first.programDigest)
            refuse(files[i] + " was computed by another program (digest " +
                   hex(p.programDigest) + ") than " + files[0] + " (digest " +
                   hex(first.programDigest) +
                   "): rerun every shard with the same build before merging");
        if (p.shard.count != N)
            refuse(files[i] + " is shard " + p.shard.text() + " but " + files[0] + " is shard " +
                   first.shard.text() + ": shards of a different count");
        if (fileOfShard[std::size_t(p.shard.index)] >= 0)
            refuse("shard " + p.shard.text() + " is given twice (" +
                   files[std::size_t(fileOfShard[std::size_t(p.shard.index)])] + " and " +
                   files[i] + ")");
        fileOfShard[std::size_t(p.shard.index)] = int(i);
    }
    for (int s = 0; s < N; ++s)
        if (fileOfShard[std::size_t(s)] < 0)
            refuse("shard " + std::to_string(s) + "/" + std::to_string(N) +
                   " is missing (given " + std::to_string(parts.size()) + " of " +
                   std::to_string(N) + " shard files)");
    SweepResults m;
    m.sweep = first.sweep;
    m.caseDigest = first.caseDigest;
    m.programDigest = first.programDigest;
    m.totalCases = first.totalCases;
    m.mergedShards = N;
    std::vector<const SweepRecord*> byIndex(std::size_t(first.totalCases), nullptr);
    std::vector<int> fileOfCase(std::size_t(first.totalCases), -1);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        m.wallSeconds += parts[i].wallSeconds;
        for (const SweepRecord& r : parts[i].records) {
            if (r.index < 0 || r.index >= first.totalCases)
                refuse(files[i] + " holds case " + std::to_string(r.index) +
                       ", outside the sweep's " + std::to_string(first.totalCases) + " cases");
            if (!parts[i].shard.holds(r.index))
                refuse(files[i] + " (shard " + parts[i].shard.text() + ") holds case " +
                       std::to_string(r.index) + ", which belongs to shard " +
                       std::to_string(r.index % N) + "/" + std::to_string(N));
            if (byIndex[std::size_t(r.index)])
                refuse("case " + std::to_string(r.index) + " ('" + r.input.name +
                       "') is given twice (" + files[std::size_t(fileOfCase[std::size_t(r.index)])] +
                       " and " + files[i] + ")");
            byIndex[std::size_t(r.index)] = &r;
            fileOfCase[std::size_t(r.index)] = int(i);
        }
    }
    for (int k = 0; k < first.totalCases; ++k) {
        if (!byIndex[std::size_t(k)])
            refuse("case " + std::to_string(k) + " is missing from " +
                   files[std::size_t(fileOfShard[std::size_t(k % N)])] + " (shard " +
                   std::to_string(k % N) + "/" + std::to_string(N) + ")");
        m.records.push_back(*byIndex[std::size_t(k)]);
    }
    return m;
}

} // namespace flexbeam
