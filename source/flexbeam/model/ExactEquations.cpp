// The beam's equations of motion from the exact kinetic energy of its field
// (detail/ExactField.h): the same BeamDynamics as the second-order equations
// (Equations.cpp), with the Gram matrix of the state in place of the
// constant mass matrix.
#include "flexbeam/model/detail/Equations.h"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace flexbeam::detail {

template <class Ops>
BeamDynamics evaluateExactEquations(const Ops& ops, const ExactField& field,
                                    const BeamOptions& o, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, const FrameMotion& V,
                                    const GeneralizedLoad* applied) {
    const ExactInertia ex = exactInertia(field, o, q, qd, V);
    // q equations: M(q) qdd + E(q) A + h_q = -K q - C qd + Q_drag.
    Eigen::VectorXd f = ex.dragOnCoordinates - ex.hq - mul(ops.stiffness, q);
    if (applied && applied->onCoordinates.size() > 0)
        f += applied->onCoordinates;
    const Vector6d onRoot = applied ? applied->onRoot : Vector6d::Zero();
    Eigen::VectorXd fd; // the Rayleigh damping alone (BeamDynamics::Share)
    if (!isEmpty(ops.damping))
        fd = -mul(ops.damping, qd);
    const bool split = fd.size() > 0;
    const Eigen::LLT<Eigen::MatrixXd> llt(ex.M);
    if (llt.info() != Eigen::Success)
        throw std::runtime_error(
            "flexbeam: the beam's mass matrix of the exact field is not positive definite "
            "(non-finite coordinates?)");
    BeamDynamics d;
    if (split) {
        d.rest.qdd0 = llt.solve(f);
        d.damping.qdd0 = llt.solve(fd);
        d.qdd0 = d.rest.qdd0 + d.damping.qdd0;
    } else {
        d.qdd0 = llt.solve(f);
    }
    d.Y = llt.solve(ex.E);
    // Hub: W = -(A_rig A + E^T qdd + h_A) + W_drag.
    if (split) {
        d.rest.W0 = onRoot + ex.dragOnHub - ex.hA - ex.E.transpose() * d.rest.qdd0;
        d.damping.W0 = -(ex.E.transpose() * d.damping.qdd0);
        d.W0 = d.rest.W0 + d.damping.W0;
        d.rest.a0.resize(field.numPorts);
        d.damping.a0.resize(field.numPorts);
    } else {
        d.W0 = onRoot + ex.dragOnHub - ex.hA - ex.E.transpose() * d.qdd0;
    }
    d.Lambda = -ex.A + ex.E.transpose() * d.Y;
    // Ports: a wrench W_j at S_j enters the q equations as J_j^T W_j and the
    // hub's as T_j^T W_j.
    const int np = field.numPorts;
    d.ports.resize(np);
    for (int j = 0; j < np; ++j) {
        const BodyKinematics& k = ex.ports[j];
        PortDynamics& pd = d.ports[j];
        pd.Z = llt.solve(Eigen::MatrixXd(k.J.transpose()));
        if (split) {
            d.rest.a0[j] = k.J * d.rest.qdd0 + k.port.kappa;
            d.damping.a0[j] = k.J * d.damping.qdd0;
            pd.a0 = d.rest.a0[j] + d.damping.a0[j];
        } else {
            pd.a0 = k.J * d.qdd0 + k.port.kappa;
        }
        pd.P = k.port.T - k.J * d.Y;
        pd.R = k.port.T.transpose() - ex.E.transpose() * pd.Z;
    }
    d.C = Eigen::MatrixXd::Zero(6 * np, 6 * np);
    for (int j = 0; j < np; ++j)
        for (int k = 0; k < np; ++k)
            d.C.block<6, 6>(6 * j, 6 * k) = ex.ports[j].J * d.ports[k].Z;
    return d;
}

template BeamDynamics evaluateExactEquations(const FeOperators&, const ExactField&,
                                             const BeamOptions&, const Eigen::VectorXd&,
                                             const Eigen::VectorXd&, const FrameMotion&,
                                             const GeneralizedLoad*);
template BeamDynamics evaluateExactEquations(const ModalOperators&, const ExactField&,
                                             const BeamOptions&, const Eigen::VectorXd&,
                                             const Eigen::VectorXd&, const FrameMotion&,
                                             const GeneralizedLoad*);

} // namespace flexbeam::detail
