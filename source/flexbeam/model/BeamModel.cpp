#include "flexbeam/model/BeamModel.h"

#include "flexbeam/model/detail/Damping.h"
#include "flexbeam/model/detail/Equations.h"
#include "flexbeam/model/detail/InertiaAssembly.h"
#include "flexbeam/model/detail/ModalReduction.h"
#include "flexbeam/model/detail/RigidAttachment.h"
#include "flexbeam/model/detail/Quadrature.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <cmath>
#include <sstream>
#include <tuple>
#include <stdexcept>

namespace flexbeam {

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

void validateAttachedBody(const AttachedBody& b, int j, double L) {
    const std::string name = "AttachedBody[" + std::to_string(j) + "].";
    if (!std::isfinite(b.station) || b.station < 0 || b.station > L)
        detail::rejectInput(name + "station", b.station, "m",
                            "lie in [0, L] with L = " + std::to_string(L) + " m");
    if (b.massless) {
        if (b.mass != 0 || !b.massCenter.isZero(0) || !b.inertia.isZero(0))
            detail::rejectInput(name + "mass", b.mass, "kg",
                                "be zero, with a zero massCenter and inertia, for a "
                                "massless port");
        return;
    }
    if (!std::isfinite(b.mass) || !(b.mass > 0))
        detail::rejectInput(name + "mass", b.mass, "kg", "be positive and finite");
    if (!b.massCenter.allFinite())
        detail::rejectInput(name + "massCenter (norm)", b.massCenter.norm(), "m",
                            "be finite");
    const Eigen::Matrix3d& I = b.inertia;
    const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
    if (!I.allFinite() || (I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        detail::rejectInput(name + "inertia (max asymmetry)",
                            (I - I.transpose()).cwiseAbs().maxCoeff(), "kg m^2",
                            "be a finite symmetric matrix");
    const double minEig =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues()[0];
    if (minEig < -1e-12 * scale)
        detail::rejectInput(name + "inertia (smallest principal moment)", minEig,
                            "kg m^2", "be positive semi-definite");
}

template <class Ops>
Eigen::Vector3d firstMomentOf(const Ops& ops, const Eigen::VectorXd& x) {
    const Eigen::VectorXd rest = Eigen::VectorXd::Zero(x.size());
    const detail::InertiaAtState s = detail::inertiaAtState(ops.kinetic, x, rest, false);
    return {s.value[detail::kCx], s.value[detail::kCy], s.value[detail::kCz]};
}

// The CCM's foreshortening w_c(x) = -1/2 int_0^x (w2'^2 + w3'^2) (eq. 11) and,
// with rates qd, its rate -int_0^x (w2' w2'_dot + w3' w3'_dot), by one Gauss
// pass over the elements up to x (exact: degree 4 per element).
std::pair<double, double> foreshortening(const BeamMesh& mesh, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd* qd, double x) {
    const std::vector<double>& nodes = mesh.nodes();
    const int eEnd = mesh.elementOf(x);
    double wc = 0, wcDot = 0;
    for (int e = 0; e <= eEnd; ++e) {
        const double a = nodes[e], b = std::min(nodes[e + 1], x);
        if (b <= a)
            break;
        const double h = 0.5 * (b - a);
        for (int g = 0; g < detail::kGauss; ++g) {
            const ElementShape sh = mesh.shapeAt(a + h * (1 + detail::kGaussX[g]));
            const double w = h * detail::kGaussW[g];
            const double s2 = detail::dotRow(sh.idx2, sh.dn2, q),
                         s3 = detail::dotRow(sh.idx3, sh.dn2, q);
            wc -= 0.5 * w * (s2 * s2 + s3 * s3);
            if (qd)
                wcDot -= w * (s2 * detail::dotRow(sh.idx2, sh.dn2, *qd) +
                              s3 * detail::dotRow(sh.idx3, sh.dn2, *qd));
        }
    }
    return {wc, wcDot};
}

template <class Ops>
SectionMotion sectionMotionOf(const Ops& ops, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& xd, int j) {
    const detail::SectionPort p = detail::sectionPort(
        ops.bodies[j], detail::sectionState(ops.bodies[j], x, xd), {});
    SectionMotion m;
    m.position = p.position;
    m.rotation = p.rotation;
    m.velocity = p.velocity;
    m.angularVelocity = p.angularVelocity;
    return m;
}

// K = int EA N1'^T N1' + EI_z N2''^T N2'' + EI_y N3''^T N3'' + GJ N4'^T N4',
// cut at the nodes and the profile's breaks (exact for stiffnesses of degree
// <= 7 between them: the integrands have degree deg(EI) + 2).
BandMatrix assembleStiffness(const BeamMesh& mesh, const SectionProfile& profile) {
    BandMatrix K(mesh.numDofs(), mesh.halfBandwidth());
    const std::vector<double> cuts = detail::integrationCuts(mesh.nodes(), profile.breaks());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i], b = cuts[i + 1], h = 0.5 * (b - a);
        for (int g = 0; g < detail::kGauss; ++g) {
            const double x = a + h * (1 + detail::kGaussX[g]);
            const ElementShape sh = mesh.shapeAt(x);
            const BeamSection section = profile.at(x);
            const double EIy = detail::outOfPlaneStiffnessOf(section);
            const double w = h * detail::kGaussW[g];
            detail::addOuter(K, sh.idx1, sh.dn1, sh.idx1, sh.dn1, w * section.axialStiffness);
            detail::addOuter(K, sh.idx2, sh.ddn2, sh.idx2, sh.ddn2,
                             w * section.bendingStiffness);
            detail::addOuter(K, sh.idx3, sh.ddn2, sh.idx3, sh.ddn2, w * EIy);
            detail::addOuter(K, sh.idx4, sh.dn1, sh.idx4, sh.dn1,
                             w * section.torsionalStiffness);
        }
    }
    return K;
}

// C = sum over DOF families f of b1_f M_f + b2_f K_f (M and K are block
// diagonal by family); empty when there is no damping.
BandMatrix assembleDamping(const BeamMesh& mesh, const BeamOptions& o,
                           const BandMatrix& beamMass, const BandMatrix& K) {
    auto pick = [](double v, double fallback) { return std::isnan(v) ? fallback : v; };
    const double b1[4] = {pick(o.axialDamping.mass, o.rayleighMass), o.rayleighMass,
                          pick(o.outOfPlaneDamping.mass, o.rayleighMass),
                          pick(o.torsionDamping.mass, o.rayleighMass)};
    const double b2[4] = {pick(o.axialDamping.stiffness, o.rayleighStiffness),
                          o.rayleighStiffness,
                          pick(o.outOfPlaneDamping.stiffness, o.rayleighStiffness),
                          pick(o.torsionDamping.stiffness, o.rayleighStiffness)};
    const int n = mesh.numDofs(), kd = mesh.halfBandwidth();
    bool any = false;
    for (int i = 0; i < n; ++i) {
        const int f = mesh.familyOf(i);
        any = any || b1[f] > 0 || b2[f] > 0;
    }
    if (!any)
        return {};
    BandMatrix C(n, kd);
    for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - kd); j <= std::min(n - 1, i + kd); ++j) {
            const int f = mesh.familyOf(i);
            if (mesh.familyOf(j) != f)
                continue;
            const double v = b1[f] * beamMass(i, j) + b2[f] * K(i, j);
            if (v != 0)
                C.add(i, j, v);
        }
    return C;
}

} // namespace

