#ifndef FLEXBEAM_TESTS_CLOSED_FORMS_H
#define FLEXBEAM_TESTS_CLOSED_FORMS_H
// Closed-form and tabulated reference solutions, kept apart from the code
// they check. Each says where it comes from.

#include <cmath>
#include <stdexcept>
#include <vector>

namespace flexbeam::reference {

// Clamped-free Euler-Bernoulli beam with a tip point mass, mass ratio
// mu = m_t / (rho L): frequency equation (source/DESIGN.md section 6; e.g. Blevins,
// "Formulas for natural frequency and mode shape", table 8-8)
//   1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0,
// omega = b^2 sqrt(EI / (rho L^4)).
inline double tipMassFrequencyFunction(double b, double mu) {
    return 1 + std::cos(b) * std::cosh(b) +
           mu * b * (std::cos(b) * std::sinh(b) - std::sin(b) * std::cosh(b));
}

// The first k roots b_i of the frequency equation, by scanning and bisection.
inline std::vector<double> tipMassFrequencyRoots(double mu, int k) {
    std::vector<double> roots;
    const double db = 1e-3;
    double a = 1e-6, fa = tipMassFrequencyFunction(a, mu);
    while (int(roots.size()) < k) {
        const double b = a + db, fb = tipMassFrequencyFunction(b, mu);
        if (fa * fb < 0) {
            double lo = a, hi = b, flo = fa;
            for (int it = 0; it < 200; ++it) {
                const double m = 0.5 * (lo + hi), fm = tipMassFrequencyFunction(m, mu);
                if ((fm < 0) == (flo < 0)) {
                    lo = m;
                    flo = fm;
                } else {
                    hi = m;
                }
            }
            roots.push_back(0.5 * (lo + hi));
        }
        a = b;
        fa = fb;
        if (a > 100) throw std::runtime_error("tipMassFrequencyRoots: no convergence");
    }
    return roots;
}

// Cantilever under a transverse tip force P: w(L) = P L^3 / (3 EI),
// psi(L) = P L^2 / (2 EI). Under a uniform load q: w(L) = q L^4 / (8 EI).
inline double tipLoadDeflection(double P, double L, double EI) { return P * L * L * L / (3 * EI); }
inline double tipLoadSlope(double P, double L, double EI) { return P * L * L / (2 * EI); }
inline double uniformLoadDeflection(double q, double L, double EI) {
    return q * L * L * L * L / (8 * EI);
}

// Fundamental flapwise frequency of a uniform cantilever rotating about an
// axis through its root (hub radius 0), nondimensional
// lambda = omega sqrt(rho L^4 / EI) against the nondimensional speed
// T = Omega sqrt(rho L^4 / EI). Wright, Smith, Thresher & Wang, "Vibration
// modes of centrifugally stiffened beams", J. Appl. Mech. 49 (1982) 197-202,
// Table 1 (also reproduced by Banerjee, J. Sound Vib. 233 (2000) 857-875).
// For the in-plane (lead-lag) motion that flexbeam models, the second-order
// (CCM) theory gives omega_inplane^2 = omega_flap^2 - Omega^2.
struct RotatingCantileverEntry {
    double speed;
    double lambda1;
};
inline std::vector<RotatingCantileverEntry> rotatingCantileverTable() {
    return {{0, 3.5160}, {1, 3.6817}, {2, 4.1373}, {3, 4.7973},
            {4, 5.5850}, {5, 6.4495}, {10, 11.2023}};
}

// The same table, first three flapwise modes (lambda_1..3), T = 0..12.
struct WrightRow {
    double speed;     ///< T
    double lambda[3]; ///< lambda_1, lambda_2, lambda_3
};
inline std::vector<WrightRow> wrightFlapwiseTable() {
    return {{0, {3.5160, 22.0345, 61.6972}},  {1, {3.6816, 22.1810, 61.8418}},
            {2, {4.1373, 22.6149, 62.2732}},  {3, {4.7973, 23.3203, 62.9850}},
            {4, {5.5850, 24.2733, 63.9668}},  {5, {6.4495, 25.4461, 65.2050}},
            {6, {7.3604, 26.8091, 66.6840}},  {8, {9.2568, 29.9954, 70.2930}},
            {10, {11.2023, 33.6404, 74.6493}}, {12, {13.1702, 37.6031, 79.6145}}};
}

} // namespace flexbeam::reference
#endif
