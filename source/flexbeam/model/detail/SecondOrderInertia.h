#ifndef FLEXBEAM_DETAIL_SECOND_ORDER_INERTIA_H
#define FLEXBEAM_DETAIL_SECOND_ORDER_INERTIA_H
// The second-order kinetic energy of everything that moves with a beam, in
// one generic form, and its products at a state. Not public API.
//
// Every part of a beam -- the centroid's line density and point masses (the
// paper's T, eq. 16 and A.1), the sections' rotational inertia (torsion),
// rigid bodies fixed to sections (tip body, carried bodies) -- has a kinetic
// energy that, expanded to second order in the deformation coordinates q and
// their rates, reads
//     T2 = 1/2 V^T A(q) V + qd^T E(q) V + 1/2 qd^T M qd,
// with V = (omega, v) the spatial velocity of the root frame F in F. A(q) is
// a rigid-body spatial inertia about F's origin, [[I, [c]x], [-[c]x, m 1]],
// whose nine entries (I_xx, I_yy, I_zz, I_xy, I_xz, I_yz, c_x, c_y, c_z) are
// quadratic functions of q, and E(q) is affine in q. Its columns for v are
// the gradients of the first moment, E_v = dc/dq (the linear momentum is the
// rate of the first moment), so E stores only its three alpha columns. The
// parts add: T2 of the whole is the sum of the parts' coefficients. All
// equations of motion (Equations.cpp) are written once for this form.

#include "flexbeam/model/Spatial.h"
#include "flexbeam/model/detail/Algebra.h"

#include <Eigen/Core>