BeamModel::BeamModel(const SectionProfile& section, const BeamOptions& options,
                     std::vector<AttachedBody> bodies, std::vector<AttachedBody> basisBodies)
    : profile_(section), options_(options), bodies_(std::move(bodies)),
      basisBodies_(std::move(basisBodies)) {
    validateBeamInput(section, options);
    if (options.floatingFrames != 1)
        detail::rejectInput("BeamOptions.floatingFrames (k) of a BeamModel",
                            options.floatingFrames, "",
                            "be 1: a BeamModel is one piece; floating frames are a "
                            "flexbeam::Beam option (the Beam builds one BeamModel per piece)");
    for (std::size_t j = 0; j < bodies_.size(); ++j)
        validateAttachedBody(bodies_[j], int(j), options.length);
    for (std::size_t j = 0; j < basisBodies_.size(); ++j)
        validateAttachedBody(basisBodies_[j], int(bodies_.size() + j), options.length);
    mesh_ = BeamMesh(
        BeamMesh::nodesOf(options.length, options.numElements, options.elementLengths),
        DofFamilies{options.axialDofs, options.outOfPlaneBending, options.torsion});
    tipX_ =
        std::isnan(options.tipMassPosition) ? options.length : options.tipMassPosition;
    const int kd = mesh_.halfBandwidth();
    const DeformationModel model = options.model;
    // The line density rho(x) (a constant for a uniform section) and where
    // it may jump.
    const SectionProfile& profile = profile_;
    auto line = [&profile](double x) { return profile.at(x).massPerLength; };
    const std::vector<double>& breaks = profile.breaks();

    // T2 of everything on the beam (SecondOrderInertia.h), part by part.
    std::vector<PointMass> tip;
    if (options.tipMass > 0)
        tip.push_back({options.tipMass, tipX_});
    moments_ = assembleMoments(mesh_, model, line, tip, breaks);
    fe_.kinetic = detail::translationalInertia(moments_);
    detail::SecondOrderInertia<BandMatrix> sections; // the sections' rotation
    detail::addSectionRotaryInertia(sections, mesh_, profile, options.bendingRotaryInertia);
    detail::add(fe_.kinetic, sections);
    const AttachedBody tipJ = tipBody();
    if (tipJ.inertia.cwiseAbs().maxCoeff() > 0)
        detail::foldAttachment(fe_.kinetic, detail::attachmentCoefficients(tipJ),
                               detail::sectionRows(mesh_, tipX_), BandMatrix(), kd);
    totalMass_ = fe_.kinetic.mass;
    for (const AttachedBody& b : bodies_) {
        fe_.bodies.push_back(detail::assembleAttachment(mesh_, model, b));
        const auto& a = fe_.bodies.back();
        detail::foldAttachment(fe_.kinetic, a.k, a.S, a.Ds, kd);
        totalMass_ += b.mass;
    }
    // What a scene does not use is not assembled.
    detail::assembleDragInertia(mesh_, options, kDragStations, 0.0, fe_.unitLine,
                                fe_.dragStations);

    fe_.stiffness = assembleStiffness(mesh_, profile);
    buildSlopeGram();
    // Rayleigh damping multiplies the beam's own mass (centroid and sections).
    BandMatrix beamMass =
        options.tipMass > 0 ? assembleMoments(mesh_, model, line, {}, breaks).mass_qq
                            : moments_.mass_qq;
    detail::accumulate(beamMass, sections.M);
    fe_.damping = assembleDamping(mesh_, options, beamMass, fe_.stiffness);
    fe_.massFactor = BandCholesky(fe_.kinetic.M);
    detail::precomputeSolves(fe_);
    if (options.modal.enabled)
        buildModalBasis();
    exact_ = options.inertia == InertiaModel::ExactField;
    if (exact_)
        field_ = detail::buildExactField(mesh_, profile_, options_, tipX_, tipBody(), bodies_,
                                         basis_);
}

