// Sweep result files (Sweep.h): JSON through nlohmann-json, written and read
// back exactly (every double round trips), CSV, and the merge of shard files
// with its refusals.

#include "flexbeam/runs/Sweep.h"

#include "flexbeam/model/detail/Format.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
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

// Reads a JSON text through nlohmann-json's SAX interface into a document and
// notes where every object field and array element begins (its line), so that
// a reader's message can name the line of what it refuses. The parser reads
// the text through a CountingIterator; a key's event comes right after its
// closing quote and an object's or array's right after its bracket, so the
// bytes read so far end on the line of the key or the bracket.
class LocatingReader {
public:
    LocatingReader(std::string text, std::string file)
        : text_(std::move(text)), file_(std::move(file)), read_(text_.data()) {}

    /** Parses the text (throws std::runtime_error naming the file, the line
    and column and what the parser expected). */
    Json parse() {
        Json doc;
        Sax sax(*this, doc);
        const CountingIterator first{text_.data(), &read_},
            last{text_.data() + text_.size(), &read_};
        Json::sax_parse(first, last, &sax);
        return doc;
    }

    /** The line of the field or element at @p path ("records[2].values"), or of
    the nearest enclosing one that exists. */
    int lineOf(std::string path) const {
        for (;;) {
            const auto it = lines_.find(path);
            if (it != lines_.end())
                return it->second;
            const auto cut = path.find_last_of(".[");
            if (cut == std::string::npos || cut == 0)
                return 1;
            path.erase(cut);
        }
    }
    const std::string& file() const { return file_; }

    [[noreturn]] void refuse(const std::string& path, const std::string& what) const {
        throw std::runtime_error("flexbeam: sweep results " + file_ + " line " +
                                 std::to_string(lineOf(path)) + ": " + what);
    }

private:
    struct CountingIterator {
        using iterator_category = std::input_iterator_tag;
        using value_type = char;
        using difference_type = std::ptrdiff_t;
        using pointer = const char*;
        using reference = const char&;
        const char* p;
        const char** read; // how far the parser has read, shared
        reference operator*() const { return *p; }
        CountingIterator& operator++() {
            *read = ++p;
            return *this;
        }
        CountingIterator operator++(int) {
            CountingIterator old = *this;
            ++*this;
            return old;
        }
        bool operator==(const CountingIterator& o) const { return p == o.p; }
        bool operator!=(const CountingIterator& o) const { return p != o.p; }
    };

    // Forwards every event to nlohmann's own document builder, noting paths
    // and lines on the way.
    struct Sax {
        using number_integer_t = Json::number_integer_t;
        using number_unsigned_t = Json::number_unsigned_t;
        using number_float_t = Json::number_float_t;
        using string_t = Json::string_t;
        using binary_t = Json::binary_t;
        struct Level {
            std::string path;
            bool array;
            long long next;  // an array's next element index
            std::string key; // an object's current key
        };
        LocatingReader& r;
        nlohmann::detail::json_sax_dom_parser<Json> dom;
        std::vector<Level> levels;
        Sax(LocatingReader& reader, Json& doc) : r(reader), dom(doc, true) {}

        // The path of the value that begins now.
        std::string here() {
            if (levels.empty())
                return "";
            Level& l = levels.back();
            if (l.array) {
                std::string p = l.path + "[" + std::to_string(l.next++) + "]";
                r.lines_.emplace(p, r.currentLine());
                return p;
            }
            return l.path.empty() ? l.key : l.path + "." + l.key;
        }
        bool null() {
            here();
            return dom.null();
        }
        bool boolean(bool v) {
            here();
            return dom.boolean(v);
        }
        bool number_integer(number_integer_t v) {
            here();
            return dom.number_integer(v);
        }
        bool number_unsigned(number_unsigned_t v) {
            here();
            return dom.number_unsigned(v);
        }
        bool number_float(number_float_t v, const string_t& s) {
            here();
            return dom.number_float(v, s);
        }
        bool string(string_t& v) {
            here();
            return dom.string(v);
        }
        bool binary(binary_t& v) {
            here();
            return dom.binary(v);
        }
        // A results file nests four levels deep (the document, its records,
        // a record, its values); far deeper nesting is refused before its
        // paths (each as long as its depth) add up.
        static constexpr std::size_t kMaxDepth = 64;
        void deeper() {
            if (levels.size() >= kMaxDepth)
                throw std::runtime_error(
                    "flexbeam: sweep results " + r.file_ + " line " +
                    std::to_string(r.currentLine()) +
                    ": not a results file: objects and " + "lists nested deeper than " +
                    std::to_string(kMaxDepth) + " levels (expected at most 4)");
        }
        bool start_object(std::size_t n) {
            deeper();
            levels.push_back({here(), false, 0, ""});
            return dom.start_object(n);
        }
        bool key(string_t& k) {
            Level& l = levels.back();
            l.key = k;
            r.lines_.emplace(l.path.empty() ? k : l.path + "." + k, r.currentLine());
            return dom.key(k);
        }
        bool end_object() {
            levels.pop_back();
            return dom.end_object();
        }
        bool start_array(std::size_t n) {
            deeper();
            levels.push_back({here(), true, 0, ""});
            return dom.start_array(n);
        }
        bool end_array() {
            levels.pop_back();
            return dom.end_array();
        }
        bool parse_error(std::size_t position, const std::string& /*token*/,
                         const nlohmann::detail::exception& e) {
            // nlohmann's message ("syntax error while parsing value - invalid
            // literal; last read: ...; expected ...") with the line of the byte
            // where it stopped.
            const std::size_t at = std::min(position, r.text_.size());
            std::size_t line = 1, column = 1;
            for (std::size_t i = 0; i + 1 < at; ++i) {
                if (r.text_[i] == '\n') {
                    ++line;
                    column = 1;
                } else {
                    ++column;
                }
            }
            // nlohmann's text without its "[json.exception.parse_error.101]
            // parse error at line 1, column 2: " prefix (given here).
            std::string what = e.what();
            const auto tag = what.find("] ");
            if (what.compare(0, 1, "[") == 0 && tag != std::string::npos)
                what.erase(0, tag + 2);
            if (what.compare(0, 14, "parse error at") == 0 &&
                what.find(": ") != std::string::npos)
                what.erase(0, what.find(": ") + 2);
            throw std::runtime_error("flexbeam: sweep results " + r.file_ + " line " +
                                     std::to_string(line) + " column " +
                                     std::to_string(column) +
                                     ": not a results file: expected JSON (" +
                                     detail::quoteText(what, 200) + ")");
        }
    };

