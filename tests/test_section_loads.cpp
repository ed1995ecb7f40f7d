// Section loads of the physics core (SectionLoads.h): statics against beam
// theory, the spinning beam's axial force in closed form, the force
// summation at the root against the hub reaction of the equations of
// motion, the displacement method's convergence, modal beams and bad input.

#include "NonUniformCases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace flexbeam;

namespace {

const Eigen::VectorXd zeros(int n) { return Eigen::VectorXd::Zero(n); }

BeamOptions planar(int n, DeformationModel model = DeformationModel::CCM) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = n;
    o.model = model;
    return o;
}

BeamOptions full3d(int n, DeformationModel model = DeformationModel::CCM) {
    BeamOptions o = planar(n, model);
    o.outOfPlaneBending = true;
    o.torsion = true;
    o.axialDofs = true;
    return o;
}

BeamSection section3d() {
    BeamSection s = test::example2Section();
    s.outOfPlaneBendingStiffness = 3.0 * s.bendingStiffness;
    s.torsionalStiffness = 2.0;
    s.polarInertiaPerLength = 1e-4;
    s.rotaryInertiaY = 4e-5;
    s.rotaryInertiaZ = 6e-5;
    return s;
}

// A light body at the tip: a port through which a static tip load enters.
AttachedBody tipPort(double L) {
    AttachedBody b;
    b.station = L;
    b.mass = 1e-6;
    return b;
}

// J^T W: the generalized force of a wrench W at port 0, from the model's
// own port response (M qdd = J^T W at rest).
Eigen::VectorXd portForce(const BeamModel& m, const Vector6d& W) {
    const BeamDynamics d = m.evaluate(zeros(m.numCoordinates()), zeros(m.numCoordinates()), {});
    return m.multiplyByMass(Eigen::VectorXd(d.ports[0].Z * W));
}

std::vector<double> stations(double L) {
    return {0.0, 0.13 * L, 0.25 * L, 0.5 * L, 0.61 * L, 0.9 * L, L};
}

} // namespace

TEST(SectionLoads, TipLoadGivesLinearMomentAndConstantShearBothMethods) {
    const double L = 1.8, P = 0.7;
    const BeamModel m(test::example2Section(), planar(6), {tipPort(L)});
    Vector6d W = Vector6d::Zero();
    W[4] = P; // force along +y_F at the tip section
    const std::vector<Vector6d> ports{W};
    const int n = m.numCoordinates();
    // Force summation at rest: M_z = P (L - x), V_y = P exactly.
    for (double x : stations(L)) {
        const SectionLoads l =
            m.sectionLoads(x, zeros(n), zeros(n), zeros(n), {}, Vector6d::Zero(), ports);
        EXPECT_NEAR(l.Mz, P * (L - x), 1e-13) << x;
        EXPECT_NEAR(l.Vy, P, 1e-13) << x;
        EXPECT_NEAR(l.N, 0, 1e-13);
        EXPECT_NEAR(l.My, 0, 1e-13);
        EXPECT_NEAR(l.Vz, 0, 1e-13);
        EXPECT_NEAR(l.T, 0, 1e-13);
    }
    // Displacement method at the static solution: Hermite elements are exact
    // for a tip load (the exact deflection is cubic).
    const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(portForce(m, W));
    for (double x : stations(L)) {
        const SectionLoads l = m.elasticSectionLoads(q, x);
        EXPECT_NEAR(l.Mz, P * (L - x), 1e-10 * P * L) << x;
        EXPECT_NEAR(l.Vy, P, 1e-10 * P) << x;
    }
    // Force summation at the deformed static state: the moment of the tip
    // force about the deformed centroid, in the turned section frame.
    const Eigen::Vector3d pTip(L + m.displacement(q, L)[0], m.displacement(q, L)[1], 0);
    for (double x : stations(L)) {
        const SectionLoads l =
            m.sectionLoads(x, q, zeros(n), zeros(n), {}, Vector6d::Zero(), ports);
        const Eigen::Vector3d u = m.displacement(q, x);
        const double psi = m.slope(q, x);
        EXPECT_NEAR(l.Mz, P * (pTip.x() - x - u[0]), 1e-14) << x;
        EXPECT_NEAR(l.Vy, P * std::cos(psi), 1e-14) << x;
        EXPECT_NEAR(l.N, P * std::sin(psi), 1e-14) << x;
        if (x > 0)
            EXPECT_GT(std::abs(l.N), 1e-6 * P); // the geometry is really deformed
    }
}

