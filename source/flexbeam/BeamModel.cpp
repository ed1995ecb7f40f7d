#include "flexbeam/BeamModel.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

namespace {

// 5-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 9.
constexpr int kGauss = 5;
constexpr double kGaussX[kGauss] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                    0.5384693101056831, 0.9061798459386640};
constexpr double kGaussW[kGauss] = {0.2369268850561891, 0.4786286704993665,
                                    0.5688888888888889, 0.4786286704993665,
                                    0.2369268850561891};

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& unit,
                         const std::string& rule) {
    std::ostringstream os;
    os.precision(10);
    os << "flexbeam: " << parameter << " must " << rule << ", got " << value;
    if (!unit.empty()) os << " " << unit;
    throw std::invalid_argument(os.str());
}

void requirePositive(const std::string& name, double v, const std::string& unit) {
    if (!std::isfinite(v) || !(v > 0)) reject(name, v, unit, "be positive and finite");
}

void requireNonNegative(const std::string& name, double v, const std::string& unit) {
    if (!std::isfinite(v) || v < 0) reject(name, v, unit, "be non-negative and finite");
}

// Adds scale * a^T b to B for the entries whose global indices are valid.
template <int NA, int NB>
void addOuter(BandMatrix& B, const int (&ia)[NA], const double (&a)[NA], const int (&ib)[NB],
              const double (&b)[NB], double scale) {
    for (int r = 0; r < NA; ++r) {
        if (ia[r] < 0) continue;
        for (int c = 0; c < NB; ++c) {
            if (ib[c] < 0) continue;
            B.add(ia[r], ib[c], scale * a[r] * b[c]);
        }
    }
}

template <int N>
void addRow(Eigen::VectorXd& v, const int (&idx)[N], const double (&a)[N], double scale) {
    for (int r = 0; r < N; ++r)
        if (idx[r] >= 0) v[idx[r]] += scale * a[r];
}

template <int N>
double dotRow(const int (&idx)[N], const double (&a)[N], const Eigen::VectorXd& q) {
    double s = 0;
    for (int r = 0; r < N; ++r)
        if (idx[r] >= 0) s += a[r] * q[idx[r]];
    return s;
}

Eigen::Matrix3d cross(const Eigen::Vector3d& c) {
    Eigen::Matrix3d m;
    m << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
    return m;
}

} // namespace

void validateBeamInput(const BeamSection& s, const BeamOptions& o) {
    requirePositive("BeamSection.massPerLength (rho)", s.massPerLength, "kg/m");
    requirePositive("BeamSection.bendingStiffness (EI)", s.bendingStiffness, "N m^2");
    if (o.axialDofs)
        requirePositive("BeamSection.axialStiffness (EA, axial DOFs on)", s.axialStiffness, "N");
    else
        requireNonNegative("BeamSection.axialStiffness (EA)", s.axialStiffness, "N");
    requirePositive("BeamOptions.length (L)", o.length, "m");
    if (o.elementLengths.empty()) {
        if (o.numElements < 1 || o.numElements > 100000)
            reject("BeamOptions.numElements", o.numElements, "", "be in [1, 100000]");
    } else {
        double sum = 0;
        for (std::size_t i = 0; i < o.elementLengths.size(); ++i) {
            requirePositive("BeamOptions.elementLengths[" + std::to_string(i) + "]",
                            o.elementLengths[i], "m");
            sum += o.elementLengths[i];
        }
        if (std::abs(sum - o.length) > 1e-9 * o.length)
            reject("sum of BeamOptions.elementLengths", sum, "m",
                   "equal BeamOptions.length = " + std::to_string(o.length) + " m");
    }
    requireNonNegative("BeamOptions.tipMass (m_t)", o.tipMass, "kg");
    if (!std::isnan(o.tipMassPosition) &&
        (!std::isfinite(o.tipMassPosition) || !(o.tipMassPosition > 0) ||
         o.tipMassPosition > o.length))
        reject("BeamOptions.tipMassPosition (L_t)", o.tipMassPosition, "m",
               "lie in (0, L] with L = " + std::to_string(o.length) + " m");
    requireNonNegative("BeamOptions.tipRotaryInertia", o.tipRotaryInertia, "kg m^2");
    requireNonNegative("BeamOptions.rayleighMass (b1)", o.rayleighMass, "1/s");
    requireNonNegative("BeamOptions.rayleighStiffness (b2)", o.rayleighStiffness, "s");
    requireNonNegative("BeamOptions.linearDrag (beta1)", o.linearDrag, "N s/m^2");
    requireNonNegative("BeamOptions.quadraticDrag (beta2)", o.quadraticDrag, "N s^2/m^3");
    if (!std::isnan(o.deflectionScale))
        requirePositive("BeamOptions.deflectionScale", o.deflectionScale, "m");
    if (!std::isnan(o.divergenceLimit))
        requirePositive("BeamOptions.divergenceLimit", o.divergenceLimit, "m");
    const ModalOptions& m = o.modal;
    if (m.enabled) {
        const int ne = o.elementLengths.empty() ? o.numElements : int(o.elementLengths.size());
        const int ndof = ne * (o.axialDofs ? 3 : 2);
        if (std::isnan(m.cutoffFrequency)) {
            if (m.numModes < 1 || m.numModes > ndof)
                reject("BeamOptions.modal.numModes (k)", m.numModes, "",
                       "lie in [1, " + std::to_string(ndof) +
                           "] (1 <= k <= number of FE coordinates)");
        } else {
            requirePositive("BeamOptions.modal.cutoffFrequency", m.cutoffFrequency, "rad/s");
            if (m.numModes != 0)
                reject("BeamOptions.modal.numModes", m.numModes, "",
                       "be 0 when cutoffFrequency selects the modes");
        }
        if (!std::isfinite(m.spinRate))
            reject("BeamOptions.modal.spinRate", m.spinRate, "rad/s", "be finite");
        requireNonNegative("BeamOptions.modal.spinRadius", m.spinRadius, "m");
    }
}

