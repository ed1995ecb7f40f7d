// Modal reduction of a BeamModel (ModalOptions): the basis and the Galerkin
// projection of every operator.
#include "flexbeam/BeamModel.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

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

detail::SecondOrderInertia<Eigen::MatrixXd>
project(const detail::SecondOrderInertia<BandMatrix>& t, const Eigen::MatrixXd& phi) {
    detail::SecondOrderInertia<Eigen::MatrixXd> r;
    r.mass = t.mass;
    for (int e = 0; e < detail::kNumEntries; ++e) {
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

void BeamModel::buildModalBasis() {
    const ModalOptions& mo = options_.modal;
    const double W2 = mo.spinRate * mo.spinRate;
    // Reference stiffness of the beam spinning at Omega about z_F with F's
    // origin at distance r from the axis (a_x = -Omega^2 r): K - Omega^2/2
    // d2 I_zz/dq2 + a_x d2 c_x/dq2, i.e. K - Omega^2 (M11 + M22) + Omega^2
    // (r D0 + D1) for the centroid (eq. 27, CCM; the TLM has no D terms),
    // with the contributions of the tip body and the carried bodies.
    // With basis bodies, the modes of the beam that carries them too.
    std::unique_ptr<BeamModel> loaded;
    if (!basisBodies_.empty()) {
        BeamOptions plain = options_;
        plain.modal = ModalOptions();
        std::vector<AttachedBody> all = bodies_;
        all.insert(all.end(), basisBodies_.begin(), basisBodies_.end());
        loaded = std::make_unique<BeamModel>(profile_, plain, std::move(all));
    }
    const detail::FeOperators& ref = loaded ? loaded->fe_ : fe_;
    Eigen::MatrixXd K = ref.stiffness.toDense();
    if (W2 > 0) {
        const auto& k = ref.kinetic;
        if (k.entry[detail::kIzz].c2.size() > 0)
            K -= 0.5 * W2 * k.entry[detail::kIzz].c2.toDense();
        if (k.entry[detail::kCx].c2.size() > 0)
            K -= W2 * mo.spinRadius * k.entry[detail::kCx].c2.toDense();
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
    basis_ = vectors.leftCols(k); // M-orthonormal
    if (loaded) {
        // The same span, M-orthonormal in this model's own mass matrix.
        const Eigen::MatrixXd Mown = mass().toDense();
        const Eigen::MatrixXd G = basis_.transpose() * Mown * basis_;
        const Eigen::LLT<Eigen::MatrixXd> llt(G);
        basis_ = llt.matrixU().solve<Eigen::OnTheRight>(basis_);
    }
    modalFrequencies_ = w.head(k);
    modal_.kinetic = project(fe_.kinetic, basis_);
    if (options_.linearDrag > 0)
        modal_.unitLine = project(fe_.unitLine, basis_);
    for (const auto& h : fe_.dragStations)
        modal_.dragStations.push_back(project(h, basis_));
    modal_.stiffness = project(fe_.stiffness, basis_);
    modal_.damping = project(fe_.damping, basis_);
    for (const auto& fb : fe_.bodies) {
        detail::AttachmentOps<Eigen::MatrixXd> mb;
        mb.k = fb.k;
        mb.S = fb.S * basis_;
        mb.Ds = project(fb.Ds, basis_);
        modal_.bodies.push_back(std::move(mb));
    }
    modal_.massFactor = detail::DenseCholesky(modal_.kinetic.M);
    detail::precomputeSolves(modal_);
}

} // namespace flexbeam