TEST(SectionLoads, AxialTipLoadAndTipTorqueInThreeD) {
    const double L = 1.8, P = 3.0, Tq = 0.2, Q = 0.4;
    const BeamModel m(section3d(), full3d(5), {tipPort(L)});
    Vector6d W;
    W << Tq, 0, 0, P, 0, Q; // torque about x, axial pull, out-of-plane force
    const std::vector<Vector6d> ports{W};
    const int n = m.numCoordinates();
    const Eigen::VectorXd q = BandCholesky(m.stiffness()).solve(portForce(m, W));
    for (double x : stations(L)) {
        const SectionLoads f =
            m.sectionLoads(x, zeros(n), zeros(n), zeros(n), {}, Vector6d::Zero(), ports);
        EXPECT_NEAR(f.N, P, 1e-13);
        EXPECT_NEAR(f.T, Tq, 1e-13);
        EXPECT_NEAR(f.Vz, Q, 1e-13);
        // A force along +z_F at the tip bends about -y: M_y = -Q (L - x).
        EXPECT_NEAR(f.My, -Q * (L - x), 1e-13) << x;
        const SectionLoads d = m.elasticSectionLoads(q, x);
        EXPECT_NEAR(d.N, P, 1e-10 * P) << x;
        EXPECT_NEAR(d.T, Tq, 1e-10 * Tq) << x;
        EXPECT_NEAR(d.Vz, Q, 1e-10 * Q) << x;
        EXPECT_NEAR(d.My, -Q * (L - x), 1e-10 * Q * L) << x;
    }
}

TEST(SectionLoads, UniformLoadMomentIsQuadraticAndTheDisplacementMethodConvergesAtSecondOrder) {
    const double L = 1.8, g = 9.81;
    const BeamSection s = test::example2Section();
    const double q0 = s.massPerLength * g, mt = 0.3;
    Vector6d A = Vector6d::Zero();
    A[4] = g; // a - g with gravity -g along y_F: a distributed load -rho g
    std::vector<double> rootError;
    for (int n : {2, 4, 8, 16, 32}) {
        BeamOptions o = planar(n);
        o.tipMass = mt;
        const BeamModel m(s, o);
        const int nc = m.numCoordinates();
        for (double x : stations(L)) {
            const SectionLoads l = m.sectionLoads(x, zeros(nc), zeros(nc), zeros(nc), {}, A);
            const double exact = -q0 * (L - x) * (L - x) / 2 - mt * g * (L - x);
            EXPECT_NEAR(l.Mz, exact, 1e-12 * q0 * L * L) << n << " " << x;
            EXPECT_NEAR(l.Vy, -q0 * (L - x) - mt * g, 1e-12 * q0 * L) << n << " " << x;
        }
        // Static deflection K q = -E A; the displacement method's root moment.
        const Eigen::VectorXd q = BandCholesky(m.stiffness())
                                      .solve(Eigen::VectorXd(-m.couplingColumns(zeros(nc)) * A));
        const double exactRoot = -q0 * L * L / 2 - mt * g * L;
        rootError.push_back(std::abs(m.elasticSectionLoads(q, 0.0).Mz - exactRoot));
    }
    for (std::size_t i = 1; i < rootError.size(); ++i) {
        const double order = std::log2(rootError[i - 1] / rootError[i]);
        EXPECT_NEAR(order, 2.0, 0.1) << "refinement " << i;
    }
}

TEST(SectionLoads, SpinningBeamAxialForceIsTheCentrifugalLoadForBothModels) {
    const double r = 0.3, Omega = 4.0, mt = 0.25;
    const BeamSection s3 = section3d();
    for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM})
        for (bool threeD : {false, true}) {
            BeamOptions o = threeD ? full3d(7, model) : planar(7, model);
            o.tipMass = mt;
            const BeamModel m(threeD ? s3 : test::example2Section(), o);
            const double L = o.length, rho = m.section().massPerLength;
            FrameMotion V; // F at radius r on a hub spinning about z
            V.omega = Eigen::Vector3d(0, 0, Omega);
            V.velocity = Eigen::Vector3d(0, Omega * r, 0);
            Vector6d A = Vector6d::Zero();
            A[3] = -Omega * Omega * r; // centripetal acceleration of F's origin
            const int nc = m.numCoordinates();
            for (double x : stations(L)) {
                const SectionLoads l =
                    m.sectionLoads(x, zeros(nc), zeros(nc), zeros(nc), V, A);
                const double exact = rho * Omega * Omega * (r * (L - x) + (L * L - x * x) / 2) +
                                     mt * Omega * Omega * (r + L);
                EXPECT_NEAR(l.N, exact, 1e-12 * exact) << x;
                EXPECT_NEAR(l.Vy, 0, 1e-12 * exact);
                EXPECT_NEAR(l.Mz, 0, 1e-12 * exact);
                EXPECT_NEAR(l.Vz, 0, 1e-12 * exact);
                EXPECT_NEAR(l.My, 0, 1e-12 * exact);
            }
        }
}

