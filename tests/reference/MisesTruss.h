#ifndef FLEXBEAM_TESTS_REFERENCE_MISES_TRUSS_H
#define FLEXBEAM_TESTS_REFERENCE_MISES_TRUSS_H
// The von Mises truss in closed form: an independent reference (standard
// library only) for snap-through, limit points and multiple equilibria.
//
// Setup. Two linear springs of stiffness k (N/m) and natural length
// l0 = sqrt(a^2 + h^2) join fixed supports at (-a, 0) and (+a, 0) to an apex at
// (0, h - w) that moves only vertically; w (m) is the apex's downward
// displacement and P (N) a downward dead force on the apex. Write u = h - w.
//
// Equilibrium. Each spring has the length l(w) = sqrt(a^2 + u^2) and the
// tension T = k (l - l0). A spring pulls the apex toward its support, along
// (-+a, -u) / l, so the vertical force balance on the apex is
//   -2 T u / l - P = 0   =>   P(w) = 2 k (l0 - l) u / l.
// The same follows from the total potential Pi(w) = k (l - l0)^2 - P w
// (two springs, the dead load's work), dPi/dw = 0 with dl/dw = -u / l.
// Signs: for 0 < w < 2h, |u| < h so l < l0: both springs are compressed
// (T < 0); for 0 < w < h also u > 0, hence P > 0: a downward force pushes the
// apex down. P(0) = P(h) = P(2h) = 0 (the natural, the flat and the mirrored
// natural states); P < 0 on h < w < 2h and w < 0; P > 0 again beyond w = 2h,
// where the inverted truss hangs in tension. Without cancellation,
//   l0 - l = (l0^2 - l^2) / (l0 + l) = w (2h - w) / (l0 + l),
// so P(w) = 2 k w (2h - w) u / (l (l0 + l)), the form evaluated below.
//
// Stiffness. P = 2 k (l0 u / l - u) and d(u / l)/du = a^2 / l^3, so
//   dP/dw = -dP/du = 2 k (1 - l0 a^2 / l^3),
// which is also d^2 Pi / dw^2: an equilibrium is stable where dP/dw > 0.
// At w = 0 it is 2 k h^2 / l0^2 (the classical 2 k sin^2 of the bar angle).
//
// Limit points (closed form, derived, not solved numerically). dP/dw = 0 at
// l*^3 = l0 a^2, i.e. l* = (l0 a^2)^(1/3) and
//   (h - w_lim)^2 = u*^2 = l*^2 - a^2 = (l0 a^2)^(2/3) - a^2,
//   P_lim = 2 k u* (l0 / l* - 1) = 2 k u* ((l0 / a)^(2/3) - 1).
// Since a < l* < l0, 0 < u* < h: the upper limit point w_lim = h - u* lies in
// (0, h); by the antisymmetry P(h + v) = -P(h - v) the lower one is at
// (h + u*, -P_lim). With X = l0^(2/3), Y = a^(2/3), X^3 - Y^3 = h^2, so
//   X - Y = h^2 / (X^2 + X Y + Y^2),  u*^2 = Y^2 (X - Y),  P_lim = 2 k u* (X - Y) / Y,
// which is how they are evaluated (no cancellation when h << a).
//
// Checks made (throwaway driver in /tmp, not in the repository), with
// a = 1, h = 0.2, k = 1000:
//  - upper limit point w_lim = 0.0852855553115596 m, P_lim = 3.01914740332515 N;
//    the naive forms (l0 a^2)^(2/3) - a^2 and (l0 / l* - 1) agree to 8e-16 m
//    and 4e-15 relative; dP/dw = 0 solved by bisection on (0, h) to 1e-15
//    agrees to 4e-16 m; P(w_lim) - P_lim = -9e-16 N; lower limit point
//    (0.314714444688440, -P_lim);
//  - the sign, by a direct force balance at w = 0.05: T = -8.616 N
//    (compressed), the springs push the apex up with 2.556 N = P(w);
//  - on 400 points of [-h, 3h]: the cancellation-free P(w) against the naive
//    form to 1e-13; P(w) against central differences of k (l - l0)^2 and
//    dP/dw against central differences of P(w), both to 1e-9;
//  - equilibria for P = 0.5 P_lim: 0.0234685262747736 (stable),
//    0.160274752603456 (unstable), 0.417392601676081 (inverted, stable);
//    for P = 1.5 P_lim only 0.444068156969286 (inverted, beyond 2h, stable);
//    for P = 0: 0, h, 2h exactly; for P = P_lim: w_lim and 0.431700650406457;
//    for P = (1 - 1e-6) P_lim: the pair 0.085191289, 0.085379846 and
//    0.431700624; for -P the roots are 2h minus those for P (antisymmetry);
//    residuals |P(w) - P| <= 6e-15 N (3e-13 at the tangent root).

#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <vector>

