#ifndef FLEXBEAM_TESTS_NON_UNIFORM_CANTILEVER_H
#define FLEXBEAM_TESTS_NON_UNIFORM_CANTILEVER_H
// Natural frequencies of non-uniform Euler-Bernoulli cantilevers without
// finite elements, kept apart from the code they check. Used by the tests
// and by the non-uniform validation.
//
// 1. Stepped beams (uniform segments, not rotating): the closed-form
//    frequency equation. In a segment of stiffness EI, mass per length rho
//    and length l, with beta^4 = rho omega^2 / EI, the state (w, w', M, Q),
//    M = EI w'', Q = M', is carried across by the Krylov-Duncan functions
//    S, T, U, V of beta l (S = (cosh + cos)/2, T = (sinh + sin)/2,
//    U = (cosh - cos)/2, V = (sinh - sin)/2); the state is continuous at a
//    step. Clamped root (w = w' = 0), free tip (M = Q = 0): the frequencies
//    are the roots of the 2 x 2 determinant of the tip's (M, Q) against the
//    root's (M, Q).
// 2. Any rho(x), EI(x), spinning at Omega about an axis normal to the beam
//    at distance r from its root: shooting on
//        (EI w'')'' - (N w')' - c rho Omega^2 w = rho omega^2 w,
//        N(x) = Omega^2 int_x^L rho(s) (r + s) ds,
//    c = 0 flapwise (out of the plane of rotation), c = 1 lead-lag (in it),
//    with the first-order system w' = t, t' = M / EI, M' = S + N t,
//    S' = rho (omega^2 + c Omega^2) w, N' = -Omega^2 rho (r + x), RK4 on each
//    interval between breaks (where a property jumps) so that no step
//    straddles a jump. Clamped root, free tip: M(L) = S(L) = 0.

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace flexbeam::reference {

struct UniformSegment {
    double length; ///< m
    double EI;     ///< N m^2
    double rho;    ///< kg/m
};

// The tip's (M, Q) for root state (0, 0, M0, Q0) at frequency omega: the
// columns of the frequency matrix.
inline void steppedTipResponse(const std::vector<UniformSegment>& segs, double omega,
                               double M0, double Q0, double& Mt, double& Qt) {
    double y[4] = {0, 0, M0, Q0};
    for (const UniformSegment& s : segs) {
        const double b = std::pow(s.rho * omega * omega / s.EI, 0.25), z = b * s.length;
        const double S = 0.5 * (std::cosh(z) + std::cos(z)),
                     T = 0.5 * (std::sinh(z) + std::sin(z)),
                     U = 0.5 * (std::cosh(z) - std::cos(z)),
                     V = 0.5 * (std::sinh(z) - std::sin(z));
        const double w = y[0], t = y[1], M = y[2], Q = y[3], EI = s.EI;
        y[0] = S * w + T * t / b + U * M / (EI * b * b) + V * Q / (EI * b * b * b);
        y[1] = b * V * w + S * t + T * M / (EI * b) + U * Q / (EI * b * b);
        y[2] = EI * b * b * U * w + EI * b * V * t + S * M + T * Q / b;
        y[3] = EI * b * b * b * T * w + EI * b * b * U * t + b * V * M + S * Q;
    }
    Mt = y[2];
    Qt = y[3];
}

inline double steppedDeterminant(const std::vector<UniformSegment>& segs, double omega) {
    double a1, a2, b1, b2;
    steppedTipResponse(segs, omega, 1, 0, a1, a2);
    steppedTipResponse(segs, omega, 0, 1, b1, b2);
    return a1 * b2 - a2 * b1;
}

// Roots of f in beta = (omega / omegaScale)^(1/2), scanned from beta0 in
// steps dBeta, bisected to round-off. Returns the first k omega.
inline std::vector<double> frequencyRoots(const std::function<double(double)>& f,
                                          double omegaScale, int k, double beta0 = 0.3,
                                          double dBeta = 0.02) {
    std::vector<double> roots;
    auto at = [&](double beta) { return f(omegaScale * beta * beta); };
    double lo = beta0, flo = at(lo);
    for (int guard = 0; int(roots.size()) < k; ++guard) {
        if (guard > 100000)
            throw std::runtime_error("frequencyRoots: no root found");
        const double hi = lo + dBeta, fhi = at(hi);
        if ((flo < 0) != (fhi < 0)) {
            double a = lo, b = hi, fa = flo;
            for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
                const double m = 0.5 * (a + b), fm = at(m);
                if ((fm < 0) == (fa < 0)) {
                    a = m;
                    fa = fm;
                } else {
                    b = m;
                }
            }
            const double beta = 0.5 * (a + b);
            roots.push_back(omegaScale * beta * beta);
        }
        lo = hi;
        flo = fhi;
    }
    return roots;
}

