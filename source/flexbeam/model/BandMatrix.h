#ifndef FLEXBEAM_BAND_MATRIX_H
#define FLEXBEAM_BAND_MATRIX_H
/** @file
Square banded matrices and their Cholesky factorization: the storage of every
assembled beam operator (mass, stiffness, geometric stiffness). Products and
solves cost O(n * bandwidth); nothing here is ever stored densely. */

#include <Eigen/Core>
#include <vector>

namespace flexbeam {

/** A square n x n matrix whose entries vanish for |i - j| > halfBandwidth.
Entries are stored row by row, (2 kd + 1) per row. Symmetry is not assumed. */
class BandMatrix {
public:
    BandMatrix() = default;
    /** An all-zero matrix of order @p n (>= 0) and half-bandwidth @p kd (>= 0). */
    BandMatrix(int n, int kd);

    int size() const { return n_; }          ///< order n
    int halfBandwidth() const { return kd_; } ///< kd: A(i, j) = 0 for |i - j| > kd

    /** Entry (i, j); zero outside the band. */
    double operator()(int i, int j) const;
    /** Adds @p value to entry (i, j), which must lie inside the band. */
    void add(int i, int j, double value);

    /** y = A x. */
    Eigen::VectorXd operator*(const Eigen::VectorXd& x) const;
    /** y = A^T x. */
    Eigen::VectorXd transposeTimes(const Eigen::VectorXd& x) const;
    /** x^T A y. */
    double bilinear(const Eigen::VectorXd& x, const Eigen::VectorXd& y) const;

    /** A^T (same band). */
    BandMatrix transposed() const;
    /** A += B; B must have the same order and a half-bandwidth <= kd. */
    BandMatrix& operator+=(const BandMatrix& other);
    /** A *= s. */
    BandMatrix& operator*=(double s);

    /** Largest |entry| (0 for an empty or all-zero matrix). */
    double maxAbs() const;

    /** Dense copy: for tests, diagnostics and set-up (never on the
    right-hand-side path). */
    Eigen::MatrixXd toDense() const;

private:
    int n_ = 0;
    int kd_ = 0;
    std::vector<double> data_;
    double& at(int i, int j) { return data_[std::size_t(i) * (2 * kd_ + 1) + (j - i + kd_)]; }
    double at(int i, int j) const {
        return data_[std::size_t(i) * (2 * kd_ + 1) + (j - i + kd_)];
    }
};

/** Cholesky factorization A = L L^T of a symmetric positive-definite band
matrix; L keeps A's half-bandwidth. Factor O(n kd^2), solve O(n kd). */
class BandCholesky {
public:
    BandCholesky() = default;
    /** Factors @p a, whose lower band is read. Throws std::runtime_error if
    @p a is not positive definite. */
    explicit BandCholesky(const BandMatrix& a);
    /** x = A^-1 b. */
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    /** Solves for every column of @p b. */
    Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
    int size() const { return n_; } ///< order n

private:
    int n_ = 0;
    int kd_ = 0;
    std::vector<double> l_; // row i holds L(i, i-kd .. i)
    double lAt(int i, int j) const { return l_[std::size_t(i) * (kd_ + 1) + (j - i + kd_)]; }
    double& lAt(int i, int j) { return l_[std::size_t(i) * (kd_ + 1) + (j - i + kd_)]; }
};

} // namespace flexbeam
#endif
