// Section properties along the span (SectionProfile.h): tables, steps,
// functions and their checks. Reading a CSV table is in SectionTableCsv.cpp.

#include "flexbeam/model/SectionProfile.h"

#include "flexbeam/model/detail/Format.h"
#include "flexbeam/model/detail/Quadrature.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

namespace {

// Every numeric property of a section, for interpolating and differencing.
constexpr int kNumFields = 12;
double* fields(BeamSection& s, int i) {
    double* f[kNumFields] = {&s.massPerLength,
                             &s.axialStiffness,
                             &s.bendingStiffness,
                             &s.outOfPlaneBendingStiffness,
                             &s.torsionalStiffness,
                             &s.polarInertiaPerLength,
                             &s.rotaryInertiaY,
                             &s.rotaryInertiaZ,
                             &s.stress.area,
                             &s.stress.sectionModulusZ,
                             &s.stress.sectionModulusY,
                             nullptr};
    return f[i];
}
constexpr const char* kFieldNames[kNumFields] = {"massPerLength",
                                                 "axialStiffness",
                                                 "bendingStiffness",
                                                 "outOfPlaneBendingStiffness",
                                                 "torsionalStiffness",
                                                 "polarInertiaPerLength",
                                                 "rotaryInertiaY",
                                                 "rotaryInertiaZ",
                                                 "stress.area",
                                                 "stress.sectionModulusZ",
                                                 "stress.sectionModulusY",
                                                 nullptr};

double field(const BeamSection& s, int i) {
    return *fields(const_cast<BeamSection&>(s), i);
}

[[noreturn]] void rejectTable(const std::string& origin, const std::string& what) {
    throw std::invalid_argument(
        "flexbeam: section " +
        (origin.empty() ? std::string("table") : "table " + origin) + ": " + what);
}

} // namespace

BeamSection interpolateSections(const BeamSection& a, const BeamSection& b, double t) {
    BeamSection s = a;
    for (int i = 0; fields(s, i); ++i)
        *fields(s, i) = (1 - t) * field(a, i) + t * field(b, i);
    return s;
}

SectionProfile::SectionProfile(const BeamSection& section) : uniform_(section) {}

SectionProfile SectionProfile::table(std::vector<double> stations,
                                     std::vector<BeamSection> rows,
                                     const std::string& origin) {
    using detail::formatNumber;
    if (stations.size() != rows.size())
        rejectTable(origin, "has " + std::to_string(stations.size()) + " stations and " +
                                std::to_string(rows.size()) +
                                " rows; give one row of properties per station");
    if (stations.size() < 2)
        rejectTable(origin, "has " + std::to_string(stations.size()) +
                                " station(s); a table needs at least two (the root x = 0 "
                                "and the tip x = L)");
    for (std::size_t i = 0; i < stations.size(); ++i)
        if (!std::isfinite(stations[i]))
            rejectTable(origin, "station " + std::to_string(i) + " is " +
                                    formatNumber(stations[i]) +
                                    "; stations must be finite");
    if (stations.front() != 0)
        rejectTable(origin, "the first station is x = " + formatNumber(stations.front()) +
                                " m; a table starts at the root, x = 0");
    for (std::size_t i = 1; i < stations.size(); ++i) {
        if (stations[i] < stations[i - 1])
            rejectTable(origin, "station " + std::to_string(i) +
                                    " (x = " + formatNumber(stations[i]) +
                                    " m) comes before station " + std::to_string(i - 1) +
                                    " (x = " + formatNumber(stations[i - 1]) +
                                    " m); stations must not decrease");
        if (i >= 2 && stations[i] == stations[i - 2])
            rejectTable(origin,
                        "x = " + formatNumber(stations[i]) +
                            " m is given three times; a step is one station given "
                            "twice (root side, tip side)");
    }
    if (stations[1] == 0 || stations.back() == stations[stations.size() - 2])
        rejectTable(origin, "has a step at an end (x = " +
                                formatNumber(stations[1] == 0 ? 0.0 : stations.back()) +
                                " m); steps are interior");
    // An optional entry (NaN) must be absent from every row or from none.
    for (int f = 0; kFieldNames[f]; ++f) {
        const bool first = std::isnan(field(rows[0], f));
        for (std::size_t i = 1; i < rows.size(); ++i)
            if (std::isnan(field(rows[i], f)) != first)
                rejectTable(origin,
                            std::string("BeamSection.") + kFieldNames[f] +
                                " is given (not NaN) on some rows but not on row " +
                                std::to_string(first ? 0 : int(i)) +
                                "; give it on every row or on none");
    }
    SectionProfile p;
    p.kind_ = Kind::Table;
    p.stations_ = std::move(stations);
    p.rows_ = std::move(rows);
    p.lines_.assign(p.rows_.size(), 0);
    p.origin_ = origin;
    for (std::size_t i = 1; i + 1 < p.stations_.size(); ++i)
        if (p.breaks_.empty() || p.breaks_.back() != p.stations_[i])
            p.breaks_.push_back(p.stations_[i]);
    return p;
}

