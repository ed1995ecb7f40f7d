// BandMatrix and BandCholesky against dense Eigen.
#include "flexbeam/model/BandMatrix.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <random>

using flexbeam::BandCholesky;
using flexbeam::BandMatrix;

namespace {
BandMatrix randomBand(int n, int kd, bool spd, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    BandMatrix a(n, kd);
    for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - kd); j <= std::min(n - 1, i + kd); ++j) {
            if (spd && j < i) continue;
            const double v = u(rng);
            a.add(i, j, v);
            if (spd && j != i) a.add(j, i, v);
        }
    if (spd)
        for (int i = 0; i < n; ++i) a.add(i, i, 4.0 * (kd + 1));
    return a;
}
} // namespace

TEST(BandMatrix, ProductsMatchDense) {
    std::mt19937 rng(7);
    for (int kd : {0, 1, 3, 5}) {
        const int n = 17;
        const BandMatrix a = randomBand(n, kd, false, rng);
        const Eigen::MatrixXd d = a.toDense();
        const Eigen::VectorXd x = Eigen::VectorXd::Random(n), y = Eigen::VectorXd::Random(n);
        EXPECT_LT(((a * x) - d * x).norm(), 1e-13 * (d * x).norm());
        EXPECT_LT((a.transposeTimes(x) - d.transpose() * x).norm(), 1e-13 * x.norm() * d.norm());
        EXPECT_NEAR(a.bilinear(x, y), x.dot(d * y), 1e-12 * d.norm() * x.norm() * y.norm());
        EXPECT_EQ((a.transposed().toDense() - d.transpose()).norm(), 0.0);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                if (std::abs(i - j) > kd) EXPECT_EQ(d(i, j), 0.0);
    }
}

TEST(BandCholesky, SolvesSymmetricPositiveDefiniteSystems) {
    std::mt19937 rng(11);
    for (int kd : {0, 2, 5}) {
        const int n = 23;
        const BandMatrix a = randomBand(n, kd, true, rng);
        const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
        const Eigen::VectorXd x = BandCholesky(a).solve(b);
        const Eigen::VectorXd xd = a.toDense().ldlt().solve(b);
        EXPECT_LT((x - xd).norm(), 1e-12 * xd.norm());
    }
}

TEST(BandCholesky, RejectsIndefiniteMatrix) {
    BandMatrix a(3, 1);
    a.add(0, 0, 1);
    a.add(1, 1, -1);
    a.add(2, 2, 1);
    EXPECT_THROW(BandCholesky{a}, std::runtime_error);
}
