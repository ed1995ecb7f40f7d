// Modal reduction (q = Phi eta): with all modes it is the FE beam; with few
// modes it still conserves energy and momentum; its projected operators are
// the Galerkin projections of the FE ones; bad requests are explained.
#include "TestSupport.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

using namespace flexbeam;
using SimTK::State;
using SimTK::Vec3;

namespace {

BeamOptions richOptions() {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 3;
    o.axialDofs = true;
    o.tipMass = 0.09;
    o.tipRotaryInertia = 1e-3;
    o.rayleighMass = 0.056;
    o.rayleighStiffness = 1e-3;
    o.linearDrag = 0.3;
    o.quadraticDrag = 0.2;
    return o;
}

BeamSection softAxialSection() {
    BeamSection s = test::example2Section();
    s.axialStiffness = 2e4; // keeps the axial modes cheap to integrate
    return s;
}

test::Trajectory runPinned(const BeamOptions& o) {
    test::PinnedHubModel m(1.16, 0.121, softAxialSection(), o);
    return test::runPinnedHub(m, 3.473, -0.15, 1e-10, 0.1, 5);
}

} // namespace

TEST(ModalReduction, AllModesReproduceTheFullFiniteElementBeam) {
    const BeamOptions full = richOptions();
    const test::Trajectory ref = runPinned(full);
    for (double spin : {0.0, 3.0}) {
        BeamOptions o = full;
        o.modal.enabled = true;
        o.modal.numModes = BeamModel(softAxialSection(), full).numDofs();
        o.modal.spinRate = spin;
        o.modal.spinRadius = 0.121;
        const test::Trajectory r = runPinned(o);
        double maxTip = 0, maxRate = 0;
        for (std::size_t k = 0; k < ref.tip.size(); ++k) {
            maxTip = std::max(maxTip, std::abs(r.tip[k] - ref.tip[k]));
            maxRate = std::max(maxRate, std::abs(r.rate[k] - ref.rate[k]));
        }
        std::printf("k = all, spin basis %.1f rad/s: max tip diff %.2e m, rate diff %.2e rad/s\n",
                    spin, maxTip, maxRate);
        EXPECT_LT(maxTip, 1e-8);
        EXPECT_LT(maxRate, 1e-8);
    }
}

TEST(ModalReduction, ProjectedOperatorsAreGalerkinProjectionsOfTheFullOnes) {
    BeamOptions o = richOptions();
    o.numElements = 5;
    const BeamModel full(softAxialSection(), o);
    o.modal.enabled = true;
    o.modal.numModes = 4;
    o.modal.spinRate = 2.0;
    o.modal.spinRadius = 0.121;
    const BeamModel red(softAxialSection(), o);
    const Eigen::MatrixXd& Phi = red.modalBasis();
    ASSERT_EQ(Phi.rows(), full.numDofs());
    ASSERT_EQ(Phi.cols(), 4);
    // Mass-normalized.
    EXPECT_LT((Phi.transpose() * full.mass().toDense() * Phi -
               Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-10);
    // Linearized spin stiffness (geometric stiffness D0, D1 included) of the
    // reduced model = Phi^T K_eff Phi of the full model, from evaluate().
    auto spinStiffness = [](const BeamModel& m) { return test::spinStiffness(m, 3.0, 0.121); };
    const Eigen::MatrixXd Kfull = spinStiffness(full), Kred = spinStiffness(red);
    const Eigen::MatrixXd projected = Phi.transpose() * Kfull * Phi;
    EXPECT_LT((Kred - projected).norm(), 1e-7 * projected.norm());
    // The geometric part alone: Phi^T (rA D0 + D1) Phi.
    const Eigen::MatrixXd D =
        0.121 * full.inertia().d0.toDense() + full.inertia().d1.toDense();
    const Eigen::MatrixXd geometricFull = Phi.transpose() * (9.0 * D) * Phi; // Omega^2 = 9
    BeamOptions tlmFull = richOptions();
    tlmFull.numElements = 5;
    tlmFull.model = DeformationModel::TLM;
    const Eigen::MatrixXd KfullTlm = spinStiffness(BeamModel(softAxialSection(), tlmFull));
    EXPECT_LT((Phi.transpose() * (Kfull - KfullTlm) * Phi - geometricFull).norm(),
              1e-7 * geometricFull.norm());
    // Coupling columns and first mass moment project too.
    const Eigen::VectorXd eta = Eigen::VectorXd::LinSpaced(4, 0.01, 0.04);
    const Eigen::VectorXd q = Phi * eta;
    EXPECT_LT((red.couplingColumns(eta) - Phi.transpose() * full.couplingColumns(q)).norm(),
              1e-12);
    EXPECT_LT((red.firstMassMoment(eta) - full.firstMassMoment(q)).norm(), 1e-14);
}

TEST(ModalReduction, FewModesConserveEnergyAndAllSixMomentaOnATumblingHub) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Free hub(
        matter.Ground(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(0.4, Vec3(0.01, -0.02, 0.005),
                                                 SimTK::Inertia(3e-3, 4e-3, 5e-3))),
        SimTK::Transform());
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 8;
    o.tipMass = 0.01;
    o.axialDofs = true;
    o.modal.enabled = true;
    o.modal.numModes = 3;
    Beam a(beams, hub, SimTK::Transform(Vec3(0.05, 0, 0)), test::example1Section(), o);
    o.modal.numModes = 2;
    o.modal.spinRate = 30;
    o.modal.spinRadius = 0.05;
    Beam b(beams, hub,
           SimTK::Transform(SimTK::Rotation(M_PI / 2, SimTK::XAxis), Vec3(0, -0.05, 0.03)),
           test::example1Section(), o);
    State s = system.realizeTopology();
    system.realize(s, SimTK::Stage::Position);
    hub.setUToFitAngularVelocity(s, Vec3(3, -2, 5));
    hub.setUToFitLinearVelocity(s, Vec3(0.3, 0.1, -0.2));
    a.setQ(s, toSimTK(a.getModel().staticTipLoadShape(0.01)));
    b.setQ(s, toSimTK(b.getModel().staticTipLoadShape(-0.008)));
    EXPECT_NEAR(a.getTipDeflection(s), 0.01, 1e-12);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    const double accuracy = 1e-8;
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    auto energy = [&](const State& st) { return test::totalEnergy(system, beams, st); };
    auto momentum = [&](const State& st) { return test::totalMomentum(matter, beams, st); };
    const double E0 = energy(ts.getState());
    const SimTK::SpatialVec P0 = momentum(ts.getState());
    ts.stepTo(0.5);
    const SimTK::SpatialVec P = momentum(ts.getState());
    EXPECT_LT(std::abs(energy(ts.getState()) - E0), 10 * accuracy * E0);
    EXPECT_LT((P[0] - P0[0]).norm(), 10 * accuracy * P0[0].norm());
    EXPECT_LT((P[1] - P0[1]).norm(), 10 * accuracy * P0[1].norm());
    EXPECT_EQ(a.getQ(ts.getState()).size(), 3);
    EXPECT_EQ(a.getFEDeformation(ts.getState()).size(), a.getModel().numDofs());
}