SectionProfile SectionProfile::steps(const std::vector<double>& ends,
                                     const std::vector<BeamSection>& parts) {
    if (ends.size() != parts.size() || ends.empty())
        rejectTable("", "of steps has " + std::to_string(ends.size()) + " ends and " +
                            std::to_string(parts.size()) +
                            " parts; give one end station per part (at least one)");
    std::vector<double> x{0.0};
    std::vector<BeamSection> rows{parts[0]};
    for (std::size_t i = 0; i < ends.size(); ++i) {
        x.push_back(ends[i]);
        rows.push_back(parts[i]);
        if (i + 1 < ends.size()) {
            x.push_back(ends[i]);
            rows.push_back(parts[i + 1]);
        }
    }
    return table(std::move(x), std::move(rows));
}

SectionProfile SectionProfile::function(double length,
                                        std::function<BeamSection(double)> section,
                                        std::vector<double> breaks) {
    if (!std::isfinite(length) || !(length > 0))
        detail::rejectInput("SectionProfile::function: length", length, "m",
                            "be positive and finite");
    if (!section)
        throw std::invalid_argument(
            "flexbeam: SectionProfile::function: the section function is empty");
    std::sort(breaks.begin(), breaks.end());
    for (double b : breaks)
        if (!(b > 0 && b < length))
            detail::rejectInput("SectionProfile::function: a break", b, "m",
                                "lie inside (0, length) with length = " +
                                    detail::formatNumber(length) + " m");
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    SectionProfile p;
    p.kind_ = Kind::Function;
    p.function_ = std::move(section);
    p.length_ = length;
    p.breaks_ = std::move(breaks);
    p.origin_ = "function";
    return p;
}

const BeamSection& SectionProfile::uniform() const {
    if (!isUniform())
        throw std::logic_error("flexbeam: the beam's section varies along x; ask for "
                               "BeamModel::sectionAt(x) (or SectionProfile::at(x))");
    return uniform_;
}

double SectionProfile::span() const {
    switch (kind_) {
    case Kind::Uniform:
        return std::numeric_limits<double>::quiet_NaN();
    case Kind::Table:
        return stations_.back();
    case Kind::Function:
        return length_;
    }
    return 0;
}

BeamSection SectionProfile::at(double x) const {
    switch (kind_) {
    case Kind::Uniform:
        return uniform_;
    case Kind::Function:
        return function_(std::clamp(x, 0.0, length_));
    case Kind::Table:
        break;
    }
    // The interval [s_i, s_i+1) of positive length holding x: the tip side
    // at a step, the last interval at L.
    const std::size_t m = stations_.size();
    std::size_t i =
        std::upper_bound(stations_.begin(), stations_.end(), x) - stations_.begin();
    i = std::clamp<std::size_t>(i, 1, m - 1) - 1;
    if (stations_[i + 1] == stations_[i]) // x at a step's station: the tip side
        ++i;
    const double a = stations_[i], b = stations_[i + 1];
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    if (t == 0)
        return rows_[i];
    if (t == 1)
        return rows_[i + 1];
    return interpolateSections(rows_[i], rows_[i + 1], t);
}

