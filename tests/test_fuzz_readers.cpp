// The readers of user files, fuzzed deterministically: a section table (CSV,
// SectionProfile::parseCsv / fromCsv), a sweep's results and a shard of it
// (JSON, SweepResults::parseJson / readJson, Sweep::merge). Valid seeds (the
// shipped blade table, results and a shard written by the library) are cut
// at every length, have bytes flipped and replaced, numbers and strings
// swapped for huge, denormal, non-finite and malformed ones, their encoding
// changed (UTF-16 with and without a byte-order mark, UTF-8's mark, Latin-1
// bytes, NULs, invalid UTF-8), lines removed, repeated and made very long.
// Every case must be read or refused with the reader's own exception type
// (std::invalid_argument for a table, std::runtime_error for sweep files)
// whose message names the file and a line within the text ("line N", N at
// most one past the last line), is printable and not huge -- never another
// exception, a crash or a hang (each case is timed). The generator is a
// fixed-seed mt19937_64, so every run tries the same cases; the count is
// printed. Under tests/sanitize.sh the same cases run with ASan and UBSan.

#include "flexbeam/flexbeam.h"
#include "flexbeam/model/detail/Format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <typeinfo>
#include <unistd.h>
#include <vector>

using namespace flexbeam;
using namespace std::string_literals;

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string tempDir(const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() /
                   ("flexbeam_fuzz_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
}

// One mutated text and what was done to it (for a failure's message).
struct Case {
    std::string what;
    std::string text;
};

// Texts that stand in for a number or a string of a seed.
const std::vector<std::string> kOddTokens = {"1e308",
                                             "1e309",
                                             "-1e400",
                                             "1e-400",
                                             "4.9e-324",
                                             "2.2250738585072014e-308",
                                             "2.225073858507201e-308",
                                             "1.7976931348623157e308",
                                             "1.7976931348623159e308",
                                             "NaN",
                                             "nan",
                                             "-nan",
                                             "inf",
                                             "-inf",
                                             "Infinity",
                                             "-Infinity",
                                             "0x1p3",
                                             "0x",
                                             "1e",
                                             "1e+",
                                             "-",
                                             "+",
                                             ".",
                                             "..1",
                                             "1..2",
                                             "1,5",
                                             "",
                                             " ",
                                             "0",
                                             "-0",
                                             "-1",
                                             "1.5",
                                             "2147483647",
                                             "2147483648",
                                             "-2147483649",
                                             "18446744073709551615",
                                             "18446744073709551616",
                                             "99999999999999999999999999999999999999",
                                             "\"3\"",
                                             "\"\"",
                                             "\"NaN\"",
                                             "null",
                                             "true",
                                             "[]",
                                             "{}",
                                             "[1,2]",
                                             "{\"a\":1}",
                                             "\"\\u0000\"",
                                             "\"\\ud800\"",
                                             "\"\xff\xfe\"",
                                             "\"\xc3\xa9\"",
                                             "\xe9",
                                             "\xb2",
                                             "\xef\xbb\xbf"
                                             "1",
                                             std::string("1\0"
                                                         "2",
                                                         3),
                                             std::string(5000, '9'),
                                             "1" + std::string(400, '0'),
                                             "0." + std::string(400, '0') + "1"};

// The mutations of @p seed, deterministic for a given @p rng state.
std::vector<Case> mutations(const std::string& seed, std::mt19937_64& rng) {
    std::vector<Case> out;
    auto add = [&out](std::string what, std::string text) {
        out.push_back({std::move(what), std::move(text)});
    };
    auto below = [&rng](std::size_t n) { return n == 0 ? 0 : std::size_t(rng() % n); };
    const std::size_t n = seed.size();
    add("the seed", seed);
    add("an empty file", "");
    add("one newline", "\n");
    add("a lone carriage return", "\r");
    add("only UTF-8's byte-order mark", "\xEF\xBB\xBF");
    // Truncations at every length (every 3rd beyond 2 000 bytes).
    for (std::size_t k = 0; k < n; k += (k < 2000 ? 1 : 3))
        add("cut to " + std::to_string(k) + " bytes", seed.substr(0, k));
    // Single bit flips and bytes replaced at random positions.
    for (int k = 0; k < 1500; ++k) {
        std::string t = seed;
        const std::size_t at = below(n);
        const int bit = int(rng() % 8);
        t[at] = char(static_cast<unsigned char>(t[at]) ^ (1u << bit));
        add("bit " + std::to_string(bit) + " of byte " + std::to_string(at) + " flipped",
            std::move(t));
    }
    for (int k = 0; k < 1500; ++k) {
        std::string t = seed;
        const int count = 1 + int(rng() % 4);
        for (int j = 0; j < count; ++j)
            t[below(n)] = char(rng() % 256);
        add(std::to_string(count) + " random bytes replaced", std::move(t));
    }
    // Every number and every quoted string of the seed replaced by each odd
    // token (the tokens found by a regular expression).
    static const std::regex token(R"([-+]?[0-9][0-9.eE+-]*|"[^"\n]*")");
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    for (auto it = std::sregex_iterator(seed.begin(), seed.end(), token);
         it != std::sregex_iterator(); ++it)
        spans.emplace_back(std::size_t(it->position()), std::size_t(it->length()));
    // At most 60 tokens (evenly spaced over the seed) times every odd token.
    const std::size_t stride = std::max<std::size_t>(1, spans.size() / 60);
    for (std::size_t s = 0; s < spans.size(); s += stride)
        for (const std::string& odd : kOddTokens) {
            std::string t = seed;
            t.replace(spans[s].first, spans[s].second, odd);
            add("token at byte " + std::to_string(spans[s].first) + " replaced by '" +
                    detail::quoteText(odd, 20) + "'",
                std::move(t));
        }
    // Encodings.
    auto utf16 = [&seed](bool little, bool bom) {
        std::string t = bom ? (little ? "\xFF\xFE" : "\xFE\xFF") : "";
        for (char c : seed) {
            if (little) {
                t += c;
                t += '\0';
            } else {
                t += '\0';
                t += c;
            }
        }
        return t;
    };
    add("UTF-16LE with a byte-order mark", utf16(true, true));
    add("UTF-16BE with a byte-order mark", utf16(false, true));
    add("UTF-16LE without a byte-order mark", utf16(true, false));
    add("UTF-16BE without a byte-order mark", utf16(false, false));
    add("UTF-8's byte-order mark first", "\xEF\xBB\xBF" + seed);
    add("UTF-32LE's byte-order mark first", std::string("\xFF\xFE\0\0", 4) + seed);
    for (const char* bytes :
         {"\xB2", "\xE9", "\xC0\xAF", "\xFF", "\xED\xA0\x80", "\x80", "\x1B[31m", "\x7F"})
        for (int k = 0; k < 25; ++k) {
            std::string t = seed;
            t.insert(below(n + 1), bytes);
            add("'" + detail::quoteText(bytes) + "' inserted", std::move(t));
        }
    for (int k = 0; k < 60; ++k) {
        std::string t = seed;
        t.insert(below(n + 1), 1, '\0');
        add("a NUL inserted", std::move(t));
    }
    // Line endings and lines.
    {
        std::string crlf, cr;
        for (char c : seed) {
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
            cr += c == '\n' ? '\r' : c;
        }
        add("CRLF line ends", crlf);
        add("CR line ends", cr);
    }
    std::vector<std::string> lines;
    {
        std::size_t a = 0;
        while (a <= n) {
            const std::size_t e = seed.find('\n', a);
            lines.push_back(
                seed.substr(a, e == std::string::npos ? std::string::npos : e - a));
            if (e == std::string::npos)
                break;
            a = e + 1;
        }
    }
    auto joined = [](const std::vector<std::string>& ls) {
        std::string t;
        for (std::size_t i = 0; i < ls.size(); ++i)
            t += ls[i] + (i + 1 < ls.size() ? "\n" : "");
        return t;
    };
    const std::size_t lineStride = std::max<std::size_t>(1, lines.size() / 80);
    for (std::size_t i = 0; i < lines.size(); i += lineStride) {
        std::vector<std::string> ls = lines;
        ls.erase(ls.begin() + long(i));
        add("line " + std::to_string(i + 1) + " removed", joined(ls));
        ls = lines;
        ls.insert(ls.begin() + long(i), lines[i]);
        add("line " + std::to_string(i + 1) + " repeated", joined(ls));
        ls = lines;
        ls[i] += std::string(200000, '7');
        add("line " + std::to_string(i + 1) + " made 200 000 bytes longer", joined(ls));
    }
    for (int k = 0; k < 40; ++k) {
        std::vector<std::string> ls = lines;
        std::swap(ls[below(ls.size())], ls[below(ls.size())]);
        add("two lines swapped", joined(ls));
    }
    // Very long lines and deep nesting of their own.
    add("a line of 2 MB of digits", std::string(2000000, '1'));
    add("a line of 100 000 commas",
        seed.substr(0, seed.find('\n') + 1) + std::string(100000, ','));
    add("100 000 opening brackets", std::string(100000, '['));
    add("100 000 opening braces", std::string(100000, '{'));
    add("a string of 1 MB", "\"" + std::string(1000000, 'a') + "\"");
    add("100 000 empty lines", std::string(100000, '\n'));
    add("the seed twice", seed + seed);
    return out;
}

// The largest line number a message may name: one past the text's last line
// (a last line without a line end counts).
int linesIn(const std::string& text) {
    int lines = 0;
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n' ||
            (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')))
            ++lines;
    if (!text.empty() && text.back() != '\n' && text.back() != '\r')
        ++lines;
    return lines + 1;
}

struct Tally {
    int cases = 0, accepted = 0, refused = 0;
    double slowest = 0;
    std::string slowestCase;
};

// Runs @p read on every case; @p Expected is the reader's exception type.
// @p needsLine: the message must name a line of the text.
template <class Expected>
void fuzz(const std::string& reader, const std::vector<Case>& cases,
          const std::string& name, const std::function<void(const std::string&)>& read,
          bool needsLine, Tally& tally) {
    static const std::regex lineNumber(R"( line ([0-9]+))");
    for (const Case& c : cases) {
        ++tally.cases;
        const auto t0 = std::chrono::steady_clock::now();
        std::string failure;
        try {
            read(c.text);
            ++tally.accepted;
        } catch (const std::exception& e) {
            ++tally.refused;
            const std::string msg = e.what();
            std::smatch m;
            if (typeid(e) != typeid(Expected))
                failure = std::string("threw ") + typeid(e).name() +
                          " (not the reader's " + typeid(Expected).name() + "): " + msg;
            else if (msg.find(name) == std::string::npos)
                failure = "the message does not name the file " + name + ": " + msg;
            else if (needsLine && !std::regex_search(msg, m, lineNumber))
                failure = "the message names no line: " + msg;
            else if (needsLine && (std::stol(m[1].str()) < 1 ||
                                   std::stol(m[1].str()) > linesIn(c.text)))
                failure = "the message names line " + m[1].str() + " of a text of " +
                          std::to_string(linesIn(c.text) - 1) + " lines: " + msg;
            else if (msg.size() > 2000)
                failure = "a message of " + std::to_string(msg.size()) + " bytes";
            else if (std::any_of(msg.begin(), msg.end(), [](char ch) {
                         return static_cast<unsigned char>(ch) < 0x20 ||
                                static_cast<unsigned char>(ch) >= 0x7f;
                     }))
                failure =
                    "the message has unprintable bytes: " + detail::quoteText(msg, 2000);
        } catch (...) {
            ++tally.refused;
            failure = "threw something that is not a std::exception";
        }
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (s > tally.slowest) {
            tally.slowest = s;
            tally.slowestCase = reader + ": " + c.what;
        }
        // A hang shows as a case far slower than the others (the largest
        // texts, 2 MB, take milliseconds in Release).
        if (s > 5.0)
            failure += (failure.empty() ? "" : "; ") + std::string("took ") +
                       std::to_string(s) + " s";
        EXPECT_TRUE(failure.empty()) << reader << ", " << c.what << ": " << failure;
    }
}

void report(const std::string& what, const Tally& t) {
    std::cout << "[ fuzzed   ] " << what << ": " << t.cases << " cases tried, "
              << t.accepted << " read, " << t.refused
              << " refused with a located message; slowest " << t.slowest << " s ("
              << t.slowestCase << ")" << std::endl;
    ::testing::Test::RecordProperty("cases_tried", t.cases);
}

// A sweep's results as writeJson() writes them: statuses, non-finite values,
// a message with quotes, a newline and non-ASCII text.
SweepResults sampleResults(SweepShard shard, int total) {
    SweepResults r;
    r.sweep = "demo \"sweep\"";
    r.caseDigest = 0x0123456789abcdefULL;
    r.programDigest = 0xfedcba9876543210ULL;
    r.totalCases = total;
    r.shard = shard;
    r.wallSeconds = 12.5;
    for (int i = 0; i < total; ++i) {
        if (!shard.holds(i))
            continue;
        SweepRecord rec;
        rec.index = i;
        rec.input.name = "case" + std::to_string(i);
        rec.input.inputs = {{"EI_scale", std::to_string(0.7 + 0.1 * i)},
                            {"model", "TLM"}};
        rec.status = i % 3 == 0   ? SweepRecord::Status::Completed
                     : i % 3 == 1 ? SweepRecord::Status::Diverged
                                  : SweepRecord::Status::Failed;
        rec.message = i % 3 == 2 ? "flexbeam: \"bad\"\nsection: \xc3\xa9" : "";
        rec.wallSeconds = 0.25 * i;
        rec.values = {{"tip_m", 1e-3 * i},
                      {"energy_J", i == 1 ? std::nan("") : 1.0 / (i + 1)},
                      {"peak", i == 2 ? HUGE_VAL : -4.9e-324}};
        r.records.push_back(rec);
    }
    return r;
}

} // namespace

TEST(FuzzReaders, SectionTablesAreReadOrRefusedWithTheFileAndLine) {
    std::mt19937_64 rng(20261222);
    Tally tally;
    const std::string name = "fuzzed_blade.csv";
    for (const std::string& seed :
         {readFile(FLEXBEAM_SOURCE_DIR "/examples/data/blade.csv"),
          std::string(
              "x [m], rho [kg/m], EIz [N m^2]\n0, 1, 1\n0.5, 1, 1\n0.5, 2, 3 # step\n"
              "1, 2, 3\n")}) {
        ASSERT_NO_THROW({
            std::istringstream in(seed);
            SectionProfile::parseCsv(in, name);
        }) << "the seed itself must be readable";
        fuzz<std::invalid_argument>(
            "section table", mutations(seed, rng), name,
            [&name](const std::string& text) {
                std::istringstream in(text);
                const SectionProfile p = SectionProfile::parseCsv(in, name);
                // What is read is a table the model can use: finite stations.
                if (!std::isfinite(p.span()) || p.span() <= 0)
                    throw std::logic_error("accepted a table of span " +
                                           std::to_string(p.span()));
            },
            true, tally);
    }
    // Through the file, as users call it: the path is named.
    const std::string dir = tempDir("csv");
    const std::string path = dir + "/" + name;
    std::vector<Case> some =
        mutations(readFile(FLEXBEAM_SOURCE_DIR "/examples/data/blade.csv"), rng);
    some.resize(std::min<std::size_t>(some.size(), 300));
    fuzz<std::invalid_argument>(
        "section table file", some, path,
        [&path](const std::string& text) {
            writeFile(path, text);
            SectionProfile::fromCsv(path);
        },
        true, tally);
    std::filesystem::remove_all(dir);
    report("section tables (CSV)", tally);
}

TEST(FuzzReaders, SweepResultsAndShardsAreReadOrRefusedWithTheFileAndLine) {
    std::mt19937_64 rng(7);
    Tally tally;
    const std::string dir = tempDir("json");
    // A whole sweep's results, fuzzed in memory.
    sampleResults({0, 1}, 6).writeJson(dir + "/results.json");
    const std::string results = readFile(dir + "/results.json");
    const std::string name = "fuzzed_results.json";
    ASSERT_NO_THROW(SweepResults::parseJson(results, name));
    fuzz<std::runtime_error>(
        "sweep results", mutations(results, rng), name,
        [&name](const std::string& text) { SweepResults::parseJson(text, name); }, true,
        tally);
    // Shard 1/3 of 7 cases, fuzzed as a file merged with valid shards 0/3
    // and 2/3: the merge reads or refuses it, naming a file.
    const std::string s0 = dir + "/shard0.json", s1 = dir + "/shard1.json",
                      s2 = dir + "/shard2.json";
    sampleResults({0, 3}, 7).writeJson(s0);
    sampleResults({1, 3}, 7).writeJson(s1);
    sampleResults({2, 3}, 7).writeJson(s2);
    const std::string shard = readFile(s1);
    ASSERT_EQ(Sweep::merge({s0, s1, s2}).records.size(), 7u);
    std::vector<Case> cases = mutations(shard, rng);
    // The merge reads three files per case: a third of the cases suffice.
    std::vector<Case> some;
    for (std::size_t i = 0; i < cases.size(); i += 3)
        some.push_back(std::move(cases[i]));
    Tally merged;
    fuzz<std::runtime_error>(
        "shard merge", some, "shard",
        [&](const std::string& text) {
            writeFile(s1, text);
            try {
                SweepResults::readJson(s1);
            } catch (const std::runtime_error& e) {
                // The reader's refusal names this file and a line.
                const std::string msg = e.what();
                if (msg.find(s1) == std::string::npos ||
                    msg.find(" line ") == std::string::npos)
                    throw std::logic_error("readJson's message: " + msg);
            }
            Sweep::merge({s0, s1, s2});
        },
        false, merged);
    std::filesystem::remove_all(dir);
    report("sweep results (JSON)", tally);
    report("shards merged (JSON)", merged);
}

namespace {

template <class E, class F> std::string refusal(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "(not refused)";
}

std::string csvRefusal(const std::string& text) {
    return refusal<std::invalid_argument>([&] {
        std::istringstream in(text);
        SectionProfile::parseCsv(in, "t.csv");
    });
}

} // namespace

// @p text holds @p part (the text shown if not).
#define EXPECT_CONTAINS(text, part)                                                      \
    do {                                                                                 \
        const std::string text_ = (text);                                                \
        EXPECT_NE(text_.find(part), std::string::npos) << text_;                         \
    } while (0)

// What the fuzzing found, case by case, with the messages now given.
TEST(FuzzReaders, SectionTableFindingsAreRefusedWithTheLineAndTheRule) {
    const std::string head = "x [m], rho [kg/m], EIz [N m^2]\n";
    // A denormal or underflowing number was "not a finite number"; now the rule.
    EXPECT_CONTAINS(
        csvRefusal(head + "0, 1, 1\n1, 4.9e-324, 1\n"),
        "t.csv line 3: column 2 (rho [kg/m]): '4.9e-324' is out of the range");
    EXPECT_CONTAINS(csvRefusal(head + "0, 1, 1\n1, 1, 1e-400\n"), "line 3: column 3");
    EXPECT_CONTAINS(csvRefusal(head + "0, 1, 1\n1, 1, 1e309\n"), "out of the range");
    // A NUL cut the message short; a UTF-16 file was "not a known column".
    EXPECT_CONTAINS(csvRefusal(head + "0, 1, 1\n1, 1\0, 1\n"s),
                    "line 3: byte 5 is a NUL");
    EXPECT_CONTAINS(csvRefusal("\xFF\xFEx\0 \0[\0m\0]\0"s),
                    "line 1: the file begins with a UTF-16");
    // Latin-1 bytes are shown escaped, not raw.
    EXPECT_CONTAINS(csvRefusal("x [m], rho [kg/m], EIz [N m\xB2]\n"), "[N m\\xb2]");
    // The table's rules name the line: the first station, a triple station,
    // a step at the tip; the end of the file is the line after the last.
    EXPECT_CONTAINS(csvRefusal(head + "0.5, 1, 1\n1, 1, 1\n"),
                    "line 2: column 1 (x [m]): the first");
    EXPECT_CONTAINS(csvRefusal(head + "0, 1, 1\n1, 1, 1\n1, 1, 1\n1, 1, 1\n"), "line 5:");
    EXPECT_CONTAINS(csvRefusal(head + "0, 1, 1\n1, 1, 1\n1, 2, 2\n"),
                    "line 4: x = 1 m is the last");
    EXPECT_CONTAINS(csvRefusal(head + "0, 1, 1\n"),
                    "line 3: the end of the file after one row");
    // UTF-8's byte-order mark and CR or CRLF line ends are read.
    for (const std::string& t :
         {"\xEF\xBB\xBF" + head + "0, 1, 1\n1, 1, 1\n",
          "x [m], rho [kg/m], EIz [N m^2]\r0, 1, 1\r1, 1, 1\r"s,
          "x [m], rho [kg/m], EIz [N m^2]\r\n0, 1, 1\r\n1, 1, 1\r\n"s}) {
        std::istringstream in(t);
        EXPECT_EQ(SectionProfile::parseCsv(in, "t.csv").span(), 1.0);
    }
}

TEST(FuzzReaders, SweepFileFindingsAreRefusedWithTheLineAndWhatWasExpected) {
    SweepResults r = sampleResults({0, 1}, 3);
    const std::string dir = tempDir("findings");
    r.writeJson(dir + "/r.json");
    const std::string good = readFile(dir + "/r.json");
    auto refused = [](const std::string& text) {
        return refusal<std::runtime_error>(
            [&] { SweepResults::parseJson(text, "r.json"); });
    };
    auto with = [&good](const std::string& from, const std::string& to) {
        std::string t = good;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return t.replace(at, from.size(), to);
    };
    // nlohmann's out_of_range escaped for a number beyond a double.
    EXPECT_CONTAINS(refused(with("\"wall_s\": 12.5", "\"wall_s\": 1e309")),
                    "r.json line 8 column 17: not a results file: expected JSON (number "
                    "overflow parsing '1e309')");
    // SweepShard's std::invalid_argument escaped, without the file.
    EXPECT_CONTAINS(refused(with("\"0/1\"", "\"7/3\"")),
                    "r.json line 6: field 'shard': flexbeam: shard '7/3'");
    // A count or an index was cast to int: 1.5 read as 1, 1e300 undefined.
    EXPECT_CONTAINS(
        refused(with("\"total_cases\": 3", "\"total_cases\": 1.5")),
        "line 5: field 'total_cases': expected a whole number in [0, 2147483647], "
        "found 1.5");
    EXPECT_CONTAINS(refused(with("\"index\": 1", "\"index\": 1e300")),
                    "records[1].index");
    // A digest of "-1" or " 12" was read by stoull.
    EXPECT_CONTAINS(refused(with("\"0123456789abcdef\"", "\"-1\"")),
                    "line 3: field 'case_digest'");
    // Missing fields and wrong types name the line of the enclosing object.
    EXPECT_CONTAINS(refused(with("\"status\": \"failed\"", "\"stat\": \"failed\"")),
                    "no field 'records[2].status'");
    EXPECT_CONTAINS(refused(with("\"model\": \"TLM\"", "\"model\": 3")),
                    "field 'records[0].inputs.model': expected a string, found number");
    // Deep nesting: refused at its line, without paths of quadratic size.
    EXPECT_CONTAINS(refused(std::string(100000, '[')),
                    "r.json line 1: not a results file: objects "
                    "and lists nested deeper than 64");
    // A merge of a shard claiming 2 000 000 000 cases or shards allocated
    // vectors of that size; now the first missing one is named.
    SweepResults big = sampleResults({0, 1}, 3);
    big.totalCases = 2000000000;
    big.writeJson(dir + "/big.json");
    EXPECT_CONTAINS(
        refusal<std::runtime_error>([&] { Sweep::merge({dir + "/big.json"}); }),
        "case 3 is missing");
    SweepResults many = sampleResults({5, 2000000000}, 3);
    many.writeJson(dir + "/many.json");
    EXPECT_CONTAINS(
        refusal<std::runtime_error>([&] { Sweep::merge({dir + "/many.json"}); }),
        "shard 0/2000000000 is missing");
    std::filesystem::remove_all(dir);
}
