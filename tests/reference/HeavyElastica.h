#ifndef FLEXBEAM_TESTS_REFERENCE_HEAVY_ELASTICA_H
#define FLEXBEAM_TESTS_REFERENCE_HEAVY_ELASTICA_H
// Large-deflection static equilibrium of a uniform, inextensible Euler-Bernoulli
// cantilever under its own weight and an optional dead tip force: an independent
// reference (standard library only) for the "heavy elastica".
//
// Setup. Arc length s in [0, L], clamped at s = 0 with the tangent along +x.
// Gravity along -y, weight q per unit length (N/m); a dead tip force P along -y
// (N) at s = L; bending stiffness EI (N m^2). theta(s) is the tangent's angle
// from +x (counter-clockwise positive), so x' = cos(theta), y' = sin(theta),
// and the beam droops: theta < 0.
//
// Moment balance. Cut the beam at s and take moments about (x(s), y(s)) of the
// loads on the outboard part [s, L]. A downward force f at horizontal lever
// dx > 0 has the moment (dx, dy) x (0, -f) = -f dx (clockwise). The internal
// moment M(s) = EI theta'(s) (exerted by the outboard part on the inboard one)
// equals the moment of the outboard loads:
//   EI theta'(s) = M(s) = -[ q Int_s^L (x(t) - x(s)) dt + P (x(L) - x(s)) ].
// Differentiating with x'(s) = cos(theta(s)):
//   EI theta''(s) = (q (L - s) + P) cos(theta(s)),
//   theta(0) = 0 (clamp),  theta'(L) = 0 (free tip: M(L) = 0).
// Small-deflection check: with x ~ s, y'' = theta' = M / EI gives
//   y(L) = -(q L^4 / (8 EI) + P L^3 / (3 EI)).
//
// Nondimensional form (s in units of L, lengths in units of L):
//   theta'' = (alpha (1 - s) + beta) cos(theta),  alpha = q L^3 / EI,
//   beta = P L^2 / EI;  theta(0) = 0, theta'(1) = 0.
//
// Method: shooting on the unknown k0 = theta'(0), integrating (theta, theta',
// x, y) with fixed-step RK4 over `steps` steps, and bisection on k0.
// Bracket: for k0 = 0, theta''(0) = alpha + beta > 0 so theta' turns positive
// at once (k0 too large); for k0 = -(alpha/2 + beta) (the linear root
// curvature), theta'(1) = k0 + Int_0^1 (alpha(1-s)+beta) cos(theta) <= 0
// (k0 too small). While -pi/2 < theta <= 0, cos(theta) increases with theta,
// so by comparison theta(s) and theta'(s) both increase with k0. A shot is
// classified "too large" if theta' >= 0 is reached (at an interior step or at
// s = 1) while theta > -pi/2, and "too small" otherwise (theta'(1) < 0, or
// theta passed -pi/2). That classification is monotone in k0, so bisection
// converges to the physical root (theta monotone decreasing, in (-pi/2, 0])
// and never wanders to the spurious roots with theta beyond -pi/2 or with
// theta' changing sign, which the raw residual theta'(1) also has at large
// loads.
//
// Validity: q >= 0, P >= 0. Near the hanging state theta = -pi/2 + phi with
// phi'' ~ (alpha (1 - s) + beta) phi, so the sensitivity d theta'(1) / d k0
// grows exponentially, roughly like exp((2/3) sqrt(alpha)) or exp(sqrt(beta)).
// Forward shooting in double precision therefore resolves alpha up to ~800 and
// beta up to ~400 (checked; the brief needs 100 and 10); beyond that
// `converged` comes back false.
//
// Checks made (throwaway drivers in /tmp, not in the repository), steps = 4000
// unless said, all differences in units of L:
//  - small loads: alpha = 1e-4 gives y(L) / (-alpha L / 8) - 1 = -1.3e-10;
//    beta = 1e-4 gives y(L) / (-beta L / 3) - 1 = -1.1e-9; both together
//    -2.0e-9 (the O(load^2) nonlinearity; the brief asked for < 1e-6);
//  - q = 0, tip-load elastica (Bisshopp & Drucker 1945): beta = 1 gives
//    -y(L)/L = 0.3017208, beta = 3 gives 0.6032534 (tabulated 0.30172,
//    0.60325); beta = 100 gives x(L)/L = 0.14142136 and 1 + y(L)/L =
//    0.05857865, against the hanging asymptotes sqrt(2/beta) and
//    (2 - sqrt 2)/sqrt(beta) (0.14142136, 0.05857864);
//  - steps 4000 -> 8000 at alpha = 30 (x = 0.34276368, y = -0.87309242,
//    theta = -1.44813693): changes 4.4e-15, 5.0e-15, 5.3e-15 rad (round-off;
//    1000 -> 2000 changes ~1e-12: RK4's h^4);
//  - an independent energy minimisation (4000 rigid links joined by rotational
//    springs EI/ds, damped Newton, Richardson with 2000 links) for alpha in
//    {1, 10, 30, 100}, beta in {1, 3, 10} and (30, 3), (100, 10): tips agree
//    to <= 4e-13; this checks the signs and the moment balance themselves;
//  - an independent backward shooting on theta(L) (integrating theta + pi/2
//    from the tip to keep precision near the vertical): agrees to < 1e-13 for
//    alpha <= 100, beta <= 100, and to 2e-10 (x, y) and 2e-9 (angle) at 800;
//  - theta stays above -pi/2 all along: theta(L) + pi/2 = 6.7e-3 at
//    alpha = 100, 0.14 at beta = 10, 2.8e-3 at (alpha, beta) = (100, 10).

#include <cmath>
#include <limits>

