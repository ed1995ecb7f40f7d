#include "harness/Signals.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flexbeam::validation {

const std::vector<double>& Series::channel(const std::string& name) const {
    for (const auto& [n, v] : extra)
        if (n == name) return v;
    throw std::out_of_range("flexbeam::validation::Series: no channel '" + name + "'");
}

// Amplitude spectrum |X(f)| of x (mean removed, Hann window, amplitude
// normalized so that a sinusoid of amplitude a reads a) on a uniform grid.
std::vector<std::pair<double, double>> amplitudeSpectrum(const std::vector<double>& t,
                                                         const std::vector<double>& x,
                                                         double t0, double fMax, double df) {
    std::vector<double> tt, xx;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= t0) {
            tt.push_back(t[k]);
            xx.push_back(x[k]);
        }
    const std::size_t n = xx.size();
    double mean = 0;
    for (double v : xx) mean += v;
    mean /= double(n);
    double wsum = 0;
    std::vector<double> w(n);
    for (std::size_t k = 0; k < n; ++k) {
        w[k] = 0.5 - 0.5 * std::cos(2 * M_PI * double(k) / double(n - 1));
        wsum += w[k];
    }
    std::vector<std::pair<double, double>> spec;
    for (double f = df; f <= fMax + 1e-12; f += df) {
        std::complex<double> s = 0;
        for (std::size_t k = 0; k < n; ++k)
            s += w[k] * (xx[k] - mean) * std::polar(1.0, -2 * M_PI * f * (tt[k] - tt[0]));
        spec.emplace_back(f, 2 * std::abs(s) / wsum);
    }
    return spec;
}

// Peak of a spectrum within [f0, f1], refined by a parabola through the
// three grid points around the maximum. Returns (frequency, amplitude).
std::pair<double, double> spectralPeak(const std::vector<std::pair<double, double>>& spec,
                                       double f0, double f1) {
    std::size_t best = 0;
    double a = -1;
    for (std::size_t k = 0; k < spec.size(); ++k)
        if (spec[k].first >= f0 && spec[k].first <= f1 && spec[k].second > a) {
            a = spec[k].second;
            best = k;
        }
    if (best == 0 || best + 1 >= spec.size()) return spec[best];
    const double ym = spec[best - 1].second, y0 = spec[best].second, yp = spec[best + 1].second;
    const double denom = ym - 2 * y0 + yp;
    const double shift = denom != 0 ? 0.5 * (ym - yp) / denom : 0;
    const double df = spec[best + 1].first - spec[best].first;
    return {spec[best].first + shift * df, y0 - 0.25 * (ym - yp) * shift};
}

// Mean frequency from the zero crossings of (x - mean) after t0, Hz.
double zeroCrossingFrequency(const Series& s, double t0) {
    std::vector<double> crossings;
    double mean = 0;
    int count = 0;
    for (std::size_t k = 0; k < s.t.size(); ++k)
        if (s.t[k] >= t0) {
            mean += s.tip[k];
            ++count;
        }
    mean /= std::max(count, 1);
    for (std::size_t k = 1; k < s.t.size(); ++k) {
        if (s.t[k - 1] < t0) continue;
        const double a = s.tip[k - 1] - mean, b = s.tip[k] - mean;
        if ((a < 0) != (b < 0))
            crossings.push_back(s.t[k - 1] + (s.t[k] - s.t[k - 1]) * a / (a - b));
    }
    if (crossings.size() < 3) return std::nan("");
    return 0.5 * double(crossings.size() - 1) / (crossings.back() - crossings.front());
}

// RMS over time of the tip-deflection difference of two series, m.
// Only samples at the same time count (a series that ends early, or one
// with an extra sample, is not compared out of step).
double rmsTipError(const Series& a, const Series& ref) {
    const std::size_t n = std::min(a.tip.size(), ref.tip.size());
    double s2 = 0;
    std::size_t used = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (std::abs(a.t[k] - ref.t[k]) > 1e-9 * std::max(1.0, std::abs(ref.t[k]))) continue;
        s2 += std::pow(a.tip[k] - ref.tip[k], 2);
        ++used;
    }
    return used ? std::sqrt(s2 / double(used)) : NAN;
}

// A number as text: 6 significant digits, "null" if not finite.
std::string num(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

// A number for the JSON outputs: the %.*g text read back (an integer if the
// text has neither a point nor an exponent), null if not finite.
nlohmann::ordered_json jsonNum(double v, int digits) {
    if (!std::isfinite(v)) return nullptr;
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strpbrk(text, ".eE") == nullptr) return std::strtoll(text, nullptr, 10);
    return std::strtod(text, nullptr);
}

nlohmann::ordered_json jsonNums(const std::vector<double>& v, int digits) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (double x : v) a.push_back(jsonNum(x, digits));
    return a;
}

void writeJson(const std::filesystem::path& file, const nlohmann::ordered_json& doc) {
    std::ofstream f(file);
    f << doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
}

double maxAbs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

} // namespace flexbeam::validation