// The force summation at x = 0 is an independent path to the hub reaction
// W = W0 + Lambda A + sum R_j W_j of the equations of motion: every part of
// the beam (line density, tip mass and inertia, sections, carried bodies,
// drag), in 3-D, for FE and modal beams, with the second-order and the
// exact-field inertia.
TEST(SectionLoads, ForceSummationAtTheRootIsTheHubReaction) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    // A varying section too: every property linear between stations inside
    // elements, with a step.
    const BeamSection s = section3d();
    auto part = [&s](double f) { return test::scaledSection(s, f, f); };
    const SectionProfile varying =
        SectionProfile::table({0.0, 0.5, 1.1, 1.1, 1.8},
                              {part(1.5), part(1.2), part(0.9), part(0.5), part(0.3)});
    for (bool modal : {false, true})
        for (bool vary : {false, true})
        for (DeformationModel model : {DeformationModel::CCM, DeformationModel::TLM})
        for (InertiaModel inertia : {InertiaModel::SecondOrder, InertiaModel::ExactField}) {
            BeamOptions o = full3d(5, model);
            o.inertia = inertia;
            o.tipMass = 0.3;
            o.tipInertia.xx = 2e-3;
            o.tipInertia.yy = 1e-3;
            o.tipInertia.zz = 1.5e-3;
            o.bendingRotaryInertia = true;
            o.linearDrag = 0.05;
            o.quadraticDrag = 0.02;
            o.rayleighMass = 0.1;
            o.modal.enabled = modal;
            o.modal.numModes = 9;
            AttachedBody b;
            b.station = 0.7;
            b.mass = 0.8;
            b.massCenter = Eigen::Vector3d(0.05, -0.02, 0.03);
            b.inertia = Eigen::Vector3d(0.01, 0.02, 0.015).asDiagonal();
            const BeamModel m(vary ? varying : SectionProfile(s), o, {b, tipPort(o.length)});
            const int nc = m.numCoordinates();
            Eigen::VectorXd x(nc), xd(nc);
            for (int i = 0; i < nc; ++i) {
                x[i] = 0.02 * u(rng);
                xd[i] = 0.3 * u(rng);
            }
            FrameMotion V;
            V.omega = Eigen::Vector3d(u(rng), u(rng), 2 * u(rng));
            V.velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
            Vector6d A, W0, W1;
            for (int i = 0; i < 6; ++i) {
                A[i] = 3 * u(rng);
                W0[i] = u(rng);
                W1[i] = u(rng);
            }
            const std::vector<Vector6d> ports{W0, W1};
            const BeamDynamics d = m.evaluate(x, xd, V);
            const Eigen::VectorXd xdd = d.accelerations(A, ports);
            const Vector6d hub = d.W0 + d.Lambda * A + d.ports[0].R * W0 + d.ports[1].R * W1;
            const Vector6d sum = m.outboardLoad(0.0, x, xd, xdd, V, A, ports);
            EXPECT_LT((sum - hub).norm(), 1e-12 * hub.norm())
                << "modal " << modal << " varying " << vary << " model " << int(model)
                << " inertia " << int(inertia) << "\n"
                << sum.transpose() << "\n"
                << hub.transpose();
            // The same through sectionLoads (F = S at the root).
            const SectionLoads l = m.sectionLoads(0.0, x, xd, xdd, V, A, ports);
            EXPECT_NEAR(l.Mz, hub[2], 1e-12 * hub.norm());
            EXPECT_NEAR(l.My, hub[1], 1e-12 * hub.norm());
            EXPECT_NEAR(l.T, hub[0], 1e-12 * hub.norm());
            EXPECT_NEAR(l.N, hub[3], 1e-12 * hub.norm());
            EXPECT_NEAR(l.Vy, hub[4], 1e-12 * hub.norm());
            EXPECT_NEAR(l.Vz, hub[5], 1e-12 * hub.norm());
            // Past the tip only what sits at the tip is left: the tip body
            // and mass and the port load there.
            const Vector6d tip = m.outboardLoad(o.length, x, xd, xdd, V, A, {Vector6d::Zero(),
                                                                             Vector6d::Zero()});
            EXPECT_GT(tip.norm(), 0.0);
        }
}

