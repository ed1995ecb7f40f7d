#ifndef FLEXBEAM_DETAIL_MODAL_REDUCTION_H
#define FLEXBEAM_DETAIL_MODAL_REDUCTION_H
// Modal reduction on the operators alone (no BeamModel): the modal basis of a
// set of FE operators and the Galerkin projection of every operator onto a
// basis. BeamModel (BeamModel.cpp) chooses the operators the basis is
// computed from (its own, or those of the beam loaded by its basis bodies)
// and keeps the result. Not part of the public API.

#include "flexbeam/model/BeamOptions.h"
#include "flexbeam/model/detail/Operators.h"

#include <Eigen/Core>

namespace flexbeam::detail {

/** Mass-normalized modes of FE operators, ascending frequencies. */
struct ModalBasis {
    Eigen::MatrixXd vectors;     ///< numDofs x k, M-orthonormal in ref's mass matrix
    Eigen::VectorXd frequencies; ///< k frequencies, rad/s
};

/** The k modes ModalOptions @p mo asks for (numModes, or every mode below
cutoffFrequency) of the beam whose operators are @p ref, with the stiffness
of the reference spin (mo.spinRate about z_F, F at mo.spinRadius from the
axis): K - Omega^2/2 d2 I_zz/dq2 + a_x d2 c_x/dq2. Throws
std::invalid_argument for a reference spin whose stiffness is not positive
definite (the TLM above its critical rate) or a cutoff below the first mode. */
ModalBasis computeModalBasis(const FeOperators& ref, const ModalOptions& mo);

/** Every operator of @p fe projected onto @p basis (Phi^T A Phi, Phi^T v),
with the mass matrix factored and the constant solves precomputed. The
linear-drag operator is projected only when @p linearDrag is set. */
ModalOperators projectOperators(const FeOperators& fe, const Eigen::MatrixXd& basis,
                                bool linearDrag);

} // namespace flexbeam::detail
#endif