BeamSection SectionProfile::slopeAt(double x) const {
    BeamSection d;
    for (int f = 0; fields(d, f); ++f)
        *fields(d, f) = 0;
    if (kind_ == Kind::Uniform)
        return d;
    // The interval holding x (tip side at a break).
    double a = 0, b = span();
    for (double br : breaks_) {
        if (br <= x)
            a = br;
        else {
            b = br;
            break;
        }
    }
    if (x >= b) // at L: the last interval
        x = b;
    if (kind_ == Kind::Table) {
        const BeamSection lo = at(a), hi = at(0.5 * (a + b));
        // Linear on the interval: the slope from its start to its middle.
        for (int f = 0; fields(d, f); ++f)
            *fields(d, f) = (field(hi, f) - field(lo, f)) / (0.5 * (b - a));
        return d;
    }
    // A central difference inside the interval (one-sided at its ends).
    const double h = 1e-5 * (b - a);
    const double x0 = std::max(a, x - h), x1 = std::min(b, x + h);
    const BeamSection lo = function_(x0), hi = function_(x1);
    for (int f = 0; fields(d, f); ++f)
        *fields(d, f) = (field(hi, f) - field(lo, f)) / (x1 - x0);
    return d;
}

SectionProfile SectionProfile::slice(double a, double b) const {
    if (kind_ == Kind::Uniform)
        return *this;
    if (kind_ == Kind::Function) {
        std::vector<double> br;
        for (double x : breaks_)
            if (x > a && x < b)
                br.push_back(x - a);
        auto f = function_;
        SectionProfile p = function(
            b - a, [f, a](double x) { return f(a + x); }, br);
        p.origin_ = origin_;
        return p;
    }
    std::vector<double> x{0.0};
    std::vector<BeamSection> rows{at(a)};
    std::vector<int> lines{0};
    for (std::size_t i = 0; i < stations_.size(); ++i)
        if (stations_[i] > a && stations_[i] < b) {
            x.push_back(stations_[i] - a);
            rows.push_back(rows_[i]);
            lines.push_back(lines_[i]);
        }
    // The end of the slice: its root side's value (a step at b belongs to
    // the next piece).
    BeamSection end = at(b);
    for (std::size_t i = 0; i + 1 < stations_.size(); ++i)
        if (stations_[i] == b && stations_[i + 1] == b)
            end = rows_[i];
    x.push_back(b - a);
    rows.push_back(end);
    lines.push_back(0);
    SectionProfile p = table(std::move(x), std::move(rows), origin_);
    p.lines_ = std::move(lines);
    return p;
}

std::vector<double> SectionProfile::meshFollowingBreaks(double length,
                                                        int numElements) const {
    const std::vector<double> cuts = intervalEnds(length);
    const int m = int(cuts.size()) - 1;
    if (numElements < m)
        detail::rejectInput("SectionProfile::meshFollowingBreaks: numElements",
                            numElements, "",
                            "be at least " + std::to_string(m) +
                                ", the number of intervals between the section's breaks");
    // Largest remainders: floor of the proportional share (at least 1),
    // then one more to the intervals with the largest remainders.
    std::vector<int> count(m);
    std::vector<std::pair<double, int>> remainder;
    int used = 0;
    for (int i = 0; i < m; ++i) {
        const double share = numElements * (cuts[i + 1] - cuts[i]) / length;
        count[i] = std::max(1, int(std::floor(share)));
        used += count[i];
        remainder.push_back({share - std::floor(share), i});
    }
    std::sort(remainder.begin(), remainder.end(), [](const auto& a, const auto& b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    for (int k = 0; used < numElements; k = (k + 1) % m, ++used)
        ++count[remainder[k].second];
    while (used >
           numElements) { // the minimum of one each overshot: take from the largest
        const int i = int(std::max_element(count.begin(), count.end()) - count.begin());
        --count[i];
        --used;
    }
    std::vector<double> h;
    for (int i = 0; i < m; ++i)
        for (int k = 0; k < count[i]; ++k)
            h.push_back((cuts[i + 1] - cuts[i]) / count[i]);
    return h;
}

std::pair<double, double> SectionProfile::meanMassAndStiffness(double L) const {
    if (kind_ == Kind::Uniform)
        return {uniform_.massPerLength, uniform_.bendingStiffness};
    // One section per Gauss point for both integrals.
    double rho = 0, EI = 0;
    const std::vector<double> cuts = intervalEnds(L);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i], h = 0.5 * (cuts[i + 1] - a);
        for (int g = 0; g < detail::kGauss; ++g) {
            const BeamSection s = at(a + h * (1 + detail::kGaussX[g]));
            rho += h * detail::kGaussW[g] * s.massPerLength;
            EI += h * detail::kGaussW[g] * s.bendingStiffness;
        }
    }
    return {rho / L, EI / L};
}

