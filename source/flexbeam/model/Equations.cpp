#include "flexbeam/model/detail/Equations.h"

#include "flexbeam/model/detail/Damping.h"
#include "flexbeam/model/detail/RigidAttachment.h"

#include <vector>

namespace flexbeam::detail {

// The equations of T2 = 1/2 V^T A(q) V + qd^T E(q) V + 1/2 qd^T M qd
// (SecondOrderInertia.h) for a root frame with velocity V = (omega, v) and
// effective acceleration A = (alpha, a - g), all in F:
//
//   q:   M qdd + E(q) A = 1/2 d/dq (omega^T I(q) omega)
//                         - sum_k 2 omega_k Ga_k qd - K q - C qd + Q   (Lagrange)
//   hub: W = -(dP/dt + (omega x P_ang + v x P_lin; omega x P_lin)) + Q_hub,
//        P = A V + E^T qd                                            (Kirchhoff)
//
// The translation v of F enters neither, only through A: since E's v columns
// are the gradients of the first moment c (the linear momentum is dc/dt), the
// terms of v in the Lagrange equations add up to E_v (dv/dt + omega x v) and
// those in the Kirchhoff equations cancel (Galilean invariance). With v = 0
// the hub's velocity-dependent load is
//   b = dA/dt (omega; 0) + (dE/dt)^T qd + (omega x P_ang; omega x P_lin).

template <class Ops>
Eigen::Matrix<double, Eigen::Dynamic, 6> couplingMatrix(const Ops& ops,
                                                        const Eigen::VectorXd& q) {
    const Eigen::VectorXd rest = Eigen::VectorXd::Zero(q.size());
    return inertiaAtState(ops.kinetic, q, rest, false).E;
}

template <class Ops>
BeamDynamics evaluateEquations(const Ops& ops, const BeamOptions& o,
                               const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const FrameMotion& V, const GeneralizedLoad* applied) {
    const auto& k = ops.kinetic;
    const InertiaAtState s = inertiaAtState(k, q, qd);
    const Eigen::Vector3d& w = V.omega;
    const int n = int(q.size());

    // q equations. Centrifugal: 1/2 d/dq omega^T I omega, weights of the
    // entries I_xx .. I_yz.
    const double cw[6] = {0.5 * w.x() * w.x(), 0.5 * w.y() * w.y(), 0.5 * w.z() * w.z(),
                          w.x() * w.y(),       w.x() * w.z(),       w.y() * w.z()};
    Eigen::VectorXd f = -mul(ops.stiffness, q);
    for (int e = kIxx; e <= kIyz; ++e) {
        if (cw[e] == 0)
            continue;
        if (k.entry[e].c1.size() > 0)
            f += cw[e] * k.entry[e].c1;
        if (s.c2q[e].size() > 0)
            f += cw[e] * s.c2q[e];
    }
    // Coriolis: the antisymmetric part of dE_alpha/dq.
    for (int c = 0; c < 3; ++c)
        if (w[c] != 0 && !isEmpty(k.Ga[c]))
            f -= (2 * w[c]) * mul(k.Ga[c], qd);
    Eigen::VectorXd fd; // the Rayleigh damping alone (BeamDynamics::Share)
    if (!isEmpty(ops.damping))
        fd = -mul(ops.damping, qd);
    const bool split = fd.size() > 0;

    // Applied (drag) forces on the coordinates and on the hub.
    const DragForces drag = dragForces(ops, o, q, qd, V);
    f += drag.onCoordinates;
    // Loads applied along the beam (AppliedLoads.h).
    if (applied && applied->onCoordinates.size() > 0)
        f += applied->onCoordinates;

    // Hub reaction: velocity-dependent terms b = d/dt(momentum) at A = 0, qdd = 0.
    Vector6d W = drag.onHub - momentumRateTerms(s, qd, w);
    if (applied)
        W += applied->onRoot;

    // Accelerations: only the q-dependent parts of E need a solve; M^-1 of
    // the constant parts is precomputed.
    BeamDynamics d;
    if (split) {
        d.rest.qdd0 = ops.massFactor.solve(f);
        d.damping.qdd0 = ops.massFactor.solve(fd);
        d.qdd0 = d.rest.qdd0 + d.damping.qdd0;
    } else {
        d.qdd0 = ops.massFactor.solve(f);
    }
    d.Y = ops.constantY;
    for (int c = 0; c < 3; ++c) {
        if (s.gq[c].size() > 0)
            d.Y.col(c) += ops.massFactor.solve(s.gq[c]);
        if (s.c2q[kCx + c].size() > 0)
            d.Y.col(3 + c) += ops.massFactor.solve(s.c2q[kCx + c]);
    }
    if (split) {
        d.rest.W0 = W - s.E.transpose() * d.rest.qdd0;
        d.damping.W0 = -(s.E.transpose() * d.damping.qdd0);
        d.W0 = d.rest.W0 + d.damping.W0;
        d.rest.a0.resize(ops.bodies.size());
        d.damping.a0.resize(ops.bodies.size());
    } else {
        d.W0 = W - s.E.transpose() * d.qdd0;
    }
    d.Lambda = -s.A + s.E.transpose().lazyProduct(d.Y);

    // Ports: a wrench W_j on the beam at S_j enters the q equations as
    // J_j^T W_j and the hub reaction as T_j^T W_j.
    const int nb = int(ops.bodies.size());
    d.ports.resize(nb);
    std::vector<SectionState> sections(nb);
    std::vector<SectionPort> ports(nb);
    for (int j = 0; j < nb; ++j) {
        const auto& body = ops.bodies[j];
        sections[j] = sectionState(body, q, qd);
        ports[j] = sectionPort(body, sections[j], V);
        const Eigen::VectorXd minvDsq = sections[j].dsq.size() > 0
                                            ? ops.massFactor.solve(sections[j].dsq)
                                            : Eigen::VectorXd();
        PortDynamics& pd = d.ports[j];
        pd.Z = portResponse(body, ports[j], minvDsq);
        if (split) {
            d.rest.a0[j] =
                sectionJacobianTimes(body, sections[j], ports[j], d.rest.qdd0) + ports[j].kappa;
            d.damping.a0[j] = sectionJacobianTimes(body, sections[j], ports[j], d.damping.qdd0);
            pd.a0 = d.rest.a0[j] + d.damping.a0[j];
        } else {
            pd.a0 = sectionJacobianTimes(body, sections[j], ports[j], d.qdd0) + ports[j].kappa;
        }
        pd.P = ports[j].T - sectionJacobianTimes(body, sections[j], ports[j], d.Y);
        pd.R = ports[j].T.transpose() - s.E.transpose().lazyProduct(pd.Z);
    }
    d.C = Eigen::MatrixXd::Zero(6 * nb, 6 * nb);
    for (int j = 0; j < nb; ++j)
        for (int kk = 0; kk < nb; ++kk)
            d.C.block<6, 6>(6 * j, 6 * kk) =
                sectionJacobianTimes(ops.bodies[j], sections[j], ports[j], d.ports[kk].Z);
    (void)n;
    return d;
}

template BeamDynamics evaluateEquations(const FeOperators&, const BeamOptions&,
                                        const Eigen::VectorXd&, const Eigen::VectorXd&,
                                        const FrameMotion&, const GeneralizedLoad*);
template BeamDynamics evaluateEquations(const ModalOperators&, const BeamOptions&,
                                        const Eigen::VectorXd&, const Eigen::VectorXd&,
                                        const FrameMotion&, const GeneralizedLoad*);
template Eigen::Matrix<double, Eigen::Dynamic, 6> couplingMatrix(const FeOperators&,
                                                                 const Eigen::VectorXd&);
template Eigen::Matrix<double, Eigen::Dynamic, 6> couplingMatrix(const ModalOperators&,
                                                                 const Eigen::VectorXd&);

} // namespace flexbeam::detail