TEST(ModalReduction, BadRequestsAreExplained) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4; // 8 FE coordinates
    o.modal.enabled = true;
    auto message = [&](const BeamOptions& opt) {
        try {
            BeamModel m(test::example2Section(), opt);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    o.modal.numModes = 0;
    EXPECT_NE(message(o).find("numModes (k) must lie in [1, 8]"), std::string::npos) << message(o);
    o.modal.numModes = 9;
    EXPECT_NE(message(o).find("got 9"), std::string::npos) << message(o);
    o.modal.numModes = 0;
    o.modal.cutoffFrequency = 1.0; // the first mode is 3.44 rad/s
    EXPECT_NE(message(o).find("selects no mode"), std::string::npos) << message(o);
    o.modal.cutoffFrequency = 30.0;
    EXPECT_EQ(message(o), "no exception");
    EXPECT_EQ(BeamModel(test::example2Section(), o).numCoordinates(), 2); // 3.44, 23.0 rad/s
    o.modal.numModes = 2;
    EXPECT_NE(message(o).find("be 0 when cutoffFrequency"), std::string::npos) << message(o);
    o.modal.numModes = 3;
    o.modal.cutoffFrequency = std::nan("");
    o.model = DeformationModel::TLM;
    o.modal.spinRate = 5.0; // above the TLM's critical rate 3.44 rad/s
    EXPECT_NE(message(o).find("not positive definite"), std::string::npos) << message(o);
}

// The report-interval default keeps exactly the clamped modes below the
// reports' Nyquist frequency, and says what is wrong with a bad interval.
TEST(ModalReduction, ReportIntervalDefaultKeepsTheModesBelowNyquist) {
    for (double dt : {0.1, 0.01, 0.002}) {
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 16;
        o.tipMass = 0.09;
        const BeamModel fe(test::example2Section(), o);
        const Eigen::VectorXd w = fe.naturalFrequencies();
        const int below = int((w.array() < M_PI / dt).count());
        o.modal = ModalOptions::resolvedBy(dt);
        EXPECT_TRUE(o.modal.enabled);
        EXPECT_DOUBLE_EQ(o.modal.cutoffFrequency, M_PI / dt);
        const BeamModel reduced(test::example2Section(), o);
        std::cout << "dt = " << dt << " s: " << reduced.numCoordinates() << " modes below "
                  << 0.5 / dt << " Hz\n";
        EXPECT_EQ(reduced.numCoordinates(), std::max(1, below)) << dt;
        EXPECT_LT(reduced.modalFrequencies().maxCoeff(), M_PI / dt);
    }
    for (double bad : {0.0, -0.01, std::nan(""), std::numeric_limits<double>::infinity()})
        EXPECT_THROW(ModalOptions::resolvedBy(bad), std::invalid_argument) << bad;
}