// Modal beams use the FE operators for their loads: with every mode kept
// they give the FE beam's loads at the same FE state.
TEST(SectionLoads, ModalBeamWithAllModesGivesTheFEBeamsLoads) {
    BeamOptions o = planar(6);
    o.tipMass = 0.2;
    const BeamModel fe(test::example2Section(), o);
    o.modal.enabled = true;
    o.modal.numModes = fe.numDofs();
    const BeamModel modal(test::example2Section(), o);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd q(fe.numDofs()), qd(fe.numDofs());
    for (int i = 0; i < q.size(); ++i) {
        q[i] = 0.01 * u(rng);
        qd[i] = 0.2 * u(rng);
    }
    FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, 1.5);
    Vector6d A = Vector6d::Zero();
    A[2] = 0.7;
    A[4] = 9.81;
    const Eigen::VectorXd qdd = fe.evaluate(q, qd, V).accelerations(A);
    const Eigen::VectorXd eta = modal.fromFE(q), etad = modal.fromFE(qd);
    const Eigen::VectorXd etadd = modal.evaluate(eta, etad, V).accelerations(A);
    EXPECT_LT((modal.toFE(etadd) - qdd).norm(), 1e-9 * qdd.norm());
    for (double x : stations(o.length))
        for (SectionLoadMethod method :
             {SectionLoadMethod::ForceSummation, SectionLoadMethod::Displacement}) {
            const SectionLoads a = fe.sectionLoads(x, q, qd, qdd, V, A, {}, method);
            const SectionLoads b = modal.sectionLoads(x, eta, etad, etadd, V, A, {}, method);
            const double scale = std::abs(a.Mz) + std::abs(a.Vy) + std::abs(a.N);
            EXPECT_NEAR(a.Mz, b.Mz, 1e-9 * scale) << x;
            EXPECT_NEAR(a.Vy, b.Vy, 1e-9 * scale) << x;
            EXPECT_NEAR(a.N, b.N, 1e-9 * scale) << x;
        }
}

TEST(SectionLoads, FibreStressAddsAxialAndBendingParts) {
    SectionLoads l;
    l.N = -200;
    l.Mz = 3;
    l.My = -1;
    StressSection s;
    s.area = 2e-4;
    s.sectionModulusZ = 1e-6;
    s.sectionModulusY = 4e-6;
    EXPECT_DOUBLE_EQ(maxFibreStress(l, s, true), 200 / 2e-4 + 3 / 1e-6 + 1 / 4e-6);
    l.My = 0;
    StressSection planarOnly = s;
    planarOnly.sectionModulusY = std::numeric_limits<double>::quiet_NaN();
    EXPECT_DOUBLE_EQ(maxFibreStress(l, planarOnly, false), 200 / 2e-4 + 3 / 1e-6);
}

TEST(SectionLoadsBadInput, StationOutsideTheBeam) {
    const BeamModel m(test::example2Section(), planar(4));
    const int n = m.numCoordinates();
    for (double x : {-0.01, 1.81, std::nan("")}) {
        EXPECT_THROW(m.sectionLoads(x, zeros(n), zeros(n), zeros(n), {}, Vector6d::Zero()),
                     std::invalid_argument)
            << x;
        EXPECT_THROW(m.elasticSectionLoads(zeros(n), x), std::invalid_argument) << x;
    }
    try {
        m.outboardLoad(2.0, zeros(n), zeros(n), zeros(n), {}, Vector6d::Zero());
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("station must lie in [0, L]"), std::string::npos)
            << e.what();
    }
}

TEST(SectionLoadsBadInput, WrongSizes) {
    const BeamModel m(test::example2Section(), planar(4), {tipPort(1.8)});
    const int n = m.numCoordinates();
    EXPECT_THROW(m.outboardLoad(0, zeros(n + 1), zeros(n), zeros(n), {}, Vector6d::Zero()),
                 std::invalid_argument);
    EXPECT_THROW(m.outboardLoad(0, zeros(n), zeros(n), zeros(n - 1), {}, Vector6d::Zero()),
                 std::invalid_argument);
    EXPECT_THROW(m.outboardLoad(0, zeros(n), zeros(n), zeros(n), {}, Vector6d::Zero(),
                                {Vector6d::Zero(), Vector6d::Zero()}),
                 std::invalid_argument);
}

TEST(SectionLoadsBadInput, MissingOrInvalidStressData) {
    SectionLoads l;
    l.Mz = 1;
    StressSection s; // nothing given
    try {
        maxFibreStress(l, s, false);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("BeamSection.stress.area"), std::string::npos)
            << e.what();
    }
    s.area = 1e-4;
    EXPECT_THROW(maxFibreStress(l, s, false), std::invalid_argument); // no W_z
    s.sectionModulusZ = 1e-6;
    EXPECT_NO_THROW(maxFibreStress(l, s, false));
    EXPECT_THROW(maxFibreStress(l, s, true), std::invalid_argument); // no W_y, 3-D
    BeamSection bad = test::example2Section();
    bad.stress.area = -1e-4;
    EXPECT_THROW(BeamModel(bad, planar(2)), std::invalid_argument);
    bad.stress.area = 1e-4;
    bad.stress.sectionModulusZ = 0;
    EXPECT_THROW(BeamModel(bad, planar(2)), std::invalid_argument);
    bad.stress.sectionModulusZ = 1e-6;
    bad.stress.sectionModulusY = std::numeric_limits<double>::infinity();
    EXPECT_THROW(BeamModel(bad, planar(2)), std::invalid_argument);
}
