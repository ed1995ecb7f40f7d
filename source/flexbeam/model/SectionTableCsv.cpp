// Reading a section table from a CSV file (SectionProfile::fromCsv): the
// header names the columns with their units; every error names the file,
// the line and the column.

#include "flexbeam/model/SectionProfile.h"

#include "flexbeam/model/detail/Format.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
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
    auto fail = [&name](int line, const std::string& what) -> void {
        throw std::invalid_argument("flexbeam: section table " + name +
                                    (line > 0 ? " line " + std::to_string(line) : "") +
                                    ": " + what);
    };
    std::vector<const Column*> header; // the column of each field
    std::vector<double> stations;
    std::vector<BeamSection> rows;
    std::vector<int> lines;
    std::string text;
    int lineNo = 0;
    while (std::getline(in, text)) {
        ++lineNo;
        const std::string t =
            trim(text.substr(0, text.find('#'))); // '#': a comment to the end
        if (t.empty())
            continue;
        const std::vector<std::string> cells = splitCommas(t);
        if (header.empty()) {
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const std::string& cell = cells[k];
                const std::string where =
                    "column " + std::to_string(k + 1) + " ('" + cell + "')";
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
                    fail(lineNo, where + " is in [" + unit + "]; flexbeam reads " +
                                     col->name + " in [" + col->unit + "] (SI)");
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
            if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE ||
                !std::isfinite(v))
                fail(lineNo, where + ": '" + cell + "' is not a finite number");
            if (c.rule == Rule::Positive && !(v > 0))
                fail(lineNo,
                     where + " is " + detail::formatNumber(v) +
                         "; it must be positive (a stiffness, mass or section datum)");
            if (c.rule == Rule::NonNegative && v < 0)
                fail(lineNo, where + " is " + detail::formatNumber(v) +
                                 "; it must be non-negative");
            if (c.rule == Rule::Station) {
                if (!stations.empty() && v < stations.back())
                    fail(lineNo, where + ": x = " + detail::formatNumber(v) +
                                     " m comes after x = " +
                                     detail::formatNumber(stations.back()) + " m (line " +
                                     std::to_string(lines.back()) +
                                     "); stations must not decrease (a station given "
                                     "twice is a step)");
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
    if (header.empty())
        fail(0, "is empty: it needs a header (" + expectedHeader() + ") and rows");
    if (rows.empty())
        fail(0, "has a header but no rows");
    SectionProfile p = table(std::move(stations), std::move(rows), name);
    p.lines_ = std::move(lines);
    return p;
}

} // namespace flexbeam
