#ifndef FLEXBEAM_DETAIL_QUADRATURE_H
#define FLEXBEAM_DETAIL_QUADRATURE_H
// Gauss-Legendre quadrature and element-assembly helpers of the physics core;
// not part of the public API.

#include "flexbeam/model/BandMatrix.h"

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace flexbeam::detail {

// 5-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 9.
constexpr int kGauss = 5;
constexpr double kGaussX[kGauss] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                    0.5384693101056831, 0.9061798459386640};
constexpr double kGaussW[kGauss] = {0.2369268850561891, 0.4786286704993665,
                                    0.5688888888888889, 0.4786286704993665,
                                    0.2369268850561891};

// int_a^b fn(x) dx with the 5-point rule.
template <class Fn> double gaussIntegral(double a, double b, Fn&& fn) {
    double s = 0;
    const double h = 0.5 * (b - a);
    for (int g = 0; g < kGauss; ++g)
        s += h * kGaussW[g] * fn(a + h * (1 + kGaussX[g]));
    return s;
}

// The intervals of element integrals on [from, L]: the element @p nodes
// (0 = nodes[0] < ... < nodes[n] = L) and the @p breaks of a piecewise
// density or section, sorted, cuts closer than 1e-12 L merged. With no
// breaks and from = 0 these are the nodes themselves.
inline std::vector<double> integrationCuts(const std::vector<double>& nodes,
                                           const std::vector<double>& breaks,
                                           double from = 0) {
    const double L = nodes.back();
    std::vector<double> cuts = nodes;
    cuts.insert(cuts.end(), breaks.begin(), breaks.end());
    if (from > 0)
        cuts.push_back(from);
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> br;
    for (double c : cuts)
        if (c >= from && c <= L && (br.empty() || c - br.back() > 1e-12 * L))
            br.push_back(c);
    br.back() = L;
    return br;
}

// Adds scale * a^T b to B for the entries whose global indices are valid.
template <int NA, int NB>
void addOuter(BandMatrix& B, const int (&ia)[NA], const double (&a)[NA],
              const int (&ib)[NB], const double (&b)[NB], double scale) {
    for (int r = 0; r < NA; ++r) {
        if (ia[r] < 0)
            continue;
        for (int c = 0; c < NB; ++c) {
            if (ib[c] < 0)
                continue;
            B.add(ia[r], ib[c], scale * a[r] * b[c]);
        }
    }
}

template <int N>
void addRow(Eigen::VectorXd& v, const int (&idx)[N], const double (&a)[N], double scale) {
    for (int r = 0; r < N; ++r)
        if (idx[r] >= 0)
            v[idx[r]] += scale * a[r];
}

template <int N>
double dotRow(const int (&idx)[N], const double (&a)[N], const Eigen::VectorXd& q) {
    double s = 0;
    for (int r = 0; r < N; ++r)
        if (idx[r] >= 0)
            s += a[r] * q[idx[r]];
    return s;
}

} // namespace flexbeam::detail
#endif
