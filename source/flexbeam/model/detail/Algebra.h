#ifndef FLEXBEAM_DETAIL_ALGEBRA_H
#define FLEXBEAM_DETAIL_ALGEBRA_H
// The few matrix operations the equations of motion need, for both storages
// of the operators: banded (the FE DOFs) and dense k x k (modal
// coordinates). Not part of the public API.

#include "flexbeam/model/BandMatrix.h"

#include <Eigen/Core>
#include <utility>

namespace flexbeam::detail {

/** Dense Cholesky with the BandCholesky interface. */
struct DenseCholesky {
    Eigen::MatrixXd l;
    DenseCholesky() = default;
    explicit DenseCholesky(const Eigen::MatrixXd& a);
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
};

inline Eigen::VectorXd mul(const BandMatrix& a, const Eigen::VectorXd& x) {
    return a * x;
}
inline Eigen::VectorXd mul(const Eigen::MatrixXd& a, const Eigen::VectorXd& x) {
    return a * x;
}
inline Eigen::VectorXd mulT(const BandMatrix& a, const Eigen::VectorXd& x) {
    return a.transposeTimes(x);
}
inline Eigen::VectorXd mulT(const Eigen::MatrixXd& a, const Eigen::VectorXd& x) {
    return a.transpose() * x;
}
inline double bil(const BandMatrix& a, const Eigen::VectorXd& x,
                  const Eigen::VectorXd& y) {
    return a.bilinear(x, y);
}
inline double bil(const Eigen::MatrixXd& a, const Eigen::VectorXd& x,
                  const Eigen::VectorXd& y) {
    return x.dot(a * y);
}
inline bool isEmpty(const BandMatrix& a) {
    return a.size() == 0;
}
inline bool isEmpty(const Eigen::MatrixXd& a) {
    return a.size() == 0;
}
inline int rowsOf(const BandMatrix& a) {
    return a.size();
}
inline int rowsOf(const Eigen::MatrixXd& a) {
    return int(a.rows());
}
inline double maxAbs(const BandMatrix& a) {
    return a.maxAbs();
}
inline double maxAbs(const Eigen::MatrixXd& a) {
    return a.size() == 0 ? 0.0 : a.cwiseAbs().maxCoeff();
}
inline BandMatrix transposed(const BandMatrix& a) {
    return a.transposed();
}
inline Eigen::MatrixXd transposed(const Eigen::MatrixXd& a) {
    return a.transpose();
}

/** a += s b, where an empty matrix stands for zero (of the other's shape). */
template <class Mat> void accumulate(Mat& a, const Mat& b, double s = 1.0) {
    if (isEmpty(b) || s == 0.0)
        return;
    Mat t = b;
    t *= s;
    if (isEmpty(a))
        a = std::move(t);
    else
        a += t;
}

/** a += s b for vectors, an empty vector standing for zero. */
inline void accumulate(Eigen::VectorXd& a, const Eigen::VectorXd& b, double s = 1.0) {
    if (b.size() == 0 || s == 0.0)
        return;
    if (a.size() == 0)
        a = s * b;
    else
        a += s * b;
}

/** @p a, or an empty matrix if every entry is zero (absent terms cost nothing). */
template <class Mat> Mat pruned(Mat a) {
    return maxAbs(a) == 0.0 ? Mat() : std::move(a);
}
inline Eigen::VectorXd pruned(Eigen::VectorXd a) {
    return a.size() == 0 || a.cwiseAbs().maxCoeff() == 0.0 ? Eigen::VectorXd() : std::move(a);
}

} // namespace flexbeam::detail
#endif
