// Reading a section table from a CSV file (SectionProfile::fromCsv): the
// header names the columns with their units; every error names the file,
// the line and the column.

#include "flexbeam/model/SectionProfile.h"

#include "flexbeam/model/detail/Format.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

namespace {

enum class Rule { Station, Positive, NonNegative };

struct Column {
    const char* name;
    const char* unit;
    double BeamSection::*field;         // or nullptr: a stress datum / x
    double StressSection::*stressField; // or nullptr
    bool required;
    Rule rule;
};

const Column kColumns[] = {
    {"x", "m", nullptr, nullptr, true, Rule::Station},
    {"rho", "kg/m", &BeamSection::massPerLength, nullptr, true, Rule::Positive},
    {"EIz", "N m^2", &BeamSection::bendingStiffness, nullptr, true, Rule::Positive},
    {"EIy", "N m^2", &BeamSection::outOfPlaneBendingStiffness, nullptr, false,
     Rule::Positive},
    {"EA", "N", &BeamSection::axialStiffness, nullptr, false, Rule::NonNegative},
    {"GJ", "N m^2", &BeamSection::torsionalStiffness, nullptr, false, Rule::NonNegative},
    {"rhoIp", "kg m", &BeamSection::polarInertiaPerLength, nullptr, false,
     Rule::NonNegative},
    {"rhoIy", "kg m", &BeamSection::rotaryInertiaY, nullptr, false, Rule::NonNegative},
    {"rhoIz", "kg m", &BeamSection::rotaryInertiaZ, nullptr, false, Rule::NonNegative},
    {"A", "m^2", nullptr, &StressSection::area, false, Rule::Positive},
    {"Wz", "m^3", nullptr, &StressSection::sectionModulusZ, false, Rule::Positive},
    {"Wy", "m^3", nullptr, &StressSection::sectionModulusY, false, Rule::Positive},
};

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos)
        return "";
    const auto b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

// Collapses runs of blanks to one space.
std::string normalizeUnit(const std::string& u) {
    std::string out;
    for (char c : trim(u)) {
        if (c == ' ' || c == '\t') {
            if (!out.empty() && out.back() != ' ')
                out += ' ';
        } else {
            out += c;
        }
    }
    return out;
}

std::vector<std::string> splitCommas(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream is(line);
    while (std::getline(is, cell, ','))
        out.push_back(trim(cell));
    if (!line.empty() && line.back() == ',')
        out.push_back("");
    return out;
}

std::string expectedHeader() {
    std::string h;
    for (const Column& c : kColumns)
        h += std::string(h.empty() ? "" : ", ") + c.name + " [" + c.unit + "]";
    return h;
}

} // namespace

SectionProfile SectionProfile::fromCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::invalid_argument("flexbeam: section table " + path +
                                    ": cannot open the file for reading");
    return parseCsv(in, path);
}

