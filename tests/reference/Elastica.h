#ifndef FLEXBEAM_TESTS_REFERENCE_ELASTICA_H
#define FLEXBEAM_TESTS_REFERENCE_ELASTICA_H
// The Euler elastica of a cantilever under a dead transverse tip load: an
// independent reference for large static deflection (Bisshopp & Drucker,
// Q. Appl. Math. 3 (1945) 272-275, tabulate it).
//
// Inextensible Euler-Bernoulli beam of length L clamped at s = 0 along x,
// load P along +y at the tip, which stays along y whatever the deflection.
// With theta(s) the tangent's angle, EI theta' = M = P (x(L) - x(s)), so
//   theta'' = -(P L^2 / EI) cos(theta)   (s in units of L),
//   theta(0) = 0, theta'(1) = 0.
// Solved by shooting on theta'(0) (RK4 with 4000 steps, bisection to
// round-off); the tip displacements are the integrals of sin and cos theta.

#include <cmath>

namespace flexbeam::reference {

struct ElasticaTip {
    double deflection; ///< v(L) / L, along the load
    double shortening; ///< (L - x(L)) / L
    double angle;      ///< theta(L), rad
};

namespace detail {
struct ElasticaEnd {
    double dtheta, theta, x, y;
};
// Integrates from s = 0 to 1 with theta'(0) = k0.
inline ElasticaEnd shootElastica(double load, double k0, int steps = 4000) {
    const double h = 1.0 / steps;
    double th = 0, k = k0, x = 0, y = 0;
    auto f = [&](double t, double kk, double out[4]) {
        out[0] = kk;                     // theta'
        out[1] = -load * std::cos(t);    // theta''
        out[2] = std::cos(t);            // x'
        out[3] = std::sin(t);            // y'
    };
    for (int i = 0; i < steps; ++i) {
        double a[4], b[4], c[4], d[4];
        f(th, k, a);
        f(th + 0.5 * h * a[0], k + 0.5 * h * a[1], b);
        f(th + 0.5 * h * b[0], k + 0.5 * h * b[1], c);
        f(th + h * c[0], k + h * c[1], d);
        th += h / 6 * (a[0] + 2 * b[0] + 2 * c[0] + d[0]);
        k += h / 6 * (a[1] + 2 * b[1] + 2 * c[1] + d[1]);
        x += h / 6 * (a[2] + 2 * b[2] + 2 * c[2] + d[2]);
        y += h / 6 * (a[3] + 2 * b[3] + 2 * c[3] + d[3]);
    }
    return {k, th, x, y};
}
} // namespace detail

/** Tip of the elastica for the load parameter PL^2/EI = @p load (> 0; the
tip angle stays below pi/2, which holds for every load). */
inline ElasticaTip elasticaTip(double load) {
    // theta'(1) decreases with k0 on [0, load]: k0 = load (linear theory
    // with cos = 1) overshoots, k0 = 0 undershoots.
    double lo = 0, hi = load;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * load; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (detail::shootElastica(load, mid).dtheta > 0)
            hi = mid;
        else
            lo = mid;
    }
    const detail::ElasticaEnd e = detail::shootElastica(load, 0.5 * (lo + hi));
    return {e.y, 1 - e.x, e.theta};
}

} // namespace flexbeam::reference
#endif
