// Sweep result files (Sweep.h): JSON written and read back exactly (numbers
// to 17 significant digits), CSV, and the merge of shard files with its
// refusals.

#include "flexbeam/runs/Sweep.h"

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

std::string quoted(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        switch (c) {
        case '"': o += "\\\""; break;
        case '\\': o += "\\\\"; break;
        case '\n': o += "\\n"; break;
        case '\t': o += "\\t"; break;
        case '\r': o += "\\r"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                o += buf;
            } else {
                o += c;
            }
        }
    }
    return o + "\"";
}

std::string number(double v) {
    if (std::isnan(v))
        return "\"NaN\"";
    if (std::isinf(v))
        return v > 0 ? "\"Infinity\"" : "\"-Infinity\"";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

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

// A minimal JSON value and parser: what writeJson() writes.
struct Json {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    bool b = false;
    double n = 0;
    std::string s;
    std::vector<Json> a;
    std::vector<std::pair<std::string, Json>> o;
    const Json& at(const std::string& key, const std::string& file) const {
        for (const auto& [k, v] : o)
            if (k == key)
                return v;
        throw std::runtime_error("flexbeam: sweep results " + file + ": no field '" + key + "'");
    }
};

class Parser {
public:
    Parser(const std::string& text, const std::string& file) : t_(text), file_(file) {}
    Json parse() {
        Json v = value();
        space();
        if (p_ != t_.size())
            fail("text after the document");
        return v;
    }

private:
    const std::string& t_;
    const std::string& file_;
    std::size_t p_ = 0;
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("flexbeam: sweep results " + file_ + ": not a results file (" +
                                 what + " at byte " + std::to_string(p_) + ")");
    }
    void space() {
        while (p_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[p_])))
            ++p_;
    }
    bool eat(char c) {
        space();
        if (p_ < t_.size() && t_[p_] == c) {
            ++p_;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!eat(c))
            fail(std::string("expected '") + c + "'");
    }
    std::string string() {
        expect('"');
        std::string out;
        while (p_ < t_.size() && t_[p_] != '"') {
            char c = t_[p_++];
            if (c == '\\') {
                if (p_ >= t_.size())
                    fail("an unfinished escape");
                const char e = t_[p_++];
                switch (e) {
                case 'n': c = '\n'; break;
                case 't': c = '\t'; break;
                case 'r': c = '\r'; break;
                case 'u': {
                    if (p_ + 4 > t_.size())
                        fail("an unfinished \\u escape");
                    c = char(std::stoi(t_.substr(p_, 4), nullptr, 16));
                    p_ += 4;
                    break;
                }
                default: c = e;
                }
            }
            out += c;
        }
        expect('"');
        return out;
    }
    Json value() {
        space();
        if (p_ >= t_.size())
            fail("an unexpected end");
        Json v;
        const char c = t_[p_];
        if (c == '{') {
            v.type = Json::Type::Object;
            ++p_;
            if (eat('}'))
                return v;
            do {
                space();
                std::string k = string();
                expect(':');
                v.o.emplace_back(std::move(k), value());
            } while (eat(','));
            expect('}');
        } else if (c == '[') {
            v.type = Json::Type::Array;
            ++p_;
            if (eat(']'))
                return v;
            do
                v.a.push_back(value());
            while (eat(','));
            expect(']');
        } else if (c == '"') {
            v.type = Json::Type::String;
            v.s = string();
        } else if (t_.compare(p_, 4, "true") == 0 || t_.compare(p_, 5, "false") == 0) {
            v.type = Json::Type::Bool;
            v.b = t_[p_] == 't';
            p_ += v.b ? 4 : 5;
        } else if (t_.compare(p_, 4, "null") == 0) {
            p_ += 4;
        } else {
            v.type = Json::Type::Number;
            char* end = nullptr;
            v.n = std::strtod(t_.c_str() + p_, &end);
            if (end == t_.c_str() + p_)
                fail("a value that is not JSON");
            p_ = std::size_t(end - t_.c_str());
        }
        return v;
    }
};