Matrix6d InertiaAtQ::spatialInertia() const {
    Matrix6d m = Matrix6d::Zero();
    m.block<3, 3>(0, 0) = inertia;
    m.block<3, 3>(0, 3) = cross(c);
    m.block<3, 3>(3, 0) = -cross(c);
    m.block<3, 3>(3, 3) = mass * Eigen::Matrix3d::Identity();
    return m;
}

Eigen::VectorXd BeamDynamics::accelerations(const Vector6d& A) const {
    return qdd0 - Y * Eigen::Vector3d(A[2], A[3], A[4]);
}

namespace detail {
DenseCholesky::DenseCholesky(const Eigen::MatrixXd& a) {
    Eigen::LLT<Eigen::MatrixXd> llt(a);
    if (llt.info() != Eigen::Success)
        throw std::runtime_error("DenseCholesky: matrix is not positive definite");
    l = llt.matrixL();
}
Eigen::VectorXd DenseCholesky::solve(const Eigen::VectorXd& b) const {
    const Eigen::VectorXd y = l.triangularView<Eigen::Lower>().solve(b);
    return l.transpose().triangularView<Eigen::Upper>().solve(y);
}
Eigen::MatrixXd DenseCholesky::solve(const Eigen::MatrixXd& b) const {
    const Eigen::MatrixXd y = l.triangularView<Eigen::Lower>().solve(b);
    return l.transpose().triangularView<Eigen::Upper>().solve(y);
}
} // namespace detail

