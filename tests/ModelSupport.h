#ifndef FLEXBEAM_TESTS_MODEL_SUPPORT_H
#define FLEXBEAM_TESTS_MODEL_SUPPORT_H
// Shared helpers for the tests of the beam model layer (flexbeam_model, no
// Simbody): the paper's parameter sets, small dense eigen-solves on the FE
// operators and a fixed-step RK4 for independent integrations.

#include "flexbeam/model/BeamModel.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace flexbeam::test {

// Table 1 of the paper (Example 4.2): aluminium beam, L = 1.8 m.
inline BeamSection example2Section() {
    BeamSection s;
    s.massPerLength = 0.69167;
    s.axialStiffness = 6.8952e10 * 0.00025;
    s.bendingStiffness = 6.8952e10 * 1.3021e-10;
    return s;
}

// Example 4.1 (Yigit et al.): L = 0.5 m.
inline BeamSection example1Section() {
    BeamSection s;
    s.massPerLength = 0.0858;
    s.axialStiffness = 1.0e5; // not given by the paper; used only with axial DOFs
    s.bendingStiffness = 5.50;
    return s;
}

// Example 4.1's strip as a 3-D blade: out-of-plane bending, torsion and
// section inertias (test_beam3d_simbody, test_floating_frames).
inline BeamSection bladeSection() {
    BeamSection s = example1Section();
    s.outOfPlaneBendingStiffness = 3.2;
    s.torsionalStiffness = 1.5;
    s.polarInertiaPerLength = 4e-5;
    s.rotaryInertiaY = 1e-5;
    s.rotaryInertiaZ = 3e-5;
    return s;
}

// Largest |a_k - b_k| of two series of equal length.
inline double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double m = 0;
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
        m = std::max(m, std::abs(a[k] - b[k]));
    return m;
}

inline double maxAbs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

// Classical RK4 on y' = f(t, y) from t0 to t1 with n steps.
inline Eigen::VectorXd rk4(const std::function<Eigen::VectorXd(double, const Eigen::VectorXd&)>& f,
                           Eigen::VectorXd y, double t0, double t1, int n) {
    const double h = (t1 - t0) / n;
    double t = t0;
    for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd k1 = f(t, y);
        const Eigen::VectorXd k2 = f(t + h / 2, y + h / 2 * k1);
        const Eigen::VectorXd k3 = f(t + h / 2, y + h / 2 * k2);
        const Eigen::VectorXd k4 = f(t + h, y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += h;
    }
    return y;
}

// Linearized stiffness of the (generalized) q equations at a constant spin
// Omega about z_F, F's origin at distance rA from the axis (along -x_F):
// K_eff = -M d(qdd)/dq, from evaluate() by exact differencing (it is linear).
inline Eigen::MatrixXd spinStiffness(const BeamModel& m, double Omega, double rA) {
    const int n = m.numCoordinates();
    FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, Omega);
    V.velocity = Eigen::Vector3d(0, Omega * rA, 0);
    Vector6d A = Vector6d::Zero();
    A[3] = -Omega * Omega * rA; // centripetal acceleration of F's origin
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd a0 = m.evaluate(z, z, V).accelerations(A);
    Eigen::MatrixXd K(n, n);
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd q = z;
        q[j] = 1e-3;
        K.col(j) = -m.multiplyByMass((m.evaluate(q, z, V).accelerations(A) - a0) / 1e-3);
    }
    return K;
}

// The FE DOF indices of the given kinds, node by node.
inline std::vector<int> familyDofs(const BeamModel& m,
                                   std::initializer_list<BeamMesh::Dof> kinds) {
    std::vector<int> r;
    for (int node = 1; node <= m.numElements(); ++node)
        for (BeamMesh::Dof d : kinds)
            r.push_back(m.dofIndex(node, d));
    return r;
}

// Frequencies (rad/s, ascending) of the stiffness K (symmetrized) and mass M
// restricted to the DOFs @p dofs.
inline Eigen::VectorXd familyFrequencies(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                                         const std::vector<int>& dofs) {
    const int n = int(dofs.size());
    Eigen::MatrixXd k(n, n), m(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            k(i, j) = 0.5 * (K(dofs[i], dofs[j]) + K(dofs[j], dofs[i]));
            m(i, j) = M(dofs[i], dofs[j]);
        }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m);
    return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

} // namespace flexbeam::test
#endif
