// Campbell diagrams with modes tracked by their shapes (CampbellDiagram.h).
#include "flexbeam/analysis/CampbellDiagram.h"

#include "flexbeam/analysis/Eigenproblem.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace flexbeam {

namespace {

// A mode's shape in the independent coordinates, each in units of its
// finite-difference step (so that metres and radians weigh alike).
Eigen::VectorXcd scaledShape(const ModalAnalysis& a, int mode) {
    const auto& coords = a.linearModel().coordinates();
    Eigen::VectorXcd s = a.modes()[std::size_t(mode)].coordinates;
    for (Eigen::Index k = 0; k < s.size(); ++k)
        s[k] /= coords[std::size_t(k)].positionStep;
    return s;
}

CampbellPoint pointOf(const ModalAnalysis& a, int mode, double parameter, double mac) {
    const Mode& m = a.modes()[std::size_t(mode)];
    CampbellPoint p;
    p.parameter = parameter;
    p.mode = mode;
    p.eigenvalue = m.eigenvalue;
    p.dampedFrequencyHz = m.dampedFrequency / (2 * M_PI);
    p.naturalFrequencyHz = m.frequencyHz;
    p.dampingRatio = m.dampingRatio;
    p.isStable = m.isStable;
    p.mac = mac;
    return p;
}

} // namespace

double CampbellBranch::instabilityOnset() const {
    for (const CampbellPoint& p : points)
        if (!p.isStable)
            return p.parameter;
    return std::numeric_limits<double>::quiet_NaN();
}

double CampbellDiagram::smallestMac() const {
    double m = 1;
    for (const CampbellBranch& b : branches_)
        for (const CampbellPoint& p : b.points)
            m = std::min(m, p.mac);
    return m;
}

void CampbellDiagram::writeCsv(const std::string& path, const std::string& parameterName) const {
    std::ofstream f(path);
    if (!f)
        throw std::runtime_error("flexbeam::CampbellDiagram::writeCsv: cannot write " + path);
    f.precision(12);
    f << parameterName << ",branch,eigenvalue_re [1/s],eigenvalue_im [1/s],damped_frequency [Hz],"
                          "natural_frequency [Hz],damping_ratio,stable,mac\n";
    for (std::size_t b = 0; b < branches_.size(); ++b)
        for (const CampbellPoint& p : branches_[b].points)
            f << p.parameter << "," << b << "," << p.eigenvalue.real() << ","
              << p.eigenvalue.imag() << "," << p.dampedFrequencyHz << ","
              << p.naturalFrequencyHz << "," << p.dampingRatio << ","
              << (p.isStable ? "yes" : "no") << "," << p.mac << "\n";
    if (!f)
        throw std::runtime_error("flexbeam::CampbellDiagram::writeCsv: writing " + path +
                                 " failed");
}

CampbellDiagram campbellDiagram(const std::function<ModalAnalysis(double)>& analyzeAt,
                                const std::vector<double>& parameters,
                                const CampbellOptions& options) {
    if (parameters.empty())
        throw std::invalid_argument("flexbeam::campbellDiagram: no parameters given");
    if (options.numBranches < 1)
        throw std::invalid_argument("flexbeam::campbellDiagram: CampbellOptions.numBranches "
                                    "must be >= 1, got " +
                                    std::to_string(options.numBranches));
    if (!analyzeAt)
        throw std::invalid_argument("flexbeam::campbellDiagram: no analysis function given");
    CampbellDiagram d;
    d.parameters_ = parameters;
    for (double p : parameters)
        d.analyses_.push_back(analyzeAt(p));
    auto flexible = [](const ModalAnalysis& a) {
        std::vector<int> out;
        for (std::size_t k = 0; k < a.modes().size(); ++k)
            if (!a.modes()[k].isRigidBody)
                out.push_back(int(k));
        return out;
    };
    // Candidates at later parameters: every mode. A branch that passes
    // through zero frequency (the TLM at its critical rate) is a rigid-body
    // mode by its eigenvalue there, and must still be followed.
    auto every = [](const ModalAnalysis& a) {
        std::vector<int> out;
        for (std::size_t k = 0; k < a.modes().size(); ++k)
            out.push_back(int(k));
        return out;
    };
    const ModalAnalysis& first = d.analyses_.front();
    const std::vector<int> start = flexible(first);
    if (int(start.size()) < options.numBranches)
        throw std::invalid_argument(
            "flexbeam::campbellDiagram: the model has " + std::to_string(start.size()) +
            " flexible modes at the first parameter, fewer than CampbellOptions.numBranches = " +
            std::to_string(options.numBranches));
    const std::size_t nc = first.linearModel().coordinates().size();
    std::vector<Eigen::VectorXcd> shapes;
    for (int b = 0; b < options.numBranches; ++b) {
        CampbellBranch br;
        br.points.push_back(pointOf(first, start[std::size_t(b)], parameters[0], 1.0));
        d.branches_.push_back(br);
        shapes.push_back(scaledShape(first, start[std::size_t(b)]));
    }
    for (std::size_t i = 1; i < parameters.size(); ++i) {
        const ModalAnalysis& a = d.analyses_[i];
        if (a.linearModel().coordinates().size() != nc)
            throw std::invalid_argument(
                "flexbeam::campbellDiagram: the model at parameter " +
                std::to_string(parameters[i]) + " has " +
                std::to_string(a.linearModel().coordinates().size()) +
                " coordinates, the first one " + std::to_string(nc) +
                ": a Campbell diagram needs the same model at every parameter");
        const std::vector<int> cand = every(a);
        // Every (branch, candidate) pair by MAC, most similar first.
        std::vector<std::tuple<double, int, int>> pairs;
        std::vector<Eigen::VectorXcd> candShapes;
        for (int c : cand)
            candShapes.push_back(scaledShape(a, c));
        for (int b = 0; b < options.numBranches; ++b)
            for (std::size_t c = 0; c < cand.size(); ++c)
                pairs.emplace_back(modalAssurance(shapes[std::size_t(b)], candShapes[c]), b,
                                   int(c));
        // Most similar first; between shapes equally similar (to 1e-6: the
        // two real eigenvalues +-sigma of a divergent mode share their
        // shape), the less stable one, so that an instability is followed.
        std::sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) {
            const double mx = std::get<0>(x), my = std::get<0>(y);
            if (std::abs(mx - my) > 1e-6)
                return mx > my;
            return a.modes()[std::size_t(cand[std::size_t(std::get<2>(x))])].eigenvalue.real() >
                   a.modes()[std::size_t(cand[std::size_t(std::get<2>(y))])].eigenvalue.real();
        });
        std::vector<int> taken(cand.size(), 0), assigned(std::size_t(options.numBranches), -1);
        std::vector<double> mac(std::size_t(options.numBranches), 0.0);
        for (const auto& [value, b, c] : pairs) {
            if (assigned[std::size_t(b)] >= 0 || taken[std::size_t(c)])
                continue;
            assigned[std::size_t(b)] = c;
            mac[std::size_t(b)] = value;
            taken[std::size_t(c)] = 1;
        }
        for (int b = 0; b < options.numBranches; ++b) {
            const int c = assigned[std::size_t(b)];
            if (c < 0)
                throw std::invalid_argument(
                    "flexbeam::campbellDiagram: fewer flexible modes at parameter " +
                    std::to_string(parameters[i]) + " than branches");
            d.branches_[std::size_t(b)].points.push_back(
                pointOf(a, cand[std::size_t(c)], parameters[i], mac[std::size_t(b)]));
            shapes[std::size_t(b)] = candShapes[std::size_t(c)];
        }
    }
    return d;
}

} // namespace flexbeam