namespace {

// The operations the equations need, for banded (FE) and dense (modal) operators.
Eigen::VectorXd mul(const BandMatrix& a, const Eigen::VectorXd& x) { return a * x; }
Eigen::VectorXd mul(const Eigen::MatrixXd& a, const Eigen::VectorXd& x) { return a * x; }
Eigen::VectorXd mulT(const BandMatrix& a, const Eigen::VectorXd& x) { return a.transposeTimes(x); }
Eigen::VectorXd mulT(const Eigen::MatrixXd& a, const Eigen::VectorXd& x) {
    return a.transpose() * x;
}
double bil(const BandMatrix& a, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return a.bilinear(x, y);
}
double bil(const Eigen::MatrixXd& a, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return x.dot(a * y);
}
bool isEmpty(const BandMatrix& a) { return a.size() == 0; }
bool isEmpty(const Eigen::MatrixXd& a) { return a.size() == 0; }

template <class Mat>
InertiaAtQ inertiaAtT(const MassMomentsT<Mat>& mm, const Eigen::VectorXd& q) {
    const bool geometric = !isEmpty(mm.d0);
    InertiaAtQ r;
    r.mass = mm.mass;
    r.m12q = mul(mm.m12, q);
    r.m21q = mulT(mm.m12, q);
    r.d0q = geometric ? mul(mm.d0, q) : Eigen::VectorXd::Zero(q.size());
    r.d1q = geometric ? mul(mm.d1, q) : Eigen::VectorXd::Zero(q.size());
    const Eigen::VectorXd gq = r.m21q - r.m12q; // G q, G = R^T - R (eq. 23)
    r.c = Eigen::Vector3d(mm.firstMoment + mm.u01.dot(q) - 0.5 * q.dot(r.d0q), mm.u02.dot(q), 0);
    const double pxx = mm.secondMoment + 2 * mm.u11.dot(q) - q.dot(r.d1q) + bil(mm.m11, q, q);
    const double pyy = bil(mm.m22, q, q);
    const double pxy = mm.u12.dot(q) + q.dot(r.m12q);
    r.inertia << pyy, -pxy, 0, -pxy, pxx, 0, 0, 0, pxx + pyy + mm.rotaryInertia;
    // E columns. alpha_z: r_A-free part of M_q_theta with the sign of (26)
    // corrected, U12^T + G q (+ rotary inertia); a_x: U01^T - D0 q; a_y: U02^T.
    r.eAz = mm.u12 + gq;
    if (mm.rotaryInertia > 0) r.eAz += mm.rotaryInertia * mm.slopeRow;
    r.eAx = mm.u01 - r.d0q;
    r.eAy = mm.u02;
    return r;
}

// p = (M qd + E V, M_rig V + E^T qd): the momenta of T2 = 1/2 [V; qd]^T
// [[M_rig, E^T], [E, M]] [V; qd].
template <class Mat>
std::pair<Eigen::VectorXd, Vector6d> momentumT(const MassMomentsT<Mat>& mm,
                                               const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& qd, const FrameMotion& V) {
    const InertiaAtQ it = inertiaAtT(mm, q);
    const Eigen::Vector3d& w = V.omega;
    const Eigen::Vector3d& v = V.velocity;
    Eigen::VectorXd pq = mul(mm.mass_qq, qd) + w.z() * it.eAz + v.x() * it.eAx + v.y() * it.eAy;
    Vector6d P = it.spatialInertia() * V.spatial();
    P[2] += it.eAz.dot(qd);
    P[3] += it.eAx.dot(qd);
    P[4] += it.eAy.dot(qd);
    return {pq, P};
}

// Eq. (41): a linear drag whose per-length coefficient beta2 |v + omega x x e_x|
// is frozen at the rigid speed of the undeformed point; the speed factor is
// interpolated linearly between the stations (hat densities).
template <class Mat>
std::pair<Eigen::VectorXd, Vector6d> quadraticDragT(const std::vector<MassMomentsT<Mat>>& hats,
                                                    double beta2, double L,
                                                    const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& qd,
                                                    const FrameMotion& V) {
    Eigen::VectorXd fq = Eigen::VectorXd::Zero(q.size());
    Vector6d W = Vector6d::Zero();
    const int m = int(hats.size());
    for (int j = 0; j < m; ++j) {
        const double x = L * j / (m - 1);
        const double c =
            beta2 * (V.velocity + V.omega.cross(Eigen::Vector3d(x, 0, 0))).norm();
        if (c == 0) continue;
        const auto [pq, P] = momentumT(hats[j], q, qd, V);
        fq -= c * pq;
        W -= c * P;
    }
    return {fq, W};
}

template <class Ops>
BeamDynamics evaluateT(const Ops& ops, const BeamOptions& o, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd, const FrameMotion& V) {
    const auto& mm = ops.inertia;
    const bool geometric = !isEmpty(mm.d0);
    const InertiaAtQ it = inertiaAtT(mm, q);
    const Eigen::Vector3d& w = V.omega;
    const double wx = w.x(), wy = w.y(), wz = w.z();
    const double sxy = wy * wy + wz * wz, sxz = wx * wx + wz * wz;

    // q equations: velocity-dependent inertia terms, order <= 1 in (q, qd).
    const Eigen::VectorXd gqd = mulT(mm.m12, qd) - mul(mm.m12, qd);
    const Eigen::VectorXd m11q = mul(mm.m11, q), m22q = mul(mm.m22, q);
    Eigen::VectorXd f = sxy * mm.u11 - wx * wy * mm.u12 + sxy * m11q -
                        wx * wy * (it.m12q + it.m21q) + sxz * m22q - 2 * wz * gqd -
                        sxy * it.d1q; // = -(centrifugal, Coriolis, geometric) terms
    f -= mul(ops.stiffness, q);
    if (o.rayleighMass > 0) f -= o.rayleighMass * mul(ops.beamMass, qd);
    if (o.rayleighStiffness > 0) f -= o.rayleighStiffness * mul(ops.stiffness, qd);

    Vector6d W = Vector6d::Zero(); // applied (drag) force on the hub
    if (o.linearDrag > 0) {
        const auto [pq, P] = momentumT(ops.unitLine, q, qd, V);
        f -= o.linearDrag * pq;
        W -= o.linearDrag * P;
    }
    if (o.quadraticDrag > 0) {
        const auto [fq, Wq] = quadraticDragT(ops.dragStations, o.quadraticDrag, o.length, q, qd, V);
        f += fq;
        W += Wq;
    }

    // Hub reaction: velocity-dependent terms b = d/dt(momentum) at A = 0, qdd = 0.
    const Eigen::Vector3d cdot(mm.u01.dot(qd) - qd.dot(it.d0q), mm.u02.dot(qd), 0);
    const Eigen::Vector3d h(0, 0, it.eAz.dot(qd));
    const double pxxd = 2 * mm.u11.dot(qd) - 2 * qd.dot(it.d1q) + 2 * qd.dot(m11q);
    const double pyyd = 2 * qd.dot(m22q);
    const double pxyd = mm.u12.dot(qd) + qd.dot(it.m21q) + qd.dot(it.m12q);
    Eigen::Matrix3d idot;
    idot << pyyd, -pxyd, 0, -pxyd, pxxd, 0, 0, 0, pxxd + pyyd;
    const double qdd0qd = geometric ? bil(mm.d0, qd, qd) : 0.0;
    const Eigen::Vector3d bM = w.cross(it.inertia * w) + idot * w + w.cross(h);
    const Eigen::Vector3d bF = w.cross(w.cross(it.c)) + 2 * w.cross(cdot) -
                               Eigen::Vector3d(qdd0qd, 0, 0);
    W.head<3>() -= bM;
    W.tail<3>() -= bF;

    Eigen::Matrix<double, Eigen::Dynamic, 3> E(q.size(), 3);
    E.col(0) = it.eAz;
    E.col(1) = it.eAx;
    E.col(2) = it.eAy;
    BeamDynamics d;
    d.qdd0 = ops.massFactor.solve(f);
    d.Y = ops.massFactor.solve(Eigen::MatrixXd(E));
    const Eigen::Matrix3d EtY = E.transpose() * d.Y;
    const Eigen::Vector3d Etq = E.transpose() * d.qdd0;
    d.W0 = W;
    d.W0.segment<3>(2) -= Etq;
    d.Lambda = -it.spatialInertia();
    d.Lambda.block<3, 3>(2, 2) += EtY;
    return d;
}

template <class Ops>
DissipationBreakdown dissipationT(const Ops& ops, const BeamOptions& o, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, const FrameMotion& V) {
    DissipationBreakdown d;
    if (o.rayleighMass > 0) d.rayleigh += o.rayleighMass * bil(ops.beamMass, qd, qd);
    if (o.rayleighStiffness > 0) d.rayleigh += o.rayleighStiffness * bil(ops.stiffness, qd, qd);
    if (o.linearDrag > 0) {
        const auto [pq, P] = momentumT(ops.unitLine, q, qd, V);
        d.linearDrag = o.linearDrag * (pq.dot(qd) + P.dot(V.spatial()));
    }
    if (o.quadraticDrag > 0) {
        const auto [fq, W] = quadraticDragT(ops.dragStations, o.quadraticDrag, o.length, q, qd, V);
        d.quadraticDrag = -(fq.dot(qd) + W.dot(V.spatial()));
    }
    return d;
}

// Phi^T A Phi for a banded A.
Eigen::MatrixXd project(const BandMatrix& a, const Eigen::MatrixXd& phi) {
    if (a.size() == 0) return {};
    Eigen::MatrixXd aphi(phi.rows(), phi.cols());
    for (int c = 0; c < phi.cols(); ++c) aphi.col(c) = a * Eigen::VectorXd(phi.col(c));
    return phi.transpose() * aphi;
}

MassMomentsT<Eigen::MatrixXd> project(const MassMoments& m, const Eigen::MatrixXd& phi) {
    MassMomentsT<Eigen::MatrixXd> r;
    r.mass = m.mass;
    r.firstMoment = m.firstMoment;
    r.secondMoment = m.secondMoment;
    r.u01 = phi.transpose() * m.u01;
    r.u02 = phi.transpose() * m.u02;
    r.u11 = phi.transpose() * m.u11;
    r.u12 = phi.transpose() * m.u12;
    r.m11 = project(m.m11, phi);
    r.m22 = project(m.m22, phi);
    r.m12 = project(m.m12, phi);
    r.d0 = project(m.d0, phi);
    r.d1 = project(m.d1, phi);
    r.mass_qq = project(m.mass_qq, phi);
    r.rotaryInertia = m.rotaryInertia;
    r.slopeRow = phi.transpose() * m.slopeRow;
    return r;
}

} // namespace