AttachedBody BeamModel::tipBody() const {
    // Massless: the tip mass is a point of the centroid's density.
    const TipInertia& J = options_.tipInertia;
    AttachedBody tip;
    tip.station = tipX_;
    tip.inertia << J.xx, J.xy, J.xz, J.xy, J.yy, J.yz, J.xz, J.yz,
        J.zz + options_.tipRotaryInertia;
    return tip;
}

Eigen::VectorXd BeamModel::toFE(const Eigen::VectorXd& x) const {
    return isReduced() ? Eigen::VectorXd(basis_ * x) : x;
}

Eigen::VectorXd BeamModel::fromFE(const Eigen::VectorXd& q) const {
    return isReduced() ? Eigen::VectorXd(basis_.transpose() * (mass() * q)) : q;
}

BeamDynamics BeamModel::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                 const FrameMotion& V) const {
    return evaluate(x, xd, V, GeneralizedLoad());
}

BeamDynamics BeamModel::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                 const FrameMotion& V, const GeneralizedLoad& applied) const {
    if (applied.onCoordinates.size() != 0 && applied.onCoordinates.size() != numCoordinates())
        throw std::invalid_argument(
            "flexbeam::BeamModel::evaluate: the applied load has " +
            std::to_string(applied.onCoordinates.size()) +
            " generalized forces, the model has " + std::to_string(numCoordinates()) +
            " coordinates");
    const GeneralizedLoad* a = applied.empty() ? nullptr : &applied;
    if (exact_)
        return isReduced()
                   ? detail::evaluateExactEquations(modal_, field_, options_, x, xd, V, a)
                   : detail::evaluateExactEquations(fe_, field_, options_, x, xd, V, a);
    return isReduced() ? detail::evaluateEquations(modal_, options_, x, xd, V, a)
                       : detail::evaluateEquations(fe_, options_, x, xd, V, a);
}

