#ifndef FLEXBEAM_TESTS_REFERENCE_PAPER_HUB_BEAM_H
#define FLEXBEAM_TESTS_REFERENCE_PAPER_HUB_BEAM_H
// A small dense implementation of the paper's matrix equations (18)-(46),
// (A.1)-(A.7) for the hub-beam system in the generalized coordinates (theta,
// q), written from the printed formulas (with the sign of the q^T G term of
// eq. 26 corrected, source/DESIGN.md §1), independent of the production code
// path: own shape functions, dense S(i, xbar) of eq. (15), dense D0, D1 of
// eq. (22). Used by test_paper_equations (against the Simbody subsystem's
// motion) and test_modal_analysis (against its linearization).

#include <Eigen/Dense>
#include <cmath>
#include <functional>

namespace flexbeam::reference {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct PaperSystem {
    // Parameters.
    double rho, EA, EI, L, JH, rA, mt, b1, b2, beta1;
    int ne;
    bool axial;
    std::function<double(double)> torque;
    // Dense global operators.
    int n = 0;
    double J = 0;
    MatrixXd M, K, R, D0, D1, St, N1tN1, N2tN2, N1tN2;
    VectorXd U01, U02, U11, U12, N1t, N2t;

    int dpn() const { return axial ? 3 : 2; }
    // Global DOF of node k (0..ne), local d in {0: axial, 1: w, 2: psi}; -1 clamped.
    int dof(int k, int d) const {
        if (k == 0) return -1;
        if (!axial && d == 0) return -1;
        return (k - 1) * dpn() + (axial ? d : d - 1);
    }
    // Row vectors N1(x), N2(x), N2'(x) on element e at local coordinate xbar.
    void shapes(int e, double xbar, VectorXd& n1, VectorXd& n2, VectorXd& d2) const {
        const double l = L / ne, t = xbar / l;
        n1 = n2 = d2 = VectorXd::Zero(n);
        const double h[4] = {1 - 3 * t * t + 2 * t * t * t, l * (t - 2 * t * t + t * t * t),
                             3 * t * t - 2 * t * t * t, l * (t * t * t - t * t)};
        const double dh[4] = {(-6 * t + 6 * t * t) / l, 1 - 4 * t + 3 * t * t,
                              (6 * t - 6 * t * t) / l, 3 * t * t - 2 * t};
        const int idx[4] = {dof(e, 1), dof(e, 2), dof(e + 1, 1), dof(e + 1, 2)};
        for (int k = 0; k < 4; ++k)
            if (idx[k] >= 0) {
                n2[idx[k]] += h[k];
                d2[idx[k]] += dh[k];
            }
        if (dof(e, 0) >= 0) n1[dof(e, 0)] += 1 - t;
        if (dof(e + 1, 0) >= 0) n1[dof(e + 1, 0)] += t;
    }
    // Second derivatives for K.
    void curvatures(int e, double xbar, VectorXd& c2, VectorXd& a1) const {
        const double l = L / ne, t = xbar / l;
        c2 = a1 = VectorXd::Zero(n);
        const double ddh[4] = {(-6 + 12 * t) / (l * l), (-4 + 6 * t) / l, (6 - 12 * t) / (l * l),
                               (6 * t - 2) / l};
        const int idx[4] = {dof(e, 1), dof(e, 2), dof(e + 1, 1), dof(e + 1, 2)};
        for (int k = 0; k < 4; ++k)
            if (idx[k] >= 0) c2[idx[k]] += ddh[k];
        if (dof(e, 0) >= 0) a1[dof(e, 0)] -= 1 / l;
        if (dof(e + 1, 0) >= 0) a1[dof(e + 1, 0)] += 1 / l;
    }
    // Eq. (15), dense.
    MatrixXd S(int i, double xbar) const {
        MatrixXd s = MatrixXd::Zero(n, n);
        const double l = L / ne;
        auto gram = [&](int e, double upTo) {
            // 6-point composite Simpson is not exact; use 4-point Gauss on [0, upTo].
            const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                  0.9305681557970263};
            const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                  0.1739274225687269};
            for (int g = 0; g < 4; ++g) {
                VectorXd n1, n2, d2;
                shapes(e, gx[g] * upTo, n1, n2, d2);
                s += gw[g] * upTo * d2 * d2.transpose();
            }
        };
        gram(i, xbar);
        for (int j = 0; j < i; ++j) gram(j, l);
        return s;
    }
    void build() {
        n = ne * dpn();
        const double l = L / ne;
        M = K = R = D0 = D1 = MatrixXd::Zero(n, n);
        U01 = U02 = U11 = U12 = VectorXd::Zero(n);
        J = rho * (std::pow(rA + L, 3) - std::pow(rA, 3)) / 3; // eq. (18) summed
        const double gx[6] = {0.0337652428984240, 0.1693953067668677, 0.3806904069584015,
                              0.6193095930415985, 0.8306046932331323, 0.9662347571015760};
        const double gw[6] = {0.0856622461895852, 0.1803807865240693, 0.2339569672863455,
                              0.2339569672863455, 0.1803807865240693, 0.0856622461895852};
        for (int i = 0; i < ne; ++i) {
            const double xi = i * l;
            for (int g = 0; g < 6; ++g) {
                const double xb = gx[g] * l, w = gw[g] * l;
                VectorXd n1, n2, d2, c2, a1;
                shapes(i, xb, n1, n2, d2);
                curvatures(i, xb, c2, a1);
                M += w * rho * (n1 * n1.transpose() + n2 * n2.transpose()); // (19)
                K += w * (EA * a1 * a1.transpose() + EI * c2 * c2.transpose()); // (20)
                U01 += w * rho * n1; // (21)
                U02 += w * rho * n2;
                U11 += w * rho * (xi + xb) * n1;
                U12 += w * rho * (xi + xb) * n2;
                const MatrixXd s = S(i, xb);
                D0 += w * rho * s; // (22)
                D1 += w * rho * (xi + xb) * s;
                R += w * rho * n1 * n2.transpose(); // (23)
            }
        }
        VectorXd d2;
        shapes(ne - 1, l, N1t, N2t, d2); // tip mass at L_t = L, gamma = l
        St = S(ne - 1, l);
        N1tN1 = N1t * N1t.transpose();
        N2tN2 = N2t * N2t.transpose();
        N1tN2 = N1t * N2t.transpose();
    }
    // y = (theta, thetadot, q, qd).
    VectorXd rhs(double t, const VectorXd& y) const {
        const double td = y[1];
        const VectorXd q = y.segment(2, n), qd = y.segment(2 + n, n);
        const double rL = rA + L; // r_A + L_t
        const MatrixXd G = R.transpose() - R; // (23)
        const MatrixXd Gt = mt * (N1tN2.transpose() - N1tN2); // (A.5)
        // Beam element terms (25)-(29), and the beam-only mass blocks used by
        // the drag matrix (39).
        const double Mtt_b = J + q.dot(M * q) + 2 * (rA * U01 + U11).dot(q) -
                             q.dot((rA * D0 + D1) * q); // (25)
        const VectorXd Mtq_b = rA * U02 + U12 + (R - R.transpose()).transpose() * q; // (26) fixed
        const double Mtt = JH + Mtt_b +
                           mt * (rL * rL + q.dot(N1tN1 * q) + q.dot(N2tN2 * q) +
                                 2 * rL * N1t.dot(q) - rL * q.dot(St * q)); // (34), (A.1)
        const VectorXd Mtq =
            Mtq_b + mt * (rL * N2t + (N1tN2 - N1tN2.transpose()).transpose() * q); // (A.2)
        const MatrixXd Mqq = M + mt * (N1tN1 + N2tN2); // (26), (A.3)
        const MatrixXd Kqq = K - td * td * M + td * td * (rA * D0 + D1) -
                             mt * td * td * (N1tN1 + N2tN2) + mt * td * td * rL * St; // (27),(A.4)
        const double Qt =
            -2 * td * (q.dot(M * qd) + (rA * U01 + U11).dot(qd) - q.dot((rA * D0 + D1) * qd)) -
            2 * mt * td *
                (q.dot(N1tN1 * qd) + q.dot(N2tN2 * qd) + rL * (N1t.dot(qd) - q.dot(St * qd)));
        const VectorXd Qq = td * td * (rA * U01 + U11) + mt * td * td * rL * N1t; // (29),(A.7)
        // Damping (46) with C_H = 0: Rayleigh on the beam's M_i, K_i (35) and
        // linear drag beta1/rho times the beam's mass blocks (39).
        const double c = beta1 / rho;
        const double Ct = c * (Mtt_b * td + Mtq_b.dot(qd));
        const VectorXd Cq = (b1 * M + b2 * K) * qd + c * (Mtq_b * td + M * qd);
        MatrixXd A = MatrixXd::Zero(n + 1, n + 1);
        A(0, 0) = Mtt;
        A.block(0, 1, 1, n) = Mtq.transpose();
        A.block(1, 0, n, 1) = Mtq;
        A.block(1, 1, n, n) = Mqq;
        VectorXd b(n + 1);
        b[0] = Qt + torque(t) - Ct;
        b.tail(n) = Qq - 2 * td * (G + Gt) * qd - Kqq * q - Cq;
        const VectorXd acc = A.partialPivLu().solve(b);
        VectorXd dy(2 + 2 * n);
        dy << td, acc[0], qd, acc.tail(n);
        return dy;
    }
};

} // namespace flexbeam::reference
#endif