BeamModel::BeamModel(const BeamSection& section, const BeamOptions& options)
    : section_(section), options_(options) {
    validateBeamInput(section, options);
    nodes_.push_back(0.0);
    if (options.elementLengths.empty()) {
        for (int e = 1; e <= options.numElements; ++e)
            nodes_.push_back(options.length * double(e) / options.numElements);
    } else {
        double x = 0;
        for (double l : options.elementLengths) nodes_.push_back(x += l);
    }
    nodes_.back() = options.length;
    tipX_ = std::isnan(options.tipMassPosition) ? options.length : options.tipMassPosition;

    std::vector<PointMass> tip;
    if (options.tipMass > 0) tip.push_back({options.tipMass, tipX_});
    const double rho = section.massPerLength;
    fe_.inertia = assembleMoments([rho](double) { return rho; }, tip, options.tipRotaryInertia);
    // What a scene does not use is not assembled.
    if (options.linearDrag > 0)
        fe_.unitLine = assembleMoments([](double) { return 1.0; }, {}, 0.0);
    if (options.quadraticDrag > 0) {
        std::vector<double> stations;
        for (int j = 0; j < kDragStations; ++j)
            stations.push_back(options.length * j / (kDragStations - 1));
        const double h = options.length / (kDragStations - 1);
        for (int j = 0; j < kDragStations; ++j) {
            const double xj = stations[j];
            fe_.dragStations.push_back(assembleMoments(
                [xj, h](double x) { return std::max(0.0, 1.0 - std::abs(x - xj) / h); }, {}, 0.0,
                stations));
        }
    }
    if (options.rayleighMass > 0)
        fe_.beamMass = options.tipMass > 0 || options.tipRotaryInertia > 0
                           ? assembleMoments([rho](double) { return rho; }, {}, 0.0).mass_qq
                           : fe_.inertia.mass_qq;

    const int n = numDofs(), kd = 2 * dofsPerNode() - 1;
    fe_.stiffness = BandMatrix(n, kd);
    for (int e = 0; e < numElements(); ++e) {
        const double a = nodes_[e], b = nodes_[e + 1], h = 0.5 * (b - a);
        for (int g = 0; g < kGauss; ++g) {
            const ElementShape sh = shapeAt(a + h * (1 + kGaussX[g]));
            const double w = h * kGaussW[g];
            addOuter(fe_.stiffness, sh.idx1, sh.dn1, sh.idx1, sh.dn1, w * section.axialStiffness);
            addOuter(fe_.stiffness, sh.idx2, sh.ddn2, sh.idx2, sh.ddn2,
                     w * section.bendingStiffness);
        }
    }
    fe_.massFactor = BandCholesky(fe_.inertia.mass_qq);
    if (options.modal.enabled) buildModalBasis();
}