std::pair<Eigen::VectorXd, Vector6d>
BeamModel::generalizedMomentum(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                               const FrameMotion& V) const {
    if (exact_) {
        const detail::ExactInertia ex = detail::exactInertia(field_, options_, x, xd, V);
        return {ex.generalizedMomentum, ex.momentum};
    }
    return isReduced() ? detail::momentumOf(modal_.kinetic, x, xd, V)
                       : detail::momentumOf(fe_.kinetic, x, xd, V);
}

Eigen::VectorXd BeamModel::multiplyByMass(const Eigen::VectorXd& x) const {
    return isReduced() ? detail::mul(modal_.kinetic.M, x) : detail::mul(fe_.kinetic.M, x);
}

Eigen::VectorXd BeamModel::multiplyByStiffness(const Eigen::VectorXd& x) const {
    return isReduced() ? detail::mul(modal_.stiffness, x) : detail::mul(fe_.stiffness, x);
}

Eigen::Matrix<double, Eigen::Dynamic, 6>
BeamModel::couplingColumns(const Eigen::VectorXd& x) const {
    if (exact_)
        return detail::exactInertia(field_, options_, x, Eigen::VectorXd::Zero(x.size()), {})
            .E;
    return isReduced() ? detail::couplingMatrix(modal_, x)
                       : detail::couplingMatrix(fe_, x);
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
    if (exact_)
        return detail::exactInertia(field_, options_, x, Eigen::VectorXd::Zero(x.size()), {})
            .firstMoment;
    return isReduced() ? firstMomentOf(modal_, x) : firstMomentOf(fe_, x);
}

DissipationBreakdown BeamModel::dissipation(const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& xd,
                                            const FrameMotion& V) const {
    if (exact_) {
        const detail::ExactInertia ex = detail::exactInertia(field_, options_, x, xd, V);
        DissipationBreakdown d;
        if (isReduced() ? !detail::isEmpty(modal_.damping) : !detail::isEmpty(fe_.damping))
            d.rayleigh = isReduced() ? detail::bil(modal_.damping, xd, xd)
                                     : detail::bil(fe_.damping, xd, xd);
        d.linearDrag = ex.linearDragPower;
        d.quadraticDrag = ex.quadraticDragPower;
        return d;
    }
    return isReduced() ? detail::dissipation(modal_, options_, x, xd, V)
                       : detail::dissipation(fe_, options_, x, xd, V);
}