namespace flexbeam::reference {

struct HeavyElasticaSolution {
    double tipX;     ///< x(L) - x(0), m
    double tipY;     ///< y(L) - y(0), m (negative: the beam droops)
    double tipAngle; ///< theta(L), rad (in (-pi/2, 0])
    bool converged;  ///< shooting bracket closed and residual theta'(L) small
};

namespace detail {

/// End state of one nondimensional shot from s = 0 with theta'(0) = k0.
struct HeavyShot {
    double theta, dtheta, x, y; ///< at the last step reached
    double minTheta;            ///< smallest theta met along the shot
    int status;                 ///< +1: k0 too large, -1: too small
    bool reachedEnd;            ///< integrated all the way to s = 1
};

/// Integrates theta'' = (alpha (1 - s) + beta) cos(theta) from s = 0 to 1
/// (RK4, @p steps steps) with theta(0) = 0, theta'(0) = @p k0, and stops early
/// when the shot is already classified (theta' >= 0 or theta <= -pi/2).
inline HeavyShot shootHeavyElastica(double alpha, double beta, double k0,
                                    int steps = 4000, bool stopEarly = true) {
    const double halfPi = 2 * std::atan(1.0);
    const double h = 1.0 / steps;
    double th = 0, k = k0, x = 0, y = 0;
    double minTh = 0;
    // State derivative at arc length s: (theta', theta'', x', y').
    auto f = [&](double s, double t, double kk, double out[4]) {
        out[0] = kk;
        out[1] = (alpha * (1 - s) + beta) * std::cos(t);
        out[2] = std::cos(t);
        out[3] = std::sin(t);
    };
    for (int i = 0; i < steps; ++i) {
        const double s = i * h;
        double a[4], b[4], c[4], d[4];
        f(s, th, k, a);
        f(s + 0.5 * h, th + 0.5 * h * a[0], k + 0.5 * h * a[1], b);
        f(s + 0.5 * h, th + 0.5 * h * b[0], k + 0.5 * h * b[1], c);
        f(s + h, th + h * c[0], k + h * c[1], d);
        th += h / 6 * (a[0] + 2 * b[0] + 2 * c[0] + d[0]);
        k += h / 6 * (a[1] + 2 * b[1] + 2 * c[1] + d[1]);
        x += h / 6 * (a[2] + 2 * b[2] + 2 * c[2] + d[2]);
        y += h / 6 * (a[3] + 2 * b[3] + 2 * c[3] + d[3]);
        if (th < minTh)
            minTh = th;
        if (th <= -halfPi)
            return {th, k, x, y, minTh, -1, false}; // past vertical
        if (k >= 0 && i + 1 < steps && stopEarly)
            return {th, k, x, y, minTh, +1, false}; // curvature reversed
    }
    return {th, k, x, y, minTh, k >= 0 ? +1 : -1, true};
}

/// Root curvature theta'(0) (nondimensional, in units of 1/L) of the physical
/// solution, by bisection; see the header comment for the bracket.
inline double heavyElasticaRootCurvature(double alpha, double beta, int steps = 4000) {
    double lo = -(0.5 * alpha + beta), hi = 0;
    for (int it = 0; it < 300; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break; // bracket closed to round-off
        if (shootHeavyElastica(alpha, beta, mid, steps).status > 0)
            hi = mid;
        else
            lo = mid;
    }
    // Of the two ends, keep the one with the smaller residual theta'(1).
    const HeavyShot a = shootHeavyElastica(alpha, beta, lo, steps, false);
    const HeavyShot b = shootHeavyElastica(alpha, beta, hi, steps, false);
    return std::fabs(a.dtheta) <= std::fabs(b.dtheta) ? lo : hi;
}

} // namespace detail

/** Tip of a uniform cantilever of bending stiffness @p EI and length @p L,
clamped horizontally at its root, under its own weight @p q (N/m, along -y) and
a dead tip force @p P (N, along -y). Needs EI > 0, L > 0, q >= 0, P >= 0,
steps >= 1; otherwise the result is NaN with converged = false. Converges for
q L^3/EI up to ~800 and P L^2/EI up to ~400 (the brief asked for 100 and 10);
check `converged` beyond. About 300 shots of `steps` RK4 steps each. */
inline HeavyElasticaSolution heavyElastica(double EI, double q, double L, double P = 0,
                                           int steps = 4000) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!(EI > 0) || !(L > 0) || !(q >= 0) || !(P >= 0) || steps < 1)
        return {nan, nan, nan, false};
    const double alpha = q * L * L * L / EI;
    const double beta = P * L * L / EI;
    if (alpha == 0 && beta == 0)
        return {L, 0, 0, true}; // unloaded: straight
    const double k0 = detail::heavyElasticaRootCurvature(alpha, beta, steps);
    const detail::HeavyShot e = detail::shootHeavyElastica(alpha, beta, k0, steps, false);
    const double halfPi = 2 * std::atan(1.0);
    // Accepted if the shot stays above -pi/2 and the residual theta'(1) is
    // small. The bisection leaves the residual at the round-off of k0
    // amplified by d theta'(1) / d k0, which grows exponentially with the
    // load (see the header comment): |theta'(1)| ~ 1e-13 at alpha = 100, 2e-11 at
    // 300, 1e-8 at 800 (tip still within 2e-10 L), 5e-7 at 1000 (garbage:
    // rejected, as is the excursion past -pi/2 that comes with it).
    const double scale = 1 + 0.5 * alpha + beta;
    const bool ok = e.reachedEnd && e.minTheta > -halfPi &&
                    std::fabs(e.dtheta) <= 1e-10 * scale;
    return {L * e.x, L * e.y, e.theta, ok};
}

} // namespace flexbeam::reference
#endif