void BeamModel::buildModalBasis() {
    const ModalOptions& mo = options_.modal;
    const double W2 = mo.spinRate * mo.spinRate;
    // Reference stiffness of the beam spinning at Omega about z_F with F's
    // origin at distance r from the axis: K - Omega^2 (M11 + M22) +
    // Omega^2 (r D0 + D1) (eq. 27, CCM; the TLM has no D terms).
    Eigen::MatrixXd K = fe_.stiffness.toDense();
    if (W2 > 0) {
        K -= W2 * (fe_.inertia.m11.toDense() + fe_.inertia.m22.toDense());
        if (fe_.inertia.d0.size() > 0)
            K += W2 * (mo.spinRadius * fe_.inertia.d0.toDense() + fe_.inertia.d1.toDense());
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
    const Eigen::MatrixXd M = mass().toDense();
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
        const Eigen::VectorXd v = es.eigenvectors().col(src);
        vectors.col(i) = v / std::sqrt(v.dot(M * v));
    }
    int k = mo.numModes;
    if (!std::isnan(mo.cutoffFrequency)) {
        k = 0;
        while (k < w.size() && w[k] < mo.cutoffFrequency) ++k;
        if (k == 0) {
            std::ostringstream os;
            os << "flexbeam: BeamOptions.modal.cutoffFrequency = " << mo.cutoffFrequency
               << " rad/s selects no mode: it must exceed the lowest modal frequency " << w[0]
               << " rad/s";
            throw std::invalid_argument(os.str());
        }
    }
    basis_ = vectors.leftCols(k); // M-orthonormal
    modalFrequencies_ = w.head(k);
    modal_.inertia = project(fe_.inertia, basis_);
    if (options_.linearDrag > 0) modal_.unitLine = project(fe_.unitLine, basis_);
    for (const MassMoments& h : fe_.dragStations) modal_.dragStations.push_back(project(h, basis_));
    modal_.stiffness = project(fe_.stiffness, basis_);
    if (options_.rayleighMass > 0) modal_.beamMass = project(fe_.beamMass, basis_);
    modal_.massFactor = detail::DenseCholesky(modal_.inertia.mass_qq);
}

Eigen::VectorXd BeamModel::toFE(const Eigen::VectorXd& x) const {
    return isReduced() ? Eigen::VectorXd(basis_ * x) : x;
}

Eigen::VectorXd BeamModel::fromFE(const Eigen::VectorXd& q) const {
    return isReduced() ? Eigen::VectorXd(basis_.transpose() * (mass() * q)) : q;
}

int BeamModel::dofIndex(int node, Dof d) const {
    if (node <= 0 || node > numElements()) return -1;
    const int base = (node - 1) * dofsPerNode();
    const int ax = options_.axialDofs ? 1 : 0;
    switch (d) {
    case Dof::Axial: return options_.axialDofs ? base : -1;
    case Dof::Transverse: return base + ax;
    case Dof::Slope: return base + ax + 1;
    }
    return -1;
}

