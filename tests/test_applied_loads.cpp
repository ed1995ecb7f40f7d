// The physics core's loads along the beam (AppliedLoads.h): their
// generalized forces are the virtual work through the beam's field. Checked
// against two independent paths: the power of the loads computed from the
// sections' own velocities (BeamModel::sectionMotionAt(), which integrates
// the foreshortening rate by itself), and the gradient of the dead loads'
// potential by central differences of the displacement field.

#include "ModelSupport.h"

#include "flexbeam/model/BeamModel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace flexbeam {
namespace {

struct Case {
    const char* name;
    DeformationModel model;
    bool threeD;
    bool modal;
};

BeamModel makeModel(const Case& c) {
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 5;
    o.model = c.model;
    o.axialDofs = true;
    o.outOfPlaneBending = c.threeD;
    o.torsion = c.threeD;
    if (c.modal) {
        o.modal.enabled = true;
        o.modal.numModes = 6;
    }
    return BeamModel(c.threeD ? test::bladeSection() : test::example1Section(), o);
}

// Random loads at ascending stations, one on a node and one at the tip.
std::vector<StationLoad> randomLoads(std::mt19937& rng, double L, bool threeD) {
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> stations = {0.0, 0.2 * L, 0.37 * L, 0.37 * L, 0.81 * L, L};
    std::vector<StationLoad> loads;
    for (double s : stations) {
        StationLoad l;
        l.station = s;
        l.force = Eigen::Vector3d(u(rng), u(rng), threeD ? u(rng) : 0.3);
        l.moment = Eigen::Vector3d(threeD ? u(rng) : 0.2, threeD ? u(rng) : -0.1, u(rng));
        loads.push_back(l);
    }
    return loads;
}

class AppliedLoads : public ::testing::TestWithParam<Case> {};

// Q . xd + W_root . V equals the loads' power sum f . v + m . omega with
// the sections' absolute velocities, at a random large deformation: every
// term of the Jacobian, the foreshortening's suffix sums included.
TEST_P(AppliedLoads, GeneralizedForcesDeliverTheLoadsPower) {
    const Case c = GetParam();
    const BeamModel m = makeModel(c);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const int nc = m.numCoordinates();
    Eigen::VectorXd x(nc), xd(nc);
    for (int i = 0; i < nc; ++i) {
        x[i] = (c.modal ? 0.02 : 0.05) * u(rng);
        xd[i] = u(rng);
    }
    FrameMotion V;
    V.omega = Eigen::Vector3d(0.3, -0.7, 1.1);
    V.velocity = Eigen::Vector3d(0.4, 0.2, -0.5);
    const std::vector<StationLoad> loads = randomLoads(rng, m.length(), c.threeD);
    std::vector<double> stations;
    for (const StationLoad& l : loads)
        stations.push_back(l.station);
    std::vector<SectionMotion> motions;
    m.sectionMotions(x, xd, stations, motions);
    GeneralizedLoad g;
    m.generalizedLoad(x, loads, motions, g);
    ASSERT_EQ(g.onCoordinates.size(), nc);

    const Eigen::VectorXd q = m.toFE(x), qd = m.toFE(xd);
    double power = 0, scale = 0;
    for (std::size_t i = 0; i < loads.size(); ++i) {
        // The independent path: one section at a time.
        const SectionMotion s = m.sectionMotionAt(q, qd, loads[i].station);
        EXPECT_LT((s.position - motions[i].position).norm(), 1e-14) << c.name << " " << i;
        EXPECT_LT((s.velocity - motions[i].velocity).norm(), 1e-13) << c.name << " " << i;
        EXPECT_LT((s.rotation - motions[i].rotation).norm(), 1e-14) << c.name << " " << i;
        const Eigen::Vector3d v = V.velocity + V.omega.cross(s.position) + s.velocity;
        const Eigen::Vector3d w = V.omega + s.angularVelocity;
        const Eigen::Vector3d& f = loads[i].force;
        const Eigen::Vector3d& mo = loads[i].moment;
        // A planar beam is rigid out of its plane: the section turns about
        // z_F only, so only m_z works on the deformation.
        power += f.dot(v) + mo.dot(w);
        scale += f.norm() * v.norm() + mo.norm() * w.norm();
    }
    const double generalized = g.onCoordinates.dot(xd) + g.onRoot.dot(V.spatial());
    EXPECT_NEAR(generalized, power, 1e-13 * scale) << c.name;
    // The root wrench is the loads' resultant about F's origin.
    EXPECT_LT((g.onRoot - BeamModel::loadResultant(loads, motions)).norm(), 1e-15 * scale);
}

// For dead forces (no moments) Q is the gradient of f . p(q): central
// differences of the displacement field (BeamModel::displacement()).
TEST_P(AppliedLoads, DeadForcesAreTheGradientOfTheirPotential) {
    const Case c = GetParam();
    if (c.modal)
        GTEST_SKIP() << "the FE field is differenced; the modal map is covered above";
    const BeamModel m = makeModel(c);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const int n = m.numDofs();
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i)
        q[i] = 0.05 * u(rng);
    std::vector<StationLoad> loads = randomLoads(rng, m.length(), c.threeD);
    for (StationLoad& l : loads)
        l.moment.setZero();
    std::vector<double> stations;
    for (const StationLoad& l : loads)
        stations.push_back(l.station);
    std::vector<SectionMotion> motions;
    m.sectionMotions(q, Eigen::VectorXd::Zero(n), stations, motions);
    GeneralizedLoad g;
    m.generalizedLoad(q, loads, motions, g);
    auto work = [&](const Eigen::VectorXd& qq) {
        double w = 0;
        for (const StationLoad& l : loads)
            w += l.force.dot(m.displacement(qq, l.station));
        return w;
    };
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
        Eigen::VectorXd a = q, b = q;
        a[i] += h;
        b[i] -= h;
        EXPECT_NEAR(g.onCoordinates[i], (work(a) - work(b)) / (2 * h), 1e-8)
            << c.name << " DOF " << i;
    }
}

