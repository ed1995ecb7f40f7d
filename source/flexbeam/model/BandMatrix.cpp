#include "flexbeam/model/BandMatrix.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {

BandMatrix::BandMatrix(int n, int kd)
    : n_(n), kd_(kd), data_(std::size_t(std::max(n, 0)) * (2 * std::max(kd, 0) + 1), 0.0) {
    assert(n >= 0 && kd >= 0);
}

double BandMatrix::operator()(int i, int j) const {
    if (std::abs(i - j) > kd_) return 0.0;
    return at(i, j);
}

void BandMatrix::add(int i, int j, double value) {
    assert(i >= 0 && i < n_ && j >= 0 && j < n_ && std::abs(i - j) <= kd_);
    at(i, j) += value;
}

Eigen::VectorXd BandMatrix::operator*(const Eigen::VectorXd& x) const {
    assert(x.size() == n_);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(n_);
    for (int i = 0; i < n_; ++i) {
        const int j0 = std::max(0, i - kd_), j1 = std::min(n_ - 1, i + kd_);
        double s = 0;
        for (int j = j0; j <= j1; ++j) s += at(i, j) * x[j];
        y[i] = s;
    }
    return y;
}

Eigen::VectorXd BandMatrix::transposeTimes(const Eigen::VectorXd& x) const {
    assert(x.size() == n_);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(n_);
    for (int i = 0; i < n_; ++i) {
        const int j0 = std::max(0, i - kd_), j1 = std::min(n_ - 1, i + kd_);
        for (int j = j0; j <= j1; ++j) y[j] += at(i, j) * x[i];
    }
    return y;
}

double BandMatrix::bilinear(const Eigen::VectorXd& x, const Eigen::VectorXd& y) const {
    double s = 0;
    for (int i = 0; i < n_; ++i) {
        const int j0 = std::max(0, i - kd_), j1 = std::min(n_ - 1, i + kd_);
        double r = 0;
        for (int j = j0; j <= j1; ++j) r += at(i, j) * y[j];
        s += x[i] * r;
    }
    return s;
}

BandMatrix BandMatrix::transposed() const {
    BandMatrix t(n_, kd_);
    for (int i = 0; i < n_; ++i)
        for (int j = std::max(0, i - kd_); j <= std::min(n_ - 1, i + kd_); ++j)
            t.at(j, i) = at(i, j);
    return t;
}

BandMatrix& BandMatrix::operator+=(const BandMatrix& other) {
    if (other.n_ != n_ || other.kd_ != kd_)
        throw std::invalid_argument("BandMatrix::operator+=: shapes differ");
    for (std::size_t k = 0; k < data_.size(); ++k) data_[k] += other.data_[k];
    return *this;
}

BandMatrix& BandMatrix::operator*=(double s) {
    for (double& v : data_) v *= s;
    return *this;
}

double BandMatrix::maxAbs() const {
    double m = 0;
    for (double v : data_) m = std::max(m, std::abs(v));
    return m;
}

Eigen::MatrixXd BandMatrix::toDense() const {
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n_, n_);
    for (int i = 0; i < n_; ++i)
        for (int j = std::max(0, i - kd_); j <= std::min(n_ - 1, i + kd_); ++j)
            d(i, j) = at(i, j);
    return d;
}

BandCholesky::BandCholesky(const BandMatrix& a)
    : n_(a.size()), kd_(a.halfBandwidth()), l_(std::size_t(a.size()) * (a.halfBandwidth() + 1), 0.0) {
    for (int j = 0; j < n_; ++j) {
        double d = a(j, j);
        for (int k = std::max(0, j - kd_); k < j; ++k) d -= lAt(j, k) * lAt(j, k);
        if (!(d > 0.0))
            throw std::runtime_error("BandCholesky: matrix is not positive definite (pivot " +
                                     std::to_string(j) + " = " + std::to_string(d) + ")");
        const double ljj = std::sqrt(d);
        lAt(j, j) = ljj;
        for (int i = j + 1; i <= std::min(n_ - 1, j + kd_); ++i) {
            double s = a(i, j);
            for (int k = std::max(0, i - kd_); k < j; ++k) s -= lAt(i, k) * lAt(j, k);
            lAt(i, j) = s / ljj;
        }
    }
}

Eigen::VectorXd BandCholesky::solve(const Eigen::VectorXd& b) const {
    assert(b.size() == n_);
    Eigen::VectorXd x = b;
    for (int i = 0; i < n_; ++i) { // L y = b
        double s = x[i];
        for (int k = std::max(0, i - kd_); k < i; ++k) s -= lAt(i, k) * x[k];
        x[i] = s / lAt(i, i);
    }
    for (int i = n_ - 1; i >= 0; --i) { // L^T x = y
        double s = x[i];
        for (int k = i + 1; k <= std::min(n_ - 1, i + kd_); ++k) s -= lAt(k, i) * x[k];
        x[i] = s / lAt(i, i);
    }
    return x;
}

Eigen::MatrixXd BandCholesky::solve(const Eigen::MatrixXd& b) const {
    Eigen::MatrixXd x(b.rows(), b.cols());
    for (int c = 0; c < b.cols(); ++c) x.col(c) = solve(Eigen::VectorXd(b.col(c)));
    return x;
}

} // namespace flexbeam