SectionMotion BeamModel::sectionMotion(const Eigen::VectorXd& x,
                                       const Eigen::VectorXd& xd, int j) const {
    if (j < 0 || j >= numAttachedBodies())
        throw std::invalid_argument("flexbeam::BeamModel::sectionMotion: attached body " +
                                    std::to_string(j) +
                                    " does not exist (the model has " +
                                    std::to_string(numAttachedBodies()) + ")");
    return isReduced() ? sectionMotionOf(modal_, x, xd, j)
                       : sectionMotionOf(fe_, x, xd, j);
}

double BeamModel::slope(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    return detail::dotRow(sh.idx2, sh.dn2, q);
}

double BeamModel::outOfPlaneSlope(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    return detail::dotRow(sh.idx3, sh.dn2, q);
}

double BeamModel::twist(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    return detail::dotRow(sh.idx4, sh.n1, q);
}

Eigen::Matrix3d BeamModel::sectionRotation(const Eigen::VectorXd& q, double x) const {
    return (Eigen::AngleAxisd(slope(q, x), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(-outOfPlaneSlope(q, x), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(twist(q, x), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

SectionMotion BeamModel::sectionMotionAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         double x) const {
    double wc = 0, wcDot = 0;
    if (options_.model == DeformationModel::CCM)
        std::tie(wc, wcDot) = foreshortening(mesh_, q, &qd, x);
    return motionOf(mesh_.shapeAt(x), x, q, qd, wc, wcDot);
}

double BeamModel::curvature(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    return detail::dotRow(sh.idx2, sh.ddn2, q);
}

double BeamModel::outOfPlaneCurvature(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    return detail::dotRow(sh.idx3, sh.ddn2, q);
}


Eigen::Vector3d BeamModel::displacement(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    double u1 = detail::dotRow(sh.idx1, sh.n1, q);
    if (options_.model == DeformationModel::CCM)
        u1 += foreshortening(mesh_, q, nullptr, x).first;
    return {u1, detail::dotRow(sh.idx2, sh.n2, q), detail::dotRow(sh.idx3, sh.n2, q)};
}

Eigen::Vector2d BeamModel::lateralDisplacement(const Eigen::VectorXd& q, double x) const {
    const ElementShape sh = mesh_.shapeAt(x);
    return {detail::dotRow(sh.idx2, sh.n2, q), detail::dotRow(sh.idx3, sh.n2, q)};
}

double BeamModel::divergenceLimit() const {
    return std::isnan(options_.divergenceLimit) ? options_.length
                                                : options_.divergenceLimit;
}

double BeamModel::divergenceMargin(const Eigen::VectorXd& q) const {
    double maxW = 0;
    for (int node = 1; node <= numElements(); ++node)
        for (Dof d : {Dof::Transverse, Dof::OutOfPlane}) {
            const int i = dofIndex(node, d);
            if (i >= 0)
                maxW = std::max(maxW, std::abs(q[i]));
        }
    return divergenceLimit() - maxW;
}

std::string BeamModel::checkDivergence(const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd, double slack) const {
    if (!q.allFinite() || !qd.allFinite())
        return "the deformation became non-finite (NaN or infinite)";
    const double limit = divergenceLimit();
    for (int node = 1; node <= numElements(); ++node)
        for (Dof d : {Dof::Transverse, Dof::OutOfPlane}) {
        const int i = dofIndex(node, d);
        if (i < 0)
            continue;
        const double w = q[i];
        if (std::abs(w) >= limit * (1 - slack)) {
            std::ostringstream os;
            os << (d == Dof::Transverse ? "the transverse" : "the out-of-plane")
               << " deflection at node " << node
               << " (x = " << nodes()[node] << " m) reached " << w
               << " m, the divergence limit " << limit
               << " m (BeamOptions::divergenceLimit)";
            if (options_.model == DeformationModel::TLM)
                os << "; the traditional linear model softens with spin and diverges "
                      "above its "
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
    const double w1 = profile_.clampedFrequencyEstimate(L);
    // Significance of a unit change of each FE DOF: 1/delta for
    // displacements, L/delta for slopes and the twist.
    Eigen::VectorXd fe(numDofs());
    for (int node = 1; node <= numElements(); ++node)
        for (Dof d : {Dof::Axial, Dof::Transverse, Dof::Slope, Dof::OutOfPlane,
                      Dof::OutOfPlaneSlope, Dof::Twist}) {
            const int i = dofIndex(node, d);
            const bool angle =
                d == Dof::Slope || d == Dof::OutOfPlaneSlope || d == Dof::Twist;
            if (i >= 0)
                fe[i] = angle ? L / delta : 1.0 / delta;
        }
    const int nc = numCoordinates();
    Eigen::VectorXd w(2 * nc);
    for (int i = 0; i < nc; ++i) {
        // A modal coordinate matters as much as the largest FE DOF it moves.
        const double wi =
            isReduced() ? basis_.col(i).cwiseAbs().cwiseProduct(fe).maxCoeff() : fe[i];
        w[i] = wi;
        w[nc + i] = wi / w1;
    }
    return w;
}

// Modal reduction (ModalOptions): the basis of this beam, or of the beam
// loaded by its basis bodies (the structure beyond a piece of a split beam),
// then every operator projected onto it (detail/ModalReduction.h).
void BeamModel::buildModalBasis() {
    std::unique_ptr<BeamModel> loaded;
    if (!basisBodies_.empty()) {
        BeamOptions plain = options_;
        plain.modal = ModalOptions();
        plain.inertia = InertiaModel::SecondOrder; // only its operators are used
        std::vector<AttachedBody> all = bodies_;
        all.insert(all.end(), basisBodies_.begin(), basisBodies_.end());
        loaded = std::make_unique<BeamModel>(profile_, plain, std::move(all));
    }
    detail::ModalBasis b = detail::computeModalBasis(loaded ? loaded->fe_ : fe_, options_.modal);
    basis_ = std::move(b.vectors); // M-orthonormal
    if (loaded) {
        // The same span, M-orthonormal in this model's own mass matrix.
        const Eigen::MatrixXd Mown = mass().toDense();
        const Eigen::MatrixXd G = basis_.transpose() * Mown * basis_;
        const Eigen::LLT<Eigen::MatrixXd> llt(G);
        basis_ = llt.matrixU().solve<Eigen::OnTheRight>(basis_);
    }
    modalFrequencies_ = std::move(b.frequencies);
    modal_ = detail::projectOperators(fe_, basis_, options_.linearDrag > 0);
}

double BeamModel::maxLocalRotation(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    auto fe = [&](int i) {
        return i < 0 ? 0.0 : (isReduced() ? basis_.row(i).dot(x) : x[i]);
    };
    double largest = 0;
    for (int node = 1; node <= numElements(); ++node) {
        const double psi = fe(dofIndex(node, Dof::Slope));
        const double chi = fe(dofIndex(node, Dof::OutOfPlaneSlope));
        largest = std::max(largest, std::sqrt(psi * psi + chi * chi));
    }
    return largest;
}

Eigen::Matrix<double, 2, Eigen::Dynamic> BeamModel::nodalSlopes(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd q = toFE(x);
    Eigen::Matrix<double, 2, Eigen::Dynamic> a =
        Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, numElements() + 1);
    for (int node = 1; node <= numElements(); ++node) {
        const int i = dofIndex(node, Dof::Slope), j = dofIndex(node, Dof::OutOfPlaneSlope);
        a(0, node) = i >= 0 ? q[i] : 0.0;
        a(1, node) = j >= 0 ? q[j] : 0.0;
    }
    return a;
}

} // namespace flexbeam