int BeamModel::elementOf(double x) const {
    const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), x);
    const int e = int(it - nodes_.begin()) - 1;
    return std::clamp(e, 0, numElements() - 1);
}

ElementShape BeamModel::shapeAt(double x) const {
    const int e = elementOf(x);
    const double l = nodes_[e + 1] - nodes_[e];
    const double t = (x - nodes_[e]) / l, t2 = t * t, t3 = t2 * t;
    ElementShape s;
    s.idx1[0] = dofIndex(e, Dof::Axial);
    s.idx1[1] = dofIndex(e + 1, Dof::Axial);
    s.n1[0] = 1 - t;
    s.n1[1] = t;
    s.dn1[0] = -1 / l;
    s.dn1[1] = 1 / l;
    s.idx2[0] = dofIndex(e, Dof::Transverse);
    s.idx2[1] = dofIndex(e, Dof::Slope);
    s.idx2[2] = dofIndex(e + 1, Dof::Transverse);
    s.idx2[3] = dofIndex(e + 1, Dof::Slope);
    s.n2[0] = 1 - 3 * t2 + 2 * t3;
    s.n2[1] = l * (t - 2 * t2 + t3);
    s.n2[2] = 3 * t2 - 2 * t3;
    s.n2[3] = l * (t3 - t2);
    s.dn2[0] = (-6 * t + 6 * t2) / l;
    s.dn2[1] = 1 - 4 * t + 3 * t2;
    s.dn2[2] = (6 * t - 6 * t2) / l;
    s.dn2[3] = 3 * t2 - 2 * t;
    s.ddn2[0] = (-6 + 12 * t) / (l * l);
    s.ddn2[1] = (-4 + 6 * t) / l;
    s.ddn2[2] = (6 - 12 * t) / (l * l);
    s.ddn2[3] = (6 * t - 2) / l;
    return s;
}

MassMoments BeamModel::assembleMoments(const std::function<double(double)>& mu,
                                       const std::vector<PointMass>& points,
                                       double rotaryInertia,
                                       const std::vector<double>& densityBreaks) const {
    const int n = numDofs(), kd = 2 * dofsPerNode() - 1;
    const bool geometric = options_.model == DeformationModel::CCM;
    const double L = options_.length;
    MassMoments mm;
    mm.u01 = mm.u02 = mm.u11 = mm.u12 = Eigen::VectorXd::Zero(n);
    mm.m11 = mm.m22 = mm.m12 = BandMatrix(n, kd);
    mm.d0 = mm.d1 = BandMatrix(geometric ? n : 0, geometric ? kd : 0);

    // Integration intervals: between element nodes, point masses (where the
    // tension C(s) jumps) and the breaks of the density.
    std::vector<double> cuts = nodes_;
    for (const PointMass& p : points) cuts.push_back(p.x);
    for (double b : densityBreaks) cuts.push_back(b);
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> br;
    for (double c : cuts)
        if (c >= 0 && c <= L && (br.empty() || c - br.back() > 1e-12 * L)) br.push_back(c);
    br.back() = L;
    const int ni = int(br.size()) - 1;

    auto gaussIntegral = [&](double a, double b, auto&& fn) {
        double s = 0, h = 0.5 * (b - a);
        for (int g = 0; g < kGauss; ++g) s += h * kGaussW[g] * fn(a + h * (1 + kGaussX[g]));
        return s;
    };
    // Downstream integrals of the line density beyond interval i:
    // tail0[i] = int_{br[i+1]}^L mu, tail1[i] = int_{br[i+1]}^L mu x.
    std::vector<double> tail0(ni, 0.0), tail1(ni, 0.0);
    if (geometric && mu)
        for (int i = ni - 2; i >= 0; --i) {
            tail0[i] = tail0[i + 1] + gaussIntegral(br[i + 1], br[i + 2], mu);
            tail1[i] = tail1[i + 1] +
                       gaussIntegral(br[i + 1], br[i + 2], [&](double x) { return mu(x) * x; });
        }
    for (int i = 0; i < ni; ++i) {
        const double a = br[i], b = br[i + 1], h = 0.5 * (b - a);
        for (int g = 0; g < kGauss; ++g) {
            const double s = a + h * (1 + kGaussX[g]), w = h * kGaussW[g];
            const ElementShape sh = shapeAt(s);
            const double m = mu ? mu(s) : 0.0;
            if (m != 0.0) {
                mm.mass += w * m;
                mm.firstMoment += w * m * s;
                mm.secondMoment += w * m * s * s;
                addRow(mm.u01, sh.idx1, sh.n1, w * m);
                addRow(mm.u11, sh.idx1, sh.n1, w * m * s);
                addRow(mm.u02, sh.idx2, sh.n2, w * m);
                addRow(mm.u12, sh.idx2, sh.n2, w * m * s);
                addOuter(mm.m11, sh.idx1, sh.n1, sh.idx1, sh.n1, w * m);
                addOuter(mm.m22, sh.idx2, sh.n2, sh.idx2, sh.n2, w * m);
                addOuter(mm.m12, sh.idx1, sh.n1, sh.idx2, sh.n2, w * m);
            }
            if (!geometric) continue;
            // C0(s) = int_s^L mu + point masses beyond s; C1 likewise with x.
            double c0 = tail0[i], c1 = tail1[i];
            if (mu) {
                c0 += gaussIntegral(s, b, mu);
                c1 += gaussIntegral(s, b, [&](double x) { return mu(x) * x; });
            }
            for (const PointMass& p : points)
                if (p.x > s) {
                    c0 += p.mass;
                    c1 += p.mass * p.x;
                }
            addOuter(mm.d0, sh.idx2, sh.dn2, sh.idx2, sh.dn2, w * c0);
            addOuter(mm.d1, sh.idx2, sh.dn2, sh.idx2, sh.dn2, w * c1);
        }
    }
    for (const PointMass& p : points) {
        const ElementShape sh = shapeAt(p.x);
        mm.mass += p.mass;
        mm.firstMoment += p.mass * p.x;
        mm.secondMoment += p.mass * p.x * p.x;
        addRow(mm.u01, sh.idx1, sh.n1, p.mass);
        addRow(mm.u11, sh.idx1, sh.n1, p.mass * p.x);
        addRow(mm.u02, sh.idx2, sh.n2, p.mass);
        addRow(mm.u12, sh.idx2, sh.n2, p.mass * p.x);
        addOuter(mm.m11, sh.idx1, sh.n1, sh.idx1, sh.n1, p.mass);
        addOuter(mm.m22, sh.idx2, sh.n2, sh.idx2, sh.n2, p.mass);
        addOuter(mm.m12, sh.idx1, sh.n1, sh.idx2, sh.n2, p.mass);
    }
    mm.mass_qq = mm.m11;
    mm.mass_qq += mm.m22;
    mm.rotaryInertia = rotaryInertia;
    mm.slopeRow = Eigen::VectorXd::Zero(n);
    if (rotaryInertia > 0) {
        const ElementShape sh = shapeAt(tipX_);
        addRow(mm.slopeRow, sh.idx2, sh.dn2, 1.0);
        addOuter(mm.mass_qq, sh.idx2, sh.dn2, sh.idx2, sh.dn2, rotaryInertia);
    }
    return mm;
}

