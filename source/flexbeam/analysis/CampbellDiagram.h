#ifndef FLEXBEAM_ANALYSIS_CAMPBELL_DIAGRAM_H
#define FLEXBEAM_ANALYSIS_CAMPBELL_DIAGRAM_H
/** @file
A Campbell diagram: the modes of a model against a parameter (a spin rate,
a load), each mode tracked from one parameter to the next by its shape
(modal assurance criterion, Eigenproblem.h), not by its place in the
frequency order, so that crossing and veering branches stay themselves. */

#include "flexbeam/analysis/ModalAnalysis.h"

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace flexbeam {

/** One point of a branch: the mode a branch follows at one parameter. */
struct CampbellPoint {
    double parameter = 0;             ///< the parameter's value (its own unit)
    int mode = -1;                    ///< index in that parameter's ModalAnalysis::modes()
    std::complex<double> eigenvalue;  ///< lambda, 1/s
    double dampedFrequencyHz = 0;     ///< |Im lambda| / 2 pi, Hz (0 for a real eigenvalue)
    double naturalFrequencyHz = 0;    ///< |lambda| / 2 pi, Hz
    double dampingRatio = 0;          ///< Mode::dampingRatio
    bool isStable = true;             ///< Mode::isStable
    /** MAC between this point's shape and the branch's previous one (1 at
    the first parameter): how sure the tracking is. */
    double mac = 1;
};

/** One mode followed across the parameters. */
struct CampbellBranch {
    std::vector<CampbellPoint> points; ///< one per parameter, in order
    /** The first parameter at which the branch is unstable (Re lambda above
    the stability tolerance), NaN if it never is. */
    double instabilityOnset() const;
};

/** How campbellDiagram() tracks. */
struct CampbellOptions {
    /** Branches: the lowest this many flexible (not rigid-body) modes at the
    first parameter (>= 1). */
    int numBranches = 6;
};

/** The modes at every parameter and the branches that follow them. */
class CampbellDiagram {
public:
    const std::vector<double>& parameters() const { return parameters_; } ///< in order
    const std::vector<CampbellBranch>& branches() const { return branches_; } ///< lowest first
    const std::vector<ModalAnalysis>& analyses() const { return analyses_; } ///< per parameter
    /** Writes the branches as CSV: parameter, branch, eigenvalue, damped and
    natural frequency in Hz, damping ratio, stability, MAC. Throws
    std::runtime_error if the file cannot be written. */
    void writeCsv(const std::string& path, const std::string& parameterName = "parameter") const;
    /** The smallest MAC of any tracking step (1 for a single parameter). */
    double smallestMac() const;

private:
    friend CampbellDiagram campbellDiagram(const std::function<ModalAnalysis(double)>&,
                                           const std::vector<double>&, const CampbellOptions&);
    std::vector<double> parameters_;
    std::vector<CampbellBranch> branches_;
    std::vector<ModalAnalysis> analyses_;
};

/** The Campbell diagram of the analyses @p analyzeAt returns for each of
@p parameters (build the model at that parameter, find its operating point,
analyzeModes(); the model need not outlive the call). Each branch starts at
one of the lowest CampbellOptions::numBranches flexible modes of the first
parameter and, at each next parameter, takes the mode whose shape (in the
independent coordinates, in units of their finite-difference steps) has the
largest MAC with its previous shape, every mode to one branch at most, the
most similar pairs first (between two shapes equally similar, the less
stable mode: the growing one of a divergent pair). A branch may pass through
zero frequency (the TLM at its critical rate), where its mode counts as a
rigid-body mode. The models must have the same coordinates at every
parameter. Throws std::invalid_argument for no parameters, numBranches < 1,
fewer flexible modes than branches, or analyses whose coordinates differ. */
CampbellDiagram campbellDiagram(const std::function<ModalAnalysis(double)>& analyzeAt,
                                const std::vector<double>& parameters,
                                const CampbellOptions& options = CampbellOptions());

} // namespace flexbeam
#endif
