#ifndef FLEXBEAM_VALIDATION_SIGNALS_H
#define FLEXBEAM_VALIDATION_SIGNALS_H
// Time series and their analysis: spectra, peaks, zero crossings, RMS
// differences, numbers for JSON.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace flexbeam::validation {

// A recorded history: sample times, tip deflection (m), hub rate (rad/s),
// total energy (J, when recorded), and further named channels.
struct Series {
    std::vector<double> t, tip, rate, energy;
    std::vector<std::pair<std::string, std::vector<double>>> extra;
    // The extra channel called name (throws std::out_of_range if none).
    const std::vector<double>& channel(const std::string& name) const;
};

// Amplitude spectrum |X(f)| of x (mean removed, Hann window, amplitude
// normalized so that a sinusoid of amplitude a reads a) on a uniform grid.
std::vector<std::pair<double, double>> amplitudeSpectrum(const std::vector<double>& t,
                                                         const std::vector<double>& x, double t0,
                                                         double fMax, double df);
// Peak of a spectrum within [f0, f1], refined by a parabola through the
// three grid points around the maximum. Returns (frequency, amplitude).
std::pair<double, double> spectralPeak(const std::vector<std::pair<double, double>>& spec,
                                       double f0, double f1);
// Mean frequency from the zero crossings of (x - mean) after t0, Hz.
double zeroCrossingFrequency(const Series& s, double t0);
// RMS over time of the tip-deflection difference of two series, m. Only
// samples at the same time count (a series that ends early, or one with an
// extra sample, is not compared out of step).
double rmsTipError(const Series& a, const Series& ref);
// A number as text (run keys, tags, messages): 6 significant digits
// (printf's %.6g), "null" if not finite.
std::string num(double v);
// A number for the JSON outputs: v rounded to `digits` significant digits,
// as the text of printf's %.*g read back (nlohmann then writes the same
// digits), an integer when that text is one ("20", "-3", as a JSON reader
// reads it), null if v is not finite.
nlohmann::ordered_json jsonNum(double v, int digits = 6);
// The numbers of v so rounded, as a JSON array.
nlohmann::ordered_json jsonNums(const std::vector<double>& v, int digits = 6);
// Writes doc to file, indented (a byte that is not UTF-8 in a string is
// written as U+FFFD rather than refused).
void writeJson(const std::filesystem::path& file, const nlohmann::ordered_json& doc);
double maxAbs(const std::vector<double>& v);

} // namespace flexbeam::validation
#endif