SectionProfile SectionProfile::parseCsv(std::istream& in, const std::string& name) {
    using detail::quoteText;
    auto fail = [&name](int line, const std::string& what) -> void {
        throw std::invalid_argument("flexbeam: section table " + name + " line " +
                                    std::to_string(line) + ": " + what);
    };
    // The whole text first: its encoding is checked before any line is read,
    // and a line ends at "\n", "\r\n" or a lone "\r".
    const std::string all{std::istreambuf_iterator<char>(in),
                          std::istreambuf_iterator<char>()};
    if (in.bad())
        fail(1, "the file could not be read");
    std::size_t pos = 0;
    if (all.compare(0, 3, "\xEF\xBB\xBF") == 0)
        pos = 3; // UTF-8's byte-order mark: UTF-8 text, read as such
    else if (all.compare(0, 2, "\xFF\xFE") == 0 || all.compare(0, 2, "\xFE\xFF") == 0)
        fail(1, "the file begins with a UTF-16 byte-order mark (" +
                    quoteText(all.substr(0, 2)) +
                    "); expected text in ASCII or UTF-8: save the table as UTF-8 CSV");
    std::vector<const Column*> header; // the column of each field
    std::vector<double> stations;
    std::vector<BeamSection> rows;
    std::vector<int> lines;
    int lineNo = 0;
    while (pos < all.size()) {
        const std::size_t eol = all.find_first_of("\r\n", pos);
        const std::string text =
            all.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
        pos =
            eol == std::string::npos
                ? all.size()
                : eol + (all[eol] == '\r' && eol + 1 < all.size() && all[eol + 1] == '\n'
                             ? 2
                             : 1);
        ++lineNo;
        const std::size_t nul = text.find('\0');
        if (nul != std::string::npos)
            fail(lineNo, "byte " + std::to_string(nul + 1) +
                             " is a NUL; expected text in ASCII or UTF-8 (a UTF-16 or "
                             "binary file?): '" +
                             quoteText(text) + "'");
        const std::string t =
            trim(text.substr(0, text.find('#'))); // '#': a comment to the end
        if (t.empty())
            continue;
        const std::vector<std::string> cells = splitCommas(t);
        if (header.empty()) {
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const std::string& cell = cells[k];
                const std::string where =
                    "column " + std::to_string(k + 1) + " ('" + quoteText(cell) + "')";
                const auto open = cell.find('['), close = cell.rfind(']');
                const std::string colName = trim(cell.substr(0, open));
                const Column* col = nullptr;
                for (const Column& c : kColumns)
                    if (colName == c.name)
                        col = &c;
                if (!col)
                    fail(lineNo, where + " is not a known column; the columns are " +
                                     expectedHeader());
                if (open == std::string::npos || close == std::string::npos ||
                    close < open)
                    fail(lineNo, where + " gives no unit; write it as '" + col->name +
                                     " [" + col->unit + "]'");
                const std::string unit =
                    normalizeUnit(cell.substr(open + 1, close - open - 1));
                if (unit != col->unit)
                    fail(lineNo, where + " is in [" + quoteText(unit) +
                                     "]; flexbeam reads " + col->name + " in [" +
                                     col->unit + "] (SI)");
                for (const Column* h : header)
                    if (h == col)
                        fail(lineNo, where + " repeats column " + col->name);
                header.push_back(col);
            }
            for (const Column& c : kColumns) {
                bool present = false;
                for (const Column* h : header)
                    present = present || h == &c;
                if (c.required && !present)
                    fail(lineNo, std::string("the header has no column ") + c.name +
                                     " [" + c.unit +
                                     "] (required: x [m], rho [kg/m], EIz [N m^2])");
            }
            continue;
        }
        if (cells.size() != header.size())
            fail(lineNo, "has " + std::to_string(cells.size()) + " fields, the header " +
                             std::to_string(header.size()));
        BeamSection s;
        double x = 0;
        for (std::size_t k = 0; k < cells.size(); ++k) {
            const Column& c = *header[k];
            const std::string where =
                "column " + std::to_string(k + 1) + " (" + c.name + " [" + c.unit + "])";
            const std::string& cell = cells[k];
            char* end = nullptr;
            errno = 0;
            const double v = cell.empty() ? NAN : std::strtod(cell.c_str(), &end);
            const bool number = !cell.empty() && end == cell.c_str() + cell.size();
            // strtod's ERANGE: the text's magnitude is above the largest double
            // (it would read as inf) or below the smallest normal one, 2.2e-308
            // (it would read as 0 or lose digits): never rounded silently.
            if (number && (errno == ERANGE || (v != 0 && std::fabs(v) < DBL_MIN)))
                fail(lineNo, where + ": '" + quoteText(cell) +
                                 "' is out of the range of a double; expected 0 or a "
                                 "magnitude between 2.2e-308 and 1.8e308");
            if (!number || !std::isfinite(v))
                fail(lineNo, where + ": '" + quoteText(cell) +
                                 "' is not a finite number; expected a decimal number "
                                 "such as 2.4e6");
            if (c.rule == Rule::Positive && !(v > 0))
                fail(lineNo,
                     where + " is " + detail::formatNumber(v) +
                         "; it must be positive (a stiffness, mass or section datum)");
            if (c.rule == Rule::NonNegative && v < 0)
                fail(lineNo, where + " is " + detail::formatNumber(v) +
                                 "; it must be non-negative");
            if (c.rule == Rule::Station) {
                if (stations.empty() && v != 0)
                    fail(lineNo,
                         where + ": the first station is x = " + detail::formatNumber(v) +
                             " m; a table starts at the root, x = 0");
                if (!stations.empty() && v < stations.back())
                    fail(lineNo, where + ": x = " + detail::formatNumber(v) +
                                     " m comes after x = " +
                                     detail::formatNumber(stations.back()) + " m (line " +
                                     std::to_string(lines.back()) +
                                     "); stations must not decrease (a station given "
                                     "twice is a step)");
                if (stations.size() >= 2 && v == stations[stations.size() - 2])
                    fail(lineNo, where + ": x = " + detail::formatNumber(v) +
                                     " m is given three times (lines " +
                                     std::to_string(lines[lines.size() - 2]) + ", " +
                                     std::to_string(lines.back()) +
                                     " and this one); a step is one station given twice "
                                     "(root side, tip side)");
                if (stations.size() == 1 && v == 0)
                    fail(lineNo,
                         where + ": x = 0 is given twice (line " +
                             std::to_string(lines.back()) +
                             " and this one); steps are interior, not at the root");
                x = v;
            } else if (c.field) {
                s.*(c.field) = v;
            } else {
                s.stress.*(c.stressField) = v;
            }
        }
        stations.push_back(x);
        rows.push_back(s);
        lines.push_back(lineNo);
    }
    // The end of the file: line lineNo + 1 is where more was expected.
    if (header.empty())
        fail(lineNo + 1, "the end of the file: the table is empty; expected a header (" +
                             expectedHeader() + ") and rows");
    if (rows.empty())
        fail(lineNo + 1, "the end of the file: the header has no rows; expected at least "
                         "two (the root x = 0 and the tip x = L)");
    if (rows.size() < 2)
        fail(lineNo + 1,
             "the end of the file after one row (line " + std::to_string(lines.back()) +
                 "); expected at least two (the root x = 0 and the tip x = L)");
    if (stations.back() == stations[stations.size() - 2])
        fail(lines.back(), "x = " + detail::formatNumber(stations.back()) +
                               " m is the last station and is given twice (line " +
                               std::to_string(lines[lines.size() - 2]) +
                               " and this one); steps are interior, not at the tip");
    SectionProfile p = table(std::move(stations), std::move(rows), name);
    p.lines_ = std::move(lines);
    return p;
}

} // namespace flexbeam