// The first k clamped-free frequencies (rad/s) of a stepped beam.
inline std::vector<double> steppedFrequencies(const std::vector<UniformSegment>& segs,
                                              int k) {
    double L = 0;
    for (const auto& s : segs)
        L += s.length;
    const double scale = std::sqrt(segs[0].EI / (segs[0].rho * L * L * L * L));
    return frequencyRoots([&](double w) { return steppedDeterminant(segs, w); }, scale,
                          k);
}

struct NonUniformCantilever {
    double length = 1;                 ///< L, m
    std::function<double(double)> EI;  ///< N m^2
    std::function<double(double)> rho; ///< kg/m
    std::vector<double> breaks;        ///< interior jumps, m
    double spin = 0;                   ///< Omega, rad/s
    double hubRadius = 0;              ///< r, m
    bool leadLag = false;              ///< c = 1 (in the plane of rotation)
    int steps = 4000;                  ///< RK4 steps over [0, L]

    // The root tension N(0) = Omega^2 int_0^L rho (r + s) ds (Gauss on 64
    // panels per interval: far below the shooting's error).
    double rootTension() const {
        static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                     0.5384693101056831, 0.9061798459386640};
        static const double gw[5] = {0.2369268850561891, 0.4786286704993665,
                                     0.5688888888888889, 0.4786286704993665,
                                     0.2369268850561891};
        double sum = 0;
        const std::vector<double> cuts = intervals();
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            for (int p = 0; p < 64; ++p) {
                const double a = cuts[i] + (cuts[i + 1] - cuts[i]) * p / 64,
                             b = cuts[i] + (cuts[i + 1] - cuts[i]) * (p + 1) / 64,
                             h = 0.5 * (b - a);
                for (int g = 0; g < 5; ++g) {
                    const double x = a + h * (1 + gx[g]);
                    sum += h * gw[g] * rho(x) * (hubRadius + x);
                }
            }
        return spin * spin * sum;
    }

    std::vector<double> intervals() const {
        std::vector<double> c{0.0};
        c.insert(c.end(), breaks.begin(), breaks.end());
        c.push_back(length);
        return c;
    }

    // Tip (M, S) of the solution with root state (0, 0, M0, S0).
    void tip(double omega, double M0, double S0, double N0, double& Mt,
             double& St) const {
        double y[5] = {0, 0, M0, S0, N0};
        const double w2 = omega * omega + (leadLag ? spin * spin : 0.0), W2 = spin * spin;
        const std::vector<double> cuts = intervals();
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
            const double a = cuts[i], b = cuts[i + 1];
            const int n = std::max(8, int(std::ceil(steps * (b - a) / length)));
            const double h = (b - a) / n, eps = 1e-12 * (b - a);
            auto f = [&](double x, const double* s, double* d) {
                const double xe =
                    std::min(std::max(x, a + eps), b - eps); // inside the interval
                const double r = rho(xe);
                d[0] = s[1];
                d[1] = s[2] / EI(xe);
                d[2] = s[3] + s[4] * s[1];
                d[3] = r * w2 * s[0];
                d[4] = -W2 * r * (hubRadius + x);
            };
            double k1[5], k2[5], k3[5], k4[5], t[5];
            for (int j = 0; j < n; ++j) {
                const double x = a + j * h;
                f(x, y, k1);
                for (int m = 0; m < 5; ++m)
                    t[m] = y[m] + 0.5 * h * k1[m];
                f(x + 0.5 * h, t, k2);
                for (int m = 0; m < 5; ++m)
                    t[m] = y[m] + 0.5 * h * k2[m];
                f(x + 0.5 * h, t, k3);
                for (int m = 0; m < 5; ++m)
                    t[m] = y[m] + h * k3[m];
                f(x + h, t, k4);
                for (int m = 0; m < 5; ++m)
                    y[m] += h / 6 * (k1[m] + 2 * k2[m] + 2 * k3[m] + k4[m]);
            }
        }
        Mt = y[2];
        St = y[3];
    }

    double determinant(double omega) const {
        const double N0 = rootTension();
        double a1, a2, b1, b2;
        tip(omega, 1, 0, N0, a1, a2);
        tip(omega, 0, 1, N0, b1, b2);
        return a1 * b2 - a2 * b1;
    }

    // The first k frequencies, rad/s, ascending.
    std::vector<double> frequencies(int k) const {
        const double L = length;
        const double scale = std::sqrt(EI(0) / (rho(0) * L * L * L * L));
        return frequencyRoots([&](double w) { return determinant(w); }, scale, k);
    }
};

} // namespace flexbeam::reference
#endif