    int currentLine() {
        for (; counted_ < read_; ++counted_)
            if (*counted_ == '\n')
                ++line_;
        return line_;
    }

    std::string text_, file_;
    const char* read_;
    const char* counted_ = text_.data();
    int line_ = 1;
    std::map<std::string, int> lines_;
};

// The field @p key of the object @p object at @p path.
const Json& field(const LocatingReader& r, const Json& object, const std::string& path,
                  const std::string& key) {
    const std::string at = path.empty() ? key : path + "." + key;
    if (!object.is_object())
        r.refuse(path,
                 "not a results file: expected " +
                     (path.empty() ? std::string("the document") : "'" + path + "'") +
                     " to be an object holding '" + key + "', found " +
                     object.type_name());
    const auto it = object.find(key);
    if (it == object.end())
        r.refuse(path, "no field '" + at + "'");
    return *it;
}

std::string text(const LocatingReader& r, const Json& v, const std::string& path) {
    if (!v.is_string())
        r.refuse(path, "field '" + detail::quoteText(path, 200) +
                           "': expected a string, found " + v.type_name());
    return v.get<std::string>();
}

// A number as writeJson() writes it: a JSON number or "NaN", "Infinity",
// "-Infinity".
double toNumber(const LocatingReader& r, const Json& v, const std::string& path) {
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
        r.refuse(path, "field '" + detail::quoteText(path, 200) +
                           "': expected a number (or \"NaN\", \"Infinity\", "
                           "\"-Infinity\"), found the string '" +
                           detail::quoteText(s) + "'");
    }
    r.refuse(path, "field '" + detail::quoteText(path, 200) +
                       "': expected a number, found " + std::string(v.type_name()));
}

// A whole number in [0, INT_MAX] (a count or a case index).
int wholeNumber(const LocatingReader& r, const Json& v, const std::string& path) {
    const int most = std::numeric_limits<int>::max();
    if (v.is_number_unsigned() && v.get<std::uint64_t>() <= std::uint64_t(most))
        return int(v.get<std::uint64_t>());
    if (v.is_number_integer() && v.get<std::int64_t>() >= 0 &&
        v.get<std::int64_t>() <= most)
        return int(v.get<std::int64_t>());
    if (v.is_number_float() && v.get<double>() >= 0 && v.get<double>() <= most &&
        std::floor(v.get<double>()) == v.get<double>())
        return int(v.get<double>());
    r.refuse(path, "field '" + detail::quoteText(path, 200) +
                       "': expected a whole number in [0, " + std::to_string(most) +
                       "], found " +
                       (v.is_number() ? detail::formatNumber(v.get<double>(), 17)
                                      : std::string(v.type_name())));
}

// A digest as writeJson() writes it: hexadecimal digits, at most 16.
std::uint64_t fromHex(const LocatingReader& r, const std::string& s,
                      const std::string& path) {
    const bool hexDigits =
        !s.empty() && s.size() <= 16 &&
        s.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
    if (!hexDigits)
        r.refuse(path, "field '" + detail::quoteText(path, 200) + "': digest '" +
                           detail::quoteText(s) +
                           "' is not hexadecimal (expected 1 to 16 hexadecimal digits)");
    return std::stoull(s, nullptr, 16);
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
    std::ifstream in(path, std::ios::binary);
    if (!in)
        refuseFile(path, "cannot open the file");
    std::string all{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad())
        refuseFile(path, "the file could not be read");
    return parseJson(all, path);
}