namespace flexbeam::detail {

/** f(q) = c0 + c1.q + 1/2 q^T c2 q (c1, c2 empty: zero; c2 symmetric). */
template <class Mat> struct QuadraticFunction {
    double c0 = 0;
    Eigen::VectorXd c1;
    Mat c2;
};

/** Entries of A(q): the inertia tensor about F's origin, then the first
moment (kg m^2, kg m, in F). */
enum InertiaEntry { kIxx, kIyy, kIzz, kIxy, kIxz, kIyz, kCx, kCy, kCz, kNumEntries };

/** T2's coefficients (see the file comment). */
template <class Mat> struct SecondOrderInertia {
    double mass = 0;                                 ///< m, kg
    QuadraticFunction<Mat> entry[kNumEntries];       ///< entries of A(q)
    Eigen::VectorXd e0[3];                           ///< E's alpha columns at q = 0
    Mat Ga[3];                                       ///< antisymmetric part of dE_alpha/dq
    Mat Gs[3];                                       ///< symmetric part of dE_alpha/dq
    Mat M;                                           ///< mass matrix (constant)
};

/** Adds @p b to @p a (the parts of a beam add). */
template <class Mat> void add(SecondOrderInertia<Mat>& a, const SecondOrderInertia<Mat>& b) {
    a.mass += b.mass;
    for (int e = 0; e < kNumEntries; ++e) {
        a.entry[e].c0 += b.entry[e].c0;
        accumulate(a.entry[e].c1, b.entry[e].c1);
        accumulate(a.entry[e].c2, b.entry[e].c2);
    }
    for (int k = 0; k < 3; ++k) {
        accumulate(a.e0[k], b.e0[k]);
        accumulate(a.Ga[k], b.Ga[k]);
        accumulate(a.Gs[k], b.Gs[k]);
    }
    accumulate(a.M, b.M);
}

/** T2's products at one state (q, qd), shared by the equations of motion,
the momenta and the energy. */
struct InertiaAtState {
    double value[kNumEntries];             ///< entries of A(q)
    double rate[kNumEntries];              ///< their time derivatives
    Eigen::VectorXd c2q[kNumEntries];      ///< c2 q (empty where c2 is)
    Eigen::VectorXd gq[3];                 ///< (Ga + Gs) q (empty where both are)
    Matrix6d A;                            ///< A(q)
    Eigen::Matrix<double, Eigen::Dynamic, 6> E; ///< E(q), n x 6
    Vector6d Edot_qd;                      ///< (dE/dt)^T qd
};

/** The spatial inertia [[I, [c]x], [-[c]x, m 1]] from the nine entries. */
inline Matrix6d spatialInertiaOf(const double (&v)[kNumEntries], double mass) {
    Matrix6d A;
    A << v[kIxx], v[kIxy], v[kIxz], 0, -v[kCz], v[kCy],  //
        v[kIxy], v[kIyy], v[kIyz], v[kCz], 0, -v[kCx],  //
        v[kIxz], v[kIyz], v[kIzz], -v[kCy], v[kCx], 0,  //
        0, v[kCz], -v[kCy], mass, 0, 0,                 //
        -v[kCz], 0, v[kCx], 0, mass, 0,                 //
        v[kCy], -v[kCx], 0, 0, 0, mass;
    return A;
}

/** Evaluates T2's products at (q, qd). When @p needRates is false, rate and
Edot_qd are not computed (momentum and energy need none). */
template <class Mat>
InertiaAtState inertiaAtState(const SecondOrderInertia<Mat>& k, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd, bool needRates = true) {
    const int n = int(q.size());
    InertiaAtState s;
    for (int e = 0; e < kNumEntries; ++e) {
        const QuadraticFunction<Mat>& f = k.entry[e];
        double v = f.c0, r = 0;
        if (f.c1.size() > 0) {
            v += f.c1.dot(q);
            if (needRates)
                r += f.c1.dot(qd);
        }
        if (!isEmpty(f.c2)) {
            s.c2q[e] = mul(f.c2, q);
            v += 0.5 * q.dot(s.c2q[e]);
            if (needRates)
                r += qd.dot(s.c2q[e]);
        }
        s.value[e] = v;
        s.rate[e] = r;
    }
    s.A = spatialInertiaOf(s.value, k.mass);
    s.E = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
    s.Edot_qd.setZero();
    for (int c = 0; c < 3; ++c) {
        if (k.e0[c].size() > 0)
            s.E.col(c) = k.e0[c];
        if (!isEmpty(k.Ga[c]))
            accumulate(s.gq[c], Eigen::VectorXd(mul(k.Ga[c], q)));
        if (!isEmpty(k.Gs[c])) {
            accumulate(s.gq[c], Eigen::VectorXd(mul(k.Gs[c], q)));
            if (needRates)
                s.Edot_qd[c] = bil(k.Gs[c], qd, qd);
        }
        if (s.gq[c].size() > 0)
            s.E.col(c) += s.gq[c];
        const QuadraticFunction<Mat>& f = k.entry[kCx + c];
        if (f.c1.size() > 0)
            s.E.col(3 + c) = f.c1;
        if (s.c2q[kCx + c].size() > 0) {
            s.E.col(3 + c) += s.c2q[kCx + c];
            if (needRates)
                s.Edot_qd[3 + c] = bil(f.c2, qd, qd);
        }
    }
    return s;
}

/** The velocity-dependent part of the rate of T2's momentum about F's
origin, in F, for F turning at @p omega (its translation drops out,
Equations.cpp): b = dA/dt (omega; 0) + (dE/dt)^T qd + (omega x P_ang;
omega x P_lin), P = A (omega; 0) + E^T qd. The wrench on the distribution is
b + A A_eff + E^T qdd (A_eff = (alpha, a - g)). */
inline Vector6d momentumRateTerms(const InertiaAtState& s, const Eigen::VectorXd& qd,
                                  const Eigen::Vector3d& omega) {
    Vector6d W0;
    W0 << omega, Eigen::Vector3d::Zero();
    const Vector6d P = s.A * W0 + s.E.transpose() * qd;
    Vector6d b = spatialInertiaOf(s.rate, 0.0) * W0 + s.Edot_qd;
    b.head<3>() += omega.cross(P.head<3>());
    b.tail<3>() += omega.cross(P.tail<3>());
    return b;
}

/** The momenta of T2: (dT2/dqd, dT2/dV) = (M qd + E V, A V + E^T qd). */
template <class Mat>
std::pair<Eigen::VectorXd, Vector6d> momentumOf(const SecondOrderInertia<Mat>& k,
                                                const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qd,
                                                const FrameMotion& V) {
    const InertiaAtState s = inertiaAtState(k, q, qd, false);
    const Vector6d V6 = V.spatial();
    Eigen::VectorXd pq = s.E * V6;
    if (!isEmpty(k.M))
        pq += mul(k.M, qd);
    return {pq, s.A * V6 + s.E.transpose() * qd};
}

} // namespace flexbeam::detail
#endif