// A constant distributed load by its exact operators (UniformLoadOperators,
// O(n), no stations) equals the same load at 5 Gauss points per interval
// between the nodes and the span's ends (exact for these polynomials), on
// the coordinates and on the root, at a large random deformation.
TEST_P(AppliedLoads, UniformOperatorsEqualTheLoadAtGaussPoints) {
    const Case c = GetParam();
    const BeamModel m = makeModel(c);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    const int nc = m.numCoordinates();
    Eigen::VectorXd x(nc);
    for (int i = 0; i < nc; ++i)
        x[i] = (c.modal ? 0.02 : 0.05) * u(rng);
    const double L = m.length(), from = 0.13 * L, to = 0.91 * L;
    const Eigen::Vector3d f(0.7, -1.3, c.threeD ? 0.4 : 0.9);
    // A planar beam takes moments about any axis (its root gets m_x, m_y);
    // a 3-D beam's operators take none (m_z works on the twist through the
    // out-of-plane slope: not linear in q).
    const Eigen::Vector3d mo = c.threeD ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.3, -0.2, 0.25);
    const UniformLoadOperators ops = m.uniformLoadOperators(from, to);
    GeneralizedLoad fast;
    m.addUniformLoad(ops, x, f, mo, fast);

    std::vector<double> cuts = {from, to};
    for (double node : m.nodes())
        if (node > from && node < to)
            cuts.push_back(node);
    std::sort(cuts.begin(), cuts.end());
    const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                          0.9061798459386640};
    const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                          0.4786286704993665, 0.2369268850561891};
    std::vector<StationLoad> loads;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double a = cuts[k], h = 0.5 * (cuts[k + 1] - a);
        for (int g = 0; g < 5; ++g)
            loads.push_back({a + h * (1 + gx[g]), h * gw[g] * f, h * gw[g] * mo});
    }
    std::vector<double> stations;
    for (const StationLoad& l : loads)
        stations.push_back(l.station);
    std::vector<SectionMotion> motions;
    m.sectionMotions(x, Eigen::VectorXd::Zero(nc), stations, motions);
    GeneralizedLoad sampled;
    m.generalizedLoad(x, loads, motions, sampled);
    const double scale = f.norm() * L + mo.norm();
    EXPECT_LT((fast.onCoordinates - sampled.onCoordinates).cwiseAbs().maxCoeff(), 1e-13 * scale)
        << c.name;
    EXPECT_LT((fast.onRoot - sampled.onRoot).cwiseAbs().maxCoeff(), 1e-13 * scale * L) << c.name;
    if (c.threeD) {
        EXPECT_THROW(m.addUniformLoad(ops, x, f, Eigen::Vector3d(0, 0, 0.1), fast),
                     std::invalid_argument);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Fields, AppliedLoads,
    ::testing::Values(Case{"planar CCM", DeformationModel::CCM, false, false},
                      Case{"planar TLM", DeformationModel::TLM, false, false},
                      Case{"3-D CCM", DeformationModel::CCM, true, false},
                      Case{"3-D TLM", DeformationModel::TLM, true, false},
                      Case{"3-D CCM modal", DeformationModel::CCM, true, true}),
    [](const ::testing::TestParamInfo<Case>& i) {
        std::string s = i.param.name;
        for (char& ch : s)
            if (!std::isalnum(static_cast<unsigned char>(ch)))
                ch = '_';
        return s;
    });

