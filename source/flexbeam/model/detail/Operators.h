#ifndef FLEXBEAM_DETAIL_OPERATORS_H
#define FLEXBEAM_DETAIL_OPERATORS_H
// The constant operators of a beam's equations of motion in one coordinate
// system: banded for the FE DOFs, dense k x k for modal coordinates. Not part
// of the public API.

#include "flexbeam/model/BandMatrix.h"
#include "flexbeam/model/detail/Algebra.h"
#include "flexbeam/model/detail/RigidAttachment.h"
#include "flexbeam/model/detail/SecondOrderInertia.h"

#include <Eigen/Core>
#include <vector>

namespace flexbeam::detail {

/** Everything the equations of motion need, in one coordinate system: the
FE DOFs (Mat = BandMatrix) or the modal coordinates (Mat = dense). */
template <class Mat, class Factor> struct Operators {
    /** T2 of everything on the beam: centroid line density, tip mass,
    sections' rotational inertia, tip body and carried bodies; kinetic.M is
    the whole mass matrix. */
    SecondOrderInertia<Mat> kinetic;
    SecondOrderInertia<Mat> unitLine; ///< unit line density: linear drag
    std::vector<SecondOrderInertia<Mat>> dragStations; ///< hat densities: quadratic drag
    Mat stiffness;                                     ///< K (eq. 20)
    Mat damping; ///< Rayleigh damping matrix, sum over DOF families (eq. 35); empty: none
    /** Ports of the carried bodies (their inertia is part of kinetic). */
    std::vector<AttachmentOps<Mat>> bodies;
    Factor massFactor; ///< factored kinetic.M
    /** M^-1 applied to the constant parts of E's columns, so that only the
    q-dependent parts need a solve per evaluation (precomputeSolves()). */
    Eigen::Matrix<double, Eigen::Dynamic, 6> constantY;
};

/** Fills Operators::constantY and every AttachmentOps::MinvSt once the mass
matrix is factored. */
template <class Mat, class Factor> void precomputeSolves(Operators<Mat, Factor>& ops) {
    const auto& k = ops.kinetic;
    const int n = rowsOf(k.M);
    ops.constantY = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
    for (int c = 0; c < 3; ++c) {
        if (k.e0[c].size() > 0)
            ops.constantY.col(c) = ops.massFactor.solve(k.e0[c]);
        if (k.entry[kCx + c].c1.size() > 0)
            ops.constantY.col(3 + c) = ops.massFactor.solve(k.entry[kCx + c].c1);
    }
    for (auto& b : ops.bodies) {
        b.MinvSt.resize(n, 6);
        for (int r = 0; r < 6; ++r)
            b.MinvSt.col(r) =
                ops.massFactor.solve(Eigen::VectorXd(b.S.row(r).transpose()));
    }
}

using FeOperators = Operators<BandMatrix, BandCholesky>;
using ModalOperators = Operators<Eigen::MatrixXd, DenseCholesky>;

} // namespace flexbeam::detail
#endif
