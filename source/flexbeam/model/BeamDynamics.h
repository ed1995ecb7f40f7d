#ifndef FLEXBEAM_BEAM_DYNAMICS_H
#define FLEXBEAM_BEAM_DYNAMICS_H
/** @file
What one evaluation of a beam's equations of motion returns: accelerations
and the force on the hub, affine in the hub's acceleration. */

#include "flexbeam/model/Spatial.h"

#include <Eigen/Core>
#include <vector>

namespace flexbeam {

/** How a section port S_j (the section frame of an attached body, see
AttachedBody.h) responds: its absolute spatial acceleration A_Sj (in F's axes,
at S_j's origin, effective: a - g) and the beam's reaction to a wrench W_j
applied to the beam at S_j (moment about S_j's origin; force; in F's axes). */
struct PortDynamics {
    Vector6d a0 = Vector6d::Zero();             ///< A_Sj at A = 0 and all port wrenches 0
    Matrix6d P = Matrix6d::Zero();              ///< dA_Sj / dA
    Matrix6d R = Matrix6d::Zero();              ///< dW / dW_j (equals P^T: reciprocity)
    Eigen::Matrix<double, Eigen::Dynamic, 6> Z; ///< dqdd / dW_j
};

/** Result of one evaluation of the beam equations for given (q, qd, V): the
accelerations, the force on the hub and the ports' accelerations are affine
in the effective hub acceleration A = (alpha, a - g) (in F) and in the
wrenches W_j applied to the beam at its ports:
    qdd  = qdd0 - Y A + sum_j Z_j W_j
    W    = W0 + Lambda A + sum_j R_j W_j   (beam's force on the hub, in F,
                                            about F's origin)
    A_Sj = a0_j + P_j A + sum_k C_jk W_k
Lambda is minus the condensed ("articulated") inertia of the beam. Y has a
column per component of A; columns that cannot couple (alpha_x, alpha_y, a_z
of a planar beam) are zero. */
struct BeamDynamics {
    Eigen::VectorXd qdd0;                       ///< qdd at A = 0, no port loads
    Eigen::Matrix<double, Eigen::Dynamic, 6> Y; ///< -dqdd / dA
    Vector6d W0;                                ///< W at A = 0, no port loads
    Matrix6d Lambda;                            ///< dW / dA
    /** One per attached body, in the model's order. */
    std::vector<PortDynamics> ports;
    /** 6p x 6p port compliance: block (j, k) = dA_Sj / dW_k (symmetric). */
    Eigen::MatrixXd C;
    /** The affine terms qdd0, W0 and the ports' a0 of a beam with Rayleigh
    damping, in two shares computed apart: the damping force -C qd alone
    through the same operators, and everything else. The totals above are
    their sums. Kept for the coupling (BeamSubsystem), whose difference
    quotients at rest (an implicit integrator's Jacobian, increments near
    1e-16) must see the damping's small, exactly linear terms without the
    round-off of the large static ones they would otherwise be added to. */
    struct Share {
        Eigen::VectorXd qdd0;           ///< this share of qdd0
        Vector6d W0 = Vector6d::Zero(); ///< this share of W0
        std::vector<Vector6d> a0;       ///< this share of each port's a0, one per port
    };
    Share rest;    ///< all but the damping; empty (qdd0.size() == 0) without damping
    Share damping; ///< the damping -C qd alone; empty without damping
    /** True if the shares are filled (the beam has Rayleigh damping). */
    bool hasDampingShare() const { return damping.qdd0.size() > 0; }
    /** The rest share of qdd0 (all of it without damping). */
    const Eigen::VectorXd& restQdd0() const { return hasDampingShare() ? rest.qdd0 : qdd0; }
    /** The rest share of W0 (all of it without damping). */
    const Vector6d& restW0() const { return hasDampingShare() ? rest.W0 : W0; }
    /** The rest share of port @p j's a0 (all of it without damping). */
    const Vector6d& restA0(int j) const { return hasDampingShare() ? rest.a0[j] : ports[j].a0; }
    /** The damping share of W0 (zero without damping). */
    Vector6d dampingW0() const { return hasDampingShare() ? damping.W0 : Vector6d::Zero(); }
    /** The damping share of port @p j's a0 (zero without damping). */
    Vector6d dampingA0(int j) const {
        return hasDampingShare() ? damping.a0[j] : Vector6d::Zero();
    }
    /** qdd for a given effective hub acceleration A (in F), no port loads. */
    Eigen::VectorXd accelerations(const Vector6d& A) const { return qdd0 - Y * A; }
    /** qdd with the wrenches @p W (one per port) applied at the ports. */
    Eigen::VectorXd accelerations(const Vector6d& A,
                                  const std::vector<Vector6d>& W) const {
        Eigen::VectorXd qdd = accelerations(A);
        for (std::size_t j = 0; j < W.size() && j < ports.size(); ++j)
            qdd += ports[j].Z * W[j];
        return qdd;
    }
    /** qdd from the two shares apart, summed last (Share): the rest share
    with the hub acceleration @p Ar and port wrenches @p Wr, the damping
    share with @p Ad and @p Wd (the damping forces' own response). Without
    damping anywhere (no damping share, @p Ad and @p Wd zero) the rest
    share alone, as accelerations(Ar, Wr). */
    Eigen::VectorXd accelerations(const Vector6d& Ar, const std::vector<Vector6d>& Wr,
                                  const Vector6d& Ad, const std::vector<Vector6d>& Wd) const {
        Eigen::VectorXd qdd = restQdd0() - Y * Ar;
        bool damped = hasDampingShare() || !Ad.isZero(0.0);
        for (std::size_t j = 0; j < Wd.size() && !damped; ++j)
            damped = !Wd[j].isZero(0.0);
        if (!damped) {
            for (std::size_t j = 0; j < Wr.size() && j < ports.size(); ++j)
                qdd += ports[j].Z * Wr[j];
            return qdd;
        }
        Eigen::VectorXd qddd = -(Y * Ad);
        if (hasDampingShare())
            qddd += damping.qdd0;
        for (std::size_t j = 0; j < Wr.size() && j < ports.size(); ++j) {
            qdd += ports[j].Z * Wr[j];
            qddd += ports[j].Z * Wd[j];
        }
        qdd += qddd;
        return qdd;
    }
};

/** Power budget of the non-conservative beam forces at one instant, W. */
struct DissipationBreakdown {
    double rayleigh = 0;      ///< power of the Rayleigh damping forces (<= 0)
    double linearDrag = 0;    ///< power of the linear drag (beta1, <= 0)
    double quadraticDrag = 0; ///< power of the quadratic drag (beta2, <= 0)
    /** Sum of the three. */
    double total() const { return rayleigh + linearDrag + quadraticDrag; }
};

} // namespace flexbeam
#endif
