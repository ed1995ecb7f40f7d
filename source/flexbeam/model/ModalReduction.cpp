// Modal reduction on the operators (detail/ModalReduction.h): the modal basis
// of FE operators and the Galerkin projection of every operator.
#include "flexbeam/model/detail/ModalReduction.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flexbeam::detail {

namespace {

// Phi^T A Phi for a banded A.
Eigen::MatrixXd project(const BandMatrix& a, const Eigen::MatrixXd& phi) {
    if (a.size() == 0)
        return {};
    Eigen::MatrixXd aphi(phi.rows(), phi.cols());
    for (int c = 0; c < phi.cols(); ++c)
        aphi.col(c) = a * Eigen::VectorXd(phi.col(c));
    return phi.transpose() * aphi;
}

Eigen::VectorXd project(const Eigen::VectorXd& v, const Eigen::MatrixXd& phi) {
    return v.size() == 0 ? Eigen::VectorXd() : Eigen::VectorXd(phi.transpose() * v);
}

SecondOrderInertia<Eigen::MatrixXd>
project(const SecondOrderInertia<BandMatrix>& t, const Eigen::MatrixXd& phi) {
    SecondOrderInertia<Eigen::MatrixXd> r;
    r.mass = t.mass;
    for (int e = 0; e < kNumEntries; ++e) {
        r.entry[e].c0 = t.entry[e].c0;
        r.entry[e].c1 = project(t.entry[e].c1, phi);
        r.entry[e].c2 = project(t.entry[e].c2, phi);
    }
    for (int c = 0; c < 3; ++c) {
        r.e0[c] = project(t.e0[c], phi);
        r.Ga[c] = project(t.Ga[c], phi);
        r.Gs[c] = project(t.Gs[c], phi);
    }
    r.M = project(t.M, phi);
    return r;
}

} // namespace

ModalBasis computeModalBasis(const FeOperators& ref, const ModalOptions& mo) {
    const double W2 = mo.spinRate * mo.spinRate;
    // Reference stiffness of the beam spinning at Omega about z_F with F's
    // origin at distance r from the axis (a_x = -Omega^2 r): K - Omega^2/2
    // d2 I_zz/dq2 + a_x d2 c_x/dq2, i.e. K - Omega^2 (M11 + M22) + Omega^2
    // (r D0 + D1) for the centroid (eq. 27, CCM; the TLM has no D terms),
    // with the contributions of the tip body and the carried bodies.
    Eigen::MatrixXd K = ref.stiffness.toDense();
    if (W2 > 0) {
        const auto& k = ref.kinetic;
        if (k.entry[kIzz].c2.size() > 0)
            K -= 0.5 * W2 * k.entry[kIzz].c2.toDense();
        if (k.entry[kCx].c2.size() > 0)
            K -= W2 * mo.spinRadius * k.entry[kCx].c2.toDense();
    }
    // Solve M phi = mu K phi (mu = 1/omega^2): with K positive definite this is
    // well conditioned for the low modes even on strongly graded meshes, where
    // K phi = omega^2 M phi loses them to round-off.
    if (Eigen::LLT<Eigen::MatrixXd>(K).info() != Eigen::Success) {
        std::ostringstream os;
        os << "flexbeam: BeamOptions.modal.spinRate = " << mo.spinRate
           << " rad/s gives a reference stiffness that is not positive definite; the TLM "
              "softens above its critical rate: choose a lower rate or the CCM";
        throw std::invalid_argument(os.str());
    }
    const Eigen::MatrixXd M = ref.kinetic.M.toDense();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(M, K);
    if (es.info() != Eigen::Success)
        throw std::runtime_error("flexbeam: the modal eigen-solve failed");
    // Ascending frequencies = descending mu; mass-normalize the vectors.
    const int nd = int(M.rows());
    Eigen::VectorXd w(nd);
    Eigen::MatrixXd vectors(nd, nd);
    for (int i = 0; i < nd; ++i) {
        const int src = nd - 1 - i;
        w[i] = 1.0 / std::sqrt(es.eigenvalues()[src]);
        Eigen::VectorXd v = es.eigenvectors().col(src);
        // A deterministic sign: the largest component is positive (the
        // solver's sign is arbitrary and flips with round-off).
        Eigen::Index imax;
        v.cwiseAbs().maxCoeff(&imax);
        if (v[imax] < 0)
            v = -v;
        vectors.col(i) = v / std::sqrt(v.dot(M * v));
    }
    int k = mo.numModes;
    if (!std::isnan(mo.cutoffFrequency)) {
        k = 0;
        while (k < w.size() && w[k] < mo.cutoffFrequency)
            ++k;
        if (k == 0) {
            std::ostringstream os;
            os << "flexbeam: BeamOptions.modal.cutoffFrequency = " << mo.cutoffFrequency
               << " rad/s selects no mode: it must exceed the lowest modal frequency "
               << w[0] << " rad/s";
            throw std::invalid_argument(os.str());
        }
    }
    return {vectors.leftCols(k), w.head(k)};
}

ModalOperators projectOperators(const FeOperators& fe, const Eigen::MatrixXd& basis,
                                bool linearDrag) {
    ModalOperators modal;
    modal.kinetic = project(fe.kinetic, basis);
    if (linearDrag)
        modal.unitLine = project(fe.unitLine, basis);
    for (const auto& h : fe.dragStations)
        modal.dragStations.push_back(project(h, basis));
    modal.stiffness = project(fe.stiffness, basis);
    modal.damping = project(fe.damping, basis);
    for (const auto& fb : fe.bodies) {
        AttachmentOps<Eigen::MatrixXd> mb;
        mb.k = fb.k;
        mb.S = fb.S * basis;
        mb.Ds = project(fb.Ds, basis);
        modal.bodies.push_back(std::move(mb));
    }
    modal.massFactor = DenseCholesky(modal.kinetic.M);
    precomputeSolves(modal);
    return modal;
}

} // namespace flexbeam::detail
