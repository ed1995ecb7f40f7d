#ifndef FLEXBEAM_SIMBODY_DETAIL_ONCE_WARNING_H
#define FLEXBEAM_SIMBODY_DETAIL_ONCE_WARNING_H
// A warning given once per beam on std::cerr, judged on the states an
// integration accepts (the range indicator, the out-of-plane load
// indicator).
//
// An integrator realizes trial states that it then rejects: a first step
// that is too long extrapolates the beam far beyond its range at the step's
// end (RKM's last stage), and the step is retried from the same start. So a
// state that calls for the warning at Stage::Acceleration is a candidate: it
// is reported once a later realization has gone past its time (the
// integration accepted a step through it), replaced by a later evaluation at
// the same time (the step's final state after its last stage), and dropped
// when the integration returns to an earlier time (the step was rejected). A
// state realized to Stage::Report, or a static solution, is reported at once.

#include <iostream>
#include <string>
#include <utility>

namespace flexbeam::detail {

struct OnceWarning {
    bool warned = false;  ///< given: never again
    bool pending = false; ///< a candidate not yet known to be accepted
    double pendingTime = 0;
    std::string pendingText;

    /** Before a state at time @p t is judged: gives a pending candidate the
    integration has gone past, drops one it has not. Returns whether the
    warning is still to be judged (not given yet). */
    bool settle(double t) {
        if (warned)
            return false;
        if (pending) {
            pending = false; // rejected (earlier) or superseded (same time)
            if (t > pendingTime) { // the integration went past it
                give(pendingText);
                return false;
            }
        }
        return true;
    }
    /** A state at time @p t calls for the warning @p text: given at once if
    @p accepted, a candidate otherwise. */
    void raise(double t, bool accepted, std::string text) {
        if (accepted) {
            give(text);
        } else {
            pending = true;
            pendingTime = t;
            pendingText = std::move(text);
        }
    }

private:
    void give(const std::string& text) {
        warned = true;
        std::cerr << text;
    }
};

} // namespace flexbeam::detail
#endif