// The consistent load of a uniform transverse load w on a cantilever
// (Gauss points of each element, as BeamLoad's quadrature lays them out)
// in K q = Q: w L^4 / 8 EI at the tip, the Hermite cubics' nodal values
// exact; and a tip force P L^3 / 3 EI, a tip moment M L^2 / 2 EI.
TEST(AppliedLoadsStatics, CantileverClosedForms) {
    BeamOptions o;
    o.length = 2.0;
    o.numElements = 4;
    o.model = DeformationModel::TLM;
    BeamSection s = test::example2Section();
    const BeamModel m(s, o);
    const double L = o.length, EI = s.bendingStiffness;
    const BandCholesky K(m.stiffness());
    auto solve = [&](const std::vector<StationLoad>& loads) {
        std::vector<double> stations;
        for (const StationLoad& l : loads)
            stations.push_back(l.station);
        std::vector<SectionMotion> motions;
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.numDofs());
        m.sectionMotions(zero, zero, stations, motions);
        GeneralizedLoad g;
        m.generalizedLoad(zero, loads, motions, g);
        return Eigen::VectorXd(K.solve(g.onCoordinates));
    };
    const int tip = m.dofIndex(o.numElements, BeamMesh::Dof::Transverse);
    const int slope = m.dofIndex(o.numElements, BeamMesh::Dof::Slope);
    const double P = 3.0, M = 2.0, w = 5.0;
    const Eigen::VectorXd qP = solve({{L, Eigen::Vector3d(0, P, 0), Eigen::Vector3d::Zero()}});
    EXPECT_NEAR(qP[tip], P * L * L * L / (3 * EI), 1e-12 * P * L * L * L / EI);
    EXPECT_NEAR(qP[slope], P * L * L / (2 * EI), 1e-12 * P * L * L / EI);
    const Eigen::VectorXd qM = solve({{L, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, M)}});
    EXPECT_NEAR(qM[tip], M * L * L / (2 * EI), 1e-12 * M * L * L / EI);
    EXPECT_NEAR(qM[slope], M * L / EI, 1e-12 * M * L / EI);
    // Three Gauss points per element.
    const double g3[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    const double w3[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    std::vector<StationLoad> uniform;
    for (int e = 0; e < o.numElements; ++e) {
        const double a = m.nodes()[e], b = m.nodes()[e + 1], h = 0.5 * (b - a);
        for (int k = 0; k < 3; ++k)
            uniform.push_back(
                {a + h * (1 + g3[k]), Eigen::Vector3d(0, w * h * w3[k], 0), Eigen::Vector3d::Zero()});
    }
    const Eigen::VectorXd qw = solve(uniform);
    const double L4 = L * L * L * L;
    EXPECT_NEAR(qw[tip], w * L4 / (8 * EI), 1e-12 * w * L4 / EI);
    EXPECT_NEAR(qw[slope], w * L * L * L / (6 * EI), 1e-12 * w * L * L * L / EI);
    // Mid-span nodes: the exact deflection w x^2 (6 L^2 - 4 L x + x^2) / 24 EI.
    for (int node = 1; node < o.numElements; ++node) {
        const double x = m.nodes()[node];
        const double exact = w * x * x * (6 * L * L - 4 * L * x + x * x) / (24 * EI);
        EXPECT_NEAR(qw[m.dofIndex(node, BeamMesh::Dof::Transverse)], exact, 1e-12 * w * L4 / EI);
    }
}

TEST(AppliedLoadsInput, StationsOutOfOrderOrOutsideTheBeamAreRejected) {
    BeamOptions o;
    o.length = 1.0;
    o.numElements = 2;
    const BeamModel m(test::example1Section(), o);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.numDofs());
    std::vector<SectionMotion> motions;
    EXPECT_THROW(m.sectionMotions(zero, zero, {0.5, 0.2}, motions), std::invalid_argument);
    EXPECT_THROW(m.sectionMotions(zero, zero, {1.5}, motions), std::invalid_argument);
    GeneralizedLoad g;
    EXPECT_THROW(m.generalizedLoad(zero, {StationLoad{0.5, {}, {}}}, {}, g),
                 std::invalid_argument);
    GeneralizedLoad wrong;
    wrong.onCoordinates = Eigen::VectorXd::Zero(3);
    EXPECT_THROW(m.evaluate(zero, zero, FrameMotion(), wrong), std::invalid_argument);
}

} // namespace
} // namespace flexbeam
