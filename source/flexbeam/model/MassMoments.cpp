#include "flexbeam/model/MassMoments.h"

#include "flexbeam/model/detail/Quadrature.h"

#include <algorithm>

namespace flexbeam {

using detail::addOuter;
using detail::addRow;
using detail::gaussIntegral;
using detail::kGauss;
using detail::kGaussW;
using detail::kGaussX;

namespace {

// The translational moments of a mass w at x (shape functions sh).
void addMass(MassMoments& mm, const ElementShape& sh, double x, double w, bool outOfPlane) {
    mm.mass += w;
    mm.firstMoment += w * x;
    mm.secondMoment += w * x * x;
    addRow(mm.u01, sh.idx1, sh.n1, w);
    addRow(mm.u11, sh.idx1, sh.n1, w * x);
    addRow(mm.u02, sh.idx2, sh.n2, w);
    addRow(mm.u12, sh.idx2, sh.n2, w * x);
    addOuter(mm.m11, sh.idx1, sh.n1, sh.idx1, sh.n1, w);
    addOuter(mm.m22, sh.idx2, sh.n2, sh.idx2, sh.n2, w);
    addOuter(mm.m12, sh.idx1, sh.n1, sh.idx2, sh.n2, w);
    if (outOfPlane) {
        addRow(mm.u03, sh.idx3, sh.n2, w);
        addRow(mm.u13, sh.idx3, sh.n2, w * x);
        addOuter(mm.m33, sh.idx3, sh.n2, sh.idx3, sh.n2, w);
        addOuter(mm.m13, sh.idx1, sh.n1, sh.idx3, sh.n2, w);
        addOuter(mm.m23, sh.idx2, sh.n2, sh.idx3, sh.n2, w);
    }
}

} // namespace

MassMoments assembleMoments(const BeamMesh& mesh, DeformationModel model,
                            const std::function<double(double)>& mu,
                            const std::vector<PointMass>& points,
                            const std::vector<double>& densityBreaks) {
    const int n = mesh.numDofs(), kd = mesh.halfBandwidth();
    const bool geometric = model == DeformationModel::CCM;
    const bool outOfPlane = mesh.families().outOfPlane;
    MassMoments mm;
    mm.u01 = mm.u02 = mm.u03 = mm.u11 = mm.u12 = mm.u13 = Eigen::VectorXd::Zero(n);
    mm.m11 = mm.m22 = mm.m12 = BandMatrix(n, kd);
    if (outOfPlane)
        mm.m33 = mm.m13 = mm.m23 = BandMatrix(n, kd);
    mm.d0 = mm.d1 = BandMatrix(geometric ? n : 0, geometric ? kd : 0);

    // Integration intervals: between element nodes, point masses (where the
    // tension C(s) jumps) and the breaks of the density.
    std::vector<double> extra = densityBreaks;
    for (const PointMass& p : points)
        extra.push_back(p.x);
    const std::vector<double> br = detail::integrationCuts(mesh.nodes(), extra);
    const int ni = int(br.size()) - 1;

    // Downstream integrals of the line density beyond interval i:
    // tail0[i] = int_{br[i+1]}^L mu, tail1[i] = int_{br[i+1]}^L mu x.
    std::vector<double> tail0(ni, 0.0), tail1(ni, 0.0);
    if (geometric && mu)
        for (int i = ni - 2; i >= 0; --i) {
            tail0[i] = tail0[i + 1] + gaussIntegral(br[i + 1], br[i + 2], mu);
            tail1[i] = tail1[i + 1] + gaussIntegral(br[i + 1], br[i + 2],
                                                    [&](double x) { return mu(x) * x; });
        }
    for (int i = 0; i < ni; ++i) {
        const double a = br[i], b = br[i + 1], h = 0.5 * (b - a);
        for (int g = 0; g < kGauss; ++g) {
            const double s = a + h * (1 + kGaussX[g]), w = h * kGaussW[g];
            const ElementShape sh = mesh.shapeAt(s);
            const double m = mu ? mu(s) : 0.0;
            if (m != 0.0)
                addMass(mm, sh, s, w * m, outOfPlane);
            if (!geometric)
                continue;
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
            if (outOfPlane) {
                addOuter(mm.d0, sh.idx3, sh.dn2, sh.idx3, sh.dn2, w * c0);
                addOuter(mm.d1, sh.idx3, sh.dn2, sh.idx3, sh.dn2, w * c1);
            }
        }
    }
    for (const PointMass& p : points)
        addMass(mm, mesh.shapeAt(p.x), p.x, p.mass, outOfPlane);
    mm.mass_qq = mm.m11;
    mm.mass_qq += mm.m22;
    if (outOfPlane)
        mm.mass_qq += mm.m33;
    return mm;
}

} // namespace flexbeam