InertiaAtQ BeamModel::inertiaAt(const MassMoments& mm, const Eigen::VectorXd& q) const {
    return inertiaAtT(mm, q);
}

std::pair<Eigen::VectorXd, Vector6d> BeamModel::momentum(const MassMoments& mm,
                                                         const Eigen::VectorXd& q,
                                                         const Eigen::VectorXd& qd,
                                                         const FrameMotion& V) const {
    return momentumT(mm, q, qd, V);
}

BeamDynamics BeamModel::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                 const FrameMotion& V) const {
    return isReduced() ? evaluateT(modal_, options_, x, xd, V) : evaluateT(fe_, options_, x, xd, V);
}

std::pair<Eigen::VectorXd, Vector6d> BeamModel::generalizedMomentum(const Eigen::VectorXd& x,
                                                                    const Eigen::VectorXd& xd,
                                                                    const FrameMotion& V) const {
    return isReduced() ? momentumT(modal_.inertia, x, xd, V) : momentumT(fe_.inertia, x, xd, V);
}

Eigen::VectorXd BeamModel::multiplyByMass(const Eigen::VectorXd& x) const {
    return isReduced() ? mul(modal_.inertia.mass_qq, x) : mul(fe_.inertia.mass_qq, x);
}

Eigen::VectorXd BeamModel::multiplyByStiffness(const Eigen::VectorXd& x) const {
    return isReduced() ? mul(modal_.stiffness, x) : mul(fe_.stiffness, x);
}

Eigen::Matrix<double, Eigen::Dynamic, 3> BeamModel::couplingColumns(const Eigen::VectorXd& x) const {
    const InertiaAtQ it = isReduced() ? inertiaAtT(modal_.inertia, x) : inertiaAtT(fe_.inertia, x);
    Eigen::Matrix<double, Eigen::Dynamic, 3> E(x.size(), 3);
    E << it.eAz, it.eAx, it.eAy;
    return E;
}

double BeamModel::kineticEnergy(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                const FrameMotion& V) const {
    const auto [px, P] = generalizedMomentum(x, xd, V);
    return 0.5 * (px.dot(xd) + P.dot(V.spatial()));
}

double BeamModel::strainEnergy(const Eigen::VectorXd& x) const {
    return 0.5 * x.dot(multiplyByStiffness(x));
}