double SectionProfile::clampedFrequencyEstimate(double L) const {
    const auto [rho, EI] = meanMassAndStiffness(L);
    return 3.516 * std::sqrt(EI / (rho * L * L * L * L));
}

std::vector<double> SectionProfile::intervalEnds(double L) const {
    std::vector<double> ends{0.0};
    ends.insert(ends.end(), breaks_.begin(), breaks_.end());
    ends.push_back(L);
    return ends;
}

std::string SectionProfile::describeRow(int i) const {
    std::ostringstream os;
    os << "section " << (origin_.empty() ? std::string("table") : "table " + origin_);
    if (i < int(lines_.size()) && lines_[i] > 0)
        os << " line " << lines_[i];
    else
        os << " row " << i;
    os << " (x = " << detail::formatNumber(stations_[i]) << " m)";
    return os.str();
}

void SectionProfile::validate(const BeamOptions& options) const {
    const double L = options.length;
    auto check = [&](const BeamSection& s, const std::string& where) {
        try {
            validateBeamSection(s, options);
        } catch (const std::invalid_argument& e) {
            std::string what = e.what();
            const std::string prefix = "flexbeam: ";
            if (what.rfind(prefix, 0) == 0)
                what = what.substr(prefix.size());
            throw std::invalid_argument("flexbeam: " + where + ": " + what);
        }
    };
    switch (kind_) {
    case Kind::Uniform:
        validateBeamSection(uniform_, options);
        return;
    case Kind::Table:
        if (std::abs(stations_.back() - L) > 1e-9 * L)
            throw std::invalid_argument(
                "flexbeam: section " +
                (origin_.empty() ? std::string("table") : "table " + origin_) +
                ": its last station is x = " + detail::formatNumber(stations_.back()) +
                " m, the beam's length BeamOptions.length is " + detail::formatNumber(L) +
                " m; the table must span the beam (within 1e-9 L)");
        for (std::size_t i = 0; i < rows_.size(); ++i)
            check(rows_[i], describeRow(int(i)));
        return;
    case Kind::Function: {
        if (std::abs(length_ - L) > 1e-9 * L)
            detail::rejectInput("SectionProfile::function: length", length_, "m",
                                "equal BeamOptions.length = " + detail::formatNumber(L) +
                                    " m");
        const std::vector<double> cuts = intervalEnds(L);
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
            const double a = cuts[i], b = cuts[i + 1], h = 0.5 * (b - a);
            std::vector<double> xs;
            for (int k = 0; k <= 16; ++k)
                xs.push_back(a + (b - a) * k / 16.0);
            for (int g = 0; g < detail::kGauss; ++g)
                xs.push_back(a + h * (1 + detail::kGaussX[g]));
            for (double x : xs)
                check(function_(x),
                      "section function at x = " + detail::formatNumber(x) + " m");
        }
        return;
    }
    }
}

void validateBeamInput(const SectionProfile& profile, const BeamOptions& options) {
    validateBeamOptions(options);
    profile.validate(options);
}

} // namespace flexbeam
