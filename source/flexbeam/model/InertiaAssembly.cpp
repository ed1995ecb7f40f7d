#include "flexbeam/model/detail/InertiaAssembly.h"

#include "flexbeam/model/detail/Quadrature.h"
#include "flexbeam/model/detail/RigidAttachment.h"

#include <algorithm>
#include <cmath>

namespace flexbeam::detail {

namespace {

BandMatrix plusTransposed(const BandMatrix& a) {
    if (a.size() == 0)
        return {};
    BandMatrix s = a;
    s += a.transposed();
    return s;
}

BandMatrix minusTransposed(const BandMatrix& a) { // a^T - a
    if (a.size() == 0)
        return {};
    BandMatrix s = a.transposed();
    BandMatrix m = a;
    m *= -1.0;
    s += m;
    return s;
}

} // namespace

SecondOrderInertia<BandMatrix> translationalInertia(const MassMoments& mm) {
    // T2 of int mu |v + omega x p + pd|^2 / 2, p = (x + w1 + w_c, w2, w3):
    // I = int mu (|p|^2 1 - p p^T), c = int mu p and the relative angular
    // momentum int mu p x pd = E_alpha^T qd, each to second order.
    SecondOrderInertia<BandMatrix> t;
    t.mass = mm.mass;
    auto sumOf = [](std::initializer_list<std::pair<const BandMatrix*, double>> terms) {
        BandMatrix r;
        for (const auto& [m, s] : terms)
            accumulate(r, *m, s);
        return pruned(r);
    };
    t.entry[kIxx].c2 = sumOf({{&mm.m22, 2.0}, {&mm.m33, 2.0}});
    t.entry[kIyy].c0 = mm.secondMoment;
    t.entry[kIyy].c1 = pruned(Eigen::VectorXd(2 * mm.u11));
    t.entry[kIyy].c2 = sumOf({{&mm.m11, 2.0}, {&mm.d1, -2.0}, {&mm.m33, 2.0}});
    t.entry[kIzz].c0 = mm.secondMoment;
    t.entry[kIzz].c1 = pruned(Eigen::VectorXd(2 * mm.u11));
    t.entry[kIzz].c2 = sumOf({{&mm.m11, 2.0}, {&mm.d1, -2.0}, {&mm.m22, 2.0}});
    t.entry[kIxy].c1 = pruned(Eigen::VectorXd(-mm.u12));
    t.entry[kIxy].c2 = pruned(plusTransposed(mm.m12));
    if (!isEmpty(t.entry[kIxy].c2))
        t.entry[kIxy].c2 *= -1.0;
    t.entry[kIxz].c1 = pruned(Eigen::VectorXd(-mm.u13));
    t.entry[kIxz].c2 = pruned(plusTransposed(mm.m13));
    if (!isEmpty(t.entry[kIxz].c2))
        t.entry[kIxz].c2 *= -1.0;
    t.entry[kIyz].c2 = pruned(plusTransposed(mm.m23));
    if (!isEmpty(t.entry[kIyz].c2))
        t.entry[kIyz].c2 *= -1.0;
    t.entry[kCx].c0 = mm.firstMoment;
    t.entry[kCx].c1 = pruned(mm.u01);
    t.entry[kCx].c2 = sumOf({{&mm.d0, -1.0}});
    t.entry[kCy].c1 = pruned(mm.u02);
    t.entry[kCz].c1 = pruned(mm.u03);
    // int mu p x pd: x (M23^T - M23) q, y -U13 + (M13 - M13^T) q,
    // z U12 + (M12^T - M12) q (the paper's G q, eq. 23, with the sign of (26)
    // corrected).
    t.Ga[0] = pruned(minusTransposed(mm.m23));
    t.e0[1] = pruned(Eigen::VectorXd(-mm.u13));
    t.Ga[1] = pruned(minusTransposed(mm.m13));
    if (!isEmpty(t.Ga[1]))
        t.Ga[1] *= -1.0;
    t.e0[2] = pruned(mm.u12);
    t.Ga[2] = pruned(minusTransposed(mm.m12));
    t.M = mm.mass_qq;
    return t;
}

void addSectionRotaryInertia(SecondOrderInertia<BandMatrix>& t, const BeamMesh& mesh,
                             const SectionProfile& profile, bool withSlopes, double from) {
    // A massless rigid lamina of inertia diag(j(x)) dx at every point: its
    // coefficients depend on the station only through j (no mass, no shift).
    const std::vector<double> cuts = integrationCuts(mesh.nodes(), profile.breaks(), from);
    const BandMatrix none;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i], h = 0.5 * (cuts[i + 1] - a);
        for (int g = 0; g < kGauss; ++g) {
            const double x = a + h * (1 + kGaussX[g]);
            const BeamSection s = profile.at(x);
            const Eigen::Vector3d j(s.polarInertiaPerLength, s.rotaryInertiaY,
                                    s.rotaryInertiaZ);
            if (j.cwiseAbs().maxCoeff() == 0)
                continue;
            AttachedBody lamina;
            lamina.inertia = j.asDiagonal();
            Eigen::Matrix<double, 6, Eigen::Dynamic> S = sectionRows(mesh, x);
            if (!withSlopes) // the section's rotation is Rx(phi) alone
                S.bottomRows<2>().setZero();
            foldAttachment(t, attachmentCoefficients(lamina), S, none, mesh.halfBandwidth(),
                           h * kGaussW[g]);
        }
    }
}

void assembleDragInertia(const BeamMesh& mesh, const BeamOptions& o, int numStations,
                         double from, SecondOrderInertia<BandMatrix>& unitLine,
                         std::vector<SecondOrderInertia<BandMatrix>>& hats) {
    unitLine = {};
    hats.clear();
    const double L = o.length;
    if (o.linearDrag > 0)
        unitLine = translationalInertia(assembleMoments(
            mesh, o.model, [from](double x) { return x >= from ? 1.0 : 0.0; }, {}, {from}));
    if (o.quadraticDrag > 0) {
        std::vector<double> breaks{from};
        for (int j = 0; j < numStations; ++j)
            breaks.push_back(L * j / (numStations - 1));
        const double h = L / (numStations - 1);
        for (int j = 0; j < numStations; ++j) {
            const double xj = breaks[j + 1];
            hats.push_back(translationalInertia(assembleMoments(
                mesh, o.model,
                [xj, h, from](double x) {
                    return x >= from ? std::max(0.0, 1.0 - std::abs(x - xj) / h) : 0.0;
                },
                {}, breaks)));
        }
    }
}

} // namespace flexbeam::detail
