#include "flexbeam/BeamModel.h"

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
    inertia_ = assembleMoments([rho](double) { return rho; }, tip, options.tipRotaryInertia);
    if (options.linearDrag > 0)
        unitLine_ = assembleMoments([](double) { return 1.0; }, {}, 0.0);
    if (options.rayleighMass > 0)
        beamMass_ = options.tipMass > 0 || options.tipRotaryInertia > 0
                        ? assembleMoments([rho](double) { return rho; }, {}, 0.0).mass_qq
                        : inertia_.mass_qq;

    const int n = numDofs(), kd = 2 * dofsPerNode() - 1;
    stiffness_ = BandMatrix(n, kd);
    for (int e = 0; e < numElements(); ++e) {
        const double a = nodes_[e], b = nodes_[e + 1], h = 0.5 * (b - a);
        for (int g = 0; g < kGauss; ++g) {
            const ElementShape sh = shapeAt(a + h * (1 + kGaussX[g]));
            const double w = h * kGaussW[g];
            addOuter(stiffness_, sh.idx1, sh.dn1, sh.idx1, sh.dn1, w * section.axialStiffness);
            addOuter(stiffness_, sh.idx2, sh.ddn2, sh.idx2, sh.ddn2,
                     w * section.bendingStiffness);
        }
    }
    massFactor_ = BandCholesky(inertia_.mass_qq);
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
                                       double rotaryInertia) const {
    const int n = numDofs(), kd = 2 * dofsPerNode() - 1, ne = numElements();
    const bool geometric = options_.model == DeformationModel::CCM;
    MassMoments mm;
    mm.u01 = mm.u02 = mm.u11 = mm.u12 = Eigen::VectorXd::Zero(n);
    mm.m11 = mm.m22 = mm.m12 = BandMatrix(n, kd);
    mm.d0 = mm.d1 = BandMatrix(geometric ? n : 0, geometric ? kd : 0);

    auto gaussIntegral = [&](double a, double b, auto&& fn) {
        double s = 0, h = 0.5 * (b - a);
        for (int g = 0; g < kGauss; ++g) s += h * kGaussW[g] * fn(a + h * (1 + kGaussX[g]));
        return s;
    };
    // Downstream integrals of the line density: tail0[e] = int_{x_{e+1}}^L mu,
    // tail1[e] = int_{x_{e+1}}^L mu x.
    std::vector<double> tail0(ne, 0.0), tail1(ne, 0.0);
    if (geometric && mu) {
        for (int e = ne - 2; e >= 0; --e) {
            const double a = nodes_[e + 1], b = nodes_[e + 2];
            tail0[e] = tail0[e + 1] + gaussIntegral(a, b, [&](double x) { return mu(x); });
            tail1[e] = tail1[e + 1] + gaussIntegral(a, b, [&](double x) { return mu(x) * x; });
        }
    }
    for (int e = 0; e < ne; ++e) {
        std::vector<double> cuts = {nodes_[e]};
        for (const PointMass& p : points)
            if (p.x > nodes_[e] && p.x < nodes_[e + 1]) cuts.push_back(p.x);
        cuts.push_back(nodes_[e + 1]);
        std::sort(cuts.begin(), cuts.end());
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            const double a = cuts[k], b = cuts[k + 1], h = 0.5 * (b - a);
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
                double c0 = tail0[e], c1 = tail1[e];
                if (mu) {
                    c0 += gaussIntegral(s, nodes_[e + 1], [&](double x) { return mu(x); });
                    c1 += gaussIntegral(s, nodes_[e + 1], [&](double x) { return mu(x) * x; });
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
    const bool geometric = options_.model == DeformationModel::CCM;
    InertiaAtQ r;
    r.mass = mm.mass;
    r.m12q = mm.m12 * q;
    r.m21q = mm.m12.transposeTimes(q);
    r.d0q = geometric ? Eigen::VectorXd(mm.d0 * q) : Eigen::VectorXd::Zero(q.size());
    r.d1q = geometric ? Eigen::VectorXd(mm.d1 * q) : Eigen::VectorXd::Zero(q.size());
    const Eigen::VectorXd gq = r.m21q - r.m12q; // G q, G = R^T - R (eq. 23)
    r.c = Eigen::Vector3d(mm.firstMoment + mm.u01.dot(q) - 0.5 * q.dot(r.d0q), mm.u02.dot(q), 0);
    const double pxx = mm.secondMoment + 2 * mm.u11.dot(q) - q.dot(r.d1q) + mm.m11.bilinear(q, q);
    const double pyy = mm.m22.bilinear(q, q);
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

std::pair<Eigen::VectorXd, Vector6d> BeamModel::momentum(const MassMoments& mm,
                                                         const Eigen::VectorXd& q,
                                                         const Eigen::VectorXd& qd,
                                                         const FrameMotion& V) const {
    const InertiaAtQ it = inertiaAt(mm, q);
    const Eigen::Vector3d& w = V.omega;
    const Eigen::Vector3d& v = V.velocity;
    Eigen::VectorXd pq = mm.mass_qq * qd + w.z() * it.eAz + v.x() * it.eAx + v.y() * it.eAy;
    Vector6d P = it.spatialInertia() * V.spatial();
    P[2] += it.eAz.dot(qd);
    P[3] += it.eAx.dot(qd);
    P[4] += it.eAy.dot(qd);
    return {pq, P};
}

BeamDynamics BeamModel::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const FrameMotion& V) const {
    const MassMoments& mm = inertia_;
    const BeamOptions& o = options_;
    const bool geometric = o.model == DeformationModel::CCM;
    const InertiaAtQ it = inertiaAt(mm, q);
    const Eigen::Vector3d& w = V.omega;
    const double wx = w.x(), wy = w.y(), wz = w.z();
    const double sxy = wy * wy + wz * wz, sxz = wx * wx + wz * wz;

    // q equations: velocity-dependent inertia terms, order <= 1 in (q, qd).
    const Eigen::VectorXd m12qd = mm.m12 * qd, m21qd = mm.m12.transposeTimes(qd);
    const Eigen::VectorXd gqd = m21qd - m12qd;
    const Eigen::VectorXd m11q = mm.m11 * q, m22q = mm.m22 * q;
    Eigen::VectorXd f = sxy * mm.u11 - wx * wy * mm.u12 + sxy * m11q -
                        wx * wy * (it.m12q + it.m21q) + sxz * m22q - 2 * wz * gqd -
                        sxy * it.d1q; // = -(centrifugal, Coriolis, geometric) terms
    f -= stiffness_ * q;
    if (o.rayleighMass > 0) f -= o.rayleighMass * (beamMass_ * qd);
    if (o.rayleighStiffness > 0) f -= o.rayleighStiffness * (stiffness_ * qd);

    Vector6d W = Vector6d::Zero(); // applied (drag) force on the hub
    if (o.linearDrag > 0) {
        const auto [pq, P] = momentum(unitLine_, q, qd, V);
        f -= o.linearDrag * pq;
        W -= o.linearDrag * P;
    }
    if (o.quadraticDrag > 0) addQuadraticDrag(q, qd, V, f, W);

    // Hub reaction: velocity-dependent terms b = d/dt(momentum) at A = 0, qdd = 0.
    const Eigen::Vector3d cdot(mm.u01.dot(qd) - qd.dot(it.d0q), mm.u02.dot(qd), 0);
    const Eigen::Vector3d h(0, 0, it.eAz.dot(qd));
    const double pxxd = 2 * mm.u11.dot(qd) - 2 * qd.dot(it.d1q) + 2 * qd.dot(m11q);
    const double pyyd = 2 * qd.dot(m22q);
    const double pxyd = mm.u12.dot(qd) + qd.dot(it.m21q) + qd.dot(it.m12q);
    Eigen::Matrix3d idot;
    idot << pyyd, -pxyd, 0, -pxyd, pxxd, 0, 0, 0, pxxd + pyyd;
    const double qdd0qd = geometric ? mm.d0.bilinear(qd, qd) : 0.0;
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
    d.qdd0 = massFactor_.solve(f);
    d.Y = massFactor_.solve(Eigen::MatrixXd(E));
    const Eigen::Matrix3d EtY = E.transpose() * d.Y;
    const Eigen::Vector3d Etq = E.transpose() * d.qdd0;
    d.W0 = W;
    d.W0.segment<3>(2) -= Etq;
    d.Lambda = -it.spatialInertia();
    d.Lambda.block<3, 3>(2, 2) += EtY;
    return d;
}

void BeamModel::addQuadraticDrag(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const FrameMotion& V, Eigen::VectorXd& fq,
                                 Vector6d& W) const {
    // Eq. (41): F_A2 = -beta2 |v + omega x p0(x)| r_P_dot: a linear drag whose
    // per-length coefficient is frozen at the rigid speed of the undeformed point.
    const Eigen::Vector3d v = V.velocity, w = V.omega;
    const double beta2 = options_.quadraticDrag;
    const MassMoments mm = assembleMoments(
        [&](double x) { return beta2 * (v + w.cross(Eigen::Vector3d(x, 0, 0))).norm(); }, {},
        0.0);
    const auto [pq, P] = momentum(mm, q, qd, V);
    fq -= pq;
    W -= P;
}

double BeamModel::kineticEnergy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const FrameMotion& V) const {
    const auto [pq, P] = momentum(inertia_, q, qd, V);
    return 0.5 * (pq.dot(qd) + P.dot(V.spatial()));
}

double BeamModel::strainEnergy(const Eigen::VectorXd& q) const {
    return 0.5 * stiffness_.bilinear(q, q);
}

Vector6d BeamModel::spatialMomentum(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const FrameMotion& V) const {
    return momentum(inertia_, q, qd, V).second;
}

Eigen::Vector3d BeamModel::firstMassMoment(const Eigen::VectorXd& q) const {
    return inertiaAt(inertia_, q).c;
}

DissipationBreakdown BeamModel::dissipation(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const FrameMotion& V) const {
    DissipationBreakdown d;
    if (options_.rayleighMass > 0) d.rayleigh += options_.rayleighMass * beamMass_.bilinear(qd, qd);
    if (options_.rayleighStiffness > 0)
        d.rayleigh += options_.rayleighStiffness * stiffness_.bilinear(qd, qd);
    if (options_.linearDrag > 0) {
        const auto [pq, P] = momentum(unitLine_, q, qd, V);
        d.linearDrag = options_.linearDrag * (pq.dot(qd) + P.dot(V.spatial()));
    }
    if (options_.quadraticDrag > 0) {
        Eigen::VectorXd fq = Eigen::VectorXd::Zero(q.size());
        Vector6d W = Vector6d::Zero();
        addQuadraticDrag(q, qd, V, fq, W);
        d.quadraticDrag = -(fq.dot(qd) + W.dot(V.spatial()));
    }
    return d;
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
    Eigen::VectorXd q = BandCholesky(stiffness_).solve(load);
    return q * (tipDeflection / q[tip]);
}

Eigen::VectorXd BeamModel::naturalFrequencies() const {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(stiffness_.toDense(),
                                                                 mass().toDense());
    return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

} // namespace flexbeam
