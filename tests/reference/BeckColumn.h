#ifndef FLEXBEAM_TESTS_REFERENCE_BECK_COLUMN_H
#define FLEXBEAM_TESTS_REFERENCE_BECK_COLUMN_H
// Beck's column: a uniform Euler-Bernoulli cantilever (clamped at x = 0,
// free at x = L) under a compressive tip force P that stays tangent to the
// deformed axis (a follower force). Beck, "Die Knicklast des einseitig
// eingespannten, tangential gedrueckten Stabes", Z. angew. Math. Phys. 3
// (1952) 225-228, found that the straight column loses stability by flutter,
// two frequencies merging, at P L^2 / EI = 20.05 (the figure quoted by the
// surveys, e.g. Langthjem & Sugiyama, J. Sound Vib. 238 (2000) 809-851;
// Elishakoff, Appl. Mech. Rev. 58 (2005) 117-142), not by divergence: the
// static (Euler) route gives no critical load at all for a follower force.
// This is the exact frequency equation, independent of the FE code, solved
// here to round-off.
//
// With x in units of L, k = P L^2 / EI and W(x) e^{i omega t},
// Omega^2 = rho omega^2 L^4 / EI:
//   W'''' + k W'' - Omega^2 W = 0,
//   W(0) = W'(0) = 0, W''(1) = 0, W'''(1) = 0
// (at the tip the force's lateral component -P W'(1) cancels the
// compressed column's P W'(1) in the shear: EI W''' = 0). With
// alpha^2 = (k + s)/2, beta^2 = (s - k)/2, s = sqrt(k^2 + 4 Omega^2),
// the determinant of the four conditions is, divided by beta,
//   f(Omega; k) = alpha^4 + beta^4 + 2 alpha^2 beta^2 cosh(beta) cos(alpha)
//                 + alpha beta (alpha^2 - beta^2) sinh(beta) sin(alpha)
//               = k^2 + 2 Omega^2 (1 + cosh(beta) cos(alpha)) + k Omega sinh(beta) sin(alpha),
// which at k = 0 is 2 Omega^2 (1 + cosh cos), the cantilever's. f > 0 at
// Omega -> 0 and negative between the first two roots Omega_1 < Omega_2;
// as k grows the two roots approach and merge where the negative lobe's
// minimum touches zero: the flutter load.

#include <cmath>

namespace flexbeam::reference {

/** The frequency function f(Omega; k) above. */
inline double beckFrequencyFunction(double Omega, double k) {
    const double s = std::sqrt(k * k + 4 * Omega * Omega);
    const double alpha = std::sqrt(0.5 * (k + s)), beta = std::sqrt(0.5 * (s - k));
    return k * k + 2 * Omega * Omega * (1 + std::cosh(beta) * std::cos(alpha)) +
           k * Omega * std::sinh(beta) * std::sin(alpha);
}

namespace detail {
// The minimum of f(.; k) on the lobe between the first two roots (searched
// in Omega in [2, 30], which holds it for 0 <= k <= 25: the third root is
// beyond 40): a scan, then golden sections around the smallest sample.
inline double beckLobeMinimum(double k, double* where = nullptr) {
    const int samples = 2800;
    const double a0 = 2, b0 = 30, h = (b0 - a0) / samples;
    int best = 0;
    double fbest = beckFrequencyFunction(a0, k);
    for (int i = 1; i <= samples; ++i) {
        const double f = beckFrequencyFunction(a0 + i * h, k);
        if (f < fbest) {
            fbest = f;
            best = i;
        }
    }
    double a = a0 + (best - 1) * h, b = a0 + (best + 1) * h;
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - g * (b - a), d = a + g * (b - a);
    for (int it = 0; it < 100; ++it) {
        if (beckFrequencyFunction(c, k) < beckFrequencyFunction(d, k))
            b = d;
        else
            a = c;
        c = b - g * (b - a);
        d = a + g * (b - a);
    }
    if (where)
        *where = 0.5 * (a + b);
    return beckFrequencyFunction(0.5 * (a + b), k);
}
} // namespace detail

struct BeckFlutter {
    double load;      ///< P_cr L^2 / EI
    double frequency; ///< Omega_cr = omega_cr sqrt(rho L^4 / EI), where the two merge
};

/** The flutter load of Beck's column and the frequency at which the first
two frequencies merge, by bisection on the sign of the lobe's minimum
(negative: two real frequencies, stable). */
inline BeckFlutter beckFlutter() {
    double lo = 15, hi = 25;
    for (int it = 0; it < 80 && hi - lo > 1e-14 * hi; ++it) {
        const double m = 0.5 * (lo + hi);
        (detail::beckLobeMinimum(m) < 0 ? lo : hi) = m;
    }
    BeckFlutter r{0.5 * (lo + hi), 0};
    detail::beckLobeMinimum(r.load, &r.frequency);
    return r;
}

/** The first two frequencies Omega_1 < Omega_2 below the flutter load (k <
P_cr L^2/EI), the roots on either side of the lobe's minimum. */
inline void beckFrequencies(double k, double& Omega1, double& Omega2) {
    double mid = 0;
    detail::beckLobeMinimum(k, &mid);
    auto root = [k](double a, double b) {
        double fa = beckFrequencyFunction(a, k);
        for (int it = 0; it < 200; ++it) {
            const double m = 0.5 * (a + b), fm = beckFrequencyFunction(m, k);
            if ((fm < 0) == (fa < 0)) {
                a = m;
                fa = fm;
            } else {
                b = m;
            }
        }
        return 0.5 * (a + b);
    };
    Omega1 = root(1e-3, mid);
    Omega2 = root(mid, 35.0);
}

} // namespace flexbeam::reference
#endif