double toNumber(const Json& v, const std::string& file) {
    if (v.type == Json::Type::Number)
        return v.n;
    if (v.type == Json::Type::String) {
        if (v.s == "NaN")
            return std::numeric_limits<double>::quiet_NaN();
        if (v.s == "Infinity")
            return std::numeric_limits<double>::infinity();
        if (v.s == "-Infinity")
            return -std::numeric_limits<double>::infinity();
    }
    throw std::runtime_error("flexbeam: sweep results " + file + ": a value is not a number");
}

std::uint64_t fromHex(const std::string& s, const std::string& file) {
    try {
        std::size_t used = 0;
        const unsigned long long v = std::stoull(s, &used, 16);
        if (used == s.size())
            return v;
    } catch (const std::exception&) {
    }
    throw std::runtime_error("flexbeam: sweep results " + file + ": digest '" + s +
                             "' is not hexadecimal");
}

} // namespace

void SweepResults::writeJson(const std::string& path) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam: cannot write sweep results to " + path);
    f << "{\n  \"sweep\": " << quoted(sweep) << ",\n  \"case_digest\": " << quoted(hex(caseDigest))
      << ",\n  \"program_digest\": " << quoted(hex(programDigest))
      << ",\n  \"total_cases\": " << totalCases << ",\n  \"shard\": " << quoted(shard.text())
      << ",\n  \"merged_shards\": " << mergedShards << ",\n  \"wall_s\": " << number(wallSeconds)
      << ",\n  \"completed\": " << completed() << ", \"diverged\": " << diverged()
      << ", \"failed\": " << failed() << ",\n  \"records\": [";
    for (std::size_t i = 0; i < records.size(); ++i) {
        const SweepRecord& r = records[i];
        f << (i ? ",\n" : "\n") << "    {\"index\": " << r.index << ", \"name\": "
          << quoted(r.input.name) << ", \"inputs\": {";
        for (std::size_t k = 0; k < r.input.inputs.size(); ++k)
            f << (k ? ", " : "") << quoted(r.input.inputs[k].first) << ": "
              << quoted(r.input.inputs[k].second);
        f << "}, \"status\": \"" << statusName(r.status) << "\", \"message\": "
          << quoted(r.message) << ", \"wall_s\": " << number(r.wallSeconds) << ", \"values\": {";
        for (std::size_t k = 0; k < r.values.size(); ++k)
            f << (k ? ", " : "") << quoted(r.values[k].first) << ": "
              << number(r.values[k].second);
        f << "}}";
    }
    f << "\n  ]\n}\n";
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
        throw std::runtime_error("flexbeam: sweep results " + path + ": cannot open the file");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const Json doc = Parser(text, path).parse();
    if (doc.type != Json::Type::Object)
        throw std::runtime_error("flexbeam: sweep results " + path + ": not a JSON object");
    SweepResults r;
    r.sweep = doc.at("sweep", path).s;
    r.caseDigest = fromHex(doc.at("case_digest", path).s, path);
    r.programDigest = fromHex(doc.at("program_digest", path).s, path);
    r.totalCases = int(toNumber(doc.at("total_cases", path), path));
    r.shard = SweepShard::parse(doc.at("shard", path).s);
    r.mergedShards = int(toNumber(doc.at("merged_shards", path), path));
    r.wallSeconds = toNumber(doc.at("wall_s", path), path);
    for (const Json& j : doc.at("records", path).a) {
        SweepRecord rec;
        rec.index = int(toNumber(j.at("index", path), path));
        rec.input.name = j.at("name", path).s;
        for (const auto& [k, v] : j.at("inputs", path).o)
            rec.input.inputs.emplace_back(k, v.s);
        const std::string st = j.at("status", path).s;
        rec.status = st == "completed"  ? SweepRecord::Status::Completed
                     : st == "diverged" ? SweepRecord::Status::Diverged
                     : st == "failed"
                         ? SweepRecord::Status::Failed
                         : throw std::runtime_error("flexbeam: sweep results " + path +
                                                    ": unknown status '" + st + "'");
        rec.message = j.at("message", path).s;
        rec.wallSeconds = toNumber(j.at("wall_s", path), path);
        for (const auto& [k, v] : j.at("values", path).o)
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
