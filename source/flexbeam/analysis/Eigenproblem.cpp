// The modal analysis's eigen-solver on matrices alone (Eigenproblem.h).
#include "flexbeam/analysis/Eigenproblem.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {

namespace {

// Balancing (Parlett & Reinsch, as LAPACK's dgebal without permutations):
// multiplies s (the diagonal similarity S^-1 A S accumulated in @p B) by
// powers of 2 until every row and column of B have comparable norms off the
// diagonal. The eigenvalues are unchanged; the eigenvalues of the small
// modes of a stiff first-order system, whose matrix holds entries from
// omega_1 to omega_max^2, become accurate to round-off relative to their own
// size instead of to omega_max.
void balance(Eigen::MatrixXd& B, Eigen::VectorXd& s) {
    const Eigen::Index n = B.rows();
    const double radix = 2.0;
    bool converged = false;
    for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
        converged = true;
        for (Eigen::Index i = 0; i < n; ++i) {
            double c = 0, r = 0;
            for (Eigen::Index j = 0; j < n; ++j)
                if (j != i) {
                    c += std::abs(B(j, i));
                    r += std::abs(B(i, j));
                }
            if (c == 0 || r == 0)
                continue;
            double g = r / radix, f = 1, sum = c + r;
            while (c < g) {
                f *= radix;
                c *= radix * radix;
            }
            g = r * radix;
            while (c >= g) {
                f /= radix;
                c /= radix * radix;
            }
            if ((c + r) / f < 0.95 * sum) {
                converged = false;
                // Column i times f, row i over f: S_ii times f.
                B.row(i) /= f;
                B.col(i) *= f;
                s[i] *= f;
            }
        }
    }
}

} // namespace

EigenDecomposition solveEigenproblem(const Eigen::MatrixXd& A, const Eigen::VectorXd& scales) {
    const Eigen::Index n = A.rows();
    if (A.cols() != n)
        throw std::invalid_argument("flexbeam::solveEigenproblem: the matrix must be square, got " +
                                    std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
    if (!A.allFinite())
        throw std::invalid_argument(
            "flexbeam::solveEigenproblem: the matrix has a value that is not finite");
    Eigen::VectorXd s = scales.size() == 0 ? Eigen::VectorXd::Ones(n) : scales;
    if (s.size() != n)
        throw std::invalid_argument("flexbeam::solveEigenproblem: " + std::to_string(s.size()) +
                                    " scales for a " + std::to_string(n) + " x " +
                                    std::to_string(n) + " matrix");
    for (Eigen::Index i = 0; i < n; ++i)
        if (!(s[i] > 0) || !std::isfinite(s[i]))
            throw std::invalid_argument("flexbeam::solveEigenproblem: scale " + std::to_string(i) +
                                        " must be positive and finite, got " +
                                        std::to_string(s[i]));
    EigenDecomposition out;
    if (n == 0)
        return out;
    // S^-1 A S: entry (i, j) times s_j / s_i.
    Eigen::MatrixXd B = A;
    for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = 0; i < n; ++i)
            B(i, j) *= s[j] / s[i];
    balance(B, s);
    Eigen::EigenSolver<Eigen::MatrixXd> es(B, true);
    if (es.info() != Eigen::Success)
        throw std::runtime_error("flexbeam::solveEigenproblem: the eigen-solver did not converge");
    out.values = es.eigenvalues();
    out.vectors = es.eigenvectors();
    for (Eigen::Index k = 0; k < n; ++k) {
        out.vectors.col(k).array() *= s.array().cast<std::complex<double>>();
        const double norm = out.vectors.col(k).norm();
        if (norm > 0)
            out.vectors.col(k) /= norm;
    }
    return out;
}

double modalAssurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
    if (a.size() != b.size())
        throw std::invalid_argument("flexbeam::modalAssurance: shapes of different sizes (" +
                                    std::to_string(a.size()) + " and " +
                                    std::to_string(b.size()) + ")");
    const double aa = a.squaredNorm(), bb = b.squaredNorm();
    if (!(aa > 0) || !(bb > 0))
        return 0;
    return std::norm(a.dot(b)) / (aa * bb);
}

} // namespace flexbeam