SweepResults SweepResults::parseJson(const std::string& json, const std::string& name) {
    LocatingReader r(json, name);
    const Json doc = r.parse();
    if (!doc.is_object())
        r.refuse("", std::string("not a results file: expected a JSON object, found ") +
                         doc.type_name());
    SweepResults res;
    res.sweep = text(r, field(r, doc, "", "sweep"), "sweep");
    res.caseDigest = fromHex(r, text(r, field(r, doc, "", "case_digest"), "case_digest"),
                             "case_digest");
    res.programDigest =
        fromHex(r, text(r, field(r, doc, "", "program_digest"), "program_digest"),
                "program_digest");
    res.totalCases = wholeNumber(r, field(r, doc, "", "total_cases"), "total_cases");
    const std::string shard = text(r, field(r, doc, "", "shard"), "shard");
    try {
        res.shard = SweepShard::parse(shard);
    } catch (const std::invalid_argument& e) {
        r.refuse("shard", "field 'shard': " + detail::quoteText(e.what(), 200));
    }
    res.mergedShards =
        wholeNumber(r, field(r, doc, "", "merged_shards"), "merged_shards");
    res.wallSeconds = toNumber(r, field(r, doc, "", "wall_s"), "wall_s");
    const Json& records = field(r, doc, "", "records");
    if (!records.is_array())
        r.refuse("records", std::string("field 'records': expected a list, found ") +
                                records.type_name());
    std::size_t i = 0;
    for (const Json& j : records) {
        const std::string at = "records[" + std::to_string(i++) + "]";
        SweepRecord rec;
        rec.index = wholeNumber(r, field(r, j, at, "index"), at + ".index");
        rec.input.name = text(r, field(r, j, at, "name"), at + ".name");
        const Json& inputs = field(r, j, at, "inputs");
        if (!inputs.is_object())
            r.refuse(at + ".inputs", "field '" + at +
                                         ".inputs': expected an object, found " +
                                         inputs.type_name());
        for (const auto& [k, v] : inputs.items())
            rec.input.inputs.emplace_back(k, text(r, v, at + ".inputs." + k));
        const std::string st = text(r, field(r, j, at, "status"), at + ".status");
        if (st == "completed")
            rec.status = SweepRecord::Status::Completed;
        else if (st == "diverged")
            rec.status = SweepRecord::Status::Diverged;
        else if (st == "failed")
            rec.status = SweepRecord::Status::Failed;
        else
            r.refuse(at + ".status", "field '" + at + ".status': unknown status '" +
                                         detail::quoteText(st) +
                                         "' (expected completed, diverged or failed)");
        rec.message = text(r, field(r, j, at, "message"), at + ".message");
        rec.wallSeconds = toNumber(r, field(r, j, at, "wall_s"), at + ".wall_s");
        const Json& values = field(r, j, at, "values");
        if (!values.is_object())
            r.refuse(at + ".values", "field '" + at +
                                         ".values': expected an object, found " +
                                         values.type_name());
        for (const auto& [k, v] : values.items())
            rec.values.emplace_back(k, toNumber(r, v, at + ".values." + k));
        res.records.push_back(std::move(rec));
    }
    return res;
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
    // Keyed by shard and case: the counts come from the files, and a corrupt
    // count must not size an allocation.
    std::map<int, int> fileOfShard;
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
        const auto given = fileOfShard.find(p.shard.index);
        if (given != fileOfShard.end())
            refuse("shard " + p.shard.text() + " is given twice (" +
                   files[std::size_t(given->second)] + " and " + files[i] + ")");
        fileOfShard[p.shard.index] = int(i);
    }
    if (int(fileOfShard.size()) < N) {
        int s = 0;
        while (fileOfShard.count(s))
            ++s;
        refuse("shard " + std::to_string(s) + "/" + std::to_string(N) +
               " is missing (given " + std::to_string(parts.size()) + " of " +
               std::to_string(N) + " shard files)");
    }
    SweepResults m;
    m.sweep = first.sweep;
    m.caseDigest = first.caseDigest;
    m.programDigest = first.programDigest;
    m.totalCases = first.totalCases;
    m.mergedShards = N;
    std::map<int, std::pair<const SweepRecord*, int>> byIndex; // case: record, file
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
            const auto given = byIndex.find(r.index);
            if (given != byIndex.end())
                refuse("case " + std::to_string(r.index) + " ('" + r.input.name +
                       "') is given twice (" + files[std::size_t(given->second.second)] +
                       " and " + files[i] + ")");
            byIndex[r.index] = {&r, int(i)};
        }
    }
    // Every case index in [0, totalCases) is held: the cases, in order.
    int k = 0;
    for (const auto& [index, held] : byIndex) {
        if (index != k)
            break;
        m.records.push_back(*held.first);
        ++k;
    }
    if (k < first.totalCases)
        refuse("case " + std::to_string(k) + " is missing from " +
               files[std::size_t(fileOfShard.at(k % N))] + " (shard " +
               std::to_string(k % N) + "/" + std::to_string(N) + ")");
    return m;
}

} // namespace flexbeam