namespace flexbeam::reference {

struct MisesLimitPoint {
    double w; ///< apex displacement at the limit point, m (downward positive)
    double P; ///< load there, N (downward positive)
};

/// Shallow or deep von Mises truss: half-span @p a, rise @p h, spring
/// stiffness @p k (all > 0). Aggregate: MisesTruss t{a, h, k}.
struct MisesTruss {
    double a; ///< half the distance between the supports, m
    double h; ///< rise of the unloaded apex above the supports, m
    double k; ///< stiffness of each spring, N/m

    /// Natural (unstressed) spring length l0 = sqrt(a^2 + h^2), m.
    double naturalLength() const { return std::hypot(a, h); }

    /// Spring length l(w) = sqrt(a^2 + (h - w)^2), m.
    double length(double w) const { return std::hypot(a, h - w); }

    /// Spring tension T = k (l - l0), N (negative: compressed, 0 < w < 2h).
    double tension(double w) const {
        const double l = length(w);
        return -k * w * (2 * h - w) / (naturalLength() + l);
    }

    /// Equilibrium load P(w) = 2 k (l0 - l) (h - w) / l, N (downward).
    double load(double w) const {
        const double l = length(w);
        return 2 * k * w * (2 * h - w) * (h - w) / (l * (naturalLength() + l));
    }

    /// Tangent stiffness dP/dw = 2 k (1 - l0 a^2 / l^3), N/m.
    double loadSlope(double w) const {
        const double l = length(w);
        return 2 * k * (1 - naturalLength() * a * a / (l * l * l));
    }

    /// Total potential Pi(w) = k (l - l0)^2 - P w, J (dPi/dw = P(w) - P).
    double potential(double w, double P) const {
        const double T = tension(w);
        return T * T / k - P * w;
    }

    /// An equilibrium under a dead load is stable where dP/dw > 0 (marginal at
    /// the limit points, where the sign is round-off).
    bool stable(double w) const { return loadSlope(w) > 0; }

    /// Upper limit point (snap-through): dP/dw = 0 on 0 < w < h, P = P_lim > 0.
    MisesLimitPoint upperLimitPoint() const {
        const double X = std::cbrt(naturalLength() * naturalLength()); // l0^(2/3)
        const double Y = std::cbrt(a * a);                              // a^(2/3)
        const double XmY = h * h / (X * X + X * Y + Y * Y);             // X - Y
        const double u = Y * std::sqrt(XmY);                            // h - w_lim
        return {h - u, 2 * k * u * XmY / Y};
    }

    /// Lower limit point, (h + u*, -P_lim), on h < w < 2h.
    MisesLimitPoint lowerLimitPoint() const {
        const MisesLimitPoint up = upperLimitPoint();
        return {2 * h - up.w, -up.P};
    }

    /// Every equilibrium w in [-h, 3h] under the load @p P, sorted: roots of
    /// P(w) - P found by sign changes on a grid of @p intervals intervals and
    /// bisection to round-off. P(w) has exactly one interior extremum on each
    /// side of w = h, so there are one to three roots; the two that merge at
    /// P = +-P_lim are reported once, as the limit point, when P is within
    /// 1e-12 |P_lim| of it (a grid cannot see a tangent root).
    std::vector<double> equilibria(double P, int intervals = 20000) const {
        const double lo = -h, hi = 3 * h;
        auto f = [&](double w) { return load(w) - P; };
        std::vector<double> roots;
        double w0 = lo, f0 = f(w0);
        if (f0 == 0)
            roots.push_back(w0);
        for (int i = 1; i <= intervals; ++i) {
            const double w1 = lo + (hi - lo) * i / intervals;
            const double f1 = f(w1);
            if (f1 == 0) {
                roots.push_back(w1);
            } else if ((f0 < 0 && f1 > 0) || (f0 > 0 && f1 < 0)) {
                double a0 = w0, b0 = w1, fa = f0;
                for (int it = 0; it < 200; ++it) {
                    const double m = 0.5 * (a0 + b0);
                    if (m <= a0 || m >= b0)
                        break;
                    const double fm = f(m);
                    if (fm == 0) {
                        a0 = b0 = m;
                        break;
                    }
                    if ((fm < 0) == (fa < 0)) {
                        a0 = m;
                        fa = fm;
                    } else {
                        b0 = m;
                    }
                }
                roots.push_back(0.5 * (a0 + b0));
            }
            w0 = w1;
            f0 = f1;
        }
        // Tangent roots at the limit points.
        for (const MisesLimitPoint& lp : {upperLimitPoint(), lowerLimitPoint()}) {
            if (std::fabs(P - lp.P) > 1e-12 * std::fabs(lp.P))
                continue;
            roots.erase(std::remove_if(roots.begin(), roots.end(),
                                       [&](double r) { return std::fabs(r - lp.w) < 1e-5 * h; }),
                        roots.end());
            roots.push_back(lp.w);
        }
        std::sort(roots.begin(), roots.end());
        return roots;
    }
};

} // namespace flexbeam::reference
#endif