Vector6d BeamModel::spatialMomentum(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                    const FrameMotion& V) const {
    return generalizedMomentum(x, xd, V).second;
}

Eigen::Vector3d BeamModel::firstMassMoment(const Eigen::VectorXd& x) const {
    return isReduced() ? inertiaAtT(modal_.inertia, x).c : inertiaAtT(fe_.inertia, x).c;
}

DissipationBreakdown BeamModel::dissipation(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                            const FrameMotion& V) const {
    return isReduced() ? dissipationT(modal_, options_, x, xd, V)
                       : dissipationT(fe_, options_, x, xd, V);
}

double BeamModel::slope(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = shapeAt(x);
    return dotRow(sh.idx2, sh.dn2, q);
}

Eigen::Vector2d BeamModel::displacement(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = shapeAt(x);
    double u1 = dotRow(sh.idx1, sh.n1, q);
    const double u2 = dotRow(sh.idx2, sh.n2, q);
    if (options_.model == DeformationModel::CCM) {
        // w_c(x) = -1/2 int_0^x (w2')^2, eq. (11); Gauss exact (degree 4).
        const int eEnd = elementOf(x);
        double wc = 0;
        for (int e = 0; e <= eEnd; ++e) {
            const double a = nodes_[e], b = std::min(nodes_[e + 1], x), h = 0.5 * (b - a);
            if (b <= a) break;
            for (int g = 0; g < kGauss; ++g) {
                const double s = a + h * (1 + kGaussX[g]);
                const double sl = slope(q, s);
                wc += h * kGaussW[g] * sl * sl;
            }
        }
        u1 -= 0.5 * wc;
    }
    return {u1, u2};
}

double BeamModel::divergenceLimit() const {
    return std::isnan(options_.divergenceLimit) ? options_.length : options_.divergenceLimit;
}

double BeamModel::divergenceMargin(const Eigen::VectorXd& q) const {
    double maxW = 0;
    for (int node = 1; node <= numElements(); ++node)
        maxW = std::max(maxW, std::abs(q[dofIndex(node, Dof::Transverse)]));
    return divergenceLimit() - maxW;
}

std::string BeamModel::checkDivergence(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       double slack) const {
    if (!q.allFinite() || !qd.allFinite())
        return "the deformation became non-finite (NaN or infinite)";
    const double limit = divergenceLimit();
    for (int node = 1; node <= numElements(); ++node) {
        const double w = q[dofIndex(node, Dof::Transverse)];
        if (std::abs(w) >= limit * (1 - slack)) {
            std::ostringstream os;
            os << "the transverse deflection at node " << node << " (x = " << nodes_[node]
               << " m) reached " << w << " m, the divergence limit " << limit
               << " m (BeamOptions::divergenceLimit)";
            if (options_.model == DeformationModel::TLM)
                os << "; the traditional linear model softens with spin and diverges above its "
                      "critical rate";
            return os.str();
        }
    }
    return {};
}

Eigen::VectorXd BeamModel::staticTipLoadShape(double tipDeflection) const {
    Eigen::VectorXd load = Eigen::VectorXd::Zero(numDofs());
    const int tip = dofIndex(numElements(), Dof::Transverse);
    load[tip] = 1.0;
    const Eigen::VectorXd q = BandCholesky(fe_.stiffness).solve(load);
    const Eigen::VectorXd x = fromFE(q);
    return x * (tipDeflection / toFE(x)[tip]);
}

Eigen::VectorXd BeamModel::naturalFrequencies() const {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(fe_.stiffness.toDense(),
                                                                 mass().toDense());
    return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

Eigen::VectorXd BeamModel::stateWeights() const {
    const double L = length();
    const double delta =
        std::isnan(options_.deflectionScale) ? 0.01 * L : options_.deflectionScale;
    const double w1 = 3.516 * std::sqrt(section_.bendingStiffness /
                                        (section_.massPerLength * L * L * L * L));
    // Significance of a unit change of each FE DOF: 1/delta for
    // displacements, L/delta for slopes.
    Eigen::VectorXd fe(numDofs());
    for (int node = 1; node <= numElements(); ++node)
        for (Dof d : {Dof::Axial, Dof::Transverse, Dof::Slope}) {
            const int i = dofIndex(node, d);
            if (i >= 0) fe[i] = d == Dof::Slope ? L / delta : 1.0 / delta;
        }
    const int nc = numCoordinates();
    Eigen::VectorXd w(2 * nc);
    for (int i = 0; i < nc; ++i) {
        // A modal coordinate matters as much as the largest FE DOF it moves.
        const double wi = isReduced() ? basis_.col(i).cwiseAbs().cwiseProduct(fe).maxCoeff()
                                      : fe[i];
        w[i] = wi;
        w[nc + i] = wi / w1;
    }
    return w;
}

} // namespace flexbeam
