#ifndef FLEXBEAM_VALIDATION_PAPER_EXAMPLES_H
#define FLEXBEAM_VALIDATION_PAPER_EXAMPLES_H
// The paper's two examples as runs of the validation harness (harness/):
// the hub-beam model and its simulation (HubBeamRun.h), signal analysis
// (Signals.h), the run cache (RunCache.h) and the thread pool (Parallel.h).

#include "harness/HubBeamRun.h"
#include "harness/Parallel.h"
#include "harness/RunCache.h"
#include "harness/Signals.h"

#include <limits>

namespace flexbeam::validation {

// BeamOptions::rangeLimit of the validation's runs: the range warning off.
// They go beyond the second-order field's range on purpose, as the paper
// does (Example 4.2 starts at a 0.19 rad tip slope, beyond the default
// 0.15 rad; the elastica tables' unsplit rows reach 2.5 rad) and are
// measured against references instead; the report says so.
constexpr double kNoRangeWarning = std::numeric_limits<double>::infinity();

// Example 4.1: L = 0.5 m, rho = 0.0858 kg/m, EI = 5.50 N m^2,
// J_H = 7.845e-4 kg m^2, r_A = 0.05 m; torque pulse tau_P = 1 N m on
// [0, 0.05], 0 on (0.05, 0.1), -tau_P on [0.1, 0.15], 0 after (source/DESIGN.md §1: the
// printed eq. 47 is garbled). No damping.
HubBeamRun example1(double mt, DeformationModel model, int n);

// Example 4.2 (Table 1): L = 1.8 m, rho = 0.69167 kg/m, E = 6.8952e10 Pa,
// A_r = 2.5e-4 m^2, I = 1.3021e-10 m^4, J_H = 1.16 kg m^2, m_t = 0.09 kg,
// r_A = 0.121 m, b1 = 0.056, b2 = 0, beta1 = 0.3, beta2 = 0, C_H = 0.
// Initial: static tip-load shape with w(L) = -0.229 m (against the spin),
// zero deformation rate, hub rate 3.473 rad/s (source/DESIGN.md §1).
HubBeamRun example2(bool damped, DeformationModel model, int n, double duration);

} // namespace flexbeam::validation
#endif
