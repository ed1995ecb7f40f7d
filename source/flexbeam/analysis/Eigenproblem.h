#ifndef FLEXBEAM_ANALYSIS_EIGENPROBLEM_H
#define FLEXBEAM_ANALYSIS_EIGENPROBLEM_H
/** @file
The eigen-solver of the modal analysis, on matrices alone (no Simbody, no
model): the eigenvalues and eigenvectors of a real state matrix, and the
modal assurance criterion that compares mode shapes. The analyses
(ModalAnalysis.h) build the matrix from a system and hand it over. */

#include <Eigen/Core>

namespace flexbeam {

/** Eigenvalues lambda_k and right eigenvectors v_k of a real square matrix
A (A v_k = lambda_k v_k). */
struct EigenDecomposition {
    Eigen::VectorXcd values;  ///< lambda_k, 1/s for a state matrix
    Eigen::MatrixXcd vectors; ///< v_k as columns, each of unit 2-norm
};

/** Every eigenvalue and right eigenvector of the dense real matrix @p A
(n x n), by Eigen's real Schur decomposition (EigenSolver) of the similar
matrix S^-1 A S, S = diag(@p scales): give each state's typical change (the
finite-difference steps of the linearization) so that positions in metres
and rates in metres per second weigh alike; empty: no scaling. The vectors
are returned in the unscaled coordinates. The scaled matrix is balanced
further (Parlett & Reinsch) so that small eigenvalues of a stiff system are
accurate relative to their own size. Dense, O(n^3), eigenvectors
included: 0.04 s for n = 200, 0.5 s for 500, 4 s for 1 000 on one core of
the machine the README names; beyond about a thousand states a sparse
shift-invert solver for the lowest modes (Spectra, Debian package
libspectra-dev) is the tool. Throws std::invalid_argument for a matrix that
is not square, not finite, or a scale that is not positive and finite, and
std::runtime_error if the solver does not converge. */
EigenDecomposition solveEigenproblem(const Eigen::MatrixXd& A,
                                     const Eigen::VectorXd& scales = Eigen::VectorXd());

/** Modal assurance criterion of two shapes, |a^H b|^2 / ((a^H a)(b^H b)), in
[0, 1]: 1 for the same shape (up to a complex factor), 0 for orthogonal
ones; 0 if either is zero. Throws std::invalid_argument for different sizes. */
double modalAssurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

} // namespace flexbeam
#endif
