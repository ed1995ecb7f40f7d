#include "PaperExamples.h"

namespace flexbeam::validation {

// Example 4.1: L = 0.5 m, rho = 0.0858 kg/m, EI = 5.50 N m^2,
// J_H = 7.845e-4 kg m^2, r_A = 0.05 m; torque pulse tau_P = 1 N m on
// [0, 0.05], 0 on (0.05, 0.1), -tau_P on [0.1, 0.15], 0 after (source/DESIGN.md §1: the
// printed eq. 47 is garbled). No damping.
HubBeamRun example1(double mt, DeformationModel model, int n) {
    HubBeamRun r;
    r.hubInertia = 7.845e-4;
    r.rA = 0.05;
    r.rate0 = 0;
    r.tip0 = 0;
    r.section.massPerLength = 0.0858;
    r.section.bendingStiffness = 5.50;
    r.options.length = 0.5;
    r.options.numElements = n;
    r.options.model = model;
    r.options.tipMass = mt;
    r.options.rangeLimit = kNoRangeWarning;
    r.torque = {{0.0, 1.0}, {0.05, 0.0}, {0.1, -1.0}, {0.15, 0.0}};
    r.duration = 1.0;
    r.dtOut = 1e-3;
    r.accuracy = 1e-6;
    return r;
}

// Example 4.2 (Table 1): L = 1.8 m, rho = 0.69167 kg/m, E = 6.8952e10 Pa,
// A_r = 2.5e-4 m^2, I = 1.3021e-10 m^4, J_H = 1.16 kg m^2, m_t = 0.09 kg,
// r_A = 0.121 m, b1 = 0.056, b2 = 0, beta1 = 0.3, beta2 = 0, C_H = 0.
// Initial: static tip-load shape with w(L) = -0.229 m (against the spin),
// zero deformation rate, hub rate 3.473 rad/s (source/DESIGN.md §1).
HubBeamRun example2(bool damped, DeformationModel model, int n, double duration) {
    HubBeamRun r;
    r.hubInertia = 1.16;
    r.rA = 0.121;
    r.rate0 = 3.473;
    r.tip0 = -0.229;
    r.section.massPerLength = 0.69167;
    r.section.axialStiffness = 6.8952e10 * 0.00025;
    r.section.bendingStiffness = 6.8952e10 * 1.3021e-10;
    r.options.length = 1.8;
    r.options.numElements = n;
    r.options.model = model;
    r.options.tipMass = 0.09;
    r.options.rangeLimit = kNoRangeWarning;
    if (damped) {
        r.options.rayleighMass = 0.056;
        r.options.linearDrag = 0.3;
    }
    r.duration = duration;
    r.dtOut = 0.01;
    r.accuracy = 1e-5;
    return r;
}

} // namespace flexbeam::validation
